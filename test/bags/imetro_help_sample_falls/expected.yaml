# Expected behaviour when this bag is replayed through the real nodes, written by hand from the
# scenario: the sample slips from the gripper while carried and lands on the floor out of
# reach; the lunar RMAUM asks for help; the auto-answer policy denies going on (nobody can fetch
# it), so the arm retreats to the safe pose and the task ends aborted.
# Lists must appear in this order; a "holding" state may appear anywhere (fail-safe).
environment: lunar_habitat
hazards: [object_falls]
decisions: [continue_task, ask_human_intervention_to_proceed]
# waiting_for_operator lasts a few ms (the auto operator answers at once), so it is not
# required here; the report must say the answer was automatic
executor: [running, paused, mitigating, aborted]
final_state: aborted
report_levels: [OK, WARN]
report_mentions: ["Sample fell out of reach", "answered automatically", "retreated to its safe pose"]
