"""The scenario search space: validation, the simulator parameters, the launch arguments."""
import ast
import math
from pathlib import Path

import pytest

from safety_sim import parameters as sim_parameters
from safety_tools.scenario import SEARCH_SPACE, launch_arguments, scenario_args

LAUNCH = Path(__file__).resolve().parents[2] / 'safety_bringup/launch/safety_graph.launch.py'


def _midpoint(env):
    return {name: (d.choices[-1] if d.choices else (d.low + d.high) / 2)
            for name, d in SEARCH_SPACE[env].items()}


@pytest.mark.parametrize('env', list(SEARCH_SPACE))
def test_every_dimension_is_a_valid_simulator_parameter(env):
    known = {s.name for s in sim_parameters.PARAMETERS}
    for name, d in SEARCH_SPACE[env].items():
        assert name in known and d.meaning
        assert d.choices or (d.low < d.high and d.unit)
    args = scenario_args(env, _midpoint(env))
    assert sim_parameters.validate(args) == []
    assert args['environment'] == env
    assert all(args[name] == value for name, value in _midpoint(env).items())


def test_unknown_names_and_values_outside_the_range_are_refused():
    with pytest.raises(ValueError, match='known:.*person_speed'):
        scenario_args('lunar_habitat', {'person_sped': 1.0})
    with pytest.raises(ValueError, match='person_lane_x'):  # a household parameter
        scenario_args('lunar_habitat', {'person_lane_x': 1.0})
    with pytest.raises(ValueError, match='outside 0.2 .. 1.6'):
        scenario_args('household', {'person_speed': 1.7})
    with pytest.raises(ValueError, match='must be a number'):
        scenario_args('household', {'person_speed': 'fast'})
    with pytest.raises(ValueError, match='outside'):
        scenario_args('lunar_habitat', {'lighting_intensity': math.nan})
    with pytest.raises(ValueError, match='not one of'):
        scenario_args('household', {'person_direction': 'upwards'})
    with pytest.raises(ValueError, match='unknown environment'):
        scenario_args('mars', {})


def test_left_out_names_stay_unset_and_are_not_launch_arguments():
    args = scenario_args('lunar_habitat', {'person_speed': 1, 'appearance': 'white_eva'})
    assert args['person_speed'] == 1.0 and isinstance(args['person_speed'], float)
    assert args['exact_entry_time'] == sim_parameters.UNSET
    assert sim_parameters.scene_kwargs(args) == {'person_speed': 1.0}
    assert launch_arguments(args) == ['appearance:=white_eva', 'person_speed:=1.0']
    assert launch_arguments(scenario_args('household', {})) == ['appearance:=default']
    with pytest.raises(ValueError, match='not a scenario parameter'):
        launch_arguments({'seedling': 3})


def test_every_simulator_scenario_parameter_is_a_launch_argument():
    tree = ast.parse(LAUNCH.read_text())
    table = next(node.value for node in ast.walk(tree) if isinstance(node, ast.Assign)
                 and getattr(node.targets[0], 'id', '') == 'SCENARIO_ARGUMENTS')
    declared = {k.value: v.elts[0].value for k, v in zip(table.keys, table.values)}
    expected = {s.name: s.default for s in sim_parameters.SCENARIO_PARAMETERS}
    assert set(declared) == set(expected)
    for name, unset in declared.items():  # the launch file's unset values are the sim's
        assert type(expected[name])(unset) == expected[name]
