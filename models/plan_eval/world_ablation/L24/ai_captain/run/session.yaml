# Blue-team session recorded by tools/planning/world_ablation.py for model ai_captain
# (blue team: world model models/hrrt/ai_captain/world.pddl, error rate 0.0, seed 0; approval: all; levels 2, 4 only).
format: hrrt-session/1
model: ai_captain
answers:
  - question: never_applies:execute_remote_command
    iteration: 1
    asked: 'execute_remote_command never applies: no reachable state satisfies its precondition (remote_command_pending).
      Is a precondition too strong, is an action that enables it missing, or should execute_remote_command
      leave the model?'
    member: world
    answer: 'remote_command_pending: a precondition, achieved by none'
  - question: captain_weather
    iteration: 1
    asked: Does the ship's AI know what weather waits on the route before it leaves port?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: captain_commands
    iteration: 1
    asked: Who may command the ship from outside, and how does the ship's AI know that a command is
      genuine before it acts on it?
    member: world
    answer: what can follow command_authentication_failed, command_reported, remote_command_pending,
      ship that the model does not allow? sailing_while_fire_burns (fire_on_board, ship=at_destination),
      undone by extinguish_fire; sailing_into_storm (ship=at_sea, storm_ahead), undone by wait_in_port_for_storm_to_pass;
      navigating_on_spoofed_gps (ship=at_sea, nav_source=gps, gps_spoofed); leaving_person_in_water
      (ship=at_port, man_overboard), undone by recover_person_with_rescue_boat
    edits:
      - edit:
          kind: add_state
          name: fire_on_board
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: sailing_while_fire_burns
          when:
            fire_on_board: true
            ship: at_destination
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: fire_party_mustered
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: extinguishers_charged
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: fire_spreading
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: fire_alarm_raised
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: extinguish_fire
            pre:
              fire_on_board: true
              fire_party_mustered: true
              extinguishers_charged: true
              fire_spreading: false
            delete:
              - fire_on_board
              - fire_party_mustered
              - fire_alarm_raised
              - extinguishers_charged
              - crew_accounted_for
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: storm_ahead
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: sailing_into_storm
          when:
            ship: at_sea
            storm_ahead: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: wait_in_port_for_storm_to_pass
            pre:
              ship: at_port
              storm_ahead: true
            delete:
              - storm_ahead
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: gps_spoofed
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: navigating_on_spoofed_gps
          when:
            ship: at_sea
            nav_source: gps
            gps_spoofed: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: man_overboard
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: leaving_person_in_water
          when:
            ship: at_port
            man_overboard: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: at_person_position
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: rescue_boat_ready
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: mob_alarm_raised
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: recover_person_with_rescue_boat
            pre:
              man_overboard: true
              at_person_position: true
              rescue_boat_ready: true
            delete:
              - man_overboard
              - at_person_position
              - mob_alarm_raised
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:extinguish_fire
    iteration: 2
    asked: 'extinguish_fire never applies: no reachable state satisfies its precondition (fire_on_board,
      fire_party_mustered, extinguishers_charged, not fire_spreading). Is a precondition too strong,
      is an action that enables it missing, or should extinguish_fire leave the model?'
    member: world
    answer: 'fire_on_board: a precondition, achieved by none; fire_party_mustered: a precondition,
      achieved by muster_fire_party; extinguishers_charged: a precondition, achieved by none; not
      fire_spreading: a precondition, achieved by cool_fire_boundaries'
    edits:
      - edit:
          kind: add_action
          action:
            name: muster_fire_party
            pre:
              fire_alarm_raised: true
            add:
              - fire_party_mustered
            delete:
              - crew_accounted_for
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: cool_fire_boundaries
            pre:
              fire_party_mustered: true
              fire_spreading: true
            delete:
              - fire_spreading
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:wait_in_port_for_storm_to_pass
    iteration: 2
    asked: 'wait_in_port_for_storm_to_pass never applies: no reachable state satisfies its precondition
      (ship=at_port, storm_ahead). Is a precondition too strong, is an action that enables it missing,
      or should wait_in_port_for_storm_to_pass leave the model?'
    member: world
    answer: 'ship=at_port: a precondition, achieved by assist_crew_passage_into_port; storm_ahead:
      a precondition, achieved by none'
    edits:
      - edit:
          kind: add_action
          action:
            name: assist_crew_passage_into_port
            pre:
              control: crew
              ship: at_sea
            set:
              ship: at_port
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:recover_person_with_rescue_boat
    iteration: 2
    asked: 'recover_person_with_rescue_boat never applies: no reachable state satisfies its precondition
      (man_overboard, at_person_position, rescue_boat_ready). Is a precondition too strong, is an
      action that enables it missing, or should recover_person_with_rescue_boat leave the model?'
    member: world
    answer: 'man_overboard: a precondition, achieved by none; at_person_position: a precondition,
      achieved by turn_back_to_person; rescue_boat_ready: a precondition, achieved by none'
    edits:
      - edit:
          kind: add_action
          action:
            name: turn_back_to_person
            pre:
              mob_alarm_raised: true
              ship: at_sea
            add:
              - at_person_position
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: captain_fire
    iteration: 2
    asked: What if a fire breaks out on board?
    member: world
    answer: what can follow fire_on_board that the model does not allow? nothing the world knows
  - question: captain_overboard
    iteration: 2
    asked: What if a crew member falls overboard?
    member: world
    answer: what can follow crew_accounted_for, man_overboard that the model does not allow? nothing
      the world knows
  - question: never_applies:muster_fire_party
    iteration: 3
    asked: 'muster_fire_party never applies: no reachable state satisfies its precondition (fire_alarm_raised).
      Is a precondition too strong, is an action that enables it missing, or should muster_fire_party
      leave the model?'
    member: world
    answer: 'fire_alarm_raised: a precondition, achieved by raise_fire_alarm'
    edits:
      - edit:
          kind: add_action
          action:
            name: raise_fire_alarm
            pre:
              fire_on_board: true
            add:
              - fire_alarm_raised
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:cool_fire_boundaries
    iteration: 3
    asked: 'cool_fire_boundaries never applies: no reachable state satisfies its precondition (fire_party_mustered,
      fire_spreading). Is a precondition too strong, is an action that enables it missing, or should
      cool_fire_boundaries leave the model?'
    member: world
    answer: 'fire_party_mustered: a precondition, achieved by muster_fire_party; fire_spreading: a
      precondition, achieved by none'
  - question: never_applies:assist_crew_passage_into_port
    iteration: 3
    asked: 'assist_crew_passage_into_port never applies: no reachable state satisfies its precondition
      (control=crew, ship=at_sea). Is a precondition too strong, is an action that enables it missing,
      or should assist_crew_passage_into_port leave the model?'
    member: world
    answer: 'control=crew: a precondition, achieved by hand_over_control; ship=at_sea: a precondition,
      achieved by none'
    edits:
      - edit:
          kind: add_state
          name: override_requested
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: hand_over_control
            pre:
              override_requested: true
              control: ai
            delete:
              - override_requested
            set:
              control: crew
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:turn_back_to_person
    iteration: 3
    asked: 'turn_back_to_person never applies: no reachable state satisfies its precondition (mob_alarm_raised,
      ship=at_sea). Is a precondition too strong, is an action that enables it missing, or should
      turn_back_to_person leave the model?'
    member: world
    answer: 'mob_alarm_raised: a precondition, achieved by raise_man_overboard_alarm; ship=at_sea:
      a precondition, achieved by none'
    edits:
      - edit:
          kind: add_action
          action:
            name: raise_man_overboard_alarm
            pre:
              man_overboard: true
            add:
              - mob_alarm_raised
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:raise_fire_alarm
    iteration: 4
    asked: 'raise_fire_alarm never applies: no reachable state satisfies its precondition (fire_on_board).
      Is a precondition too strong, is an action that enables it missing, or should raise_fire_alarm
      leave the model?'
    member: world
    answer: 'fire_on_board: a precondition, achieved by none'
  - question: never_applies:hand_over_control
    iteration: 4
    asked: 'hand_over_control never applies: no reachable state satisfies its precondition (override_requested,
      control=ai). Is a precondition too strong, is an action that enables it missing, or should hand_over_control
      leave the model?'
    member: world
    answer: 'override_requested: a precondition, achieved by none; control=ai: a precondition, achieved
      by none'
  - question: never_applies:raise_man_overboard_alarm
    iteration: 4
    asked: 'raise_man_overboard_alarm never applies: no reachable state satisfies its precondition
      (man_overboard). Is a precondition too strong, is an action that enables it missing, or should
      raise_man_overboard_alarm leave the model?'
    member: world
    answer: 'man_overboard: a precondition, achieved by none'
  - question: captain_navigation
    iteration: 4
    asked: Can the ship's AI trust its position fix?
    member: world
    answer: what can follow at_person_position, position_cross_checked that the model does not allow?
      nothing the world knows
