"""The self-occlusion check: rays from the camera into the robot's model at its joint positions."""
from pathlib import Path

import numpy as np
import pytest

from hazard_detector.detector import (STATUS_DEGRADED, STATUS_OK, HazardDetector,
                                      load_detector_config, load_self_occlusion)
from hazard_detector.self_occlusion import SelfOcclusion

CONFIG_DIR = Path(__file__).resolve().parents[1] / 'config'
SCENES = Path(__file__).resolve().parents[3] / 'sim' / 'safety_sim' / 'scenes'

# A camera at the origin looking down -z (MuJoCo's default: image right is +x, image up +y), a
# floor 10 m below and the "robot": a box on two slides, one metre down. At x = y = 0 the box
# fills the quadrant x < 0, y > 0 of everything the camera sees, the image's top left.
TOY = """
<mujoco>
  <worldbody>
    <geom name="floor" type="box" pos="0 0 -10" size="50 50 0.1"/>
    <camera name="eye" pos="0 0 0" fovy="90"/>
    <body name="robot" pos="0 0 -1">
      <joint name="slide_x" type="slide" axis="1 0 0"/>
      <joint name="slide_y" type="slide" axis="0 1 0"/>
      <geom type="box" pos="-5 5 0" size="5 5 0.05"/>
    </body>
  </worldbody>
</mujoco>
"""
WHOLE = [[0, 0], [1, 0], [1, 1], [0, 1]]
TOP_LEFT = [[0, 0], [0.5, 0], [0.5, 0.5], [0, 0.5]]
BOTTOM_LEFT = [[0, 0.5], [0.5, 0.5], [0.5, 1], [0, 1]]
TOP_RIGHT = [[0.5, 0], [1, 0], [1, 0.5], [0.5, 0.5]]


@pytest.fixture
def toy(tmp_path):
    path = tmp_path / 'toy.xml'
    path.write_text(TOY)
    return path


def test_the_rays_find_the_quadrant_the_robot_hides(toy):
    for polygon, hidden in ((WHOLE, 0.25), (TOP_LEFT, 1.0), (BOTTOM_LEFT, 0.0), (TOP_RIGHT, 0.0)):
        check = SelfOcclusion(toy, 'eye', ['robot'], polygon)
        assert check.set_joints(['slide_x', 'slide_y'], [0.0, 0.0]) == 2
        assert check.fraction(4 / 3) == pytest.approx(hidden), polygon


def test_the_joint_positions_move_the_robot_out_of_view(toy):
    check = SelfOcclusion(toy, 'eye', ['robot'], WHOLE)
    check.set_joints(['slide_y'], [-5.0])  # the box down to the view's bottom: the left half
    assert check.fraction(4 / 3) == pytest.approx(1.0 / 2)
    check.set_joints(['slide_x'], [-20.0])  # and out past its left side
    assert check.fraction(4 / 3) == 0.0


def test_only_the_robots_own_body_counts(toy):
    # the floor is hit by every ray the box does not stop; it is not the robot
    check = SelfOcclusion(toy, 'eye', ['robot'], WHOLE)
    check.set_joints(['slide_x'], [-20.0])
    assert check.fraction(1.0) == 0.0
    assert check.joint_names == ('slide_x', 'slide_y')


def test_joint_states_it_does_not_know_change_nothing(toy):
    check = SelfOcclusion(toy, 'eye', ['robot'], WHOLE)
    assert not check.joints_set
    assert check.set_joints(['elbow', 'slide_x'], [1.0, float('nan')]) == 0
    assert not check.joints_set
    check.set_joints(['slide_x'], [0.0])
    assert check.joints_set
    check.forget_joints()
    assert not check.joints_set


@pytest.mark.parametrize('args, words', [
    (('missing.xml', 'eye', ['robot'], WHOLE), 'no such file'),
    ((None, 'nose', ['robot'], WHOLE), 'nose'),
    ((None, 'eye', ['tail'], WHOLE), 'tail'),
    ((None, 'eye', [], WHOLE), 'no robot bodies'),
    ((None, 'eye', ['robot'], [[0, 0], [1, 1]]), 'at least 3 points'),
])
def test_a_bad_self_model_says_what_is_wrong(toy, tmp_path, args, words):
    model = toy if args[0] is None else tmp_path / args[0]
    with pytest.raises(ValueError, match=words):
        SelfOcclusion(model, *args[1:])


def test_a_broken_model_file_is_a_clear_error(tmp_path):
    path = tmp_path / 'broken.xml'
    path.write_text('<mujoco><worldbody><geom type="nonsense"/></worldbody></mujoco>')
    with pytest.raises(ValueError, match='broken.xml'):
        SelfOcclusion(path, 'eye', ['robot'], WHOLE)


def _household():
    config = load_detector_config(CONFIG_DIR / 'colours_household.yaml')
    check, error = load_self_occlusion(config, SCENES / 'household.xml', 'head_camera',
                                       ['pelvis', 'torso'])
    assert error == ''
    return config, check


def test_valkyries_arms_at_rest_hide_little_of_the_workspace():
    _, check = _household()
    check.set_joints(['waist_yaw_joint'], [0.0])
    assert check.fraction(4 / 3) < 0.2


def test_an_arm_raised_before_the_head_camera_hides_the_workspace():
    config, check = _household()
    # the right shoulder pitched forward and rolled in, the elbow bent: the forearm across the view
    check.set_joints(['right_shoulder_pitch_joint', 'right_shoulder_roll_joint',
                      'right_elbow_joint'], [-1.6, 0.5, -1.55])
    assert check.fraction(4 / 3) > config.self_occlusion_degraded


def test_the_detector_says_when_its_own_body_hides_the_workspace(toy):
    config = load_detector_config(CONFIG_DIR / 'colours_household.yaml')
    grey = np.full((240, 320, 3), 128, np.uint8)
    detector = HazardDetector(config)
    check = SelfOcclusion(toy, 'eye', ['robot'], WHOLE)
    detector.attach_self_occlusion(check)
    first = detector.assess(grey)
    assert first.status == STATUS_DEGRADED and 'no recent joint state' in first.message
    check.set_joints(['slide_x'], [-20.0])
    clear = detector.assess(grey)
    assert (clear.status, clear.message, clear.self_occluded) == (STATUS_OK, '', 0.0)
    check.set_joints(['slide_x', 'slide_y'], [5.0, -5.0])  # the box fills the whole view
    hidden = detector.assess(grey)
    assert hidden.status == STATUS_DEGRADED and hidden.self_occluded == 1.0
    assert "the robot's own body hides 100% of the image region 'person_view'" in hidden.message
    detector.attach_self_occlusion(None, 'self model missing.xml: no such file')
    broken = detector.assess(grey)
    assert broken.status == STATUS_DEGRADED and 'no such file' in broken.message


def test_a_configuration_without_a_region_cannot_check(toy):
    config = load_detector_config(CONFIG_DIR / 'colours_lunar_habitat.yaml')
    check, error = load_self_occlusion(config, toy, 'eye', ['robot'])
    assert check is None and 'no self_occlusion region' in error


def test_each_robot_gets_the_check_its_launch_configures():
    from hazard_detector_tools.detect_eval import robot_self_occlusion

    household = load_detector_config(CONFIG_DIR / 'colours_household.yaml')
    check = robot_self_occlusion('household', household)
    assert check is not None and 'right_elbow_joint' in check.joint_names
    lunar = load_detector_config(CONFIG_DIR / 'colours_lunar_habitat.yaml')
    assert robot_self_occlusion('lunar_habitat', lunar) is None
