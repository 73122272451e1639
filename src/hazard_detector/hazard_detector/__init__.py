"""Hazard detection: a ROS-free core (colour blobs, rules, temporal filter) and a thin node."""
