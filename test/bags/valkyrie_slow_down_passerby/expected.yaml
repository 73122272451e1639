# Expected behaviour, written by hand from the scenario: a person walks through the workspace
# during the hand-off; the household RMAUM lowers velocities; the arm pauses, goes on at reduced
# speed, returns to full speed once the person has left, and the task completes.
environment: household
robot: valkyrie
hazards: [human_enters_workspace]
decisions: [continue_task, lower_joint_velocities_torques, continue_task]
executor: [running, paused, running, done]
final_state: done
report_levels: [OK, WARN, OK]
report_mentions: ["Person entered the workspace", "at reduced speed", "task complete"]
# Replayed a second time with the detector's depth intrusion on (replay.launch.py depth:=true, the
# bag's 16UC1 depth streams): the same expectation, and depth among the sources of the person's
# hazard (its source names depth@<camera>).
depth_replay:
  depth_sources: [human_enters_workspace]
  rate: 0.25           # playback speed: the depth path needs the wall time on two cores
