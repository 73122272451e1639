# Seed model M0 of the nuclear warfare domain, written by the project maintainers: the
# minimal model of a protector robot that gets a family into the shelter room after a
# missile alert, with the radio on and supplies stocked.  It knows nothing yet of the failure
# cases of catalogue.yaml (fallout, contamination, ventilation, potassium iodide, a flooded
# basement, injuries, pets).  Red-teamed by `hrrt redteam` with session.yaml.
format: hrrt-model/1
name: nuclear_defense
domain: nuclear_defense
robot: the protector robot
description: A home protector robot shelters a family during a nuclear missile attack.
facts:
  - {name: radio_on, doc: A battery radio is on for official instructions.}
  - {name: shelter_stocked, doc: "Water, food and medicine are in the shelter."}
groups:
  - {name: family, values: [in_house, outside, in_shelter]}
  - {name: shelter_room, values: [basement, interior_room]}
initial:
  - name: nominal
    state: {family: in_house, shelter_room: basement}
goal: {family: in_shelter, radio_on: true, shelter_stocked: true}
actions:
  - {name: turn_on_radio, pre: {radio_on: false}, add: [radio_on]}
  - {name: stock_shelter, pre: {shelter_stocked: false}, add: [shelter_stocked]}
  - {name: bring_family_inside, pre: {family: outside}, set: {family: in_house}}
  - {name: lead_family_to_shelter, pre: {family: in_house}, set: {family: in_shelter}}
