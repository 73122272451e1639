# Parameters of report_console; the defaults in safety_reporter/parameters.py are the same.
report_console:
  ros__parameters:
    exit_on_task_end: true
    linger: 1.0
    timeout: 120.0
    report_timeout: 5.0
    startup_timeout: 30.0
