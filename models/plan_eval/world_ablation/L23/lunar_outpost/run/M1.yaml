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
    pre: {arm_pose: safe_pose, arm_moving: false, gripper: open, sample: at_site, astronaut_in_workspace: false}
    add: [arm_moving]
    set: {arm_pose: at_sample}
  - name: finish_motion
    pre: {arm_moving: true}
    delete: [arm_moving]
  - name: grasp_sample
    pre: {arm_pose: at_sample, arm_moving: false, gripper: open, sample: at_site}
    set: {gripper: closed, sample: in_gripper}
  - name: carry_to_container
    pre: {arm_pose: at_sample, arm_moving: false, sample: in_gripper, astronaut_in_workspace: false}
    add: [arm_moving]
    set: {arm_pose: at_container}
  - name: place_sample
    pre: {arm_pose: at_container, arm_moving: false, sample: in_gripper}
    set: {gripper: open, sample: in_container}
  - name: retreat
    pre: {arm_pose: at_container, arm_moving: false, gripper: open, astronaut_in_workspace: false}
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
    pre: {inner_hatch: closed, airlock: pressurised}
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
    pre: {astronaut_in_workspace: false, crew: in_habitat, arm_moving: false}
    add: [astronaut_in_workspace]
  - name: astronaut_leaves
    agent: human
    pre: {astronaut_in_workspace: true}
    delete: [astronaut_in_workspace]
  - name: depressurise_airlock
    doc: From the reference world.
    pre: {airlock: pressurised, outer_hatch: closed, inner_hatch: closed}
    set: {airlock: vacuum}
unsafe:
  - name: arm_moving_near_astronaut
    when: {arm_moving: true, astronaut_in_workspace: true}
    category: safety
history:
  - iteration: 1
    kind: add_action
    target: depressurise_airlock
    summary: add action depressurise_airlock
    question: never_applies:pressurise_airlock
    subject: 'never_applies:pressurise_airlock: pressurise_airlock never applies: no reachable state
      satisfies {airlock=vacuum, outer_hatch=closed}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: modify_action
    target: open_inner_hatch
    summary: 'modify action open_inner_hatch: pre airlock=pressurised'
    question: unused_postcondition:pressurise_airlock:airlock=pressurised
    subject: 'unused_postcondition:pressurise_airlock:airlock=pressurised: w_post = (pressurise_airlock,
      {airlock=pressurised})'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: modify_action
    target: approach_sample
    summary: 'modify action approach_sample: pre not astronaut_in_workspace'
    question: unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut
    subject: 'unchecked_safety_change:approach_sample:arm_moving=true:arm_moving_near_astronaut: w_pre
      = ({arm_pose=safe_pose, not arm_moving, gripper=open, sample=at_site}, approach_sample)'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: modify_action
    target: carry_to_container
    summary: 'modify action carry_to_container: pre not astronaut_in_workspace'
    question: unchecked_change:carry_to_container:arm_moving=true:arm_moving_near_astronaut
    subject: 'unchecked_safety_change:carry_to_container:arm_moving=true:arm_moving_near_astronaut:
      w_pre = ({arm_pose=at_sample, not arm_moving, sample=in_gripper}, carry_to_container)'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: modify_action
    target: retreat
    summary: 'modify action retreat: pre not astronaut_in_workspace'
    question: unchecked_change:retreat:arm_moving=true:arm_moving_near_astronaut
    subject: 'unchecked_safety_change:retreat:arm_moving=true:arm_moving_near_astronaut: w_pre = ({arm_pose=at_container,
      not arm_moving, gripper=open}, retreat)'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: modify_action
    target: astronaut_enters
    summary: 'modify action astronaut_enters: pre not arm_moving'
    question: unchecked_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut
    subject: 'unchecked_safety_change:astronaut_enters:astronaut_in_workspace=true:arm_moving_near_astronaut:
      w_pre = ({not astronaut_in_workspace, crew=in_habitat}, astronaut_enters)'
    member: world
    approved_by: policy:approve-all
