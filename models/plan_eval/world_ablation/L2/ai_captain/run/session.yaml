# Blue-team session recorded by tools/planning/world_ablation.py for model ai_captain
# (blue team: world model models/hrrt/ai_captain/world.pddl, error rate 0.0, seed 0; approval: all; levels 2 only).
format: hrrt-session/1
model: ai_captain
answers:
  - question: never_applies:execute_remote_command
    iteration: 1
    asked: 'execute_remote_command never applies: no reachable state satisfies its precondition (remote_command_pending).
      Is a precondition too strong, is an action that enables it missing, or should execute_remote_command
      leave the model?'
    member: world
    answer: 'remote_command_pending: a precondition, achieved by none'
