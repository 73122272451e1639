# Blue-team session recorded by tools/planning/world_ablation.py for model ai_captain
# (blue team: world model models/hrrt/ai_captain/world.pddl, error rate 0.0, seed 0; approval: all; levels 3 only).
format: hrrt-session/1
model: ai_captain
answers:
  - question: unsatisfied_precondition:execute_remote_command:remote_command_pending=true
    iteration: 1
    asked: The precondition remote_command_pending of execute_remote_command holds in no reachable
      state. Which action should make it hold, or is the precondition wrong?
    member: world
    answer: is remote_command_pending a precondition of execute_remote_command? yes; which actions
      achieve it? none
  - question: unused_postcondition:execute_remote_command:course_diverted=true
    iteration: 1
    asked: After execute_remote_command, course_diverted holds, but no precondition, goal, unsafe
      condition or check uses it. Should a later action rely on it (a missing precondition), or is
      the effect superfluous?
    member: world
    answer: does execute_remote_command make course_diverted? yes; a precondition of no modelled action
