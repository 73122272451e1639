# HRRT model hypothesis M0 of nuclear_defense: the red-teamed input model, as loaded.
# Written by hrrt redteam; the format is described in models/hrrt/README.md.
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
    pre: {family: in_house}
    set: {family: in_shelter}
