"""Seeded lighting of a MuJoCo scene (ROS-free), shared by the lunar-habitat and household cores.

Without randomisation the lights' diffuse intensity (and the headlight's) is multiplied by the
given ``lighting_scale`` and nothing else changes: the nominal demo. With ``randomize=True`` the
seed draws

* the intensity scale, uniform in ``LIGHTING_SCALE_RANGE`` (0.2x .. 2.0x; replaces
  ``lighting_scale``),
* a colour tint: each RGB channel of every light's diffuse and ambient colour (and the
  headlight's) multiplied by one factor uniform in ``TINT_RANGE`` (0.8 .. 1.2),
* the direction of every directional light: its azimuth turned by up to ``AZIMUTH_JITTER``
  and its elevation (angle below the horizon) moved by up to ``ELEVATION_JITTER``, kept within
  ``ELEVATION_RANGE`` so the light still comes from above.

The draws use their own random stream (``numpy.random.default_rng([seed, LIGHTING_STREAM])``), so
switching the randomisation on does not change anything else the seed decides (the people's
paths, object poses).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

LIGHTING_SCALE_RANGE = (0.2, 2.0)
TINT_RANGE = (0.8, 1.2)
AZIMUTH_JITTER = math.radians(60.0)
ELEVATION_JITTER = math.radians(15.0)
ELEVATION_RANGE = (math.radians(35.0), math.radians(88.0))
#: second entropy word of the lighting random stream; OBJECT_STREAM is the object poses'
LIGHTING_STREAM = 0x11
OBJECT_STREAM = 0x22


def stream(seed: int, which: int) -> np.random.Generator:
    """An independent random stream of ``seed`` (``which`` names its purpose)."""
    return np.random.default_rng([int(seed), int(which)])


@dataclass(frozen=True)
class Lighting:
    """The lighting of one run: intensity scale, RGB tint, per-light direction changes."""

    scale: float
    tint: tuple[float, float, float]
    azimuth_offsets: tuple[float, ...]  # radians, one per directional light (model order)
    elevation_offsets: tuple[float, ...]
    randomized: bool

    @classmethod
    def from_seed(
        cls, seed: int, n_directional: int, lighting_scale: float = 1.0, randomize: bool = False
    ) -> "Lighting":
        if not randomize:
            zeros = (0.0,) * n_directional
            return cls(float(lighting_scale), (1.0, 1.0, 1.0), zeros, zeros, False)
        rng = stream(seed, LIGHTING_STREAM)
        scale = float(rng.uniform(*LIGHTING_SCALE_RANGE))
        tint = tuple(float(v) for v in rng.uniform(*TINT_RANGE, size=3))
        az = tuple(float(v) for v in rng.uniform(-AZIMUTH_JITTER, AZIMUTH_JITTER, size=n_directional))
        el = tuple(float(v) for v in rng.uniform(-ELEVATION_JITTER, ELEVATION_JITTER, size=n_directional))
        return cls(scale, tint, az, el, True)  # type: ignore[arg-type]

    def apply(self, model: mujoco.MjModel) -> None:
        """Change ``model``'s lights in place (call once, on a freshly loaded model)."""
        tint = np.asarray(self.tint)
        model.light_diffuse[:] = model.light_diffuse * self.scale * tint
        model.light_ambient[:] = model.light_ambient * tint
        model.vis.headlight.diffuse[:] = np.asarray(model.vis.headlight.diffuse) * self.scale * tint
        model.vis.headlight.ambient[:] = np.asarray(model.vis.headlight.ambient) * tint
        k = 0
        for i in range(model.nlight):
            if not is_directional(model, i):
                continue
            if k < len(self.azimuth_offsets):
                model.light_dir[i] = turned_direction(model.light_dir[i], self.azimuth_offsets[k],
                                                      self.elevation_offsets[k])
            k += 1


def is_directional(model: mujoco.MjModel, light: int) -> bool:
    return int(model.light_type[light]) == int(mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)


def directional_lights(model: mujoco.MjModel) -> int:
    return sum(is_directional(model, i) for i in range(model.nlight))


def elevation(direction) -> float:
    """Angle (radians) of a light direction below the horizon."""
    d = np.asarray(direction, dtype=float)
    return float(math.atan2(-d[2], math.hypot(d[0], d[1])))


def turned_direction(direction, d_azimuth: float, d_elevation: float) -> np.ndarray:
    """Unit ``direction`` turned by ``d_azimuth`` about z and lowered by ``d_elevation``."""
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    az = math.atan2(d[1], d[0]) + d_azimuth
    el = min(max(elevation(d) + d_elevation, ELEVATION_RANGE[0]), ELEVATION_RANGE[1])
    return np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), -math.sin(el)])
