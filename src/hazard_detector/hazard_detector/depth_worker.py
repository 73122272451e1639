"""Depth intrusion off the colour frame's critical path: person evidence of any colour.

The colour detectors key on what people wear; the depth intrusion core
(`depth_intrusion.DepthIntrusionDetector`) does not. It costs 3-19 ms to render a camera's
background and 16-73 ms to assess a frame on two shared cores, more than a 30 Hz colour frame
may wait, so a worker thread runs it (as `async_yolo` runs YOLO): the node hands each depth
frame to `DepthWorker.submit`, which keeps only the newest frame of each camera, and joins the
newest finished result of every camera to each colour assessment (`join_depth`).

Threading: MuJoCo's GL context belongs to the thread that made it, so the worker alone renders
the backgrounds and touches the scene; joint states are handed over (`set_joints`) and applied
by the worker before each frame. Every other method only swaps results under a lock.

Temporal confirmation: each camera has its own k-of-n hysteresis filter
(`temporal_filter.HysteresisFilter`, the colour detector's window, k_on and k_off), updated once
per assessed depth frame. One noisy depth frame therefore raises nothing, and a person is
confirmed after k_on depth frames, as the colour path confirms after k_on colour frames.

Health: a camera whose depth is expected but has no result yet, whose newest result is more than
`max_age` from the colour frame's stamp (a stalled or late stream, a worker behind, or depth and
colour stamps drifting apart), or whose newest frame could not be used (wrong encoding, size or
CameraInfo, too many invalid pixels) makes the joined assessment STATUS_ERROR with the reason:
without depth, a person not wearing the configured colours cannot be ruled out, so the robot
holds (the mitigator holds on ERROR).
"""
from __future__ import annotations

import math
import os
import threading
import time
from dataclasses import dataclass, field, replace
from typing import Callable, Mapping, Protocol, Sequence

import numpy as np

from hazard_detector.depth_intrusion import (DepthAssessment, DepthIntrusionDetector, Intrinsics,
                                             ObjectEvidence, PersonEvidence)
from hazard_detector.detector import STATUS_ERROR, Assessment, DetectedHazard
from hazard_detector.temporal_filter import HysteresisFilter

#: the worker's niceness above the node's. Unlike YOLO's (best effort, +5) it is 0: depth is
#: the only evidence of a person who does not wear the configured colours, and a result that
#: comes too late makes the assessment ERROR, so a starved worker would hold the robot
WORKER_NICENESS = 0

SOURCE_DEPTH = 'depth'
#: a person-sized depth cluster in the zone is taken as certain: the core gives no score
PERSON_CONFIDENCE = 1.0
OBJECT_CONFIDENCE = 1.0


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


@dataclass(frozen=True)
class DepthRules:
    """Which depth evidence is which hazard of the environment's table."""

    #: a person in this zone is evidence of `person_hazard`; in any other zone they are reported
    #: (`DepthResult.persons`, the node's log) but raise nothing
    person_zone: str = 'workspace'
    person_hazard: str = 'human_enters_workspace'
    #: an unknown object in the swept volume is evidence of this hazard ('' : reported only)
    object_hazard: str = ''

    def evidence(self, assessment: DepthAssessment) -> dict[str, float]:
        """Return this frame's raw evidence, hazard -> confidence."""
        out: dict[str, float] = {}
        if any(p.zone == self.person_zone for p in assessment.persons):
            out[self.person_hazard] = PERSON_CONFIDENCE
        if self.object_hazard and assessment.objects:
            out[self.object_hazard] = OBJECT_CONFIDENCE
        return out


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
    `detectors` maps each camera to its own `DepthIntrusionDetector`.
    """

    def __init__(self, scene_factory: Callable[[], DepthScene],
                 detectors: Mapping[str, DepthIntrusionDetector], rules: DepthRules,
                 window: int = 3, k_on: int = 2, k_off: int = 0, name: str = 'depth_worker'):
        if not detectors:
            raise ValueError('the depth worker needs at least one camera')
        self.cameras = tuple(detectors)
        self.rules = rules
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
        self._ready.set()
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
                results = []
                if joints is not None and self._scene is not None:
                    try:
                        self._scene.set_joints(*joints)
                    except Exception:  # noqa: BLE001 - the frames then say what failed
                        pass
                for frame in frames:
                    results.append(self._assess(frame, filters[frame.camera]))
                with self._lock:
                    for r in results:
                        self._latest[r.camera] = r
                    self.frames_done += len(results)
                    self._busy = False
                    self._lock.notify_all()
        finally:
            close = getattr(self._scene, 'close', None)
            if close is not None:
                close()  # the GL context goes with the thread that made it

    def _assess(self, frame: DepthFrame, confirm: HysteresisFilter) -> DepthResult:
        start = time.perf_counter()
        reason = frame.problem
        if not reason and self._scene is None:
            reason = self._scene_error
        if not reason and frame.intrinsics is None:
            reason = 'no depth camera_info received yet'
        assessment = None
        if not reason:
            try:
                scene = self._scene
                position, rotation = scene.camera_pose(frame.camera)
                assessment = self._detectors[frame.camera].assess(
                    frame.depth, frame.encoding, frame.intrinsics, position, rotation, frame.stamp,
                    scene.background(frame.camera), scene.robot_geometry())
                reason = assessment.reason
            except Exception as e:  # noqa: BLE001 - a failed frame is reported, never fatal
                reason = f'depth intrusion failed: {e!r}'
        seconds = time.perf_counter() - start
        if reason:
            confirm.reset()
            self._detectors[frame.camera].reset_tracks()
            invalid = assessment.invalid_fraction if assessment is not None else 0.0
            return DepthResult(frame.camera, frame.stamp, reason, invalid_fraction=invalid,
                               seconds=seconds)
        confirmed = confirm.update(self.rules.evidence(assessment))
        return DepthResult(frame.camera, frame.stamp, '', dict(confirmed), assessment.persons,
                           assessment.objects, assessment.invalid_fraction, seconds)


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


def join_depth(stamp: float, main: Assessment, results: Mapping[str, DepthResult | None],
               max_age: float, hazard_table: Callable[[str], DetectedHazard]) -> Assessment:
    """Return `main` (the colour assessment of the frame at `stamp`) with depth joined.

    A hazard a camera's depth confirms is present: it joins the colour hazards (source
    'depth@<camera>'), or raises the confidence of the colour hazard of the same name, whose
    source then names the depth camera too. `hazard_table(name)` gives the hazard's table
    values. A camera whose depth cannot join (`depth_problem`) makes the assessment ERROR with
    the reason; the hazards of the cameras that can still join, so that the array names a
    person one camera sees while another is late. `main` in ERROR keeps its own reason first.
    """
    problems, usable = [], []
    for camera, result in results.items():
        problem = depth_problem(camera, result, stamp, max_age)
        if problem:
            problems.append(problem)
        else:
            usable.append(result)
    hazards = {h.name: h for h in main.hazards}
    for result in usable:
        for name, confidence in result.confirmed.items():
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
