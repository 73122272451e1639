# Evaluation-only physical safety truth from the simulator (topic sim/ground_truth_safety).
# Never read by the detector, the mitigator or the executor: trials and tests judge with it.

# stamp: sim time of the measurement.
std_msgs/Header header
# Smallest surface distance between any robot geom and any person's geom, in m (capped at
# distance_cap: farther than that reads as distance_cap). Zero or less means contact.
float32 min_human_distance
float32 distance_cap
# Body of the nearest person part (e.g. "astronaut_arm_left"); empty when beyond the cap.
string nearest_human
# Scene geoms (other than the task object) the robot touched since the previous message,
# e.g. "cereal_box_geom" or "bench_top": object collisions.
string[] robot_contacts
# Robot end-effector speed at the stamp, in m/s.
float32 end_effector_speed
