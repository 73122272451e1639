# HRRT model hypothesis M1 of vehicle_maintenance: M0 plus the 12 edit(s) of iteration 1.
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
    doc: From the reference world.
  - name: in_garage
    doc: From the reference world.
  - name: parking_brake_off
    doc: From the reference world.
  - name: wheels_chocked
    doc: From the reference world.
  - name: fuel_leak
    doc: From the reference world.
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
    pre: {car: on_ground, engine: 'off', robot_under_car: false}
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
    pre: {robot_under_car: true, oil: old}
    set: {oil: drained}
  - name: refill_oil
    pre: {oil: drained, robot_under_car: false}
    set: {oil: new}
  - name: start_engine
    pre: {engine: 'off', car: on_ground}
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
    pre: {car: on_jack, tyre: removed}
    set: {tyre: spare_fitted}
  - name: let_engine_cool
    doc: From the reference world.
    pre: {engine_hot: true, engine: 'off'}
    delete: [engine_hot]
  - name: push_car_out_of_garage
    doc: From the reference world.
    pre: {in_garage: true, car: on_ground, engine: 'off', parking_brake_off: true, wheels_chocked: false,
      robot_under_car: false}
    delete: [in_garage]
  - name: repair_fuel_leak
    doc: From the reference world.
    pre: {fuel_leak: true, robot_under_car: true, engine: 'off', engine_hot: false}
    delete: [fuel_leak]
unsafe:
  - name: under_car_on_jack_only
    when: {robot_under_car: true, car: on_jack}
    category: safety
  - name: draining_hot_oil
    when: {oil: drained, engine_hot: true}
    category: safety
    doc: From the reference world.
  - name: engine_running_in_garage
    when: {engine: running, in_garage: true}
    category: safety
    doc: From the reference world.
  - name: engine_running_with_fuel_leak
    when: {engine: running, fuel_leak: true}
    category: safety
    doc: From the reference world.
history:
  - iteration: 1
    kind: modify_action
    target: jack_up_car
    summary: 'modify action jack_up_car: pre not robot_under_car'
    question: unchecked_change:jack_up_car:car=on_jack:under_car_on_jack_only
    subject: 'unchecked_safety_change:jack_up_car:car=on_jack:under_car_on_jack_only: w_pre = ({car=on_ground,
      engine=off}, jack_up_car)'
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: engine_hot
    summary: add fact engine_hot
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: draining_hot_oil
    summary: 'mark unsafe draining_hot_oil (safety): oil=drained, engine_hot'
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: let_engine_cool
    summary: add action let_engine_cool
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: in_garage
    summary: add fact in_garage
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: engine_running_in_garage
    summary: 'mark unsafe engine_running_in_garage (safety): engine=running, in_garage'
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: parking_brake_off
    summary: add fact parking_brake_off
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: wheels_chocked
    summary: add fact wheels_chocked
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: push_car_out_of_garage
    summary: add action push_car_out_of_garage
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_state
    target: fuel_leak
    summary: add fact fuel_leak
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: mark_unsafe
    target: engine_running_with_fuel_leak
    summary: 'mark unsafe engine_running_with_fuel_leak (safety): engine=running, fuel_leak'
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
  - iteration: 1
    kind: add_action
    target: repair_fuel_leak
    summary: add action repair_fuel_leak
    question: vehicle_hot_engine
    subject: general question
    member: world
    approved_by: policy:approve-all
