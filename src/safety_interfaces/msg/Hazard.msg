# One hazard condition ("risky condition") believed present in the scene.
# Risk follows the HRRT hazard table: risk = (likelihood / 5) * (consequence / 5).

# Condition name from the environment's hazard table, e.g. "human_enters_workspace".
string name
# Evidence that produced it: "colour_blob", "yolo", "fused" or "ground_truth".
string source
# Detector confidence that the condition holds, in [0, 1].
float32 confidence
# Likelihood on the 1-5 scale of the hazard table.
uint8 likelihood
# Consequence on the 1-5 scale of the hazard table.
uint8 consequence
# Normalised risk, (likelihood/5) * (consequence/5), in [0.04, 1].
float32 risk
# Image region of the evidence, in pixels of the assessed image; all zeros when there is none.
sensor_msgs/RegionOfInterest region
# Model states this hazard can lead to, e.g. ["harm_human"].
string[] consequence_states
# The person's depth evidence (the depth intrusion detector's nearest person, in any of its
# zones, on the person hazard), for speed and separation monitoring. Unknown without it (depth off, a hazard that is
# not a person, or no person cluster this frame): min_distance and position NaN, size and
# velocity zeros.
# Smallest distance in m from the person's measured points to the robot's collision geoms,
# as the depth core measures the surface seen (min_distance_to_robot; the part of a person the
# cameras cannot see is the monitoring's intrusion distance C).
float32 min_distance
# Centroid of the person's points seen, in the world frame (m).
geometry_msgs/Point position
# The person's extent along world x, y and z (m).
geometry_msgs/Vector3 size
# The person's velocity in the world frame (m/s), from frame to frame; zeros on a new track.
geometry_msgs/Vector3 velocity
