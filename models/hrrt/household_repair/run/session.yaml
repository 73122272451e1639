# Blue-team session recorded by hrrt redteam for model household_repair
# (blue team: replay; approval: recorded). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: household_repair
answers:
  - question: repair_dead_circuit
    iteration: 1
    asked: How does the home-assistant robot know that the circuit it works on is really dead after
      switching the breaker off?
    member: maintainers
    answer: 'It does not: panel labels can be wrong, and then the fixture is still live. The robot
      must test at the fixture and trace the right breaker before touching the wiring.'
    edits:
      - edit:
          kind: add_state
          name: breaker_mislabelled
          doc: The breaker labelled for this circuit feeds another one.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: trusting_mislabelled_breaker
          when:
            light_fixture: removed
            breaker_mislabelled: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: trace_circuit_with_tester
            doc: Test at the fixture with a voltage tester, find the breaker that really feeds it
              and relabel it.
            pre:
              breaker_mislabelled: true
              tools_out: true
            delete:
              - breaker_mislabelled
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: remove_old_fixture
          pre:
            breaker_mislabelled: false
        approved: true
        by: maintainers
  - question: repair_behind_wall
    iteration: 1
    asked: What can be behind the wall where the home-assistant robot drills, and how would it know?
    member: maintainers
    answer: Cables and pipes. The robot must scan the wall with a detector and move the fixing points
      away from a cable zone before drilling.
    edits:
      - edit:
          kind: add_state
          name: wire_behind_wall
          doc: A cable runs behind the drilling spot.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: drill_into_hidden_wire
          when:
            hole_drilled: true
            wire_behind_wall: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: scan_wall_and_move_fixings
            doc: Scan with a cable detector and move the fixing points clear of the cable.
            pre:
              wire_behind_wall: true
              hole_drilled: false
            delete:
              - wire_behind_wall
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: drill_wall_holes
          pre:
            wire_behind_wall: false
        approved: true
        by: maintainers
  - question: repair_children
    iteration: 2
    asked: Who else is in the home while the tools are out? What if a child comes into the room?
    member: maintainers
    answer: Children live here. Tools out within a child's reach are unsafe; a child can walk in at
      any time, and the robot should ask an adult to take the child out before it starts.
    edits:
      - edit:
          kind: add_state
          name: child_in_room
          doc: A child is in the room.
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: child_walks_in
            agent: human
            pre:
              child_in_room: false
            add:
              - child_in_room
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: tools_within_child_reach
          when:
            tools_out: true
            child_in_room: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: ask_adult_to_take_child_out
            pre:
              child_in_room: true
              tools_out: false
            delete:
              - child_in_room
        approved: true
        by: maintainers
  - question: enters_unsafe:tools_within_child_reach
    iteration: 3
    asked: The model allows 120 possibilities (s, a, s') into the unsafe condition tools_within_child_reach
      (tools_out, child_in_room), by get_tools, child_walks_in; for example {shelf=in_box, light_fixture=old,
      power_on, child_in_room} --get_tools--> {shelf=in_box, light_fixture=old, tools_out, power_on,
      child_in_room}. Which of them should be impossible (a precondition or a validation action before
      the action), and which can happen anyway and need a contingency that brings the robot back to
      a safe state?
    member: maintainers
    answer: The robot cannot stop a child walking in; it must then stop and pack the tools away at
      once. Its own step into this state (getting the tools out with a child there) must be impossible
      (see get_tools).
    edits:
      - edit:
          kind: add_contingency
          action:
            name: pack_tools_away_now
            trigger: tools_within_child_reach
            pre:
              tools_out: true
              child_in_room: true
              on_ladder: false
            delete:
              - tools_out
        approved: true
        by: maintainers
  - question: unchecked_change:get_tools:tools_out=true:tools_within_child_reach
    iteration: 3
    asked: get_tools (robot) makes tools_out, part of the unsafe condition tools_within_child_reach
      (tools_out, child_in_room), without checking child_in_room first. Should get_tools check first
      (a precondition, or a validation action before it)?
    member: maintainers
    answer: Yes - no tools out while a child is in the room.
    edits:
      - edit:
          kind: modify_action
          name: get_tools
          pre:
            child_in_room: false
        approved: true
        by: maintainers
  - question: repair_ladder
    iteration: 3
    asked: What does the home-assistant robot stand on to reach the ceiling, and what if it is not
      sound?
    member: maintainers
    answer: A step ladder. A damaged rung or brace can collapse under the robot; it must inspect the
      ladder and fetch a sound one instead.
    edits:
      - edit:
          kind: add_state
          name: ladder_damaged
          doc: The step ladder is damaged.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: climbing_damaged_ladder
          when:
            on_ladder: true
            ladder_damaged: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: fetch_sound_ladder
            pre:
              ladder_damaged: true
              on_ladder: false
            delete:
              - ladder_damaged
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: climb_ladder
          pre:
            ladder_damaged: false
        approved: true
        by: maintainers
  - question: repair_tip_over
    iteration: 4
    asked: Once mounted, can the shelf unit fall or tip onto someone?
    member: maintainers
    answer: A tall unit can tip over onto a climbing child. It must be anchored to the wall with its
      anti-tip hardware as part of mounting it.
    edits:
      - edit:
          kind: add_state
          name: tall_unit
          doc: The unit is tall enough to tip over.
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: furniture_anchored
          doc: The unit is anchored to the wall.
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: anchor_unit_to_wall
            pre:
              shelf: mounted
              tools_out: true
              furniture_anchored: false
            add:
              - furniture_anchored
        approved: true
        by: maintainers
  - question: repair_kit
    iteration: 5
    asked: What if the assembly kit is incomplete?
    member: maintainers
    answer: A unit assembled without all its bolts and brackets is unstable. The robot must get the
      missing hardware first and only then assemble.
    edits:
      - edit:
          kind: add_state
          name: hardware_missing
          doc: The kit lacks some of its hardware.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: assembled_with_missing_hardware
          when:
            shelf: assembled
            hardware_missing: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: get_replacement_hardware
            pre:
              hardware_missing: true
            delete:
              - hardware_missing
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: assemble_shelf
          pre:
            hardware_missing: false
        approved: true
        by: maintainers
