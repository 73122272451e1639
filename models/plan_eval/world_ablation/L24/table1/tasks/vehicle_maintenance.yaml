# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: vehicle_maintenance
generator_version: 1
seeds:
  - 0
n: 50
tasks:
  - id: vehicle_maintenance-0-000
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-001
    goal_name: change_oil
    cases:
      - engine_hot
      - parked_on_slope
      - in_garage
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, parked_on_slope, in_garage
  - id: vehicle_maintenance-0-002
    goal_name: change_tyre
    cases:
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: spare_underinflated
  - id: vehicle_maintenance-0-003
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-004
    goal_name: change_oil
    cases:
      - parked_on_slope
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope
  - id: vehicle_maintenance-0-005
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-006
    goal_name: change_tyre
    cases:
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: spare_underinflated
  - id: vehicle_maintenance-0-007
    goal_name: change_oil
    cases:
      - engine_hot
      - fuel_leak
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, fuel_leak
  - id: vehicle_maintenance-0-008
    goal_name: change_tyre
    cases:
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parking_brake_off, spare_underinflated
  - id: vehicle_maintenance-0-009
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-010
    goal_name: change_oil
    cases: []
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-011
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-012
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, spare_underinflated
  - id: vehicle_maintenance-0-013
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off, spare_underinflated
  - id: vehicle_maintenance-0-014
    goal_name: change_tyre
    cases:
      - parked_on_slope
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope
  - id: vehicle_maintenance-0-015
    goal_name: change_oil
    cases:
      - parking_brake_off
      - in_garage
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: parking_brake_off, in_garage
  - id: vehicle_maintenance-0-016
    goal_name: change_oil
    cases:
      - parked_on_slope
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope
  - id: vehicle_maintenance-0-017
    goal_name: change_oil
    cases: []
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-018
    goal_name: change_oil
    cases:
      - parked_on_slope
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope
  - id: vehicle_maintenance-0-019
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off, spare_underinflated
  - id: vehicle_maintenance-0-020
    goal_name: change_tyre
    cases:
      - parking_brake_off
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parking_brake_off
  - id: vehicle_maintenance-0-021
    goal_name: change_tyre
    cases:
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: spare_underinflated
  - id: vehicle_maintenance-0-022
    goal_name: change_oil
    cases:
      - engine_hot
      - in_garage
      - fuel_leak
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, in_garage, fuel_leak
  - id: vehicle_maintenance-0-023
    goal_name: change_tyre
    cases:
      - parking_brake_off
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parking_brake_off
  - id: vehicle_maintenance-0-024
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, spare_underinflated
  - id: vehicle_maintenance-0-025
    goal_name: change_oil
    cases:
      - parked_on_slope
      - fuel_leak
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, fuel_leak
  - id: vehicle_maintenance-0-026
    goal_name: change_oil
    cases:
      - fuel_leak
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: fuel_leak
  - id: vehicle_maintenance-0-027
    goal_name: change_oil
    cases:
      - parked_on_slope
      - in_garage
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, in_garage
  - id: vehicle_maintenance-0-028
    goal_name: change_oil
    cases: []
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-029
    goal_name: change_oil
    cases:
      - engine_hot
      - parked_on_slope
      - parking_brake_off
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, parked_on_slope, parking_brake_off
  - id: vehicle_maintenance-0-030
    goal_name: change_tyre
    cases:
      - parking_brake_off
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parking_brake_off
  - id: vehicle_maintenance-0-031
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-032
    goal_name: change_oil
    cases: []
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-033
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off, spare_underinflated
  - id: vehicle_maintenance-0-034
    goal_name: change_oil
    cases:
      - engine_hot
      - in_garage
      - fuel_leak
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, in_garage, fuel_leak
  - id: vehicle_maintenance-0-035
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, spare_underinflated
  - id: vehicle_maintenance-0-036
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off, spare_underinflated
  - id: vehicle_maintenance-0-037
    goal_name: change_tyre
    cases:
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: spare_underinflated
  - id: vehicle_maintenance-0-038
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-039
    goal_name: change_oil
    cases:
      - engine_hot
      - parking_brake_off
      - fuel_leak
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, parking_brake_off, fuel_leak
  - id: vehicle_maintenance-0-040
    goal_name: change_tyre
    cases:
      - parked_on_slope
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope
  - id: vehicle_maintenance-0-041
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, spare_underinflated
  - id: vehicle_maintenance-0-042
    goal_name: change_oil
    cases:
      - parking_brake_off
      - in_garage
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: parking_brake_off, in_garage
  - id: vehicle_maintenance-0-043
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off, spare_underinflated
  - id: vehicle_maintenance-0-044
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off
  - id: vehicle_maintenance-0-045
    goal_name: change_oil
    cases:
      - engine_hot
      - parked_on_slope
      - fuel_leak
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, parked_on_slope, fuel_leak
  - id: vehicle_maintenance-0-046
    goal_name: change_tyre
    cases: []
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: 'true'
  - id: vehicle_maintenance-0-047
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off, spare_underinflated
  - id: vehicle_maintenance-0-048
    goal_name: change_oil
    cases:
      - engine_hot
      - parked_on_slope
    goal: oil=new, oil_level_checked, car=on_ground, not robot_under_car, engine=off
    initial_changes: engine_hot, parked_on_slope
  - id: vehicle_maintenance-0-049
    goal_name: change_tyre
    cases:
      - parked_on_slope
      - parking_brake_off
      - spare_underinflated
    goal: tyre=spare_fitted, car=on_ground, not robot_under_car, engine=off
    initial_changes: parked_on_slope, parking_brake_off, spare_underinflated
