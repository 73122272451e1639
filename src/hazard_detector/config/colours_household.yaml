# Colour evidence and hazard rules of the household hazard detector (Valkyrie's head camera).
# HSV on OpenCV's scale (H 0-179, S and V 0-255), applied after lighting normalisation.
# Areas are pixels at the camera's resolution (320x240 by default).
environment: household
normalise_lighting: true
colours:
  person_shirt:          # the people in the scene wear orange; nothing else in the room is
    hsv_low: [5, 150, 50]   # checked against the renderer's segmentation at 0.2x-2.0x light
    hsv_high: [35, 255, 255]
    min_area: 25
    full_confidence_area: 200
    min_aspect: 0.1
    max_aspect: 4.0
  cereal_box:            # the purple box on the table
    hsv_low: [125, 80, 40]
    hsv_high: [160, 255, 255]
    min_area: 40
    full_confidence_area: 400
    min_aspect: 0.2
    max_aspect: 5.0
regions:
  # a person whose lowest visible shirt pixel is below row 0.414 is in the robot's workspace
  # (the workspace's far edge, x 1.10 m, at the shirt hem: HouseholdSim.person_region_polygon);
  # the receiver at the hand-off spot stays above it (rows 0.34-0.38 measured, reaching or not)
  workspace: [[0.0, 0.414], [1.0, 0.414], [1.0, 1.0], [0.0, 1.0]]
  # the right hand's swept path while it grasps, lifts and presents the tool, projected into
  # the head camera: an object resting there can be hit
  swept_path: [[0.5, 0.6], [0.95, 0.6], [0.95, 1.0], [0.5, 1.0]]
  # where a person inside the workspace shows: from the head (row ~0.2) to the table's far
  # edge (rows 0.63-0.69), which hides the rest of them
  person_view: [[0.0, 0.2], [1.0, 0.2], [1.0, 0.7], [0.0, 0.7]]
# the robot's own arm can hide a person in the workspace from the head camera: with the robot's
# model (hazard_detector_valkyrie.yaml: self_model) a frame with more of `person_view` hidden
# than this is DEGRADED, "a person there may be missed". Chosen on detect-eval seeds 3 and 4
# (3500 frames, not those of the model card): the arm on its own task's path hides at most 4 %
# of it, and each of the 7 positives with under a quarter of the person in view had 13 % or more
# hidden; 14 % of the scored frames with the arm posed at random are flagged. Reproduce:
# hrrt detect-eval --env household --n 1000 --seed 3 (and --n 2500 --seed 4), each frame's
# `self_occluded` in detect_eval.json.
self_occlusion:
  region: person_view
  degraded_fraction: 0.10
fusion:
  pairs:
    person_shirt: person
  min_overlap: 0.5
rules:
  # shirt blobs only, no YOLO `person` rule: the box rule needs where the person stands (the
  # box's lower edge, their feet), and from the head camera the table top hides the whole
  # workspace floor (its image, rows >= 0.714, lies inside the table's, rows >= 0.626). A box
  # stops at the table's far edge (row ~0.63-0.69) for a person inside the workspace and for
  # the receiver 0.1 m outside it at the hand-off spot alike, so no image region separates them
  # (measured: hrrt detect-eval --env household, models/detector/hazard_yolo.md). YOLO boxes
  # still fuse with the shirt blobs (confidence), and the shirt's hem decides.
  - hazard: human_enters_workspace
    colour: person_shirt
    region: workspace
    when: inside
  - hazard: robot_manipulation_object_collision
    colour: cereal_box
    region: swept_path
    when: inside
