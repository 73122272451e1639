# Depth intrusion detector (hazard_detector/depth_intrusion.py) of the household's RGB-D cameras:
# Valkyrie's head_camera and the room_camera above the workspace. World frame of
# scenes/household.xml; metres.
self_model: package://safety_sim/scenes/household.xml
keyframe: safe_pose
robot_bodies: [pelvis, torso]      # Valkyrie (the torso's subtree: waist, arms, head)
people_prefixes: [person, passerby]
cameras: [head_camera, room_camera]
zones:
  workspace: {lo: [-0.6, -1.1, 0.0], hi: [1.1, 1.1, 2.5]}   # household.WORKSPACE_X x WORKSPACE_Y
  approach: {lo: [-0.6, -3.0, 0.0], hi: [3.0, 3.0, 2.5]}    # the rest of the room around it
swept_volume:                      # the arms' reach over the table
  - {lo: [0.0, -0.9, 0.5], hi: [0.9, 0.9, 1.8]}
