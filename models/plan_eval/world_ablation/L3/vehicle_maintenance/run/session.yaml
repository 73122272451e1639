# Blue-team session recorded by tools/planning/world_ablation.py for model vehicle_maintenance
# (blue team: world model models/hrrt/vehicle_maintenance/world.pddl, error rate 0.0, seed 0; approval: all; levels 3 only).
format: hrrt-session/1
model: vehicle_maintenance
answers:
  - question: unchecked_change:jack_up_car:car=on_jack:under_car_on_jack_only
    iteration: 1
    asked: jack_up_car (robot) makes car=on_jack, part of the unsafe condition under_car_on_jack_only
      (robot_under_car, car=on_jack), without checking robot_under_car first. Should jack_up_car check
      first (a precondition, or a validation action before it)?
    member: world
    answer: 'is {car=on_jack, engine=off, robot_under_car} unsafe? yes: jack_up_car must first have
      not robot_under_car'
    edits:
      - edit:
          kind: modify_action
          name: jack_up_car
          pre:
            robot_under_car: false
        approved: true
        by: policy:approve-all
