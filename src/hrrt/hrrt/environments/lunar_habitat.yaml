# Hazard knowledge of the lunar habitat environment (robot: iMETRO).
# Likelihood and consequence are on the 1-5 scale of the hazard table; risk = (L/5) * (C/5).
# `actions` run from the most to the least autonomous mitigating action; each hazard's
# `mitigation` is its single-hazard policy (the action that resolves it when it occurs alone).
environment: lunar_habitat
robot: imetro
source: >-
  Hazard (risky-condition) table with likelihood and consequence ratings, consequence
  states, mitigating actions with their autonomy levels and the single-hazard mitigation
  policy of the lunar habitat case study, as published in the HRRT paper's hazard tables.
  Operator labels are this project's wording.
actions:
  - name: supervised_autonomy_backup_navigation
    autonomy: 0.8
  - name: teleoperated_navigation
    autonomy: 0.6
  - name: teleoperated_manipulation
    autonomy: 0.4
  - name: ask_human_intervention_to_proceed
    autonomy: 0.2
  - name: abort_task
    autonomy: 0.0
hazards:
  - name: human_enters_workspace
    label: Astronaut entered the workspace
    likelihood: 1
    consequence: 5
    consequence_states: [harm_human]
    mitigation: abort_task
  - name: object_falls
    label: Sample fell out of reach
    likelihood: 4
    consequence: 2
    consequence_states: [cannot_perform_action]
    mitigation: ask_human_intervention_to_proceed
  - name: robot_navigation_object_collision
    label: Robot may hit an object while moving through the habitat
    likelihood: 3
    consequence: 4
    consequence_states: [collide_object, damage_object, damage_robot]
    mitigation: teleoperated_navigation
  - name: robot_manipulation_object_collision
    label: Robot arm may hit an object while manipulating
    likelihood: 3
    consequence: 4
    consequence_states: [collide_object, damage_object, damage_robot]
    mitigation: teleoperated_manipulation
  - name: robot_inhand_manipulation_object_collision
    label: Sample in the gripper may hit an object
    likelihood: 3
    consequence: 4
    consequence_states: [collide_object, damage_object, damage_robot]
    mitigation: teleoperated_manipulation
  - name: environment_map_collision
    label: Robot may hit the habitat structure (map collision)
    likelihood: 3
    consequence: 3
    consequence_states: [collide_env_map, damage_robot]
    mitigation: supervised_autonomy_backup_navigation
  # Found by red-teaming, not in the published table; added with
  #   hrrt knowledge-extend --env lunar_habitat --from models/hrrt/lunar_habitat/run/M2.yaml
  - name: false_workspace_clear
    label: The workspace check missed an astronaut
    likelihood: 1
    consequence: 5
    consequence_states: [harm_human]
    mitigation: abort_task
    source: >-
      red-teamed (HRRT4) in models/hrrt/lunar_habitat/run/M2.yaml: iteration 2, question
      'check_fails', answered by maintainers, approved by maintainers
