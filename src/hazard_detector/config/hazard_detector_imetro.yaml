# iMETRO's overrides of config/hazard_detector.yaml (the lunar launch adds this file).
hazard_detector:
  ros__parameters:
    self_model: ""
