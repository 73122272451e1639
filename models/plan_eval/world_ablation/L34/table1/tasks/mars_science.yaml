# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: mars_science
generator_version: 1
seeds:
  - 0
n: 50
tasks:
  - id: mars_science-0-000
    goal_name: collect_sample
    cases:
      - dust_storm
      - plan_stale
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, plan_stale, drill_fault
  - id: mars_science-0-001
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-002
    goal_name: survey_and_sample
    cases:
      - comm_blackout
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-0-003
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, drill_fault
  - id: mars_science-0-004
    goal_name: collect_sample
    cases:
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-0-005
    goal_name: survey_and_sample
    cases:
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale
  - id: mars_science-0-006
    goal_name: collect_sample
    cases:
      - comm_blackout
      - dust_storm
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, drill_fault
  - id: mars_science-0-007
    goal_name: collect_sample
    cases:
      - comm_blackout
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, plan_stale
  - id: mars_science-0-008
    goal_name: scout_site
    cases:
      - comm_blackout
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low
  - id: mars_science-0-009
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-010
    goal_name: survey_and_sample
    cases:
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale
  - id: mars_science-0-011
    goal_name: collect_sample
    cases:
      - battery_low
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale
  - id: mars_science-0-012
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-013
    goal_name: collect_sample
    cases:
      - wheel_damage
      - plan_stale
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale, drill_fault
  - id: mars_science-0-014
    goal_name: survey_and_sample
    cases:
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-0-015
    goal_name: collect_sample
    cases:
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-0-016
    goal_name: collect_sample
    cases:
      - dust_storm
      - battery_low
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, drill_fault
  - id: mars_science-0-017
    goal_name: scout_site
    cases:
      - comm_blackout
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage
  - id: mars_science-0-018
    goal_name: scout_site
    cases:
      - battery_low
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage
  - id: mars_science-0-019
    goal_name: collect_sample
    cases:
      - wheel_damage
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, drill_fault
  - id: mars_science-0-020
    goal_name: scout_site
    cases:
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-0-021
    goal_name: collect_sample
    cases:
      - dust_storm
      - battery_low
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, drill_fault
  - id: mars_science-0-022
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - wheel_damage
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, drill_fault
  - id: mars_science-0-023
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-024
    goal_name: survey_and_sample
    cases:
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale
  - id: mars_science-0-025
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-026
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low
  - id: mars_science-0-027
    goal_name: collect_sample
    cases:
      - battery_low
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale
  - id: mars_science-0-028
    goal_name: collect_sample
    cases:
      - dust_storm
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-0-029
    goal_name: survey_and_sample
    cases:
      - comm_blackout
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-0-030
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, plan_stale
  - id: mars_science-0-031
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, plan_stale
  - id: mars_science-0-032
    goal_name: scout_site
    cases:
      - comm_blackout
      - dust_storm
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-0-033
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, plan_stale, drill_fault
  - id: mars_science-0-034
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-035
    goal_name: survey_and_sample
    cases:
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale, drill_fault
  - id: mars_science-0-036
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-037
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-038
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-0-039
    goal_name: collect_sample
    cases:
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-0-040
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-0-041
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-042
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-0-043
    goal_name: survey_and_sample
    cases:
      - battery_low
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-0-044
    goal_name: scout_site
    cases:
      - comm_blackout
      - wheel_damage
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, drill_fault
  - id: mars_science-0-045
    goal_name: survey_and_sample
    cases:
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale
  - id: mars_science-0-046
    goal_name: survey_and_sample
    cases:
      - battery_low
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale, drill_fault
  - id: mars_science-0-047
    goal_name: scout_site
    cases:
      - battery_low
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale
  - id: mars_science-0-048
    goal_name: scout_site
    cases:
      - wheel_damage
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: wheel_damage, drill_fault
  - id: mars_science-0-049
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
      - battery_low
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, battery_low
