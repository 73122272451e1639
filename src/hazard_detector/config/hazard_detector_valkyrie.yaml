# Valkyrie's overrides of config/hazard_detector.yaml (the household launch adds this file).
# The head camera looks down past the arms: a raised arm can hide a person in the workspace,
# so the detector follows the joint states and says when its own body hides too much.
hazard_detector:
  ros__parameters:
    self_model: package://safety_sim/scenes/household.xml
    self_model_camera: head_camera
    self_model_bodies: pelvis,torso
