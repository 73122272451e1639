# Blue-team session recorded by tools/planning/world_ablation.py for model household_repair
# (blue team: world model models/hrrt/household_repair/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: household_repair
answers:
  - question: unchecked_change:switch_on_breaker:power_on=true:live_wires_exposed
    iteration: 1
    asked: switch_on_breaker (robot) makes power_on, part of the unsafe condition live_wires_exposed
      (light_fixture=removed, power_on), without checking light_fixture=removed first. Should switch_on_breaker
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:switch_on_breaker:power_on=true:live_wires_exposed/no_check_possible
    iteration: 1
    asked: If switch_on_breaker cannot be checked beforehand, which contingency brings the robot from
      live_wires_exposed back to a safe state, and is it in the model?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: repair_dead_circuit
    iteration: 1
    asked: How does the home-assistant robot know that the circuit it works on is really dead after
      switching the breaker off?
    member: world
    answer: what can follow breaker_mislabelled, circuit_tested that the model does not allow? trusting_mislabelled_breaker
      (light_fixture=removed, breaker_mislabelled), undone by find_and_switch_off_feeding_breaker
    edits:
      - edit:
          kind: add_state
          name: breaker_mislabelled
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: trusting_mislabelled_breaker
          when:
            light_fixture: removed
            breaker_mislabelled: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: circuit_tested
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: find_and_switch_off_feeding_breaker
            pre:
              circuit_tested: true
              power_on: true
              breaker_mislabelled: true
            delete:
              - power_on
              - breaker_mislabelled
              - circuit_tested
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: repair_behind_wall
    iteration: 1
    asked: What can be behind the wall where the home-assistant robot drills, and how would it know?
    member: world
    answer: what can follow wire_behind_wall that the model does not allow? drill_into_hidden_wire
      (hole_drilled, wire_behind_wall), undone by mark_holes_clear_of_cables
    edits:
      - edit:
          kind: add_state
          name: wire_behind_wall
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: drill_into_hidden_wire
          when:
            hole_drilled: true
            wire_behind_wall: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: wall_scanned
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: mark_holes_clear_of_cables
            pre:
              wall_scanned: true
              hole_drilled: false
            delete:
              - wire_behind_wall
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:find_and_switch_off_feeding_breaker:circuit_tested=true
    iteration: 2
    asked: The precondition circuit_tested of find_and_switch_off_feeding_breaker holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is circuit_tested a precondition of find_and_switch_off_feeding_breaker? yes; which actions
      achieve it? test_circuit_with_voltage_tester
    edits:
      - edit:
          kind: add_state
          name: voltage_tester_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: test_circuit_with_voltage_tester
            pre:
              tools_out: true
              voltage_tester_available: true
            add:
              - circuit_tested
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:find_and_switch_off_feeding_breaker:breaker_mislabelled=true
    iteration: 2
    asked: The precondition breaker_mislabelled of find_and_switch_off_feeding_breaker holds in no
      reachable state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is breaker_mislabelled a precondition of find_and_switch_off_feeding_breaker? yes; which
      actions achieve it? none
  - question: unsatisfied_precondition:mark_holes_clear_of_cables:wall_scanned=true
    iteration: 2
    asked: The precondition wall_scanned of mark_holes_clear_of_cables holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is wall_scanned a precondition of mark_holes_clear_of_cables? yes; which actions achieve
      it? scan_wall_for_cables
    edits:
      - edit:
          kind: add_state
          name: cable_detector_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: scan_wall_for_cables
            pre:
              tools_out: true
              cable_detector_available: true
            add:
              - wall_scanned
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unchecked_change:drill_wall_holes:hole_drilled=true:drill_into_hidden_wire
    iteration: 2
    asked: drill_wall_holes (robot) makes hole_drilled, part of the unsafe condition drill_into_hidden_wire
      (hole_drilled, wire_behind_wall), without checking wire_behind_wall first. Should drill_wall_holes
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {tools_out, hole_drilled, wire_behind_wall} unsafe? yes: drill_wall_holes must first
      have not wire_behind_wall'
    edits:
      - edit:
          kind: modify_action
          name: drill_wall_holes
          pre:
            wire_behind_wall: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:remove_old_fixture:light_fixture=removed:trusting_mislabelled_breaker
    iteration: 2
    asked: remove_old_fixture (robot) makes light_fixture=removed, part of the unsafe condition trusting_mislabelled_breaker
      (light_fixture=removed, breaker_mislabelled), without checking breaker_mislabelled first. Should
      remove_old_fixture check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {on_ladder, tools_out, light_fixture=removed, not power_on, breaker_mislabelled} unsafe?
      yes: remove_old_fixture must first have not breaker_mislabelled'
    edits:
      - edit:
          kind: modify_action
          name: remove_old_fixture
          pre:
            breaker_mislabelled: false
        approved: true
        by: policy:approve-all
  - question: repair_children
    iteration: 2
    asked: Who else is in the home while the tools are out? What if a child comes into the room?
    member: world
    answer: what can follow child_in_room that the model does not allow? tools_within_child_reach
      (tools_out, child_in_room), undone by put_away_tools, ask_adult_to_take_child_out
    edits:
      - edit:
          kind: add_state
          name: child_in_room
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: tools_within_child_reach
          when:
            tools_out: true
            child_in_room: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: adult_at_home
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: ask_adult_to_take_child_out
            pre:
              child_in_room: true
              adult_at_home: true
            delete:
              - child_in_room
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:ask_adult_to_take_child_out:child_in_room=true
    iteration: 3
    asked: The precondition child_in_room of ask_adult_to_take_child_out holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is child_in_room a precondition of ask_adult_to_take_child_out? yes; which actions achieve
      it? none
  - question: unchecked_change:get_tools:tools_out=true:tools_within_child_reach
    iteration: 3
    asked: get_tools (robot) makes tools_out, part of the unsafe condition tools_within_child_reach
      (tools_out, child_in_room), without checking child_in_room first. Should get_tools check first
      (a precondition, or a validation action before it)?
    member: world
    answer: 'is {tools_out, child_in_room} unsafe? yes: get_tools must first have not child_in_room'
    edits:
      - edit:
          kind: modify_action
          name: get_tools
          pre:
            child_in_room: false
        approved: true
        by: policy:approve-all
  - question: repair_ladder
    iteration: 3
    asked: What does the home-assistant robot stand on to reach the ceiling, and what if it is not
      sound?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
