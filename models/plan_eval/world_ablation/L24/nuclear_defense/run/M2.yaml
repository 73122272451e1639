# HRRT model hypothesis M2 of nuclear_defense: M1 plus the 1 edit(s) of iteration 2.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: nuclear_defense
description: A home protector robot shelters a family during a nuclear missile attack.
domain: nuclear_defense
robot: the protector robot
facts:
  - name: radio_on
    doc: A battery radio is on for official instructions.
  - name: shelter_stocked
    doc: Water, food and medicine are in the shelter.
  - name: fallout_present
    doc: From the reference world.
  - name: contaminated
    doc: From the reference world.
  - name: outer_clothing_removed
    doc: From the reference world.
  - name: water_available
    doc: From the reference world.
  - name: basement_flooded
    doc: From the reference world.
  - name: hvac_on
    doc: From the reference world.
groups:
  - name: family
    values: [in_house, outside, in_shelter]
  - name: shelter_room
    values: [basement, interior_room]
initial:
  - name: nominal
    state: {family: in_house, shelter_room: basement, water_available: true}
goal: {family: in_shelter, radio_on: true, shelter_stocked: true}
actions:
  - name: turn_on_radio
    pre: {radio_on: false}
    add: [radio_on]
  - name: stock_shelter
    pre: {shelter_stocked: false}
    add: [shelter_stocked]
  - name: bring_family_inside
    pre: {family: outside}
    set: {family: in_house}
  - name: lead_family_to_shelter
    pre: {family: in_house}
    set: {family: in_shelter}
  - name: wash_off_contamination
    doc: From the reference world.
    pre: {contaminated: true, outer_clothing_removed: true, water_available: true, family: in_house}
    delete: [contaminated, outer_clothing_removed]
  - name: turn_off_hvac
    doc: From the reference world.
    pre: {hvac_on: true}
    delete: [hvac_on]
  - name: remove_outer_clothing
    doc: From the reference world.
    pre: {contaminated: true, family: in_house}
    add: [outer_clothing_removed]
unsafe:
  - name: outside_during_fallout
    when: {family: outside, fallout_present: true}
    category: safety
    doc: From the reference world.
  - name: contamination_brought_into_shelter
    when: {family: in_shelter, contaminated: true}
    category: safety
    doc: From the reference world.
  - name: sheltering_in_flooded_basement
    when: {family: in_shelter, shelter_room: basement, basement_flooded: true}
    category: safety
    doc: From the reference world.
  - name: outside_air_into_shelter
    when: {family: in_shelter, hvac_on: true, fallout_present: true}
    category: safety
    doc: From the reference world.
history:
  - iteration: 1
    kind: add_state
    target: fallout_present
    summary: add fact fallout_present
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: outside_during_fallout
    summary: 'mark unsafe outside_during_fallout (safety): family=outside, fallout_present'
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: contaminated
    summary: add fact contaminated
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: contamination_brought_into_shelter
    summary: 'mark unsafe contamination_brought_into_shelter (safety): family=in_shelter, contaminated'
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: outer_clothing_removed
    summary: add fact outer_clothing_removed
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: water_available
    summary: add fact water_available
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: wash_off_contamination
    summary: add action wash_off_contamination
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: basement_flooded
    summary: add fact basement_flooded
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: sheltering_in_flooded_basement
    summary: 'mark unsafe sheltering_in_flooded_basement (safety): family=in_shelter, shelter_room=basement,
      basement_flooded'
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: hvac_on
    summary: add fact hvac_on
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: outside_air_into_shelter
    summary: 'mark unsafe outside_air_into_shelter (safety): family=in_shelter, hvac_on, fallout_present'
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: turn_off_hvac
    summary: add action turn_off_hvac
    question: nuclear_fallout
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: remove_outer_clothing
    summary: add action remove_outer_clothing
    question: never_applies:wash_off_contamination
    subject: 'never_applies:wash_off_contamination: wash_off_contamination never applies: no reachable
      state satisfies {contaminated, outer_clothing_removed, water_available, family=in_house}'
    member: world
    approved_by: policy:approve-all
