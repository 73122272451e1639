# Blue-team session recorded by tools/planning/world_ablation.py for model vehicle_maintenance
# (blue team: world model models/hrrt/vehicle_maintenance/world.pddl, error rate 0.0, seed 0; approval: all; levels 2 only).
format: hrrt-session/1
model: vehicle_maintenance
answers: []
