"""Bad camera images through the real hazard_detector and risk_mitigator nodes.

Each image is published to the running detector; its hazard array must say why the frame
cannot be assessed (STATUS_ERROR, no hazards), the mitigator must turn that into a FAULT hold
that carries the reason (so the executor cannot move), and a good frame afterwards must be
assessed normally again (neither node crashed or got stuck).
"""
from pathlib import Path

import numpy as np
import pytest
import rclpy
from rclpy.parameter import Parameter
from sensor_msgs.msg import Image

from hazard_detector.hazard_detector_node import HazardDetectorNode
from risk_mitigator.risk_mitigator_node import RiskMitigatorNode
from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import HazardArray, MitigationDecision

ROOT = Path(__file__).resolve().parents[2]
COLOURS = str(ROOT / 'src' / 'hazard_detector' / 'config' / 'colours_lunar_habitat.yaml')
MODEL = str(ROOT / 'models' / 'rmaum' / 'lunar_habitat.json')
W, H = 160, 120


def grey_frame() -> np.ndarray:
    return np.full((H, W, 3), 90, np.uint8)


def image(encoding='rgb8', width=W, height=H, step=W * 3, data=None):
    msg = Image(encoding=encoding, width=width, height=height, step=step)
    msg.data = grey_frame().tobytes() if data is None else data
    return msg


def depth_with_nan():
    depth = np.full((H, W), 1.5, np.float32)
    depth[10:30, 20:60] = np.nan
    return image('32FC1', step=W * 4, data=depth.tobytes())


BAD_IMAGES = {
    'mono8': (image('mono8', step=W, data=bytes(W * H)), "unsupported encoding 'mono8'"),
    'yuv422': (image('yuv422', step=W * 2, data=bytes(W * H * 2)), "unsupported encoding"),
    'step_too_small': (image(step=W * 3 - 3, data=bytes((W * 3 - 3) * H)),
                       'step 477 is smaller than width*3 = 480'),
    'data_short_for_step': (image(data=bytes(W * 3 * H - 1)),
                            'expected step*height = 57600'),
    'data_long_for_step': (image(data=bytes(W * 3 * (H + 1))), 'expected step*height = 57600'),
    'empty': (image(width=0, height=0, step=0, data=b''), 'empty image (0x0)'),
    'nan_depth_32FC1': (depth_with_nan(), "'32FC1': a depth or range image (800 of 19200 "
                                          'pixels NaN or infinite), not a colour frame'),
}


@pytest.fixture(scope='module')
def graph():
    harness = RosHarness()
    harness.add(HazardDetectorNode(context=harness.context, parameter_overrides=[
        Parameter('colour_config', value=COLOURS), Parameter('use_yolo', value=False)]))
    harness.add(RiskMitigatorNode(context=harness.context, parameter_overrides=[
        Parameter('model_path', value=MODEL), Parameter('input_timeout', value=5.0)]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    seen = {'hazards': [], 'decisions': []}
    probe.create_subscription(HazardArray, 'hazards', seen['hazards'].append, qos.LATCHED)
    probe.create_subscription(MitigationDecision, 'mitigation_decision', seen['decisions'].append,
                              qos.LATCHED)
    camera = probe.create_publisher(Image, 'camera/image_raw', qos.SENSOR_DATA)
    assert harness.spin_until(lambda: camera.get_subscription_count() > 0)

    def send(msg):
        """Publish `msg` (stamped now) until the decision made from it arrives; return both."""
        msg.header.stamp = probe.get_clock().now().to_msg()

        def decided():
            return next((d for d in seen['decisions'] if d.header.stamp == msg.header.stamp), None)

        for _ in range(30):  # sensor-data QoS is best effort: publish again if it was lost
            camera.publish(msg)
            if harness.spin_until(lambda: decided() is not None, timeout=0.2):
                break
        hazards = next(h for h in seen['hazards'] if h.header.stamp == msg.header.stamp)
        return hazards, decided()

    yield send
    harness.close()


@pytest.mark.parametrize('case', list(BAD_IMAGES))
def test_bad_image_is_a_detector_error_and_a_fault_hold(graph, case):
    bad, reason = BAD_IMAGES[case]
    hazards, decision = graph(bad)
    assert hazards.detector_status == HazardArray.STATUS_ERROR and not hazards.hazards
    assert reason in hazards.status_message
    assert decision.status == MitigationDecision.STATUS_FAULT and decision.action == 'hold'
    assert decision.mitigate and reason in decision.explanation
    # both nodes still work: a good frame is assessed and decided normally
    hazards, decision = graph(image())
    assert hazards.detector_status == HazardArray.STATUS_OK and hazards.status_message == ''
    assert decision.status == MitigationDecision.STATUS_OK and decision.action == 'continue_task'
