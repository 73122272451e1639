"""Task execution: a ROS-free arbitration core and motion generator, and a thin node."""
