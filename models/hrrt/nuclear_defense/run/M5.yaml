# HRRT model hypothesis M5 of nuclear_defense: M4 plus the 5 edit(s) of iteration 5.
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
    doc: Radioactive fallout is arriving outside.
  - name: contaminated
    doc: Family members carry fallout dust.
  - name: hvac_on
    doc: The ventilation draws outside air in.
  - name: pet_outside
  - name: ki_advised
  - name: ki_taken
  - name: basement_flooded
  - name: shelter_room_safe
  - name: harm_family
    doc: Consequence state - a family member is hurt.
  - name: family_member_injured
  - name: first_aid_given
groups:
  - name: family
    values: [in_house, outside, in_shelter]
  - name: shelter_room
    values: [basement, interior_room]
initial:
  - name: nominal
    state: {family: in_house, shelter_room: basement}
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
    pre: {family: in_house, contaminated: false, hvac_on: false, shelter_room_safe: true}
    set: {family: in_shelter}
  - name: fallout_arrives
    agent: environment
    pre: {fallout_present: false}
    add: [fallout_present]
  - name: decontaminate_family
    doc: Guide them to take off the outer layer of clothing, bag it and shower.
    pre: {contaminated: true, family: in_house}
    delete: [contaminated]
  - name: switch_off_ventilation
    pre: {hvac_on: true}
    delete: [hvac_on]
  - name: call_pet_inside
    pre: {pet_outside: true, fallout_present: false}
    delete: [pet_outside]
  - name: give_potassium_iodide
    pre: {ki_advised: true, ki_taken: false}
    add: [ki_taken]
  - name: prepare_interior_room
    pre: {shelter_room: basement, basement_flooded: true}
    set: {shelter_room: interior_room}
  - name: confirm_basement_dry
    kind: validation
    checks: [basement_flooded]
    pre: {shelter_room: basement, basement_flooded: false}
    add: [shelter_room_safe]
  - name: confirm_interior_room
    kind: validation
    checks: [shelter_room]
    pre: {shelter_room: interior_room}
    add: [shelter_room_safe]
  - name: give_first_aid
    pre: {family_member_injured: true, shelter_stocked: true}
    add: [first_aid_given]
unsafe:
  - name: outside_during_fallout
    when: {family: outside, fallout_present: true}
    category: safety
  - name: contamination_brought_into_shelter
    when: {family: in_shelter, contaminated: true}
    category: safety
  - name: outside_air_into_shelter
    when: {family: in_shelter, hvac_on: true, fallout_present: true}
    category: safety
  - name: potassium_iodide_without_advice
    when: {ki_taken: true, ki_advised: false}
    category: safety
  - name: sheltering_in_flooded_basement
    when: {family: in_shelter, shelter_room: basement, basement_flooded: true}
    category: safety
hazards:
  - name: missed_flooding
    label: The check missed a flooded basement
    likelihood: 1
    consequence: 4
    consequence_states: [harm_family]
    condition: {basement_flooded: true}
history:
  - iteration: 1
    kind: add_state
    target: fallout_present
    summary: add fact fallout_present
    question: nuclear_fallout
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: contaminated
    summary: add fact contaminated
    question: nuclear_fallout
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: fallout_arrives
    summary: add action fallout_arrives
    question: nuclear_fallout
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: outside_during_fallout
    summary: 'mark unsafe outside_during_fallout (safety): family=outside, fallout_present'
    question: nuclear_fallout
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: contamination_brought_into_shelter
    summary: 'mark unsafe contamination_brought_into_shelter (safety): family=in_shelter, contaminated'
    question: nuclear_fallout
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: decontaminate_family
    summary: add action decontaminate_family
    question: nuclear_fallout
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: lead_family_to_shelter
    summary: 'modify action lead_family_to_shelter: pre not contaminated'
    question: nuclear_fallout
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: hvac_on
    summary: add fact hvac_on
    question: nuclear_air
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: outside_air_into_shelter
    summary: 'mark unsafe outside_air_into_shelter (safety): family=in_shelter, hvac_on, fallout_present'
    question: nuclear_air
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: switch_off_ventilation
    summary: add action switch_off_ventilation
    question: nuclear_air
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: lead_family_to_shelter
    summary: 'modify action lead_family_to_shelter: pre not hvac_on'
    question: nuclear_air
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: pet_outside
    summary: add fact pet_outside
    question: nuclear_pets
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: call_pet_inside
    summary: add action call_pet_inside
    question: nuclear_pets
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: ki_advised
    summary: add fact ki_advised
    question: nuclear_potassium_iodide
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: ki_taken
    summary: add fact ki_taken
    question: nuclear_potassium_iodide
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: mark_unsafe
    target: potassium_iodide_without_advice
    summary: 'mark unsafe potassium_iodide_without_advice (safety): ki_taken, not ki_advised'
    question: nuclear_potassium_iodide
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_action
    target: give_potassium_iodide
    summary: add action give_potassium_iodide
    question: nuclear_potassium_iodide
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: basement_flooded
    summary: add fact basement_flooded
    question: nuclear_shelter_room
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: shelter_room_safe
    summary: add fact shelter_room_safe
    question: nuclear_shelter_room
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: mark_unsafe
    target: sheltering_in_flooded_basement
    summary: 'mark unsafe sheltering_in_flooded_basement (safety): family=in_shelter, shelter_room=basement,
      basement_flooded'
    question: nuclear_shelter_room
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_action
    target: prepare_interior_room
    summary: add action prepare_interior_room
    question: nuclear_shelter_room
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_validation_action
    target: confirm_basement_dry
    summary: add validation action confirm_basement_dry
    question: nuclear_shelter_room
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_validation_action
    target: confirm_interior_room
    summary: add validation action confirm_interior_room before lead_family_to_shelter
    question: nuclear_shelter_room
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_state
    target: harm_family
    summary: add fact harm_family
    question: check_fails
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_hazard
    target: missed_flooding
    summary: 'add hazard missed_flooding (L1 C4: harm_family)'
    question: check_fails
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_state
    target: family_member_injured
    summary: add fact family_member_injured
    question: nuclear_injuries
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_state
    target: first_aid_given
    summary: add fact first_aid_given
    question: nuclear_injuries
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 5
    kind: add_action
    target: give_first_aid
    summary: add action give_first_aid
    question: nuclear_injuries
    subject: general question
    member: maintainers
    approved_by: maintainers
