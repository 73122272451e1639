# iMETRO's overrides of config/hazard_detector.yaml (the lunar launch adds this file).
hazard_detector:
  ros__parameters:
    self_model: ""
    # the workspace and approach cameras are RGB-D: without their depth a white-suited
    # astronaut cannot be ruled out, so an assessment without it is ERROR from the start
    depth_required: true
    # the workspace camera's depth only: the approach camera's would raise nothing (the lunar
    # hazard table has no hazard for a person in the approach lane; they are only logged), and
    # rendering its depth too slows the simulator below real time on two shared cores (measured:
    # end-effector poses at ~7 Hz instead of 50, test_lunar_abort_graph failing). For the
    # approach lane's people in the log: depth_cameras: [workspace_camera, approach_camera]
    depth_cameras: [workspace_camera]
