# Depth intrusion detector (hazard_detector/depth_intrusion.py) of the lunar habitat's RGB-D
# cameras: workspace_camera (the workspace, ending at x = 2.5 by design) and approach_camera (the
# astronaut's approach lane beyond it). World frame of scenes/lunar_habitat.xml; metres.
self_model: package://safety_sim/scenes/lunar_habitat.xml
keyframe: safe_pose            # the background shows the objects where the task starts
robot_bodies: [rail_carriage]  # iMETRO: carriage, lift, UR10e, gripper (their subtrees)
people_prefixes: [astronaut]   # the scene file's people, left out of the background
cameras: [workspace_camera, approach_camera]
zones:                         # the most protected first: a person is in the first that holds a fifth of them
  workspace: {lo: [-0.5, -1.0, 0.0], hi: [2.5, 1.8, 2.5]}   # simulation.WORKSPACE_X x WORKSPACE_Y
  approach: {lo: [2.5, -1.0, 0.0], hi: [6.0, 3.2, 2.5]}     # the corridor beyond x = 2.5
swept_volume:                  # where the arm can reach: rail travel +- the UR10e, up to the bench's far edge
  - {lo: [-0.6, -1.0, 0.0], hi: [2.6, 1.1, 2.2]}
