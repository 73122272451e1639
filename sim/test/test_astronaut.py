"""The astronaut walks into the workspace at the seeded time; ground truth reports it."""
import numpy as np
import pytest

from safety_sim.simulation import (HAZARD_HUMAN_IN_WORKSPACE, WORKSPACE_X, WORKSPACE_Y,
                                   AstronautPath)


@pytest.mark.parametrize("seed", [0, 1, 7])
def test_astronaut_enters_at_the_seeded_time(make_sim, seed):
    sim = make_sim(seed=seed, astronaut_entry_time=3.0)
    t_entry = sim.astronaut_entry_time
    assert 2.0 <= t_entry <= 4.0  # nominal +- 1 s
    # outside (and no hazard) until just before the entry time
    sim.step_for(t_entry - 0.05)
    assert not sim.astronaut_in_workspace
    assert HAZARD_HUMAN_IN_WORKSPACE not in sim.ground_truth_hazards()
    x_before = sim.astronaut_position()[0]
    assert x_before > WORKSPACE_X[1]
    # inside just after it
    sim.step_for(0.1)
    assert sim.astronaut_in_workspace
    assert HAZARD_HUMAN_IN_WORKSPACE in sim.ground_truth_hazards()
    # walking at about 1 m/s
    speed = (x_before - sim.astronaut_position()[0]) / 0.1
    assert 0.8 < speed < 1.2
    # then stops next to the bench and stays inside
    sim.step_for(3.0)
    p1 = sim.astronaut_position()
    sim.step_for(2.0)
    p2 = sim.astronaut_position()
    assert np.linalg.norm(p2 - p1) < 1e-9
    assert sim.astronaut_in_workspace and HAZARD_HUMAN_IN_WORKSPACE in sim.ground_truth_hazards()
    assert WORKSPACE_X[0] < p2[0] < WORKSPACE_X[1] and WORKSPACE_Y[0] < p2[1] < WORKSPACE_Y[1]
    assert 1.05 < p2[1] < 1.6  # on the far side of the bench (bench edge y = 1.04)
    assert 0.1 < p2[0] < 2.0


def test_default_entry_time_and_seed_spread():
    times = [AstronautPath.from_seed(s, "abort_on_astronaut", 8.0).entry_time for s in range(20)]
    assert all(7.0 <= t <= 9.0 for t in times)
    assert max(times) - min(times) > 0.5  # the seed really moves it
    paths = {AstronautPath.from_seed(s, "abort_on_astronaut", 8.0).stop_x for s in range(5)}
    assert len(paths) == 5  # and the path


def test_entry_can_happen_right_at_the_start(make_sim):
    sim = make_sim(seed=3, astronaut_entry_time=0.0)
    sim.step_for(max(sim.astronaut_entry_time, 0.0) + 0.2)
    assert sim.astronaut_in_workspace


def test_safe_stowage_astronaut_never_enters(make_sim):
    sim = make_sim(seed=0, scenario="safe_stowage", astronaut_entry_time=1.0)
    assert sim.astronaut_entry_time == float("inf")
    for _ in range(6):
        sim.step_for(2.0)
        assert not sim.astronaut_in_workspace
        assert sim.ground_truth_hazards() == []


def test_bad_arguments_are_rejected(make_sim):
    with pytest.raises(ValueError):
        make_sim(scenario="moon_walk")
    with pytest.raises(ValueError):
        make_sim(lighting_scale=5.0)
    with pytest.raises(ValueError):
        make_sim(astronaut_entry_time=float("nan"))
