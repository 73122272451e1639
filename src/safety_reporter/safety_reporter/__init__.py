"""Safety reporting: a ROS-free report builder and the nodes that publish and show reports."""
