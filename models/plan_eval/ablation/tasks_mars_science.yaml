# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: mars_science
generator_version: 1
seeds:
  - 1
n: 200
tasks:
  - id: mars_science-1-000
    goal_name: survey_and_sample
    cases:
      - wheel_damage
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-1-001
    goal_name: collect_sample
    cases:
      - dust_storm
      - battery_low
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, drill_fault
  - id: mars_science-1-002
    goal_name: scout_site
    cases:
      - comm_blackout
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage
  - id: mars_science-1-003
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - battery_low
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low
  - id: mars_science-1-004
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, drill_fault
  - id: mars_science-1-005
    goal_name: scout_site
    cases:
      - dust_storm
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-1-006
    goal_name: scout_site
    cases:
      - comm_blackout
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-007
    goal_name: collect_sample
    cases:
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-1-008
    goal_name: survey_and_sample
    cases:
      - wheel_damage
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale, drill_fault
  - id: mars_science-1-009
    goal_name: collect_sample
    cases:
      - dust_storm
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage
  - id: mars_science-1-010
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage, plan_stale
  - id: mars_science-1-011
    goal_name: survey_and_sample
    cases:
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-012
    goal_name: scout_site
    cases:
      - comm_blackout
      - dust_storm
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, plan_stale
  - id: mars_science-1-013
    goal_name: scout_site
    cases:
      - wheel_damage
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: wheel_damage, drill_fault
  - id: mars_science-1-014
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-015
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-016
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, plan_stale, drill_fault
  - id: mars_science-1-017
    goal_name: scout_site
    cases:
      - comm_blackout
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-018
    goal_name: scout_site
    cases:
      - comm_blackout
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, plan_stale
  - id: mars_science-1-019
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, drill_fault
  - id: mars_science-1-020
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-021
    goal_name: collect_sample
    cases:
      - dust_storm
      - battery_low
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, wheel_damage
  - id: mars_science-1-022
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - wheel_damage
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage, drill_fault
  - id: mars_science-1-023
    goal_name: collect_sample
    cases:
      - comm_blackout
      - dust_storm
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, drill_fault
  - id: mars_science-1-024
    goal_name: collect_sample
    cases:
      - dust_storm
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-1-025
    goal_name: scout_site
    cases:
      - wheel_damage
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale
  - id: mars_science-1-026
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-027
    goal_name: survey_and_sample
    cases:
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-1-028
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-029
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low
  - id: mars_science-1-030
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, plan_stale
  - id: mars_science-1-031
    goal_name: scout_site
    cases:
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-032
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-033
    goal_name: survey_and_sample
    cases:
      - comm_blackout
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-034
    goal_name: collect_sample
    cases:
      - dust_storm
      - battery_low
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, plan_stale
  - id: mars_science-1-035
    goal_name: collect_sample
    cases:
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-036
    goal_name: scout_site
    cases:
      - battery_low
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage
  - id: mars_science-1-037
    goal_name: collect_sample
    cases:
      - dust_storm
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, drill_fault
  - id: mars_science-1-038
    goal_name: scout_site
    cases:
      - comm_blackout
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-039
    goal_name: scout_site
    cases:
      - comm_blackout
      - dust_storm
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, battery_low
  - id: mars_science-1-040
    goal_name: survey_and_sample
    cases:
      - battery_low
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale
  - id: mars_science-1-041
    goal_name: scout_site
    cases:
      - battery_low
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage
  - id: mars_science-1-042
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-043
    goal_name: collect_sample
    cases:
      - comm_blackout
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, drill_fault
  - id: mars_science-1-044
    goal_name: scout_site
    cases:
      - battery_low
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage
  - id: mars_science-1-045
    goal_name: scout_site
    cases:
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-1-046
    goal_name: scout_site
    cases:
      - comm_blackout
      - wheel_damage
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, plan_stale
  - id: mars_science-1-047
    goal_name: scout_site
    cases:
      - dust_storm
      - wheel_damage
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage, plan_stale
  - id: mars_science-1-048
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-049
    goal_name: collect_sample
    cases:
      - dust_storm
      - wheel_damage
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage, drill_fault
  - id: mars_science-1-050
    goal_name: collect_sample
    cases:
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-051
    goal_name: scout_site
    cases:
      - dust_storm
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low
  - id: mars_science-1-052
    goal_name: survey_and_sample
    cases:
      - wheel_damage
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-1-053
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-054
    goal_name: collect_sample
    cases:
      - dust_storm
      - wheel_damage
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage, plan_stale
  - id: mars_science-1-055
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-056
    goal_name: survey_and_sample
    cases:
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-057
    goal_name: survey_and_sample
    cases:
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale, drill_fault
  - id: mars_science-1-058
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, plan_stale
  - id: mars_science-1-059
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-1-060
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-061
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-062
    goal_name: scout_site
    cases:
      - dust_storm
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low
  - id: mars_science-1-063
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-064
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
      - battery_low
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, battery_low
  - id: mars_science-1-065
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-066
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, drill_fault
  - id: mars_science-1-067
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - battery_low
      - wheel_damage
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, wheel_damage
  - id: mars_science-1-068
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-069
    goal_name: scout_site
    cases:
      - battery_low
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, drill_fault
  - id: mars_science-1-070
    goal_name: scout_site
    cases:
      - dust_storm
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage
  - id: mars_science-1-071
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-072
    goal_name: collect_sample
    cases:
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-1-073
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-074
    goal_name: collect_sample
    cases:
      - wheel_damage
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale
  - id: mars_science-1-075
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-076
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low
  - id: mars_science-1-077
    goal_name: collect_sample
    cases:
      - battery_low
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage
  - id: mars_science-1-078
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-079
    goal_name: scout_site
    cases:
      - dust_storm
      - battery_low
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, plan_stale
  - id: mars_science-1-080
    goal_name: survey_and_sample
    cases:
      - comm_blackout
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-081
    goal_name: scout_site
    cases:
      - dust_storm
      - battery_low
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, wheel_damage
  - id: mars_science-1-082
    goal_name: collect_sample
    cases:
      - battery_low
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, drill_fault
  - id: mars_science-1-083
    goal_name: survey_and_sample
    cases:
      - comm_blackout
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-084
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-085
    goal_name: survey_and_sample
    cases:
      - comm_blackout
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-086
    goal_name: collect_sample
    cases:
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-087
    goal_name: scout_site
    cases:
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-088
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-089
    goal_name: survey_and_sample
    cases:
      - battery_low
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage, plan_stale
  - id: mars_science-1-090
    goal_name: survey_and_sample
    cases:
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-091
    goal_name: scout_site
    cases:
      - battery_low
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, drill_fault
  - id: mars_science-1-092
    goal_name: collect_sample
    cases:
      - comm_blackout
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage
  - id: mars_science-1-093
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-094
    goal_name: collect_sample
    cases:
      - dust_storm
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-1-095
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-096
    goal_name: collect_sample
    cases:
      - dust_storm
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage
  - id: mars_science-1-097
    goal_name: scout_site
    cases:
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-098
    goal_name: scout_site
    cases:
      - comm_blackout
      - plan_stale
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, plan_stale, drill_fault
  - id: mars_science-1-099
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-100
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-101
    goal_name: collect_sample
    cases:
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-102
    goal_name: scout_site
    cases:
      - dust_storm
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-1-103
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-104
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-105
    goal_name: collect_sample
    cases:
      - battery_low
      - plan_stale
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale, drill_fault
  - id: mars_science-1-106
    goal_name: scout_site
    cases:
      - dust_storm
      - wheel_damage
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage, plan_stale
  - id: mars_science-1-107
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-108
    goal_name: scout_site
    cases:
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-109
    goal_name: survey_and_sample
    cases:
      - wheel_damage
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale, drill_fault
  - id: mars_science-1-110
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-111
    goal_name: collect_sample
    cases:
      - battery_low
      - wheel_damage
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage, drill_fault
  - id: mars_science-1-112
    goal_name: collect_sample
    cases:
      - comm_blackout
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-113
    goal_name: collect_sample
    cases:
      - battery_low
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, drill_fault
  - id: mars_science-1-114
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-115
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-116
    goal_name: collect_sample
    cases:
      - dust_storm
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage
  - id: mars_science-1-117
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-118
    goal_name: scout_site
    cases:
      - comm_blackout
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, drill_fault
  - id: mars_science-1-119
    goal_name: collect_sample
    cases:
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale
  - id: mars_science-1-120
    goal_name: collect_sample
    cases:
      - comm_blackout
      - dust_storm
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, battery_low
  - id: mars_science-1-121
    goal_name: scout_site
    cases:
      - comm_blackout
      - battery_low
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, drill_fault
  - id: mars_science-1-122
    goal_name: survey_and_sample
    cases:
      - battery_low
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, drill_fault
  - id: mars_science-1-123
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-124
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-125
    goal_name: scout_site
    cases:
      - comm_blackout
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout
  - id: mars_science-1-126
    goal_name: collect_sample
    cases:
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-127
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-128
    goal_name: scout_site
    cases:
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-129
    goal_name: scout_site
    cases:
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-130
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, drill_fault
  - id: mars_science-1-131
    goal_name: collect_sample
    cases:
      - plan_stale
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale, drill_fault
  - id: mars_science-1-132
    goal_name: survey_and_sample
    cases:
      - battery_low
      - wheel_damage
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage, drill_fault
  - id: mars_science-1-133
    goal_name: collect_sample
    cases:
      - battery_low
      - plan_stale
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale, drill_fault
  - id: mars_science-1-134
    goal_name: collect_sample
    cases:
      - comm_blackout
      - dust_storm
      - battery_low
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, battery_low
  - id: mars_science-1-135
    goal_name: collect_sample
    cases:
      - comm_blackout
      - dust_storm
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-1-136
    goal_name: survey_and_sample
    cases:
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-137
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-138
    goal_name: collect_sample
    cases:
      - wheel_damage
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, drill_fault
  - id: mars_science-1-139
    goal_name: collect_sample
    cases:
      - comm_blackout
      - wheel_damage
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, drill_fault
  - id: mars_science-1-140
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-141
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, drill_fault
  - id: mars_science-1-142
    goal_name: survey_and_sample
    cases:
      - battery_low
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-143
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, wheel_damage
  - id: mars_science-1-144
    goal_name: scout_site
    cases:
      - battery_low
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage
  - id: mars_science-1-145
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-146
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-147
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-148
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-149
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-150
    goal_name: survey_and_sample
    cases:
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm
  - id: mars_science-1-151
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-152
    goal_name: survey_and_sample
    cases:
      - battery_low
      - wheel_damage
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage, drill_fault
  - id: mars_science-1-153
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, plan_stale
  - id: mars_science-1-154
    goal_name: survey_and_sample
    cases:
      - battery_low
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage, plan_stale
  - id: mars_science-1-155
    goal_name: survey_and_sample
    cases:
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-156
    goal_name: scout_site
    cases:
      - dust_storm
      - plan_stale
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: dust_storm, plan_stale
  - id: mars_science-1-157
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - battery_low
      - wheel_damage
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, battery_low, wheel_damage
  - id: mars_science-1-158
    goal_name: scout_site
    cases:
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-159
    goal_name: scout_site
    cases:
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-160
    goal_name: collect_sample
    cases:
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-161
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, plan_stale
  - id: mars_science-1-162
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, wheel_damage
  - id: mars_science-1-163
    goal_name: survey_and_sample
    cases:
      - dust_storm
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, plan_stale
  - id: mars_science-1-164
    goal_name: collect_sample
    cases:
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-1-165
    goal_name: survey_and_sample
    cases:
      - battery_low
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, wheel_damage, plan_stale
  - id: mars_science-1-166
    goal_name: collect_sample
    cases:
      - comm_blackout
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, plan_stale
  - id: mars_science-1-167
    goal_name: survey_and_sample
    cases:
      - wheel_damage
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale, drill_fault
  - id: mars_science-1-168
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-169
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-170
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-171
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-172
    goal_name: collect_sample
    cases:
      - comm_blackout
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage
  - id: mars_science-1-173
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-174
    goal_name: survey_and_sample
    cases:
      - battery_low
      - plan_stale
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale, drill_fault
  - id: mars_science-1-175
    goal_name: survey_and_sample
    cases:
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-176
    goal_name: collect_sample
    cases:
      - battery_low
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: battery_low, plan_stale
  - id: mars_science-1-177
    goal_name: scout_site
    cases:
      - comm_blackout
      - battery_low
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, drill_fault
  - id: mars_science-1-178
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-1-179
    goal_name: collect_sample
    cases:
      - dust_storm
      - wheel_damage
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage, drill_fault
  - id: mars_science-1-180
    goal_name: collect_sample
    cases:
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale
  - id: mars_science-1-181
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-182
    goal_name: scout_site
    cases:
      - wheel_damage
      - plan_stale
      - drill_fault
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: wheel_damage, plan_stale, drill_fault
  - id: mars_science-1-183
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - wheel_damage
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage
  - id: mars_science-1-184
    goal_name: scout_site
    cases:
      - wheel_damage
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: wheel_damage
  - id: mars_science-1-185
    goal_name: scout_site
    cases:
      - comm_blackout
      - dust_storm
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm, battery_low
  - id: mars_science-1-186
    goal_name: survey_and_sample
    cases:
      - wheel_damage
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, drill_fault
  - id: mars_science-1-187
    goal_name: collect_sample
    cases:
      - comm_blackout
      - battery_low
      - plan_stale
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, battery_low, plan_stale
  - id: mars_science-1-188
    goal_name: survey_and_sample
    cases: []
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-189
    goal_name: survey_and_sample
    cases:
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: drill_fault
  - id: mars_science-1-190
    goal_name: scout_site
    cases:
      - comm_blackout
      - dust_storm
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-1-191
    goal_name: collect_sample
    cases: []
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: 'true'
  - id: mars_science-1-192
    goal_name: scout_site
    cases:
      - battery_low
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: battery_low
  - id: mars_science-1-193
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - drill_fault
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, drill_fault
  - id: mars_science-1-194
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - dust_storm
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, dust_storm
  - id: mars_science-1-195
    goal_name: survey_and_sample
    cases:
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: plan_stale
  - id: mars_science-1-196
    goal_name: survey_and_sample
    cases:
      - comm_blackout
      - wheel_damage
      - plan_stale
    goal: site_mapped, sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: comm_blackout, wheel_damage, plan_stale
  - id: mars_science-1-197
    goal_name: collect_sample
    cases:
      - wheel_damage
      - drill_fault
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: wheel_damage, drill_fault
  - id: mars_science-1-198
    goal_name: collect_sample
    cases:
      - dust_storm
      - wheel_damage
    goal: sample=cached, rover=at_base, drone=docked, drill=stowed
    initial_changes: dust_storm, wheel_damage
  - id: mars_science-1-199
    goal_name: scout_site
    cases: []
    goal: site_mapped, drone=docked, drill=stowed
    initial_changes: 'true'
