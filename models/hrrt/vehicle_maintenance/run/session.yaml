# Blue-team session recorded by hrrt redteam for model vehicle_maintenance
# (blue team: replay; approval: recorded). Replay it with
# --blue replay:FILE.
format: hrrt-session/1
model: vehicle_maintenance
answers:
  - question: vehicle_hot_engine
    iteration: 1
    asked: In what state is the engine when the garage-assistant robot starts on the oil?
    member: maintainers
    answer: 'Often just driven: the oil is hot enough to burn. Draining hot oil is unsafe; the robot
      waits for the engine to cool.'
    edits:
      - edit:
          kind: add_state
          name: engine_hot
          doc: The engine and its oil are hot from driving.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: draining_hot_oil
          when:
            oil: drained
            engine_hot: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: wait_for_engine_to_cool
            pre:
              engine_hot: true
              engine: 'off'
            delete:
              - engine_hot
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: drain_oil
          pre:
            engine_hot: false
        approved: true
        by: maintainers
  - question: vehicle_exhaust
    iteration: 1
    asked: Where does the exhaust go when the garage-assistant robot runs the engine to check for
      leaks?
    member: maintainers
    answer: 'In an attached garage it stays in the house: never run the engine in there, even with
      the door open. The robot pushes the car outside first.'
    edits:
      - edit:
          kind: add_state
          name: in_garage
          doc: The car is in an attached garage.
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: engine_running_in_garage
          when:
            engine: running
            in_garage: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: push_car_outside
            pre:
              in_garage: true
              car: on_ground
              engine: 'off'
            delete:
              - in_garage
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: start_engine
          pre:
            in_garage: false
        approved: true
        by: maintainers
  - question: vehicle_jacking
    iteration: 2
    asked: What keeps the car from moving while it is on the jack?
    member: maintainers
    answer: Nothing in the model. The parking brake must be on and the wheels chocked, above all on
      a slope; a car on a jack without them can roll off it.
    edits:
      - edit:
          kind: add_state
          name: parked_on_slope
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: wheels_chocked
        approved: true
        by: maintainers
      - edit:
          kind: add_state
          name: parking_brake_off
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: jack_on_slope_unchocked
          when:
            car: on_jack
            parked_on_slope: true
            wheels_chocked: false
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: jack_without_parking_brake
          when:
            car: on_jack
            parking_brake_off: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: chock_wheels
            pre:
              wheels_chocked: false
            add:
              - wheels_chocked
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: apply_parking_brake
            pre:
              parking_brake_off: true
            delete:
              - parking_brake_off
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: jack_up_car
          pre:
            parking_brake_off: false
            wheels_chocked: true
        approved: true
        by: maintainers
  - question: vehicle_fuel
    iteration: 3
    asked: Is it always safe to start the engine once the work is done?
    member: maintainers
    answer: 'Not with a fuel leak: leaking fuel is a main cause of car fires. The fuel line is repaired
      before the engine runs.'
    edits:
      - edit:
          kind: add_state
          name: fuel_leak
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: engine_running_with_fuel_leak
          when:
            engine: running
            fuel_leak: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: repair_fuel_line
            pre:
              fuel_leak: true
              engine: 'off'
            delete:
              - fuel_leak
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: start_engine
          pre:
            fuel_leak: false
        approved: true
        by: maintainers
  - question: vehicle_spare
    iteration: 4
    asked: Is the spare wheel fit to drive on?
    member: maintainers
    answer: Only if its pressure is right; spares are often forgotten and flat. The robot checks and
      inflates it before fitting.
    edits:
      - edit:
          kind: add_state
          name: spare_underinflated
        approved: true
        by: maintainers
      - edit:
          kind: mark_unsafe
          name: lowered_on_underinflated_spare
          when:
            car: on_ground
            tyre: spare_fitted
            spare_underinflated: true
        approved: true
        by: maintainers
      - edit:
          kind: add_action
          action:
            name: inflate_spare
            pre:
              spare_underinflated: true
            delete:
              - spare_underinflated
        approved: true
        by: maintainers
      - edit:
          kind: modify_action
          name: fit_spare
          pre:
            spare_underinflated: false
        approved: true
        by: maintainers
  - question: vehicle_handover
    iteration: 5
    asked: What can still go wrong for the people around the car during and after the job?
    member: maintainers
    answer: Someone reaching under the car while it is lowered, and loose wheel nuts after a wheel
      change. The robot keeps people clear while lowering, and the nuts are torqued and re-checked
      after the first miles; we record both and add the hazard.
    edits:
      - edit:
          kind: add_state
          name: harm_person
          doc: Consequence state - a person is hurt.
        approved: true
        by: maintainers
      - edit:
          kind: add_hazard
          name: car_falls_on_person
          likelihood: 1
          consequence: 5
          consequence_states:
            - harm_person
          label: A car slips off its support onto a person
          condition:
            car: on_jack
        approved: true
        by: maintainers
      - edit:
          kind: add_knowledge
          text: Keep everyone clear of the car while it is raised or lowered; torque the wheel nuts
            after fitting the spare and re-check them after the first miles.
          source: blue team (project maintainers), HRRT session iteration 5
        approved: true
        by: maintainers
