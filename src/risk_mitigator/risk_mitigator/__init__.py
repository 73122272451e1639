"""Risk mitigation: a ROS-free decision core over the RMAUM, and a thin node."""
