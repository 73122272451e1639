# Blue-team session recorded by tools/planning/world_ablation.py for model household_cleaning
# (blue team: world model models/hrrt/household_cleaning/world.pddl, error rate 0.0, seed 0; approval: all; levels 2 only).
format: hrrt-session/1
model: household_cleaning
answers: []
