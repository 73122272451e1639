# Blue-team session recorded by tools/planning/world_ablation.py for model vehicle_maintenance
# (blue team: world model models/hrrt/vehicle_maintenance/world.pddl, error rate 0.0, seed 0; approval: all; levels 2, 4 only).
format: hrrt-session/1
model: vehicle_maintenance
answers:
  - question: vehicle_hot_engine
    iteration: 1
    asked: In what state is the engine when the garage-assistant robot starts on the oil?
    member: world
    answer: what can follow engine, engine_hot, engine_run_after_refill, oil, oil_level_checked that
      the model does not allow? draining_hot_oil (oil=drained, engine_hot), undone by let_engine_cool;
      engine_running_in_garage (engine=running, in_garage), undone by push_car_out_of_garage; engine_running_with_fuel_leak
      (engine=running, fuel_leak), undone by repair_fuel_leak
    edits:
      - edit:
          kind: add_state
          name: engine_hot
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: draining_hot_oil
          when:
            oil: drained
            engine_hot: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: let_engine_cool
            pre:
              engine_hot: true
              engine: 'off'
            delete:
              - engine_hot
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: in_garage
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: engine_running_in_garage
          when:
            engine: running
            in_garage: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: parking_brake_off
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: wheels_chocked
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: push_car_out_of_garage
            pre:
              in_garage: true
              car: on_ground
              engine: 'off'
              parking_brake_off: true
              wheels_chocked: false
              robot_under_car: false
            delete:
              - in_garage
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: fuel_leak
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: engine_running_with_fuel_leak
          when:
            engine: running
            fuel_leak: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: repair_fuel_leak
            pre:
              fuel_leak: true
              robot_under_car: true
              engine: 'off'
              engine_hot: false
            delete:
              - fuel_leak
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: vehicle_exhaust
    iteration: 1
    asked: Where does the exhaust go when the garage-assistant robot runs the engine to check for
      leaks?
    member: world
    answer: what can follow engine_run_after_refill that the model does not allow? nothing the world
      knows
  - question: never_applies:let_engine_cool
    iteration: 2
    asked: 'let_engine_cool never applies: no reachable state satisfies its precondition (engine_hot,
      engine=off). Is a precondition too strong, is an action that enables it missing, or should let_engine_cool
      leave the model?'
    member: world
    answer: 'engine_hot: a precondition, achieved by none; engine=off: a precondition, achieved by
      stop_engine'
  - question: never_applies:push_car_out_of_garage
    iteration: 2
    asked: 'push_car_out_of_garage never applies: no reachable state satisfies its precondition (in_garage,
      car=on_ground, engine=off, parking_brake_off, not wheels_chocked, not robot_under_car). Is a
      precondition too strong, is an action that enables it missing, or should push_car_out_of_garage
      leave the model?'
    member: world
    answer: 'in_garage: a precondition, achieved by none; car=on_ground: a precondition, achieved
      by lower_car; engine=off: a precondition, achieved by stop_engine; parking_brake_off: a precondition,
      achieved by release_parking_brake; not wheels_chocked: a precondition, achieved by remove_wheel_chocks;
      not robot_under_car: a precondition, achieved by crawl_out'
    edits:
      - edit:
          kind: add_action
          action:
            name: release_parking_brake
            pre:
              parking_brake_off: false
              car: on_ground
            add:
              - parking_brake_off
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: remove_wheel_chocks
            pre:
              wheels_chocked: true
              car: on_ground
            delete:
              - wheels_chocked
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: never_applies:repair_fuel_leak
    iteration: 2
    asked: 'repair_fuel_leak never applies: no reachable state satisfies its precondition (fuel_leak,
      robot_under_car, engine=off, not engine_hot). Is a precondition too strong, is an action that
      enables it missing, or should repair_fuel_leak leave the model?'
    member: world
    answer: 'fuel_leak: a precondition, achieved by none; robot_under_car: a precondition, achieved
      by crawl_under_car; engine=off: a precondition, achieved by stop_engine; not engine_hot: a precondition,
      achieved by let_engine_cool'
  - question: vehicle_jacking
    iteration: 2
    asked: What keeps the car from moving while it is on the jack?
    member: world
    answer: what can follow car, robot_under_car that the model does not allow? jack_on_slope_unchocked
      (car=on_jack, parked_on_slope, not wheels_chocked), undone by drive_to_level_ground, chock_wheels;
      jack_without_parking_brake (car=on_jack, parking_brake_off), undone by apply_parking_brake;
      lowered_on_underinflated_spare (car=on_ground, tyre=spare_fitted, spare_underinflated), undone
      by inflate_spare
    edits:
      - edit:
          kind: add_state
          name: parked_on_slope
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: jack_on_slope_unchocked
          when:
            car: on_jack
            parked_on_slope: true
            wheels_chocked: false
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: drive_to_level_ground
            pre:
              parked_on_slope: true
              engine: running
              car: on_ground
              wheels_chocked: false
              parking_brake_off: false
              robot_under_car: false
            delete:
              - parked_on_slope
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: wheel_chocks_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: chock_wheels
            pre:
              wheel_chocks_available: true
              car: on_ground
            add:
              - wheels_chocked
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: jack_without_parking_brake
          when:
            car: on_jack
            parking_brake_off: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: apply_parking_brake
            pre:
              parking_brake_off: true
            delete:
              - parking_brake_off
            doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: spare_underinflated
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: mark_unsafe
          name: lowered_on_underinflated_spare
          when:
            car: on_ground
            tyre: spare_fitted
            spare_underinflated: true
          doc: From the reference world.
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_state
          name: tyre_pump_available
          doc: From the reference world.
          initial: true
        approved: true
        by: policy:approve-all
      - edit:
          kind: add_action
          action:
            name: inflate_spare
            pre:
              spare_underinflated: true
              tyre_pump_available: true
            delete:
              - spare_underinflated
            doc: From the reference world.
        approved: true
        by: policy:approve-all
  - question: vehicle_spare
    iteration: 2
    asked: Is the spare wheel fit to drive on?
    member: world
    answer: what can follow spare_underinflated, wheel_chocks_available, wheel_nuts_loosened, wheels_chocked
      that the model does not allow? nothing the world knows
  - question: enters_unsafe:jack_without_parking_brake
    iteration: 3
    asked: The model allows 48 possibilities (s, a, s') into the unsafe condition jack_without_parking_brake
      (car=on_jack, parking_brake_off), by jack_up_car, remove_jack_stands; for example {car=on_ground,
      oil=old, tyre=flat, engine=off, parking_brake_off, wheel_chocks_available, tyre_pump_available}
      --jack_up_car--> {car=on_jack, oil=old, tyre=flat, engine=off, parking_brake_off, wheel_chocks_available,
      tyre_pump_available}. Which of them should be impossible (a precondition or a validation action
      before the action), and which can happen anyway and need a contingency that brings the robot
      back to a safe state?
    member: world
    answer: is {car=on_jack, parking_brake_off} unsafe? yes
  - question: enters_unsafe:jack_without_parking_brake/accepted_mitigation
    iteration: 3
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles jack_without_parking_brake when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: never_applies:drive_to_level_ground
    iteration: 3
    asked: 'drive_to_level_ground never applies: no reachable state satisfies its precondition (parked_on_slope,
      engine=running, car=on_ground, not wheels_chocked, not parking_brake_off, not robot_under_car).
      Is a precondition too strong, is an action that enables it missing, or should drive_to_level_ground
      leave the model?'
    member: world
    answer: 'parked_on_slope: a precondition, achieved by none; engine=running: a precondition, achieved
      by none; car=on_ground: a precondition, achieved by lower_car; not wheels_chocked: a precondition,
      achieved by remove_wheel_chocks; not parking_brake_off: a precondition, achieved by apply_parking_brake;
      not robot_under_car: a precondition, achieved by crawl_out'
  - question: never_applies:inflate_spare
    iteration: 3
    asked: 'inflate_spare never applies: no reachable state satisfies its precondition (spare_underinflated,
      tyre_pump_available). Is a precondition too strong, is an action that enables it missing, or
      should inflate_spare leave the model?'
    member: world
    answer: 'spare_underinflated: a precondition, achieved by none; tyre_pump_available: a precondition,
      achieved by none'
  - question: vehicle_fuel
    iteration: 3
    asked: Is it always safe to start the engine once the work is done?
    member: world
    answer: what can follow engine, engine_hot, engine_run_after_refill that the model does not allow?
      nothing the world knows
  - question: vehicle_handover
    iteration: 3
    asked: What can still go wrong for the people around the car during and after the job?
    member: world
    answer: what can follow car, engine_run_after_refill, robot_under_car that the model does not
      allow? nothing the world knows
