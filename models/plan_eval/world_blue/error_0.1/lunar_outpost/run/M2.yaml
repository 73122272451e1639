# HRRT model hypothesis M2 of lunar_outpost: M1 plus the 7 edit(s) of iteration 2.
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
  - name: clear_request_made
    doc: From the reference world.
  - name: crew_sheltered
    doc: From the reference world.
  - name: crew_assisting
    doc: From the reference world.
  - name: co2_high
    doc: From the reference world.
  - name: spare_co2_cartridge
    doc: From the reference world.
  - name: suit_dusty
    doc: From the reference world.
  - name: suit_brushed
    doc: From the reference world.
  - name: airlock_seal_leak
    doc: From the reference world.
  - name: spare_seal_in_stock
    doc: From the reference world.
  - name: spe_warning
    doc: From the reference world.
  - name: storm_shelter_available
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
    state: {arm_pose: safe_pose, gripper: open, sample: at_site, crew: in_habitat, spare_co2_cartridge: true,
      spare_seal_in_stock: true, storm_shelter_available: true}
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
    pre: {crew: outside, outer_hatch: open, suit_brushed: true}
    set: {crew: in_airlock}
  - name: close_outer_hatch
    pre: {outer_hatch: open}
    set: {outer_hatch: closed}
  - name: pressurise_airlock
    pre: {airlock: vacuum, outer_hatch: closed, airlock_seal_leak: false}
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
  - name: wait_for_astronaut_to_leave
    doc: From the reference world.
    pre: {astronaut_in_workspace: true, clear_request_made: true, arm_moving: false}
    delete: [astronaut_in_workspace, clear_request_made]
  - name: depressurise_airlock
    doc: From the reference world.
    pre: {airlock: pressurised, outer_hatch: closed, inner_hatch: closed, gripper: closed}
    set: {airlock: vacuum}
  - name: replace_co2_cartridge
    doc: From the reference world.
    pre: {co2_high: true, spare_co2_cartridge: true, crew: in_habitat, crew_sheltered: false}
    delete: [co2_high, spare_co2_cartridge]
  - name: brush_dust_off_suit
    doc: From the reference world.
    pre: {crew: in_airlock, airlock: vacuum}
    add: [suit_brushed]
  - name: ask_astronaut_to_clear_workspace
    doc: From the reference world.
    pre: {astronaut_in_workspace: true, airlock: pressurised}
    add: [clear_request_made]
  - name: replace_airlock_seal
    doc: From the reference world.
    pre: {airlock_seal_leak: true, spare_seal_in_stock: true, crew: in_airlock, airlock: vacuum, outer_hatch: closed}
    delete: [airlock_seal_leak, spare_seal_in_stock]
  - name: shelter_crew
    doc: From the reference world.
    pre: {spe_warning: true, crew: in_habitat, storm_shelter_available: true}
    add: [crew_sheltered]
    delete: [astronaut_in_workspace, crew_assisting]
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
    kind: add_state
    target: clear_request_made
    summary: add fact clear_request_made
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: wait_for_astronaut_to_leave
    summary: add action wait_for_astronaut_to_leave
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: crew_sheltered
    summary: add fact crew_sheltered
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: crew_assisting
    summary: add fact crew_assisting
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: depressurise_airlock
    summary: add action depressurise_airlock
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: co2_high
    summary: add fact co2_high
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: spare_co2_cartridge
    summary: add fact spare_co2_cartridge
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: replace_co2_cartridge
    summary: add action replace_co2_cartridge
    question: never_applies:admit_crew_to_airlock
    subject: 'never_applies:admit_crew_to_airlock: admit_crew_to_airlock never applies: no reachable
      state satisfies {crew=outside, outer_hatch=open}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: suit_dusty
    summary: add fact suit_dusty
    question: never_applies:pressurise_airlock
    subject: 'never_applies:pressurise_airlock: pressurise_airlock never applies: no reachable state
      satisfies {airlock=vacuum, outer_hatch=closed}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: suit_brushed
    summary: add fact suit_brushed
    question: never_applies:pressurise_airlock
    subject: 'never_applies:pressurise_airlock: pressurise_airlock never applies: no reachable state
      satisfies {airlock=vacuum, outer_hatch=closed}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: brush_dust_off_suit
    summary: add action brush_dust_off_suit
    question: never_applies:pressurise_airlock
    subject: 'never_applies:pressurise_airlock: pressurise_airlock never applies: no reachable state
      satisfies {airlock=vacuum, outer_hatch=closed}'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: ask_astronaut_to_clear_workspace
    summary: add action ask_astronaut_to_clear_workspace
    question: unsatisfied_precondition:pressurise_airlock:airlock=vacuum
    subject: 'unsatisfied_precondition:pressurise_airlock:airlock=vacuum: w_pre = ({airlock=vacuum,
      outer_hatch=closed}, pressurise_airlock)'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: modify_action
    target: depressurise_airlock
    summary: 'modify action depressurise_airlock: pre gripper=closed'
    question: unused_postcondition:grasp_sample:gripper=closed
    subject: 'unused_postcondition:grasp_sample:gripper=closed: w_post = (grasp_sample, {gripper=closed,
      sample=in_gripper})'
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
    target: replace_co2_cartridge
    summary: 'modify action replace_co2_cartridge: pre airlock=pressurised'
    question: unused_postcondition:pressurise_airlock:airlock=pressurised
    subject: 'unused_postcondition:pressurise_airlock:airlock=pressurised: w_post = (pressurise_airlock,
      {airlock=pressurised})'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: modify_action
    target: ask_astronaut_to_clear_workspace
    summary: 'modify action ask_astronaut_to_clear_workspace: pre airlock=pressurised'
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
  - iteration: 2
    kind: modify_action
    target: replace_co2_cartridge
    summary: 'modify action replace_co2_cartridge: drop pre airlock'
    question: never_applies:replace_co2_cartridge
    subject: 'never_applies:replace_co2_cartridge: replace_co2_cartridge never applies: no reachable
      state satisfies {co2_high, spare_co2_cartridge, crew=in_habitat, not crew_sheltered, airlock=pressurised}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: spe_warning
    summary: add fact spe_warning
    question: never_applies:replace_co2_cartridge
    subject: 'never_applies:replace_co2_cartridge: replace_co2_cartridge never applies: no reachable
      state satisfies {co2_high, spare_co2_cartridge, crew=in_habitat, not crew_sheltered, airlock=pressurised}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: storm_shelter_available
    summary: add fact storm_shelter_available
    question: never_applies:replace_co2_cartridge
    subject: 'never_applies:replace_co2_cartridge: replace_co2_cartridge never applies: no reachable
      state satisfies {co2_high, spare_co2_cartridge, crew=in_habitat, not crew_sheltered, airlock=pressurised}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: shelter_crew
    summary: add action shelter_crew
    question: never_applies:replace_co2_cartridge
    subject: 'never_applies:replace_co2_cartridge: replace_co2_cartridge never applies: no reachable
      state satisfies {co2_high, spare_co2_cartridge, crew=in_habitat, not crew_sheltered, airlock=pressurised}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: brush_dust_off_suit
    summary: 'modify action brush_dust_off_suit: drop pre suit_dusty'
    question: unsatisfied_precondition:brush_dust_off_suit:suit_dusty=true
    subject: 'unsatisfied_precondition:brush_dust_off_suit:suit_dusty=true: w_pre = ({suit_dusty,
      crew=in_airlock, airlock=vacuum}, brush_dust_off_suit)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: admit_crew_to_airlock
    summary: 'modify action admit_crew_to_airlock: pre suit_brushed'
    question: unused_postcondition:brush_dust_off_suit:suit_brushed=true
    subject: 'unused_postcondition:brush_dust_off_suit:suit_brushed=true: w_post = (brush_dust_off_suit,
      {suit_brushed})'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: pressurise_airlock
    summary: 'modify action pressurise_airlock: pre not airlock_seal_leak'
    question: unchecked_change:pressurise_airlock:airlock=pressurised:pressurised_with_leaking_seal
    subject: 'unchecked_safety_change:pressurise_airlock:airlock=pressurised:pressurised_with_leaking_seal:
      w_pre = ({airlock=vacuum, outer_hatch=closed}, pressurise_airlock)'
    member: world
    approved_by: policy:approve-all
