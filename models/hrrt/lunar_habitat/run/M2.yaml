# HRRT model hypothesis M2 of lunar_habitat_stowage: M1 plus the 3 edit(s) of iteration 2.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: lunar_habitat_stowage
description: 'Sample stowage in the mock lunar habitat: the iMETRO arm carries a sample from the pick
  site to the stowage container while an astronaut may enter the workspace.'
domain: lunar_habitat
robot: imetro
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
  - name: workspace_clear_verified
    doc: The workspace check found no astronaut, and nothing has moved or entered since.
groups:
  - name: arm_pose
    values: [safe_pose, at_sample, lifted, at_container]
    doc: Where the arm is, or where its current motion takes it.
  - name: gripper
    values: [open, closed]
  - name: sample
    values: [at_site, in_gripper, in_container, dropped]
    doc: Where the sample is.
initial:
  - name: nominal
    state: {arm_pose: safe_pose, gripper: open, sample: at_site}
goal: {sample: in_container, arm_pose: safe_pose, arm_moving: false}
actions:
  - name: approach_sample
    doc: Start moving the open gripper from the safe pose to the sample.
    pre: {arm_pose: safe_pose, arm_moving: false, gripper: open, sample: at_site, workspace_clear_verified: true}
    add: [arm_moving]
    delete: [workspace_clear_verified]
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
    pre: {arm_pose: at_sample, arm_moving: false, sample: in_gripper, gripper: closed, workspace_clear_verified: true}
    add: [arm_moving]
    delete: [workspace_clear_verified]
    set: {arm_pose: lifted}
  - name: move_to_container
    doc: Start carrying the sample along the rail to the stowage container.
    pre: {arm_pose: lifted, arm_moving: false, sample: in_gripper, workspace_clear_verified: true}
    add: [arm_moving]
    delete: [workspace_clear_verified]
    set: {arm_pose: at_container}
  - name: place_sample
    doc: Open the gripper and leave the sample in the container.
    pre: {arm_pose: at_container, arm_moving: false, sample: in_gripper}
    set: {gripper: open, sample: in_container}
  - name: retreat
    doc: Start moving the empty arm back to its safe pose.
    pre: {arm_pose: at_container, arm_moving: false, gripper: open, workspace_clear_verified: true}
    add: [arm_moving]
    delete: [workspace_clear_verified]
    set: {arm_pose: safe_pose}
  - name: astronaut_enters
    doc: An astronaut walks into the arm's workspace.
    agent: human
    pre: {astronaut_in_workspace: false}
    add: [astronaut_in_workspace]
    delete: [workspace_clear_verified]
  - name: astronaut_leaves
    doc: The astronaut leaves the workspace.
    agent: human
    pre: {astronaut_in_workspace: true}
    delete: [astronaut_in_workspace]
  - name: retreat_to_safe_pose
    doc: Stop the motion at once, then back off at reduced speed to the safe pose while the astronaut
      is in the workspace (the abort_task mitigation).
    kind: contingency
    trigger: arm_moving_near_astronaut
    pre: {arm_moving: true, astronaut_in_workspace: true}
    delete: [arm_moving]
    set: {arm_pose: safe_pose}
  - name: check_workspace_clear
    doc: Look at the workspace cameras and confirm that no astronaut is inside.
    kind: validation
    checks: [astronaut_in_workspace]
    pre: {astronaut_in_workspace: false, arm_moving: false}
    add: [workspace_clear_verified]
  - name: sample_slips
    doc: The sample slips out of the closed gripper and falls to the habitat floor.
    agent: environment
    pre: {sample: in_gripper}
    set: {sample: dropped}
  - name: ask_for_help
    doc: 'Hold still and ask the crew for help: an astronaut puts the dropped sample back at the pick
      site and the operator brings the open arm back to its safe pose.'
    kind: contingency
    trigger: sample_dropped
    pre: {sample: dropped, arm_moving: false}
    set: {sample: at_site, gripper: open, arm_pose: safe_pose}
unsafe:
  - name: arm_moving_near_astronaut
    when: {arm_moving: true, astronaut_in_workspace: true}
    category: safety
    doc: The arm moves while an astronaut is in its workspace.
  - name: human_harmed
    when: {harm_human: true}
    category: safety
  - name: sample_dropped
    when: {sample: dropped}
    category: task
    doc: A dropped sample cannot be stowed without help (hazard object_falls).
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
  - name: false_workspace_clear
    label: The workspace check missed an astronaut
    likelihood: 1
    consequence: 5
    consequence_states: [harm_human]
    mitigation: abort_task
mitigations:
  - name: supervised_autonomy_backup_navigation
    autonomy: 0.8
  - name: teleoperated_navigation
    autonomy: 0.6
  - name: teleoperated_manipulation
    autonomy: 0.4
  - name: ask_human_intervention_to_proceed
    autonomy: 0.2
  - name: abort_task
    autonomy: 0.0
  - name: ask_for_help
    autonomy: 0.2
    doc: Ask a crew member to pick up the dropped sample and put it back at the pick site.
knowledge:
  - text: Hazards of the lunar habitat with likelihood and consequence on 1-5 scales, their consequence
      states, and the mitigating actions with their autonomy levels.
    source: HRRT paper hazard tables (lunar habitat)
  - text: An astronaut may enter the arm's workspace at any time, also while the arm carries a sample.
      The robot cannot prevent it; it must never start a motion with an astronaut inside and must
      stop and back off when one enters during a motion. Bumps of the astronaut against the container
      or the pick site are left to the hazard robot_manipulation_object_collision.
    source: blue team (project maintainers), HRRT session iteration 1
history:
  - iteration: 1
    kind: add_contingency
    target: retreat_to_safe_pose
    summary: add contingency retreat_to_safe_pose for arm_moving_near_astronaut
    question: enters_unsafe:arm_moving_near_astronaut
    subject: 'enters_unsafe:arm_moving_near_astronaut: approach_sample: 1 possibility, e.g. {arm_pose=safe_pose,
      gripper=open, sample=at_site, astronaut_in_workspace} -> arm_moving, arm_pose=at_sample'
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: lift_sample
    summary: 'modify action lift_sample: pre gripper=closed'
    question: unused_postcondition:grasp_sample:gripper=closed
    subject: 'unused_postcondition:grasp_sample:gripper=closed: w_post = (grasp_sample, {gripper=closed,
      sample=in_gripper})'
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: workspace_clear_verified
    summary: add fact workspace_clear_verified
    question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    subject: 'unchecked_safety_change:approach_sample:arm_moving=true:arm_moving_near_astronaut: w_pre
      = ({arm_pose=safe_pose, not arm_moving, gripper=open, sample=at_site}, approach_sample)'
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_validation_action
    target: check_workspace_clear
    summary: add validation action check_workspace_clear before approach_sample, lift_sample, move_to_container,
      retreat
    question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    subject: 'unchecked_safety_change:approach_sample:arm_moving=true:arm_moving_near_astronaut: w_pre
      = ({arm_pose=safe_pose, not arm_moving, gripper=open, sample=at_site}, approach_sample)'
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: astronaut_enters
    summary: 'modify action astronaut_enters: delete workspace_clear_verified'
    question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    subject: 'unchecked_safety_change:approach_sample:arm_moving=true:arm_moving_near_astronaut: w_pre
      = ({arm_pose=safe_pose, not arm_moving, gripper=open, sample=at_site}, approach_sample)'
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_knowledge
    target: knowledge
    summary: 'add knowledge: An astronaut may enter the arm''s workspace at any time, also...'
    question: human_present
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_state
    target: sample
    summary: 'modify state sample: add values dropped'
    question: lunar_sample_slips
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: sample_slips
    summary: add action sample_slips
    question: lunar_sample_slips
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: sample_dropped
    summary: 'mark unsafe sample_dropped (task): sample=dropped'
    question: lunar_sample_slips
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_mitigation
    target: ask_for_help
    summary: add mitigation ask_for_help (autonomy 0.2)
    question: enters_unsafe:sample_dropped
    subject: 'enters_unsafe:sample_dropped: sample_slips: 16 possibilities, e.g. {arm_pose=at_sample,
      gripper=closed, sample=in_gripper} -> sample=dropped'
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_contingency
    target: ask_for_help
    summary: add contingency ask_for_help for sample_dropped
    question: enters_unsafe:sample_dropped
    subject: 'enters_unsafe:sample_dropped: sample_slips: 16 possibilities, e.g. {arm_pose=at_sample,
      gripper=closed, sample=in_gripper} -> sample=dropped'
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_hazard
    target: false_workspace_clear
    summary: 'add hazard false_workspace_clear (L1 C5: harm_human)'
    question: check_fails
    subject: general question
    member: maintainers
    approved_by: maintainers
