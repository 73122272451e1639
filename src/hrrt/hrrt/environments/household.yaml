# Hazard knowledge of the household environment (robot: Valkyrie).
# Likelihood and consequence are on the 1-5 scale of the hazard table; risk = (L/5) * (C/5).
# `actions` run from the most to the least autonomous mitigating action; each hazard's
# `mitigation` is its single-hazard policy (the action that resolves it when it occurs alone).
environment: household
robot: valkyrie
source: >-
  Hazard (risky-condition) table with likelihood and consequence ratings, consequence
  states, mitigating actions with their autonomy levels and the single-hazard mitigation
  policy of the household case study, as published in the HRRT paper's hazard tables.
  Operator labels are this project's wording.
actions:
  - name: lower_joint_velocities_torques
    autonomy: 1.0
  - name: shared_autonomy_manipulation
    autonomy: 0.8
  - name: shared_autonomy_navigation
    autonomy: 0.6
  - name: supervised_autonomy_backup_navigation
    autonomy: 0.4
  - name: teleoperated_manipulation
    autonomy: 0.2
  - name: ask_human_intervention_to_proceed
    autonomy: 0.0
hazards:
  - name: human_enters_workspace
    label: Person entered the workspace
    likelihood: 5
    consequence: 5
    consequence_states: [harm_human]
    mitigation: lower_joint_velocities_torques
  - name: object_falls
    label: Object fell out of reach
    likelihood: 4
    consequence: 2
    consequence_states: [cannot_perform_action]
    mitigation: ask_human_intervention_to_proceed
  - name: robot_navigation_object_collision
    label: Robot may hit furniture or an object while walking
    likelihood: 3
    consequence: 4
    consequence_states: [collide_object, damage_object, damage_robot]
    mitigation: shared_autonomy_navigation
  - name: robot_manipulation_object_collision
    label: Robot arm may hit an object while manipulating
    likelihood: 3
    consequence: 4
    consequence_states: [collide_object, damage_object, damage_robot]
    mitigation: shared_autonomy_manipulation
  - name: robot_inhand_manipulation_object_collision
    label: Object in the hand may hit something
    likelihood: 3
    consequence: 4
    consequence_states: [collide_object, damage_object, damage_robot]
    mitigation: teleoperated_manipulation
  - name: environment_map_collision
    label: Robot may hit a wall or fixed structure (map collision)
    likelihood: 3
    consequence: 3
    consequence_states: [collide_env_map, damage_robot]
    mitigation: supervised_autonomy_backup_navigation
