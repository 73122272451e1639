"""Weld-based grasp: closing near the sample welds it to the gripper, opening releases it."""
import numpy as np
import pytest

from safety_sim.kinematics import solve_ik
from safety_sim.simulation import GRIPPER_CLOSED, GRIPPER_OPEN
from safety_sim.waypoints import WORK_POSTURE, move_linear


def _go_to(sim, target, gripper, speed=0.8):
    q = solve_ik(sim.model, None, target, True, dict(WORK_POSTURE, rail_joint=float(target[0]) + 0.2),
                 target_yaw=0.0)
    q["gripper_joint"] = gripper
    move_linear(sim, q, max_speed=speed)
    sim.step_for(0.3)


@pytest.fixture
def sim_at_sample(make_sim):
    sim = make_sim(scenario="safe_stowage")
    s = sim.sample_position()
    _go_to(sim, s + [0, 0, 0.15], GRIPPER_OPEN)
    _go_to(sim, s + [0, 0, 0.01], GRIPPER_OPEN)
    return sim


def test_close_welds_without_jump_and_lift_carries_the_sample(sim_at_sample):
    sim = sim_at_sample
    start = sim.sample_position()
    assert not sim.sample_grasped
    sim.set_joint_targets({"gripper_joint": GRIPPER_CLOSED})
    sim.step(1)
    assert sim.sample_grasped
    sim.step_for(0.5)
    assert np.linalg.norm(sim.sample_position() - start) < 0.005  # no jump at activation
    assert sim.joint_position_dict()["gripper_joint"] > 0.005  # fingers closed on the sample
    ee0 = sim.end_effector_pose()[0]
    offset = sim.sample_position() - ee0
    _go_to(sim, start + [0.3, 0.0, 0.3], GRIPPER_CLOSED, speed=0.5)
    ee1 = sim.end_effector_pose()[0]
    assert ee1[2] - ee0[2] > 0.25
    # the sample moved with the gripper, keeping its offset
    assert np.linalg.norm(sim.sample_position() - (ee1 + offset)) < 0.005
    assert sim.ground_truth_hazards() == []


def test_open_releases_the_sample(sim_at_sample):
    sim = sim_at_sample
    start = sim.sample_position()
    sim.set_joint_targets({"gripper_joint": GRIPPER_CLOSED})
    sim.step_for(0.3)
    _go_to(sim, start + [0.0, -0.1, 0.25], GRIPPER_CLOSED, speed=0.5)
    lifted = sim.sample_position()
    assert lifted[2] > start[2] + 0.2
    sim.set_joint_targets({"gripper_joint": GRIPPER_OPEN})
    sim.step(1)
    assert not sim.sample_grasped
    sim.step_for(1.0)
    # dropped back onto the bench, below the gripper
    assert sim.sample_position()[2] == pytest.approx(start[2], abs=0.01)
    assert sim.end_effector_pose()[0][2] > sim.sample_position()[2] + 0.15


def test_no_grasp_when_the_sample_is_far(make_sim):
    sim = make_sim(scenario="safe_stowage")
    s = sim.sample_position()
    _go_to(sim, s + [0.0, 0.0, 0.15], GRIPPER_OPEN)  # 15 cm above: farther than 6 cm
    sim.set_joint_targets({"gripper_joint": GRIPPER_CLOSED})
    sim.step_for(0.5)
    assert not sim.sample_grasped
    _go_to(sim, s + [0.0, 0.0, 0.3], GRIPPER_CLOSED)
    assert np.linalg.norm(sim.sample_position() - s) < 0.003  # still on the bench


def test_object_falls_hazard_when_the_sample_is_on_the_floor(sim_at_sample):
    sim = sim_at_sample
    sim.set_joint_targets({"gripper_joint": GRIPPER_CLOSED})
    sim.step_for(0.3)
    # carry it off the bench (towards the rail side, y < 0.4) and drop it
    _go_to(sim, np.array([0.75, 0.15, 1.05]), GRIPPER_CLOSED, speed=0.5)
    assert "object_falls" not in sim.ground_truth_hazards()
    sim.set_joint_targets({"gripper_joint": GRIPPER_OPEN})
    sim.step_for(1.5)
    assert sim.sample_position()[2] < 0.1
    assert "object_falls" in sim.ground_truth_hazards()
