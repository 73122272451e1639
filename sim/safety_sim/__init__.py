"""MuJoCo simulation of the iMETRO lunar-habitat testbed (ROS-free core + thin rclpy node)."""
