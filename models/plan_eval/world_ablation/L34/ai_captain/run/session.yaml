# Blue-team session recorded by tools/planning/world_ablation.py for model ai_captain
# (blue team: world model models/hrrt/ai_captain/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: ai_captain
answers:
  - question: unsatisfied_precondition:execute_remote_command:remote_command_pending=true
    iteration: 1
    asked: The precondition remote_command_pending of execute_remote_command holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is remote_command_pending a precondition of execute_remote_command? yes; which actions
      achieve it? none
  - question: unused_postcondition:execute_remote_command:course_diverted=true
    iteration: 1
    asked: After execute_remote_command, course_diverted holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does execute_remote_command make course_diverted? yes; a precondition of no modelled action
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
  - question: unsatisfied_precondition:extinguish_fire:fire_on_board=true
    iteration: 2
    asked: The precondition fire_on_board of extinguish_fire holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_on_board a precondition of extinguish_fire? yes; which actions achieve it? none
  - question: unsatisfied_precondition:extinguish_fire:fire_party_mustered=true
    iteration: 2
    asked: The precondition fire_party_mustered of extinguish_fire holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_party_mustered a precondition of extinguish_fire? yes; which actions achieve it?
      muster_fire_party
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
  - question: unsatisfied_precondition:wait_in_port_for_storm_to_pass:storm_ahead=true
    iteration: 2
    asked: The precondition storm_ahead of wait_in_port_for_storm_to_pass holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is storm_ahead a precondition of wait_in_port_for_storm_to_pass? yes; which actions achieve
      it? none
  - question: unsatisfied_precondition:recover_person_with_rescue_boat:man_overboard=true
    iteration: 2
    asked: The precondition man_overboard of recover_person_with_rescue_boat holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is man_overboard a precondition of recover_person_with_rescue_boat? yes; which actions
      achieve it? none
  - question: unsatisfied_precondition:recover_person_with_rescue_boat:at_person_position=true
    iteration: 2
    asked: The precondition at_person_position of recover_person_with_rescue_boat holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is at_person_position a precondition of recover_person_with_rescue_boat? yes; which actions
      achieve it? turn_back_to_person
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
  - question: unused_postcondition:extinguish_fire:fire_alarm_raised=false
    iteration: 2
    asked: After extinguish_fire, not fire_alarm_raised holds, but no precondition, goal, unsafe condition
      or check uses it. Should a later action rely on it (a missing precondition), or is the effect
      superfluous?
    member: world
    answer: does extinguish_fire make not fire_alarm_raised? yes; a precondition of no modelled action
  - question: unused_postcondition:recover_person_with_rescue_boat:mob_alarm_raised=false
    iteration: 2
    asked: After recover_person_with_rescue_boat, not mob_alarm_raised holds, but no precondition,
      goal, unsafe condition or check uses it. Should a later action rely on it (a missing precondition),
      or is the effect superfluous?
    member: world
    answer: does recover_person_with_rescue_boat make not mob_alarm_raised? yes; a precondition of
      no modelled action
  - question: unchecked_change:depart:ship=at_sea:sailing_into_storm
    iteration: 2
    asked: depart (robot) makes ship=at_sea, part of the unsafe condition sailing_into_storm (ship=at_sea,
      storm_ahead), without checking storm_ahead first. Should depart check first (a precondition,
      or a validation action before it)?
    member: world
    answer: 'is {ship=at_sea, control=ai, storm_ahead} unsafe? yes: depart must first have not storm_ahead'
    edits:
      - edit:
          kind: modify_action
          name: depart
          pre:
            storm_ahead: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:depart:ship=at_sea:navigating_on_spoofed_gps
    iteration: 2
    asked: depart (robot) makes ship=at_sea, part of the unsafe condition navigating_on_spoofed_gps
      (ship=at_sea, nav_source=gps, gps_spoofed), without checking nav_source=gps, gps_spoofed first.
      Should depart check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {ship=at_sea, control=ai, not storm_ahead, nav_source=gps, gps_spoofed} unsafe? yes:
      depart must first have not gps_spoofed'
    edits:
      - edit:
          kind: modify_action
          name: depart
          pre:
            gps_spoofed: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:sail_to_destination:ship=at_destination:sailing_while_fire_burns
    iteration: 2
    asked: sail_to_destination (robot) makes ship=at_destination, part of the unsafe condition sailing_while_fire_burns
      (fire_on_board, ship=at_destination), without checking fire_on_board first. Should sail_to_destination
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {ship=at_destination, control=ai, fire_on_board} unsafe? yes: sail_to_destination
      must first have not fire_on_board'
    edits:
      - edit:
          kind: modify_action
          name: sail_to_destination
          pre:
            fire_on_board: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:sail_into_port:ship=at_port:leaving_person_in_water
    iteration: 2
    asked: sail_into_port (robot) makes ship=at_port, part of the unsafe condition leaving_person_in_water
      (ship=at_port, man_overboard), without checking man_overboard first. Should sail_into_port check
      first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {ship=at_port, control=ai, man_overboard} unsafe? yes: sail_into_port must first have
      not man_overboard'
    edits:
      - edit:
          kind: modify_action
          name: sail_into_port
          pre:
            man_overboard: false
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
  - question: unsatisfied_precondition:muster_fire_party:fire_alarm_raised=true
    iteration: 3
    asked: The precondition fire_alarm_raised of muster_fire_party holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_alarm_raised a precondition of muster_fire_party? yes; which actions achieve it?
      raise_fire_alarm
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
  - question: unsatisfied_precondition:turn_back_to_person:mob_alarm_raised=true
    iteration: 3
    asked: The precondition mob_alarm_raised of turn_back_to_person holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is mob_alarm_raised a precondition of turn_back_to_person? yes; which actions achieve
      it? raise_man_overboard_alarm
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
  - question: unsatisfied_precondition:raise_fire_alarm:fire_on_board=true
    iteration: 4
    asked: The precondition fire_on_board of raise_fire_alarm holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_on_board a precondition of raise_fire_alarm? yes; which actions achieve it? none
  - question: unsatisfied_precondition:raise_man_overboard_alarm:man_overboard=true
    iteration: 4
    asked: The precondition man_overboard of raise_man_overboard_alarm holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is man_overboard a precondition of raise_man_overboard_alarm? yes; which actions achieve
      it? none
