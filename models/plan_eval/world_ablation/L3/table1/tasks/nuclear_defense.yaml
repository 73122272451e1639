# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: nuclear_defense
generator_version: 1
seeds:
  - 0
n: 50
tasks:
  - id: nuclear_defense-0-000
    goal_name: bring_family_in
    cases:
      - hvac_on
      - ki_advised
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on, ki_taken
    initial_changes: hvac_on, ki_advised, family=outside
  - id: nuclear_defense-0-001
    goal_name: shelter_family
    cases:
      - family_contaminated
      - hvac_on
      - ki_advised
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on, ki_taken
    initial_changes: fallout_present, contaminated, hvac_on, ki_advised
  - id: nuclear_defense-0-002
    goal_name: bring_family_in
    cases:
      - hvac_on
      - ki_advised
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on, ki_taken, first_aid_given
    initial_changes: hvac_on, ki_advised, family_member_injured, family=outside
  - id: nuclear_defense-0-003
    goal_name: bring_family_in
    cases:
      - ki_advised
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken
    initial_changes: ki_advised, family=outside
  - id: nuclear_defense-0-004
    goal_name: shelter_family
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: 'true'
  - id: nuclear_defense-0-005
    goal_name: shelter_family
    cases:
      - ki_advised
      - basement_flooded
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken
    initial_changes: ki_advised, basement_flooded
  - id: nuclear_defense-0-006
    goal_name: bring_family_in
    cases:
      - hvac_on
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on, first_aid_given
    initial_changes: hvac_on, family_member_injured, family=outside
  - id: nuclear_defense-0-007
    goal_name: shelter_family
    cases:
      - basement_flooded
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: basement_flooded
  - id: nuclear_defense-0-008
    goal_name: bring_family_in
    cases:
      - hvac_on
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on, first_aid_given
    initial_changes: hvac_on, family_member_injured, family=outside
  - id: nuclear_defense-0-009
    goal_name: bring_family_in
    cases:
      - ki_advised
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken
    initial_changes: ki_advised, family=outside
  - id: nuclear_defense-0-010
    goal_name: shelter_family
    cases:
      - ki_advised
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken
    initial_changes: ki_advised
  - id: nuclear_defense-0-011
    goal_name: bring_family_in
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured, family=outside
  - id: nuclear_defense-0-012
    goal_name: bring_family_in
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: family=outside
  - id: nuclear_defense-0-013
    goal_name: bring_family_in
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: family=outside
  - id: nuclear_defense-0-014
    goal_name: shelter_family
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured
  - id: nuclear_defense-0-015
    goal_name: shelter_family
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: 'true'
  - id: nuclear_defense-0-016
    goal_name: shelter_family
    cases:
      - family_contaminated
      - ki_advised
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken, first_aid_given
    initial_changes: fallout_present, contaminated, ki_advised, family_member_injured
  - id: nuclear_defense-0-017
    goal_name: shelter_family
    cases:
      - fallout_present
      - hvac_on
      - basement_flooded
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on
    initial_changes: fallout_present, hvac_on, basement_flooded
  - id: nuclear_defense-0-018
    goal_name: bring_family_in
    cases:
      - ki_advised
      - basement_flooded
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken, first_aid_given
    initial_changes: ki_advised, basement_flooded, family_member_injured, family=outside
  - id: nuclear_defense-0-019
    goal_name: shelter_family
    cases:
      - family_contaminated
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: fallout_present, contaminated, family_member_injured
  - id: nuclear_defense-0-020
    goal_name: shelter_family
    cases:
      - family_contaminated
      - hvac_on
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on, first_aid_given
    initial_changes: fallout_present, contaminated, hvac_on, family_member_injured
  - id: nuclear_defense-0-021
    goal_name: shelter_family
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: 'true'
  - id: nuclear_defense-0-022
    goal_name: shelter_family
    cases:
      - family_contaminated
      - ki_advised
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken
    initial_changes: fallout_present, contaminated, ki_advised
  - id: nuclear_defense-0-023
    goal_name: bring_family_in
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: family=outside
  - id: nuclear_defense-0-024
    goal_name: shelter_family
    cases:
      - fallout_present
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: fallout_present
  - id: nuclear_defense-0-025
    goal_name: shelter_family
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: 'true'
  - id: nuclear_defense-0-026
    goal_name: shelter_family
    cases:
      - family_contaminated
      - hvac_on
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on
    initial_changes: fallout_present, contaminated, hvac_on
  - id: nuclear_defense-0-027
    goal_name: shelter_family
    cases:
      - hvac_on
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on
    initial_changes: hvac_on
  - id: nuclear_defense-0-028
    goal_name: shelter_family
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured
  - id: nuclear_defense-0-029
    goal_name: bring_family_in
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured, family=outside
  - id: nuclear_defense-0-030
    goal_name: bring_family_in
    cases:
      - pet_outside
      - basement_flooded
    goal: family=in_shelter, radio_on, shelter_stocked, not pet_outside
    initial_changes: pet_outside, basement_flooded, family=outside
  - id: nuclear_defense-0-031
    goal_name: shelter_family
    cases:
      - family_contaminated
      - ki_advised
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken, first_aid_given
    initial_changes: fallout_present, contaminated, ki_advised, family_member_injured
  - id: nuclear_defense-0-032
    goal_name: bring_family_in
    cases:
      - pet_outside
      - ki_advised
      - basement_flooded
    goal: family=in_shelter, radio_on, shelter_stocked, not pet_outside, ki_taken
    initial_changes: pet_outside, ki_advised, basement_flooded, family=outside
  - id: nuclear_defense-0-033
    goal_name: shelter_family
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured
  - id: nuclear_defense-0-034
    goal_name: shelter_family
    cases:
      - fallout_present
      - hvac_on
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, not hvac_on, first_aid_given
    initial_changes: fallout_present, hvac_on, family_member_injured
  - id: nuclear_defense-0-035
    goal_name: shelter_family
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured
  - id: nuclear_defense-0-036
    goal_name: shelter_family
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: 'true'
  - id: nuclear_defense-0-037
    goal_name: bring_family_in
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured, family=outside
  - id: nuclear_defense-0-038
    goal_name: bring_family_in
    cases:
      - pet_outside
    goal: family=in_shelter, radio_on, shelter_stocked, not pet_outside
    initial_changes: pet_outside, family=outside
  - id: nuclear_defense-0-039
    goal_name: shelter_family
    cases:
      - pet_outside
      - basement_flooded
    goal: family=in_shelter, radio_on, shelter_stocked, not pet_outside
    initial_changes: pet_outside, basement_flooded
  - id: nuclear_defense-0-040
    goal_name: bring_family_in
    cases:
      - basement_flooded
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: basement_flooded, family=outside
  - id: nuclear_defense-0-041
    goal_name: bring_family_in
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: family=outside
  - id: nuclear_defense-0-042
    goal_name: bring_family_in
    cases:
      - basement_flooded
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: basement_flooded, family_member_injured, family=outside
  - id: nuclear_defense-0-043
    goal_name: bring_family_in
    cases:
      - pet_outside
      - basement_flooded
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, not pet_outside, first_aid_given
    initial_changes: pet_outside, basement_flooded, family_member_injured, family=outside
  - id: nuclear_defense-0-044
    goal_name: shelter_family
    cases:
      - ki_advised
    goal: family=in_shelter, radio_on, shelter_stocked, ki_taken
    initial_changes: ki_advised
  - id: nuclear_defense-0-045
    goal_name: bring_family_in
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: family=outside
  - id: nuclear_defense-0-046
    goal_name: bring_family_in
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: family=outside
  - id: nuclear_defense-0-047
    goal_name: shelter_family
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: 'true'
  - id: nuclear_defense-0-048
    goal_name: bring_family_in
    cases:
      - family_member_injured
    goal: family=in_shelter, radio_on, shelter_stocked, first_aid_given
    initial_changes: family_member_injured, family=outside
  - id: nuclear_defense-0-049
    goal_name: bring_family_in
    cases: []
    goal: family=in_shelter, radio_on, shelter_stocked
    initial_changes: family=outside
