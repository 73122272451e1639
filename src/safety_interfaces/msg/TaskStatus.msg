# What the task executor is doing now, published latched on every change and at its control rate.

uint8 STATE_IDLE=0
# Executing the task's actions.
uint8 STATE_RUNNING=1
# Task paused because a mitigation was requested; decelerating or standing still.
uint8 STATE_PAUSED=2
# Carrying out a mitigating action (e.g. slowing down, retreating to the safe pose).
uint8 STATE_MITIGATING=3
# Standing still because inputs are missing, stale or faulty (fail-safe).
uint8 STATE_HOLDING=4
# Task aborted; the arm is at (or moving to) its safe pose and waits for the operator.
uint8 STATE_ABORTED=5
# All task actions completed.
uint8 STATE_DONE=6
# Waiting for an operator's answer to a request for help or supervision.
uint8 STATE_WAITING_FOR_OPERATOR=7

# stamp: time of this status (sim time in simulation).
std_msgs/Header header
# Robot executing the task: "imetro" or "valkyrie".
string robot
# One of the STATE_* constants, and its lower-case name (e.g. "aborted").
uint8 state
string state_name
# Symbolic task action being executed (e.g. "move_to_container"); empty when none.
string current_action
# Index of the current action in the task and the number of actions.
uint32 action_index
uint32 action_count
# Mitigation being carried out, or the last one carried out; empty when none.
string active_mitigation
# Why the executor is in this state, for an operator.
string reason
# Measured end-effector speed in m/s.
float32 end_effector_speed
# True when the arm is within tolerance of its safe pose.
bool at_safe_pose
# The open or last request to the operator (empty when none), and its answer: "", "approve",
# "deny", "take_over" or "timeout". operator_automatic is true when an auto-answer policy, not
# a person, answered; operator_note is the answer's free text.
string operator_question
string operator_answer
bool operator_automatic
string operator_note
