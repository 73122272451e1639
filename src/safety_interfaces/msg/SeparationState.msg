# Speed and separation monitoring (ISO/TS 15066, ISO 13855) of the task executor: how fast the
# robot may move with the measured person distance. Published latched on every change and at
# the executor's status rate.

# Monitoring applies to the motion: the speed scale governs it.
uint8 MODE_ACTIVE=0
# No measured person distance (depth off, or no person in view): speed as without monitoring.
uint8 MODE_INACTIVE=1
# The current action is the collaborative hand-over: power and force limiting bounds it instead.
uint8 MODE_EXEMPT=2

# stamp: the executor's time of the verdict (sim time in simulation).
std_msgs/Header header
# Robot the verdict is about: "imetro" or "valkyrie".
string robot
# One of the MODE_* constants above.
uint8 mode
# Verdict: "full", "reduced", "stop" (the separation demands a protective stop), "hold" (the
# distance is missing or not finite), or "" when not active.
string verdict
# Person-robot distance that counted, in m; NaN when none.
float32 distance
# Measured speed of the person toward the robot, in m/s (0 when receding or unknown).
float32 approach_speed
# Protective separation distance S_p at the speed allowed, in m; NaN when none.
float32 protective_distance
# Fraction of full speed the monitoring allows, in [0, 1]; 1 when not active.
float32 speed_scale
# The end-effector speed that fraction is, in m/s.
float32 allowed_speed
# Why, in words, e.g. "person 1.42 m away, approaching at 0.80 m/s; protective distance
# 1.10 m; speed 60 %".
string reason
