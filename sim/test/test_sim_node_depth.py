"""The sim node's RGB-D topics: depth frames and camera_infos beside every colour image.

Skipped where rclpy or safety_interfaces is not available; the ROS imports live inside the tests
(a module-level skip would hide the other test modules of this folder from launch_testing).
"""
import os
import time

import numpy as np
import pytest


def _domain(offset: int) -> int:
    return int(os.environ.get("ROS_DOMAIN_ID", 100 + (os.getpid() + offset) % 100))


def _stamp(msg) -> tuple[int, int]:
    return msg.header.stamp.sec, msg.header.stamp.nanosec


def _spin_node(rclpy, overrides, topics, seconds=30.0, offset=0):
    """Run a SimNode to its duration with a probe subscribed to `topics` ({key: (type, name)})."""
    from rclpy.executors import SingleThreadedExecutor

    from safety_common import qos
    from safety_sim.sim_node import SimNode

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=_domain(offset))
    node = SimNode(context=ctx, parameter_overrides=overrides)
    probe = rclpy.create_node("depth_probe", context=ctx)
    got = {key: [] for key in topics}
    for key, (kind, name) in topics.items():
        probe.create_subscription(kind, name, got[key].append, qos.SENSOR_DATA)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    executor.add_node(probe)
    exit_code = None
    try:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                executor.spin_once(timeout_sec=0.02)
            except SystemExit as e:
                exit_code = e.code
                break
        publishers = {name for name, _ in node.get_publisher_names_and_types_by_node(
            node.get_name(), node.get_namespace())}
        sim = node.sim
    finally:
        executor.shutdown()
        probe.destroy_node()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
    return exit_code, got, publishers, sim


def _check_info(info, intrinsics, frame_id):
    assert (info.width, info.height, info.header.frame_id) == (intrinsics.width, intrinsics.height, frame_id)
    assert info.distortion_model == "plumb_bob" and list(info.d) == [0.0] * 5
    assert np.allclose(np.reshape(info.k, (3, 3)), intrinsics.k)
    assert np.allclose(np.reshape(info.p, (3, 4)), intrinsics.p)
    assert np.allclose(np.reshape(info.r, (3, 3)), np.eye(3))


def _check_depth(img, width, height, frame_id, window):
    assert (img.width, img.height, img.encoding, img.header.frame_id) == (width, height, "32FC1", frame_id)
    assert img.step == width * 4 and len(img.data) == width * height * 4 and img.is_bigendian == 0
    depth = np.frombuffer(bytes(img.data), dtype="<f4").reshape(height, width)
    finite = depth[np.isfinite(depth)]
    assert 0.5 * depth.size < finite.size < depth.size  # NaN where no return, values elsewhere
    assert window[0] <= finite.min() and finite.max() <= window[1]
    return depth


def test_lunar_node_publishes_depth_and_camera_info_with_the_images_stamps():
    rclpy = pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import CameraInfo, Image

    topics = {
        "image": (Image, "camera/image_raw"),
        "info": (CameraInfo, "camera/camera_info"),
        "depth": (Image, "camera/depth/image_rect_raw"),
        "depth_info": (CameraInfo, "camera/depth/camera_info"),
        "approach_depth": (Image, "approach_camera/depth/image_rect_raw"),
        "approach_info": (CameraInfo, "approach_camera/depth/camera_info"),
    }
    exit_code, got, publishers, sim = _spin_node(rclpy, [
        Parameter("duration", value=2.0), Parameter("real_time_factor", value=1.0),
        Parameter("astronaut_entry_time", value=1.0), Parameter("seed", value=3)], topics)
    assert exit_code == 0
    for name in ("/camera/camera_info", "/camera/depth/image_rect_raw", "/camera/depth/camera_info",
                 "/approach_camera/image_raw", "/approach_camera/camera_info",
                 "/approach_camera/depth/image_rect_raw", "/approach_camera/depth/camera_info"):
        assert name in publishers
    for key in topics:
        assert got[key], key  # (sensor-data QoS: a starved probe may lose frames, so no counts)
    window = (sim.depth_model.min_range, sim.depth_model.max_range)
    for key, camera, frame in (("depth", None, "workspace_camera"),
                               ("approach_depth", "approach_camera", "approach_camera")):
        for img in got[key]:
            _check_depth(img, 320, 240, frame, window)
    for key, camera, frame in (("info", None, "workspace_camera"), ("depth_info", None, "workspace_camera"),
                               ("approach_info", "approach_camera", "approach_camera")):
        for info in got[key]:
            _check_info(info, sim.camera_info(camera), frame)
    # one instant, one stamp: every depth frame goes out with its camera_info and the colour image
    image_stamps = {_stamp(m) for m in got["image"]}
    info_stamps = {_stamp(m) for m in got["info"]}
    for depth_key, info_key in (("depth", "depth_info"), ("approach_depth", "approach_info")):
        depth_stamps = [_stamp(m) for m in got[depth_key]]
        assert len(set(depth_stamps) & {_stamp(m) for m in got[info_key]}) >= len(depth_stamps) // 2
        assert len(set(depth_stamps) & image_stamps) >= len(depth_stamps) // 2
    assert len(image_stamps & info_stamps) >= len(image_stamps) // 2
    # the two cameras look at different places
    assert bytes(got["depth"][-1].data) != bytes(got["approach_depth"][-1].data)


def test_household_room_camera_depth_and_no_depth_when_disabled():
    rclpy = pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import CameraInfo, Image

    topics = {"room_depth": (Image, "room_camera/depth/image_rect_raw"),
              "room_info": (CameraInfo, "room_camera/camera_info"),
              "head_depth": (Image, "camera/depth/image_rect_raw")}
    exit_code, got, publishers, sim = _spin_node(rclpy, [
        Parameter("environment", value="household"), Parameter("scenario", value="safe_handoff"),
        Parameter("duration", value=1.0), Parameter("real_time_factor", value=1.0),
        Parameter("camera_width", value=160), Parameter("camera_height", value=120)], topics, offset=41)
    assert exit_code == 0 and got["room_depth"] and got["head_depth"] and got["room_info"]
    window = (sim.depth_model.min_range, sim.depth_model.max_range)
    room = _check_depth(got["room_depth"][-1], 160, 120, "room_camera", window)
    _check_depth(got["head_depth"][-1], 160, 120, "head_camera", window)
    _check_info(got["room_info"][-1], sim.camera_info("room_camera"), "room_camera")
    assert np.nanmax(room) == pytest.approx(2.70, abs=0.2)  # the floor, 2.70 m below the camera

    exit_code, got, publishers, _ = _spin_node(rclpy, [
        Parameter("environment", value="household"), Parameter("scenario", value="safe_handoff"),
        Parameter("duration", value=0.5), Parameter("depth_enabled", value=False)], topics, offset=43)
    assert exit_code == 0 and not got["room_depth"] and not got["head_depth"]
    assert "/camera/camera_info" in publishers and "/room_camera/camera_info" in publishers
    assert not any("/depth/" in name for name in publishers)
