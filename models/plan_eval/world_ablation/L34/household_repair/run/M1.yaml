# HRRT model hypothesis M1 of household_repair: M0 plus the 8 edit(s) of iteration 1.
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
groups:
  - name: shelf
    values: [in_box, assembled, mounted]
  - name: light_fixture
    values: [old, removed, new_installed]
initial:
  - name: nominal
    state: {power_on: true, shelf: in_box, light_fixture: old}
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
