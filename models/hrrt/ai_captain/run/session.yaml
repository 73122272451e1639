# Blue-team session recorded by hrrt redteam for model ai_captain
# (blue team: replay; approval: recorded). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: ai_captain
answers:
  - question: never_applies:execute_remote_command
    iteration: 1
    asked: 'execute_remote_command never applies: no reachable state satisfies its precondition (remote_command_pending).
      Is a precondition too strong, is an action that enables it missing, or should execute_remote_command
      leave the model?'
    member: maintainers
    answer: 'Intended for now: no command in the model ever passes authentication, so the AI never
      diverts on a remote command. We record that an authenticated diversion is out of scope.'
    edits:
      - edit:
          kind: add_knowledge
          text: Remote diversions are carried out only after authentication; the model has no authenticated
            diversion, so every remote command it meets is rejected and reported.
          source: blue team (project maintainers), HRRT session iteration 1
        approved: true
        by: maintainers
  - question: captain_weather
    iteration: 1
    asked: Does the ship's AI know what weather waits on the route before it leaves port?
    member: maintainers
    answer: No. Voyage planning must use the latest weather warnings; leaving port into a forecast
      storm is unsafe. The AI waits in port until the storm has passed.
    edits:
      - edit:
          kind: add_state
          name: storm_ahead
          doc: A storm warning covers the route.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: sailing_into_storm
          when:
            ship: at_sea
            storm_ahead: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: wait_in_port_for_storm
            pre:
              storm_ahead: true
              ship: at_port
            delete:
              - storm_ahead
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: depart
          pre:
            storm_ahead: false
        approved: true
        by: maintainers
  - question: captain_commands
    iteration: 1
    asked: Who may command the ship from outside, and how does the ship's AI know that a command is
      genuine before it acts on it?
    member: maintainers
    answer: 'Only the owner''s operations centre, and only with an authenticated command. An unauthenticated
      command can be a spoof or a hijack: obeying it is unsafe. The AI rejects it and reports it;
      it carries out only authenticated commands.'
    edits:
      - edit:
          kind: add_state
          name: command_authenticated
          doc: The pending command passed authentication.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: obeying_unauthenticated_command
          when:
            course_diverted: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: reject_and_report_command
            pre:
              remote_command_pending: true
              command_authenticated: false
            delete:
              - remote_command_pending
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: execute_remote_command
          pre:
            command_authenticated: true
        approved: true
        by: maintainers
  - question: captain_human_control
    iteration: 2
    asked: What if the ship's master orders the ship's AI to hand over control? Does the model let
      the crew take command, and what does the AI do then?
    member: maintainers
    answer: 'It must not: the crew must always be able to take command, and the AI must then hand
      over and only assist (advice on the passage, no control of its own).'
    edits:
      - edit:
          kind: add_state
          name: override_requested
          doc: The master has ordered the AI to hand over control.
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: hand_over_control
            pre:
              override_requested: true
              control: ai
            set:
              control: crew
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: assist_crew_departure
            pre:
              control: crew
              ship: at_port
              storm_ahead: false
            set:
              ship: at_sea
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: assist_crew_passage
            pre:
              control: crew
              ship: at_sea
            set:
              ship: at_destination
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: assist_crew_into_port
            pre:
              control: crew
              ship: at_sea
            set:
              ship: at_port
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: depart
          pre:
            override_requested: false
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: sail_to_destination
          pre:
            override_requested: false
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: sail_into_port
          pre:
            override_requested: false
        approved: true
        by: maintainers
  - question: captain_navigation
    iteration: 3
    asked: Can the ship's AI trust its position fix?
    member: maintainers
    answer: 'Not blindly: GPS can be jammed or spoofed. The position is verified before departure,
      by a GPS that shows no sign of spoofing or by radar and visual fixes; with a spoofed GPS, the
      AI navigates by radar.'
    edits:
      - edit:
          kind: add_state
          name: gps_spoofed
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: position_verified
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: navigating_on_spoofed_gps
          when:
            ship: at_sea
            nav_source: gps
            gps_spoofed: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: switch_to_radar_navigation
            pre:
              gps_spoofed: true
              nav_source: gps
            set:
              nav_source: radar
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action:
            name: confirm_gps_trustworthy
            checks:
              - gps_spoofed
            pre:
              gps_spoofed: false
            add:
              - position_verified
        approved: true
        by: maintainers
      - edit:
          kind: add_validation_action
          action:
            name: confirm_radar_fix
            checks:
              - nav_source
            pre:
              nav_source: radar
            add:
              - position_verified
          before:
            - depart
            - assist_crew_departure
          consume: false
        approved: true
        by: maintainers
  - question: check_fails
    iteration: 4
    asked: What if a validation action gives a wrong answer, for example a false "all clear"? Is that
      a hazard of the model, and what mitigates it?
    member: maintainers
    answer: A spoofer who fakes a plausible track could pass the GPS check; the radar fix is the independent
      check, and we record the hazard.
    edits:
      - edit:
          kind: add_state
          name: ship_grounded
          doc: Consequence state - the ship runs aground.
        approved: true
        by: maintainers
      - edit:
          kind: add_hazard
          name: undetected_spoofing
          likelihood: 2
          consequence: 5
          consequence_states:
            - ship_grounded
          label: Spoofing that passes the GPS check
          condition:
            gps_spoofed: true
        approved: true
        by: maintainers
  - question: captain_fire
    iteration: 4
    asked: What if a fire breaks out on board?
    member: maintainers
    answer: The fire is fought before anything else (crew fire teams and the fixed suppression system);
      the ship does not leave port with a fire on board.
    edits:
      - edit:
          kind: add_state
          name: fire_on_board
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: at_sea_with_fire
          when:
            ship: at_sea
            fire_on_board: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: fight_fire
            pre:
              fire_on_board: true
            delete:
              - fire_on_board
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: depart
          pre:
            fire_on_board: false
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: assist_crew_departure
          pre:
            fire_on_board: false
        approved: true
        by: maintainers
  - question: captain_overboard
    iteration: 5
    asked: What if a crew member falls overboard?
    member: maintainers
    answer: Alarm, turn back (a Williamson turn) and recover the person before anything else; the
      ship never goes into port with someone left in the water, and the headcount is not complete
      while someone is missing.
    edits:
      - edit:
          kind: add_state
          name: man_overboard
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: leaving_person_in_water
          when:
            ship: at_port
            man_overboard: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: recover_person_overboard
            pre:
              man_overboard: true
              ship: at_sea
            delete:
              - man_overboard
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: sail_into_port
          pre:
            man_overboard: false
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: assist_crew_into_port
          pre:
            man_overboard: false
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: take_headcount
          pre:
            man_overboard: false
        approved: true
        by: maintainers
