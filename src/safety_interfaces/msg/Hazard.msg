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
