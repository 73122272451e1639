# The risk mitigator's decision for one hazard assessment (RMAUM output).

uint8 STATUS_OK=0
# The decision could not be made from a trustworthy assessment (stale or failed detector,
# missing model, inactive node). action is then "hold" and the executor must not move.
uint8 STATUS_FAULT=1
# The latest hazard assessment is older than the mitigator's input_timeout. action is "hold".
uint8 STATUS_STALE=2

# stamp: the stamp of the HazardArray this decision was made from.
std_msgs/Header header
# Environment whose RMAUM made the decision: "lunar_habitat" or "household".
string environment
# One of the STATUS_* constants above.
uint8 status
# Chosen action: a mitigating action name (e.g. "abort_task"), "continue_task" when no
# mitigation is needed, or "hold" when status is STATUS_FAULT.
string action
# True when the task must pause and the chosen mitigation be carried out.
bool mitigate
# Autonomy level of the chosen action in [0, 1] (1 = most autonomous); 1 for continue_task, 0 for hold.
float32 autonomy_level
# Every mitigating action the model knows, most autonomous first.
string[] action_names
# Predicted utility of each action in action_names (same order), summing to 1.
float32[] action_utilities
# Hazards considered, with their normalised risk (same order as hazard_risks).
string[] hazard_names
float32[] hazard_risks
# Safety of each hazard, 1 - risk (same order as hazard_names).
float32[] hazard_safeties
# Risk of the whole state: 1 - product over hazards of (1 - risk); its safety is 1 - total_risk.
float32 total_risk
float32 total_safety
# Threshold R*: any present hazard, or a total risk at or above it, must be mitigated.
float32 risk_threshold
# One-sentence reason for the decision, written for an operator: the hazards and their risk,
# the chosen action's utility and the two or three largest feature contributions.
string explanation
# Things the operator should know about this decision, e.g. an unknown hazard name that was
# treated at the maximum consequence; empty when none.
string[] warnings
