# Colour evidence and hazard rules of the lunar-habitat hazard detector.
# HSV on OpenCV's scale (H 0-179, S and V 0-255), applied after lighting normalisation.
# Areas are pixels at the camera's resolution (320x240 by default).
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
regions:
  # where the arm works, in normalised image coordinates (x right, y down). The workspace
  # camera is placed so the image's right edge is the workspace boundary (x = 2.5 m); a
  # standing astronaut's lowest visible suit pixel is at y ~ 0.42 (legs hidden by the bench)
  workspace: [[0.0, 0.3], [1.0, 0.3], [1.0, 1.0], [0.0, 1.0]]
rules:
  - hazard: human_enters_workspace
    colour: astronaut_suit
    region: workspace
    when: inside
