# Blue-team session recorded by tools/planning/world_ablation.py for model mars_science
# (blue team: world model models/hrrt/mars_science/world.pddl, error rate 0.0, seed 0; approval: all; levels 2, 3 only).
format: hrrt-session/1
model: mars_science
answers: []
