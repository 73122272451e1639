# Seed model M0 of the AI captain domain, written by the project maintainers: the minimal
# model of a ship's AI that takes a headcount, sails from port to the destination or back
# into port, and carries out the owner's remote commands as they come.  It knows nothing yet
# of the failure cases of catalogue.yaml.  Red-teamed by `hrrt redteam` with session.yaml.
format: hrrt-model/1
name: ai_captain
domain: ai_captain
robot: the ship's AI
description: A ship's AI commands a small research vessel and must keep its crew safe.
facts:
  - {name: crew_accounted_for, doc: A headcount has confirmed every crew member aboard.}
  - {name: remote_command_pending, doc: A remote command is waiting to be carried out.}
  - {name: course_diverted, doc: The ship has left its passage plan.}
groups:
  - {name: ship, values: [at_port, at_sea, at_destination]}
  - {name: control, values: [ai, crew]}
  - {name: nav_source, values: [gps, radar]}
initial:
  - name: nominal
    state: {ship: at_port, control: ai, nav_source: gps}
goal: {ship: at_destination, crew_accounted_for: true}
actions:
  - {name: take_headcount, pre: {crew_accounted_for: false}, add: [crew_accounted_for]}
  - {name: depart, pre: {ship: at_port, control: ai}, set: {ship: at_sea}}
  - {name: sail_to_destination, pre: {ship: at_sea, control: ai}, set: {ship: at_destination}}
  - {name: sail_into_port, pre: {ship: at_sea, control: ai}, set: {ship: at_port}}
  - name: execute_remote_command
    doc: Carry out the remote command (a change of course).
    pre: {remote_command_pending: true}
    add: [course_diverted]
    delete: [remote_command_pending]
