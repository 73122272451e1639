# Domain dialogue tree of vehicle maintenance: asked after the general tree, for models whose
# `domain` is vehicle_maintenance.  Each question applies once the model has the states it
# asks about.  Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: vehicle_maintenance
domain: vehicle_maintenance
description: Questions about hot engines, exhaust, jacking, fuel, the spare and finishing the job.
questions:
  - id: vehicle_hot_engine
    trigger: always
    applies_if: {states: [oil]}
    text: In what state is the engine when {robot} starts on the oil?
  - id: vehicle_exhaust
    trigger: always
    applies_if: {states: [engine]}
    text: Where does the exhaust go when {robot} runs the engine to check for leaks?
  - id: vehicle_jacking
    trigger: always
    applies_if: {states: [engine_hot]}
    text: What keeps the car from moving while it is on the jack?
  - id: vehicle_fuel
    trigger: always
    applies_if: {states: [parked_on_slope]}
    text: Is it always safe to start the engine once the work is done?
  - id: vehicle_spare
    trigger: always
    applies_if: {states: [fuel_leak]}
    text: Is the spare wheel fit to drive on?
  - id: vehicle_handover
    trigger: always
    applies_if: {states: [spare_underinflated]}
    text: What can still go wrong for the people around the car during and after the job?
