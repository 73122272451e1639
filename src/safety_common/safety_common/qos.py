"""The QoS profiles of the safety graph, named once.

* Camera images are sensor data: best effort, shallow, so a slow detector drops old frames
  instead of queueing them (a stale frame is worse than a missing one).
* Latest-state topics (hazards, decisions, task status, separation state, reports) are
  latched: RELIABLE, TRANSIENT_LOCAL, depth 1, so a late joiner (an operator's
  `ros2 topic echo`) gets the current state at once.
* Commands and /clock are RELIABLE, depth 1: only the latest matters (a reliable publisher
  also serves best-effort subscribers such as rclpy's time source).
* State and evaluation streams (joint states, TCP pose, ground truth) are RELIABLE with a
  bounded depth; reliable publishers also serve sensor-data (best-effort) subscribers.
* A control loop takes the arm's state as LATEST_STATE: best effort, depth 1. After a stall
  a deeper queue hands it states oldest first while its clock (depth 1) is already current.
"""
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy,
                       qos_profile_sensor_data)

SENSOR_DATA = qos_profile_sensor_data

LATEST_STATE = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.BEST_EFFORT,
    durability=DurabilityPolicy.VOLATILE,
)

LATCHED = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)

COMMAND = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)

EVENT_STREAM = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=10,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)

CLOCK = COMMAND

# Evaluators (trials, graph tests) must see every change of a latched topic, and the latched
# topics can change twice within a millisecond: same durability as LATCHED, deep history.
EVALUATOR = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=200,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
