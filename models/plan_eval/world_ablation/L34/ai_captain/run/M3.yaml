# HRRT model hypothesis M3 of ai_captain: M2 plus the 2 edit(s) of iteration 3.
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
    pre: {ship: at_port, control: ai, storm_ahead: false, gps_spoofed: false}
    set: {ship: at_sea}
  - name: sail_to_destination
    pre: {ship: at_sea, control: ai, fire_on_board: false}
    set: {ship: at_destination}
  - name: sail_into_port
    pre: {ship: at_sea, control: ai, man_overboard: false}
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
  - name: muster_fire_party
    doc: From the reference world.
    pre: {fire_alarm_raised: true}
    add: [fire_party_mustered]
    delete: [crew_accounted_for]
  - name: turn_back_to_person
    doc: From the reference world.
    pre: {mob_alarm_raised: true, ship: at_sea}
    add: [at_person_position]
  - name: raise_fire_alarm
    doc: From the reference world.
    pre: {fire_on_board: true}
    add: [fire_alarm_raised]
  - name: raise_man_overboard_alarm
    doc: From the reference world.
    pre: {man_overboard: true}
    add: [mob_alarm_raised]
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
  - iteration: 2
    kind: add_action
    target: muster_fire_party
    summary: add action muster_fire_party
    question: unsatisfied_precondition:extinguish_fire:fire_party_mustered=true
    subject: 'unsatisfied_precondition:extinguish_fire:fire_party_mustered=true: w_pre = ({fire_on_board,
      fire_party_mustered, extinguishers_charged, not fire_spreading}, extinguish_fire)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: turn_back_to_person
    summary: add action turn_back_to_person
    question: unsatisfied_precondition:recover_person_with_rescue_boat:at_person_position=true
    subject: 'unsatisfied_precondition:recover_person_with_rescue_boat:at_person_position=true: w_pre
      = ({man_overboard, at_person_position, rescue_boat_ready}, recover_person_with_rescue_boat)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: depart
    summary: 'modify action depart: pre not storm_ahead'
    question: unchecked_change:depart:ship=at_sea:sailing_into_storm
    subject: 'unchecked_safety_change:depart:ship=at_sea:sailing_into_storm: w_pre = ({ship=at_port,
      control=ai}, depart)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: depart
    summary: 'modify action depart: pre not gps_spoofed'
    question: unchecked_change:depart:ship=at_sea:navigating_on_spoofed_gps
    subject: 'unchecked_safety_change:depart:ship=at_sea:navigating_on_spoofed_gps: w_pre = ({ship=at_port,
      control=ai}, depart)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: sail_to_destination
    summary: 'modify action sail_to_destination: pre not fire_on_board'
    question: unchecked_change:sail_to_destination:ship=at_destination:sailing_while_fire_burns
    subject: 'unchecked_safety_change:sail_to_destination:ship=at_destination:sailing_while_fire_burns:
      w_pre = ({ship=at_sea, control=ai}, sail_to_destination)'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: modify_action
    target: sail_into_port
    summary: 'modify action sail_into_port: pre not man_overboard'
    question: unchecked_change:sail_into_port:ship=at_port:leaving_person_in_water
    subject: 'unchecked_safety_change:sail_into_port:ship=at_port:leaving_person_in_water: w_pre =
      ({ship=at_sea, control=ai}, sail_into_port)'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: add_action
    target: raise_fire_alarm
    summary: add action raise_fire_alarm
    question: unsatisfied_precondition:muster_fire_party:fire_alarm_raised=true
    subject: 'unsatisfied_precondition:muster_fire_party:fire_alarm_raised=true: w_pre = ({fire_alarm_raised},
      muster_fire_party)'
    member: world
    approved_by: policy:approve-all
  - iteration: 3
    kind: add_action
    target: raise_man_overboard_alarm
    summary: add action raise_man_overboard_alarm
    question: unsatisfied_precondition:turn_back_to_person:mob_alarm_raised=true
    subject: 'unsatisfied_precondition:turn_back_to_person:mob_alarm_raised=true: w_pre = ({mob_alarm_raised,
      ship=at_sea}, turn_back_to_person)'
    member: world
    approved_by: policy:approve-all
