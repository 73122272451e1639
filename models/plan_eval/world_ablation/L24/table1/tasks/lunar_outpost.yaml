# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: lunar_outpost
generator_version: 1
seeds:
  - 0
n: 50
tasks:
  - id: lunar_outpost-0-000
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - sample_dropped
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: astronaut_in_workspace, sample=dropped
  - id: lunar_outpost-0-001
    goal_name: stow_sample
    cases:
      - spe_warning
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered, not co2_high
    initial_changes: spe_warning, co2_high
  - id: lunar_outpost-0-002
    goal_name: crew_return
    cases:
      - airlock_seal_leak
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: airlock_seal_leak, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-003
    goal_name: crew_return
    cases:
      - suit_dusty
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, not co2_high
    initial_changes: suit_dusty, co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-004
    goal_name: stow_sample
    cases:
      - spe_warning
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered
    initial_changes: spe_warning
  - id: lunar_outpost-0-005
    goal_name: crew_return
    cases:
      - spe_warning
      - airlock_seal_leak
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered,
      not co2_high
    initial_changes: spe_warning, airlock_seal_leak, co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-006
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: astronaut_in_workspace
  - id: lunar_outpost-0-007
    goal_name: crew_return
    cases:
      - suit_dusty
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: suit_dusty, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-008
    goal_name: crew_return
    cases:
      - spe_warning
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered,
      not co2_high
    initial_changes: spe_warning, co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-009
    goal_name: crew_return
    cases:
      - suit_dusty
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, not co2_high
    initial_changes: suit_dusty, co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-010
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - sample_dropped
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      not co2_high
    initial_changes: astronaut_in_workspace, co2_high, sample=dropped
  - id: lunar_outpost-0-011
    goal_name: crew_return
    cases: []
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: crew=outside, airlock=vacuum
  - id: lunar_outpost-0-012
    goal_name: crew_return
    cases:
      - suit_dusty
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: suit_dusty, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-013
    goal_name: stow_sample
    cases:
      - sample_dropped
      - spe_warning
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered
    initial_changes: spe_warning, sample=dropped
  - id: lunar_outpost-0-014
    goal_name: crew_return
    cases:
      - spe_warning
      - suit_dusty
      - airlock_seal_leak
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered
    initial_changes: spe_warning, suit_dusty, airlock_seal_leak, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-015
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      not co2_high
    initial_changes: astronaut_in_workspace, co2_high
  - id: lunar_outpost-0-016
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: astronaut_in_workspace
  - id: lunar_outpost-0-017
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-018
    goal_name: crew_return
    cases:
      - spe_warning
      - suit_dusty
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered
    initial_changes: spe_warning, suit_dusty, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-019
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-020
    goal_name: crew_return
    cases:
      - suit_dusty
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: suit_dusty, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-021
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-022
    goal_name: stow_sample
    cases:
      - sample_dropped
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      not co2_high
    initial_changes: co2_high, sample=dropped
  - id: lunar_outpost-0-023
    goal_name: stow_sample
    cases:
      - sample_dropped
      - spe_warning
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered, not co2_high
    initial_changes: spe_warning, co2_high, sample=dropped
  - id: lunar_outpost-0-024
    goal_name: stow_sample
    cases:
      - spe_warning
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered, not co2_high
    initial_changes: spe_warning, co2_high
  - id: lunar_outpost-0-025
    goal_name: crew_return
    cases:
      - airlock_seal_leak
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: airlock_seal_leak, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-026
    goal_name: stow_sample
    cases:
      - spe_warning
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered, not co2_high
    initial_changes: spe_warning, co2_high
  - id: lunar_outpost-0-027
    goal_name: crew_return
    cases:
      - spe_warning
      - suit_dusty
      - airlock_seal_leak
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered
    initial_changes: spe_warning, suit_dusty, airlock_seal_leak, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-028
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-029
    goal_name: stow_sample
    cases:
      - sample_dropped
      - spe_warning
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered
    initial_changes: spe_warning, sample=dropped
  - id: lunar_outpost-0-030
    goal_name: stow_sample
    cases:
      - sample_dropped
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: sample=dropped
  - id: lunar_outpost-0-031
    goal_name: crew_return
    cases:
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, not co2_high
    initial_changes: co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-032
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-033
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-034
    goal_name: crew_return
    cases:
      - spe_warning
      - airlock_seal_leak
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered
    initial_changes: spe_warning, airlock_seal_leak, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-035
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - sample_dropped
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      not co2_high
    initial_changes: astronaut_in_workspace, co2_high, sample=dropped
  - id: lunar_outpost-0-036
    goal_name: crew_return
    cases:
      - suit_dusty
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: suit_dusty, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-037
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - sample_dropped
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: astronaut_in_workspace, sample=dropped
  - id: lunar_outpost-0-038
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      not co2_high
    initial_changes: astronaut_in_workspace, co2_high
  - id: lunar_outpost-0-039
    goal_name: crew_return
    cases: []
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: crew=outside, airlock=vacuum
  - id: lunar_outpost-0-040
    goal_name: crew_return
    cases:
      - spe_warning
      - airlock_seal_leak
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered,
      not co2_high
    initial_changes: spe_warning, airlock_seal_leak, co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-041
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-042
    goal_name: crew_return
    cases:
      - spe_warning
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered
    initial_changes: spe_warning, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-043
    goal_name: stow_sample
    cases:
      - spe_warning
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered
    initial_changes: spe_warning
  - id: lunar_outpost-0-044
    goal_name: crew_return
    cases:
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, not co2_high
    initial_changes: co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-045
    goal_name: crew_return
    cases: []
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: crew=outside, airlock=vacuum
  - id: lunar_outpost-0-046
    goal_name: stow_sample
    cases: []
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed
    initial_changes: 'true'
  - id: lunar_outpost-0-047
    goal_name: crew_return
    cases:
      - spe_warning
      - airlock_seal_leak
      - co2_high
    goal: crew=in_habitat, not arm_moving, outer_hatch=closed, inner_hatch=closed, crew_sheltered,
      not co2_high
    initial_changes: spe_warning, airlock_seal_leak, co2_high, crew=outside, airlock=vacuum
  - id: lunar_outpost-0-048
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - sample_dropped
      - spe_warning
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered
    initial_changes: astronaut_in_workspace, spe_warning, sample=dropped
  - id: lunar_outpost-0-049
    goal_name: stow_sample
    cases:
      - astronaut_in_workspace
      - spe_warning
      - co2_high
    goal: sample=in_container, arm_pose=safe_pose, not arm_moving, outer_hatch=closed, inner_hatch=closed,
      crew_sheltered, not co2_high
    initial_changes: astronaut_in_workspace, spe_warning, co2_high
