"""MuJoCo simulation of the iMETRO lunar-habitat testbed (ROS-free core + thin rclpy node)."""
from safety_sim.gl import choose_backend

choose_backend()  # before any module of the package imports mujoco
