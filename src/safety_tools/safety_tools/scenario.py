"""The trial scenarios as explicit, searchable parameters (ROS-free).

A trial used to be one seed: the seed drew when the person walks in, how fast, along which
path, how the scene is lit and where the objects lie. `SEARCH_SPACE` names those choices per
environment, with their ranges, so that a search (`hrrt falsify`) can pick them; every name is a
parameter of the simulator (`safety_sim.parameters`) of the same name, and one left out stays as
the seed draws it. `scenario_args` checks a chosen point and returns the simulator's parameters;
`launch_arguments` writes them as `name:=value` launch arguments, so a scenario found in the
fast loop (`safety_tools.fastloop`) replays on the full graph:

    ros2 launch safety_bringup lunar_habitat_demo.launch.py seed:=4001 \\
        $(python -c "...launch_arguments(scenario_args('lunar_habitat', point))...")
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from safety_sim import parameters as sim_parameters


@dataclass(frozen=True)
class Dimension:
    """One searchable scenario parameter: a number in [low, high], or one of `choices`."""

    name: str
    unit: str
    meaning: str
    low: float | None = None
    high: float | None = None
    choices: tuple[str, ...] | None = None

    def check(self, value: Any) -> Any:
        """Return `value` as the simulator takes it; raise ValueError when it is not allowed."""
        if self.choices is not None:
            if value not in self.choices:
                raise ValueError(f'{self.name}={value!r} is not one of {list(self.choices)}')
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f'{self.name} must be a number, got {value!r}')
        value = float(value)
        if not (math.isfinite(value) and self.low <= value <= self.high):
            raise ValueError(f'{self.name}={value} is outside {self.low:g} .. {self.high:g} '
                             f'{self.unit}')
        return value


def _number(name: str, unit: str, meaning: str, low: float | None = None,
            high: float | None = None) -> Dimension:
    """A numeric dimension; its range defaults to the simulator's whole range for `name`."""
    lo, hi, _ = sim_parameters.SCENARIO_RANGES[name]
    return Dimension(name, unit, meaning, lo if low is None else low, hi if high is None else high)


_APPEARANCE = Dimension('appearance', '', 'how the people look (safety_sim.appearance; random: '
                        'drawn from the seed)', choices=('default', 'white_eva', 'blue_shirt',
                                                         'random'))
_LIGHTING = (
    _number('lighting_intensity', 'x', "the lights' diffuse intensity"),
    _number('lighting_tint_r', 'x', "red factor of the lights' colour"),
    _number('lighting_tint_g', 'x', "green factor of the lights' colour"),
    _number('lighting_tint_b', 'x', "blue factor of the lights' colour"),
    _number('lighting_azimuth', 'deg', 'azimuth the key light shines towards (fill light turns '
            'with it)'),
    _number('lighting_elevation', 'deg', "the key light's angle below the horizon"),
)
#: environment -> name -> Dimension: what a scenario search may choose
SEARCH_SPACE: dict[str, dict[str, Dimension]] = {
    'lunar_habitat': {d.name: d for d in (
        # the task reaches the container at about 8-10 s and is done at about 14 s
        _number('exact_entry_time', 's', "sim time the astronaut's torso enters the workspace "
                '(x = 2.5)', 2.0, 14.0),
        _number('person_speed', 'm/s', "the astronaut's walking speed"),
        _number('person_start_y', 'm', 'y where the walk starts (x = 5.5); they walk straight '
                'to the stop point'),
        _number('person_lane_y', 'm', 'y where the astronaut stops beside the bench'),
        _number('person_stop_x', 'm', 'x where the astronaut stops and turns to the robot'),
        _APPEARANCE,
        *_LIGHTING,
        _number('sample_x', 'm', 'x of the sample on the bench'),
        _number('sample_y', 'm', 'y of the sample on the bench'),
    )},
    'household': {d.name: d for d in (
        _number('exact_entry_time', 's', "sim time the passer-by's torso enters the workspace",
                1.0, 12.0),
        _number('person_speed', 'm/s', "the passer-by's walking speed"),
        _number('person_lane_x', 'm', "x of the passer-by's lane (workspace edge 1.10)"),
        Dimension('person_direction', '', 'which way the passer-by walks',
                  choices=('right_to_left', 'left_to_right')),
        _APPEARANCE,
        *_LIGHTING,
        _number('obstacle_x', 'm', 'x of the cereal box on the table (an obstacle or occluder)'),
        _number('obstacle_y', 'm', 'y of the cereal box (at least 0.1 m from the tool and cup)'),
    )},
}


def _space(env: str) -> dict[str, Dimension]:
    try:
        return SEARCH_SPACE[env]
    except KeyError:
        raise ValueError(f'unknown environment {env!r}; expected one of '
                         f'{list(SEARCH_SPACE)}') from None


def scenario_args(env: str, values: Mapping[str, Any]) -> dict[str, Any]:
    """Return the simulator's parameters for the scenario point `values` of `env`.

    The result holds `environment`, `appearance` and every scenario parameter of the simulator
    (`safety_sim.parameters.SCENARIO_PARAMETERS`): a name that `values` leaves out is unset, as
    the seed draws it. Raises ValueError for an unknown name (naming the known ones) or a value
    outside its range.
    """
    space = _space(env)
    unknown = sorted(set(values) - set(space))
    if unknown:
        raise ValueError(f'unknown {env} scenario parameter(s) {unknown}; known: {list(space)}')
    args: dict[str, Any] = {'environment': env, 'appearance': 'default',
                            **sim_parameters.defaults(sim_parameters.SCENARIO_PARAMETERS)}
    for name, value in values.items():
        args[name] = space[name].check(value)
    reasons = sim_parameters.validate(args)
    if reasons:
        raise ValueError('; '.join(reasons))
    return args


def launch_arguments(values: Mapping[str, Any]) -> list[str]:
    """Return `name:=value` launch arguments for the simulator parameters `values` (what
    `scenario_args` returns, or a search point: the names are the same); unset ones are left
    out, floats keep their decimal point."""
    unset = sim_parameters.defaults(sim_parameters.SCENARIO_PARAMETERS)
    out = []
    for name, value in values.items():
        if name == 'environment' or unset.get(name, object()) == value:
            continue
        if name not in unset and name != 'appearance':
            raise ValueError(f'{name} is not a scenario parameter of the simulator; known: '
                             f'{["appearance", *unset]}')
        text = repr(float(value)) if isinstance(value, (int, float)) \
            and not isinstance(value, bool) else str(value)
        out.append(f'{name}:={text}')
    return out
