"""A task: a sequence of symbolic actions, each with its joint-space goal and gripper opening."""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import yaml


@dataclass(frozen=True)
class TaskAction:
    """One symbolic action, e.g. `grasp_sample`, and the joint goal that carries it out."""

    name: str
    positions: tuple[float, ...]
    gripper: float
    # True for actions done close to a person (a hand-over): the end effector is held to the
    # reduced speed for the whole action, hazard or not (ISO/TS 15066 collaborative operation)
    collaborative: bool = False
    # an abort from this action first goes to that action's pose, then to the safe pose: the
    # straight line to the safe pose from here would sweep the arm through the scene
    retreat_via: str = ''


@dataclass(frozen=True)
class Task:
    """The joint names, the safe pose, and the actions of a task, in order."""

    joint_names: tuple[str, ...]
    safe_pose: tuple[float, ...]
    actions: tuple[TaskAction, ...]

    def positions_of(self, name: str) -> tuple[float, ...]:
        """Return the joint goal of the action called `name`."""
        return next(a.positions for a in self.actions if a.name == name)


def load_task(path: str | Path) -> Task:
    """Read a task file (e.g. config/imetro_task.yaml); errors name the field."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding='utf-8'))
    except OSError as e:
        raise ValueError(f'{path}: cannot read task: {e}') from e
    except yaml.YAMLError as e:
        raise ValueError(f'{path}: malformed YAML: {e}') from e
    try:
        names = tuple(str(n) for n in data['joint_names'])
        safe_pose = _positions(data['safe_pose'], len(names), f'{path}: safe_pose')
        actions = tuple(
            TaskAction(str(a['name']), _positions(a['positions'], len(names),
                                                  f'{path}: actions[{i}].positions'),
                       float(a.get('gripper', 0.0)),
                       _flag(a.get('collaborative', False), f'{path}: actions[{i}].collaborative'),
                       str(a.get('retreat_via', '')))
            for i, a in enumerate(data['actions']))
    except (KeyError, TypeError) as e:
        raise ValueError(f'{path}: missing or malformed field {e}') from e
    if not actions:
        raise ValueError(f'{path}: the task has no actions')
    action_names = [a.name for a in actions]
    for i, a in enumerate(actions):
        if a.retreat_via and a.retreat_via not in action_names:
            raise ValueError(f'{path}: actions[{i}].retreat_via names no action of the task: '
                             f'{a.retreat_via!r} (actions: {", ".join(action_names)})')
    return Task(names, safe_pose, actions)


def _flag(value, where: str) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f'{where}: expected true or false, got {value!r}')
    return value


def _positions(values, count: int, where: str) -> tuple[float, ...]:
    if len(values) != count:
        raise ValueError(f'{where}: expected {count} joint positions, got {len(values)}')
    out = tuple(float(v) for v in values)
    if not all(math.isfinite(v) for v in out):
        raise ValueError(f'{where}: positions must be finite, got {out}')
    return out
