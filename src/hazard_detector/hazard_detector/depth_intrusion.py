"""Depth intrusion detection (ROS-free): people of any colour, and unknown objects, in 3-D.

Colour detectors key on what people wear; a depth camera does not care. This core does what
industrial 3-D workspace monitors do with an RGB-D frame (REP 118 depth: 32FC1 metres with NaN,
or 16UC1 millimetres with 0, as invalid):

1. **Background.** The expected depth of the static scene *and of the robot at its measured
   joints* is rendered from the scene's MJCF for the camera's current pose (``MjcfScene``; the
   node may supply any callable instead). A camera that moves with the robot therefore never
   works against a stale start-up background, and the robot's own body is subtracted with it
   (real cells filter themselves out of their sensors the same way, from the URDF:
   ``robot_self_filter``).
2. **Foreground.** A pixel is foreground where the measurement lies nearer than the background
   by more than ``foreground_sigmas`` times the sensor's noise at that range (and at least
   ``foreground_margin``). Its depth is averaged over its foreground neighbours
   (``smoothing_px``), which cuts the per-pixel noise before the 3-D geometry is measured.
3. **Clusters.** Foreground pixels are back-projected with the CameraInfo intrinsics and the
   camera pose to world points, binned in a voxel grid (``voxel_size``) and split into 26-connected
   components (``scipy.ndimage.label``).
4. **Evidence.** A component of a person's size (``PersonShape``) with a fifth of its points in
   a zone (the workspace, an approach zone; the first that holds them) is *person evidence*: position, size, velocity from frame
   to frame (nearest-neighbour tracks) and the smallest distance between its points and the
   robot's collision geoms at the measured joints. Any other component large enough to matter
   (``min_object_area``), with a point inside the robot's swept volume and not held by the robot
   (small and within ``attach_margin`` of it), is *collision-hazard evidence*.

Health: a frame with the wrong encoding, a size other than the CameraInfo's, a CameraInfo with a
zero or non-finite focal length, or more than ``max_invalid_fraction`` of its pixels invalid (a
covered, blinded or failed sensor) gives no evidence and a reason string; the node turns it into
DEGRADED or ERROR (``DepthAssessment.severity``).

Nothing here imports rclpy or the simulator; ``MjcfScene`` imports MuJoCo when it is built.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from safety_common.mjcf_joints import robot_joint_addresses, write_joint_positions

#: encodings accepted (REP 118) -> factor to metres
DEPTH_ENCODINGS = {"32FC1": 1.0, "16UC1": 0.001}

# MuJoCo geom types (mjtGeom) the distance model knows
GEOM_SPHERE, GEOM_CAPSULE, GEOM_ELLIPSOID, GEOM_CYLINDER, GEOM_BOX = 2, 3, 4, 5, 6


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of a ``sensor_msgs/CameraInfo`` (K; pixel centres at integers)."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    @classmethod
    def from_k(cls, k: Sequence[float], width: int, height: int) -> "Intrinsics":
        """From CameraInfo's row-major 3x3 K and its image size."""
        k = [float(v) for v in k]
        if len(k) != 9:
            raise ValueError(f"K has {len(k)} values, not 9")
        return cls(int(width), int(height), k[0], k[4], k[2], k[5])

    def problem(self) -> str:
        """Why these intrinsics cannot be used ('' when they can)."""
        if not all(math.isfinite(v) for v in (self.fx, self.fy, self.cx, self.cy)):
            return f"camera_info has a non-finite K (fx {self.fx}, fy {self.fy}, cx {self.cx}, cy {self.cy})"
        if self.fx <= 0.0 or self.fy <= 0.0:
            return f"camera_info has focal length fx {self.fx}, fy {self.fy} (must be > 0): uncalibrated camera"
        if self.width <= 0 or self.height <= 0:
            return f"camera_info has image size {self.width} x {self.height}"
        return ""


@dataclass(frozen=True)
class Box:
    """An axis-aligned box in the world frame (m): a zone or part of a swept volume."""

    lo: tuple[float, float, float]
    hi: tuple[float, float, float]

    def __post_init__(self) -> None:
        if len(self.lo) != 3 or len(self.hi) != 3 or any(a > b for a, b in zip(self.lo, self.hi)):
            raise ValueError(f"box lo {self.lo} must be <= hi {self.hi}, 3 values each")

    def contains(self, points: np.ndarray) -> np.ndarray:
        p = np.atleast_2d(points)
        return np.all((p >= np.asarray(self.lo)) & (p <= np.asarray(self.hi)), axis=1)


@dataclass(frozen=True)
class PersonShape:
    """What a depth cluster must measure to count as a person (m, m^2).

    Sources: adult stature spans about 1.5-1.9 m (5th percentile women to 95th percentile men,
    ISO 7250-1-style anthropometric tables), shoulder breadth about 0.35-0.5 m. A crouching or
    kneeling adult still reaches about 1 m, so the cluster's top (98th percentile of its point
    heights) must lie between ``min_top`` and ``max_top``; ``min_height`` (its vertical extent)
    and ``min_area`` (the surface seen, ~0.5-0.8 m^2 for a standing adult facing the camera;
    0.05 m^2, head and shoulders, is what a camera 1 m away sees of a person behind a table with
    the robot's arms in front of them) reject boxes and robot parts;
    ``min_width`` / ``max_width`` bound its horizontal extent (a torso seen edge-on, arms
    stretched). A person leaning over the table, seen from above, still shows head and shoulders
    above ``min_top``. These are this detector's choices from those figures, not a standard's.
    """

    min_top: float = 0.95
    max_top: float = 2.30
    min_height: float = 0.35
    min_area: float = 0.05
    min_width: float = 0.15
    max_width: float = 1.60


@dataclass(frozen=True)
class DepthIntrusionConfig:
    """Tuning of the depth intrusion core; every length in metres."""

    #: sensor noise model: sigma(z) = sigma_at_2m * (z / 2 m)^2 (the simulator's depth_sensor)
    sigma_at_2m: float = 0.02
    foreground_sigmas: float = 3.0
    foreground_margin: float = 0.05
    smoothing_px: int = 2  # half-width of the neighbourhood averaged (5 x 5 px)
    voxel_size: float = 0.08
    #: smallest cluster considered at all (surface seen, m^2) and its fewest points
    min_object_area: float = 0.004
    min_points: int = 15
    person: PersonShape = field(default_factory=PersonShape)
    #: a non-person cluster this close to the robot and smaller than this is what it holds
    attach_margin: float = 0.08
    attach_max_area: float = 0.03
    #: more invalid pixels than this: the frame is no evidence of anything (blinded sensor).
    #: The simulator's cameras lose 5-10 % of their pixels (range window, edges, dark surfaces)
    max_invalid_fraction: float = 0.6
    #: nearest-neighbour tracking: a person moves at most this far between frames, and a track
    #: with no match for longer than track_timeout is dropped
    track_gate: float = 0.6
    track_timeout: float = 0.5
    #: a track claims clusters that are not person-shaped (the person partly hidden) for at most
    #: this long after it last matched a person-shaped one: an object a person leaves behind
    #: does not stay a person
    partial_timeout: float = 2.0
    #: the distance to the robot is the given percentile of the points' distances (robust to the
    #: few noisy points the averaging leaves), in per cent
    distance_percentile: float = 1.0
    #: the distances are measured from the centroids of the points in voxels of this size
    distance_voxel: float = 0.02
    #: how much of a person may hide behind each point seen, along the camera's ray: the chest
    #: depth of an adult, about 0.2-0.3 m (more in a suit), for the occlusion-safe distance
    hidden_depth: float = 0.30
    #: a small cluster whose centre lies this close (horizontally) to a person seen in the same
    #: frame is a part of them (a leg seen under a bench), not an object
    person_merge_radius: float = 0.6
    #: a person is in a zone when at least this share of the points seen of them is
    zone_min_fraction: float = 0.2
    #: clusters that are not person-shaped are joined when the space between them is hidden
    #: from the camera (something nearer, such as the robot's own arm, or no return), so that a
    #: person cut into pieces by what stands in front of them is seen whole: at most this far
    #: apart (closest points) and this far (horizontally) between their centres
    join_max_gap: float = 0.8
    join_radius: float = 0.8
    #: a person's points are split again on this finer grid; a compact part (at most
    #: object_max_extent across, object_max_area seen) that the camera sees free space around,
    #: between it and the rest of the person, is an object beside them (a moved container, a
    #: cup), not a part of them
    split_voxel: float = 0.04
    object_max_extent: float = 0.45
    object_max_area: float = 0.06
    #: ... and only when it rests on a surface of the background (its lowest points seen at most
    #: the foreground gap plus support_gap above it) at least support_min_height high: a bench, a
    #: table, a shelf. A hand in the air, a boot on the floor and what lies on the robot stay
    #: with the person
    support_gap: float = 0.03
    support_min_height: float = 0.3
    #: ... seen from above (the rays to its lowest points within support_overhead_tilt_deg of
    #: straight down), an object shows its top only: its sides are seen edge-on, and the sensor
    #: loses the pixels of a surface seen edge-on (no return next to a depth edge). Its lowest
    #: points seen may then lie up to support_overhead_gap above the surface it rests on (a cup,
    #: 10 cm tall, seen from the household's room camera: its lowest points 7-10 cm above the
    #: table). Such an object still needs free space seen between it and the person
    support_overhead_gap: float = 0.15
    support_overhead_tilt_deg: float = 30.0

    def sigma(self, z: np.ndarray) -> np.ndarray:
        return self.sigma_at_2m * (np.asarray(z) / 2.0) ** 2


@dataclass(frozen=True)
class RobotGeometry:
    """The robot's collision geoms at its measured joints (MuJoCo primitives, world frame)."""

    types: np.ndarray  # (N,) mjtGeom
    sizes: np.ndarray  # (N, 3)
    positions: np.ndarray  # (N, 3)
    rotations: np.ndarray  # (N, 3, 3), columns the geom's axes
    names: tuple[str, ...] = ()

    #: m, the cells `nearest` bounds the distances over before it measures them
    NEAREST_CELL = 0.1

    def distances(self, points: np.ndarray) -> np.ndarray:
        """Distance (m, 0 inside) from each point to the nearest geom: (P,)."""
        return self.nearest(points)[0]

    @cached_property
    def _radius(self) -> np.ndarray:
        """Each geom's bounding radius (`_bounding_radius`), computed once."""
        return _bounding_radius(self.types, self.sizes)

    def within(self, points: np.ndarray, margin: float) -> bool:
        """Whether any of `points` lies nearer the robot than `margin` (``distances(points).min()
        < margin``), measuring only the points whose cell bounds (see `nearest`) leave it open."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        if len(self.types) == 0 or len(pts) == 0:
            return False
        lower, upper = self._bounds(pts)
        if bool(np.any(upper < margin)):
            return True
        open_ = lower < margin
        return bool(open_.any()) and float(self.nearest(pts[open_])[0].min()) < margin

    def low_percentile(self, points: np.ndarray, q: float, samples: int = 1) -> tuple[float, int]:
        """Return the `q`-th percentile (`np.percentile`'s) of the points' distances to the robot
        (`nearest`) and the index of the geom nearest to the nearest point.

        `samples` > 1: `points` holds that many samples of each point, one block after another
        (sample s of point i at s * n + i), and a point's distance is its samples' smallest.
        Exact, measuring only what a low percentile needs: with bounds per cell of
        ``NEAREST_CELL`` (see `nearest`), every point whose lower bound exceeds the upper bound
        of the percentile's rank is farther than that rank, and is not measured."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        if len(self.types) == 0:
            return math.inf, -1
        n = len(pts) // samples
        cells = self._cells(pts)
        cell, cell_lower, cell_upper = cells
        lower, upper = cell_lower.min(axis=1)[cell], cell_upper.min(axis=1)[cell]
        lower, upper = lower.reshape(samples, n).min(axis=0), upper.reshape(samples, n).min(axis=0)
        rank = min(int(math.floor(q / 100.0 * (n - 1))) + 2, n - 1)  # the percentile reads two
        chosen = np.flatnonzero(lower <= np.partition(upper, rank)[rank] + 1e-9)
        rows = (np.arange(samples)[:, None] * n + chosen[None, :]).reshape(-1)
        # the cells' bounds hold for any of their points: the chosen ones keep them
        dist, geom = self._nearest(pts[rows], (cell[rows], cell_lower, cell_upper))
        dist, geom = dist.reshape(samples, -1), geom.reshape(samples, -1)
        best = np.full(n, np.inf)
        best[chosen] = dist.min(axis=0)
        i = int(np.searchsorted(chosen, int(np.argmin(best))))
        return float(np.percentile(best, q)), int(geom[int(np.argmin(dist[:, i])), i])

    def _cells(self, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Each point's cell of ``NEAREST_CELL``, and a lower and an upper bound of the distance
        from any point of each cell to each geom: (P,), (C, G), (C, G).

        A cell is its points' centroid c and the radius s around it that holds them. The
        sphere's, capsule's, cylinder's and box's signed distances are exact, so they change by
        at most s over the cell: a point's distance lies within sd(c) -+ s (clamped at 0). The
        ellipsoid's radial approximation is not a true distance; its bounds are its centre's
        distance, less its bounding radius, and that distance."""
        cell = _voxel_index(pts, self.NEAREST_CELL)
        counts = np.bincount(cell)
        centroid = np.stack([np.bincount(cell, weights=pts[:, i]) for i in range(3)], axis=1) / counts[:, None]
        spread = np.zeros(len(counts))
        np.maximum.at(spread, cell, np.linalg.norm(pts - centroid[cell], axis=1))
        positions = np.asarray(self.positions, dtype=float)
        diff = centroid[:, None, :] - positions[None, :, :]
        to_centre = np.linalg.norm(diff, axis=2)
        lower = to_centre - spread[:, None] - self._radius[None, :]
        upper = to_centre + spread[:, None]
        types = np.asarray(self.types, dtype=int)
        sizes, rotations = np.asarray(self.sizes, dtype=float), np.asarray(self.rotations, dtype=float)
        for kind in (GEOM_SPHERE, GEOM_CAPSULE, GEOM_CYLINDER, GEOM_BOX):
            k = np.flatnonzero(types == kind)
            if len(k):
                local = np.einsum("cgj,gjk->cgk", diff[:, k], rotations[k])
                sd = _geom_distance(kind, sizes[k][None, :, :], local)
                lower[:, k] = sd - spread[:, None]
                upper[:, k] = np.maximum(sd + spread[:, None], 0.0)
        return cell, np.maximum(lower, 0.0), upper

    def _bounds(self, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A lower and an upper bound of each point's distance to the robot (see `_cells`)."""
        cell, lower, upper = self._cells(pts)
        return lower.min(axis=1)[cell], upper.min(axis=1)[cell]

    def nearest(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distance (m, 0 inside) from each point to the nearest geom, and that geom's index
        (the first of those at that distance; -1 without geoms): (P,), (P,).

        Exact, and coarse first: the points are grouped in cells of ``NEAREST_CELL``, with a
        lower and an upper bound of each geom's distance over each cell (`_cells`); a geom
        whose lower bound exceeds the smallest upper bound of another cannot be the nearest of
        any of the cell's points. Then, point by point, a geom is at least as far as its
        centre less its bounding radius, so one farther than that than the nearest centre is
        dropped too. The primitive's distance model runs on the other (point, geom) pairs only."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        if len(self.types) == 0 or len(pts) == 0:
            return np.full(len(pts), np.inf), np.full(len(pts), -1)
        return self._nearest(pts, self._cells(pts))

    def _nearest(self, pts: np.ndarray, cells: tuple[np.ndarray, np.ndarray, np.ndarray],
                 ) -> tuple[np.ndarray, np.ndarray]:
        """`nearest` of `pts` (at least one), each in the cell `cells` gives it (`_cells`: the
        cell of each of `pts` and the cells' bounds, which may be those of more points)."""
        types = np.asarray(self.types, dtype=int)
        sizes, positions = np.asarray(self.sizes, dtype=float), np.asarray(self.positions, dtype=float)
        rotations = np.asarray(self.rotations, dtype=float)
        cell, lower, upper = cells
        radius = self._radius
        cand_cell, cand_geom = np.nonzero(lower <= upper.min(axis=1, keepdims=True) + 1e-9)
        per_cell = np.bincount(cand_cell, minlength=len(lower))
        offset = np.cumsum(per_cell) - per_cell
        # every point paired with its cell's candidates: by point, then by geom
        reps = per_cell[cell]
        p = np.repeat(np.arange(len(pts)), reps)
        within = np.arange(len(p)) - np.repeat(np.cumsum(reps) - reps, reps)
        g = cand_geom[offset[cell][p] + within]
        diff = pts[p] - positions[g]
        reach = np.sqrt(np.einsum("ij,ij->i", diff, diff))
        first = np.flatnonzero(np.r_[True, p[1:] != p[:-1]])  # every point has a pair
        keep = reach - radius[g] <= np.minimum.reduceat(reach, first)[p] + 1e-9
        p, g, diff = p[keep], g[keep], diff[keep]
        dist = np.empty(len(p))
        kinds = types[g]
        for kind in np.unique(kinds):
            k = kinds == kind
            dist[k] = _geom_distance(int(kind), sizes[g[k]], np.einsum("ij,ijk->ik", diff[k], rotations[g[k]]))
        dist = np.maximum(dist, 0.0)
        first = np.flatnonzero(np.r_[True, p[1:] != p[:-1]])
        best = np.minimum.reduceat(dist, first)
        at = np.flatnonzero(dist == best[p])  # the first geom at that distance, by index
        return best, g[at[np.r_[True, p[at][1:] != p[at][:-1]]]]


def _bounding_radius(types: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    """The radius around each geom's centre that holds the whole geom (MuJoCo primitives)."""
    types, sizes = np.asarray(types, dtype=int), np.asarray(sizes, dtype=float)
    known = (GEOM_SPHERE, GEOM_CAPSULE, GEOM_CYLINDER, GEOM_BOX, GEOM_ELLIPSOID)
    unknown = [int(t) for t in types if int(t) not in known]
    if unknown:
        raise ValueError(f"robot geom type {unknown[0]} has no distance model (primitives only)")
    return np.select([types == GEOM_SPHERE, types == GEOM_CAPSULE, types == GEOM_CYLINDER,
                      types == GEOM_BOX],
                     [sizes[:, 0], sizes[:, 0] + sizes[:, 1], np.hypot(sizes[:, 0], sizes[:, 1]),
                      np.linalg.norm(sizes, axis=1)], np.max(sizes, axis=1))


def _geom_distance(kind: int, size: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Signed distance from points `q` (..., 3: the geom's local frame) to a MuJoCo primitive
    of half-sizes `size` (3 values, or an array that broadcasts against `q`: one geom each)."""
    size = np.asarray(size, dtype=float)
    s0, s1 = size[..., 0], size[..., 1]
    if kind == GEOM_SPHERE:
        return np.linalg.norm(q, axis=-1) - s0
    if kind == GEOM_CAPSULE:
        axial = np.clip(q[..., 2], -s1, s1)
        return np.sqrt(q[..., 0] ** 2 + q[..., 1] ** 2 + (q[..., 2] - axial) ** 2) - s0
    if kind == GEOM_CYLINDER:
        d = np.stack([np.hypot(q[..., 0], q[..., 1]) - s0, np.abs(q[..., 2]) - s1], axis=-1)
        return np.linalg.norm(np.maximum(d, 0.0), axis=-1) + np.minimum(d.max(axis=-1), 0.0)
    if kind == GEOM_BOX:
        d = np.abs(q) - size
        return np.linalg.norm(np.maximum(d, 0.0), axis=-1) + np.minimum(d.max(axis=-1), 0.0)
    if kind == GEOM_ELLIPSOID:  # radial approximation: exact on the axes
        r = np.linalg.norm(q, axis=-1)
        scaled = np.linalg.norm(q / size, axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(scaled > 0, r * (1.0 - 1.0 / scaled), -np.min(size, axis=-1))
    raise ValueError(f"robot geom type {kind} has no distance model (primitives only)")


@dataclass(frozen=True)
class PersonEvidence:
    track_id: int
    zone: str
    position: tuple[float, float, float]  # centroid of the points seen (world, m)
    size: tuple[float, float, float]  # extent along world x, y, z (m)
    top: float  # height of the cluster's top (m)
    area: float  # surface seen (m^2)
    points: int
    velocity: tuple[float, float, float]  # m/s, (0, 0, 0) on a new track
    #: m from the surface seen to the robot's collision geoms (inf without a robot model). The
    #: camera sees one side of a person: this is exact where the nearest parts face the camera
    #: and too large where they face away from it
    min_distance_to_robot: float
    nearest_robot_geom: str
    #: m, the same allowing up to hidden_depth of body behind every point seen (never larger
    #: than min_distance_to_robot): the distance to keep to when the near side may be hidden
    min_distance_occluded: float


@dataclass(frozen=True)
class ObjectEvidence:
    position: tuple[float, float, float]
    size: tuple[float, float, float]
    area: float
    points: int
    min_distance_to_robot: float


@dataclass(frozen=True)
class DepthAssessment:
    """One frame's verdict: health (``reason`` empty when usable) and the evidence found."""

    stamp: float
    reason: str = ""
    severity: str = "ok"  # ok | degraded (no evidence this frame) | error (cannot be used)
    persons: tuple[PersonEvidence, ...] = ()
    objects: tuple[ObjectEvidence, ...] = ()
    invalid_fraction: float = 0.0
    foreground_pixels: int = 0

    @property
    def ok(self) -> bool:
        return not self.reason


@dataclass
class _Track:
    track_id: int
    position: np.ndarray
    stamp: float
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    claimed: set = field(default_factory=set)
    whole_stamp: float = -math.inf  # when last seen person-shaped

    def predict(self, stamp: float) -> np.ndarray:
        return self.position + self.velocity * max(0.0, stamp - self.stamp)


@dataclass(frozen=True)
class _ClusterStats:
    centre: np.ndarray
    size: np.ndarray  # extent along world x, y, z
    top: float  # 98th percentile of the heights
    bottom: float  # 2nd percentile
    area: float

    @classmethod
    def of(cls, p: np.ndarray, area: float) -> "_ClusterStats":
        top, bottom = np.percentile(p[:, 2], [98, 2])
        return cls(p.mean(axis=0), p.max(axis=0) - p.min(axis=0), float(top), float(bottom), area)

    def person_like(self, shape: PersonShape) -> bool:
        width = float(max(self.size[0], self.size[1]))
        return (shape.min_top <= self.top <= shape.max_top and self.top - self.bottom >= shape.min_height
                and self.area >= shape.min_area and shape.min_width <= width <= shape.max_width)


def _gap(a: np.ndarray, b: np.ndarray) -> float:
    """Horizontal distance between two points (m)."""
    return math.hypot(float(a[0] - b[0]), float(a[1] - b[1]))


#: background(position, rotation, intrinsics) -> expected depth (H x W metres; inf or NaN: none)
Background = Callable[[np.ndarray, np.ndarray, Intrinsics], np.ndarray]


class DepthIntrusionDetector:
    """People and unknown objects in depth frames of one camera (see the module docstring)."""

    def __init__(self, zones: Mapping[str, Box], swept_volume: Sequence[Box] = (),
                 config: DepthIntrusionConfig | None = None) -> None:
        if not zones:
            raise ValueError("the depth intrusion detector needs at least one zone (the workspace)")
        self.zones = dict(zones)
        self.swept_volume = tuple(swept_volume)
        self.config = config if config is not None else DepthIntrusionConfig()
        self._tracks: list[_Track] = []
        self._next_id = 1
        #: the background's surface heights (``_View.supported``) last computed, with the
        #: background, intrinsics and pose they are of: (expected, intrinsics, position,
        #: rotation, heights)
        self._surface: tuple | None = None

    # ------------------------------------------------------------------ health
    def check_frame(self, depth: np.ndarray, encoding: str, intrinsics: Intrinsics) -> str:
        """Why this frame cannot be used ('' when it can)."""
        if encoding not in DEPTH_ENCODINGS:
            return (f"depth image encoding {encoding!r} is not a depth encoding "
                    f"(expected one of {', '.join(DEPTH_ENCODINGS)})")
        problem = intrinsics.problem()
        if problem:
            return problem
        if depth.ndim != 2 or depth.shape != (intrinsics.height, intrinsics.width):
            return (f"depth image is {depth.shape[1] if depth.ndim > 1 else '?'} x {depth.shape[0]}"
                    f" px but camera_info says {intrinsics.width} x {intrinsics.height}")
        return ""

    @staticmethod
    def to_metres(depth: np.ndarray, encoding: str) -> np.ndarray:
        """Depth in metres, NaN where invalid (16UC1: 0 is invalid)."""
        metres = depth.astype(np.float64) * DEPTH_ENCODINGS[encoding]
        if encoding == "16UC1":
            metres[depth == 0] = np.nan
        metres[~np.isfinite(metres) | (metres <= 0.0)] = np.nan
        return metres

    # ------------------------------------------------------------------ the frame
    def assess(self, depth: np.ndarray, encoding: str, intrinsics: Intrinsics,
               position: Sequence[float], rotation: np.ndarray, stamp: float,
               background: np.ndarray | Background | None,
               robot: RobotGeometry | None = None) -> DepthAssessment:
        """Assess one depth frame.

        `position`, `rotation`: the camera's optical frame in the world (x right, y down, z
        forward; rotation world-from-optical). `background`: the expected depth for this pose,
        or a callable that renders it (None: everything valid is foreground). `robot`: its
        collision geoms now (None: no distances, nothing counts as held).
        """
        depth = np.asarray(depth)
        reason = self.check_frame(depth, encoding, intrinsics)
        if reason:
            return DepthAssessment(stamp, reason, "error")
        z = self.to_metres(depth, encoding)
        invalid = float(np.mean(np.isnan(z)))
        cfg = self.config
        if invalid > cfg.max_invalid_fraction:
            return DepthAssessment(stamp, f"depth frame {invalid:.0%} invalid (more than "
                                   f"{cfg.max_invalid_fraction:.0%}): sensor blinded, covered or failing",
                                   "degraded", invalid_fraction=invalid)
        pos = np.asarray(position, dtype=float)
        rot = np.asarray(rotation, dtype=float)
        if callable(background):
            background = background(pos, rot, intrinsics)
        if background is None:
            expected = np.full(z.shape, np.inf)
        else:
            expected = np.asarray(background, dtype=np.float64)
            if expected.shape != z.shape:
                return DepthAssessment(stamp, f"background depth is {expected.shape}, the frame "
                                       f"{z.shape}", "error", invalid_fraction=invalid)
            expected = np.where(np.isfinite(expected) & (expected > 0), expected, np.inf)
        with np.errstate(invalid="ignore"):
            gap = np.maximum(cfg.foreground_sigmas * cfg.sigma(z), cfg.foreground_margin)
            fg = np.isfinite(z) & (z < expected - gap)
        n_fg = int(fg.sum())
        points, area = self._points(z, fg, intrinsics, pos, rot)
        view = _View(z, intrinsics, pos, rot, cfg, expected)
        surface = self._surface
        if (surface is not None and surface[1] == intrinsics and np.array_equal(surface[2], pos)
                and np.array_equal(surface[3], rot) and np.array_equal(surface[0], expected)):
            view._heights = surface[4]  # the same background from the same pose
        persons, objects = self._classify(points, area, robot, stamp, pos, view)
        if view._heights is not None and (surface is None or surface[4] is not view._heights):
            self._surface = (expected, intrinsics, pos.copy(), rot.copy(), view._heights)
        return DepthAssessment(stamp, "", "ok", tuple(persons), tuple(objects), invalid, n_fg)

    def _points(self, z: np.ndarray, fg: np.ndarray, k: Intrinsics, pos: np.ndarray,
                rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points of the foreground pixels (depth averaged over foreground neighbours) and
        the surface each stands for (m^2, seen face-on)."""
        if not fg.any():
            return np.zeros((0, 3)), np.zeros(0)
        import cv2

        r = self.config.smoothing_px
        size = (2 * r + 1, 2 * r + 1)
        weight = fg.astype(np.float64)
        zs = cv2.blur(np.where(fg, z, 0.0), size, borderType=cv2.BORDER_CONSTANT)
        ws = cv2.blur(weight, size, borderType=cv2.BORDER_CONSTANT)
        v, u = np.nonzero(fg)
        d = zs[v, u] / ws[v, u]
        optical = np.stack([(u - k.cx) / k.fx * d, (v - k.cy) / k.fy * d, d], axis=1)
        return pos + optical @ rot.T, (d / k.fx) * (d / k.fy)

    def _classify(self, points: np.ndarray, area: np.ndarray, robot: RobotGeometry | None,
                  stamp: float, camera: np.ndarray, view: "_View | None" = None,
                  ) -> tuple[list[PersonEvidence], list[ObjectEvidence]]:
        """Split the clusters into people and objects.

        A person is seen whole or in parts (an arm or a table edge between them and the camera
        splits them): clusters that are not person-shaped but whose gap the camera cannot see
        into (``_may_connect``) are joined when together they are person-shaped; a
        person-shaped cluster gathers the clusters whose centres lie within
        ``person_merge_radius`` (horizontally) of its own; a cluster that is not person-shaped
        but lies within ``track_gate`` of where a person tracked a moment ago should be now is
        that person, partly hidden (walking out of view, behind a robot's arm), and gathers the
        parts near it in turn. A compact part of a person with free space seen between it and
        the rest of them is an object beside them (``_split_objects``). What is left is an
        object.
        """
        cfg = self.config
        clusters = [c for c in _clusters(points, cfg.voxel_size)
                    if len(c) >= cfg.min_points and area[c].sum() >= cfg.min_object_area]
        stats = [_ClusterStats.of(points[c], float(area[c].sum())) for c in clusters]
        if view is not None:
            clusters, stats = self._join_fragments(points, area, clusters, view, stats)
        person = [s.person_like(cfg.person) for s in stats]
        groups: list[list[int]] = [[i] for i in range(len(clusters)) if person[i]]
        rest = [i for i in range(len(clusters)) if not person[i]]
        left = []
        for i in rest:
            near = [g for g in groups if _gap(stats[g[0]].centre, stats[i].centre) <= cfg.person_merge_radius]
            if near:
                min(near, key=lambda g: _gap(stats[g[0]].centre, stats[i].centre)).append(i)
            else:
                left.append(i)
        self._tracks = [t for t in self._tracks if stamp - t.stamp <= cfg.track_timeout]
        free_tracks = [t for t in self._tracks if stamp - t.whole_stamp <= cfg.partial_timeout
                       and all(_gap(t.predict(stamp), stats[g[0]].centre) > cfg.track_gate for g in groups)]
        objects_at = []
        for i in left:
            tracked = [t for t in free_tracks if _gap(t.predict(stamp), stats[i].centre) <= cfg.track_gate]
            if tracked:
                track = min(tracked, key=lambda t: _gap(t.predict(stamp), stats[i].centre))
                group = next((g for g in groups if g[0] in track.claimed), None)
                if group is None:
                    group = [i]
                    groups.append(group)
                    track.claimed = {i}
                else:
                    group.append(i)
                continue
            objects_at.append(i)
        for t in free_tracks:
            t.claimed = set()
        # the small parts of a person found through their track (a head above a robot's arm)
        for i in list(objects_at):
            near = [g for g in groups if _gap(stats[g[0]].centre, stats[i].centre) <= cfg.person_merge_radius]
            if near:
                min(near, key=lambda g: _gap(stats[g[0]].centre, stats[i].centre)).append(i)
                objects_at.remove(i)
        object_points = [clusters[i] for i in objects_at]
        persons_raw = []
        for g in groups:
            if view is not None:
                idx, beside = self._split_objects(points, area, [clusters[i] for i in g], view, robot)
                object_points += beside
            else:
                idx = np.concatenate([clusters[i] for i in g])
            p = points[idx]
            zone = self._zone(p)
            if not zone:
                continue
            st = _ClusterStats.of(p, float(area[idx].sum()))
            thin = _thin(p, cfg.distance_voxel)
            dist, geom = self._distance(thin, robot, thinned=True)
            hidden = min(self._occluded_distance(thin, camera, robot, thinned=True), dist)
            persons_raw.append((zone, st.centre, st.size, st.top, st.area, len(idx), dist, geom, hidden,
                                person[g[0]]))
        objects = []
        for c in object_points:
            p = points[c]
            if not any(box.contains(p).any() for box in self.swept_volume):
                continue
            st = _ClusterStats.of(p, float(area[c].sum()))
            dist, _ = self._distance(p, robot)
            if dist < cfg.attach_margin and st.area < cfg.attach_max_area:
                continue  # what the robot holds (or a sliver of its own body)
            objects.append(ObjectEvidence(tuple(map(float, st.centre)), tuple(map(float, st.size)),
                                          st.area, len(p), dist))
        return self._track(persons_raw, stamp), objects

    def _join_fragments(self, points: np.ndarray, area: np.ndarray, clusters: list[np.ndarray],
                        view: "_View", stats: list[_ClusterStats] | None = None,
                        ) -> tuple[list[np.ndarray], list[_ClusterStats]]:
        """Join the clusters that are not person-shaped, where the space between them is hidden
        from the camera, when together they are person-shaped (a person cut by an arm); return
        the clusters and their statistics (`stats`: those of `clusters`, if known)."""
        cfg = self.config
        if stats is None:
            stats = [_ClusterStats.of(points[c], float(area[c].sum())) for c in clusters]
        frag = [i for i, st in enumerate(stats) if not st.person_like(cfg.person)]
        if len(frag) < 2:
            return clusters, stats
        thin = {i: _thin(points[clusters[i]], cfg.split_voxel) for i in frag}
        centre = {i: points[clusters[i]].mean(axis=0) for i in frag}
        parent = {i: i for i in frag}

        def root(i: int) -> int:
            while parent[i] != i:
                i = parent[i]
            return i

        for a_pos, a in enumerate(frag):
            for b in frag[a_pos + 1:]:
                if root(a) == root(b) or _gap(centre[a], centre[b]) > cfg.join_radius:
                    continue
                gap, pa, pb = _closest(thin[a], thin[b])
                if gap <= cfg.join_max_gap and view.may_connect(pa, pb):
                    parent[root(b)] = root(a)
        members: dict[int, list[int]] = {}
        for i in frag:
            members.setdefault(root(i), []).append(i)
        joined, used = [], set()
        for group in members.values():
            if len(group) < 2:
                continue
            idx = np.concatenate([clusters[i] for i in group])
            st = _ClusterStats.of(points[idx], float(area[idx].sum()))
            if st.person_like(cfg.person):
                joined.append((idx, st))
                used.update(group)
        kept = [i for i in range(len(clusters)) if i not in used]
        return ([clusters[i] for i in kept] + [c for c, _ in joined],
                [stats[i] for i in kept] + [st for _, st in joined])

    def _split_objects(self, points: np.ndarray, area: np.ndarray, parts: list[np.ndarray],
                       view: "_View", robot: RobotGeometry | None = None,
                       ) -> tuple[np.ndarray, list[np.ndarray]]:
        """Return (the points of a person, the compact objects beside them) from the clusters
        gathered as that person, the first the one that made them a person.

        The first is split again on the finer grid (``split_voxel``; a piece too small to count
        goes with the part nearest to it); each of its pieces but the largest, and each other
        cluster gathered, is an object when it is compact (``object_max_extent``,
        ``object_max_area``), rests on a bench, table or shelf of the background
        (``_View.supported``) and, along the shortest line from it to every part that belongs
        to the person, the camera sees free space (the background, clearly beyond). A part whose
        link to the person is hidden (behind something nearer, or no return) may be a hand
        whose arm is hidden, and stays a part of them. A piece too small to count that lies
        within ``attach_margin`` of the robot is a sliver of the robot's own body or of what it
        holds (the self model is not exact to the millimetre), and is dropped.
        """
        cfg = self.config

        def compact(s: np.ndarray) -> bool:
            extent = points[s].max(axis=0) - points[s].min(axis=0)
            return float(area[s].sum()) <= cfg.object_max_area and float(extent.max()) <= cfg.object_max_extent

        first = parts[0]
        pieces = [first[s] for s in _clusters(points[first], cfg.split_voxel)]
        big = [q for q in pieces if len(q) >= cfg.min_points and area[q].sum() >= cfg.min_object_area]
        tiny = bool(big) and len(big) < len(pieces)
        if not big:
            big = [first]
        main = int(np.argmax([area[q].sum() for q in big]))
        subs = big + list(parts[1:])
        if tiny:
            thin_subs = [_thin(points[q], cfg.split_voxel) for q in subs]
            merged = [[q] for q in subs]
            for q in pieces:
                if len(q) >= cfg.min_points and area[q].sum() >= cfg.min_object_area:
                    continue
                t = _thin(points[q], cfg.split_voxel)
                if robot is not None and robot.within(t, cfg.attach_margin):
                    continue
                merged[int(np.argmin([_closest(t, b)[0] for b in thin_subs]))].append(q)
            subs = [np.concatenate(m) for m in merged]
        def held(q: np.ndarray) -> bool:
            return robot is not None and robot.within(_thin(points[q], cfg.split_voxel), cfg.attach_margin)

        candidate = [k != main and compact(q) and (view.supported(points[q], robot) or held(q))
                     for k, q in enumerate(subs)]
        if not any(candidate):
            return np.concatenate(subs), []
        thin = [_thin(points[q], cfg.split_voxel) for q in subs]
        reached = [k for k in range(len(subs)) if not candidate[k]]
        pending = [k for k in range(len(subs)) if candidate[k]]
        grew = True
        while pending and grew:
            grew = False
            for k in list(pending):
                if any(view.may_connect(*_closest(thin[k], thin[r])[1:]) for r in reached):
                    reached.append(k)
                    pending.remove(k)
                    grew = True
        return np.concatenate([subs[k] for k in reached]), [subs[k] for k in pending]

    def _zone(self, p: np.ndarray) -> str:
        """The first zone (in the order given: the most protected first) that holds at least
        ``zone_min_fraction`` of a person's points ('' if none): a person partly inside is inside,
        and two people standing close together, seen as one, are where the nearer one is."""
        for name, box in self.zones.items():
            if box.contains(p).mean() >= self.config.zone_min_fraction:
                return name
        return ""

    def _distance(self, p: np.ndarray, robot: RobotGeometry | None,
                  thinned: bool = False) -> tuple[float, str]:
        """(percentile distance of the points to the robot, the nearest geom's name); `thinned`:
        `p` are already the centroids of ``distance_voxel``."""
        if robot is None or len(robot.types) == 0:
            return math.inf, ""
        p = np.atleast_2d(p)
        dist, geom = robot.low_percentile(p if thinned else _thin(p, self.config.distance_voxel),
                                          self.config.distance_percentile)
        return dist, robot.names[geom] if geom < len(robot.names) else str(geom)

    def _occluded_distance(self, p: np.ndarray, camera: np.ndarray, robot: RobotGeometry | None,
                           thinned: bool = False) -> float:
        """The distance to the robot if up to hidden_depth of body lay behind each point seen
        (`thinned`: as `_distance`)."""
        if robot is None or len(robot.types) == 0:
            return math.inf
        p = np.atleast_2d(p)
        p = p if thinned else _thin(p, self.config.distance_voxel)
        ray = p - camera
        ray /= np.linalg.norm(ray, axis=1, keepdims=True)
        steps = np.linspace(0.0, self.config.hidden_depth, 4)
        behind = (p[None, :, :] + steps[:, None, None] * ray[None, :, :]).reshape(-1, 3)
        return robot.low_percentile(behind, self.config.distance_percentile, len(steps))[0]

    def _track(self, found: list, stamp: float) -> list[PersonEvidence]:
        cfg = self.config
        pairs = sorted(((_gap(c[1], t.predict(stamp)), i, j)
                        for i, c in enumerate(found) for j, t in enumerate(self._tracks)))
        match: dict[int, int] = {}
        used: set[int] = set()
        for gap, i, j in pairs:
            if gap <= cfg.track_gate and i not in match and j not in used:
                match[i] = j
                used.add(j)
        out = []
        for i, (zone, centre, size, top, a, n, dist, geom, hidden, whole) in enumerate(found):
            if i in match:
                track = self._tracks[match[i]]
                dt = stamp - track.stamp
                velocity = (centre - track.position) / dt if dt > 0 else np.zeros(3)
                track.position, track.stamp, track.velocity = centre, stamp, velocity
            else:
                track = _Track(self._next_id, centre, stamp)
                self._next_id += 1
                self._tracks.append(track)
                velocity = np.zeros(3)
            if whole:
                track.whole_stamp = stamp
            out.append(PersonEvidence(track.track_id, zone, tuple(map(float, centre)),
                                      tuple(map(float, size)), top, a, n,
                                      tuple(map(float, velocity)), dist, geom, hidden))
        return out

    def reset_tracks(self) -> None:
        self._tracks.clear()


def _voxel_index(points: np.ndarray, voxel: float) -> np.ndarray:
    """The index (0, 1, ...) of each point's occupied voxel of size `voxel`, the voxels in the
    order of their keys (as ``np.unique`` numbers them)."""
    cells = np.floor(points / voxel).astype(np.int64)
    cells -= cells.min(axis=0)
    span = cells.max(axis=0) + 1
    key = (cells[:, 0] * span[1] + cells[:, 1]) * span[2] + cells[:, 2]
    return _rank_keys(key, int(span[0] * span[1] * span[2]))


def _rank_keys(key: np.ndarray, n_keys: int) -> np.ndarray:
    """The rank of each key among the distinct keys (``np.unique(key, return_inverse=True)[1]``),
    keys in 0 .. `n_keys` - 1: counted on a grid of them where that is small, sorted otherwise."""
    if n_keys <= 4 * len(key) + (1 << 16):
        occupied = np.bincount(key, minlength=n_keys) > 0
        return (np.cumsum(occupied) - 1)[key]
    return np.unique(key, return_inverse=True)[1].reshape(-1)


def _thin(points: np.ndarray, voxel: float) -> np.ndarray:
    """The centroids of the points in each occupied voxel (fewer points, less noise)."""
    if voxel <= 0 or len(points) == 0:
        return points
    inverse = _voxel_index(points, voxel)
    counts = np.bincount(inverse)
    sums = np.stack([np.bincount(inverse, weights=points[:, i]) for i in range(3)], axis=1)
    return sums / counts[:, None]


def _closest(a: np.ndarray, b: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """(distance, point of `a`, point of `b`) of the closest pair between two point sets."""
    from scipy.spatial import cKDTree

    d, j = cKDTree(b).query(a)
    i = int(np.argmin(d))
    return float(d[i]), a[i], b[int(j[i])]


class _View:
    """What one camera saw, for asking whether the space between two points is seen free."""

    def __init__(self, z: np.ndarray, k: Intrinsics, position: np.ndarray, rotation: np.ndarray,
                 config: DepthIntrusionConfig, background: np.ndarray | None = None) -> None:
        self.z, self.k, self.position, self.rotation, self.config = z, k, position, rotation, config
        self.background = background
        self._smoothed = None
        self._heights = None

    def supported(self, p: np.ndarray, robot: RobotGeometry | None) -> bool:
        """Whether the lowest of points `p` rest on a surface of the background at least
        ``support_min_height`` high (a bench, a table, a shelf; not the floor, not the robot):
        for at least half of them, the background's highest surface in their ``split_voxel``
        cell lies from the foreground gap (points nearer the surface than that are not
        foreground) plus ``support_gap`` below to 2 cm above them; for points the camera looks
        down on (``support_overhead_tilt_deg``), at least ``support_overhead_gap`` below."""
        cfg = self.config
        if self.background is None or len(p) == 0:
            return False
        if self._heights is None:
            # a surface lower than support_min_height never holds an object: left out
            self._heights = _surface_heights(self.background, self.k, self.position, self.rotation,
                                             cfg.split_voxel, cfg.support_min_height)
        low = p[p[:, 2] <= np.min(p[:, 2]) + 0.03]
        under = _highest_under(self._heights, np.floor(low[:, :2] / cfg.split_voxel).astype(np.int64))
        # nearer to the surface than the foreground gap, an object's points are not foreground
        ray = low - self.position
        rng = np.linalg.norm(ray, axis=1)
        gap = cfg.support_gap + np.maximum(cfg.foreground_sigmas * cfg.sigma(rng), cfg.foreground_margin)
        down = -ray[:, 2] >= rng * math.cos(math.radians(cfg.support_overhead_tilt_deg))
        gap = np.where(down, np.maximum(gap, cfg.support_overhead_gap), gap)  # seen from above
        rests = (under >= cfg.support_min_height) & (under >= low[:, 2] - gap) & (under <= low[:, 2] + 0.02)
        if rests.mean() < 0.5:
            return False
        if robot is not None and len(robot.types):
            surface = np.column_stack([low[rests, :2], under[rests]])
            if float(np.median(robot.distances(surface))) < 0.03:
                return False  # it rests on the robot (or is the robot's sliver)
        return True

    def smoothed(self) -> tuple[np.ndarray, np.ndarray]:
        """The mean valid depth of each pixel's neighbourhood (``smoothing_px``) and how many
        valid pixels it has."""
        if self._smoothed is None:
            import cv2

            valid = np.isfinite(self.z)
            r = self.config.smoothing_px
            size = (2 * r + 1, 2 * r + 1)
            sums = cv2.blur(np.where(valid, self.z, 0.0), size, borderType=cv2.BORDER_CONSTANT)
            counts = cv2.blur(valid.astype(np.float64), size, borderType=cv2.BORDER_CONSTANT) * size[0] * size[1]
            with np.errstate(invalid="ignore", divide="ignore"):
                self._smoothed = (np.where(counts > 0.5, sums * size[0] * size[1] / counts, np.nan), counts)
        return self._smoothed

    def may_connect(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight line from world point `a` to `b` may hold a body the camera does
        not see: False only where, at some point of the line, the camera clearly sees beyond it
        (the mean valid depth around that pixel farther than the point by more than the
        foreground margin and three times its noise). Pixels with no return and parts of the
        line outside the image or hidden behind something nearer are unknown: they may
        connect."""
        cfg, k = self.config, self.k
        length = float(np.linalg.norm(b - a))
        n = int(min(64, max(3, math.ceil(length / 0.02))))
        t = np.linspace(0.0, 1.0, n + 2)[1:-1, None]
        optical = (a + t * (b - a) - self.position) @ self.rotation
        d = optical[:, 2]
        ok = d > 0
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.rint(k.fx * optical[:, 0] / d + k.cx)
            v = np.rint(k.fy * optical[:, 1] / d + k.cy)
        ok &= (u >= 0) & (u < k.width) & (v >= 0) & (v < k.height)
        if not ok.any():
            return True
        mean, counts = self.smoothed()
        rows, cols = v[ok].astype(int), u[ok].astype(int)
        seen, n_seen = mean[rows, cols], counts[rows, cols]
        with np.errstate(invalid="ignore", divide="ignore"):
            gap = np.maximum(cfg.foreground_sigmas * cfg.sigma(d[ok]) / np.sqrt(np.maximum(n_seen, 1.0)),
                             cfg.foreground_margin)
            free = (n_seen >= 3) & np.isfinite(seen) & (seen > d[ok] + gap)
        return not bool(np.any(free))


def _surface_heights(background: np.ndarray, k: Intrinsics, position: np.ndarray,
                     rotation: np.ndarray, cell: float, min_height: float = -np.inf) -> tuple:
    """The background's highest surface in each `cell` x `cell` column of the world that has
    one at least `min_height` high: (the columns' origin, their span, each such column's key,
    sorted, and its height). Lower surfaces are left out (they hold nothing)."""
    bg = np.where(np.isfinite(background), background, np.nan)
    v, u = np.nonzero(np.isfinite(bg) & (bg > 0))
    d = bg[v, u]
    optical = np.stack([(u - k.cx) / k.fx * d, (v - k.cy) / k.fy * d, d], axis=1)
    world = position + optical @ rotation.T
    world = world[world[:, 2] >= min_height]
    if len(world) == 0:
        return np.zeros(2, dtype=np.int64), np.ones(2, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros(0)
    cells = np.floor(world[:, :2] / cell).astype(np.int64)
    origin = cells.min(axis=0)
    cells -= origin
    span = cells.max(axis=0) + 1
    key = cells[:, 0] * span[1] + cells[:, 1]
    n_keys = int(span[0] * span[1])
    if n_keys <= 4 * len(key) + (1 << 16):  # a grid of the columns
        highest = np.full(n_keys, -np.inf)
        np.maximum.at(highest, key, world[:, 2])
        keys = np.flatnonzero(highest > -np.inf)
        return origin, span, keys, highest[keys]
    order = np.argsort(key, kind="stable")
    key, height = key[order], world[order, 2]
    first = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    return origin, span, key[first], np.maximum.reduceat(height, first)


def _highest_under(heights: tuple, wanted: np.ndarray) -> np.ndarray:
    """The height of the background's highest surface in each of the columns `wanted` (N, 2;
    -inf where the background has none): a look-up in `_surface_heights`."""
    origin, span, keys, tops = heights
    if len(keys) == 0:
        return np.full(len(wanted), -np.inf)
    c = wanted - origin
    key = c[:, 0] * span[1] + c[:, 1]
    at = np.minimum(np.searchsorted(keys, key), len(keys) - 1)
    found = np.all((c >= 0) & (c < span), axis=1) & (keys[at] == key)
    return np.where(found, tops[at], -np.inf)

def _clusters(points: np.ndarray, voxel: float) -> list[np.ndarray]:
    """Indices of the points of each 26-connected component of their occupied voxels."""
    if len(points) == 0:
        return []
    from scipy import ndimage

    cells = np.floor(points / voxel).astype(np.int64)
    cells -= cells.min(axis=0)
    grid = np.zeros(tuple(cells.max(axis=0) + 1), dtype=bool)
    grid[tuple(cells.T)] = True
    labels, n = ndimage.label(grid, structure=np.ones((3, 3, 3), dtype=bool))
    point_label = labels[tuple(cells.T)]
    order = np.argsort(point_label, kind="stable")
    bounds = np.searchsorted(point_label[order], np.arange(1, n + 2))
    return [order[bounds[i]:bounds[i + 1]] for i in range(n) if bounds[i + 1] > bounds[i]]


def decode_depth_image(data: bytes, encoding: str, width: int, height: int, step: int,
                       is_bigendian: bool) -> np.ndarray:
    """The pixels of a ``sensor_msgs/Image`` depth message as an H x W array of its encoding's
    type (32FC1: float32 metres, 16UC1: uint16 millimetres); ValueError naming what is wrong."""
    if encoding not in DEPTH_ENCODINGS:
        raise ValueError(f"depth image encoding {encoding!r} is not a depth encoding "
                         f"(expected one of {', '.join(DEPTH_ENCODINGS)})")
    dtype = np.dtype(np.float32 if encoding == "32FC1" else np.uint16).newbyteorder(">" if is_bigendian else "<")
    row = width * dtype.itemsize
    if width <= 0 or height <= 0 or step < row or len(data) < step * height:
        raise ValueError(f"depth image of {width} x {height} px, step {step}, has {len(data)} bytes "
                         f"(needs step >= {row} and {step * height} bytes)")
    rows = np.frombuffer(bytes(data), dtype=np.uint8, count=step * height).reshape(height, step)
    return rows[:, :row].copy().view(dtype).reshape(height, width).astype(dtype.newbyteorder("="))


@dataclass(frozen=True)
class DepthSetup:
    """One robot's depth intrusion set-up, as a ``config/depth_<environment>.yaml`` gives it."""

    self_model: str
    robot_bodies: tuple[str, ...]
    cameras: tuple[str, ...]
    zones: dict
    swept_volume: tuple[Box, ...]
    people_prefixes: tuple[str, ...] = ()
    keyframe: str = ""
    config: DepthIntrusionConfig = field(default_factory=DepthIntrusionConfig)

    @classmethod
    def load(cls, path: str | Path) -> "DepthSetup":
        """Read a depth configuration file; ValueError naming the file and what is wrong."""
        import yaml

        try:
            doc = yaml.safe_load(Path(path).read_text())
            zones = {str(name): Box(tuple(z["lo"]), tuple(z["hi"])) for name, z in doc["zones"].items()}
            swept = tuple(Box(tuple(b["lo"]), tuple(b["hi"])) for b in doc.get("swept_volume", ()))
            setup = cls(str(doc["self_model"]), tuple(doc["robot_bodies"]), tuple(doc["cameras"]),
                        zones, swept, tuple(doc.get("people_prefixes", ())), str(doc.get("keyframe", "")))
        except (OSError, KeyError, TypeError, ValueError, AttributeError, yaml.YAMLError) as e:
            raise ValueError(f"depth configuration {path}: {type(e).__name__}: {e}") from None
        if not setup.zones or not setup.cameras or not setup.robot_bodies:
            raise ValueError(f"depth configuration {path}: needs zones, cameras and robot_bodies")
        return setup

    def scene(self) -> "MjcfScene":
        """The background and self model of this set-up (loads the MJCF)."""
        return MjcfScene(self.self_model, self.robot_bodies, self.people_prefixes, self.keyframe)

    def detectors(self) -> dict[str, DepthIntrusionDetector]:
        """One detector per camera (each keeps its own tracks)."""
        return {c: DepthIntrusionDetector(self.zones, self.swept_volume, self.config) for c in self.cameras}


class MjcfScene:
    """The expected depth of a scene's static parts and its robot, from the scene's MJCF.

    Loads the model once (a file or ``package://``), hides the people (bodies whose names start
    with one of `people_prefixes`, moved to a geom group no camera renders), moves the robot's
    hinge and slide joints to measured positions (``set_joints``) and renders the depth a camera
    of the model would see now: the background the detector subtracts. It also gives that
    camera's pose and the robot's collision geoms (``robot_geometry``) for the distances.
    Objects that have moved from where the file puts them (a carried or fallen sample) are not
    in the background: they show as unknown objects.
    """

    HIDDEN_GROUP = 5
    #: a camera's background is rendered again only once a joint has moved more than this
    #: (rad or m) since its last render; 1e-4 rad moves a point 1.5 m out by 0.15 mm, far below
    #: the foreground margin (``DepthIntrusionConfig.foreground_margin``)
    REUSE_TOLERANCE = 1e-4

    def __init__(self, model_path: str | Path, robot_bodies: Sequence[str],
                 people_prefixes: Sequence[str] = (), keyframe: str = "") -> None:
        """`keyframe`: the model's keyframe whose object poses the background shows (the
        scene's start state); '' keeps the poses the file's bodies have."""
        import mujoco

        from safety_common.paths import load_mjcf

        self._mujoco = mujoco
        self.model = load_mjcf(model_path, "depth background model")
        self.data = mujoco.MjData(self.model)
        m = self.model
        try:
            roots = {m.body(name).id for name in robot_bodies}
        except KeyError as e:
            raise ValueError(f"depth background model {model_path}: {e.args[0]}") from None
        if not roots:
            raise ValueError(f"depth background model {model_path}: no robot bodies named")
        robot = set()
        for body in range(m.nbody):
            b = body
            while b > 0 and b not in roots:
                b = int(m.body_parentid[b])
            if b in roots:
                robot.add(body)
        in_robot = np.isin(m.geom_bodyid, sorted(robot))
        self.robot_geoms = np.flatnonzero(in_robot & (m.geom_contype != 0))
        body_names = [m.body(b).name for b in range(m.nbody)]
        prefixes = tuple(people_prefixes)
        self.people_geoms = np.array([g for g in range(m.ngeom) if prefixes
                                      and body_names[m.geom_bodyid[g]].startswith(prefixes)], dtype=int)
        m.geom_group[self.people_geoms] = self.HIDDEN_GROUP
        self._option = mujoco.MjvOption()
        self._option.geomgroup[self.HIDDEN_GROUP] = 0
        self._qpos_of = robot_joint_addresses(m, robot)
        # joints an equality ties to another (Valkyrie's neck follows the waist, a finger mirrors
        # its twin): joint states do not carry them, the coupling gives them
        self._coupled = [(int(m.jnt_qposadr[m.eq_obj1id[e]]), int(m.eq_obj2id[e]), m.eq_data[e, :5].copy())
                         for e in range(m.neq)
                         if int(m.eq_type[e]) == int(mujoco.mjtEq.mjEQ_JOINT)
                         and int(m.eq_objtype[e]) in (int(mujoco.mjtObj.mjOBJ_JOINT), 0)]
        self._coupled = [(adr, -1 if j2 < 0 else int(m.jnt_qposadr[j2]), c) for adr, j2, c in self._coupled]
        self._renderer = None
        self._rendered: dict[str, tuple[np.ndarray, Intrinsics, np.ndarray]] = {}
        self._geometry: tuple[np.ndarray, RobotGeometry] | None = None
        self._geom_names = tuple(m.geom(int(i)).name for i in self.robot_geoms)
        if keyframe:
            try:
                mujoco.mj_resetDataKeyframe(m, self.data, m.key(keyframe).id)
            except KeyError:
                raise ValueError(f"depth background model {model_path}: no keyframe {keyframe!r}") from None
        self._apply_couplings()
        mujoco.mj_kinematics(m, self.data)
        mujoco.mj_camlight(m, self.data)

    def _apply_couplings(self) -> None:
        q, q0 = self.data.qpos, self.model.qpos0
        for adr, adr2, c in self._coupled:
            x = 0.0 if adr2 < 0 else float(q[adr2] - q0[adr2])
            q[adr] = q0[adr] + c[0] + c[1] * x + c[2] * x ** 2 + c[3] * x ** 3 + c[4] * x ** 4

    def set_joints(self, names: Sequence[str], positions: Sequence[float]) -> int:
        """Move the robot's joints to a joint state's positions; return how many were known."""
        known = write_joint_positions(self.data.qpos, self._qpos_of, names, positions)
        if known:
            self._apply_couplings()
            self._mujoco.mj_kinematics(self.model, self.data)
            self._mujoco.mj_camlight(self.model, self.data)
        return known

    def camera_pose(self, camera: str) -> tuple[np.ndarray, np.ndarray]:
        """World position and world-from-optical rotation of a camera of the model, now."""
        cam = self._camera(camera)
        xmat = self.data.cam_xmat[cam].reshape(3, 3)
        return self.data.cam_xpos[cam].copy(), xmat @ np.diag([1.0, -1.0, -1.0])

    def _unmoved(self, qpos: np.ndarray) -> bool:
        """Whether no joint has moved more than ``REUSE_TOLERANCE`` since `qpos`."""
        return bool(np.max(np.abs(self.data.qpos - qpos), initial=0.0) <= self.REUSE_TOLERANCE)

    def robot_geometry(self) -> RobotGeometry:
        """The robot's collision geoms now (the last one built while the joints stay put)."""
        if self._geometry is not None and self._unmoved(self._geometry[0]):
            return self._geometry[1]
        m, d, g = self.model, self.data, self.robot_geoms
        geometry = RobotGeometry(m.geom_type[g].copy(), m.geom_size[g].copy(), d.geom_xpos[g].copy(),
                                 d.geom_xmat[g].reshape(-1, 3, 3).copy(), self._geom_names)
        self._geometry = (self.data.qpos.copy(), geometry)
        return geometry

    def background(self, camera: str) -> Background:
        """A background callable for the detector: the depth `camera` sees now, at the frame's
        intrinsics (which must be this camera's: same vertical field of view)."""

        def render(position: np.ndarray, rotation: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
            return self.render_depth(camera, intrinsics)

        return render

    def render_depth(self, camera: str, intrinsics: Intrinsics) -> np.ndarray:
        """The depth `camera` sees now (metres, H x W); the last render of it while no joint has
        moved more than ``REUSE_TOLERANCE`` and the intrinsics are the same."""
        cached = self._rendered.get(camera)
        if cached is not None and cached[1] == intrinsics and self._unmoved(cached[0]):
            return cached[2].copy()
        depth = self._render(camera, intrinsics)
        self._rendered[camera] = (self.data.qpos.copy(), intrinsics, depth.copy())
        return depth

    def _render(self, camera: str, intrinsics: Intrinsics) -> np.ndarray:
        mujoco = self._mujoco
        cam = self._camera(camera)
        fovy = math.degrees(2 * math.atan(0.5 * intrinsics.height / intrinsics.fy))
        if abs(fovy - float(self.model.cam_fovy[cam])) > 0.5:
            raise ValueError(f"camera_info's vertical field of view {fovy:.1f} deg is not "
                             f"{camera}'s {float(self.model.cam_fovy[cam]):.1f} deg in the model")
        r = self._renderer
        if r is None or (r.width, r.height) != (intrinsics.width, intrinsics.height):
            if r is not None:
                r.close()
            m = self.model
            m.vis.global_.offwidth = max(m.vis.global_.offwidth, intrinsics.width)
            m.vis.global_.offheight = max(m.vis.global_.offheight, intrinsics.height)
            r = self._renderer = mujoco.Renderer(m, intrinsics.height, intrinsics.width)
            r.enable_depth_rendering()
        r.update_scene(self.data, camera=cam, scene_option=self._option)
        return r.render().astype(np.float64)

    def _camera(self, camera: str) -> int:
        try:
            return self.model.camera(camera).id
        except KeyError:
            raise ValueError(f"depth background model has no camera {camera!r}") from None

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
