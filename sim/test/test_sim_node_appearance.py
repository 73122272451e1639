"""The sim node with appearance:=random: dressed people in the published images, the same truth
(skipped where rclpy or safety_interfaces is not available)."""
import os
import time

import numpy as np
import pytest


def test_node_runs_with_random_appearance():
    rclpy = pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from safety_interfaces.msg import HazardArray
    from sensor_msgs.msg import Image

    from safety_common import qos
    from safety_sim import appearance as looks
    from safety_sim.sim_node import SimNode

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=100 + os.getpid() % 100)  # away from other test runs
    node = SimNode(context=ctx, parameter_overrides=[
        Parameter("duration", value=6.0), Parameter("real_time_factor", value=4.0),
        Parameter("astronaut_entry_time", value=2.0), Parameter("seed", value=11),
        Parameter("appearance", value="random")])
    probe = rclpy.create_node("probe", context=ctx)
    images, hazards = [], []
    probe.create_subscription(Image, "camera/image_raw", images.append, qos.SENSOR_DATA)
    probe.create_subscription(HazardArray, "sim/ground_truth_hazards", hazards.append,
                              qos.EVENT_STREAM)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    executor.add_node(probe)
    exit_code = None
    try:
        deadline = time.monotonic() + 40.0
        while time.monotonic() < deadline:
            try:
                executor.spin_once(timeout_sec=0.02)
            except SystemExit as e:
                exit_code = e.code
                break
        drawn = node.sim.appearance
        suit = node.sim.model.geom("astronaut_torso").matid
        suit_rgba = node.sim.model.mat_rgba[suit].copy()
    finally:
        executor.shutdown()
        probe.destroy_node()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)

    assert exit_code == 0
    assert drawn == looks.from_parameter("random", "lunar_habitat", 11)  # seeded by `seed`
    top = drawn.primary.top
    if top.pattern == "plain":
        np.testing.assert_allclose(suit_rgba[:3], top.rgb, atol=1e-6)
    assert images and images[-1].width == 320
    names = [[x.name for x in h.hazards] for h in hazards]
    assert names[0] == [] and names[-1] == ["human_enters_workspace"]
