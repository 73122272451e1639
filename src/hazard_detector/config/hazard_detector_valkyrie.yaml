# Valkyrie's overrides of config/hazard_detector.yaml (the household launch adds this file).
# The head camera looks down past the arms: a raised arm can hide a person in the workspace,
# so the detector follows the joint states and says when its own body hides too much; and the
# room camera, looking straight down at the workspace, sees what the arms hide from the head.
hazard_detector:
  ros__parameters:
    self_model: package://safety_sim/scenes/household.xml
    self_model_camera: head_camera
    self_model_bodies: pelvis,torso
    second_view_config: package://hazard_detector/config/colours_household_room.yaml
    second_view_name: room_camera
    # the head and room cameras are RGB-D: an assessment without their depth is ERROR
    depth_required: true
    # with a fifth of a person's points enough, depth raised human_enters_workspace in the live
    # safe_handoff trial (seed 14) with no hazard in the ground truth: presumably the receiver,
    # who stands 0.1 m outside the workspace and reaches in for the tool. Half must be inside
    depth_zone_min_fraction: 0.5
