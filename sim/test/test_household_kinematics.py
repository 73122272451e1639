"""IK for Valkyrie's right arm + waist (kinematics.py), including the slanted top grasp."""
import mujoco
import numpy as np
import pytest

from safety_sim.household import SCENE_PATH, TASK_JOINT_NAMES
from safety_sim.household_waypoints import TILT, WORK_POSTURE
from safety_sim.kinematics import site_pose, solve_ik_result, target_rotation
from safety_sim.waypoints import move_linear


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(SCENE_PATH))


def _tool(model):
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("safe_pose").id)
    mujoco.mj_forward(model, data)
    return data.site_xpos[model.site("tool_grasp_site").id].copy()


def _targets(model):
    tool = _tool(model)
    return {
        "above_tool": tool + [-0.02, 0, 0.12],
        "at_tool": tool + [0, 0, 0.01],
        "present": np.array([0.56, -0.20, 1.12]),
        "hand_off": np.array([0.60, -0.20, 1.10]),
    }


def test_target_rotation_with_tilt():
    r = target_rotation(True, 0.0, 0.0)
    assert np.allclose(r, np.diag([1.0, -1.0, -1.0]))
    r = target_rotation(True, 0.0, 1.0)
    assert np.allclose(r[:, 2], [np.sin(1.0), 0.0, -np.cos(1.0)])  # approach axis forward-down
    assert np.allclose(r[:, 1], [0.0, -1.0, 0.0])  # the fingers still close along y
    assert np.allclose(r @ r.T, np.eye(3))
    assert target_rotation(True, None, 1.0) is None


@pytest.mark.parametrize("which", ["above_tool", "at_tool", "present", "hand_off"])
def test_ik_reaches_the_task_targets(model, which):
    target = _targets(model)[which]
    res = solve_ik_result(model, None, target, True, WORK_POSTURE, TASK_JOINT_NAMES, target_yaw=0.0,
                          target_tilt=TILT, q_rest=WORK_POSTURE, max_iterations=2000)
    assert res.position_error < 1e-3 and res.orientation_error < 1e-2
    assert set(res.positions) == set(TASK_JOINT_NAMES)
    pos, quat = site_pose(model, res.positions)
    assert np.linalg.norm(pos - target) < 1e-3
    rmat = np.zeros(9)
    mujoco.mju_quat2Mat(rmat, quat)
    assert np.allclose(rmat.reshape(3, 3), target_rotation(True, 0.0, TILT), atol=0.01)
    for name, value in res.positions.items():
        lo, hi = model.joint(name).range
        assert lo - 1e-9 <= value <= hi + 1e-9


def test_ik_stops_at_the_joint_limits_when_out_of_reach(model):
    res = solve_ik_result(model, None, [1.5, -0.3, 1.0], True, WORK_POSTURE, TASK_JOINT_NAMES,
                          target_yaw=0.0, target_tilt=TILT, max_iterations=300)
    assert not res.converged and res.position_error > 0.3
    for name, value in res.positions.items():
        lo, hi = model.joint(name).range
        assert lo - 1e-9 <= value <= hi + 1e-9


def test_position_actuators_track_an_ik_solution(make_household):
    sim = make_household(scenario="safe_handoff")
    target = _targets(sim.model)["present"]
    res = solve_ik_result(sim.model, None, target, True, WORK_POSTURE, TASK_JOINT_NAMES, target_yaw=0.0,
                          target_tilt=TILT, q_rest=WORK_POSTURE, max_iterations=2000)
    move_linear(sim, res.positions, max_speed=0.8)
    sim.step_for(0.8)
    pos, _ = sim.end_effector_pose()
    assert np.linalg.norm(pos - target) < 3e-3  # steady state (gravity-compensated arm)
