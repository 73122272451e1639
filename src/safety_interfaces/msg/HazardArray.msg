# The detector's latest assessment: every hazard currently believed present, plus its own health.
# Published latched for every assessed frame, also when no hazard is present (an empty list is
# a positive statement that the scene is safe; a missing message is not).

uint8 STATUS_OK=0
# Some evidence is unavailable (e.g. one detector failed) but an assessment was still made.
uint8 STATUS_DEGRADED=1
# No trustworthy assessment could be made (bad image, missing model). Consumers must fail safe.
uint8 STATUS_ERROR=2

# stamp: capture time of the assessed image (sim time in simulation); frame_id: its camera frame.
std_msgs/Header header
# Environment whose hazard table was used: "lunar_habitat" or "household".
string environment
# One of the STATUS_* constants above.
uint8 detector_status
# Human-readable reason when detector_status is not STATUS_OK; empty otherwise.
string status_message
# Hazards believed present in this frame; empty when the scene is assessed as safe.
Hazard[] hazards
