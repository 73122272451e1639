# Parameters of risk_mitigator; the defaults in risk_mitigator/parameters.py are the same.
risk_mitigator:
  ros__parameters:
    environment: lunar_habitat
    model_path: ""
    risk_threshold: -1.0
    autostart: true
    input_timeout: 0.3
    hazard_publishers: ['*']   # the launch files: [hazard_detector]
