"""What every simulated scene of the package shares: joint access, the safe pose, the renderer.

A scene class sets `joint_names` and, in its constructor, `model`, `data`, the joint index
arrays `_qadr` / `_dadr`, the actuator map `_act`, the keyframe index `_key`, the camera size
and `_renderer = None`.
"""

from __future__ import annotations

import mujoco
import numpy as np


class MujocoScene:
    """Mixin of the parts of LunarHabitatSim and HouseholdSim that are the same."""

    joint_names: tuple[str, ...] = ()

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    def joint_targets(self) -> dict[str, float]:
        return {n: float(self.data.ctrl[self._act[n]]) for n in self.joint_names}

    def joint_velocities(self) -> tuple[list[str], np.ndarray]:
        return list(self.joint_names), self.data.qvel[self._dadr].copy()

    def joint_position_dict(self) -> dict[str, float]:
        return dict(zip(self.joint_names, (float(v) for v in self.data.qpos[self._qadr])))

    def safe_pose(self) -> dict[str, float]:
        """Joint positions of the ``safe_pose`` keyframe (the initial pose)."""
        key_q = self.model.key_qpos[self._key]
        return {n: float(key_q[self._qadr[i]]) for i, n in enumerate(self.joint_names)}

    def _get_renderer(self) -> mujoco.Renderer:
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.model, self.camera_height, self.camera_width)
        return self._renderer
