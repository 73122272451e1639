# The auto-answer policy of the demos and scenario tests. Every answer it gives is marked
# "automatic" in the task status and the safety reports. Most specific first: by_mitigation,
# then by_kind (help, supervision, take_over), then default.
default:
  answer: deny
  note: "no person is watching, so the robot aborts safely"
by_kind:
  supervision:
    answer: approve
    note: "supervision granted for the scenario run"
  take_over:
    answer: approve
    note: "the operator watches and lets the robot go on carefully"
by_mitigation:
  ask_human_intervention_to_proceed:
    answer: deny
    note: "nobody can fetch the fallen object, abort and wait"
  # a predicted collision with an object in the hand's path: going on would hit it (nobody in
  # the simulation moves it), so the automatic answer aborts; a person at `hrrt operator` can
  # clear the object and approve instead
  shared_autonomy_manipulation:
    answer: deny
    note: "an object is in the hand's path and nobody can clear it, abort and wait"
  teleoperated_manipulation:
    answer: deny
    note: "an object is in the hand's path and nobody can clear it, abort and wait"
