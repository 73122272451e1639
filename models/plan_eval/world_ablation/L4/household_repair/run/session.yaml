# Blue-team session recorded by tools/planning/world_ablation.py for model household_repair
# (blue team: world model models/hrrt/household_repair/world.pddl, error rate 0.0, seed 0; approval: all; levels 4 only).
format: hrrt-session/1
model: household_repair
answers:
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
  - question: repair_ladder
    iteration: 3
    asked: What does the home-assistant robot stand on to reach the ceiling, and what if it is not
      sound?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
