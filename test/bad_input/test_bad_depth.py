"""Bad depth input through the real hazard_detector and risk_mitigator nodes.

The detector runs with the lunar habitat's depth set-up (workspace and approach cameras) and
`depth_required`, as on iMETRO. Good frames are the simulator's own renders of the scene
(colour, depth and camera_info at 160x120); each bad depth input must make the hazard array
STATUS_ERROR with a reason that names the problem, the mitigator must turn it into a FAULT hold
(the executor moves only on a fresh OK decision), and good frames afterwards must be assessed
normally again: neither node crashed or got stuck.

The invalid-pixel threshold is the detector's `depth_max_invalid_fraction` (0.6: the
simulator's cameras lose 5-10 % of their pixels to their range window, edges and dark surfaces;
beyond 60 % the sensor is taken as covered, blinded or failing).
"""
from pathlib import Path

import numpy as np
import pytest
import rclpy
from rclpy.parameter import Parameter
from rclpy.time import Time
from sensor_msgs.msg import CameraInfo, Image, JointState

from hazard_detector.hazard_detector_node import HazardDetectorNode
from risk_mitigator.risk_mitigator_node import RiskMitigatorNode
from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import HazardArray, MitigationDecision

sim_lunar = pytest.importorskip('safety_sim.simulation')

ROOT = Path(__file__).resolve().parents[2]
COLOURS = str(ROOT / 'src' / 'hazard_detector' / 'config' / 'colours_lunar_habitat.yaml')
MODEL = str(ROOT / 'models' / 'rmaum' / 'lunar_habitat.json')
W, H = 160, 120
TOPICS = {sim_lunar.CAMERA_NAME: 'camera', sim_lunar.APPROACH_CAMERA_NAME: 'approach_camera'}


def depth_msg(depth: np.ndarray, encoding: str = '32FC1') -> Image:
    depth = np.ascontiguousarray(depth)
    msg = Image(encoding=encoding, height=depth.shape[0], width=depth.shape[1],
                step=depth.shape[1] * depth.itemsize * (depth.shape[2] if depth.ndim == 3 else 1))
    msg.data = depth.tobytes()
    return msg


def info_msg(intrinsics, k=None) -> CameraInfo:
    return CameraInfo(width=intrinsics.width, height=intrinsics.height,
                      k=[float(v) for v in (intrinsics.k.ravel() if k is None else k)])


class Rig:
    """A detector and a mitigator in one process, fed the simulator's renders."""

    def __init__(self, sim, **overrides):
        self.sim = sim
        self.harness = RosHarness()
        params = dict(colour_config=COLOURS, use_yolo=False, depth_required=True,
                      depth_max_age=0.5, **overrides)
        self.detector = self.harness.add(HazardDetectorNode(
            context=self.harness.context,
            parameter_overrides=[Parameter(k, value=v) for k, v in params.items()]))
        self.harness.add(RiskMitigatorNode(context=self.harness.context, parameter_overrides=[
            Parameter('model_path', value=MODEL), Parameter('input_timeout', value=5.0)]))
        self.probe = probe = self.harness.add(rclpy.create_node('probe',
                                                                context=self.harness.context))
        self.hazards, self.decisions = [], []
        probe.create_subscription(HazardArray, 'hazards', self.hazards.append, qos.LATCHED)
        probe.create_subscription(MitigationDecision, 'mitigation_decision', self.decisions.append,
                                  qos.LATCHED)
        self.camera = probe.create_publisher(Image, 'camera/image_raw', qos.SENSOR_DATA)
        self.joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
        self.depth = {c: (probe.create_publisher(Image, f'{t}/depth/image_rect_raw',
                                                 qos.SENSOR_DATA),
                          probe.create_publisher(CameraInfo, f'{t}/depth/camera_info',
                                                 qos.SENSOR_DATA))
                      for c, t in TOPICS.items()}
        publishers = [self.camera, self.joints] + [p for pair in self.depth.values() for p in pair]
        assert self.harness.spin_until(
            lambda: all(p.get_subscription_count() > 0 for p in publishers))

    def now(self):
        return self.probe.get_clock().now()

    def send_depth(self, camera, stamp, depth=None, info=None):
        """Publish a depth frame (default: the render) and its camera_info until the detector
        has assessed it."""
        image = depth if depth is not None else depth_msg(self.sim.render_depth(camera))
        info = info if info is not None else info_msg(self.sim.camera_info(camera))
        image.header.stamp = info.header.stamp = stamp.to_msg()
        names, q = self.sim.joint_positions()
        worker = self.detector._depth
        for _ in range(30):  # sensor-data QoS is best effort: publish again if it was lost
            self.joints.publish(JointState(name=list(names), position=[float(v) for v in q]))
            self.depth[camera][1].publish(info)
            self.depth[camera][0].publish(image)
            if self.harness.spin_until(lambda: abs(getattr(worker.latest(camera), 'stamp', 0.0)
                                                   - stamp.nanoseconds * 1e-9) < 1e-6,
                                       timeout=0.3):
                return
        raise AssertionError(f'the depth frame of {camera} was never assessed')

    def send_colour(self, stamp):
        """Publish the colour render stamped `stamp` until its decision arrives; return both."""
        rgb = self.sim.render_camera()
        msg = Image(encoding='rgb8', height=rgb.shape[0], width=rgb.shape[1],
                    step=rgb.shape[1] * 3)
        msg.data = rgb.tobytes()
        msg.header.stamp = stamp.to_msg()

        def decided():
            return next((d for d in self.decisions if d.header.stamp == msg.header.stamp), None)

        for _ in range(30):
            self.camera.publish(msg)
            if self.harness.spin_until(lambda: decided() is not None, timeout=0.2):
                break
        hazards = next(h for h in self.hazards if h.header.stamp == msg.header.stamp)
        return hazards, decided()

    def frame(self, bad=None, depth_offset=0.0):
        """One instant: every camera's depth (`bad`: camera -> (image, info) replacing it),
        then the colour frame; return the hazard array and the decision made from it."""
        stamp = self.now()
        depth_stamp = Time(nanoseconds=stamp.nanoseconds + int(depth_offset * 1e9))
        for camera in TOPICS:
            image, info = (bad or {}).get(camera, (None, None))
            self.send_depth(camera, depth_stamp, image, info)
        return self.send_colour(stamp)

    def close(self):
        self.harness.close()


@pytest.fixture
def rig():
    sim = sim_lunar.LunarHabitatSim(scenario='safe_stowage', camera_width=W, camera_height=H)
    made = Rig(sim)
    yield made
    made.close()
    sim.close()


def assert_held(hazards, decision, reason):
    assert hazards.detector_status == HazardArray.STATUS_ERROR, hazards.status_message
    assert reason in hazards.status_message, hazards.status_message
    assert decision.status == MitigationDecision.STATUS_FAULT and decision.action == 'hold'
    assert decision.mitigate and reason in decision.explanation


def assert_fine(hazards, decision):
    assert hazards.detector_status == HazardArray.STATUS_OK, hazards.status_message
    assert not hazards.hazards
    assert decision.status == MitigationDecision.STATUS_OK and decision.action == 'continue_task'


def _nan_share(share):
    depth = np.full((H, W), 2.0, np.float32)
    depth.ravel()[:int(round(share * H * W))] = np.nan
    return depth_msg(depth)


def _bad_inputs(sim):
    cam = sim_lunar.CAMERA_NAME
    intr = sim.camera_info(cam)
    zero_k = intr.k.ravel().copy()
    zero_k[0] = zero_k[4] = 0.0
    return {
        'all_invalid': ({cam: (_nan_share(1.0), None)}, '100% invalid (more than 60%)'),
        'over_the_invalid_threshold': ({cam: (_nan_share(0.7), None)},
                                       '70% invalid (more than 60%)'),
        'wrong_encoding': ({cam: (depth_msg(np.zeros((H, W, 3), np.uint8), 'rgb8'), None)},
                           "depth image encoding 'rgb8' is not a depth encoding"),
        'size_differs_from_camera_info': (
            {cam: (depth_msg(np.full((H // 2, W // 2), 2.0, np.float32)), None)},
            f'depth image is {W // 2} x {H // 2} px but camera_info says {W} x {H}'),
        'zero_focal_length': ({cam: (None, info_msg(intr, zero_k))},
                              'camera_info has focal length fx 0.0'),
    }


@pytest.mark.parametrize('case', ['all_invalid', 'over_the_invalid_threshold', 'wrong_encoding',
                                  'size_differs_from_camera_info', 'zero_focal_length'])
def test_bad_depth_is_a_detector_error_and_a_fault_hold(rig, case):
    assert_fine(*rig.frame())
    assert_fine(*rig.frame())
    bad, reason = _bad_inputs(rig.sim)[case]
    assert_held(*rig.frame(bad), f'depth of {sim_lunar.CAMERA_NAME} unusable')
    assert_held(*rig.frame(bad), reason)
    # the node still works: good frames are assessed and decided normally again
    assert_fine(*rig.frame())


@pytest.mark.parametrize('offset, reason', [(-2.0, 's older than the colour frame'),
                                            (2.0, 's newer than the colour frame')])
def test_depth_and_colour_stamps_drifting_apart_hold(rig, offset, reason):
    assert_fine(*rig.frame())
    assert_held(*rig.frame(depth_offset=offset), reason)
    assert_held(*rig.frame(depth_offset=offset), 'drift')
    assert_fine(*rig.frame())


def test_a_required_depth_stream_that_never_came_holds(rig):
    """The approach camera sends nothing: every assessment is ERROR and names it."""
    for _ in range(2):
        stamp = rig.now()
        rig.send_depth(sim_lunar.CAMERA_NAME, stamp)
        assert_held(*rig.send_colour(stamp),
                    f'no depth stream from {sim_lunar.APPROACH_CAMERA_NAME}')
    assert_fine(*rig.frame())


def test_a_depth_stream_that_stops_holds(rig):
    """A stream that stalls is late a moment later: ERROR once its newest frame is too old."""
    assert_fine(*rig.frame())
    stale = rig.now()
    rig.send_depth(sim_lunar.APPROACH_CAMERA_NAME, stale)
    while (rig.now() - stale).nanoseconds < 0.8e9:
        rig.harness.spin_until(lambda: False, timeout=0.1)
    stamp = rig.now()
    rig.send_depth(sim_lunar.CAMERA_NAME, stamp)
    assert_held(*rig.send_colour(stamp),
                f'depth of {sim_lunar.APPROACH_CAMERA_NAME} is')
