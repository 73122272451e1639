# Expected behaviour, written by hand from the scenario: a box stands in the hand's swept path;
# the household RMAUM asks for shared-autonomy manipulation (the operator's supervision); the
# auto-answer policy denies (nobody can move the box, and going on would hit it: the live
# trials' contact truth showed it), so the arm retreats to its safe pose and the task ends
# aborted. A person at `hrrt operator` could clear the box and approve instead.
environment: household
robot: valkyrie
hazards: [robot_manipulation_object_collision]
# the box needs 2 frames (k-of-n) to be confirmed: a decision on the first frame alone says
# continue_task, but whether the mitigator decides before the second frame is part of the
# replay's start race (below), so it may show and is not required
decisions: [shared_autonomy_manipulation]
decisions_may_show: [continue_task]
# waiting_for_operator lasts a few ms (the auto operator answers at once), so it is not
# required here; the report must say the answer was automatic
# the box is in view from the first frame and confirmed on the second (k-of-n): whether the arm
# starts (running) and an all-clear report goes out before that is a race with the replay's
# start, so neither is required (the bag recorded 2026-12-20, with the room camera, has no gap
# after its first frame, which the earlier one had: replays went idle -> paused, or ran with
# WARN reports only). At the collaborative speed the arm has barely left its safe pose when it
# pauses, so the retreat (mitigating) can end within a tick and is not required either
executor: [paused, aborted]
executor_may_show: [running]
final_state: aborted
report_levels: [WARN]
report_mentions: ["Robot arm may hit an object", "answered automatically", "retreated to its safe pose"]
