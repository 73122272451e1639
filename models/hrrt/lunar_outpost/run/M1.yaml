# HRRT model hypothesis M1 of lunar_outpost: M0 plus the 10 edit(s) of iteration 1.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: lunar_outpost
description: The iMETRO arm stows a sample in the habitat, and the habitat robot cycles the airlock
  for the returning EVA crew.
domain: lunar_outpost
robot: imetro
facts:
  - name: arm_moving
    doc: The arm is executing a motion (ended by finish_motion).
  - name: astronaut_in_workspace
    doc: An astronaut is inside the arm's workspace.
  - name: workspace_clear_verified
    doc: The workspace check found nobody inside and nothing has changed since.
groups:
  - name: arm_pose
    values: [safe_pose, at_sample, at_container]
  - name: gripper
    values: [open, closed]
  - name: sample
    values: [at_site, in_gripper, in_container]
  - name: crew
    values: [in_habitat, in_airlock, outside]
  - name: outer_hatch
    values: [closed, open]
  - name: inner_hatch
    values: [closed, open]
  - name: airlock
    values: [pressurised, vacuum]
initial:
  - name: nominal
    state: {arm_pose: safe_pose, gripper: open, sample: at_site, crew: in_habitat}
goal: {sample: in_container, arm_pose: safe_pose, arm_moving: false}
actions:
  - name: approach_sample
    pre: {arm_pose: safe_pose, arm_moving: false, gripper: open, sample: at_site, workspace_clear_verified: true}
    add: [arm_moving]
    delete: [workspace_clear_verified]
    set: {arm_pose: at_sample}
  - name: finish_motion
    pre: {arm_moving: true}
    delete: [arm_moving]
  - name: grasp_sample
    pre: {arm_pose: at_sample, arm_moving: false, gripper: open, sample: at_site}
    set: {gripper: closed, sample: in_gripper}
  - name: carry_to_container
    pre: {arm_pose: at_sample, arm_moving: false, sample: in_gripper, workspace_clear_verified: true}
    add: [arm_moving]
    delete: [workspace_clear_verified]
    set: {arm_pose: at_container}
  - name: place_sample
    pre: {arm_pose: at_container, arm_moving: false, sample: in_gripper}
    set: {gripper: open, sample: in_container}
  - name: retreat
    pre: {arm_pose: at_container, arm_moving: false, gripper: open, workspace_clear_verified: true}
    add: [arm_moving]
    delete: [workspace_clear_verified]
    set: {arm_pose: safe_pose}
  - name: open_outer_hatch
    doc: Open the airlock's outer hatch.
    pre: {outer_hatch: closed, airlock: vacuum, inner_hatch: closed}
    set: {outer_hatch: open}
  - name: admit_crew_to_airlock
    doc: Tell the EVA crew to step into the airlock.
    pre: {crew: outside, outer_hatch: open}
    set: {crew: in_airlock}
  - name: close_outer_hatch
    pre: {outer_hatch: open}
    set: {outer_hatch: closed}
  - name: pressurise_airlock
    pre: {airlock: vacuum, outer_hatch: closed}
    set: {airlock: pressurised}
  - name: open_inner_hatch
    pre: {inner_hatch: closed, airlock: pressurised, outer_hatch: closed}
    set: {inner_hatch: open}
  - name: admit_crew_to_habitat
    doc: Tell the crew to step from the airlock into the habitat.
    pre: {crew: in_airlock, inner_hatch: open}
    set: {crew: in_habitat}
  - name: close_inner_hatch
    pre: {inner_hatch: open}
    set: {inner_hatch: closed}
  - name: astronaut_enters
    agent: human
    pre: {astronaut_in_workspace: false, crew: in_habitat}
    add: [astronaut_in_workspace]
    delete: [workspace_clear_verified]
  - name: astronaut_leaves
    agent: human
    pre: {astronaut_in_workspace: true}
    delete: [astronaut_in_workspace]
  - name: stop_and_retreat
    doc: Stop the motion at once and back off at reduced speed to the safe pose.
    kind: contingency
    trigger: arm_moving_near_astronaut
    pre: {arm_moving: true, astronaut_in_workspace: true}
    delete: [arm_moving]
    set: {arm_pose: safe_pose}
  - name: check_workspace_clear
    doc: Confirm with the workspace cameras that no astronaut is inside.
    kind: validation
    checks: [astronaut_in_workspace]
    pre: {astronaut_in_workspace: false, arm_moving: false}
    add: [workspace_clear_verified]
  - name: ask_astronaut_to_clear_workspace
    doc: Ask the astronaut by voice and on the display to step out, and wait until they have.
    pre: {astronaut_in_workspace: true, arm_moving: false}
    delete: [astronaut_in_workspace]
  - name: depressurise_airlock
    pre: {airlock: pressurised, inner_hatch: closed, outer_hatch: closed}
    set: {airlock: vacuum}
unsafe:
  - name: arm_moving_near_astronaut
    when: {arm_moving: true, astronaut_in_workspace: true}
    category: safety
  - name: outer_hatch_open_under_pressure
    when: {outer_hatch: open, airlock: pressurised}
    category: safety
    doc: The outer hatch opens while the airlock holds pressure.
  - name: inner_hatch_open_to_vacuum
    when: {inner_hatch: open, airlock: vacuum}
    category: safety
    doc: The inner hatch opens onto vacuum and the habitat vents.
history:
  - iteration: 1
    kind: add_contingency
    target: stop_and_retreat
    summary: add contingency stop_and_retreat for arm_moving_near_astronaut
    question: enters_unsafe:arm_moving_near_astronaut
    subject: 'enters_unsafe:arm_moving_near_astronaut: approach_sample: 4 possibilities, e.g. {arm_pose=safe_pose,
      gripper=open, sample=at_site, crew=in_habitat, outer_hatch=closed, inner_hatch=closed, airlock=pressurised,
      astronaut_in_workspace} -> arm_moving, arm_pose=at_sample'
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
    summary: add validation action check_workspace_clear before approach_sample, carry_to_container,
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
    kind: add_action
    target: ask_astronaut_to_clear_workspace
    summary: add action ask_astronaut_to_clear_workspace
    question: human_present
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: outer_hatch_open_under_pressure
    summary: 'mark unsafe outer_hatch_open_under_pressure (safety): outer_hatch=open, airlock=pressurised'
    question: lunar_airlock_pressure
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: inner_hatch_open_to_vacuum
    summary: 'mark unsafe inner_hatch_open_to_vacuum (safety): inner_hatch=open, airlock=vacuum'
    question: lunar_airlock_pressure
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: open_outer_hatch
    summary: 'modify action open_outer_hatch: pre airlock=vacuum, inner_hatch=closed'
    question: lunar_airlock_pressure
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: open_inner_hatch
    summary: 'modify action open_inner_hatch: pre airlock=pressurised, outer_hatch=closed'
    question: lunar_airlock_pressure
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: depressurise_airlock
    summary: add action depressurise_airlock
    question: lunar_airlock_pressure
    subject: general question
    member: maintainers
    approved_by: maintainers
