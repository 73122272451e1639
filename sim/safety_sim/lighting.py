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

Each part can also be set explicitly (a scenario search does): ``intensity`` replaces the scale,
``tint`` the RGB factors (a None channel keeps its own), and ``key_azimuth`` / ``key_elevation``
(degrees) say where the key light (the first directional light) comes from; every directional
light is then turned by the same amount, so the fill light keeps its place relative to the key.
A part left as None keeps what the seed (or ``lighting_scale``) gives; the draws are made either
way, so setting one part does not change the others.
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
    #: degrees: where the key light comes from (azimuth in the world's x-y plane, elevation
    #: below the horizon); None keeps the scene's (turned by the offsets when randomised)
    key_azimuth: float | None = None
    key_elevation: float | None = None

    @classmethod
    def from_seed(
        cls, seed: int, n_directional: int, lighting_scale: float = 1.0, randomize: bool = False,
        intensity: float | None = None, tint: tuple[float | None, ...] | None = None,
        key_azimuth: float | None = None, key_elevation: float | None = None,
    ) -> "Lighting":
        """The lighting of `seed`; `intensity`, `tint`, `key_azimuth` and `key_elevation`
        (when not None) replace the drawn or nominal part (ranges: ``LIGHTING_SCALE_RANGE``,
        ``TINT_RANGE``, 0..360 degrees, ``ELEVATION_RANGE`` in degrees)."""
        _check_override(intensity, LIGHTING_SCALE_RANGE, "lighting intensity")
        for v in tint or ():  # a None channel: as drawn
            _check_override(v, TINT_RANGE, "lighting tint")
        if tint is not None and len(tint) != 3:
            raise ValueError(f"lighting tint must have 3 channels, got {tint!r}")
        _check_override(key_azimuth, (0.0, 360.0), "key light azimuth (deg)")
        _check_override(key_elevation, tuple(round(math.degrees(e), 6) for e in ELEVATION_RANGE),
                        "key light elevation (deg)")
        if not randomize:
            zeros = (0.0,) * n_directional
            base = cls(float(lighting_scale), (1.0, 1.0, 1.0), zeros, zeros, False)
        else:
            rng = stream(seed, LIGHTING_STREAM)
            scale = float(rng.uniform(*LIGHTING_SCALE_RANGE))
            drawn = tuple(float(v) for v in rng.uniform(*TINT_RANGE, size=3))
            az = tuple(float(v) for v in rng.uniform(-AZIMUTH_JITTER, AZIMUTH_JITTER, size=n_directional))
            el = tuple(float(v) for v in rng.uniform(-ELEVATION_JITTER, ELEVATION_JITTER, size=n_directional))
            base = cls(scale, drawn, az, el, True)  # type: ignore[arg-type]
        if intensity is None and tint is None and key_azimuth is None and key_elevation is None:
            return base
        return cls(base.scale if intensity is None else float(intensity),
                   base.tint if tint is None else tuple(  # type: ignore[arg-type]
                       b if v is None else float(v) for b, v in zip(base.tint, tint)),
                   base.azimuth_offsets, base.elevation_offsets, base.randomized,
                   None if key_azimuth is None else float(key_azimuth),
                   None if key_elevation is None else float(key_elevation))

    def apply(self, model: mujoco.MjModel) -> None:
        """Change ``model``'s lights in place (call once, on a freshly loaded model)."""
        tint = np.asarray(self.tint)
        model.light_diffuse[:] = model.light_diffuse * self.scale * tint
        model.light_ambient[:] = model.light_ambient * tint
        model.vis.headlight.diffuse[:] = np.asarray(model.vis.headlight.diffuse) * self.scale * tint
        model.vis.headlight.ambient[:] = np.asarray(model.vis.headlight.ambient) * tint
        lights = [i for i in range(model.nlight) if is_directional(model, i)]
        d_az = d_el = None  # radians, the same for every light: the key goes where it is told
        if lights and self.key_azimuth is not None:
            d = model.light_dir[lights[0]]
            d_az = math.radians(self.key_azimuth) - math.atan2(float(d[1]), float(d[0]))
        if lights and self.key_elevation is not None:
            d_el = math.radians(self.key_elevation) - elevation(model.light_dir[lights[0]])
        for k, i in enumerate(lights):
            if k < len(self.azimuth_offsets) or d_az is not None or d_el is not None:
                az = d_az if d_az is not None else (
                    self.azimuth_offsets[k] if k < len(self.azimuth_offsets) else 0.0)
                el = d_el if d_el is not None else (
                    self.elevation_offsets[k] if k < len(self.elevation_offsets) else 0.0)
                model.light_dir[i] = turned_direction(model.light_dir[i], az, el)


def _check_override(value: float | None, bounds: tuple[float, float], what: str) -> None:
    if value is not None and not (math.isfinite(value) and bounds[0] <= value <= bounds[1]):
        raise ValueError(f"{what} {value} outside {bounds[0]:g} .. {bounds[1]:g}")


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
