"""Damped-least-squares IK over rail, lift and UR10e joints."""
import mujoco
import numpy as np
import pytest

from safety_sim.kinematics import IK_JOINT_NAMES, site_pose, solve_ik, solve_ik_result
from safety_sim.simulation import SCENE_PATH
from safety_sim.waypoints import WORK_POSTURE, move_linear


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(SCENE_PATH))


def _targets(model):
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("safe_pose").id)
    mujoco.mj_forward(model, data)
    sample = data.xpos[model.body("sample").id].copy()
    container = data.site_xpos[model.site("container_site").id].copy()
    return {
        "above_sample": sample + [0, 0, 0.15],
        "at_sample": sample + [0, 0, 0.01],
        "above_container": container + [0, 0, 0.25],
        "in_container": container + [0, 0, 0.04],
    }


def _pointing_down(quat) -> float:
    r = np.zeros(9)
    mujoco.mju_quat2Mat(r, quat)
    return float(r.reshape(3, 3)[:, 2] @ np.array([0.0, 0.0, -1.0]))


@pytest.mark.parametrize("which", ["above_sample", "at_sample", "above_container", "in_container"])
def test_ik_reaches_targets_with_gripper_down(model, which):
    target = _targets(model)[which]
    seed = dict(WORK_POSTURE, rail_joint=float(target[0]) + 0.2)
    q = solve_ik(model, None, target, target_down=True, q_init=seed)
    assert set(q) == set(IK_JOINT_NAMES)
    pos, quat = site_pose(model, q)
    assert np.linalg.norm(pos - target) < 0.01
    assert _pointing_down(quat) > np.cos(np.radians(2.0))
    for name, value in q.items():
        lo, hi = model.joint(name).range
        assert lo - 1e-9 <= value <= hi + 1e-9


def test_ik_from_the_safe_pose_and_with_fixed_yaw(model):
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("safe_pose").id)
    target = _targets(model)["above_container"]
    res = solve_ik_result(model, data, target, True, dict(WORK_POSTURE, rail_joint=1.7), target_yaw=0.5)
    assert res.converged and res.position_error < 1e-3
    pos, quat = site_pose(model, res.positions)
    r = np.zeros(9)
    mujoco.mju_quat2Mat(r, quat)
    x_axis = r.reshape(3, 3)[:, 0]
    assert np.arctan2(x_axis[1], x_axis[0]) == pytest.approx(0.5, abs=0.01)
    # data was only read
    assert data.qpos[model.jnt_qposadr[model.joint("rail_joint").id]] == 0.0


def test_ik_respects_joint_ranges_for_unreachable_targets(model):
    # far above the lift's reach: the solver must stop at the limits, not go beyond them
    res = solve_ik_result(model, None, [1.0, 0.5, 4.0], True, dict(WORK_POSTURE, rail_joint=1.0),
                          max_iterations=200)
    assert not res.converged
    for name, value in res.positions.items():
        lo, hi = model.joint(name).range
        assert lo - 1e-9 <= value <= hi + 1e-9
    assert res.positions["lift_joint"] == pytest.approx(0.7, abs=1e-6)


def test_ik_subset_of_joints_keeps_the_others(model):
    target = _targets(model)["above_sample"]
    seed = dict(WORK_POSTURE, rail_joint=0.75)
    joints = IK_JOINT_NAMES[1:]  # rail fixed
    q = solve_ik(model, None, target, True, seed, joint_names=joints)
    assert "rail_joint" not in q
    pos, _ = site_pose(model, dict(q, rail_joint=0.75))
    assert np.linalg.norm(pos - target) < 0.01


@pytest.mark.parametrize("which", ["above_sample", "above_container"])
def test_position_actuators_track_ik_solutions_in_physics(make_sim, which):
    sim = make_sim(scenario="safe_stowage")
    target = _targets(sim.model)[which]
    q = solve_ik(sim.model, None, target, True, dict(WORK_POSTURE, rail_joint=float(target[0]) + 0.2))
    move_linear(sim, q, max_speed=0.8)
    sim.step_for(1.0)  # settle
    pos, quat = sim.end_effector_pose()
    assert np.linalg.norm(pos - target) < 0.01  # steady state under gravity
    assert _pointing_down(quat) > np.cos(np.radians(2.0))
    _, vel = sim.joint_velocities()
    assert np.abs(vel).max() < 1e-2
