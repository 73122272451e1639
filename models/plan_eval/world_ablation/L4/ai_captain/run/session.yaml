# Blue-team session recorded by tools/planning/world_ablation.py for model ai_captain
# (blue team: world model models/hrrt/ai_captain/world.pddl, error rate 0.0, seed 0; approval: all; levels 4 only).
format: hrrt-session/1
model: ai_captain
answers:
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
