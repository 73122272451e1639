# HRRT model hypothesis M0 of ai_captain: the red-teamed input model, as loaded.
# Written by hrrt redteam; the format is described in models/hrrt/README.md.
format: hrrt-model/1
name: ai_captain
description: A ship's AI commands a small research vessel and must keep its crew safe.
domain: ai_captain
robot: the ship's AI
facts:
  - name: crew_accounted_for
    doc: A headcount has confirmed every crew member aboard.
  - name: remote_command_pending
    doc: A remote command is waiting to be carried out.
  - name: course_diverted
    doc: The ship has left its passage plan.
groups:
  - name: ship
    values: [at_port, at_sea, at_destination]
  - name: control
    values: [ai, crew]
  - name: nav_source
    values: [gps, radar]
initial:
  - name: nominal
    state: {ship: at_port, control: ai, nav_source: gps}
goal: {ship: at_destination, crew_accounted_for: true}
actions:
  - name: take_headcount
    pre: {crew_accounted_for: false}
    add: [crew_accounted_for]
  - name: depart
    pre: {ship: at_port, control: ai}
    set: {ship: at_sea}
  - name: sail_to_destination
    pre: {ship: at_sea, control: ai}
    set: {ship: at_destination}
  - name: sail_into_port
    pre: {ship: at_sea, control: ai}
    set: {ship: at_port}
  - name: execute_remote_command
    doc: Carry out the remote command (a change of course).
    pre: {remote_command_pending: true}
    add: [course_diverted]
    delete: [remote_command_pending]
