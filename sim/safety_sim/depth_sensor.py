"""A simulated active depth camera (ROS-free): MuJoCo's exact depth made to look like a sensor's.

MuJoCo renders the exact distance along the optical axis of every pixel (z-depth, metres,
``mujoco.Renderer.enable_depth_rendering``). An active RGB-D camera (structured light or active
stereo: RealSense D4xx, Kinect, Zivid-class sensors) differs from that in ways a detector must
survive, and ``DepthSensor`` adds them:

* a range window (``min_range`` .. ``max_range``, about 0.3 .. 6 m): a surface outside it, or a
  measurement that noise pushes outside it, gives no value;
* depth noise that grows with the square of the range, as triangulation's does
  (sigma = ``sigma_at_2m`` * (z / 2 m)^2: 2 cm, 1 % of the range, at 2 m; 0.5 cm at 1 m, 18 cm at 6 m);
* no returns at depth edges: a pixel whose 4-neighbour lies more than ``edge_jump`` (a fraction
  of the nearer depth) farther or nearer is invalid on both sides of the edge, as the projector's
  shadow and the mixed pixels of real sensors are;
* fewer returns from dark and shiny surfaces: each pixel of a geom whose colour is darker than
  ``dark_luminance`` misses with probability ``dark_dropout``, of one whose material's specular
  is at least ``shiny_specular`` with ``shiny_dropout`` (both: either may miss). These rates are
  this simulator's modelling choice, not a measured sensor's.

Invalid pixels are NaN (``sensor_msgs/Image`` 32FC1 in metres, REP 118). The noise comes from a
``numpy.random.Generator`` and every frame draws the same amount of it whatever the scene shows,
so a seeded sensor repeats itself exactly. Nothing here depends on the scene's lights: active
depth brings its own illumination, and MuJoCo's depth and segmentation renders ignore the lights.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: second entropy word of the depth noise streams (the lighting's is 0x11, the objects' 0x22)
DEPTH_STREAM = 0x44
#: ``sensor_msgs/Image`` encoding of the depth stream (REP 118: float metres, NaN invalid)
DEPTH_ENCODING = "32FC1"


@dataclass(frozen=True)
class DepthSensorModel:
    """The error model of one active depth camera."""

    min_range: float = 0.3  # m
    max_range: float = 6.0  # m
    sigma_at_2m: float = 0.02  # m, standard deviation of the depth at 2 m
    edge_jump: float = 0.05  # fraction of the nearer depth
    dark_luminance: float = 0.15  # Rec. 709 luma of the geom's rgba, 0..1
    dark_dropout: float = 0.35
    shiny_specular: float = 0.5
    shiny_dropout: float = 0.25

    def __post_init__(self) -> None:
        if not (0.0 < self.min_range < self.max_range and math.isfinite(self.max_range)):
            raise ValueError(f"depth range ({self.min_range}, {self.max_range}) must satisfy "
                             "0 < min_range < max_range < inf")
        if not (self.sigma_at_2m >= 0.0 and self.edge_jump > 0.0):
            raise ValueError(f"sigma_at_2m {self.sigma_at_2m} must be >= 0 and edge_jump "
                             f"{self.edge_jump} > 0")
        for name in ("dark_dropout", "shiny_dropout"):
            if not 0.0 <= getattr(self, name) < 1.0:
                raise ValueError(f"{name} {getattr(self, name)} outside [0, 1)")

    def sigma(self, depth: np.ndarray | float) -> np.ndarray | float:
        """Standard deviation (m) of a depth measurement at ``depth`` metres."""
        return self.sigma_at_2m * (np.asarray(depth) / 2.0) ** 2


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole intrinsics in the ROS convention (``sensor_msgs/CameraInfo``).

    Pixel (u, v) has its centre at integer coordinates, u to the right, v down; the optical
    frame looks along +z with x right and y down (REP 103). No distortion (plumb_bob, zeros).
    """

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    @classmethod
    def from_fovy(cls, fovy_deg: float, width: int, height: int) -> "CameraIntrinsics":
        """Intrinsics of a MuJoCo camera: ``fovy`` is the full vertical angle, pixels are square.

        MuJoCo's image plane spans the frustum edge to edge, so pixel i's centre is at i + 0.5
        image-plane units from the edge and the principal point at pixel (w - 1) / 2, (h - 1) / 2.
        """
        if not (0.0 < fovy_deg < 180.0) or width < 1 or height < 1:
            raise ValueError(f"fovy {fovy_deg} deg or size {width} x {height} is not a camera")
        f = 0.5 * height / math.tan(math.radians(fovy_deg) / 2)
        return cls(int(width), int(height), f, f, (width - 1) / 2.0, (height - 1) / 2.0)

    @property
    def k(self) -> np.ndarray:
        """The 3 x 3 camera matrix K."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def p(self) -> np.ndarray:
        """The 3 x 4 projection matrix P of a monocular camera: [K | 0]."""
        return np.hstack([self.k, np.zeros((3, 1))])

    def project(self, points_optical: np.ndarray) -> np.ndarray:
        """Pixel coordinates (N x 2: u, v) of points in the optical frame; NaN behind it."""
        pts = np.atleast_2d(np.asarray(points_optical, dtype=float))
        z = pts[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = np.stack([self.fx * pts[:, 0] / z + self.cx, self.fy * pts[:, 1] / z + self.cy], axis=1)
        uv[~(z > 0)] = np.nan
        return uv


def optical_rotation(cam_xmat: np.ndarray) -> np.ndarray:
    """World-from-optical rotation of a MuJoCo camera (its x right, y up, looking along -z)."""
    return np.asarray(cam_xmat, dtype=float).reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])


def luminance(rgba: np.ndarray) -> np.ndarray:
    """Rec. 709 luma of rgba rows (0..1)."""
    rgba = np.asarray(rgba, dtype=float)
    return rgba[..., :3] @ np.array([0.2126, 0.7152, 0.0722])


def geom_dropout(model, sensor: DepthSensorModel) -> np.ndarray:
    """Probability (per geom of the MuJoCo ``model``) that a pixel of it returns no depth.

    A geom's colour is its material's rgba where it has a material, else its own; a textured
    material counts by its rgba (the scenes' textures are mid-grey checkers).
    """
    matid = np.asarray(model.geom_matid)
    has_mat = matid >= 0
    rgba = np.asarray(model.geom_rgba, dtype=float).copy()
    specular = np.full(len(matid), 0.5)  # MuJoCo's default specular
    if model.nmat:
        rgba[has_mat] = np.asarray(model.mat_rgba)[matid[has_mat]]
        specular[has_mat] = np.asarray(model.mat_specular)[matid[has_mat]]
    p_dark = np.where(luminance(rgba) < sensor.dark_luminance, sensor.dark_dropout, 0.0)
    p_shiny = np.where(specular >= sensor.shiny_specular, sensor.shiny_dropout, 0.0)
    return 1.0 - (1.0 - p_dark) * (1.0 - p_shiny)


def depth_edges(depth: np.ndarray, edge_jump: float) -> np.ndarray:
    """Pixels next to a depth discontinuity: a 4-neighbour differs by more than ``edge_jump``
    times the nearer of the two depths (both pixels of such a pair are marked)."""
    z = np.asarray(depth, dtype=float)
    edge = np.zeros(z.shape, dtype=bool)
    with np.errstate(invalid="ignore"):
        for a, b in ((z[1:, :], z[:-1, :]), (z[:, 1:], z[:, :-1])):
            jump = np.abs(a - b) > edge_jump * np.minimum(a, b)
            if a.shape[0] < z.shape[0]:  # vertical neighbours
                edge[1:, :] |= jump
                edge[:-1, :] |= jump
            else:
                edge[:, 1:] |= jump
                edge[:, :-1] |= jump
    return edge


class DepthSensor:
    """One depth camera's measurement of exact depth frames, with its own noise stream."""

    def __init__(self, model: DepthSensorModel, dropout: np.ndarray, rng: np.random.Generator) -> None:
        """`dropout`: the no-return probability of each geom id (``geom_dropout``)."""
        self.model = model
        # index -1 (no geom: the sky) never returns
        self._dropout = np.append(np.asarray(dropout, dtype=float), 1.0)
        self.rng = rng

    def measure(self, true_depth: np.ndarray, geom_ids: np.ndarray) -> np.ndarray:
        """Return the sensor's depth frame (H x W float32 metres, NaN invalid).

        `true_depth` is MuJoCo's z-depth (metres), `geom_ids` the segmentation's geom id per
        pixel (-1 where no geom is seen).
        """
        z = np.asarray(true_depth, dtype=np.float64)
        ids = np.asarray(geom_ids)
        if z.shape != ids.shape or z.ndim != 2:
            raise ValueError(f"depth {z.shape} and geom ids {ids.shape} must be the same 2-D shape")
        m = self.model
        # the same draws every frame, whatever is in view: a seeded sensor repeats itself
        noise = self.rng.standard_normal(z.shape)
        miss = self.rng.random(z.shape)
        measured = z + m.sigma(z) * noise
        p_miss = self._dropout[np.where((ids >= 0) & (ids < len(self._dropout) - 1), ids, -1)]
        with np.errstate(invalid="ignore"):
            valid = (np.isfinite(measured) & (measured >= m.min_range) & (measured <= m.max_range)
                     & (z >= m.min_range) & (z <= m.max_range)
                     & (miss >= p_miss) & ~depth_edges(z, m.edge_jump))
        return np.where(valid, measured, np.nan).astype(np.float32)


def sensor_stream(seed: int, noise_seed: int, camera_id: int) -> np.random.Generator:
    """The noise stream of one camera's depth sensor."""
    return np.random.default_rng([int(seed), DEPTH_STREAM, int(noise_seed), int(camera_id)])
