# A safety report for operators and tools, published latched on every change and as a heartbeat.
# level uses the diagnostic_msgs/DiagnosticStatus values so monitors can show it directly.

uint8 OK=0
uint8 WARN=1
uint8 ERROR=2
# An input (hazards, decision or task status) is missing or older than the staleness limit.
uint8 STALE=3

# stamp: time the report was built (sim time in simulation).
std_msgs/Header header
# Increases by one for every report that differs from the previous one (heartbeats repeat it).
uint32 sequence
# One of the level constants above.
uint8 level
# Environment and robot the report is about.
string environment
string robot
# One plain-language line for an operator, e.g.
# "Astronaut entered the workspace (risk 5/25): task aborted, arm retreated to safe pose."
string summary
# Hazards present, each with likelihood, consequence and risk.
Hazard[] hazards
# Risk of the whole state and the threshold R* it is compared with.
float32 total_risk
float32 risk_threshold
# Mitigation chosen by the risk mitigator ("continue_task" when none), and why.
string mitigation
string mitigation_reason
# What the robot is doing now (executor state and action, in words).
string robot_activity
# What the robot needs from the operator; empty when nothing.
string operator_request
# Names of inputs that are missing or stale; empty when all are fresh.
string[] stale_inputs
# The speed and separation monitoring's verdict in words while it governs the robot's speed
# (also in summary), e.g. "person 1.42 m away, approaching at 0.8 m/s; protective distance
# 1.10 m; speed 60 %"; empty when it does not (no measured person distance).
string separation
