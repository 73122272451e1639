# iMETRO's overrides of config/hazard_detector.yaml (the lunar launch adds this file).
hazard_detector:
  ros__parameters:
    self_model: ""
    # the workspace and approach cameras are RGB-D: without their depth a white-suited
    # astronaut cannot be ruled out, so an assessment without it is ERROR from the start
    depth_required: true
