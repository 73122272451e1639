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
