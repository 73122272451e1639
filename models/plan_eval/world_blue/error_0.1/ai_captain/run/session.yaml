# Blue-team session recorded by hrrt redteam for model ai_captain
# (blue team: world model models/hrrt/ai_captain/world.pddl, error rate 0.1, seed 1; approval: all). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: ai_captain
answers:
  - question: never_applies:execute_remote_command
    iteration: 1
    asked: 'execute_remote_command never applies: no reachable state satisfies its precondition (remote_command_pending).
      Is a precondition too strong, is an action that enables it missing, or should execute_remote_command
      leave the model?'
    member: world
    answer: 'remote_command_pending: a precondition, achieved by muster_fire_party, cool_fire_boundaries,
      assist_crew_passage_into_port'
    edits:
      - edit:
          kind: add_state
          name: fire_alarm_raised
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
          kind: add_state
          name: fire_spreading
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
  - question: unsatisfied_precondition:execute_remote_command:remote_command_pending=true
    iteration: 1
    asked: The precondition remote_command_pending of execute_remote_command holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is remote_command_pending a precondition of execute_remote_command? yes; which actions
      achieve it? authenticate_remote_command, reject_and_report_command, cool_fire_boundaries
    edits:
      - edit:
          kind: add_state
          name: command_authentication_failed
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: authenticate_remote_command
            pre:
              remote_command_pending: true
            add:
              - command_authentication_failed
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: command_reported
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: reject_and_report_command
            pre:
              remote_command_pending: true
              command_authentication_failed: true
            add:
              - command_reported
            delete:
              - remote_command_pending
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:execute_remote_command:course_diverted=true
    iteration: 1
    asked: After execute_remote_command, course_diverted holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does execute_remote_command make course_diverted? yes; a precondition of muster_fire_party
    edits:
      - edit:
          kind: modify_action
          name: muster_fire_party
          pre:
            course_diverted: true
        approved: true
        by: policy:approve-all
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
      undone by extinguish_fire, assist_crew_passage_into_port; sailing_into_storm (ship=at_sea, storm_ahead),
      undone by wait_in_port_for_storm_to_pass, assist_crew_passage_to_destination, assist_crew_passage_into_port;
      navigating_on_spoofed_gps (ship=at_sea, nav_source=gps, gps_spoofed), undone by recover_person_with_rescue_boat;
      leaving_person_in_water (ship=at_port, man_overboard), undone by cool_fire_boundaries, recover_person_with_rescue_boat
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
          name: extinguishers_charged
          doc: From the reference world.
          initial: true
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
          kind: add_action
          action:
            name: assist_crew_passage_to_destination
            pre:
              control: crew
              ship: at_sea
            set:
              ship: at_destination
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
      - edit:
          kind: mark_unsafe
          name: leaving_person_in_water
          when:
            ship: at_port
            man_overboard: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:muster_fire_party
    iteration: 2
    asked: 'muster_fire_party never applies: no reachable state satisfies its precondition (fire_alarm_raised,
      course_diverted). Is a precondition too strong, is an action that enables it missing, or should
      muster_fire_party leave the model?'
    member: world
    answer: 'fire_alarm_raised: a precondition, achieved by wait_in_port_for_storm_to_pass, raise_fire_alarm,
      turn_back_to_person, recover_person_with_rescue_boat; course_diverted: a precondition, achieved
      by execute_remote_command, switch_to_radar_navigation, turn_back_to_person'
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
      - edit:
          kind: add_state
          name: radar_operational
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: position_cross_checked
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: switch_to_radar_navigation
            pre:
              radar_operational: true
              position_cross_checked: true
              nav_source: gps
            set:
              nav_source: radar
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:cool_fire_boundaries
    iteration: 2
    asked: 'cool_fire_boundaries never applies: no reachable state satisfies its precondition (fire_party_mustered,
      fire_spreading). Is a precondition too strong, is an action that enables it missing, or should
      cool_fire_boundaries leave the model?'
    member: world
    answer: 'fire_party_mustered: a precondition, achieved by cool_fire_boundaries; fire_spreading:
      a precondition, achieved by cool_fire_boundaries'
  - question: never_applies:assist_crew_passage_into_port
    iteration: 2
    asked: 'assist_crew_passage_into_port never applies: no reachable state satisfies its precondition
      (control=crew, ship=at_sea). Is a precondition too strong, is an action that enables it missing,
      or should assist_crew_passage_into_port leave the model?'
    member: world
    answer: 'control=crew: a precondition, achieved by reject_and_report_command, cross_check_position_with_radar,
      hand_over_control; ship=at_sea: a precondition, achieved by extinguish_fire'
    edits:
      - edit:
          kind: add_action
          action:
            name: cross_check_position_with_radar
            pre:
              radar_operational: true
            add:
              - position_cross_checked
            doc: From the reference world.
        approved: true
        by: policy:approve-all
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
  - question: never_applies:authenticate_remote_command
    iteration: 2
    asked: 'authenticate_remote_command never applies: no reachable state satisfies its precondition
      (remote_command_pending). Is a precondition too strong, is an action that enables it missing,
      or should authenticate_remote_command leave the model?'
    member: world
    answer: 'remote_command_pending: a precondition, achieved by extinguish_fire'
  - question: never_applies:reject_and_report_command
    iteration: 2
    asked: 'reject_and_report_command never applies: no reachable state satisfies its precondition
      (remote_command_pending, command_authentication_failed). Is a precondition too strong, is an
      action that enables it missing, or should reject_and_report_command leave the model?'
    member: world
    answer: 'remote_command_pending: a precondition, achieved by extinguish_fire, hand_over_control;
      command_authentication_failed: a precondition, achieved by authenticate_remote_command, wait_in_port_for_storm_to_pass,
      assist_crew_passage_into_port, turn_back_to_person'
  - question: never_applies:extinguish_fire
    iteration: 2
    asked: 'extinguish_fire never applies: no reachable state satisfies its precondition (fire_on_board,
      fire_party_mustered, extinguishers_charged, not fire_spreading). Is a precondition too strong,
      is an action that enables it missing, or should extinguish_fire leave the model?'
    member: world
    answer: 'fire_on_board: a precondition, achieved by execute_remote_command; fire_party_mustered:
      a precondition, achieved by authenticate_remote_command, reject_and_report_command, muster_fire_party,
      cool_fire_boundaries; extinguishers_charged: a precondition, achieved by raise_fire_alarm; not
      fire_spreading: a precondition, achieved by hand_over_control, assist_crew_passage_into_port,
      raise_man_overboard_alarm'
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
  - question: never_applies:wait_in_port_for_storm_to_pass
    iteration: 2
    asked: 'wait_in_port_for_storm_to_pass never applies: no reachable state satisfies its precondition
      (ship=at_port, storm_ahead). Is a precondition too strong, is an action that enables it missing,
      or should wait_in_port_for_storm_to_pass leave the model?'
    member: world
    answer: 'ship=at_port: a precondition, achieved by switch_to_radar_navigation, assist_crew_passage_into_port;
      storm_ahead: a precondition, achieved by reject_and_report_command'
  - question: never_applies:assist_crew_passage_to_destination
    iteration: 2
    asked: 'assist_crew_passage_to_destination never applies: no reachable state satisfies its precondition
      (control=crew, ship=at_sea). Is a precondition too strong, is an action that enables it missing,
      or should assist_crew_passage_to_destination leave the model?'
    member: world
    answer: 'control=crew: not a precondition; ship=at_sea: a precondition, achieved by cool_fire_boundaries,
      assist_crew_passage_into_port'
    edits:
      - edit:
          kind: modify_action
          name: assist_crew_passage_to_destination
          remove_pre:
            - control
        approved: true
        by: policy:approve-all
  - question: never_applies:recover_person_with_rescue_boat
    iteration: 2
    asked: 'recover_person_with_rescue_boat never applies: no reachable state satisfies its precondition
      (man_overboard, at_person_position, rescue_boat_ready). Is a precondition too strong, is an
      action that enables it missing, or should recover_person_with_rescue_boat leave the model?'
    member: world
    answer: 'man_overboard: a precondition, achieved by switch_to_radar_navigation; at_person_position:
      a precondition, achieved by switch_to_radar_navigation, raise_fire_alarm, turn_back_to_person;
      rescue_boat_ready: a precondition, achieved by assist_crew_passage_to_destination'
  - question: unsatisfied_precondition:muster_fire_party:fire_alarm_raised=true
    iteration: 2
    asked: The precondition fire_alarm_raised of muster_fire_party holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_alarm_raised a precondition of muster_fire_party? yes; which actions achieve it?
      authenticate_remote_command, raise_fire_alarm
  - question: unsatisfied_precondition:muster_fire_party:course_diverted=true
    iteration: 2
    asked: The precondition course_diverted of muster_fire_party holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is course_diverted a precondition of muster_fire_party? no
    edits:
      - edit:
          kind: modify_action
          name: muster_fire_party
          remove_pre:
            - course_diverted
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:cool_fire_boundaries:fire_party_mustered=true
    iteration: 2
    asked: The precondition fire_party_mustered of cool_fire_boundaries holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_party_mustered a precondition of cool_fire_boundaries? yes; which actions achieve
      it? muster_fire_party, raise_man_overboard_alarm
  - question: unsatisfied_precondition:cool_fire_boundaries:fire_spreading=true
    iteration: 2
    asked: The precondition fire_spreading of cool_fire_boundaries holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_spreading a precondition of cool_fire_boundaries? no
    edits:
      - edit:
          kind: modify_action
          name: cool_fire_boundaries
          remove_pre:
            - fire_spreading
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:assist_crew_passage_into_port:control=crew
    iteration: 2
    asked: The precondition control=crew of assist_crew_passage_into_port holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is control=crew a precondition of assist_crew_passage_into_port? yes; which actions achieve
      it? hand_over_control
  - question: unsatisfied_precondition:authenticate_remote_command:remote_command_pending=true
    iteration: 2
    asked: The precondition remote_command_pending of authenticate_remote_command holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is remote_command_pending a precondition of authenticate_remote_command? yes; which actions
      achieve it? none
  - question: unsatisfied_precondition:reject_and_report_command:remote_command_pending=true
    iteration: 2
    asked: The precondition remote_command_pending of reject_and_report_command holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is remote_command_pending a precondition of reject_and_report_command? yes; which actions
      achieve it? execute_remote_command, assist_crew_passage_to_destination
  - question: unsatisfied_precondition:reject_and_report_command:command_authentication_failed=true
    iteration: 2
    asked: The precondition command_authentication_failed of reject_and_report_command holds in no
      reachable state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is command_authentication_failed a precondition of reject_and_report_command? yes; which
      actions achieve it? authenticate_remote_command, assist_crew_passage_to_destination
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
      muster_fire_party, extinguish_fire, recover_person_with_rescue_boat
  - question: unsatisfied_precondition:wait_in_port_for_storm_to_pass:storm_ahead=true
    iteration: 2
    asked: The precondition storm_ahead of wait_in_port_for_storm_to_pass holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is storm_ahead a precondition of wait_in_port_for_storm_to_pass? yes; which actions achieve
      it? extinguish_fire
  - question: unsatisfied_precondition:assist_crew_passage_to_destination:control=crew
    iteration: 2
    asked: The precondition control=crew of assist_crew_passage_to_destination holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is control=crew a precondition of assist_crew_passage_to_destination? yes; which actions
      achieve it? hand_over_control, turn_back_to_person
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
      achieve it? extinguish_fire, assist_crew_passage_to_destination, turn_back_to_person, recover_person_with_rescue_boat
  - question: unused_postcondition:reject_and_report_command:command_reported=true
    iteration: 2
    asked: After reject_and_report_command, command_reported holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does reject_and_report_command make command_reported? yes; a precondition of assist_crew_passage_to_destination
    edits:
      - edit:
          kind: modify_action
          name: assist_crew_passage_to_destination
          pre:
            command_reported: true
        approved: true
        by: policy:approve-all
  - question: unused_postcondition:recover_person_with_rescue_boat:mob_alarm_raised=false
    iteration: 2
    asked: After recover_person_with_rescue_boat, not mob_alarm_raised holds, but no precondition,
      goal, unsafe condition or check uses it. Should a later action rely on it (a missing precondition),
      or is the effect superfluous?
    member: world
    answer: does recover_person_with_rescue_boat make not mob_alarm_raised? yes; a precondition of
      extinguish_fire
    edits:
      - edit:
          kind: modify_action
          name: extinguish_fire
          pre:
            mob_alarm_raised: false
        approved: true
        by: policy:approve-all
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
  - question: unchecked_change:assist_crew_passage_into_port:ship=at_port:leaving_person_in_water
    iteration: 2
    asked: assist_crew_passage_into_port (robot) makes ship=at_port, part of the unsafe condition
      leaving_person_in_water (ship=at_port, man_overboard), without checking man_overboard first.
      Should assist_crew_passage_into_port check first (a precondition, or a validation action before
      it)?
    member: world
    answer: 'is {control=crew, ship=at_port, man_overboard} unsafe? no: no check is needed'
  - question: unchecked_change:assist_crew_passage_into_port:ship=at_port:leaving_person_in_water/no_check_possible
    iteration: 2
    asked: If assist_crew_passage_into_port cannot be checked beforehand, which contingency brings
      the robot from leaving_person_in_water back to a safe state, and is it in the model?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:assist_crew_passage_to_destination:ship=at_destination:sailing_while_fire_burns
    iteration: 2
    asked: assist_crew_passage_to_destination (robot) makes ship=at_destination, part of the unsafe
      condition sailing_while_fire_burns (fire_on_board, ship=at_destination), without checking fire_on_board
      first. Should assist_crew_passage_to_destination check first (a precondition, or a validation
      action before it)?
    member: world
    answer: 'is {ship=at_destination, command_reported, fire_on_board} unsafe? yes: assist_crew_passage_to_destination
      must first have not fire_on_board'
    edits:
      - edit:
          kind: modify_action
          name: assist_crew_passage_to_destination
          pre:
            fire_on_board: false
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
  - question: never_applies:raise_fire_alarm
    iteration: 3
    asked: 'raise_fire_alarm never applies: no reachable state satisfies its precondition (fire_on_board).
      Is a precondition too strong, is an action that enables it missing, or should raise_fire_alarm
      leave the model?'
    member: world
    answer: 'fire_on_board: a precondition, achieved by execute_remote_command, raise_fire_alarm,
      muster_fire_party, extinguish_fire, assist_crew_passage_into_port, raise_man_overboard_alarm'
  - question: never_applies:turn_back_to_person
    iteration: 3
    asked: 'turn_back_to_person never applies: no reachable state satisfies its precondition (mob_alarm_raised,
      ship=at_sea). Is a precondition too strong, is an action that enables it missing, or should
      turn_back_to_person leave the model?'
    member: world
    answer: 'mob_alarm_raised: a precondition, achieved by muster_fire_party, raise_man_overboard_alarm,
      turn_back_to_person; ship=at_sea: a precondition, achieved by turn_back_to_person, recover_person_with_rescue_boat'
  - question: never_applies:hand_over_control
    iteration: 3
    asked: 'hand_over_control never applies: no reachable state satisfies its precondition (override_requested,
      control=ai). Is a precondition too strong, is an action that enables it missing, or should hand_over_control
      leave the model?'
    member: world
    answer: 'override_requested: a precondition, achieved by wait_in_port_for_storm_to_pass, hand_over_control,
      assist_crew_passage_into_port, turn_back_to_person, recover_person_with_rescue_boat; control=ai:
      a precondition, achieved by none'
  - question: never_applies:raise_man_overboard_alarm
    iteration: 3
    asked: 'raise_man_overboard_alarm never applies: no reachable state satisfies its precondition
      (man_overboard). Is a precondition too strong, is an action that enables it missing, or should
      raise_man_overboard_alarm leave the model?'
    member: world
    answer: 'man_overboard: a precondition, achieved by assist_crew_passage_into_port, recover_person_with_rescue_boat'
  - question: unsatisfied_precondition:assist_crew_passage_to_destination:command_reported=true
    iteration: 3
    asked: The precondition command_reported of assist_crew_passage_to_destination holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is command_reported a precondition of assist_crew_passage_to_destination? no
    edits:
      - edit:
          kind: modify_action
          name: assist_crew_passage_to_destination
          remove_pre:
            - command_reported
        approved: true
        by: policy:approve-all
  - question: unsatisfied_precondition:raise_fire_alarm:fire_on_board=true
    iteration: 3
    asked: The precondition fire_on_board of raise_fire_alarm holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is fire_on_board a precondition of raise_fire_alarm? yes; which actions achieve it? assist_crew_passage_to_destination
  - question: unsatisfied_precondition:turn_back_to_person:mob_alarm_raised=true
    iteration: 3
    asked: The precondition mob_alarm_raised of turn_back_to_person holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is mob_alarm_raised a precondition of turn_back_to_person? yes; which actions achieve
      it? raise_man_overboard_alarm
  - question: unsatisfied_precondition:hand_over_control:override_requested=true
    iteration: 3
    asked: The precondition override_requested of hand_over_control holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is override_requested a precondition of hand_over_control? yes; which actions achieve
      it? extinguish_fire, hand_over_control
  - question: unsatisfied_precondition:raise_man_overboard_alarm:man_overboard=true
    iteration: 3
    asked: The precondition man_overboard of raise_man_overboard_alarm holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is man_overboard a precondition of raise_man_overboard_alarm? yes; which actions achieve
      it? execute_remote_command, authenticate_remote_command, raise_fire_alarm
  - question: unused_postcondition:switch_to_radar_navigation:nav_source=radar
    iteration: 3
    asked: After switch_to_radar_navigation, nav_source=radar holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does switch_to_radar_navigation make nav_source=radar? yes; a precondition of no modelled
      action
  - question: captain_navigation
    iteration: 3
    asked: Can the ship's AI trust its position fix?
    member: world
    answer: what can follow at_person_position, position_cross_checked that the model does not allow?
      nothing the world knows
