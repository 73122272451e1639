# Parameters of safety_reporter; the defaults in safety_reporter/parameters.py are the same.
safety_reporter:
  ros__parameters:
    environment: lunar_habitat
    robot: imetro
    heartbeat_period: 1.0
    stale_after: 1.0
    check_period: 0.1
    clock_timeout: 1.0
    run_report_dir: ""
    hazard_publishers: ['*']          # who may publish; the launch files: [hazard_detector]
    decision_publishers: ['*']        # the launch files: [risk_mitigator]
    joint_command_publishers: ['*']   # the launch files: [task_executor]
    operator_servers: ['*']           # the launch files: [auto_operator, hrrt_operator]
