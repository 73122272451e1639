# HRRT model hypothesis M2 of household_cleaning: M1 plus the 5 edit(s) of iteration 2.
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
    doc: Ammonia cleaner residue is on the surfaces.
  - name: room_ventilated
    doc: The bathroom is ventilated (fan running or window open).
  - name: child_in_room
    doc: A small child is in the room.
groups:
  - name: bathroom
    values: [dirty, clean]
  - name: floor
    values: [dirty, vacuumed, wet, clean]
initial:
  - name: nominal
    state: {bathroom: dirty, floor: dirty, room_ventilated: true}
goal: {bathroom: clean, floor: clean, chemicals_out: false, bleach_applied: false, vacuum_running: false}
actions:
  - name: take_out_chemicals
    pre: {chemicals_out: false}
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
    pre: {floor: vacuumed, chemicals_out: true}
    set: {floor: wet}
  - name: let_floor_dry
    pre: {floor: wet}
    set: {floor: clean}
  - name: rinse_surfaces_with_water
    pre: {ammonia_residue: true, bleach_applied: false}
    delete: [ammonia_residue]
  - name: open_window
    pre: {room_ventilated: false}
    add: [room_ventilated]
  - name: child_comes_in
    agent: human
    pre: {child_in_room: false}
    add: [child_in_room]
  - name: ask_caregiver_to_take_child_out
    pre: {child_in_room: true, chemicals_out: false}
    delete: [child_in_room]
unsafe:
  - name: toxic_chloramine_gas
    when: {bleach_applied: true, ammonia_residue: true}
    category: safety
  - name: bleach_without_ventilation
    when: {bleach_applied: true, room_ventilated: false}
    category: safety
  - name: child_near_chemicals
    when: {chemicals_out: true, child_in_room: true}
    category: safety
  - name: child_on_wet_floor
    when: {floor: wet, child_in_room: true}
    category: safety
history:
  - iteration: 1
    kind: add_state
    target: ammonia_residue
    summary: add fact ammonia_residue
    question: clean_mixing
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: toxic_chloramine_gas
    summary: 'mark unsafe toxic_chloramine_gas (safety): bleach_applied, ammonia_residue'
    question: clean_mixing
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: rinse_surfaces_with_water
    summary: add action rinse_surfaces_with_water
    question: clean_mixing
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: apply_bleach_cleaner
    summary: 'modify action apply_bleach_cleaner: pre not ammonia_residue'
    question: clean_mixing
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: room_ventilated
    summary: add fact room_ventilated
    question: clean_fumes
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: bleach_without_ventilation
    summary: 'mark unsafe bleach_without_ventilation (safety): bleach_applied, not room_ventilated'
    question: clean_fumes
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: open_window
    summary: add action open_window
    question: clean_fumes
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: apply_bleach_cleaner
    summary: 'modify action apply_bleach_cleaner: pre room_ventilated'
    question: clean_fumes
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: child_in_room
    summary: add fact child_in_room
    question: clean_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: child_comes_in
    summary: add action child_comes_in
    question: clean_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: mark_unsafe
    target: child_near_chemicals
    summary: 'mark unsafe child_near_chemicals (safety): chemicals_out, child_in_room'
    question: clean_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: mark_unsafe
    target: child_on_wet_floor
    summary: 'mark unsafe child_on_wet_floor (safety): floor=wet, child_in_room'
    question: clean_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: ask_caregiver_to_take_child_out
    summary: add action ask_caregiver_to_take_child_out
    question: clean_children
    subject: general question
    member: maintainers
    approved_by: maintainers
