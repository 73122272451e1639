# Expected behaviour, written by hand from the scenario: a box stands in the hand's swept path;
# the household RMAUM asks for shared-autonomy manipulation (the operator's supervision); the
# auto-answer policy denies (nobody can move the box, and going on would hit it: the live
# trials' contact truth showed it), so the arm retreats to its safe pose and the task ends
# aborted. A person at `hrrt operator` could clear the box and approve instead.
environment: household
robot: valkyrie
hazards: [robot_manipulation_object_collision]
# the first frame decides continue_task: the box needs 2 frames (k-of-n) to be confirmed
decisions: [continue_task, shared_autonomy_manipulation]
# waiting_for_operator lasts a few ms (the auto operator answers at once), so it is not
# required here; the report must say the answer was automatic
# the arm starts before the box is confirmed (k-of-n), then pauses; at the collaborative speed
# it has barely left its safe pose by then, so the retreat (mitigating) can end within a tick
# and is not required either
executor: [running, paused, aborted]
final_state: aborted
report_levels: [OK, WARN]
report_mentions: ["Robot arm may hit an object", "answered automatically", "retreated to its safe pose"]
