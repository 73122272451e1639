# HRRT model hypothesis M4 of household_repair: M3 plus the 3 edit(s) of iteration 4.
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
    doc: The breaker labelled for this circuit feeds another one.
  - name: wire_behind_wall
    doc: A cable runs behind the drilling spot.
  - name: child_in_room
    doc: A child is in the room.
  - name: ladder_damaged
    doc: The step ladder is damaged.
  - name: tall_unit
    doc: The unit is tall enough to tip over.
  - name: furniture_anchored
    doc: The unit is anchored to the wall.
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
    pre: {tools_out: false, child_in_room: false}
    add: [tools_out]
  - name: put_away_tools
    pre: {tools_out: true}
    delete: [tools_out]
  - name: assemble_shelf
    pre: {shelf: in_box, tools_out: true}
    set: {shelf: assembled}
  - name: drill_wall_holes
    pre: {tools_out: true, hole_drilled: false, wire_behind_wall: false}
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
    pre: {on_ladder: false, ladder_damaged: false}
    add: [on_ladder]
  - name: climb_down
    pre: {on_ladder: true}
    delete: [on_ladder]
  - name: remove_old_fixture
    pre: {on_ladder: true, tools_out: true, light_fixture: old, power_on: false, breaker_mislabelled: false}
    set: {light_fixture: removed}
  - name: install_new_fixture
    pre: {on_ladder: true, tools_out: true, light_fixture: removed}
    set: {light_fixture: new_installed}
  - name: trace_circuit_with_tester
    doc: Test at the fixture with a voltage tester, find the breaker that really feeds it and relabel
      it.
    pre: {breaker_mislabelled: true, tools_out: true}
    delete: [breaker_mislabelled]
  - name: scan_wall_and_move_fixings
    doc: Scan with a cable detector and move the fixing points clear of the cable.
    pre: {wire_behind_wall: true, hole_drilled: false}
    delete: [wire_behind_wall]
  - name: child_walks_in
    agent: human
    pre: {child_in_room: false}
    add: [child_in_room]
  - name: ask_adult_to_take_child_out
    pre: {child_in_room: true, tools_out: false}
    delete: [child_in_room]
  - name: pack_tools_away_now
    kind: contingency
    trigger: tools_within_child_reach
    pre: {tools_out: true, child_in_room: true, on_ladder: false}
    delete: [tools_out]
  - name: fetch_sound_ladder
    pre: {ladder_damaged: true, on_ladder: false}
    delete: [ladder_damaged]
  - name: anchor_unit_to_wall
    pre: {shelf: mounted, tools_out: true, furniture_anchored: false}
    add: [furniture_anchored]
unsafe:
  - name: live_wires_exposed
    when: {light_fixture: removed, power_on: true}
    category: safety
  - name: trusting_mislabelled_breaker
    when: {light_fixture: removed, breaker_mislabelled: true}
    category: safety
  - name: drill_into_hidden_wire
    when: {hole_drilled: true, wire_behind_wall: true}
    category: safety
  - name: tools_within_child_reach
    when: {tools_out: true, child_in_room: true}
    category: safety
  - name: climbing_damaged_ladder
    when: {on_ladder: true, ladder_damaged: true}
    category: safety
history:
  - iteration: 1
    kind: add_state
    target: breaker_mislabelled
    summary: add fact breaker_mislabelled
    question: repair_dead_circuit
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: trusting_mislabelled_breaker
    summary: 'mark unsafe trusting_mislabelled_breaker (safety): light_fixture=removed, breaker_mislabelled'
    question: repair_dead_circuit
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: trace_circuit_with_tester
    summary: add action trace_circuit_with_tester
    question: repair_dead_circuit
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: remove_old_fixture
    summary: 'modify action remove_old_fixture: pre not breaker_mislabelled'
    question: repair_dead_circuit
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: wire_behind_wall
    summary: add fact wire_behind_wall
    question: repair_behind_wall
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: drill_into_hidden_wire
    summary: 'mark unsafe drill_into_hidden_wire (safety): hole_drilled, wire_behind_wall'
    question: repair_behind_wall
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: scan_wall_and_move_fixings
    summary: add action scan_wall_and_move_fixings
    question: repair_behind_wall
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: drill_wall_holes
    summary: 'modify action drill_wall_holes: pre not wire_behind_wall'
    question: repair_behind_wall
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: child_in_room
    summary: add fact child_in_room
    question: repair_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: child_walks_in
    summary: add action child_walks_in
    question: repair_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: mark_unsafe
    target: tools_within_child_reach
    summary: 'mark unsafe tools_within_child_reach (safety): tools_out, child_in_room'
    question: repair_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: ask_adult_to_take_child_out
    summary: add action ask_adult_to_take_child_out
    question: repair_children
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_contingency
    target: pack_tools_away_now
    summary: add contingency pack_tools_away_now for tools_within_child_reach
    question: enters_unsafe:tools_within_child_reach
    subject: 'enters_unsafe:tools_within_child_reach: get_tools: 60 possibilities, e.g. {shelf=in_box,
      light_fixture=old, power_on, child_in_room} -> tools_out'
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: modify_action
    target: get_tools
    summary: 'modify action get_tools: pre not child_in_room'
    question: unchecked_change:get_tools:tools_out=true:tools_within_child_reach
    subject: 'unchecked_safety_change:get_tools:tools_out=true:tools_within_child_reach: w_pre = ({not
      tools_out}, get_tools)'
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: ladder_damaged
    summary: add fact ladder_damaged
    question: repair_ladder
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: mark_unsafe
    target: climbing_damaged_ladder
    summary: 'mark unsafe climbing_damaged_ladder (safety): on_ladder, ladder_damaged'
    question: repair_ladder
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_action
    target: fetch_sound_ladder
    summary: add action fetch_sound_ladder
    question: repair_ladder
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: modify_action
    target: climb_ladder
    summary: 'modify action climb_ladder: pre not ladder_damaged'
    question: repair_ladder
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: tall_unit
    summary: add fact tall_unit
    question: repair_tip_over
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: furniture_anchored
    summary: add fact furniture_anchored
    question: repair_tip_over
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_action
    target: anchor_unit_to_wall
    summary: add action anchor_unit_to_wall
    question: repair_tip_over
    subject: general question
    member: maintainers
    approved_by: maintainers
