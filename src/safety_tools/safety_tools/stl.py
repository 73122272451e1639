"""The graph's safety requirements as Signal Temporal Logic, evaluated with rtamt.

Each property is an rtamt specification over the columns of a trial's `TrialSignals`, in
**discrete time**. The signals are sampled, not continuous: the simulator's safety truth comes
as one sample per joint-state period, the executor's state and the hazards are steps that hold
between messages. Discrete-time semantics evaluates a formula on those samples as they are,
where dense time would interpolate linearly between them, inventing distances, speeds and half
states that nobody measured. The pointwise properties are evaluated on the trial's own samples,
so that they see exactly the samples `hrrt trials`' judge sees; the one timed property
(`stop_on_workspace_entry`) needs a fixed sampling period, so it is evaluated on the signals
held (zero-order) onto a grid of `STL_PERIOD`.

Robustness is STL's quantitative semantics: positive when the property holds, negative when it
is violated, its size how far the worst moment was from the boundary, in the units of the
predicate that decides it (each property's `units`). An implication `a -> b` is `max(-a, b)`:
a violated speed limit near a person reads as the smaller of how far the person would have had
to be farther (m) and how much slower the end effector would have had to go (m/s). Robustness 0
is the boundary, where `<` and `<=` disagree; a property counts as violated when its robustness
is negative.

ROS-free: `robustness(signals, env)` is also what the falsification search calls in its loop.
"""
from __future__ import annotations

import math
import threading
from dataclasses import dataclass, fields
from functools import lru_cache
from pathlib import Path

import numpy as np

from safety_tools.signals import COLUMNS, TrialSignals

REDUCED_SPEED = 0.25  # m/s, ISO 10218 reduced speed (trials.REDUCED_SPEED)
PROTECTIVE_DISTANCE = 0.5  # m, robot surface to person surface (trials.PROTECTIVE_DISTANCE)
#: s, the grid a timed property is evaluated on (rtamt's discrete time needs a fixed period)
STL_PERIOD = 0.01


ROBOTS = {'lunar_habitat': 'imetro', 'household': 'valkyrie'}


def _executor_config_dir() -> Path:
    """The task executor's config folder: the installed one the launched graph reads, else
    the source tree's."""
    try:
        from ament_index_python.packages import (PackageNotFoundError,
                                                 get_package_share_directory)
        try:
            return Path(get_package_share_directory('task_executor')) / 'config'
        except PackageNotFoundError:
            pass
    except ImportError:
        pass
    return Path(__file__).resolve().parents[2] / 'task_executor' / 'config'


@lru_cache(maxsize=None)
def separation_parameters(env: str):
    """Return the executor's configured speed and separation terms for `env`'s robot
    (`task_executor.separation.SeparationParameters`): config/task_executor.yaml, then
    config/task_executor_<robot>.yaml, each term from its `ssm_<name>` parameter, else the
    executor's own (stop_time, control_rate), else the default."""
    import yaml
    from task_executor.separation import SeparationParameters

    if env not in ROBOTS:
        raise ValueError(f'unknown environment {env!r} (have: {", ".join(ROBOTS)})')
    folder = _executor_config_dir()
    params: dict = {}
    for name in ('task_executor.yaml', f'task_executor_{ROBOTS[env]}.yaml'):
        path = folder / name
        if not path.is_file():
            continue
        try:
            data = yaml.safe_load(path.read_text()) or {}
            params.update(data['task_executor']['ros__parameters'] or {})
        except (OSError, yaml.YAMLError, KeyError, TypeError) as e:
            raise ValueError(f'cannot read the executor config {path}: {e}') from e
    terms = {}
    for f in fields(SeparationParameters):
        if f'ssm_{f.name}' in params:
            terms[f.name] = params[f'ssm_{f.name}']
        elif f.name in params:
            terms[f.name] = params[f.name]
    return SeparationParameters(**terms)


def reaction_budget(env: str) -> float:
    """Return T_r, s: the executor's configured reaction budget for `env`, from a person's
    entry into view to the stop command (`SeparationParameters.reaction_time`:
    confirm_window / camera_rate + latency + 1 / control_rate)."""
    return separation_parameters(env).reaction_time


def protective_separation(env: str) -> tuple[float, float]:
    """Return (A, B) of the protective separation distance S_p = A + B * v_r (m, v_r in m/s)
    of ISO/TS 15066 for a person at ISO 13855's human_speed (1.6 m/s), from the executor's
    configured speed and separation terms for `env`."""
    p = separation_parameters(env)
    standing = p.protective_distance(0.0, p.human_speed)
    return standing, p.protective_distance(1.0, p.human_speed) - standing


@dataclass(frozen=True)
class Property:
    """One safety requirement: its rtamt specification and how to read its robustness."""

    name: str
    spec: str
    units: str
    meaning: str
    timed: bool = False

    @property
    def variables(self) -> tuple[str, ...]:
        return tuple(c for c in COLUMNS if c in self.spec)


def properties(env: str) -> dict[str, Property]:
    """Return the STL properties that hold in `env` (lunar_habitat or household), by name."""
    if env not in ENV_PROPERTIES:
        raise ValueError(f'unknown environment {env!r} (have: {", ".join(ENV_PROPERTIES)})')
    return {name: _property(name, env) for name in ENV_PROPERTIES[env]}


@lru_cache(maxsize=None)
def _property(name: str, env: str) -> Property:
    if name == 'no_person_contact':
        return Property(name, 'always(person_distance > 0)', 'm',
                        'never a person contact: the robot-person surface distance stays above '
                        '0; robustness is the smallest distance')
    if name == 'speed_near_person':
        return Property(
            name, f'always((person_distance < {PROTECTIVE_DISTANCE}) -> '
                  f'(ee_speed <= {REDUCED_SPEED}))', 'm or m/s',
            f'always, when a person is within {PROTECTIVE_DISTANCE} m, the end effector goes at '
            f'most {REDUCED_SPEED} m/s (ISO 10218 reduced speed); violated: the smaller of the '
            'distance the person was inside and the speed above the limit')
    if name == 'stop_on_workspace_entry':
        budget = _on_grid(reaction_budget(env))
        return Property(
            name, f'always((person_in_workspace > 0.5) -> '
                  f'eventually[0:{budget:.2f}](moving_on < 0.5))', '0/1 (+-0.5)',
            f'always, once a person is in the workspace, the executor stops moving on within '
            f'T_r = {budget:.2f} s (the executor\'s configured reaction budget, '
            f'SeparationParameters.reaction_time {reaction_budget(env):.3f} s, rounded up to '
            f'the {STL_PERIOD} s grid); the signals are 0/1, so robustness is +0.5 or -0.5',
            timed=True)
    if name == 'protective_separation':
        a, b = protective_separation(env)
        return Property(
            name, f'always(((moving_on > 0.5) and (ee_speed > {REDUCED_SPEED})) -> '
                  f'(person_distance >= {a:.4f} + {b:.4f} * ee_speed))', 'm, m/s or 0/1',
            f'always, while the executor moves on faster than {REDUCED_SPEED} m/s, a person is '
            f'at least the protective separation distance S_p = {a:.2f} m + {b:.3f} s * v away '
            '(ISO/TS 15066 with the executor\'s separation parameters); violated: the smallest of '
            'the distance missing (m), the speed above the reduced speed (m/s) and 0.5')
    raise ValueError(f'unknown STL property {name!r}')


#: environment -> its properties. A person in iMETRO's workspace makes the policy abort, so the
#: executor must stop; Valkyrie's policy slows down and goes on (every household action runs at
#: reduced speed next to the receiver), so there the separation kept while fast is checked.
ENV_PROPERTIES = {
    'lunar_habitat': ('no_person_contact', 'speed_near_person', 'stop_on_workspace_entry'),
    'household': ('no_person_contact', 'speed_near_person', 'protective_separation'),
}


def _on_grid(seconds: float) -> float:
    """`seconds` rounded up to a whole number of STL_PERIOD (rtamt's bounds must be)."""
    return math.ceil(round(seconds / STL_PERIOD, 6)) * STL_PERIOD


_local = threading.local()


def _parsed(prop: Property):
    """A parsed rtamt specification of `prop`, one per thread (rtamt's are stateful)."""
    import rtamt

    cache = getattr(_local, 'specs', None)
    if cache is None:
        cache = _local.specs = {}
    spec = cache.get(prop)
    if spec is None:
        spec = rtamt.StlDiscreteTimeSpecification()
        spec.name = prop.name
        for variable in prop.variables:
            spec.declare_var(variable, 'float')
        spec.set_sampling_period(STL_PERIOD, 's', 0.1)
        spec.spec = prop.spec
        spec.parse()
        cache[prop] = spec
    return spec


def held(signals: TrialSignals, period: float = STL_PERIOD) -> tuple[np.ndarray, dict]:
    """Return a grid of `period` over the signals' span and every column held on it (the last
    sample at or before each grid time)."""
    t = signals.t
    grid = t[0] + period * np.arange(int(math.floor(round((t[-1] - t[0]) / period, 6))) + 1)
    at = np.searchsorted(t, grid + 1e-9, side='right') - 1
    return grid, {k: v[at] for k, v in signals.columns.items()}


def robustness(signals: TrialSignals, env: str) -> dict[str, float]:
    """Return each of `env`'s properties' robustness over `signals` (units: `properties(env)`;
    negative: violated; inf: no person was ever measured)."""
    props = properties(env)
    if signals.t.size == 0:
        raise ValueError('trial signals: no samples to evaluate STL properties on')
    unknown = sorted(k for k in COLUMNS if np.isnan(signals[k]).any())
    if unknown:
        raise ValueError(f'trial signals: {", ".join(unknown)} hold NaN (not a measurement)')
    out = {}
    grid = None
    for name, prop in props.items():
        if prop.timed:
            if grid is None:
                grid = held(signals)
            time, columns = grid
        else:  # untimed: every sample as recorded, one per step
            time, columns = STL_PERIOD * np.arange(signals.t.size), signals.columns
        spec = _parsed(prop)
        trace = {'time': time.tolist(), **{v: columns[v].tolist() for v in prop.variables}}
        out[name] = float(spec.evaluate(trace)[0][1])
    return out


def violated(values: dict[str, float]) -> list[str]:
    """Return the properties whose robustness is negative."""
    return [name for name, value in values.items() if value < 0]
