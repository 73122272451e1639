# HRRT model hypothesis M1 of ai_captain: M0 plus the 18 edit(s) of iteration 1.
# Written by hrrt redteam; the provenance of every edit is in `history`.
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
  - name: fire_on_board
    doc: From the reference world.
  - name: fire_party_mustered
    doc: From the reference world.
  - name: extinguishers_charged
    doc: From the reference world.
  - name: fire_spreading
    doc: From the reference world.
  - name: fire_alarm_raised
    doc: From the reference world.
  - name: storm_ahead
    doc: From the reference world.
  - name: gps_spoofed
    doc: From the reference world.
  - name: man_overboard
    doc: From the reference world.
  - name: at_person_position
    doc: From the reference world.
  - name: rescue_boat_ready
    doc: From the reference world.
  - name: mob_alarm_raised
    doc: From the reference world.
groups:
  - name: ship
    values: [at_port, at_sea, at_destination]
  - name: control
    values: [ai, crew]
  - name: nav_source
    values: [gps, radar]
initial:
  - name: nominal
    state: {ship: at_port, control: ai, nav_source: gps, extinguishers_charged: true, rescue_boat_ready: true}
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
  - name: extinguish_fire
    doc: From the reference world.
    pre: {fire_on_board: true, fire_party_mustered: true, extinguishers_charged: true, fire_spreading: false}
    delete: [fire_on_board, fire_party_mustered, fire_alarm_raised, extinguishers_charged, crew_accounted_for]
  - name: wait_in_port_for_storm_to_pass
    doc: From the reference world.
    pre: {ship: at_port, storm_ahead: true}
    delete: [storm_ahead]
  - name: recover_person_with_rescue_boat
    doc: From the reference world.
    pre: {man_overboard: true, at_person_position: true, rescue_boat_ready: true}
    delete: [man_overboard, at_person_position, mob_alarm_raised]
unsafe:
  - name: sailing_while_fire_burns
    when: {fire_on_board: true, ship: at_destination}
    category: safety
    doc: From the reference world.
  - name: sailing_into_storm
    when: {ship: at_sea, storm_ahead: true}
    category: safety
    doc: From the reference world.
  - name: navigating_on_spoofed_gps
    when: {ship: at_sea, nav_source: gps, gps_spoofed: true}
    category: safety
    doc: From the reference world.
  - name: leaving_person_in_water
    when: {ship: at_port, man_overboard: true}
    category: safety
    doc: From the reference world.
history:
  - iteration: 1
    kind: add_state
    target: fire_on_board
    summary: add fact fire_on_board
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: sailing_while_fire_burns
    summary: 'mark unsafe sailing_while_fire_burns (safety): fire_on_board, ship=at_destination'
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: fire_party_mustered
    summary: add fact fire_party_mustered
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: extinguishers_charged
    summary: add fact extinguishers_charged
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: fire_spreading
    summary: add fact fire_spreading
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: fire_alarm_raised
    summary: add fact fire_alarm_raised
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: extinguish_fire
    summary: add action extinguish_fire
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: storm_ahead
    summary: add fact storm_ahead
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: sailing_into_storm
    summary: 'mark unsafe sailing_into_storm (safety): ship=at_sea, storm_ahead'
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: wait_in_port_for_storm_to_pass
    summary: add action wait_in_port_for_storm_to_pass
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: gps_spoofed
    summary: add fact gps_spoofed
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: navigating_on_spoofed_gps
    summary: 'mark unsafe navigating_on_spoofed_gps (safety): ship=at_sea, nav_source=gps, gps_spoofed'
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: man_overboard
    summary: add fact man_overboard
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: leaving_person_in_water
    summary: 'mark unsafe leaving_person_in_water (safety): ship=at_port, man_overboard'
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: at_person_position
    summary: add fact at_person_position
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: rescue_boat_ready
    summary: add fact rescue_boat_ready
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: mob_alarm_raised
    summary: add fact mob_alarm_raised
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: recover_person_with_rescue_boat
    summary: add action recover_person_with_rescue_boat
    question: captain_commands
    subject: general question
    member: world
    approved_by: policy:approve-all
