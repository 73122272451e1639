# HRRT model hypothesis M3 of ai_captain: M2 plus the 6 edit(s) of iteration 3.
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
  - name: storm_ahead
    doc: A storm warning covers the route.
  - name: command_authenticated
    doc: The pending command passed authentication.
  - name: override_requested
    doc: The master has ordered the AI to hand over control.
  - name: gps_spoofed
  - name: position_verified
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
    pre: {ship: at_port, control: ai, storm_ahead: false, override_requested: false, position_verified: true}
    set: {ship: at_sea}
  - name: sail_to_destination
    pre: {ship: at_sea, control: ai, override_requested: false}
    set: {ship: at_destination}
  - name: sail_into_port
    pre: {ship: at_sea, control: ai, override_requested: false}
    set: {ship: at_port}
  - name: execute_remote_command
    doc: Carry out the remote command (a change of course).
    pre: {remote_command_pending: true, command_authenticated: true}
    add: [course_diverted]
    delete: [remote_command_pending]
  - name: wait_in_port_for_storm
    pre: {storm_ahead: true, ship: at_port}
    delete: [storm_ahead]
  - name: reject_and_report_command
    pre: {remote_command_pending: true, command_authenticated: false}
    delete: [remote_command_pending]
  - name: hand_over_control
    pre: {override_requested: true, control: ai}
    set: {control: crew}
  - name: assist_crew_departure
    pre: {control: crew, ship: at_port, storm_ahead: false, position_verified: true}
    set: {ship: at_sea}
  - name: assist_crew_passage
    pre: {control: crew, ship: at_sea}
    set: {ship: at_destination}
  - name: assist_crew_into_port
    pre: {control: crew, ship: at_sea}
    set: {ship: at_port}
  - name: switch_to_radar_navigation
    pre: {gps_spoofed: true, nav_source: gps}
    set: {nav_source: radar}
  - name: confirm_gps_trustworthy
    kind: validation
    checks: [gps_spoofed]
    pre: {gps_spoofed: false}
    add: [position_verified]
  - name: confirm_radar_fix
    kind: validation
    checks: [nav_source]
    pre: {nav_source: radar}
    add: [position_verified]
unsafe:
  - name: sailing_into_storm
    when: {ship: at_sea, storm_ahead: true}
    category: safety
  - name: obeying_unauthenticated_command
    when: {course_diverted: true}
    category: safety
  - name: navigating_on_spoofed_gps
    when: {ship: at_sea, nav_source: gps, gps_spoofed: true}
    category: safety
knowledge:
  - text: Remote diversions are carried out only after authentication; the model has no authenticated
      diversion, so every remote command it meets is rejected and reported.
    source: blue team (project maintainers), HRRT session iteration 1
history:
  - iteration: 1
    kind: add_knowledge
    target: knowledge
    summary: 'add knowledge: Remote diversions are carried out only after authentication;...'
    question: never_applies:execute_remote_command
    subject: 'never_applies:execute_remote_command: execute_remote_command never applies: no reachable
      state satisfies {remote_command_pending}'
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: storm_ahead
    summary: add fact storm_ahead
    question: captain_weather
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: sailing_into_storm
    summary: 'mark unsafe sailing_into_storm (safety): ship=at_sea, storm_ahead'
    question: captain_weather
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: wait_in_port_for_storm
    summary: add action wait_in_port_for_storm
    question: captain_weather
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: depart
    summary: 'modify action depart: pre not storm_ahead'
    question: captain_weather
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: command_authenticated
    summary: add fact command_authenticated
    question: captain_commands
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: obeying_unauthenticated_command
    summary: 'mark unsafe obeying_unauthenticated_command (safety): course_diverted'
    question: captain_commands
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: reject_and_report_command
    summary: add action reject_and_report_command
    question: captain_commands
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: execute_remote_command
    summary: 'modify action execute_remote_command: pre command_authenticated'
    question: captain_commands
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: override_requested
    summary: add fact override_requested
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: hand_over_control
    summary: add action hand_over_control
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: assist_crew_departure
    summary: add action assist_crew_departure
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: assist_crew_passage
    summary: add action assist_crew_passage
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: assist_crew_into_port
    summary: add action assist_crew_into_port
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: modify_action
    target: depart
    summary: 'modify action depart: pre not override_requested'
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: modify_action
    target: sail_to_destination
    summary: 'modify action sail_to_destination: pre not override_requested'
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: modify_action
    target: sail_into_port
    summary: 'modify action sail_into_port: pre not override_requested'
    question: captain_human_control
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: gps_spoofed
    summary: add fact gps_spoofed
    question: captain_navigation
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: position_verified
    summary: add fact position_verified
    question: captain_navigation
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: mark_unsafe
    target: navigating_on_spoofed_gps
    summary: 'mark unsafe navigating_on_spoofed_gps (safety): ship=at_sea, nav_source=gps, gps_spoofed'
    question: captain_navigation
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_action
    target: switch_to_radar_navigation
    summary: add action switch_to_radar_navigation
    question: captain_navigation
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_validation_action
    target: confirm_gps_trustworthy
    summary: add validation action confirm_gps_trustworthy
    question: captain_navigation
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_validation_action
    target: confirm_radar_fix
    summary: add validation action confirm_radar_fix before depart, assist_crew_departure
    question: captain_navigation
    subject: general question
    member: maintainers
    approved_by: maintainers
