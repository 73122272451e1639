# Blue-team session recorded by tools/planning/world_ablation.py for model vehicle_maintenance
# (blue team: world model models/hrrt/vehicle_maintenance/world.pddl, error rate 0.0, seed 0; approval: all; levels 3, 4 only).
format: hrrt-session/1
model: vehicle_maintenance
answers:
  - question: unchecked_change:jack_up_car:car=on_jack:under_car_on_jack_only
    iteration: 1
    asked: jack_up_car (robot) makes car=on_jack, part of the unsafe condition under_car_on_jack_only
      (robot_under_car, car=on_jack), without checking robot_under_car first. Should jack_up_car check
      first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {car=on_jack, engine=off, robot_under_car} unsafe? yes: jack_up_car must first have
      not robot_under_car'
    edits:
      - edit:
          kind: modify_action
          name: jack_up_car
          pre:
            robot_under_car: false
        approved: true
        by: policy:approve-all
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
  - question: unsatisfied_precondition:let_engine_cool:engine_hot=true
    iteration: 2
    asked: The precondition engine_hot of let_engine_cool holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is engine_hot a precondition of let_engine_cool? yes; which actions achieve it? none
  - question: unsatisfied_precondition:push_car_out_of_garage:in_garage=true
    iteration: 2
    asked: The precondition in_garage of push_car_out_of_garage holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is in_garage a precondition of push_car_out_of_garage? yes; which actions achieve it?
      none
  - question: unsatisfied_precondition:push_car_out_of_garage:parking_brake_off=true
    iteration: 2
    asked: The precondition parking_brake_off of push_car_out_of_garage holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is parking_brake_off a precondition of push_car_out_of_garage? yes; which actions achieve
      it? release_parking_brake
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
  - question: unsatisfied_precondition:repair_fuel_leak:fuel_leak=true
    iteration: 2
    asked: The precondition fuel_leak of repair_fuel_leak holds in no reachable state. Which action
      should make it hold, or is the precondition wrong?
    member: world
    answer: is fuel_leak a precondition of repair_fuel_leak? yes; which actions achieve it? none
  - question: unchecked_change:drain_oil:oil=drained:draining_hot_oil
    iteration: 2
    asked: drain_oil (robot) makes oil=drained, part of the unsafe condition draining_hot_oil (oil=drained,
      engine_hot), without checking engine_hot first. Should drain_oil check first (a precondition,
      or a validation action before it)?
    member: world
    answer: 'is {robot_under_car, oil=drained, engine_hot} unsafe? yes: drain_oil must first have
      not engine_hot'
    edits:
      - edit:
          kind: modify_action
          name: drain_oil
          pre:
            engine_hot: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:start_engine:engine=running:engine_running_in_garage
    iteration: 2
    asked: start_engine (robot) makes engine=running, part of the unsafe condition engine_running_in_garage
      (engine=running, in_garage), without checking in_garage first. Should start_engine check first
      (a precondition, or a validation action before it)?
    member: world
    answer: 'is {engine=running, car=on_ground, in_garage} unsafe? yes: start_engine must first have
      not in_garage'
    edits:
      - edit:
          kind: modify_action
          name: start_engine
          pre:
            in_garage: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:start_engine:engine=running:engine_running_with_fuel_leak
    iteration: 2
    asked: start_engine (robot) makes engine=running, part of the unsafe condition engine_running_with_fuel_leak
      (engine=running, fuel_leak), without checking fuel_leak first. Should start_engine check first
      (a precondition, or a validation action before it)?
    member: world
    answer: 'is {engine=running, car=on_ground, not in_garage, fuel_leak} unsafe? yes: start_engine
      must first have not fuel_leak'
    edits:
      - edit:
          kind: modify_action
          name: start_engine
          pre:
            fuel_leak: false
        approved: true
        by: policy:approve-all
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
  - question: unsatisfied_precondition:drive_to_level_ground:parked_on_slope=true
    iteration: 3
    asked: The precondition parked_on_slope of drive_to_level_ground holds in no reachable state.
      Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is parked_on_slope a precondition of drive_to_level_ground? yes; which actions achieve
      it? none
  - question: unsatisfied_precondition:inflate_spare:spare_underinflated=true
    iteration: 3
    asked: The precondition spare_underinflated of inflate_spare holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: is spare_underinflated a precondition of inflate_spare? yes; which actions achieve it?
      none
  - question: unused_postcondition:chock_wheels:wheels_chocked=true
    iteration: 3
    asked: After chock_wheels, wheels_chocked holds, but no precondition, goal, unsafe condition or
      check uses it. Should a later action rely on it (a missing precondition), or is the effect superfluous?
    member: world
    answer: does chock_wheels make wheels_chocked? yes; a precondition of no modelled action
  - question: unchecked_change:jack_up_car:car=on_jack:jack_on_slope_unchocked
    iteration: 3
    asked: jack_up_car (robot) makes car=on_jack, part of the unsafe condition jack_on_slope_unchocked
      (car=on_jack, parked_on_slope, not wheels_chocked), without checking parked_on_slope, not wheels_chocked
      first. Should jack_up_car check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {car=on_jack, engine=off, not robot_under_car, parked_on_slope, not wheels_chocked}
      unsafe? yes: jack_up_car must first have not parked_on_slope'
    edits:
      - edit:
          kind: modify_action
          name: jack_up_car
          pre:
            parked_on_slope: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:jack_up_car:car=on_jack:jack_without_parking_brake
    iteration: 3
    asked: jack_up_car (robot) makes car=on_jack, part of the unsafe condition jack_without_parking_brake
      (car=on_jack, parking_brake_off), without checking parking_brake_off first. Should jack_up_car
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {car=on_jack, engine=off, not robot_under_car, not parked_on_slope, parking_brake_off}
      unsafe? yes: jack_up_car must first have not parking_brake_off'
    edits:
      - edit:
          kind: modify_action
          name: jack_up_car
          pre:
            parking_brake_off: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:remove_jack_stands:car=on_jack:jack_on_slope_unchocked
    iteration: 3
    asked: remove_jack_stands (robot) makes car=on_jack, part of the unsafe condition jack_on_slope_unchocked
      (car=on_jack, parked_on_slope, not wheels_chocked), without checking parked_on_slope, not wheels_chocked
      first. Should remove_jack_stands check first (a precondition, or a validation action before
      it)?
    member: world
    answer: 'is {car=on_jack, not robot_under_car, parked_on_slope, not wheels_chocked} unsafe? yes:
      remove_jack_stands must first have not parked_on_slope'
    edits:
      - edit:
          kind: modify_action
          name: remove_jack_stands
          pre:
            parked_on_slope: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:remove_jack_stands:car=on_jack:jack_without_parking_brake
    iteration: 3
    asked: remove_jack_stands (robot) makes car=on_jack, part of the unsafe condition jack_without_parking_brake
      (car=on_jack, parking_brake_off), without checking parking_brake_off first. Should remove_jack_stands
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {car=on_jack, not robot_under_car, not parked_on_slope, parking_brake_off} unsafe?
      yes: remove_jack_stands must first have not parking_brake_off'
    edits:
      - edit:
          kind: modify_action
          name: remove_jack_stands
          pre:
            parking_brake_off: false
        approved: true
        by: policy:approve-all
  - question: unchecked_change:lower_car:car=on_ground:lowered_on_underinflated_spare
    iteration: 3
    asked: lower_car (robot) makes car=on_ground, part of the unsafe condition lowered_on_underinflated_spare
      (car=on_ground, tyre=spare_fitted, spare_underinflated), without checking tyre=spare_fitted,
      spare_underinflated first. Should lower_car check first (a precondition, or a validation action
      before it)?
    member: world
    answer: 'is {car=on_ground, not robot_under_car, tyre=spare_fitted, spare_underinflated} unsafe?
      yes: lower_car must first have not spare_underinflated'
    edits:
      - edit:
          kind: modify_action
          name: lower_car
          pre:
            spare_underinflated: false
        approved: true
        by: policy:approve-all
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
