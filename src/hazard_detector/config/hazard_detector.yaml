# Parameters of hazard_detector; the defaults in hazard_detector/parameters.py are the same.
hazard_detector:
  ros__parameters:
    environment: lunar_habitat
    colour_config: ""
    confirm_window: 3
    confirm_k_on: 2
    confirm_k_off: 0
    use_yolo: true
    yolo_model: ""
    yolo_confidence: 0.35
    yolo_iou: 0.45
    yolo_backend: auto   # onnxruntime where installed, else opencv
    yolo_mode: async     # each frame assessed at once, with the newest finished YOLO boxes
    yolo_max_age: 0.3    # s between a frame and the YOLO frame whose boxes it uses
    self_model: ""       # robot + camera MJCF: checks how much of the workspace the robot hides
    self_model_camera: ""
    self_model_bodies: ""   # comma-separated roots of the robot's bodies in self_model
    second_view_config: ""   # colour configuration of a second camera (second_camera/image_raw)
    second_view_name: second_camera
    second_view_max_age: 0.3  # s between a main-camera frame and the second view's latest
    joint_state_max_age: 0.5   # s (image stamps) before the robot's pose counts as unknown
    depth_enabled: true         # depth intrusion: a person of any colour, from the RGB-D streams
    depth_config: ""            # empty: config/depth_<environment>.yaml (cameras, zones, self model)
    depth_cameras: [""]         # cameras of depth_config to assess; [""]: all of them
    depth_required: false       # true: depth expected from the first frame (the robots' configs)
    depth_max_age: 0.5          # s between a colour frame and a camera's newest depth result
    depth_max_invalid_fraction: 0.6   # share of invalid depth pixels above which a frame is unusable
    depth_zone_min_fraction: 0.2      # share of a person's points inside a zone to be in it
    depth_person_zone: workspace      # zone whose people raise human_enters_workspace
    depth_confirms_colour: true       # a colour person counts only with depth's person there
    depth_confirm_min_overlap: 0.5    # share of the colour region inside depth's cluster
    depth_object_hazard: ""     # hazard of an unknown object in the swept volume ("" : logged only)
