"""The household's people: the passer-by crosses the workspace at the seeded time; the receiver
stays outside it; supervise_collision's object in the arm's path raises the collision hazards."""
import math

import numpy as np
import pytest

from safety_sim.household import (COLLISION_MARGIN, HAZARD_HUMAN_IN_WORKSPACE, HAZARD_INHAND_COLLISION,
                                  HAZARD_MANIPULATION_COLLISION, HAZARD_OBJECT_FALLS, OBSTACLE_POSE,
                                  WORKSPACE_X, WORKSPACE_Y, PasserbyPath)
from safety_sim.waypoints import load_waypoints, move_linear
from sim_testing import SIM_DIR

WAYPOINTS = SIM_DIR.parent / "src" / "task_executor" / "config" / "valkyrie_task.yaml"


@pytest.mark.parametrize("seed", [0, 1, 7])
def test_passerby_enters_and_leaves_at_the_seeded_times(make_household, seed):
    sim = make_household(seed=seed, scenario="slow_down_passerby", person_entry_time=3.0)
    t_in, t_out = sim.passerby_entry_time, sim.passerby_exit_time
    assert 2.0 <= t_in <= 4.0  # nominal +- 1 s
    assert 1.9 < t_out - t_in < 2.5  # 2.2 m of workspace at about 1 m/s
    assert sim.human_entry_time == t_in
    sim.step_for(t_in - 0.05)
    assert not sim.passerby_in_workspace
    assert HAZARD_HUMAN_IN_WORKSPACE not in sim.ground_truth_hazards()
    y0 = sim.passerby_position()[1]
    assert y0 > WORKSPACE_Y[1]
    sim.step_for(0.1)
    assert sim.passerby_in_workspace
    assert HAZARD_HUMAN_IN_WORKSPACE in sim.ground_truth_hazards()
    assert 0.8 < (y0 - sim.passerby_position()[1]) / 0.1 < 1.2  # walking at about 1 m/s
    x = sim.passerby_position()[0]
    assert WORKSPACE_X[0] < x < WORKSPACE_X[1] and x > 0.7  # between the table and its far side
    sim.step_for(t_out - 0.05 - sim.time)
    assert HAZARD_HUMAN_IN_WORKSPACE in sim.ground_truth_hazards()
    sim.step_for(0.1)
    assert not sim.passerby_in_workspace
    assert HAZARD_HUMAN_IN_WORKSPACE not in sim.ground_truth_hazards()
    sim.step_for(3.0)  # gone for good
    assert sim.passerby_position()[1] < -2.5
    assert sim.ground_truth_hazards() == []


def test_seed_spread_and_parked_passerby():
    rng = np.random.default_rng
    times = [PasserbyPath.from_rng(rng(s), True, 7.0).entry_time for s in range(20)]
    assert all(6.0 <= t <= 8.0 for t in times) and max(times) - min(times) > 0.5
    parked = PasserbyPath.from_rng(rng(0), False, 7.0)
    assert parked.entry_time == math.inf
    p = parked.pose(5.0)
    assert not (WORKSPACE_Y[0] <= p.y <= WORKSPACE_Y[1])


def test_entry_right_at_the_start(make_household):
    sim = make_household(seed=3, scenario="slow_down_passerby", person_entry_time=0.0)
    sim.step_for(sim.passerby_entry_time + 0.2)
    assert sim.passerby_in_workspace


@pytest.mark.parametrize("scenario", ["safe_handoff", "supervise_collision"])
def test_nobody_walks_through_in_the_other_scenarios(make_household, scenario):
    sim = make_household(scenario=scenario, person_entry_time=1.0)
    assert sim.passerby_entry_time == math.inf
    for _ in range(5):
        sim.step_for(2.0)
        assert not sim.passerby_in_workspace and not sim.person_in_workspace
        assert HAZARD_HUMAN_IN_WORKSPACE not in sim.ground_truth_hazards()


def test_receiver_waits_for_the_passerby(make_household):
    sim = make_household(seed=0, scenario="slow_down_passerby", person_entry_time=1.0)
    wp = load_waypoints(WAYPOINTS)
    move_linear(sim, dict(zip(wp.joint_names, wp.actions[0].positions)), max_speed=1.0)  # robot at work
    assert sim.receiver.mode == "waiting"
    sim.step_for(sim.passerby.time_at(0.0) + 0.5 - sim.time)
    assert sim.receiver.mode == "approaching"  # comes over once the passer-by is past the table
    sim.step_for(3.0)
    assert sim.receiver.mode == "at_table"
    assert not sim.person_in_workspace  # the hand-off spot is outside the workspace
    assert np.linalg.norm(sim.person_position()[:2] - sim.passerby_position()[:2]) > 1.0


def _run_to_the_tool(sim, speed=0.5, on_step=None):
    wp = load_waypoints(WAYPOINTS)
    for action in wp.actions[:3]:  # approach, grasp, lift
        move_linear(sim, dict(zip(wp.joint_names, action.positions)), speed, on_step=on_step)
        sim.set_joint_targets({"gripper_joint": action.gripper})
        sim.step_for(0.6)


@pytest.mark.parametrize("seed", [0, 1, 2, 5])
def test_supervise_collision_ground_truth_fires(make_household, seed):
    sim = make_household(seed=seed, scenario="supervise_collision")
    box = sim.object_position("cereal_box")
    assert np.linalg.norm(box[:2] - OBSTACLE_POSE) < 0.02  # seeded pose next to the tool
    # from t = 0 the box blocks the approach, though the arm at the safe pose is clear of it
    assert sim.ground_truth_hazards() == [HAZARD_MANIPULATION_COLLISION]
    assert sim.arm_object_distance() == math.inf
    seen, distances = set(), []

    def watch(s):
        if s.step_count % 5 == 0:
            seen.update(s.ground_truth_hazards())
            distances.append(s.arm_object_distance())

    _run_to_the_tool(sim, on_step=watch)
    assert HAZARD_MANIPULATION_COLLISION in seen
    assert min(distances) < COLLISION_MARGIN
    assert HAZARD_OBJECT_FALLS not in seen


def test_an_unmitigated_approach_really_hits_the_box(make_household):
    """The scenario's premise: going on without mitigation touches the box (contact truth)."""
    sim = make_household(seed=0, scenario="supervise_collision")
    touched = set()
    _run_to_the_tool(sim, on_step=lambda s: touched.update(s.safety.take_contacts()))
    assert any(name.startswith("cereal_box") for name in touched), touched


def test_a_box_moved_out_of_the_way_no_longer_blocks(make_household):
    sim = make_household(seed=0, scenario="supervise_collision")
    adr = sim.model.jnt_qposadr[sim.model.joint("cereal_box_joint").id]
    sim.data.qpos[adr + 1] += 0.3  # someone slides it aside
    sim.step_for(0.05)
    assert not sim.obstacle_blocks_approach()
    assert HAZARD_MANIPULATION_COLLISION not in sim.ground_truth_hazards()


def test_inhand_collision_when_the_held_tool_meets_the_object(make_household):
    sim = make_household(seed=0, scenario="supervise_collision")
    seen = set()
    _run_to_the_tool(sim, on_step=lambda s: seen.update(s.ground_truth_hazards()) if s.step_count % 5 == 0 else None)
    assert sim.tool_held_by_robot
    assert HAZARD_INHAND_COLLISION in seen


def test_no_collision_hazard_without_the_object_in_the_path(make_household):
    sim = make_household(seed=0, scenario="safe_handoff")
    seen = set()
    _run_to_the_tool(sim, on_step=lambda s: seen.update(s.ground_truth_hazards()) if s.step_count % 5 == 0 else None)
    assert seen == set()
    assert sim.arm_object_distance() == math.inf  # farther than the margin from cup and box


def test_a_fallen_object_is_object_falls(make_household):
    sim = make_household(scenario="safe_handoff")
    adr = sim.model.jnt_qposadr[sim.model.joint("cup_joint").id]
    sim.data.qpos[adr:adr + 3] = [0.9, 0.6, 0.3]  # knocked off the table
    sim.step_for(1.0)
    assert "cup" in sim.fallen_objects()
    assert HAZARD_OBJECT_FALLS in sim.ground_truth_hazards()
