"""The scenario parameters: unset keeps the seeded draw exactly, a set value replaces one draw."""
import math

import numpy as np
import pytest

from safety_sim.household import LANE_START_Y, WORKSPACE_Y as HOME_WORKSPACE_Y, HouseholdSim, PasserbyPath
from safety_sim.lighting import Lighting, elevation, is_directional
from safety_sim.parameters import SCENARIO_PARAMETERS, UNSET, defaults, scene_kwargs, validate
from safety_sim.simulation import WORKSPACE_X, AstronautPath, LunarHabitatSim

# the seed-3 draws of the code before the scenario parameters existed
SEED3_ASTRONAUT = dict(entry_time=6.171298334287249, start_time=3.039413672272011,
                       stop_x=1.490382339561919, lane_y=1.4082162036064367,
                       speed=0.957889681055376, sway_amplitude=0.0028238592672119754)
SEED3_PASSERBY = dict(entry_time=6.171298334287249, start_time=4.1877713816775985,
                      lane_x=0.9680764679123838, speed=0.957889681055376)
SEED3_LIGHTING = (0.6480350783008784, (1.1050317196554054, 0.8489659094645731, 1.1437887284882648))


def test_unset_parameters_keep_the_seeded_draw():
    assert scene_kwargs(defaults()) == {}
    assert scene_kwargs(dict(defaults(), environment='household')) == {}
    path = AstronautPath.from_seed(3, 'abort_on_astronaut', 7.0)
    assert {k: getattr(path, k) for k in SEED3_ASTRONAUT} == SEED3_ASTRONAUT
    walk = PasserbyPath.from_rng(np.random.default_rng(3), True, 7.0)
    assert {k: getattr(walk, k) for k in SEED3_PASSERBY} == SEED3_PASSERBY
    lit = Lighting.from_seed(3, 2, 1.0, True)
    assert (lit.scale, lit.tint) == SEED3_LIGHTING


def test_a_set_value_replaces_its_draw_only():
    drawn = AstronautPath.from_seed(3, 'abort_on_astronaut', 7.0)
    fast = AstronautPath.from_seed(3, 'abort_on_astronaut', 7.0, speed=1.5)
    assert fast.speed == 1.5 and fast.entry_time == drawn.entry_time
    assert (fast.lane_y, fast.stop_x, fast.sway_phase) == (drawn.lane_y, drawn.stop_x, drawn.sway_phase)
    lit = Lighting.from_seed(3, 2, 1.0, True, tint=(None, 1.0, None))
    assert lit.tint == (SEED3_LIGHTING[1][0], 1.0, SEED3_LIGHTING[1][2]) and lit.scale == SEED3_LIGHTING[0]


def test_an_explicit_diagonal_path_enters_at_the_exact_time():
    path = AstronautPath.from_seed(5, 'abort_on_astronaut', 7.0, exact_entry_time=4.0,
                                   speed=0.5, start_y=1.0, lane_y=1.7, stop_x=0.9)
    x, y, _, _ = path.state(4.0)
    assert x == pytest.approx(WORKSPACE_X[1], abs=0.01)  # the sway across a diagonal path
    assert path.state(3.9)[0] > WORKSPACE_X[1] > path.state(4.1)[0]
    x, y, yaw, _ = path.state(path.stop_time + 5.0)
    assert (x, y) == pytest.approx((0.9, 1.7), abs=0.04)  # the sway
    assert yaw % (2 * math.pi) == pytest.approx(1.5 * math.pi)  # facing the robot (-y)
    assert AstronautPath.from_seed(5, 'safe_stowage', 7.0, exact_entry_time=4.0).entry_time == math.inf


def test_the_passer_by_can_walk_the_other_way():
    walk = PasserbyPath.from_rng(np.random.default_rng(2), True, 7.0, exact_entry_time=3.0,
                                 speed=0.8, lane_x=1.3, direction='left_to_right')
    assert walk.pose(walk.start_time).y == pytest.approx(-LANE_START_Y)
    assert walk.pose(3.0).y == pytest.approx(HOME_WORKSPACE_Y[0])
    assert walk.exit_time - 3.0 == pytest.approx((HOME_WORKSPACE_Y[1] - HOME_WORKSPACE_Y[0]) / 0.8)
    assert walk.pose(4.0).x == pytest.approx(1.3, abs=0.03)


def test_the_scenes_take_the_parameters():
    p = dict(defaults(), seed=7, lighting_azimuth=90.0, lighting_elevation=60.0,
             lighting_intensity=0.5, sample_x=0.56, exact_entry_time=3.0)
    assert validate(p) == []
    with LunarHabitatSim(seed=7, **scene_kwargs(p)) as sim:
        key = next(i for i in range(sim.model.nlight) if is_directional(sim.model, i))
        d = sim.model.light_dir[key]
        assert math.degrees(math.atan2(d[1], d[0])) == pytest.approx(90.0)
        assert math.degrees(elevation(d)) == pytest.approx(60.0)
        assert sim.lighting_scale == 0.5 and sim.astronaut_entry_time == 3.0
        assert sim.sample_position()[0] == pytest.approx(0.56, abs=1e-3)
    h = dict(defaults(), environment='household', scenario='supervise_collision',
             obstacle_x=0.60, obstacle_y=0.0)
    with HouseholdSim(seed=7, scenario='supervise_collision', **scene_kwargs(h)) as sim:
        assert sim.object_position('cereal_box')[:2] == pytest.approx((0.60, 0.0), abs=1e-3)
    with pytest.raises(ValueError, match='from the tool'):
        HouseholdSim(seed=7, obstacle_x=0.44, obstacle_y=-0.26)


def test_validation_of_the_scenario_parameters():
    assert all(s.default in (UNSET, 'default') for s in SCENARIO_PARAMETERS)
    assert validate({'person_speed': 0.1})
    assert validate({'person_speed': UNSET}) == []
    assert validate({'environment': 'household', 'person_stop_x': 1.0})
    assert validate({'environment': 'lunar_habitat', 'person_direction': 'left_to_right'})
    assert validate({'environment': 'household', 'person_direction': 'left_to_right'}) == []


def test_the_sim_node_takes_the_scenario_parameters():
    import os

    rclpy = pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    from rclpy.parameter import Parameter

    from safety_sim.sim_node import SimNode

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=100 + (os.getpid() + 44) % 100)
    try:
        node = SimNode(context=ctx, parameter_overrides=[
            Parameter("exact_entry_time", value=3.0), Parameter("person_speed", value=1.2),
            Parameter("depth_enabled", value=False)])
        try:
            assert node.sim.astronaut_entry_time == 3.0 and node.sim.astronaut.speed == 1.2
        finally:
            node.destroy_node()
        with pytest.raises(ValueError, match="person_lane_x"):
            SimNode(context=ctx, parameter_overrides=[Parameter("person_lane_x", value=1.0)])
    finally:
        rclpy.try_shutdown(context=ctx)
