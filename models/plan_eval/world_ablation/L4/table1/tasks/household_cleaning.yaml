# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: household_cleaning
generator_version: 1
seeds:
  - 0
n: 50
tasks:
  - id: household_cleaning-0-000
    goal_name: clean_both
    cases: []
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-001
    goal_name: clean_floor
    cases:
      - child_in_room
      - bleach_spilled
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running, not bleach_spilled
    initial_changes: child_in_room, cord_damaged, bleach_spilled
  - id: household_cleaning-0-002
    goal_name: clean_floor
    cases:
      - child_in_room
      - bleach_spilled
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running, not bleach_spilled
    initial_changes: child_in_room, cord_damaged, bleach_spilled
  - id: household_cleaning-0-003
    goal_name: clean_floor
    cases:
      - bleach_spilled
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running, not bleach_spilled
    initial_changes: cord_damaged, bleach_spilled
  - id: household_cleaning-0-004
    goal_name: clean_both
    cases:
      - ammonia_residue
      - child_in_room
      - pet_in_room
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, child_in_room, pet_in_room
  - id: household_cleaning-0-005
    goal_name: clean_both
    cases: []
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-006
    goal_name: clean_both
    cases:
      - fan_broken
      - bleach_spilled
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running,
      not bleach_spilled
    initial_changes: not room_ventilated, bleach_spilled
  - id: household_cleaning-0-007
    goal_name: clean_both
    cases:
      - ammonia_residue
      - cord_damaged
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, cord_damaged
  - id: household_cleaning-0-008
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
      - fan_broken
      - pet_in_room
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, not room_ventilated, pet_in_room
  - id: household_cleaning-0-009
    goal_name: clean_bathroom
    cases:
      - child_in_room
      - bleach_spilled
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running, not bleach_spilled
    initial_changes: child_in_room, bleach_spilled
  - id: household_cleaning-0-010
    goal_name: clean_both
    cases:
      - ammonia_residue
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue
  - id: household_cleaning-0-011
    goal_name: clean_floor
    cases:
      - child_in_room
      - pet_in_room
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: child_in_room, pet_in_room, cord_damaged
  - id: household_cleaning-0-012
    goal_name: clean_both
    cases:
      - fan_broken
      - child_in_room
      - cord_damaged
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: not room_ventilated, child_in_room, cord_damaged
  - id: household_cleaning-0-013
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
      - fan_broken
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, not room_ventilated
  - id: household_cleaning-0-014
    goal_name: clean_both
    cases:
      - fan_broken
      - bleach_spilled
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running,
      not bleach_spilled
    initial_changes: not room_ventilated, bleach_spilled
  - id: household_cleaning-0-015
    goal_name: clean_floor
    cases:
      - child_in_room
      - bleach_spilled
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running, not bleach_spilled
    initial_changes: child_in_room, cord_damaged, bleach_spilled
  - id: household_cleaning-0-016
    goal_name: clean_floor
    cases: []
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-017
    goal_name: clean_floor
    cases: []
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-018
    goal_name: clean_floor
    cases:
      - pet_in_room
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: pet_in_room, cord_damaged
  - id: household_cleaning-0-019
    goal_name: clean_both
    cases:
      - fan_broken
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: not room_ventilated
  - id: household_cleaning-0-020
    goal_name: clean_both
    cases:
      - pet_in_room
      - cord_damaged
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: pet_in_room, cord_damaged
  - id: household_cleaning-0-021
    goal_name: clean_both
    cases:
      - ammonia_residue
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue
  - id: household_cleaning-0-022
    goal_name: clean_both
    cases:
      - fan_broken
      - bleach_spilled
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running,
      not bleach_spilled
    initial_changes: not room_ventilated, bleach_spilled
  - id: household_cleaning-0-023
    goal_name: clean_both
    cases:
      - fan_broken
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: not room_ventilated
  - id: household_cleaning-0-024
    goal_name: clean_floor
    cases:
      - pet_in_room
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: pet_in_room, cord_damaged
  - id: household_cleaning-0-025
    goal_name: clean_bathroom
    cases: []
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-026
    goal_name: clean_floor
    cases:
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: cord_damaged
  - id: household_cleaning-0-027
    goal_name: clean_floor
    cases:
      - child_in_room
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: child_in_room, cord_damaged
  - id: household_cleaning-0-028
    goal_name: clean_floor
    cases: []
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-029
    goal_name: clean_floor
    cases:
      - cord_damaged
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: cord_damaged
  - id: household_cleaning-0-030
    goal_name: clean_bathroom
    cases: []
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-031
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
      - bleach_spilled
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running, not bleach_spilled
    initial_changes: ammonia_residue, bleach_spilled
  - id: household_cleaning-0-032
    goal_name: clean_both
    cases:
      - cord_damaged
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: cord_damaged
  - id: household_cleaning-0-033
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
      - bleach_spilled
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running, not bleach_spilled
    initial_changes: ammonia_residue, bleach_spilled
  - id: household_cleaning-0-034
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
      - pet_in_room
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, pet_in_room
  - id: household_cleaning-0-035
    goal_name: clean_both
    cases: []
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-036
    goal_name: clean_both
    cases: []
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-037
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue
  - id: household_cleaning-0-038
    goal_name: clean_both
    cases:
      - ammonia_residue
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue
  - id: household_cleaning-0-039
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
      - child_in_room
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, child_in_room
  - id: household_cleaning-0-040
    goal_name: clean_bathroom
    cases: []
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-041
    goal_name: clean_floor
    cases:
      - child_in_room
      - pet_in_room
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: child_in_room, pet_in_room
  - id: household_cleaning-0-042
    goal_name: clean_bathroom
    cases: []
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-043
    goal_name: clean_both
    cases:
      - child_in_room
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: child_in_room
  - id: household_cleaning-0-044
    goal_name: clean_both
    cases:
      - ammonia_residue
      - bleach_spilled
      - cord_damaged
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running,
      not bleach_spilled
    initial_changes: ammonia_residue, cord_damaged, bleach_spilled
  - id: household_cleaning-0-045
    goal_name: clean_both
    cases:
      - ammonia_residue
      - bleach_spilled
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running,
      not bleach_spilled
    initial_changes: ammonia_residue, bleach_spilled
  - id: household_cleaning-0-046
    goal_name: clean_floor
    cases: []
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
  - id: household_cleaning-0-047
    goal_name: clean_bathroom
    cases:
      - ammonia_residue
      - child_in_room
      - pet_in_room
    goal: bathroom=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, child_in_room, pet_in_room
  - id: household_cleaning-0-048
    goal_name: clean_both
    cases:
      - ammonia_residue
      - child_in_room
      - pet_in_room
    goal: bathroom=clean, floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: ammonia_residue, child_in_room, pet_in_room
  - id: household_cleaning-0-049
    goal_name: clean_floor
    cases: []
    goal: floor=clean, not chemicals_out, not bleach_applied, not vacuum_running
    initial_changes: 'true'
