"""Seeded lighting and object randomisation (both scenes): deterministic, in range, off by default."""
import numpy as np
import pytest

from safety_sim import lighting as L
from safety_sim.household import HouseholdSim
from safety_sim.simulation import LunarHabitatSim

SCENES = {"lunar_habitat": LunarHabitatSim, "household": HouseholdSim}


def _lights(sim):
    m = sim.model
    return (m.light_diffuse.copy(), m.light_ambient.copy(), m.light_dir.copy(),
            np.asarray(m.vis.headlight.diffuse).copy())


@pytest.mark.parametrize("scene", SCENES)
def test_off_by_default_and_lighting_scale_only_scales(scene):
    base = SCENES[scene]()
    scaled = SCENES[scene](lighting_scale=0.5)
    assert not base.lighting.randomized and base.lighting.scale == 1.0
    d0, a0, dir0, h0 = _lights(base)
    d1, a1, dir1, h1 = _lights(scaled)
    assert np.allclose(d1, 0.5 * d0) and np.allclose(h1, 0.5 * h0)
    assert np.array_equal(a1, a0) and np.array_equal(dir1, dir0)
    base.close(), scaled.close()


@pytest.mark.parametrize("scene", SCENES)
def test_randomised_lighting_is_deterministic_and_in_range(scene):
    cls = SCENES[scene]
    nominal = cls()
    d0, a0, dir0, _ = _lights(nominal)
    a, b = cls(seed=11, randomize_lighting=True), cls(seed=11, randomize_lighting=True)
    assert a.lighting == b.lighting
    for x, y in zip(_lights(a), _lights(b)):
        assert np.array_equal(x, y)
    assert np.array_equal(a.render_camera(), b.render_camera())
    scales = []
    for seed in range(12):
        sim = cls(seed=seed, randomize_lighting=True)
        lit = sim.lighting
        assert lit.randomized and sim.lighting_scale == lit.scale
        assert L.LIGHTING_SCALE_RANGE[0] <= lit.scale <= L.LIGHTING_SCALE_RANGE[1]
        assert all(L.TINT_RANGE[0] <= t <= L.TINT_RANGE[1] for t in lit.tint)
        d, amb, dirs, _ = _lights(sim)
        assert np.allclose(d, d0 * lit.scale * np.asarray(lit.tint))
        assert np.allclose(amb, a0 * np.asarray(lit.tint))
        for i in range(sim.model.nlight):
            if L.is_directional(sim.model, i):
                el = L.elevation(dirs[i])
                assert L.ELEVATION_RANGE[0] - 1e-9 <= el <= L.ELEVATION_RANGE[1] + 1e-9  # from above
                assert abs(el - L.elevation(dir0[i])) <= L.ELEVATION_JITTER + 1e-9
                turn = np.arctan2(dirs[i][1], dirs[i][0]) - np.arctan2(dir0[i][1], dir0[i][0])
                assert abs((turn + np.pi) % (2 * np.pi) - np.pi) <= L.AZIMUTH_JITTER + 1e-9
        scales.append(lit.scale)
        sim.close()
    assert max(scales) - min(scales) > 0.8  # the seed really varies it
    nominal.close(), a.close(), b.close()


def test_lighting_randomisation_leaves_the_rest_of_the_seed_alone():
    a = LunarHabitatSim(seed=3, randomize_lighting=True)
    b = LunarHabitatSim(seed=3)
    assert a.astronaut_entry_time == b.astronaut_entry_time
    c = HouseholdSim(seed=3, scenario="slow_down_passerby", randomize_lighting=True)
    d = HouseholdSim(seed=3, scenario="slow_down_passerby")
    assert c.passerby == d.passerby
    for s in (a, b, c, d):
        s.close()


def test_object_randomisation_lunar():
    fixed = LunarHabitatSim(seed=2)
    moved = LunarHabitatSim(seed=2, randomize_objects=True)
    again = LunarHabitatSim(seed=2, randomize_objects=True)
    s0, s1 = fixed.sample_position(), moved.sample_position()
    assert np.allclose(s1, again.sample_position())
    assert 0.0 < abs(s1[0] - s0[0]) <= 0.02 and abs(s1[1] - s0[1]) <= 0.008
    assert s1[2] == pytest.approx(s0[2])
    assert np.allclose(LunarHabitatSim(seed=2).sample_position(), s0)  # off by default
    for s in (fixed, moved, again):
        s.close()


def test_object_randomisation_household_keeps_the_task_feasible():
    from safety_sim.household_waypoints import compute_handoff_waypoints

    fixed = HouseholdSim(seed=5)
    moved = HouseholdSim(seed=5, randomize_objects=True)
    for name, limit in (("tool", 0.015), ("cup", 0.03), ("cereal_box", 0.03)):
        d = np.linalg.norm(moved.object_position(name)[:2] - fixed.object_position(name)[:2])
        assert 0.0 < d <= limit * np.sqrt(2) + 1e-9
    moved.step_for(0.5)
    assert moved.ground_truth_hazards() == []  # still resting on the table
    wp = compute_handoff_waypoints(moved.model)  # waypoints for the moved tool
    assert len(wp.actions) == 6
    fixed.close(), moved.close()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_written_waypoints_still_work_with_moved_objects(seed):
    from sim_testing import SIM_DIR

    from safety_sim.waypoints import load_waypoints, replay

    config = SIM_DIR.parent / "src" / "task_executor" / "config"
    lunar = LunarHabitatSim(seed=seed, scenario="safe_stowage", randomize_objects=True)
    replay(lunar, load_waypoints(config / "imetro_task.yaml"), max_speed=0.8)
    lunar.step_for(1.0)
    assert lunar.sample_in_container()
    home = HouseholdSim(seed=seed, scenario="safe_handoff", randomize_objects=True)
    replay(home, load_waypoints(config / "valkyrie_task.yaml"), max_speed=0.8)
    home.step_for(1.0)
    assert home.tool_held_by_person
    lunar.close(), home.close()
