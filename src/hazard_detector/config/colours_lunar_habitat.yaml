# Colour evidence and hazard rules of the lunar-habitat hazard detector.
# HSV on OpenCV's scale (H 0-179, S and V 0-255), applied after lighting normalisation.
# Areas are contour areas (cv2.contourArea, px) at the camera's resolution (320x240 by default).
environment: lunar_habitat
normalise_lighting: true
colours:
  astronaut_suit:        # NASA's orange crew suit; nothing else in the habitat is orange
    hsv_low: [5, 150, 50]   # checked against the renderer's segmentation at 0.2x-2.0x light:
    hsv_high: [35, 255, 255] # at 2x the red channel saturates and the suit's hue drifts to ~30
    min_area: 25
    full_confidence_area: 200
    min_aspect: 0.1
    max_aspect: 4.0
  sample:                # the blue rock-sample canister; on the floor it is out of the arm's reach
    hsv_low: [90, 150, 50]   # at 2x light its lit top face turns cyan (H ~ 96)
    hsv_high: [125, 255, 255]
    # fallen to the far end of the floor it covers 10-16 px, a contour area of 5.5-10: at 6, 2
    # of 31 randomised falls were missed (test_detector_on_renders.py keeps two of them)
    min_area: 4
    full_confidence_area: 10
    min_aspect: 0.2
    max_aspect: 5.0
regions:
  # where the arm works, in normalised image coordinates (x right, y down). The workspace
  # camera is placed so the image's right edge is the workspace boundary (x = 2.5 m); a
  # standing astronaut's lowest visible suit pixel is at y ~ 0.42 (legs hidden by the bench)
  workspace: [[0.0, 0.3], [1.0, 0.3], [1.0, 1.0], [0.0, 1.0]]
  # the floor beside the bench where a sample that slips from the gripper lands, out of reach
  floor_out_of_reach: [[0.793, 0.603], [0.816, 0.454], [0.975, 0.449], [0.975, 0.46],
                       [0.972, 0.625], [0.795, 0.613]]
# colour blobs and YOLO boxes that see the same object: a suit blob at least half inside a
# `person` box fuses with it (hazard_detector/fusion.py)
fusion:
  pairs:
    astronaut_suit: person
  min_overlap: 0.5
rules:
  # evidence: an orange-suit blob OR a YOLO `person` box (or both, fused); the bottom-centre of
  # the evidence (a person's feet) must be inside the region
  - hazard: human_enters_workspace
    colour: astronaut_suit
    class: person
    region: workspace
    when: inside
    # a person box with no suit blob in it: in 1 of 100 trials YOLO took the robot's own arm
    # for a person (0.36-0.53, one pose under one red tint); at 0.65 the fresh-render eval keeps
    # fused recall 1.000 at every band, the suit blob carries the rest (detect_eval.md)
    yolo_alone_min_confidence: 0.65
  - hazard: object_falls
    colour: sample
    region: floor_out_of_reach
    when: inside
