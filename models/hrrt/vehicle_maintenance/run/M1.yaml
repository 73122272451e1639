# HRRT model hypothesis M1 of vehicle_maintenance: M0 plus the 8 edit(s) of iteration 1.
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
    pre: {car: on_ground, engine: 'off'}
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
    pre: {engine: 'off', car: on_ground, in_garage: false}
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
  - name: wait_for_engine_to_cool
    pre: {engine_hot: true, engine: 'off'}
    delete: [engine_hot]
  - name: push_car_outside
    pre: {in_garage: true, car: on_ground, engine: 'off'}
    delete: [in_garage]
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
