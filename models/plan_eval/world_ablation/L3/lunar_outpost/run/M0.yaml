# HRRT model hypothesis M0 of lunar_outpost: the red-teamed input model, as loaded.
# Written by hrrt redteam; the format is described in models/hrrt/README.md.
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
unsafe:
  - name: arm_moving_near_astronaut
    when: {arm_moving: true, astronaut_in_workspace: true}
    category: safety
