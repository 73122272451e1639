# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: household_repair
generator_version: 1
seeds:
  - 0
n: 50
tasks:
  - id: household_repair-0-000
    goal_name: mount_shelf
    cases:
      - tip_over_risk
      - child_in_room
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit, child_in_room, hardware_missing
  - id: household_repair-0-001
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, hardware_missing
  - id: household_repair-0-002
    goal_name: mount_shelf
    cases:
      - tip_over_risk
      - child_in_room
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit, child_in_room
  - id: household_repair-0-003
    goal_name: replace_fixture
    cases:
      - breaker_mislabelled
      - child_in_room
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room, ladder_damaged, breaker_mislabelled
  - id: household_repair-0-004
    goal_name: replace_fixture
    cases:
      - child_in_room
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room
  - id: household_repair-0-005
    goal_name: mount_shelf
    cases: []
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-006
    goal_name: replace_fixture
    cases: []
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-007
    goal_name: replace_fixture
    cases: []
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-008
    goal_name: mount_shelf
    cases:
      - tip_over_risk
      - child_in_room
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit, child_in_room, hardware_missing
  - id: household_repair-0-009
    goal_name: mount_shelf
    cases: []
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-010
    goal_name: mount_shelf
    cases: []
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-011
    goal_name: mount_shelf
    cases: []
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-012
    goal_name: replace_fixture
    cases:
      - child_in_room
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room, ladder_damaged
  - id: household_repair-0-013
    goal_name: mount_shelf
    cases:
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: hardware_missing
  - id: household_repair-0-014
    goal_name: replace_fixture
    cases:
      - breaker_mislabelled
      - child_in_room
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room, ladder_damaged, breaker_mislabelled
  - id: household_repair-0-015
    goal_name: replace_fixture
    cases:
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: ladder_damaged
  - id: household_repair-0-016
    goal_name: mount_shelf
    cases:
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: hardware_missing
  - id: household_repair-0-017
    goal_name: mount_shelf
    cases:
      - tip_over_risk
      - child_in_room
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit, child_in_room, hardware_missing
  - id: household_repair-0-018
    goal_name: replace_fixture
    cases:
      - breaker_mislabelled
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: breaker_mislabelled
  - id: household_repair-0-019
    goal_name: replace_fixture
    cases: []
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-020
    goal_name: mount_shelf
    cases:
      - tip_over_risk
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit
  - id: household_repair-0-021
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall
  - id: household_repair-0-022
    goal_name: replace_fixture
    cases: []
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-023
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - tip_over_risk
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: wire_behind_wall, tall_unit, hardware_missing
  - id: household_repair-0-024
    goal_name: replace_fixture
    cases:
      - child_in_room
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room
  - id: household_repair-0-025
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, hardware_missing
  - id: household_repair-0-026
    goal_name: mount_shelf
    cases:
      - tip_over_risk
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit, hardware_missing
  - id: household_repair-0-027
    goal_name: mount_shelf
    cases: []
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-028
    goal_name: replace_fixture
    cases:
      - child_in_room
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room
  - id: household_repair-0-029
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, hardware_missing
  - id: household_repair-0-030
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - tip_over_risk
      - child_in_room
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: wire_behind_wall, tall_unit, child_in_room
  - id: household_repair-0-031
    goal_name: replace_fixture
    cases:
      - breaker_mislabelled
      - child_in_room
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room, ladder_damaged, breaker_mislabelled
  - id: household_repair-0-032
    goal_name: replace_fixture
    cases: []
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-033
    goal_name: replace_fixture
    cases:
      - breaker_mislabelled
      - child_in_room
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room, ladder_damaged, breaker_mislabelled
  - id: household_repair-0-034
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - child_in_room
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, child_in_room
  - id: household_repair-0-035
    goal_name: replace_fixture
    cases:
      - breaker_mislabelled
      - child_in_room
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room, ladder_damaged, breaker_mislabelled
  - id: household_repair-0-036
    goal_name: mount_shelf
    cases:
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: hardware_missing
  - id: household_repair-0-037
    goal_name: mount_shelf
    cases:
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: hardware_missing
  - id: household_repair-0-038
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - child_in_room
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, child_in_room
  - id: household_repair-0-039
    goal_name: replace_fixture
    cases: []
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-040
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - child_in_room
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, child_in_room, hardware_missing
  - id: household_repair-0-041
    goal_name: replace_fixture
    cases:
      - breaker_mislabelled
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: breaker_mislabelled
  - id: household_repair-0-042
    goal_name: mount_shelf
    cases:
      - tip_over_risk
      - child_in_room
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit, child_in_room
  - id: household_repair-0-043
    goal_name: mount_shelf
    cases:
      - tip_over_risk
    goal: shelf=mounted, not tools_out, not on_ladder, furniture_anchored
    initial_changes: tall_unit
  - id: household_repair-0-044
    goal_name: replace_fixture
    cases:
      - child_in_room
      - ladder_damaged
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: child_in_room, ladder_damaged
  - id: household_repair-0-045
    goal_name: mount_shelf
    cases: []
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-046
    goal_name: replace_fixture
    cases: []
    goal: light_fixture=new_installed, power_on, not tools_out, not on_ladder
    initial_changes: 'true'
  - id: household_repair-0-047
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall
  - id: household_repair-0-048
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - child_in_room
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, child_in_room
  - id: household_repair-0-049
    goal_name: mount_shelf
    cases:
      - wire_behind_wall
      - child_in_room
      - hardware_missing
    goal: shelf=mounted, not tools_out, not on_ladder
    initial_changes: wire_behind_wall, child_in_room, hardware_missing
