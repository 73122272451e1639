"""QoS profiles of the simulator's topics, named once.

* ``/clock``: RELIABLE, depth 1 (a reliable publisher also serves best-effort subscribers such as
  rclpy's time source).
* camera images: sensor data (best effort, shallow), so slow consumers drop old frames.
* joint states and the end-effector pose: RELIABLE, depth 10; compatible with both reliable and
  best-effort (sensor-data) subscribers.
* ground-truth hazards (evaluation only): RELIABLE, depth 10.
* joint commands (subscription): RELIABLE, depth 1, only the latest command matters; matches
  reliable publishers (a best-effort publisher would not connect).
"""

from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy,
                       qos_profile_sensor_data)

CLOCK = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                   reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
CAMERA = qos_profile_sensor_data
STATE = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                   reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
GROUND_TRUTH = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                          reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
COMMAND = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                     reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
