"""Depth intrusion off the colour frame's critical path: person evidence of any colour.

The colour detectors key on what people wear; the depth intrusion core
(`depth_intrusion.DepthIntrusionDetector`) does not. It costs 3-19 ms to render a camera's
background and 16-73 ms to assess a frame on two shared cores, more than a 30 Hz colour frame
may wait, so a worker thread runs it (as `async_yolo` runs YOLO): the node hands each depth
frame to `DepthWorker.submit`, which keeps only the newest frame of each camera, and joins the
newest finished result of every camera to each colour assessment (`join_depth`).

Threading: MuJoCo's GL context belongs to the thread that made it, so the worker alone renders
the backgrounds and touches the scene; joint states are handed over (`set_joints`) and applied
by the worker before each frame. Every other method only swaps results under a lock. With more
than one camera, the worker renders the cameras' backgrounds one after another and hands each
frame to a pool of `parallel` threads as soon as its background is there, so a camera's frame is
assessed while the next background renders (NumPy, OpenCV and SciPy release the GIL in their
loops); each camera has its own detector and filter, and an assessment reads only the copies
`_prepare` made (the background, the camera pose, the robot geometry), never the scene.

Temporal confirmation: each camera has its own k-of-n hysteresis filter
(`temporal_filter.HysteresisFilter`, the colour detector's window, k_on and k_off), updated once
per assessed depth frame. One noisy depth frame therefore raises nothing, and a person is
confirmed after k_on depth frames, as the colour path confirms after k_on colour frames. A
frame's person in the zone whom a fresh overhead camera places outside it
(`placed_outside_from_overhead`) is no evidence for the filter: the frames the overhead view
overrules must not keep the hazard on through the filter's hold once the camera itself places
the person outside (the hand-off receiver who reached in for two frames).

Health: a camera whose depth is expected but has no result yet, whose newest result is more than
`max_age` from the colour frame's stamp (a stalled or late stream, a worker behind, or depth and
colour stamps drifting apart), or whose newest frame could not be used (wrong encoding, size or
CameraInfo, too many invalid pixels) makes the joined assessment STATUS_ERROR with the reason:
without depth, a person not wearing the configured colours cannot be ruled out, so the robot
holds (the mitigator holds on ERROR).

Per-object fusion: the colour path keys on what people wear, so orange or skin-toned things
(a part on the bench, a cup, a boot) look like a person to it; depth does not care about colour
but sees a person's shape and where they are. While a view's own depth camera is healthy, a
person the colour path of that view raises (colour blob, YOLO box or both) joins only when a
depth cluster of a person's size in the person zone lies at the same place in that view's
image: the worker projects each such cluster of the frame into the camera's image
(`DepthResult.confirm_boxes`), and `join_depth` keeps a view's colour evidence when enough of
its region lies inside one of them. Such a cluster is a person cluster in the zone, or a part
of one the core could not call a person (a person cut into pieces by the robot's arms in
front of them): an object that reaches a person's height (`PersonShape.min_top`) over a
person's vertical extent (`PersonShape.min_height`), its centre in the zone. The distractors
colour takes for people (a cup, a part on the bench, a box on the floor) are neither. Depth
decides where the person is, colour only what they are; depth's own confirmed person raises
the hazard as before. A view whose depth is missing or unusable (the assessment is then
ERROR) or that has no depth camera keeps its colour evidence unchanged.
"""
from __future__ import annotations

import contextlib
import math
import os
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from typing import Callable, Mapping, Protocol, Sequence

import numpy as np

from hazard_detector.depth_intrusion import (Box, DepthAssessment, DepthIntrusionDetector,
                                             Intrinsics, ObjectEvidence, PersonEvidence,
                                             PersonShape)
from hazard_detector.detector import STATUS_ERROR, Assessment, DetectedHazard
from hazard_detector.temporal_filter import HysteresisFilter
from hazard_detector.views import MAIN_VIEW, ViewEvidence, view_evidence, with_views

#: the worker's niceness above the node's. Unlike YOLO's (best effort, +5) it is 0: depth is
#: the only evidence of a person who does not wear the configured colours, and a result that
#: comes too late makes the assessment ERROR, so a starved worker would hold the robot
WORKER_NICENESS = 0

SOURCE_DEPTH = 'depth'
#: a person-sized depth cluster in the zone is taken as certain: the core gives no score
PERSON_CONFIDENCE = 1.0
OBJECT_CONFIDENCE = 1.0
#: m added around a cluster before it is projected into the image: the core gives the centroid
#: and extent of the points seen, not their box, and the colour region (a YOLO box, a shirt)
#: may reach past the points depth kept (an arm, the head over a table edge)
PERSON_BOX_MARGIN = 0.15
#: share of a colour region that must lie inside a projected person cluster by default
CONFIRM_MIN_OVERLAP = 0.5
#: a camera whose optical axis lies within this angle of straight down looks from overhead
OVERHEAD_MAX_TILT_DEG = 30.0
#: m (horizontally) within which an overhead camera's person is the same person as another
#: camera's: a person's half-width and the front-surface bias of a camera in front of them
SAME_PERSON_RADIUS = 0.5

#: a pixel box in a camera's image: x0, y0, x1, y1
PixelBox = tuple[float, float, float, float]


def one_blas_thread() -> Callable[[], contextlib.AbstractContextManager]:
    """Return a context factory that runs the BLAS libraries on one thread while it is open.

    The core's matrix products are N x 3 by 3 x 3: OpenBLAS splits them over every core and,
    with YOLO and the colour core busy on the same two cores, the threads wait for each other
    (8.8 ms for 76 800 points on two busy cores, 1.7 ms on one thread; the products are the
    same to the bit). Without threadpoolctl (scikit-learn brings it) nothing changes.
    """
    try:
        from threadpoolctl import ThreadpoolController
    except ImportError:
        return contextlib.nullcontext
    controller = ThreadpoolController()
    return lambda: controller.limit(limits=1, user_api='blas')


@dataclass(frozen=True)
class DepthFrame:
    """One depth image handed to the worker, with the CameraInfo that came with it."""

    camera: str
    stamp: float  # s
    depth: np.ndarray | None  # decoded pixels (decode_depth_image), None when it could not be
    encoding: str
    intrinsics: Intrinsics | None
    problem: str = ''  # why the message could not even be decoded ('' when it could)


@dataclass(frozen=True)
class DepthResult:
    """The worker's verdict on one camera's newest assessed depth frame."""

    camera: str
    stamp: float
    reason: str = ''  # '' when the frame was usable
    confirmed: Mapping[str, float] = field(default_factory=dict)  # hazard -> confidence
    persons: tuple[PersonEvidence, ...] = ()
    objects: tuple[ObjectEvidence, ...] = ()
    invalid_fraction: float = 0.0
    seconds: float = 0.0  # wall time the worker spent on the frame
    #: where the clusters that confirm a colour person (`confirming_clusters`) show in the
    #: camera's image
    confirm_boxes: tuple[PixelBox, ...] = ()
    #: where each of them stands: the world (x, y) of its centroid (m)
    confirm_at: tuple[tuple[float, float], ...] = ()
    #: the depth image's size (width, height), which `confirm_boxes` are pixels of
    image_size: tuple[int, int] = (0, 0)
    #: the camera looks down from overhead (`looks_down`): where a person is, it sees their
    #: head and shoulders, straight above their torso
    overhead: bool = False


@dataclass(frozen=True)
class DepthRules:
    """Which depth evidence is which hazard of the environment's table."""

    #: a person in this zone is evidence of `person_hazard`; in any other zone they are reported
    #: (`DepthResult.persons`, the node's log) but raise nothing
    person_zone: str = 'workspace'
    person_hazard: str = 'human_enters_workspace'
    #: an unknown object in the swept volume is evidence of this hazard ('' : reported only)
    object_hazard: str = ''

    def evidence(self, assessment: DepthAssessment | DepthResult) -> dict[str, float]:
        """Return this frame's raw evidence, hazard -> confidence (from its persons and
        objects)."""
        out: dict[str, float] = {}
        if any(p.zone == self.person_zone for p in assessment.persons):
            out[self.person_hazard] = PERSON_CONFIDENCE
        if self.object_hazard and assessment.objects:
            out[self.object_hazard] = OBJECT_CONFIDENCE
        return out


def project_box(lo: Sequence[float], hi: Sequence[float], position: np.ndarray,
                rotation: np.ndarray, k: Intrinsics) -> PixelBox | None:
    """Return the pixel box of the world box `lo`..`hi` in a camera's image (None: not in front).

    `position`, `rotation`: the camera's optical frame in the world (x right, y down, z forward;
    rotation world-from-optical), as the depth core takes them. The box is clipped to the image;
    corners behind the camera are moved to just in front of it, which only widens the box.
    """
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    optical = (corners - np.asarray(position, dtype=float)) @ np.asarray(rotation, dtype=float)
    if not (optical[:, 2] > 0.0).any():
        return None
    z = np.maximum(optical[:, 2], 0.05)
    u = k.cx + k.fx * optical[:, 0] / z
    v = k.cy + k.fy * optical[:, 1] / z
    x0, x1 = max(0.0, float(u.min())), min(float(k.width), float(u.max()))
    y0, y1 = max(0.0, float(v.min())), min(float(k.height), float(v.max()))
    if x0 >= x1 or y0 >= y1:
        return None
    return (x0, y0, x1, y1)


def cluster_box(position: Sequence[float], size: Sequence[float], top: float,
                cam_position: np.ndarray, rotation: np.ndarray, k: Intrinsics,
                margin: float = PERSON_BOX_MARGIN) -> PixelBox | None:
    """Return where a depth cluster shows in the camera's image.

    The core gives a cluster's centroid, extent and top: the box spans the extent on either
    side of the centroid (which lies somewhere inside the points' box) and from `top` down by
    the vertical extent, each widened by `margin` (m).
    """
    c, size = np.asarray(position, dtype=float), np.asarray(size, dtype=float)
    lo = [c[0] - size[0] - margin, c[1] - size[1] - margin, top - size[2] - margin]
    hi = [c[0] + size[0] + margin, c[1] + size[1] + margin, top + margin]
    return project_box(lo, hi, cam_position, rotation, k)


def person_sized_part(o: ObjectEvidence, shape: PersonShape) -> bool:
    """Return whether an object cluster could be part of a standing or crouching person: its top
    at a person's height and its vertical extent a person's (not a cup, a tool or a box)."""
    top = o.position[2] + o.size[2] / 2.0
    return shape.min_top <= top <= shape.max_top and o.size[2] >= shape.min_height


#: a cluster as the core describes it: centroid, extent (m) and top (m)
Cluster = tuple[tuple[float, float, float], tuple[float, float, float], float]


def confirming_clusters(assessment: DepthAssessment, zone: Box | None,
                        shape: PersonShape) -> list[Cluster]:
    """Return (centroid, extent, top) of each cluster of `assessment` that confirms a colour
    person: a person in `zone` (its name is `PersonEvidence.zone`), or an object whose centre is
    in `zone` and that is a person's part by its size (`person_sized_part`). None: no zone."""
    if zone is None:
        return []
    out = []
    for o in assessment.objects:
        if person_sized_part(o, shape) and bool(zone.contains(np.asarray(o.position))[0]):
            out.append((o.position, o.size, o.position[2] + o.size[2] / 2.0))
    return out


def looks_down(rotation: np.ndarray, max_tilt_deg: float = OVERHEAD_MAX_TILT_DEG) -> bool:
    """Return whether a camera (rotation world-from-optical) looks within `max_tilt_deg` of
    straight down."""
    axis = np.asarray(rotation, dtype=float)[:, 2]
    down = float(-axis[2] / max(np.linalg.norm(axis), 1e-12))
    return down >= math.cos(math.radians(max_tilt_deg))


def choose_gl_backend(environ=os.environ) -> str:
    """Set MUJOCO_GL to 'egl' when it is unset and no display is present; return the choice.

    The background is rendered off-screen, and MuJoCo reads MUJOCO_GL when it is first
    imported: unset on a headless robot it would pick GLFW, which cannot render there. The same
    rule as the simulator's (safety_sim.gl), which the on-robot detector does not import.
    """
    if not environ.get('MUJOCO_GL'):
        if environ.get('DISPLAY') or environ.get('WAYLAND_DISPLAY'):
            return 'glfw'
        environ['MUJOCO_GL'] = 'egl'
    return environ['MUJOCO_GL']


class DepthScene(Protocol):
    """What the worker needs of the scene (`depth_intrusion.MjcfScene`)."""

    def set_joints(self, names: Sequence[str], positions: Sequence[float]) -> int: ...

    def camera_pose(self, camera: str) -> tuple[np.ndarray, np.ndarray]: ...

    def background(self, camera: str): ...

    def robot_geometry(self): ...


class DepthWorker:
    """Assess each camera's newest depth frame in a worker thread (see the module docstring).

    `scene_factory` builds the scene in the worker thread (its GL context must be made there);
    `detectors` maps each camera to its own `DepthIntrusionDetector`; `parallel`: at most
    this many cameras' frames are assessed at once (at most one per core).
    """

    def __init__(self, scene_factory: Callable[[], DepthScene],
                 detectors: Mapping[str, DepthIntrusionDetector], rules: DepthRules,
                 window: int = 3, k_on: int = 2, k_off: int = 0, name: str = 'depth_worker',
                 parallel: int = 2, overhead_max_age: float = 0.5):
        if not detectors:
            raise ValueError('the depth worker needs at least one camera')
        self.cameras = tuple(detectors)
        self.rules = rules
        #: s between a frame and the overhead camera's result that may overrule its person
        self.overhead_max_age = overhead_max_age
        self._detectors = dict(detectors)
        self._filters = {c: HysteresisFilter(window, k_on, k_off) for c in self.cameras}
        self._confirm = (window, k_on, k_off)
        self._lock = threading.Condition()
        self._pending: dict[str, DepthFrame] = {}
        self._joints: tuple[tuple[str, ...], tuple[float, ...]] | None = None
        self._latest: dict[str, DepthResult] = {}
        self._busy = False
        self._closed = False
        self._scene_error = ''
        self.frames_done = 0
        self.frames_skipped = 0
        self._ready = threading.Event()
        self._scene_factory = scene_factory
        self._scene: DepthScene | None = None
        #: threads that assess the cameras' frames side by side (1: one after another)
        self._parallel = max(1, min(len(self.cameras), os.cpu_count() or 1, parallel))
        self._thread = threading.Thread(target=self._work, name=name, daemon=True)
        self._thread.start()

    # ------------------------------------------------------------ the node's side
    def wait_ready(self, timeout: float) -> str:
        """Wait for the scene to load; return why it failed ('' when it loaded)."""
        self._ready.wait(timeout)
        if not self._ready.is_set():
            return f'the depth scene did not load within {timeout:g} s'
        return self._scene_error

    @property
    def scene_error(self) -> str:
        return self._scene_error

    def submit(self, frame: DepthFrame) -> None:
        """Hand a camera's depth frame over (it replaces that camera's frame still waiting)."""
        if frame.camera not in self._detectors:
            raise ValueError(f'no depth detector for camera {frame.camera!r}')
        with self._lock:
            if self._closed:
                raise RuntimeError('the depth worker is closed')
            if frame.camera in self._pending:
                self.frames_skipped += 1
            self._pending[frame.camera] = frame
            self._lock.notify_all()

    def set_joints(self, names: Sequence[str], positions: Sequence[float]) -> None:
        """Keep the newest joint state; the worker moves the scene's robot to it."""
        with self._lock:
            self._joints = (tuple(names), tuple(float(q) for q in positions))

    def set_confirmation(self, window: int, k_on: int, k_off: int) -> None:
        """Use a new k-of-n window from the next depth frame on (ValueError if inconsistent)."""
        HysteresisFilter(window, k_on, k_off)
        with self._lock:
            self._confirm = (window, k_on, k_off)
            self._filters = {c: HysteresisFilter(window, k_on, k_off) for c in self.cameras}

    def latest(self, camera: str) -> DepthResult | None:
        with self._lock:
            return self._latest.get(camera)

    def wait_idle(self, timeout: float) -> bool:
        """Wait until every submitted frame is done; return whether that happened in time."""
        with self._lock:
            return self._lock.wait_for(lambda: not self._pending and not self._busy, timeout)

    def close(self, timeout: float = 5.0) -> None:
        """Stop the worker after the frame it is on, and join it."""
        with self._lock:
            self._closed = True
            self._pending.clear()
            self._lock.notify_all()
        self._thread.join(timeout)

    # ------------------------------------------------------------ the worker
    def _work(self) -> None:
        try:  # Linux: a thread's niceness is its own
            tid = threading.get_native_id()
            os.setpriority(os.PRIO_PROCESS, tid, os.getpriority(os.PRIO_PROCESS, tid)
                           + WORKER_NICENESS)
        except (AttributeError, OSError):
            pass
        try:
            self._scene = self._scene_factory()
        except Exception as e:  # noqa: BLE001 - reported on every assessment, never fatal
            self._scene_error = f'depth scene unusable: {e}'
        try:
            blas = one_blas_thread()
        except Exception:  # noqa: BLE001 - the libraries' defaults then stay
            blas = contextlib.nullcontext
        self._ready.set()
        pool = None
        try:
            while True:
                with self._lock:
                    self._lock.wait_for(lambda: self._pending or self._closed)
                    if self._closed:
                        return
                    frames = list(self._pending.values())
                    self._pending.clear()
                    joints, self._joints = self._joints, None
                    filters = self._filters
                    self._busy = True
                if joints is not None and self._scene is not None:
                    try:
                        self._scene.set_joints(*joints)
                    except Exception:  # noqa: BLE001 - the frames then say what failed
                        pass
                with blas():
                    # the GL context's thread renders; each camera's core starts on the pool as
                    # soon as its background is there, while the next one renders
                    if len(frames) > 1 and self._parallel > 1:
                        if pool is None:
                            pool = ThreadPoolExecutor(self._parallel, f'{self._thread.name}_camera')
                        futures = [pool.submit(self._assess, frame, filters[frame.camera],
                                               self._prepare(frame)) for frame in frames]
                        results = [f.result() for f in futures]
                    else:
                        results = [self._assess(frame, filters[frame.camera], self._prepare(frame))
                                   for frame in frames]
                with self._lock:
                    latest = {**self._latest, **{r.camera: r for r in results}}
                    results = [self._with_confirmation(r, filters[r.camera], latest)
                               for r in results]
                    for r in results:
                        self._latest[r.camera] = r
                    self.frames_done += len(results)
                    self._busy = False
                    self._lock.notify_all()
        finally:
            if pool is not None:
                pool.shutdown(wait=True)
            close = getattr(self._scene, 'close', None)
            if close is not None:
                close()  # the GL context goes with the thread that made it

    def _prepare(self, frame: DepthFrame) -> tuple | Exception | None:
        """In the worker thread (the GL context's): what `_assess` needs of the scene for
        `frame`: (seconds, camera position, rotation, background, robot geometry), the error
        that stopped it, or None for a frame that will not be assessed. A background that could
        not be rendered is handed on as a callable that raises the error, so the frame's own
        problems (health, invalid pixels) are still reported first."""
        if frame.problem or self._scene is None or frame.intrinsics is None:
            return None
        start = time.perf_counter()
        try:
            scene = self._scene
            position, rotation = scene.camera_pose(frame.camera)
            background = scene.background(frame.camera)
            if callable(background):
                try:
                    background = background(np.asarray(position, dtype=float),
                                            np.asarray(rotation, dtype=float), frame.intrinsics)
                except Exception as e:  # noqa: BLE001 - raised again where it was before
                    background = _raising(e)
            robot = scene.robot_geometry()
        except Exception as e:  # noqa: BLE001 - reported by _assess
            return e
        return time.perf_counter() - start, position, rotation, background, robot

    def _assess(self, frame: DepthFrame, confirm: HysteresisFilter,
                prepared: tuple | Exception | None = None) -> DepthResult:
        start = time.perf_counter()
        reason = frame.problem
        if not reason and self._scene is None:
            reason = self._scene_error
        if not reason and frame.intrinsics is None:
            reason = 'no depth camera_info received yet'
        assessment, boxes, at, overhead = None, (), (), False
        if not reason:
            try:
                if prepared is None:
                    prepared = self._prepare(frame)
                if isinstance(prepared, Exception):
                    raise prepared
                before, position, rotation, background, robot = prepared
                start -= before
                assessment = self._detectors[frame.camera].assess(
                    frame.depth, frame.encoding, frame.intrinsics, position, rotation, frame.stamp,
                    background, robot)
                reason = assessment.reason
                detector = self._detectors[frame.camera]
                zone = self.rules.person_zone
                clusters = [(p.position, p.size, p.top) for p in assessment.persons
                            if p.zone == zone]
                clusters += confirming_clusters(assessment, detector.zones.get(zone),
                                                detector.config.person)
                projected = [(cluster_box(*c, position, rotation, frame.intrinsics),
                              (float(c[0][0]), float(c[0][1]))) for c in clusters]
                boxes = tuple(b for b, _ in projected if b is not None)
                at = tuple(xy for b, xy in projected if b is not None)
                overhead = looks_down(rotation)
            except Exception as e:  # noqa: BLE001 - a failed frame is reported, never fatal
                reason = f'depth intrusion failed: {e!r}'
        seconds = time.perf_counter() - start
        if reason:
            confirm.reset()
            self._detectors[frame.camera].reset_tracks()
            invalid = assessment.invalid_fraction if assessment is not None else 0.0
            return DepthResult(frame.camera, frame.stamp, reason, invalid_fraction=invalid,
                               seconds=seconds)
        return DepthResult(frame.camera, frame.stamp, '', {}, assessment.persons,
                           assessment.objects, assessment.invalid_fraction, seconds, boxes,
                           at, (frame.intrinsics.width, frame.intrinsics.height), overhead)

    def _with_confirmation(self, result: DepthResult, confirm: HysteresisFilter,
                           latest: Mapping[str, DepthResult]) -> DepthResult:
        """Return `result` with its camera's filter updated by the frame's evidence, less a
        person in the zone whom a fresh overhead camera of `latest` places outside it."""
        if result.reason:
            return result
        evidence = self.rules.evidence(result)
        if self.rules.person_hazard in evidence:
            fresh = {camera: r for camera, r in latest.items()
                     if not depth_problem(camera, r, result.stamp, self.overhead_max_age)}
            if placed_outside_from_overhead(result, fresh, self.rules.person_zone):
                del evidence[self.rules.person_hazard]
        return replace(result, confirmed=dict(confirm.update(evidence)))


def _raising(error: Exception) -> Callable[..., np.ndarray]:
    """A background callable that raises `error`."""
    def render(*_args) -> np.ndarray:
        raise error

    return render


def depth_problem(camera: str, result: DepthResult | None, stamp: float, max_age: float) -> str:
    """Why `camera`'s newest depth result cannot join the colour frame at `stamp` ('' if it can)."""
    if result is None:
        return (f'no depth stream from {camera} (no frame with a camera_info yet): a person of '
                'any colour cannot be ruled out')
    if result.reason:
        return f'depth of {camera} unusable ({result.reason})'
    age = stamp - result.stamp
    if age > max_age:
        return (f'depth of {camera} is {age:.3f} s older than the colour frame (at most '
                f'{max_age:g} s): the depth stream is late or stalled, or its stamps drift from '
                "the colour camera's")
    if age < -max_age:
        return (f'depth of {camera} is {-age:.3f} s newer than the colour frame (at most '
                f'{max_age:g} s): the depth and colour stamps drift apart')
    return ''


def describe_person(camera: str, p: PersonEvidence) -> str:
    """One line on a person the depth camera sees: zone, track and distance to the robot."""
    distance = ('distance to the robot unknown' if not math.isfinite(p.min_distance_to_robot)
                else f'{p.min_distance_to_robot:.2f} m from the robot '
                     f'({p.min_distance_occluded:.2f} m if its near side is hidden)')
    return f'{camera}: person (track {p.track_id}) in the {p.zone} zone, {distance}'


def overlap_of_region(region: Sequence[float], box: PixelBox) -> float:
    """Share of the pixel region (x, y, width, height) that lies inside `box`."""
    x, y, w, h = (float(v) for v in region)
    iw = max(0.0, min(x + w, box[2]) - max(x, box[0]))
    ih = max(0.0, min(y + h, box[3]) - max(y, box[1]))
    return iw * ih / max(w * h, 1e-9)


def confirmed_by_depth(evidence: ViewEvidence, result: DepthResult, min_overlap: float,
                       image_size: tuple[int, int] | None = None,
                       boxes: Sequence[PixelBox] | None = None) -> bool:
    """Return whether a confirming cluster of `result` lies where the view saw `evidence`.

    `image_size`: the view's colour image (width, height) when it differs from the depth
    image's; the depth boxes are then scaled to it (depth registered to colour, as the
    simulator's and an aligned RGB-D driver's are). None: the same pixels. `boxes`: the
    clusters' boxes to test (default: all of `result.confirm_boxes`).
    """
    sx = sy = 1.0
    if image_size and all(result.image_size):
        sx, sy = image_size[0] / result.image_size[0], image_size[1] / result.image_size[1]
    for box in (result.confirm_boxes if boxes is None else boxes):
        scaled = (box[0] * sx, box[1] * sy, box[2] * sx, box[3] * sy)
        if overlap_of_region(evidence.region, scaled) >= min_overlap:
            return True
    return False


def confirm_colour(hazard: DetectedHazard, results: Mapping[str, DepthResult | None],
                   usable: Mapping[str, DepthResult], main_camera: str, min_overlap: float,
                   image_sizes: Mapping[str, tuple[int, int]] | None = None,
                   boxes: Mapping[str, Sequence[PixelBox]] | None = None
                   ) -> DetectedHazard | None:
    """Return the colour person `hazard` with only the views' evidence depth confirms.

    A view's evidence stays when its depth camera (the main camera's: `main_camera`; a second
    view's: the camera of its name) is not among `results` (no depth for that view), cannot
    join (`usable` lacks it: the assessment is ERROR and colour counts as before), or has a
    confirming cluster at the same place (`confirmed_by_depth`; `boxes`: each camera's boxes
    to test, by default its `confirm_boxes`). None when nothing stays.
    """
    kept = []
    for evidence in view_evidence(hazard):
        camera = evidence.view or main_camera
        result = usable.get(camera)
        if camera not in results or result is None or confirmed_by_depth(
                evidence, result, min_overlap, (image_sizes or {}).get(camera),
                None if boxes is None else boxes.get(camera)):
            kept.append(evidence)
    if not kept:
        return None
    if len(kept) == len(view_evidence(hazard)):
        return hazard
    best = max(kept, key=lambda e: e.confidence)
    source = best.source if best.view == MAIN_VIEW else f'{best.source}@{best.view}'
    return with_views(replace(hazard, source=source, confidence=best.confidence,
                              region=best.region), tuple(kept))


def overhead_places_outside(xy: Sequence[float], result: DepthResult,
                            usable: Mapping[str, DepthResult], zone: str,
                            radius: float = SAME_PERSON_RADIUS) -> bool:
    """Return whether a usable overhead camera other than `result`'s sees a person at `xy`
    (within `radius`, horizontally) and places every such person outside `zone`."""
    if result.overhead:
        return False
    same = [q for r in usable.values() if r.overhead and r is not result for q in r.persons
            if math.hypot(q.position[0] - xy[0], q.position[1] - xy[1]) <= radius]
    return bool(same) and all(q.zone != zone for q in same)


def placed_outside_from_overhead(result: DepthResult, usable: Mapping[str, DepthResult],
                                 zone: str, radius: float = SAME_PERSON_RADIUS) -> bool:
    """Return whether an overhead camera places every person `result` has in `zone` outside it.

    A camera in front of a person sees their front and the arm they reach out with, both nearer
    the robot than their torso, so a person whose torso stands just outside the zone and who
    reaches in may have most of their points seen inside it. An overhead camera sees the head
    and shoulders above the torso. When every person `result` places in the zone is seen by a
    usable overhead camera (within `radius`, horizontally) only outside it, the overhead view
    decides (`overhead_places_outside`). A person the overhead cameras do not see stays where
    `result` places them.
    """
    mine = [p for p in result.persons if p.zone == zone]
    return bool(mine) and all(overhead_places_outside(p.position, result, usable, zone, radius)
                              for p in mine)


def join_depth(stamp: float, main: Assessment, results: Mapping[str, DepthResult | None],
               max_age: float, hazard_table: Callable[[str], DetectedHazard],
               person_hazard: str = 'human_enters_workspace', confirm: bool = True,
               min_overlap: float = CONFIRM_MIN_OVERLAP, main_camera: str | None = None,
               image_sizes: Mapping[str, tuple[int, int]] | None = None,
               person_zone: str = 'workspace') -> Assessment:
    """Return `main` (the colour assessment of the frame at `stamp`) with depth joined.

    With `confirm`, unless depth itself confirms `person_hazard`, each view's colour evidence of
    it stays only where that view's depth is healthy and shows a person-sized cluster in
    `person_zone` at the same place, or where the view has no usable depth (`confirm_colour`;
    `main_camera` is the main view's depth camera, by default the first of `results`;
    `image_sizes` the views' colour image sizes where they differ from their depth's). A cluster
    an overhead camera places outside `person_zone` confirms nothing (`overhead_places_outside`).

    A hazard a camera's depth confirms is present, except `person_hazard` from a camera whose
    people in `person_zone` an overhead camera places outside it
    (`placed_outside_from_overhead`): it joins the colour hazards (source 'depth@<camera>'), or
    raises the confidence of the colour hazard of the same name, whose source then names the
    depth camera too. `hazard_table(name)` gives the hazard's table values. A camera whose depth
    cannot join (`depth_problem`) makes the assessment ERROR with the reason; the hazards of the
    cameras that can still join, so that the array names a person one camera sees while another
    is late. `main` in ERROR keeps its own reason first.
    """
    if not 0.0 < min_overlap <= 1.0:
        raise ValueError(f'min_overlap must be in (0, 1], got {min_overlap}')
    problems, usable = [], {}
    for camera, result in results.items():
        problem = depth_problem(camera, result, stamp, max_age)
        if problem:
            problems.append(problem)
        else:
            usable[camera] = result
    if main_camera is None:
        main_camera = next(iter(results), '')
    confirmed = {camera: {name: c for name, c in r.confirmed.items()
                          if name != person_hazard
                          or not placed_outside_from_overhead(r, usable, person_zone)}
                 for camera, r in usable.items()}
    depth_raises = {name for names in confirmed.values() for name in names}
    # the clusters that confirm colour, less those an overhead camera places outside the zone
    boxes = {camera: [b for i, b in enumerate(r.confirm_boxes)
                      if i >= len(r.confirm_at)
                      or not overhead_places_outside(r.confirm_at[i], r, usable, person_zone)]
             for camera, r in usable.items()}
    hazards = {}
    for h in main.hazards:
        if confirm and h.name == person_hazard and h.name not in depth_raises:
            h = confirm_colour(h, results, usable, main_camera, min_overlap, image_sizes, boxes)
            if h is None:
                continue
        hazards[h.name] = h
    for camera, result in usable.items():
        for name, confidence in confirmed[camera].items():
            mine = hazards.get(name)
            if mine is None:
                hazards[name] = replace(hazard_table(name), source=f'{SOURCE_DEPTH}@{result.camera}',
                                        confidence=float(confidence))
            elif SOURCE_DEPTH not in mine.source:
                hazards[name] = replace(mine, source=f'{mine.source}+{SOURCE_DEPTH}@{result.camera}',
                                        confidence=max(mine.confidence, float(confidence)))
    joined = replace(main, hazards=[hazards[n] for n in sorted(hazards)])
    if problems:
        message = '; '.join([main.message] * bool(main.message) + problems)
        joined = replace(joined, status=STATUS_ERROR, message=message)
    return joined
