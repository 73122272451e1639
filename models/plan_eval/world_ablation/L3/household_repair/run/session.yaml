# Blue-team session recorded by tools/planning/world_ablation.py for model household_repair
# (blue team: world model models/hrrt/household_repair/world.pddl, error rate 0.0, seed 0; approval: all; levels 3 only).
format: hrrt-session/1
model: household_repair
answers:
  - question: unchecked_change:switch_on_breaker:power_on=true:live_wires_exposed
    iteration: 1
    asked: switch_on_breaker (robot) makes power_on, part of the unsafe condition live_wires_exposed
      (light_fixture=removed, power_on), without checking light_fixture=removed first. Should switch_on_breaker
      check first (a precondition, or a validation action before it)?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
  - question: unchecked_change:switch_on_breaker:power_on=true:live_wires_exposed/no_check_possible
    iteration: 1
    asked: If switch_on_breaker cannot be checked beforehand, which contingency brings the robot from
      live_wires_exposed back to a safe state, and is it in the model?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
