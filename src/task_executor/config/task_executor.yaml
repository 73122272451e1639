# Parameters of task_executor; the defaults in task_executor/parameters.py are the same.
task_executor:
  ros__parameters:
    robot: imetro
    task_file: ""
    control_rate: 50.0
    max_tick_time: 0.04    # s of motion per tick at most; at most the driver's lookahead (sim: command_lookahead)
    stale_timeout: 0.3
    stop_time: 0.1
    report_timeout: 1.5
    clock_timeout: 1.0
    slow_speed_scale: 0.25
    pause_dwell: 0.5
    operator_timeout: 30.0
    retreat_speed_scale: 0.5
    max_joint_velocity: [0.5, 0.2, 1.0, 1.0, 1.2, 1.5, 1.5, 1.5]
    max_joint_acceleration: [1.0, 0.5, 3.0, 3.0, 3.0, 4.0, 4.0, 4.0]
    tcp_lever_arms: [1.0, 1.0, 1.916, 1.735, 1.122, 0.551, 0.376, 0.257]   # m per joint, from sim/tools/tcp_lever_arms.py
    kinematics_model: ""   # MJCF/URDF of the robot (package://pkg/path): exact TCP speed cap; empty: lever arms
    tcp_site: ee_site
    decision_publishers: ['*']        # who may publish; the launch files: [risk_mitigator]
    hazard_publishers: ['*']          # the launch files: [hazard_detector]
    joint_command_publishers: ['*']   # the launch files: [task_executor]
    operator_servers: ['*']           # the launch files: [auto_operator, hrrt_operator]
    # speed and separation monitoring (task_executor/separation.py); the robots' files set the
    # measured terms (docs/executor.md, "Speed and separation monitoring")
    ssm_enabled: true
    ssm_human_speed: 1.6          # m/s, ISO 13855 K = 1600 mm/s
    ssm_human_speed_near: 2.0     # m/s, ISO 13855 K = 2000 mm/s below ssm_near_distance
    ssm_near_distance: 0.5
    ssm_camera_rate: 10.0         # Hz, the sim's camera_rate
    ssm_confirm_window: 3         # hazard_detector confirm_window (k-of-n: n)
    ssm_latency: 0.033
    ssm_tracking_lag: 0.085
    ssm_intrusion: 0.2
    ssm_detector_error: 0.25
    ssm_robot_error: 0.02
    ssm_full_speed: 1.0
    ssm_max_reading_age: 0.3
    ssm_speed_window: 0.3
