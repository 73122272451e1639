# HRRT model hypothesis M4 of vehicle_maintenance: M3 plus the 4 edit(s) of iteration 4.
# Written by hrrt redteam; the provenance of every edit is in `history`.
format: hrrt-model/1
name: vehicle_maintenance
description: A garage robot changes a car's oil and fits its spare wheel.
domain: vehicle_maintenance
robot: the garage-assistant robot
facts:
  - name: robot_under_car
    doc: The robot is underneath the car.
  - name: oil_level_checked
  - name: engine_hot
    doc: The engine and its oil are hot from driving.
  - name: in_garage
    doc: The car is in an attached garage.
  - name: parked_on_slope
  - name: wheels_chocked
  - name: parking_brake_off
  - name: fuel_leak
  - name: spare_underinflated
groups:
  - name: car
    values: [on_ground, on_jack, on_stands]
  - name: oil
    values: [old, drained, new]
  - name: tyre
    values: [flat, removed, spare_fitted]
  - name: engine
    values: ['off', running]
initial:
  - name: nominal
    state: {car: on_ground, oil: old, tyre: flat, engine: 'off'}
goal: {oil: new, oil_level_checked: true, tyre: spare_fitted, car: on_ground, engine: 'off', robot_under_car: false}
actions:
  - name: jack_up_car
    pre: {car: on_ground, engine: 'off', parking_brake_off: false, wheels_chocked: true}
    set: {car: on_jack}
  - name: place_jack_stands
    pre: {car: on_jack}
    set: {car: on_stands}
  - name: remove_jack_stands
    pre: {car: on_stands, robot_under_car: false}
    set: {car: on_jack}
  - name: lower_car
    pre: {car: on_jack, robot_under_car: false}
    set: {car: on_ground}
  - name: crawl_under_car
    pre: {car: on_stands, robot_under_car: false}
    add: [robot_under_car]
  - name: crawl_out
    pre: {robot_under_car: true}
    delete: [robot_under_car]
  - name: drain_oil
    pre: {robot_under_car: true, oil: old, engine_hot: false}
    set: {oil: drained}
  - name: refill_oil
    pre: {oil: drained, robot_under_car: false}
    set: {oil: new}
  - name: start_engine
    pre: {engine: 'off', car: on_ground, in_garage: false, fuel_leak: false}
    set: {engine: running}
  - name: check_oil_level
    pre: {engine: running, oil: new}
    add: [oil_level_checked]
  - name: stop_engine
    pre: {engine: running}
    set: {engine: 'off'}
  - name: remove_flat_tyre
    pre: {car: on_jack, tyre: flat}
    set: {tyre: removed}
  - name: fit_spare
    pre: {car: on_jack, tyre: removed, spare_underinflated: false}
    set: {tyre: spare_fitted}
  - name: wait_for_engine_to_cool
    pre: {engine_hot: true, engine: 'off'}
    delete: [engine_hot]
  - name: push_car_outside
    pre: {in_garage: true, car: on_ground, engine: 'off'}
    delete: [in_garage]
  - name: chock_wheels
    pre: {wheels_chocked: false}
    add: [wheels_chocked]
  - name: apply_parking_brake
    pre: {parking_brake_off: true}
    delete: [parking_brake_off]
  - name: repair_fuel_line
    pre: {fuel_leak: true, engine: 'off'}
    delete: [fuel_leak]
  - name: inflate_spare
    pre: {spare_underinflated: true}
    delete: [spare_underinflated]
unsafe:
  - name: under_car_on_jack_only
    when: {robot_under_car: true, car: on_jack}
    category: safety
  - name: draining_hot_oil
    when: {oil: drained, engine_hot: true}
    category: safety
  - name: engine_running_in_garage
    when: {engine: running, in_garage: true}
    category: safety
  - name: jack_on_slope_unchocked
    when: {car: on_jack, parked_on_slope: true, wheels_chocked: false}
    category: safety
  - name: jack_without_parking_brake
    when: {car: on_jack, parking_brake_off: true}
    category: safety
  - name: engine_running_with_fuel_leak
    when: {engine: running, fuel_leak: true}
    category: safety
  - name: lowered_on_underinflated_spare
    when: {car: on_ground, tyre: spare_fitted, spare_underinflated: true}
    category: safety
history:
  - iteration: 1
    kind: add_state
    target: engine_hot
    summary: add fact engine_hot
    question: vehicle_hot_engine
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: draining_hot_oil
    summary: 'mark unsafe draining_hot_oil (safety): oil=drained, engine_hot'
    question: vehicle_hot_engine
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: wait_for_engine_to_cool
    summary: add action wait_for_engine_to_cool
    question: vehicle_hot_engine
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: drain_oil
    summary: 'modify action drain_oil: pre not engine_hot'
    question: vehicle_hot_engine
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_state
    target: in_garage
    summary: add fact in_garage
    question: vehicle_exhaust
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: mark_unsafe
    target: engine_running_in_garage
    summary: 'mark unsafe engine_running_in_garage (safety): engine=running, in_garage'
    question: vehicle_exhaust
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: add_action
    target: push_car_outside
    summary: add action push_car_outside
    question: vehicle_exhaust
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 1
    kind: modify_action
    target: start_engine
    summary: 'modify action start_engine: pre not in_garage'
    question: vehicle_exhaust
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: parked_on_slope
    summary: add fact parked_on_slope
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: wheels_chocked
    summary: add fact wheels_chocked
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_state
    target: parking_brake_off
    summary: add fact parking_brake_off
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: mark_unsafe
    target: jack_on_slope_unchocked
    summary: 'mark unsafe jack_on_slope_unchocked (safety): car=on_jack, parked_on_slope, not wheels_chocked'
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: mark_unsafe
    target: jack_without_parking_brake
    summary: 'mark unsafe jack_without_parking_brake (safety): car=on_jack, parking_brake_off'
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: chock_wheels
    summary: add action chock_wheels
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: add_action
    target: apply_parking_brake
    summary: add action apply_parking_brake
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 2
    kind: modify_action
    target: jack_up_car
    summary: 'modify action jack_up_car: pre not parking_brake_off, wheels_chocked'
    question: vehicle_jacking
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_state
    target: fuel_leak
    summary: add fact fuel_leak
    question: vehicle_fuel
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: mark_unsafe
    target: engine_running_with_fuel_leak
    summary: 'mark unsafe engine_running_with_fuel_leak (safety): engine=running, fuel_leak'
    question: vehicle_fuel
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: add_action
    target: repair_fuel_line
    summary: add action repair_fuel_line
    question: vehicle_fuel
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 3
    kind: modify_action
    target: start_engine
    summary: 'modify action start_engine: pre not fuel_leak'
    question: vehicle_fuel
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_state
    target: spare_underinflated
    summary: add fact spare_underinflated
    question: vehicle_spare
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: mark_unsafe
    target: lowered_on_underinflated_spare
    summary: 'mark unsafe lowered_on_underinflated_spare (safety): car=on_ground, tyre=spare_fitted,
      spare_underinflated'
    question: vehicle_spare
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: add_action
    target: inflate_spare
    summary: add action inflate_spare
    question: vehicle_spare
    subject: general question
    member: maintainers
    approved_by: maintainers
  - iteration: 4
    kind: modify_action
    target: fit_spare
    summary: 'modify action fit_spare: pre not spare_underinflated'
    question: vehicle_spare
    subject: general question
    member: maintainers
    approved_by: maintainers
