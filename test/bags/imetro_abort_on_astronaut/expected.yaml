# Expected behaviour when this bag is replayed through the real nodes, written by hand from the
# scenario: an astronaut walks into the workspace while the arm carries the sample; the lunar
# RMAUM aborts; the arm pauses, retreats to the safe pose and the task ends aborted.
# Each list must appear in this order (other entries may come between, e.g. a "holding" state
# when a frame arrives late: that is the fail-safe at work, allowed anywhere).
environment: lunar_habitat
hazards: [human_enters_workspace]          # every hazard reported, none other
decisions: [continue_task, abort_task]     # distinct mitigation decisions, in order
executor: [running, paused, mitigating, aborted]
final_state: aborted
report_levels: [OK, WARN]
report_mentions: ["Astronaut entered the workspace", "retreated to its safe pose"]
# Replayed a second time with the detector's depth intrusion on (replay.launch.py depth:=true, the
# bag's 16UC1 depth streams): the same expectation, and depth among the sources of the person's
# hazard (its source names depth@<camera>).
depth_replay:
  depth_sources: [human_enters_workspace]
  rate: 0.25           # playback speed: the depth path needs the wall time on two cores
