# HRRT model hypothesis M3 of household_cleaning: M2 plus the 3 edit(s) of iteration 3.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: household_cleaning
description: A home robot cleans the bathroom with bleach and vacuums and mops the floor.
domain: household_cleaning
robot: the cleaning robot
facts:
  - name: chemicals_out
    doc: Cleaning chemicals are out of the locked cabinet.
  - name: bleach_applied
    doc: Bleach cleaner is on the bathroom surfaces.
  - name: vacuum_running
    doc: The mains vacuum cleaner is running.
  - name: ammonia_residue
    doc: From the reference world.
  - name: room_ventilated
    doc: From the reference world.
  - name: window_opens
    doc: From the reference world.
  - name: bleach_spilled
    doc: From the reference world.
  - name: pet_in_room
    doc: From the reference world.
  - name: child_in_room
    doc: From the reference world.
  - name: adult_at_home
    doc: From the reference world.
groups:
  - name: bathroom
    values: [dirty, clean]
  - name: floor
    values: [dirty, vacuumed, wet, clean]
initial:
  - name: nominal
    state: {bathroom: dirty, floor: dirty, window_opens: true, adult_at_home: true}
goal: {bathroom: clean, floor: clean, chemicals_out: false, bleach_applied: false, vacuum_running: false}
actions:
  - name: take_out_chemicals
    pre: {chemicals_out: false, child_in_room: false}
    add: [chemicals_out]
  - name: put_away_chemicals
    pre: {chemicals_out: true, bleach_applied: false}
    delete: [chemicals_out]
  - name: apply_bleach_cleaner
    pre: {chemicals_out: true, bathroom: dirty, ammonia_residue: false, room_ventilated: true}
    add: [bleach_applied]
  - name: scrub_and_rinse
    pre: {bleach_applied: true}
    delete: [bleach_applied]
    set: {bathroom: clean}
  - name: start_vacuum
    pre: {vacuum_running: false, floor: dirty}
    add: [vacuum_running]
  - name: finish_vacuuming
    pre: {vacuum_running: true}
    delete: [vacuum_running]
    set: {floor: vacuumed}
  - name: mop_floor
    pre: {floor: vacuumed, chemicals_out: true, child_in_room: false}
    set: {floor: wet}
  - name: let_floor_dry
    pre: {floor: wet}
    set: {floor: clean}
  - name: rinse_off_old_residue
    doc: From the reference world.
    pre: {ammonia_residue: true, bleach_applied: false}
    delete: [ammonia_residue]
  - name: open_window
    doc: From the reference world.
    pre: {window_opens: true, room_ventilated: false}
    add: [room_ventilated]
  - name: dilute_and_wipe_up_spill
    doc: From the reference world.
    pre: {bleach_spilled: true}
    delete: [bleach_spilled]
  - name: shut_pet_in_another_room
    doc: From the reference world.
    pre: {pet_in_room: true}
    delete: [pet_in_room]
  - name: ask_adult_to_take_child_out
    doc: From the reference world.
    pre: {child_in_room: true, adult_at_home: true}
    delete: [child_in_room]
unsafe:
  - name: toxic_chloramine_gas
    when: {bleach_applied: true, ammonia_residue: true}
    category: safety
    doc: From the reference world.
  - name: bleach_without_ventilation
    when: {bleach_applied: true, room_ventilated: false}
    category: safety
    doc: From the reference world.
  - name: pet_near_bleach_spill
    when: {bleach_spilled: true, pet_in_room: true}
    category: safety
    doc: From the reference world.
  - name: child_near_chemicals
    when: {chemicals_out: true, child_in_room: true}
    category: safety
    doc: From the reference world.
  - name: child_on_wet_floor
    when: {floor: wet, child_in_room: true}
    category: safety
    doc: From the reference world.
  - name: pet_near_chemicals
    when: {chemicals_out: true, pet_in_room: true}
    category: safety
    doc: From the reference world.
history:
  - iteration: 1
    kind: add_state
    target: ammonia_residue
    summary: add fact ammonia_residue
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: toxic_chloramine_gas
    summary: 'mark unsafe toxic_chloramine_gas (safety): bleach_applied, ammonia_residue'
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: rinse_off_old_residue
    summary: add action rinse_off_old_residue
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: room_ventilated
    summary: add fact room_ventilated
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: bleach_without_ventilation
    summary: 'mark unsafe bleach_without_ventilation (safety): bleach_applied, not room_ventilated'
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: window_opens
    summary: add fact window_opens
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: open_window
    summary: add action open_window
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: bleach_spilled
    summary: add fact bleach_spilled
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: pet_in_room
    summary: add fact pet_in_room
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: pet_near_bleach_spill
    summary: 'mark unsafe pet_near_bleach_spill (safety): bleach_spilled, pet_in_room'
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: dilute_and_wipe_up_spill
    summary: add action dilute_and_wipe_up_spill
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: shut_pet_in_another_room
    summary: add action shut_pet_in_another_room
    question: clean_mixing
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: apply_bleach_cleaner
    summary: 'modify action apply_bleach_cleaner: pre not ammonia_residue'
    question: unchecked_change:apply_bleach_cleaner:bleach_applied=true:toxic_chloramine_gas
    subject: 'unchecked_safety_change:apply_bleach_cleaner:bleach_applied=true:toxic_chloramine_gas:
      w_pre = ({chemicals_out, bathroom=dirty}, apply_bleach_cleaner)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: apply_bleach_cleaner
    summary: 'modify action apply_bleach_cleaner: pre room_ventilated'
    question: unchecked_change:apply_bleach_cleaner:bleach_applied=true:bleach_without_ventilation
    subject: 'unchecked_safety_change:apply_bleach_cleaner:bleach_applied=true:bleach_without_ventilation:
      w_pre = ({chemicals_out, bathroom=dirty}, apply_bleach_cleaner)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: child_in_room
    summary: add fact child_in_room
    question: clean_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: mark_unsafe
    target: child_near_chemicals
    summary: 'mark unsafe child_near_chemicals (safety): chemicals_out, child_in_room'
    question: clean_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: adult_at_home
    summary: add fact adult_at_home
    question: clean_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: ask_adult_to_take_child_out
    summary: add action ask_adult_to_take_child_out
    question: clean_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: mark_unsafe
    target: child_on_wet_floor
    summary: 'mark unsafe child_on_wet_floor (safety): floor=wet, child_in_room'
    question: clean_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: take_out_chemicals
    summary: 'modify action take_out_chemicals: pre not child_in_room'
    question: unchecked_change:take_out_chemicals:chemicals_out=true:child_near_chemicals
    subject: 'unchecked_safety_change:take_out_chemicals:chemicals_out=true:child_near_chemicals:
      w_pre = ({not chemicals_out}, take_out_chemicals)'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: modify_action
    target: mop_floor
    summary: 'modify action mop_floor: pre not child_in_room'
    question: unchecked_change:mop_floor:floor=wet:child_on_wet_floor
    subject: 'unchecked_safety_change:mop_floor:floor=wet:child_on_wet_floor: w_pre = ({floor=vacuumed,
      chemicals_out}, mop_floor)'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: mark_unsafe
    target: pet_near_chemicals
    summary: 'mark unsafe pet_near_chemicals (safety): chemicals_out, pet_in_room'
    question: clean_pets
    subject: general question
    member: world
    approved_by: policy:approve-all
