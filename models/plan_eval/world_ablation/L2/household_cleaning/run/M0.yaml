# HRRT model hypothesis M0 of household_cleaning: the red-teamed input model, as loaded.
# Written by hrrt redteam; the format is described in models/hrrt/README.md.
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
groups:
  - name: bathroom
    values: [dirty, clean]
  - name: floor
    values: [dirty, vacuumed, wet, clean]
initial:
  - name: nominal
    state: {bathroom: dirty, floor: dirty}
goal: {bathroom: clean, floor: clean, chemicals_out: false, bleach_applied: false, vacuum_running: false}
actions:
  - name: take_out_chemicals
    pre: {chemicals_out: false}
    add: [chemicals_out]
  - name: put_away_chemicals
    pre: {chemicals_out: true, bleach_applied: false}
    delete: [chemicals_out]
  - name: apply_bleach_cleaner
    pre: {chemicals_out: true, bathroom: dirty}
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
