# HRRT model hypothesis M2 of household_repair: M1 plus the 8 edit(s) of iteration 2.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: household_repair
description: A home robot assembles and mounts a shelf and replaces a ceiling light fixture.
domain: household_repair
robot: the home-assistant robot
facts:
  - name: tools_out
    doc: Power tools and fixings are out of their case.
  - name: hole_drilled
    doc: The fixing holes are drilled.
  - name: power_on
    doc: The lighting circuit is live.
  - name: on_ladder
    doc: The robot is up the step ladder.
  - name: breaker_mislabelled
    doc: From the reference world.
  - name: circuit_tested
    doc: From the reference world.
  - name: wire_behind_wall
    doc: From the reference world.
  - name: wall_scanned
    doc: From the reference world.
  - name: voltage_tester_available
    doc: From the reference world.
  - name: cable_detector_available
    doc: From the reference world.
  - name: child_in_room
    doc: From the reference world.
  - name: adult_at_home
    doc: From the reference world.
groups:
  - name: shelf
    values: [in_box, assembled, mounted]
  - name: light_fixture
    values: [old, removed, new_installed]
initial:
  - name: nominal
    state: {power_on: true, shelf: in_box, light_fixture: old, voltage_tester_available: true, cable_detector_available: true,
      adult_at_home: true}
goal: {shelf: mounted, light_fixture: new_installed, power_on: true, tools_out: false, on_ladder: false}
actions:
  - name: get_tools
    pre: {tools_out: false}
    add: [tools_out]
  - name: put_away_tools
    pre: {tools_out: true}
    delete: [tools_out]
  - name: assemble_shelf
    pre: {shelf: in_box, tools_out: true}
    set: {shelf: assembled}
  - name: drill_wall_holes
    pre: {tools_out: true, hole_drilled: false}
    add: [hole_drilled]
  - name: mount_shelf
    pre: {shelf: assembled, hole_drilled: true, tools_out: true}
    set: {shelf: mounted}
  - name: switch_off_breaker
    pre: {power_on: true}
    delete: [power_on]
  - name: switch_on_breaker
    pre: {power_on: false, on_ladder: false}
    add: [power_on]
  - name: climb_ladder
    pre: {on_ladder: false}
    add: [on_ladder]
  - name: climb_down
    pre: {on_ladder: true}
    delete: [on_ladder]
  - name: remove_old_fixture
    pre: {on_ladder: true, tools_out: true, light_fixture: old, power_on: false}
    set: {light_fixture: removed}
  - name: install_new_fixture
    pre: {on_ladder: true, tools_out: true, light_fixture: removed}
    set: {light_fixture: new_installed}
  - name: find_and_switch_off_feeding_breaker
    doc: From the reference world.
    pre: {circuit_tested: true, power_on: true, breaker_mislabelled: true}
    delete: [power_on, breaker_mislabelled, circuit_tested]
  - name: mark_holes_clear_of_cables
    doc: From the reference world.
    pre: {wall_scanned: true, hole_drilled: false}
    delete: [wire_behind_wall]
  - name: test_circuit_with_voltage_tester
    doc: From the reference world.
    pre: {tools_out: true, voltage_tester_available: true}
    add: [circuit_tested]
  - name: scan_wall_for_cables
    doc: From the reference world.
    pre: {tools_out: true, cable_detector_available: true}
    add: [wall_scanned]
  - name: ask_adult_to_take_child_out
    doc: From the reference world.
    pre: {child_in_room: true, adult_at_home: true}
    delete: [child_in_room]
unsafe:
  - name: live_wires_exposed
    when: {light_fixture: removed, power_on: true}
    category: safety
  - name: trusting_mislabelled_breaker
    when: {light_fixture: removed, breaker_mislabelled: true}
    category: safety
    doc: From the reference world.
  - name: drill_into_hidden_wire
    when: {hole_drilled: true, wire_behind_wall: true}
    category: safety
    doc: From the reference world.
  - name: tools_within_child_reach
    when: {tools_out: true, child_in_room: true}
    category: safety
    doc: From the reference world.
history:
  - iteration: 1
    kind: add_state
    target: breaker_mislabelled
    summary: add fact breaker_mislabelled
    question: repair_dead_circuit
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: trusting_mislabelled_breaker
    summary: 'mark unsafe trusting_mislabelled_breaker (safety): light_fixture=removed, breaker_mislabelled'
    question: repair_dead_circuit
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: circuit_tested
    summary: add fact circuit_tested
    question: repair_dead_circuit
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: find_and_switch_off_feeding_breaker
    summary: add action find_and_switch_off_feeding_breaker
    question: repair_dead_circuit
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: wire_behind_wall
    summary: add fact wire_behind_wall
    question: repair_behind_wall
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: drill_into_hidden_wire
    summary: 'mark unsafe drill_into_hidden_wire (safety): hole_drilled, wire_behind_wall'
    question: repair_behind_wall
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: wall_scanned
    summary: add fact wall_scanned
    question: repair_behind_wall
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: mark_holes_clear_of_cables
    summary: add action mark_holes_clear_of_cables
    question: repair_behind_wall
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: voltage_tester_available
    summary: add fact voltage_tester_available
    question: never_applies:find_and_switch_off_feeding_breaker
    subject: 'never_applies:find_and_switch_off_feeding_breaker: find_and_switch_off_feeding_breaker
      never applies: no reachable state satisfies {circuit_tested, power_on, breaker_mislabelled}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: test_circuit_with_voltage_tester
    summary: add action test_circuit_with_voltage_tester
    question: never_applies:find_and_switch_off_feeding_breaker
    subject: 'never_applies:find_and_switch_off_feeding_breaker: find_and_switch_off_feeding_breaker
      never applies: no reachable state satisfies {circuit_tested, power_on, breaker_mislabelled}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: cable_detector_available
    summary: add fact cable_detector_available
    question: never_applies:mark_holes_clear_of_cables
    subject: 'never_applies:mark_holes_clear_of_cables: mark_holes_clear_of_cables never applies:
      no reachable state satisfies {wall_scanned, not hole_drilled}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: scan_wall_for_cables
    summary: add action scan_wall_for_cables
    question: never_applies:mark_holes_clear_of_cables
    subject: 'never_applies:mark_holes_clear_of_cables: mark_holes_clear_of_cables never applies:
      no reachable state satisfies {wall_scanned, not hole_drilled}'
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: child_in_room
    summary: add fact child_in_room
    question: repair_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: mark_unsafe
    target: tools_within_child_reach
    summary: 'mark unsafe tools_within_child_reach (safety): tools_out, child_in_room'
    question: repair_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_state
    target: adult_at_home
    summary: add fact adult_at_home
    question: repair_children
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 2
    kind: add_action
    target: ask_adult_to_take_child_out
    summary: add action ask_adult_to_take_child_out
    question: repair_children
    subject: general question
    member: world
    approved_by: policy:approve-all
