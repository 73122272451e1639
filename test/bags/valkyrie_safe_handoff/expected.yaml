# Expected behaviour, written by hand from the scenario: Valkyrie grasps the tool and hands it
# to the person waiting outside its workspace; no hazard; the task completes.
environment: household
robot: valkyrie
hazards: []
decisions: [continue_task]
executor: [running, done]
final_state: done
report_levels: [OK]
report_mentions: ["task complete"]
