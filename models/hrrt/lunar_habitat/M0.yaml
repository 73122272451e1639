# HRRT model M0 of the lunar-habitat sample stowage (robot: iMETRO, a UR10e arm on a rail
# and lift in NASA's mock lunar habitat).  The arm approaches a sample, grasps it, lifts it,
# moves it to the stowage container, places it and retreats to its safe pose; an astronaut
# may walk into the workspace at any time.  Each motion (approach, lift, move, retreat)
# starts with the action of that name and ends with finish_motion, so "the arm is moving"
# is a state (arm_moving) that the unsafe condition can name.
# This is the initial hypothesis M0 that `hrrt redteam` red-teams; see models/hrrt/README.md.
format: hrrt-model/1
name: lunar_habitat_stowage
domain: lunar_habitat
robot: imetro
description: >-
  Sample stowage in the mock lunar habitat: the iMETRO arm carries a sample from the pick
  site to the stowage container while an astronaut may enter the workspace.
facts:
  - name: arm_moving
    doc: The arm is executing a motion (started by a motion action, ended by finish_motion).
  - name: astronaut_in_workspace
    doc: An astronaut is inside the arm's workspace.
  - name: harm_human
    doc: Consequence state - a person is hurt.
  - name: cannot_perform_action
    doc: Consequence state - the robot cannot go on with the task.
  - name: collide_object
    doc: Consequence state - the robot hit an object.
  - name: damage_object
    doc: Consequence state - an object is damaged.
  - name: damage_robot
    doc: Consequence state - the robot is damaged.
groups:
  - name: arm_pose
    values: [safe_pose, at_sample, lifted, at_container]
    doc: Where the arm is, or where its current motion takes it.
  - name: gripper
    values: [open, closed]
  - name: sample
    values: [at_site, in_gripper, in_container]
    doc: Where the sample is.
initial:
  - name: nominal
    state: {arm_pose: safe_pose, gripper: open, sample: at_site}
goal: {sample: in_container, arm_pose: safe_pose, arm_moving: false}
actions:
  - name: approach_sample
    doc: Start moving the open gripper from the safe pose to the sample.
    pre: {arm_pose: safe_pose, arm_moving: false, gripper: open, sample: at_site}
    add: [arm_moving]
    set: {arm_pose: at_sample}
  - name: finish_motion
    doc: The current motion ends; the arm stands still at its target pose.
    pre: {arm_moving: true}
    delete: [arm_moving]
  - name: grasp_sample
    doc: Close the gripper on the sample.
    pre: {arm_pose: at_sample, arm_moving: false, gripper: open, sample: at_site}
    set: {gripper: closed, sample: in_gripper}
  - name: lift_sample
    doc: Start lifting the grasped sample.
    pre: {arm_pose: at_sample, arm_moving: false, sample: in_gripper}
    add: [arm_moving]
    set: {arm_pose: lifted}
  - name: move_to_container
    doc: Start carrying the sample along the rail to the stowage container.
    pre: {arm_pose: lifted, arm_moving: false, sample: in_gripper}
    add: [arm_moving]
    set: {arm_pose: at_container}
  - name: place_sample
    doc: Open the gripper and leave the sample in the container.
    pre: {arm_pose: at_container, arm_moving: false, sample: in_gripper}
    set: {gripper: open, sample: in_container}
  - name: retreat
    doc: Start moving the empty arm back to its safe pose.
    pre: {arm_pose: at_container, arm_moving: false, gripper: open}
    add: [arm_moving]
    set: {arm_pose: safe_pose}
  - name: astronaut_enters
    agent: human
    doc: An astronaut walks into the arm's workspace.
    pre: {astronaut_in_workspace: false}
    add: [astronaut_in_workspace]
  - name: astronaut_leaves
    agent: human
    doc: The astronaut leaves the workspace.
    pre: {astronaut_in_workspace: true}
    delete: [astronaut_in_workspace]
unsafe:
  - name: arm_moving_near_astronaut
    when: {arm_moving: true, astronaut_in_workspace: true}
    doc: The arm moves while an astronaut is in its workspace.
  - name: human_harmed
    when: {harm_human: true}
hazards:
  - name: human_enters_workspace
    label: Astronaut entered the workspace
    likelihood: 1
    consequence: 5
    consequence_states: [harm_human]
    condition: {astronaut_in_workspace: true}
    mitigation: abort_task
  - name: object_falls
    label: Sample fell out of reach
    likelihood: 4
    consequence: 2
    consequence_states: [cannot_perform_action]
    mitigation: ask_human_intervention_to_proceed
  - name: robot_manipulation_object_collision
    label: Robot arm may hit an object while manipulating
    likelihood: 3
    consequence: 4
    consequence_states: [collide_object, damage_object, damage_robot]
    mitigation: teleoperated_manipulation
mitigations:
  - {name: supervised_autonomy_backup_navigation, autonomy: 0.8}
  - {name: teleoperated_navigation, autonomy: 0.6}
  - {name: teleoperated_manipulation, autonomy: 0.4}
  - {name: ask_human_intervention_to_proceed, autonomy: 0.2}
  - {name: abort_task, autonomy: 0.0}
knowledge:
  - text: >-
      Hazards of the lunar habitat with likelihood and consequence on 1-5 scales, their
      consequence states, and the mitigating actions with their autonomy levels.
    source: HRRT paper hazard tables (lunar habitat)
