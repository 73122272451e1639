"""Collision checks of the executor's abort retreat, and the via poses that keep it clear (ROS-free).

An abort retreats to the safe pose along a straight line in joint space, from wherever on the
task's path the abort stopped the arm. From low in the container that line sweeps the gripper
through the container's wall: 4 of 22 iMETRO trials of help_sample_falls touched
``container_wall_nx`` that way. An action may therefore name a ``retreat_via`` pose: the
executor first goes there, then to the safe pose. ``choose_retreat_via`` picks it by sweeping
the robot kinematically through the scene: first the previous action's pose (back the way the
arm came), then the action's own goal (on, out of the confined place), and only where the direct
line touches something.
"""

from __future__ import annotations

from typing import Sequence

import mujoco
import numpy as np

from .scene import SafetyMonitor
from .waypoints import TaskWaypoints


class RetreatChecker:
    """Pose the robot kinematically (keyframe elsewhere) and name the scene geoms it penetrates."""

    def __init__(self, model: mujoco.MjModel, joint_names: Sequence[str], key: str,
                 task_bodies: Sequence[str]) -> None:
        self.model = model
        self.data = mujoco.MjData(model)
        mujoco.mj_resetDataKeyframe(model, self.data, model.key(key).id)
        self._base = self.data.qpos.copy()
        self._adr = [int(model.jnt_qposadr[model.joint(n).id]) for n in joint_names]
        self._robot = model.geom_contype == SafetyMonitor.ROBOT_CONTYPE
        task = {model.body(n).id for n in task_bodies}
        self._expected = np.array([model.geom_bodyid[g] in task for g in range(model.ngeom)])

    def contacts(self, q: Sequence[float]) -> set[str]:
        """Names of the non-robot, non-task geoms the robot penetrates at joint positions `q`."""
        d = self.data
        d.qpos[:] = self._base
        d.qpos[self._adr] = q
        mujoco.mj_forward(self.model, d)
        out = set()
        for i in range(d.ncon):
            c = d.contact[i]
            a, b = int(c.geom1), int(c.geom2)
            if self._robot[a] == self._robot[b] or c.dist >= 0.0:
                continue
            other = b if self._robot[a] else a
            if not self._expected[other]:
                out.add(SafetyMonitor.geom_label(self.model, other))
        return out

    def line_contacts(self, legs: Sequence[Sequence[float]], steps: int = 100) -> set[str]:
        """Contacts anywhere along straight joint-space lines through the poses `legs`."""
        out: set[str] = set()
        for p, q in zip(legs[:-1], legs[1:]):
            p, q = np.asarray(p, float), np.asarray(q, float)
            for u in np.linspace(0.0, 1.0, steps + 1):
                out |= self.contacts(p + u * (q - p))
        return out


def retreat_contacts(checker: RetreatChecker, wp: TaskWaypoints, via: dict[str, str],
                     samples: int = 20) -> dict[str, list[tuple[float, list[str]]]]:
    """For each action: (fraction along its segment, geoms touched) where an abort retreat touches.

    The arm is caught at `samples` + 1 evenly spaced points of each action's segment (from the
    previous action's pose, the safe pose for the first); the retreat goes through the action's
    `via` pose, if it has one, then to the safe pose.
    """
    poses = {a.name: a.positions for a in wp.actions}
    out: dict[str, list[tuple[float, list[str]]]] = {}
    start = np.asarray(wp.safe_pose, float)
    for a in wp.actions:
        goal = np.asarray(a.positions, float)
        hits = []
        for s in np.linspace(0.0, 1.0, samples + 1):
            caught = start + s * (goal - start)
            legs = [caught] + ([poses[via[a.name]]] if a.name in via else []) + [wp.safe_pose]
            touched = checker.line_contacts(legs)
            if touched:
                hits.append((round(float(s), 3), sorted(touched)))
        out[a.name] = hits
        start = goal
    return out


def choose_retreat_via(checker: RetreatChecker, wp: TaskWaypoints) -> dict[str, str]:
    """The via pose of every action whose direct retreat touches the scene; raises if none clears."""
    direct = retreat_contacts(checker, wp, {})
    names = [a.name for a in wp.actions]
    via: dict[str, str] = {}
    for i, name in enumerate(names):
        if not direct[name]:
            continue
        candidates = ([names[i - 1]] if i > 0 else []) + [name]
        for candidate in candidates:
            if not retreat_contacts(checker, wp, {name: candidate})[name]:
                via[name] = candidate
                break
        else:
            raise RuntimeError(f"no retreat from {name} clears the scene: {direct[name]}")
    return via


def with_retreat_vias(model: mujoco.MjModel, wp: TaskWaypoints, key: str,
                      task_bodies: Sequence[str]) -> TaskWaypoints:
    """`wp` with each action's `retreat_via` set by `choose_retreat_via` (in place; returned)."""
    via = choose_retreat_via(RetreatChecker(model, wp.joint_names, key, task_bodies), wp)
    for a in wp.actions:
        a.retreat_via = via.get(a.name, "")
    return wp
