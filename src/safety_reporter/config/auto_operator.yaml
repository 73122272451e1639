# Parameters of auto_operator; the defaults in safety_reporter/parameters.py are the same.
auto_operator:
  ros__parameters:
    policy_file: ""
