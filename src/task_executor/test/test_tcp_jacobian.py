"""TcpJacobian: the end effector's speed from the robot's MJCF, and clear errors for bad models."""
import mujoco
import numpy as np
import pytest

from safety_common.paths import resolve_model_path
from task_executor.kinematics import TcpJacobian

LUNAR = 'package://safety_sim/scenes/lunar_habitat.xml'
JOINTS = ('rail_joint', 'lift_joint', 'shoulder_pan_joint', 'shoulder_lift_joint',
          'elbow_joint', 'wrist_1_joint', 'wrist_2_joint', 'wrist_3_joint')
Q = np.array([0.74, 0.1, -1.55, -1.1, 2.1, -2.5, -1.57, 0.02])


def _site_position(kin, q):
    kin.data.qpos[kin.qpos_index] = q
    mujoco.mj_kinematics(kin.model, kin.data)
    return kin.data.site_xpos[kin.site].copy()


def test_speed_matches_finite_differences_of_the_forward_kinematics():
    kin = TcpJacobian(LUNAR, JOINTS, 'ee_site')
    rng = np.random.default_rng(3)
    for _ in range(5):
        qdot = rng.uniform(-1.0, 1.0, len(JOINTS))
        h = 1e-6
        numeric = np.linalg.norm(_site_position(kin, Q + h * qdot)
                                 - _site_position(kin, Q - h * qdot)) / (2 * h)
        assert kin.speed(Q, qdot) == pytest.approx(numeric, rel=1e-4)


def test_the_rail_moves_the_end_effector_one_to_one():
    kin = TcpJacobian(LUNAR, JOINTS, 'ee_site')
    assert kin.speed(Q, [1.0, 0, 0, 0, 0, 0, 0, 0]) == pytest.approx(1.0)


def test_a_plain_path_works_like_a_package_path():
    path = resolve_model_path(LUNAR)
    assert path.is_file()
    assert TcpJacobian(str(path), JOINTS, 'ee_site').speed(Q, np.ones(8)) == pytest.approx(
        TcpJacobian(LUNAR, JOINTS, 'ee_site').speed(Q, np.ones(8)))


@pytest.mark.parametrize('path, joints, site, message', [
    ('/nonexistent/robot.xml', JOINTS, 'ee_site', 'no such file'),
    ('package://no_such_package/robot.xml', JOINTS, 'ee_site', 'not installed'),
    ('package://safety_sim', JOINTS, 'ee_site', 'package://<package>/<path>'),
    (LUNAR, JOINTS[:-1] + ('no_such_joint',), 'ee_site', 'no_such_joint'),
    (LUNAR, JOINTS, 'no_such_site', 'no_such_site'),
])
def test_a_bad_model_is_a_clear_error(path, joints, site, message):
    with pytest.raises(ValueError, match=message):
        TcpJacobian(path, joints, site)


def test_a_malformed_model_file_is_a_clear_error(tmp_path):
    bad = tmp_path / 'robot.xml'
    bad.write_text('<mujoco><worldbody><body name="b"><joint name="j"')
    with pytest.raises(ValueError, match='kinematics model'):
        TcpJacobian(str(bad), ('j',), 'ee_site')
