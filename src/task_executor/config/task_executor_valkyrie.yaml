# Valkyrie's overrides of config/task_executor.yaml (the household launch adds this file).
# Task joints: waist_yaw, then the right arm's seven joints (see config/valkyrie_task.yaml).
task_executor:
  ros__parameters:
    robot: valkyrie
    max_joint_velocity: [0.8, 1.0, 1.0, 1.0, 1.0, 1.2, 1.2, 1.2]
    max_joint_acceleration: [2.0, 3.0, 3.0, 3.0, 3.0, 4.0, 4.0, 4.0]
    tcp_lever_arms: [1.18, 0.752, 0.752, 0.752, 0.432, 0.282, 0.132, 0.132]   # m per joint, from sim/tools/tcp_lever_arms.py
    # speed and separation monitoring, measured terms (docs/executor.md):
    # latency: the detector node's whole assessment with depth (two depth cameras), p95
    # 375.5 ms (benchmarks/results, node_depth), plus frame to decision over DDS, p99 27.8 ms
    ssm_latency: 0.403
    # T_s = stop_time + tracking_lag = 0.178 s: the slowest of Valkyrie's 210 measured
    # protective stops from its collaborative speed (bench_protective_stop.py --robot valkyrie,
    # seed 211: max 177.8 ms, p99 173.0 ms)
    ssm_tracking_lag: 0.078
    # Z_d: the depth detector's p95 min-distance error in the workspace, 25.7 cm
    # (models/detector/depth_eval_3, household heldout, seed 105)
    ssm_detector_error: 0.257
