"""Node tests: real rclpy and DDS in one process, each test in a private context."""
from pathlib import Path

import numpy as np
import pytest

import rclpy  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from sensor_msgs.msg import Image, JointState  # noqa: E402

from hazard_detector.hazard_detector_node import HazardDetectorNode  # noqa: E402
from safety_common import qos  # noqa: E402
from safety_common.testing import RosHarness  # noqa: E402
from safety_interfaces.msg import HazardArray  # noqa: E402

CONFIG = str(Path(__file__).resolve().parents[1] / 'config' / 'colours_lunar_habitat.yaml')


def image(rgb, encoding='rgb8', stamp_sec=1):
    msg = Image()
    msg.header.stamp.sec = stamp_sec
    msg.height, msg.width = rgb.shape[:2]
    msg.encoding = encoding
    msg.step = msg.width * 3
    msg.data = rgb.tobytes()
    return msg


def person_frame():
    rgb = np.full((240, 320, 3), 90, np.uint8)
    rgb[150:200, 150:170] = (190, 86, 10)
    return rgb


@pytest.fixture
def graph():
    harness = RosHarness()
    detector = harness.add(HazardDetectorNode(
        context=harness.context,
        parameter_overrides=[Parameter('colour_config', value=CONFIG)]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    received = []
    probe.create_subscription(HazardArray, 'hazards', received.append, qos.LATCHED)
    publisher = probe.create_publisher(Image, 'camera/image_raw', qos.SENSOR_DATA)
    harness.spin_until(lambda: publisher.get_subscription_count() > 0)
    yield harness, publisher, received, detector
    harness.close()


def send_until(harness, publisher, msg, received, predicate, before=None):
    for _ in range(50):
        if before is not None:
            before()  # e.g. the joint state the frame needs (best effort: the first may be lost)
        publisher.publish(msg)
        if harness.spin_until(lambda: any(predicate(m) for m in received), timeout=0.1):
            return next(m for m in received if predicate(m))
    raise AssertionError(f'no matching hazard array among {len(received)} received: '
                         f'{sorted({m.status_message for m in received})}')


def test_person_in_workspace_is_published_as_a_hazard(graph):
    harness, publisher, received, _ = graph
    # the first frame, before YOLO (async) has finished one, is DEGRADED
    found = send_until(harness, publisher, image(person_frame()), received,
                       lambda m: len(m.hazards) == 1
                       and m.detector_status == HazardArray.STATUS_OK)
    assert found.hazards[0].name == 'human_enters_workspace'
    assert found.hazards[0].risk == pytest.approx(0.2)
    assert found.header.stamp.sec == 1


@pytest.mark.parametrize('mutate, reason', [
    (lambda m: setattr(m, 'encoding', 'mono8'), 'unsupported encoding'),
    (lambda m: setattr(m, 'height', m.height + 1), 'expected step*height'),
])
def test_bad_image_reports_an_error_and_the_node_survives(graph, mutate, reason):
    harness, publisher, received, detector = graph
    bad = image(person_frame())
    mutate(bad)
    found = send_until(harness, publisher, bad, received,
                       lambda m: m.detector_status == HazardArray.STATUS_ERROR)
    assert reason in found.status_message and not found.hazards
    # still alive: a good frame afterwards is assessed normally
    received.clear()
    send_until(harness, publisher, image(np.full((240, 320, 3), 90, np.uint8)), received,
               lambda m: m.detector_status == HazardArray.STATUS_OK)


def test_unreadable_configuration_fails_safe():
    with RosHarness() as harness:
        harness.add(HazardDetectorNode(
            context=harness.context,
            parameter_overrides=[Parameter('colour_config', value='/nonexistent.yaml')]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        received = []
        probe.create_subscription(HazardArray, 'hazards', received.append, qos.LATCHED)
        publisher = probe.create_publisher(Image, 'camera/image_raw', qos.SENSOR_DATA)
        harness.spin_until(lambda: publisher.get_subscription_count() > 0)
        found = send_until(harness, publisher, image(person_frame()), received, lambda m: True)
        assert found.detector_status == HazardArray.STATUS_ERROR
        assert 'nonexistent.yaml' in found.status_message


def start(harness, overrides):
    harness.add(HazardDetectorNode(context=harness.context, parameter_overrides=overrides))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    received = []
    probe.create_subscription(HazardArray, 'hazards', received.append, qos.LATCHED)
    publisher = probe.create_publisher(Image, 'camera/image_raw', qos.SENSOR_DATA)
    harness.spin_until(lambda: publisher.get_subscription_count() > 0)
    return publisher, received


def test_unloadable_yolo_model_degrades_to_blobs_with_the_reason():
    with RosHarness() as harness:
        publisher, received = start(harness, [Parameter('colour_config', value=CONFIG),
                                              Parameter('yolo_model', value='/nonexistent.onnx')])
        found = send_until(harness, publisher, image(person_frame()), received,
                           lambda m: len(m.hazards) == 1)
        assert found.detector_status == HazardArray.STATUS_DEGRADED
        assert 'nonexistent.onnx' in found.status_message
        assert 'colour blobs only' in found.status_message
        assert found.hazards[0].name == 'human_enters_workspace'
        assert found.hazards[0].source == 'colour_blob'


def test_yolo_switched_off_is_blobs_only_and_ok():
    with RosHarness() as harness:
        publisher, received = start(harness, [Parameter('colour_config', value=CONFIG),
                                              Parameter('use_yolo', value=False),
                                              Parameter('yolo_model', value='/nonexistent.onnx')])
        found = send_until(harness, publisher, image(person_frame()), received,
                           lambda m: len(m.hazards) == 1)
        assert found.detector_status == HazardArray.STATUS_OK and found.status_message == ''


@pytest.mark.parametrize('value, reason', [(0, 'image is dark'), (255, 'image is saturated')])
def test_black_or_blinding_frames_are_errors_not_crashes(graph, value, reason):
    harness, publisher, received, _ = graph
    found = send_until(harness, publisher, image(np.full((240, 320, 3), value, np.uint8)), received,
                       lambda m: m.detector_status == HazardArray.STATUS_ERROR)
    assert reason in found.status_message and not found.hazards


@pytest.fixture(scope='module')
def astronaut_frame():
    from hazard_detector_tools.dataset import make_scene, render_sample

    return render_sample(make_scene('lunar_habitat'), 700100003, resolution=(320, 240),
                         person='inside', camera_jitter=False).image


@pytest.mark.parametrize('mode', ['async', 'sync'])
def test_yolo_boxes_fuse_with_the_blobs_in_either_mode(astronaut_frame, mode):
    with RosHarness() as harness:
        publisher, received = start(harness, [Parameter('colour_config', value=CONFIG),
                                              Parameter('yolo_mode', value=mode)])
        found = send_until(harness, publisher, image(astronaut_frame), received,
                           lambda m: m.hazards and m.detector_status == HazardArray.STATUS_OK)
        assert found.hazards[0].name == 'human_enters_workspace'
        assert found.hazards[0].source == 'fused'
        if mode == 'sync':  # every frame waits for its own YOLO pass: never degraded
            assert all(m.detector_status == HazardArray.STATUS_OK for m in received)


@pytest.mark.parametrize('step, words', [(1, 's older than this frame (at most 0.3 s)'),
                                         (-1, 's newer than this one (the clock went back)')])
def test_yolo_boxes_too_old_or_from_the_future_are_not_used(astronaut_frame, step, words):
    # frames 1 s apart: the newest finished YOLO frame is always a whole second from this one
    # (1 s older; or 1 s newer when the clock runs back, as after a sim restart)
    with RosHarness() as harness:
        publisher, received = start(harness, [Parameter('colour_config', value=CONFIG),
                                              Parameter('yolo_max_age', value=0.3)])
        stamp = 100
        for _ in range(40):
            stamp += step
            publisher.publish(image(astronaut_frame, stamp_sec=stamp))
            harness.spin_until(lambda: False, timeout=0.1)
            if any(m.hazards for m in received) and any(words in m.status_message
                                                        for m in received):
                break
        late = [m for m in received if words in m.status_message]
        assert late, [m.status_message for m in received]
        assert all(m.detector_status == HazardArray.STATUS_DEGRADED for m in received)
        assert 'colour blobs only' in late[-1].status_message
        raised = [m for m in received if m.hazards]
        assert raised and all(h.source == 'colour_blob' for m in raised for h in m.hazards)


HOUSEHOLD = str(Path(__file__).resolve().parents[1] / 'config' / 'colours_household.yaml')
# a camera looking down -z at a box robot on a slide: at slide_x 0 the box fills the view
TOY_ROBOT = """
<mujoco>
  <worldbody>
    <camera name="eye" pos="0 0 0" fovy="90"/>
    <body name="robot" pos="0 0 -1">
      <joint name="slide_x" type="slide" axis="1 0 0"/>
      <geom type="box" size="5 5 0.05"/>
    </body>
  </worldbody>
</mujoco>
"""


def joint_state(slide_x, stamp_sec):
    msg = JointState()
    msg.header.stamp.sec = stamp_sec
    msg.name, msg.position = ['slide_x'], [slide_x]
    return msg


def test_the_node_follows_the_joint_states_and_says_when_its_body_hides_the_workspace(tmp_path):
    model = tmp_path / 'toy_robot.xml'
    model.write_text(TOY_ROBOT)
    with RosHarness() as harness:
        publisher, received = start(harness, [
            Parameter('colour_config', value=HOUSEHOLD), Parameter('use_yolo', value=False),
            Parameter('self_model', value=str(model)), Parameter('self_model_camera', value='eye'),
            Parameter('self_model_bodies', value='robot')])
        probe = harness.nodes[-1]
        joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
        harness.spin_until(lambda: joints.get_subscription_count() > 0)
        grey = np.full((240, 320, 3), 128, np.uint8)
        first = send_until(harness, publisher, image(grey, stamp_sec=1), received, lambda m: True)
        assert first.detector_status == HazardArray.STATUS_DEGRADED
        assert 'no recent joint state' in first.status_message
        hidden = "the robot's own body hides 100% of the image region 'person_view'"
        for slide_x, words in ((20.0, ''), (0.0, hidden)):
            received.clear()
            found = send_until(harness, publisher, image(grey, stamp_sec=2), received,
                               lambda m: (words in m.status_message) if words
                               else m.status_message == '',
                               before=lambda: joints.publish(joint_state(slide_x, stamp_sec=2)))
            assert found.detector_status == (HazardArray.STATUS_DEGRADED if words
                                             else HazardArray.STATUS_OK)
        # joint states that stopped coming no longer say where the robot is
        old = send_until(harness, publisher, image(grey, stamp_sec=5), received,
                         lambda m: 'no recent joint state' in m.status_message)
        assert old.detector_status == HazardArray.STATUS_DEGRADED


def test_a_self_model_that_cannot_load_degrades_every_assessment():
    with RosHarness() as harness:
        publisher, received = start(harness, [
            Parameter('colour_config', value=HOUSEHOLD), Parameter('use_yolo', value=False),
            Parameter('self_model', value='/nonexistent_robot.xml'),
            Parameter('self_model_camera', value='eye'),
            Parameter('self_model_bodies', value='robot')])
        found = send_until(harness, publisher, image(person_frame()), received, lambda m: True)
        assert found.detector_status == HazardArray.STATUS_DEGRADED
        assert 'nonexistent_robot.xml' in found.status_message


ROOM = str(Path(__file__).resolve().parents[1] / 'config' / 'colours_household_room.yaml')


def test_a_person_only_the_second_camera_sees_is_published_and_its_silence_degrades():
    """Household: the head camera sees nobody (its arm may hide them), the room camera, looking
    down at the workspace, sees a shirt on the robot's side of its middle row."""
    with RosHarness() as harness:
        publisher, received = start(harness, [
            Parameter('environment', value='household'),
            Parameter('colour_config', value=HOUSEHOLD), Parameter('use_yolo', value=False),
            Parameter('second_view_config', value=ROOM),
            Parameter('second_view_name', value='room_camera')])
        probe = harness.nodes[-1]
        room = probe.create_publisher(Image, 'second_camera/image_raw', qos.SENSOR_DATA)
        harness.spin_until(lambda: room.get_subscription_count() > 0)
        grey = np.full((240, 320, 3), 128, np.uint8)
        first = send_until(harness, publisher, image(grey, stamp_sec=1), received, lambda m: True)
        assert first.detector_status == HazardArray.STATUS_DEGRADED
        assert 'room_camera: no frame yet' in first.status_message
        # from above: a shirt split in two by its wearer's head, both halves below row 120
        seen = grey.copy()
        seen[130:150, 140:180] = (200, 90, 20)
        seen[160:175, 140:180] = (200, 90, 20)
        received.clear()
        found = send_until(harness, publisher, image(grey, stamp_sec=2), received,
                           lambda m: len(m.hazards) == 1,
                           before=lambda: room.publish(image(seen, stamp_sec=2)))
        assert found.detector_status == HazardArray.STATUS_OK, found.status_message
        assert found.hazards[0].name == 'human_enters_workspace'
        assert found.hazards[0].source == 'colour_blob@room_camera'
        # the same shirt beyond the workspace's far edge (above the middle row) is no hazard
        beyond = grey.copy()
        beyond[40:90, 140:180] = (200, 90, 20)
        received.clear()
        send_until(harness, publisher, image(grey, stamp_sec=3), received,
                   lambda m: m.detector_status == HazardArray.STATUS_OK and not m.hazards,
                   before=lambda: room.publish(image(beyond, stamp_sec=3)))
        # an image the room camera's detector cannot read: DEGRADED, saying which view and why
        received.clear()
        bad = send_until(harness, publisher, image(grey, stamp_sec=4), received,
                         lambda m: 'room_camera unusable' in m.status_message,
                         before=lambda: room.publish(image(seen, 'bgr16', stamp_sec=4)))
        assert bad.detector_status == HazardArray.STATUS_DEGRADED
        assert 'cannot assess image' in bad.status_message, bad.status_message
        # the room camera stopped: the head camera alone goes on, DEGRADED with the reason
        stale = send_until(harness, publisher, image(grey, stamp_sec=5), received,
                           lambda m: 'older than this one' in m.status_message)
        assert stale.detector_status == HazardArray.STATUS_DEGRADED
        assert 'room_camera' in stale.status_message


def test_a_second_view_of_another_environment_fails_safe():
    with RosHarness() as harness:
        publisher, received = start(harness, [Parameter('colour_config', value=CONFIG),
                                              Parameter('use_yolo', value=False),
                                              Parameter('second_view_config', value=ROOM)])
        found = send_until(harness, publisher, image(person_frame()), received, lambda m: True)
        assert found.detector_status == HazardArray.STATUS_ERROR
        assert 'household configuration, not lunar_habitat' in found.status_message
