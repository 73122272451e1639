# Blue-team session recorded by tools/planning/world_ablation.py for model household_repair
# (blue team: world model models/hrrt/household_repair/world.pddl, error rate 0.0, seed 0; approval: all; levels 2, 3 only).
format: hrrt-session/1
model: household_repair
answers:
  - question: enters_unsafe:live_wires_exposed
    iteration: 1
    asked: The model allows 10 possibilities (s, a, s') into the unsafe condition live_wires_exposed
      (light_fixture=removed, power_on), by switch_on_breaker; for example {shelf=in_box, light_fixture=removed,
      tools_out} --switch_on_breaker--> {shelf=in_box, light_fixture=removed, tools_out, power_on}.
      Which of them should be impossible (a precondition or a validation action before the action),
      and which can happen anyway and need a contingency that brings the robot back to a safe state?
    member: world
    answer: is {light_fixture=removed, power_on} unsafe? yes
  - question: enters_unsafe:live_wires_exposed/accepted_mitigation
    iteration: 1
    asked: If these possibilities stay in the model as they are, which mitigation, at which autonomy
      level, handles live_wires_exposed when it happens?
    member: world
    answer: 'unknown: the question maps to no probe of the world.'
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
