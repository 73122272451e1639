# Colour evidence and hazard rules of the household's second view: the fixed room camera on the
# ceiling straight above the workspace's far edge, looking down (household.xml: room_camera). It
# sees a person across the table from above, where Valkyrie's arms, between its head camera and
# the table, cannot hide them, and it covers the workspace's side corners the head camera misses.
# Its hazards join the head camera's (hazard_detector_valkyrie.yaml: second_view_config).
# HSV on OpenCV's scale, applied after lighting normalisation; areas are pixels at the camera's
# resolution (320x240 by default), merge_gap a share of the image height. Colour blobs only: the YOLO model was trained
# on the head and workspace cameras' views, not on this one.
environment: household
normalise_lighting: true
colours:
  person_shirt:          # the same orange shirts and HSV range as colours_household.yaml
    hsv_low: [5, 150, 50]
    hsv_high: [35, 255, 255]
    min_area: 25
    full_confidence_area: 200
    min_aspect: 0.1
    max_aspect: 4.0
    # from above, a person's head can split their shirt in two (the shoulders' ends when they
    # face sideways) or cut off a sleeve. The gap is at most the head's image: 0.22 m (head and
    # hair) at 1.05 m straight below the camera, 35 px of 240 (0.146 of the height); 0-25 px
    # measured (1000 frames of detect-eval seed 3), 23 px left a half alone at the far edge
    # (seed 2: torso 0.15 m outside, its near half inside). Two people's shirts closer than this
    # count as one blob, whose middle lies between them: the room view may then miss the nearer
    # one (the head camera does not)
    merge_gap: 0.15
regions:
  # the workspace rectangle (x <= 1.10 m, |y| <= 1.10 m) at 1.30 m, the height of a shirt box's
  # middle seen from above (HouseholdSim.room_region_polygon; a test keeps the two equal). The
  # far edge is the middle row whatever a person's height: the camera sits above it.
  workspace: [[0.0945, 0.5], [0.9055, 0.5], [0.9055, 1.0], [0.0945, 1.0]]
rules:
  # the middle of the shirt's box is where the person stands, seen from above
  - hazard: human_enters_workspace
    colour: person_shirt
    region: workspace
    when: inside
    anchor: centre
