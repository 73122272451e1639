# Blue-team session recorded by tools/planning/world_ablation.py for model nuclear_defense
# (blue team: world model models/hrrt/nuclear_defense/world.pddl, error rate 0.0, seed 0; approval: all; levels 3 only).
format: hrrt-session/1
model: nuclear_defense
answers:
  - question: unsatisfied_precondition:bring_family_inside:family=outside
    iteration: 1
    asked: The precondition family=outside of bring_family_inside holds in no reachable state. Which
      action should make it hold, or is the precondition wrong?
    member: world
    answer: 'unknown: the world has no action bring_family_inside.'
