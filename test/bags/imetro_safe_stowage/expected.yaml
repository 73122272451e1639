# Expected behaviour when this bag is replayed through the real nodes, written by hand from the
# scenario: nobody enters; the arm stows the sample and the task completes without a hazard.
environment: lunar_habitat
hazards: []
decisions: [continue_task]
executor: [running, done]
final_state: done
report_levels: [OK]
report_mentions: ["task complete"]
