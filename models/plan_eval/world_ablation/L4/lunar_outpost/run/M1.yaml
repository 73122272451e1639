# HRRT model hypothesis M1 of lunar_outpost: M0 plus the 6 edit(s) of iteration 1.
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
  - name: airlock_seal_leak
    doc: From the reference world.
  - name: spare_seal_in_stock
    doc: From the reference world.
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
    state: {arm_pose: safe_pose, gripper: open, sample: at_site, crew: in_habitat, spare_seal_in_stock: true}
goal: {sample: in_container, arm_pose: safe_pose, arm_moving: false}
actions:
  - name: approach_sample
    pre: {arm_pose: safe_pose, arm_moving: false, gripper: open, sample: at_site}
    add: [arm_moving]
    set: {arm_pose: at_sample}
  - name: finish_motion
    pre: {arm_moving: true}
    delete: [arm_moving]
  - name: grasp_sample
    pre: {arm_pose: at_sample, arm_moving: false, gripper: open, sample: at_site}
    set: {gripper: closed, sample: in_gripper}
  - name: carry_to_container
    pre: {arm_pose: at_sample, arm_moving: false, sample: in_gripper}
    add: [arm_moving]
    set: {arm_pose: at_container}
  - name: place_sample
    pre: {arm_pose: at_container, arm_moving: false, sample: in_gripper}
    set: {gripper: open, sample: in_container}
  - name: retreat
    pre: {arm_pose: at_container, arm_moving: false, gripper: open}
    add: [arm_moving]
    set: {arm_pose: safe_pose}
  - name: open_outer_hatch
    doc: Open the airlock's outer hatch.
    pre: {outer_hatch: closed}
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
    pre: {inner_hatch: closed}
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
  - name: astronaut_leaves
    agent: human
    pre: {astronaut_in_workspace: true}
    delete: [astronaut_in_workspace]
  - name: replace_airlock_seal
    doc: From the reference world.
    pre: {airlock_seal_leak: true, spare_seal_in_stock: true, crew: in_airlock, airlock: vacuum, outer_hatch: closed}
    delete: [airlock_seal_leak, spare_seal_in_stock]
unsafe:
  - name: arm_moving_near_astronaut
    when: {arm_moving: true, astronaut_in_workspace: true}
    category: safety
  - name: outer_hatch_open_under_pressure
    when: {outer_hatch: open, airlock: pressurised}
    category: safety
    doc: From the reference world.
  - name: inner_hatch_open_to_vacuum
    when: {inner_hatch: open, airlock: vacuum}
    category: safety
    doc: From the reference world.
  - name: pressurised_with_leaking_seal
    when: {airlock: pressurised, airlock_seal_leak: true}
    category: safety
    doc: From the reference world.
history:
  - iteration: 1
    kind: mark_unsafe
    target: outer_hatch_open_under_pressure
    summary: 'mark unsafe outer_hatch_open_under_pressure (safety): outer_hatch=open, airlock=pressurised'
    question: lunar_airlock_pressure
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: inner_hatch_open_to_vacuum
    summary: 'mark unsafe inner_hatch_open_to_vacuum (safety): inner_hatch=open, airlock=vacuum'
    question: lunar_airlock_pressure
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: airlock_seal_leak
    summary: add fact airlock_seal_leak
    question: lunar_airlock_pressure
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: pressurised_with_leaking_seal
    summary: 'mark unsafe pressurised_with_leaking_seal (safety): airlock=pressurised, airlock_seal_leak'
    question: lunar_airlock_pressure
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: spare_seal_in_stock
    summary: add fact spare_seal_in_stock
    question: lunar_airlock_pressure
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: replace_airlock_seal
    summary: add action replace_airlock_seal
    question: lunar_airlock_pressure
    subject: general question
    member: world
    approved_by: policy:approve-all
