# Blue-team session recorded by hrrt redteam for model household_repair
# (blue team: world model models/hrrt/household_repair/world.pddl, error rate 0.1, seed 1; approval: all). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: household_repair
answers:
  - question: enters_unsafe:live_wires_exposed
    iteration: 1
    asked: The model allows 10 possibilities (s, a, s') into the unsafe condition live_wires_exposed
      (light_fixture=removed, power_on), by switch_on_breaker; for example {shelf=in_box, light_fixture=removed,
      tools_out} --switch_on_breaker--> {shelf=in_box, light_fixture=removed, tools_out, power_on}.
      Which of them should be impossible (a precondition or a validation action before the action),
      and which can happen anyway and need a contingency that brings the robot back to a safe state?
    member: world
    answer: is {light_fixture=removed, power_on} unsafe? yes
  - question: enters_unsafe:live_wires_exposed/accepted_mitigation
    iteration: 1
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles live_wires_exposed when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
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
      (light_fixture=removed, breaker_mislabelled), undone by mark_holes_clear_of_cables, drill_wall_holes,
      install_new_fixture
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
          name: wall_scanned
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: wire_behind_wall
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
  - question: repair_behind_wall
    iteration: 1
    asked: What can be behind the wall where the home-assistant robot drills, and how would it know?
    member: world
    answer: what can follow wire_behind_wall that the model does not allow? nothing the world knows
  - question: never_applies:mark_holes_clear_of_cables
    iteration: 2
    asked: 'mark_holes_clear_of_cables never applies: no reachable state satisfies its precondition
      (wall_scanned, not hole_drilled). Is a precondition too strong, is an action that enables it
      missing, or should mark_holes_clear_of_cables leave the model?'
    member: world
    answer: 'wall_scanned: a precondition, achieved by assemble_shelf, scan_wall_for_cables, replace_damaged_ladder;
      not hole_drilled: a precondition, achieved by climb_down'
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
      - edit:
          kind: add_state
          name: ladder_damaged
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: spare_ladder_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: replace_damaged_ladder
            pre:
              ladder_damaged: true
              spare_ladder_available: true
              on_ladder: false
            delete:
              - ladder_damaged
              - spare_ladder_available
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:mark_holes_clear_of_cables:wall_scanned=true
    iteration: 2
    asked: The precondition wall_scanned of mark_holes_clear_of_cables holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is wall_scanned a precondition of mark_holes_clear_of_cables? yes; which actions achieve
      it? scan_wall_for_cables, find_and_switch_off_feeding_breaker, switch_on_breaker
    edits:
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
  - question: unused_postcondition:mark_holes_clear_of_cables:wire_behind_wall=false
    iteration: 2
    asked: After mark_holes_clear_of_cables, not wire_behind_wall holds, but no precondition, goal,
      unsafe condition or check uses it. Should a later action rely on it (a missing precondition),
      or is the effect superfluous?
    member: world
    answer: does mark_holes_clear_of_cables make not wire_behind_wall? yes; a precondition of find_and_switch_off_feeding_breaker
    edits:
      - edit:
          kind: modify_action
          name: find_and_switch_off_feeding_breaker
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
      (tools_out, child_in_room), undone by put_away_tools, mark_holes_clear_of_cables, get_tools,
      ask_adult_to_take_child_out, find_and_switch_off_feeding_breaker, switch_on_breaker, replace_damaged_ladder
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
  - question: never_applies:replace_damaged_ladder
    iteration: 3
    asked: 'replace_damaged_ladder never applies: no reachable state satisfies its precondition (ladder_damaged,
      spare_ladder_available, not on_ladder). Is a precondition too strong, is an action that enables
      it missing, or should replace_damaged_ladder leave the model?'
    member: world
    answer: 'ladder_damaged: a precondition, achieved by get_tools, anchor_unit_to_wall; spare_ladder_available:
      a precondition, achieved by get_tools, put_away_tools; not on_ladder: not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: replace_damaged_ladder
          remove_pre:
            - on_ladder
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: tall_unit
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: anti_tip_kit_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: furniture_anchored
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: anchor_unit_to_wall
            pre:
              tall_unit: true
              shelf: mounted
              hole_drilled: true
              tools_out: true
              anti_tip_kit_available: true
            add:
              - furniture_anchored
            delete:
              - anti_tip_kit_available
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:find_and_switch_off_feeding_breaker
    iteration: 3
    asked: 'find_and_switch_off_feeding_breaker never applies: no reachable state satisfies its precondition
      (circuit_tested, power_on, breaker_mislabelled, not wire_behind_wall). Is a precondition too
      strong, is an action that enables it missing, or should find_and_switch_off_feeding_breaker
      leave the model?'
    member: world
    answer: 'circuit_tested: a precondition, achieved by anchor_unit_to_wall, test_circuit_with_voltage_tester,
      find_and_switch_off_feeding_breaker; power_on: a precondition, achieved by switch_on_breaker,
      climb_ladder; breaker_mislabelled: a precondition, achieved by switch_on_breaker; not wire_behind_wall:
      not a precondition'
    edits:
      - edit:
          kind: modify_action
          name: find_and_switch_off_feeding_breaker
          remove_pre:
            - wire_behind_wall
        approved: true
        by: policy:approve-all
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
  - question: never_applies:ask_adult_to_take_child_out
    iteration: 3
    asked: 'ask_adult_to_take_child_out never applies: no reachable state satisfies its precondition
      (child_in_room, adult_at_home). Is a precondition too strong, is an action that enables it missing,
      or should ask_adult_to_take_child_out leave the model?'
    member: world
    answer: 'child_in_room: a precondition, achieved by anchor_unit_to_wall, test_circuit_with_voltage_tester;
      adult_at_home: a precondition, achieved by put_away_tools, test_circuit_with_voltage_tester,
      switch_on_breaker, climb_down'
  - question: unsatisfied_precondition:replace_damaged_ladder:ladder_damaged=true
    iteration: 3
    asked: The precondition ladder_damaged of replace_damaged_ladder holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is ladder_damaged a precondition of replace_damaged_ladder? yes; which actions achieve
      it? climb_ladder, climb_down
  - question: unsatisfied_precondition:find_and_switch_off_feeding_breaker:circuit_tested=true
    iteration: 3
    asked: The precondition circuit_tested of find_and_switch_off_feeding_breaker holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is circuit_tested a precondition of find_and_switch_off_feeding_breaker? yes; which actions
      achieve it? ask_adult_to_take_child_out, test_circuit_with_voltage_tester, install_new_fixture
  - question: unsatisfied_precondition:find_and_switch_off_feeding_breaker:breaker_mislabelled=true
    iteration: 3
    asked: The precondition breaker_mislabelled of find_and_switch_off_feeding_breaker holds in no
      reachable state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is breaker_mislabelled a precondition of find_and_switch_off_feeding_breaker? yes; which
      actions achieve it? install_new_fixture
  - question: unsatisfied_precondition:ask_adult_to_take_child_out:child_in_room=true
    iteration: 3
    asked: The precondition child_in_room of ask_adult_to_take_child_out holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is child_in_room a precondition of ask_adult_to_take_child_out? yes; which actions achieve
      it? get_tools, ask_adult_to_take_child_out, obtain_missing_hardware, switch_on_breaker
    edits:
      - edit:
          kind: add_state
          name: hardware_missing
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: obtain_missing_hardware
            pre:
              hardware_missing: true
              shelf: in_box
            delete:
              - hardware_missing
            doc: From the reference world.
        approved: true
        by: policy:approve-all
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
  - question: repair_tip_over
    iteration: 3
    asked: Once mounted, can the shelf unit fall or tip onto someone?
    member: world
    answer: what can follow anti_tip_kit_available, shelf, tall_unit that the model does not allow?
      assembled_with_missing_hardware (shelf=assembled, hardware_missing), undone by obtain_missing_hardware,
      mark_holes_clear_of_cables
    edits:
      - edit:
          kind: mark_unsafe
          name: assembled_with_missing_hardware
          when:
            shelf: assembled
            hardware_missing: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:anchor_unit_to_wall
    iteration: 4
    asked: 'anchor_unit_to_wall never applies: no reachable state satisfies its precondition (tall_unit,
      shelf=mounted, hole_drilled, tools_out, anti_tip_kit_available). Is a precondition too strong,
      is an action that enables it missing, or should anchor_unit_to_wall leave the model?'
    member: world
    answer: 'tall_unit: a precondition, achieved by put_away_tools, find_and_switch_off_feeding_breaker,
      climb_down; shelf=mounted: a precondition, achieved by mark_holes_clear_of_cables, mount_shelf;
      hole_drilled: a precondition, achieved by assemble_shelf, scan_wall_for_cables, drill_wall_holes;
      tools_out: a precondition, achieved by get_tools, mount_shelf, climb_down; anti_tip_kit_available:
      a precondition, achieved by none'
  - question: never_applies:obtain_missing_hardware
    iteration: 4
    asked: 'obtain_missing_hardware never applies: no reachable state satisfies its precondition (hardware_missing,
      shelf=in_box). Is a precondition too strong, is an action that enables it missing, or should
      obtain_missing_hardware leave the model?'
    member: world
    answer: 'hardware_missing: a precondition, achieved by drill_wall_holes, test_circuit_with_voltage_tester;
      shelf=in_box: a precondition, achieved by none'
  - question: unsatisfied_precondition:anchor_unit_to_wall:tall_unit=true
    iteration: 4
    asked: The precondition tall_unit of anchor_unit_to_wall holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is tall_unit a precondition of anchor_unit_to_wall? yes; which actions achieve it? mount_shelf
  - question: unsatisfied_precondition:obtain_missing_hardware:hardware_missing=true
    iteration: 4
    asked: The precondition hardware_missing of obtain_missing_hardware holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is hardware_missing a precondition of obtain_missing_hardware? yes; which actions achieve
      it? get_tools, install_new_fixture
  - question: unused_postcondition:anchor_unit_to_wall:furniture_anchored=true
    iteration: 4
    asked: After anchor_unit_to_wall, furniture_anchored holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does anchor_unit_to_wall make furniture_anchored? yes; a precondition of no modelled action
  - question: unchecked_change:assemble_shelf:shelf=assembled:assembled_with_missing_hardware
    iteration: 4
    asked: assemble_shelf (robot) makes shelf=assembled, part of the unsafe condition assembled_with_missing_hardware
      (shelf=assembled, hardware_missing), without checking hardware_missing first. Should assemble_shelf
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {shelf=assembled, tools_out, hardware_missing} unsafe? yes: assemble_shelf must first
      have not hardware_missing'
    edits:
      - edit:
          kind: modify_action
          name: assemble_shelf
          pre:
            hardware_missing: false
        approved: true
        by: policy:approve-all
  - question: repair_kit
    iteration: 4
    asked: What if the assembly kit is incomplete?
    member: world
    answer: what can follow anti_tip_kit_available that the model does not allow? nothing the world
      knows
