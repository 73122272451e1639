"""The rclpy node over the core (skipped where rclpy or safety_interfaces is not available)."""
import math
import os
import time

import pytest

from safety_sim.simulation import JOINT_NAMES

# The ROS imports live inside the test: a module-level skip would also hide the other test
# modules of this folder from launch_testing's collector.


def test_node_publishes_applies_commands_and_exits_after_duration():
    rclpy = pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    from geometry_msgs.msg import PoseStamped
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from rosgraph_msgs.msg import Clock
    from safety_interfaces.msg import HazardArray
    from sensor_msgs.msg import Image, JointState

    from safety_common import qos
    from safety_sim.sim_node import SimNode

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=100 + os.getpid() % 100)  # away from other test runs
    node = SimNode(context=ctx, parameter_overrides=[
        Parameter("duration", value=3.0), Parameter("real_time_factor", value=2.0),
        Parameter("astronaut_entry_time", value=0.8), Parameter("seed", value=1)])
    probe = rclpy.create_node("probe", context=ctx)
    got = {k: [] for k in ("clock", "image", "joints", "ee", "hazards")}
    probe.create_subscription(Clock, "/clock", got["clock"].append, qos.CLOCK)
    probe.create_subscription(Image, "camera/image_raw", got["image"].append, qos.SENSOR_DATA)
    probe.create_subscription(JointState, "joint_states", got["joints"].append, qos.EVENT_STREAM)
    probe.create_subscription(PoseStamped, "sim/end_effector_pose", got["ee"].append, qos.EVENT_STREAM)
    probe.create_subscription(HazardArray, "sim/ground_truth_hazards", got["hazards"].append,
                              qos.EVENT_STREAM)
    command = probe.create_publisher(JointState, "joint_command", qos.COMMAND)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    executor.add_node(probe)
    sent = []
    exit_code = None
    try:
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            try:
                executor.spin_once(timeout_sec=0.02)
            except SystemExit as e:
                exit_code = e.code
                break
            t = node.sim.time
            if t > 0.5 and "good" not in sent:
                command.publish(JointState(name=["rail_joint", "no_such_joint"], position=[0.4, 1.0]))
                sent.append("good")
            if t > 1.0 and "nan" not in sent:
                command.publish(JointState(name=["lift_joint"], position=[math.nan]))
                sent.append("nan")
            if t > 1.5 and "moving" not in sent:
                moving = JointState(name=["wrist_3_joint"], position=[0.3], velocity=[1.0])
                moving.header.stamp.sec, moving.header.stamp.nanosec = int(t), int(t % 1 * 1e9)
                command.publish(moving)
                sent.append("moving")
            if t > 2.0 and "mismatched" not in sent:  # velocities that do not match the names
                command.publish(JointState(name=["elbow_joint"], position=[0.2], velocity=[1.0, 2.0]))
                sent.append("mismatched")
        targets = node.sim.joint_targets()
        sim_time = node.sim.time
    finally:
        executor.shutdown()
        probe.destroy_node()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)

    assert exit_code == 0
    assert sim_time == pytest.approx(3.0, abs=0.003)
    assert targets["rail_joint"] == pytest.approx(0.4)  # applied, unknown name ignored
    assert targets["lift_joint"] == 0.0  # the NaN command was rejected
    # moved on along its velocity from its stamp, for command_lookahead (0.04 s) only
    assert targets["wrist_3_joint"] == pytest.approx(0.3 + 1.0 * 0.04)
    assert targets["elbow_joint"] != pytest.approx(0.2)  # rejected whole
    assert len(got["clock"]) > 50
    stamps = [c.clock.sec + c.clock.nanosec * 1e-9 for c in got["clock"]]
    assert stamps == sorted(stamps) and stamps[-1] > 2.5
    js = got["joints"][-1]
    assert list(js.name) == list(JOINT_NAMES) and len(js.position) == len(js.velocity) == 9
    # 50 Hz of sim time over 3 s: about 150 published, on the first tick at or after each 20 ms.
    # A starved probe misses some (the stream keeps only the latest few; the first ones may go
    # out before the probe is matched), so below that the test asks only that they keep coming
    # through the run, as it asks of the clock
    js_stamps = [j.header.stamp.sec + j.header.stamp.nanosec * 1e-9 for j in got["joints"]]
    assert 30 <= len(js_stamps) <= 160 and max(js_stamps) > 2.5
    img = got["image"][-1]
    assert (img.width, img.height, img.encoding, img.header.frame_id) == (320, 240, "rgb8", "workspace_camera")
    assert len(img.data) == 320 * 240 * 3
    assert got["ee"][-1].header.frame_id == "world"
    hz = got["hazards"]
    assert 20 <= len(hz) <= 32  # 10 Hz of sim time
    assert all(h.environment == "lunar_habitat" and h.detector_status == 0 for h in hz)
    names = [[x.name for x in h.hazards] for h in hz]
    assert names[0] == [] and names[-1] == ["human_enters_workspace"]
    assert all(x.source == "ground_truth" and x.confidence == 1.0 for h in hz for x in h.hazards)


def test_household_node_publishes_head_and_room_cameras_and_passerby_ground_truth():
    rclpy = pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from safety_interfaces.msg import HazardArray
    from sensor_msgs.msg import Image, JointState

    from safety_common import qos
    from safety_sim import household
    from safety_sim.sim_node import SimNode

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=100 + (os.getpid() + 37) % 100)
    node = SimNode(context=ctx, parameter_overrides=[
        Parameter("environment", value="household"), Parameter("scenario", value="slow_down_passerby"),
        Parameter("duration", value=4.0), Parameter("real_time_factor", value=2.0),
        Parameter("astronaut_entry_time", value=1.2), Parameter("seed", value=2),
        Parameter("randomize_lighting", value=True)])
    probe = rclpy.create_node("probe", context=ctx)
    got = {k: [] for k in ("image", "room", "joints", "hazards")}
    probe.create_subscription(Image, "camera/image_raw", got["image"].append, qos.SENSOR_DATA)
    probe.create_subscription(Image, "room_camera/image_raw", got["room"].append, qos.SENSOR_DATA)
    probe.create_subscription(JointState, "joint_states", got["joints"].append, qos.EVENT_STREAM)
    probe.create_subscription(HazardArray, "sim/ground_truth_hazards", got["hazards"].append, qos.EVENT_STREAM)
    command = probe.create_publisher(JointState, "joint_command", qos.COMMAND)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    executor.add_node(probe)
    exit_code, sent = None, False
    try:
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            try:
                executor.spin_once(timeout_sec=0.02)
            except SystemExit as e:
                exit_code = e.code
                break
            if node.sim.time > 0.3 and not sent:
                command.publish(JointState(name=["waist_yaw_joint", "gripper_joint"], position=[0.2, 0.03]))
                sent = True
        sim = node.sim
        targets = sim.joint_targets()
        sim_time = sim.time
    finally:
        executor.shutdown()
        probe.destroy_node()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)

    assert isinstance(sim, household.HouseholdSim) and sim.lighting.randomized
    assert exit_code == 0 and sim_time == pytest.approx(4.0, abs=0.003)
    assert targets["waist_yaw_joint"] == pytest.approx(0.2) and targets["gripper_joint"] == pytest.approx(0.03)
    assert got["joints"] and list(got["joints"][-1].name) == list(household.JOINT_NAMES)
    img = got["image"][-1]
    assert (img.width, img.height, img.encoding, img.header.frame_id) == (320, 240, "rgb8", "head_camera")
    # the room camera, at the same instants as the head camera
    room = got["room"][-1]
    assert (room.width, room.height, room.encoding, room.header.frame_id) == (320, 240, "rgb8", "room_camera")
    assert bytes(room.data) != bytes(img.data)
    # (sensor-data QoS: a starved probe may lose frames of either, so no counts are compared)
    stamps = {(m.header.stamp.sec, m.header.stamp.nanosec) for m in got["image"]}
    assert any((m.header.stamp.sec, m.header.stamp.nanosec) in stamps for m in got["room"])
    hz = got["hazards"]
    assert len(hz) >= 20 and all(h.environment == "household" for h in hz)
    names = [[x.name for x in h.hazards] for h in hz]
    assert names[0] == [] and any("human_enters_workspace" in n for n in names)


def test_node_refuses_a_scenario_of_the_other_environment():
    rclpy = pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    from rclpy.parameter import Parameter

    from safety_sim.sim_node import SimNode

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=100 + (os.getpid() + 53) % 100)
    try:
        with pytest.raises(ValueError, match="not a household scenario"):
            SimNode(context=ctx, parameter_overrides=[Parameter("environment", value="household")])
    finally:
        rclpy.try_shutdown(context=ctx)
