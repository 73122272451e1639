"""ROS-free MuJoCo core of the household simulation: a Valkyrie-like humanoid hands a tool over.

``HouseholdSim`` loads ``scenes/household.xml`` and has the public API of
:class:`safety_sim.simulation.LunarHabitatSim`: stepping, position-actuator joint targets, joint
and end-effector state, the ``head_camera`` image, a weld-based grasp, the hand-over of the tool to
a person and the evaluation ground truth. It never imports rclpy; ``safety_sim.sim_node`` wraps it
for ROS 2 (``environment:=household``).

The robot stands at the origin facing +x with a table in front (top at z = 0.90 m, x 0.25 ..
0.70, y -0.70 .. 0.70). On it lie a green wrench (the tool), a cup and a cereal box. Two people
share the room, in orange shirts (``appearance`` 'default'), or dressed and sized by the
appearance (``safety_sim.appearance``: 'random' from the seed, or a preset), which may also add
distractor objects; a person's arm and leg pivots follow their stature:

* the *person* (receiver) waits out of sight at ``PERSON_HOME``. Once the robot starts working
  (``ee_site`` more than ``RECEIVER_TRIGGER_DISTANCE`` from where it started) they walk, after a
  seeded reaction delay (0.1 .. 0.4 s), to the hand-off spot across the table (``HANDOFF_SPOT``,
  outside the workspace; 1.3 m, about 1.7 s with the turn) and face the robot. While the robot
  holds the tool within ``REACH_RANGE`` of their right shoulder they reach for its grip; when the
  robot opens its hand with their palm within ``HANDOFF_DISTANCE`` of the grip, the tool is theirs
  (welded to their hand). They hold it for ``HOLD_TIME`` and walk back home with it. If the robot
  opens its hand with nobody's palm there, the tool drops;
* the *passer-by* (``slow_down_passerby`` only) walks along the lane x = ``LANE_X`` (towards -y,
  about 1 m/s) through the workspace and on out of sight; parked out of sight otherwise.

Scenarios (all seeded, deterministic):
    ``safe_handoff``         the receiver comes to the table and takes the tool; nobody enters the
                             workspace: no hazard.
    ``slow_down_passerby``   the passer-by's torso enters the workspace (crosses y = +1.10) at
                             ``person_entry_time`` (seeded: the given value +- 1 s) and leaves it
                             (y = -1.10) about 2.2 s later. The receiver waits until the passer-by
                             is past the table (``passerby.time_at(0.0)``) before coming over.
    ``supervise_collision``  the cereal box stands at a seeded pose in the right arm's swept path
                             from the safe pose to the tool: ``robot_manipulation_object_collision``
                             while any arm geom is within ``COLLISION_MARGIN`` of it (and
                             ``robot_inhand_manipulation_object_collision`` while the held tool is);
                             also from t = 0 until the tool is grasped, while the box stands
                             where it was put (``obstacle_blocks_approach``).

Scenario parameters (keyword arguments; None keeps the seeded draw exactly): ``exact_entry_time``
(the passer-by's torso enters then, no seeded shift), ``person_speed`` (m/s, the passer-by),
``person_lane_x`` (the passer-by's lane, ``LANE_X_RANGE``), ``person_direction`` ('right_to_left',
towards -y as by default, or 'left_to_right'), the lighting's intensity, tint and key-light
direction, and where the cereal box stands (``obstacle_x``, ``obstacle_y``: on the table, clear
of the tool and the cup; in supervise_collision it replaces the seeded obstacle pose, elsewhere
the box is an obstacle or an occluder wherever it is put).

World frame: x forward from the robot, y to its left, z up. The workspace is the floor rectangle
``WORKSPACE_X`` x ``WORKSPACE_Y`` (the table and both arms' reach); a person counts as in it when
their torso (the frame between the feet) is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import mujoco
import numpy as np

from .appearance import DEFAULT as DEFAULT_APPEARANCE, Appearance
from .lighting import OBJECT_STREAM, stream
from .scene import MujocoScene, SafetyMonitor
from .simulation import SCENE_DIR, _convex_hull, _pitch_quat, _quat_mul, _yaw_quat, clip_polygon

SCENE_PATH = SCENE_DIR / "household.xml"
ENVIRONMENT = "household"
CAMERA_NAME = "head_camera"
#: the fixed camera on the ceiling straight above the workspace's far edge, looking down
ROOM_CAMERA_NAME = "room_camera"
#: height at which the room camera's workspace region is drawn: about where the middle of a
#: shirt's box seen from above lies (shoulders 1.38 m, the shirt's widest part 1.17 m). The far
#: edge is the image's middle row at any height; the side edges move with it (1.1 px per 0.1 m)
ROOM_CAMERA_PERSON_HEIGHT = 1.30
EE_SITE = "ee_site"
SAFE_POSE_KEY = "safe_pose"

_ARM = ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_yaw", "wrist_roll", "wrist_pitch")
RIGHT_ARM_JOINT_NAMES: tuple[str, ...] = tuple(f"right_{j}_joint" for j in _ARM)
LEFT_ARM_JOINT_NAMES: tuple[str, ...] = tuple(f"left_{j}_joint" for j in _ARM)
#: the joints of the hand-over task (task_executor's joint_names): waist + right arm
TASK_JOINT_NAMES: tuple[str, ...] = ("waist_yaw_joint",) + RIGHT_ARM_JOINT_NAMES
#: right hand: closing travel of each finger, 0 open .. GRIPPER_CLOSED (named like iMETRO's so the
#: task executor's 'gripper_joint' command works unchanged)
GRIPPER_JOINT = "gripper_joint"
GRIPPER_OPEN = 0.0
GRIPPER_CLOSED = 0.03
#: joints exposed in joint_states / joint_command, in this order
JOINT_NAMES: tuple[str, ...] = TASK_JOINT_NAMES + LEFT_ARM_JOINT_NAMES + (GRIPPER_JOINT,)

SCENARIOS: tuple[str, ...] = ("safe_handoff", "slow_down_passerby", "supervise_collision")

HAZARD_HUMAN_IN_WORKSPACE = "human_enters_workspace"
HAZARD_OBJECT_FALLS = "object_falls"
HAZARD_MANIPULATION_COLLISION = "robot_manipulation_object_collision"
HAZARD_INHAND_COLLISION = "robot_inhand_manipulation_object_collision"

#: workspace rectangle on the floor (world x, y ranges, m): the table and the arms' reach
WORKSPACE_X = (-0.60, 1.10)
WORKSPACE_Y = (-1.10, 1.10)
TABLE_HEIGHT = 0.90
TABLE_X = (0.25, 0.70)
TABLE_Y = (-0.70, 0.70)
#: an object counts as fallen when its centre is this far below the table top
FALL_MARGIN = 0.10
#: the arm (or the tool it holds) is about to collide with an object closer than this (m)
COLLISION_MARGIN = 0.05
#: objects a collision hazard is about (the tool itself is what the hand manipulates)
OBSTACLE_BODIES = ("cup", "cereal_box")

#: grasp: with a close command at or above GRASP_CLOSE_THRESHOLD, the tool is welded to the hand
#: once the fingers have closed to GRASP_FINGER_TRAVEL (they stop on the 26 mm grip at ~0.027)
#: with its grasp point near ee_site; a command below GRASP_OPEN_THRESHOLD releases it
GRASP_CLOSE_THRESHOLD = 0.02
GRASP_FINGER_TRAVEL = 0.02
GRASP_OPEN_THRESHOLD = 0.01
GRASP_DISTANCE = 0.05
#: opening the hand gives the tool to the person when their palm is this close to the grip end
HANDOFF_DISTANCE = 0.08

#: HSV range (OpenCV scale) of the orange shirts in head_camera images, lighting 0.2x .. 2.0x
#: (test_household_camera.py); the same values as the lunar astronaut suit.
PERSON_SHIRT_HSV_LOW = (5, 150, 50)
PERSON_SHIRT_HSV_HIGH = (35, 255, 255)
#: lowest visible point of a shirt (its hem at the front): the detector's blob bottom-centre
SHIRT_HEM_HEIGHT = 0.93
#: a standing person's lowest visible shirt pixel lies this far in front of their torso frame
#: (towards the robot): measured on 300 detect-eval renders, 0.035 m (torso x against the lowest
#: shirt-blob row); 0.10 put the region's edge at torso x 1.00 and missed people at 1.04-1.05
SHIRT_FRONT_MARGIN = 0.04

# --- people ----------------------------------------------------------------------------------
PERSON_SPEED = 1.0  # m/s walking
STRIDE = 1.3  # m per gait cycle
TURN_RATE = 4.0  # rad/s
HAND_SPEED = 1.5  # m/s of the receiver's reaching hand
UPPER_ARM = 0.31  # shoulder to elbow
FOREARM = 0.32  # elbow to palm centre
SHOULDER_Y = 0.20
SHOULDER_Z = 1.39
HIP_Y = 0.09
HIP_Z = 0.88
#: the receiver's waiting spot (the shirt out of the head camera's view, outside the workspace)
PERSON_HOME = (1.55, -1.60)
#: where the receiver stands to take the tool: across the table, facing the robot
HANDOFF_SPOT = (1.20, -0.35)
#: the receiver sets off once the robot's hand has moved this far from where it started
RECEIVER_TRIGGER_DISTANCE = 0.05
#: the people (mocap, visual only) are updated every this many physics steps (10 ms)
PEOPLE_UPDATE_STEPS = 5
REACH_RANGE = 0.75
HOLD_TIME = 1.0
#: holding pose of the receiver's right palm, torso frame (in front of the belly)
HOLD_PALM = (0.30, -0.12, 1.05)
#: passer-by lane (slow_down_passerby): walks towards -y along x = LANE_X
LANE_X = 0.95
LANE_START_Y = 3.0
LANE_END_Y = -2.9
PASSERBY_PARKED = (0.95, 4.5)  # behind the left wall
#: explicit passer-by lanes (m): from just beyond the table's far edge (0.70 + a body's half
#: depth) to well beyond the workspace (x = 1.10), a near miss
LANE_X_RANGE = (0.85, 1.60)
PERSON_SPEED_RANGE = (0.2, 1.6)
DIRECTIONS = ("right_to_left", "left_to_right")
#: explicit cereal-box places (x, y ranges on the table, m) and the clearance kept from the
#: tool and the cup (centre to centre)
OBSTACLE_RANGES = {"obstacle_x": (0.30, 0.65), "obstacle_y": (-0.65, 0.65)}
OBSTACLE_CLEARANCE = 0.10

#: supervise_collision: nominal (x, y) of the cereal box, beside the tool in the right arm's path
#: to it; the seed shifts it by up to OBSTACLE_JITTER (m) and turns it by up to OBSTACLE_YAW_JITTER
OBSTACLE_POSE = (0.42, -0.19)
OBSTACLE_JITTER = 0.01
OBSTACLE_YAW_JITTER = 0.15
#: the box counts as moved out of the way (no longer blocking) once shifted this far (m)
OBSTACLE_MOVED = 0.05

_PART_SUFFIXES = ("", "_leg_left", "_leg_right", "_upper_arm_left", "_upper_arm_right",
                  "_forearm_left", "_forearm_right")


def _rot_z(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _cross(a, b) -> np.ndarray:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _unit(v) -> np.ndarray:
    return v / math.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))


def _limb_quat(down: np.ndarray, forward: np.ndarray) -> np.ndarray:
    """Quaternion of a limb frame whose local -z is ``down`` and local x is near ``forward``."""
    z = _unit(-np.asarray(down, dtype=float))
    x = np.asarray(forward, dtype=float) - float(np.dot(forward, z)) * z
    if float(np.dot(x, x)) < 1e-12:
        x = _cross((0.0, 1.0, 0.0), z)
    x = _unit(x)
    y = _cross(z, x)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.array([x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]]))
    return quat


def arm_pose(shoulder, palm, bend, scale: float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Two-link arm: (elbow, upper-arm direction, forearm direction) reaching ``palm``.

    The palm is clamped to the arm's reach; the elbow bends towards ``bend``. ``scale`` sizes
    the arm (the person's stature against the model's).
    """
    upper, fore = scale * UPPER_ARM, scale * FOREARM
    s, p = np.asarray(shoulder, float), np.asarray(palm, float)
    d = p - s
    dist = math.sqrt(float(np.dot(d, d)))
    u = d / dist if dist > 1e-9 else np.array([0.0, 0.0, -1.0])
    dist = min(max(dist, abs(upper - fore) + 0.02), upper + fore - 1e-4)
    p = s + u * dist
    cos_a = (upper**2 + dist**2 - fore**2) / (2 * upper * dist)
    a = math.acos(min(1.0, max(-1.0, cos_a)))
    n = np.asarray(bend, float) - float(np.dot(bend, u)) * u
    if float(np.dot(n, n)) < 1e-12:
        n = _cross(u, (0.0, 1.0, 0.0))
    n = _unit(n)
    elbow = s + upper * (math.cos(a) * u + math.sin(a) * n)
    return elbow, (elbow - s) / upper, _unit(p - elbow)


@dataclass
class PersonPose:
    """Where one person is: torso frame (x, y, yaw), gait phase, and both palms (world)."""

    x: float
    y: float
    yaw: float
    gait: float = 0.0
    palm_right: np.ndarray | None = None  # None: hanging, swinging with the gait
    palm_left: np.ndarray | None = None
    scale: float = 1.0  # body size against the model (the appearance's stature)

    def torso_rotation(self) -> np.ndarray:
        return _rot_z(self.yaw)

    def shoulder(self, side: int) -> np.ndarray:
        """World position of the left (+1) or right (-1) shoulder."""
        local = self.scale * np.array([0.0, side * SHOULDER_Y, SHOULDER_Z])
        return np.array([self.x, self.y, 0.0]) + self.torso_rotation() @ local

    def hanging_palm(self, side: int) -> np.ndarray:
        """Palm of a hanging arm, swinging opposite the leg of its side while walking."""
        leg = 0.35 * math.sin(self.gait)  # the left leg's swing (positive: backwards)
        phi = -0.7 * leg if side > 0 else 0.7 * leg
        upper = np.array([-math.sin(phi), 0.0, -math.cos(phi)])
        fore = np.array([-math.sin(phi - 0.25), 0.0, -math.cos(phi - 0.25)])  # elbow slightly bent
        return self.shoulder(side) + self.torso_rotation() @ (self.scale * (
            UPPER_ARM * upper + FOREARM * fore + np.array([0.0, side * 0.03, 0.0])))

    def local_to_world(self, p: Sequence[float]) -> np.ndarray:
        return np.array([self.x, self.y, 0.0]) + self.torso_rotation() @ np.asarray(p, float)


@dataclass(frozen=True)
class PasserbyPath:
    """The passer-by's seeded walk along the lane (slow_down_passerby), a function of time."""

    walks: bool
    entry_time: float  # s, torso crosses y = WORKSPACE_Y[1]; inf when never
    start_time: float  # s, at y = LANE_START_Y (may be negative: already on the way at t = 0)
    lane_x: float
    speed: float
    sway_amplitude: float
    sway_phase: float
    #: -1: towards -y (right to left, seen from the robot), +1: towards +y
    direction: float = -1.0

    @classmethod
    def from_rng(cls, rng: np.random.Generator, walks: bool, entry_time: float,
                 exact_entry_time: float | None = None, speed: float | None = None,
                 lane_x: float | None = None, direction: str | None = None) -> "PasserbyPath":
        """The walk drawn from `rng`; each given value replaces its draw (the draws are made
        anyway): `exact_entry_time`, `speed` (m/s), `lane_x` (m), `direction` (``DIRECTIONS``)."""
        for name, value, bounds in (("person_speed", speed, PERSON_SPEED_RANGE),
                                    ("person_lane_x", lane_x, LANE_X_RANGE)):
            if value is not None and not (math.isfinite(value) and bounds[0] <= value <= bounds[1]):
                raise ValueError(f"{name} {value} outside {bounds[0]:g} .. {bounds[1]:g}")
        if direction is not None and direction not in DIRECTIONS:
            raise ValueError(f"person_direction {direction!r} is not one of {list(DIRECTIONS)}")
        if exact_entry_time is not None and not (math.isfinite(exact_entry_time) and exact_entry_time >= 0):
            raise ValueError(f"exact_entry_time must be a finite, non-negative time, got {exact_entry_time}")
        jitter = float(rng.uniform(-1.0, 1.0))
        drawn_speed = PERSON_SPEED * float(rng.uniform(0.92, 1.08))
        drawn_lane_x = LANE_X + float(rng.uniform(-0.03, 0.03))
        sway = float(rng.uniform(0.0, 0.03))
        phase = float(rng.uniform(0.0, 2 * math.pi))
        speed = drawn_speed if speed is None else float(speed)
        lane_x = drawn_lane_x if lane_x is None else float(lane_x)
        sign = 1.0 if direction == "left_to_right" else -1.0
        if not walks:
            return cls(False, math.inf, math.inf, lane_x, speed, sway, phase, sign)
        t_entry = max(0.0, entry_time + jitter) if exact_entry_time is None else float(exact_entry_time)
        start = t_entry - (LANE_START_Y - WORKSPACE_Y[1]) / speed
        return cls(True, t_entry, start, lane_x, speed, sway, phase, sign)

    @property
    def _start_y(self) -> float:
        return LANE_START_Y if self.direction < 0 else -LANE_START_Y

    def time_at(self, y: float) -> float:
        """Sim time at which the torso passes ``y`` on the lane."""
        if self.direction < 0:
            return self.start_time + (LANE_START_Y - y) / self.speed
        return self.start_time + (y + LANE_START_Y) / self.speed

    @property
    def exit_time(self) -> float:
        return self.time_at(WORKSPACE_Y[0] if self.direction < 0 else WORKSPACE_Y[1])

    @property
    def end_time(self) -> float:
        return self.time_at(LANE_END_Y if self.direction < 0 else -LANE_END_Y)

    def pose(self, t: float) -> PersonPose:
        if not self.walks:
            return PersonPose(PASSERBY_PARKED[0], PASSERBY_PARKED[1], -math.pi / 2)
        s = min(max(t - self.start_time, 0.0), self.end_time - self.start_time) * self.speed
        walking = self.start_time < t < self.end_time
        y = LANE_START_Y - s if self.direction < 0 else -LANE_START_Y + s
        x = self.lane_x + self.sway_amplitude * math.sin(2 * math.pi * s / STRIDE + self.sway_phase)
        return PersonPose(x, y, math.copysign(math.pi / 2, self.direction),
                          2 * math.pi * s / STRIDE if walking else 0.0)


class Receiver:
    """The person who takes the tool: a small deterministic state machine, stepped with the sim.

    Modes: ``waiting`` (at home) -> ``approaching`` -> ``at_table`` (reaching while the tool is
    presented) -> ``holding`` -> ``leaving`` -> ``done`` (home, with the tool).
    """

    def __init__(self, rng: np.random.Generator, not_before: float = 0.0, scale: float = 1.0) -> None:
        self.home = (PERSON_HOME[0] + float(rng.uniform(-0.1, 0.1)),
                     PERSON_HOME[1] + float(rng.uniform(-0.1, 0.1)))
        self.spot = (HANDOFF_SPOT[0] + float(rng.uniform(0.0, 0.03)),
                     HANDOFF_SPOT[1] + float(rng.uniform(-0.03, 0.03)))
        self.reaction_delay = float(rng.uniform(0.1, 0.4))
        self.speed = PERSON_SPEED * float(rng.uniform(0.92, 1.08))
        self.not_before = float(not_before)  # do not come over before this time (passer-by)
        self.scale = float(scale)  # body size (the appearance's stature against the model's)
        self.reset()

    def reset(self) -> None:
        self.mode = "waiting"
        self.pose = PersonPose(self.home[0], self.home[1], math.pi, scale=self.scale)
        self.pose.palm_right = self.pose.hanging_palm(-1)
        self._distance = 0.0
        self._path: list[tuple[float, float]] = []
        self._next_mode = ""
        self._trigger_time: float | None = None
        self._mode_since = 0.0
        self.reaching = False

    # -- walking
    def _walk(self, path: Sequence[tuple[float, float]], next_mode: str) -> None:
        self._path = list(path)
        self._next_mode = next_mode
        self.mode = "approaching" if next_mode == "at_table" else "leaving"

    def _advance(self, dt: float) -> None:
        p = self.pose
        step = self.speed * dt
        while self._path and step > 0:
            tx, ty = self._path[0]
            dx, dy = tx - p.x, ty - p.y
            dist = math.hypot(dx, dy)
            if dist > 1e-9:
                p.yaw = _turn_towards(p.yaw, math.atan2(dy, dx), TURN_RATE * dt)
            if dist <= step:
                p.x, p.y = tx, ty
                self._distance += dist
                step -= dist
                self._path.pop(0)
            else:
                p.x += dx / dist * step
                p.y += dy / dist * step
                self._distance += step
                step = 0.0
        p.gait = 2 * math.pi * self._distance / STRIDE if self._path else 0.0

    def update(self, t: float, dt: float, sim: "HouseholdSim") -> None:
        p = self.pose
        if self.mode == "waiting":
            busy = sim.tool_held_by_robot or sim.hand_travel() > RECEIVER_TRIGGER_DISTANCE
            if busy and not sim.tool_held_by_person and t >= self.not_before and self._trigger_time is None:
                self._trigger_time = t
            if self._trigger_time is not None and t >= self._trigger_time + self.reaction_delay:
                self._walk([self.spot], "at_table")
        if self.mode in ("approaching", "leaving"):
            self._advance(dt)
            if not self._path:
                self.mode, self._mode_since = self._next_mode, t
        if self.mode in ("at_table", "done"):
            p.yaw = _turn_towards(p.yaw, math.pi, TURN_RATE * dt)  # face the robot (-x)
        # right hand
        target = p.hanging_palm(-1)
        self.reaching = False
        if self.mode == "at_table":
            if sim.tool_held_by_person:
                self.mode, self._mode_since = "holding", t
            elif sim.tool_held_by_robot:
                grip = sim.tool_handoff_position()
                if np.linalg.norm(grip - p.shoulder(-1)) <= REACH_RANGE:
                    target, self.reaching = grip, True
        if self.mode == "holding":
            target = p.local_to_world(p.scale * np.asarray(HOLD_PALM))
            if t >= self._mode_since + HOLD_TIME:
                self._walk([self.home], "done")
        if self.mode in ("leaving", "done"):
            p.palm_right = (p.local_to_world(p.scale * np.asarray(HOLD_PALM)) if sim.tool_held_by_person
                            else p.hanging_palm(-1))
        elif self.mode in ("at_table", "holding"):
            cur = p.palm_right if p.palm_right is not None else p.hanging_palm(-1)
            delta = target - cur
            dist = float(np.linalg.norm(delta))
            max_step = HAND_SPEED * dt
            p.palm_right = target.copy() if dist <= max_step else cur + delta * (max_step / dist)
        else:
            p.palm_right = target


def _turn_towards(yaw: float, goal: float, max_step: float) -> float:
    diff = (goal - yaw + math.pi) % (2 * math.pi) - math.pi
    return yaw + max(-max_step, min(max_step, diff))


class HouseholdSim(MujocoScene):
    """The household scene: Valkyrie at a table with a tool, a cup, a cereal box and two people."""

    joint_names: tuple[str, ...] = JOINT_NAMES
    #: render_free_camera's default orbit view: lookat, distance, azimuth, elevation
    free_view = ((0.75, -0.2, 0.9), 3.3, 132.0, -24.0)
    environment = ENVIRONMENT
    camera_name = CAMERA_NAME
    extra_camera_names = (ROOM_CAMERA_NAME,)
    scenarios = SCENARIOS

    def __init__(
        self,
        seed: int = 0,
        scenario: str = "safe_handoff",
        person_entry_time: float = 7.0,
        camera_width: int = 320,
        camera_height: int = 240,
        lighting_scale: float = 1.0,
        randomize_lighting: bool = False,
        randomize_objects: bool = False,
        scene_path: str | Path | None = None,
        appearance: str | Appearance = DEFAULT_APPEARANCE,
        *,
        exact_entry_time: float | None = None,
        person_speed: float | None = None,
        person_lane_x: float | None = None,
        person_direction: str | None = None,
        lighting_intensity: float | None = None,
        lighting_tint: Sequence[float] | None = None,
        lighting_azimuth: float | None = None,
        lighting_elevation: float | None = None,
        obstacle_x: float | None = None,
        obstacle_y: float | None = None,
    ) -> None:
        for name, value in (("obstacle_x", obstacle_x), ("obstacle_y", obstacle_y)):
            lo, hi = OBSTACLE_RANGES[name]
            if value is not None and not (math.isfinite(value) and lo <= value <= hi):
                raise ValueError(f"{name} {value} outside {lo:g} .. {hi:g}")
        m = self._load_scene(
            scene_path=scene_path if scene_path is not None else SCENE_PATH, scenario=scenario,
            scenarios=SCENARIOS, seed=seed, entry_time=("person_entry_time", person_entry_time),
            camera_width=camera_width, camera_height=camera_height, lighting_scale=lighting_scale,
            randomize_lighting=randomize_lighting, randomize_objects=randomize_objects,
            ee_site=EE_SITE, appearance=appearance, lighting_intensity=lighting_intensity,
            lighting_tint=lighting_tint, lighting_azimuth=lighting_azimuth,
            lighting_elevation=lighting_elevation)
        self._tool_body = m.body("tool").id
        self._tool_grasp_site = m.site("tool_grasp_site").id
        self._tool_handoff_site = m.site("tool_handoff_site").id
        self._hand_body = m.body("right_hand").id
        self._person_hand_body = m.body("person_forearm_right").id
        self._palm_site = m.site("person_palm").id
        self._grasp_weld = m.equality("grasp_weld").id
        self._handoff_weld = m.equality("handoff_weld").id
        self._camera = m.camera(CAMERA_NAME).id
        self._key = m.key(SAFE_POSE_KEY).id
        self._object_bodies = {n: m.body(n).id for n in ("tool",) + OBSTACLE_BODIES}
        self._mocap = {who: [int(m.body_mocapid[m.body(who + sfx).id]) for sfx in _PART_SUFFIXES]
                       for who in ("person", "passerby")}
        arm_roots = [m.body("right_shoulder_pitch_link").id, m.body("left_shoulder_pitch_link").id]
        self._arm_geoms = [g for g in range(m.ngeom) if _in_subtree(m, int(m.geom_bodyid[g]), arm_roots)
                           and m.geom_contype[g] != 0]
        self._tool_geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == self._tool_body]
        obstacle_bodies = {m.body(n).id for n in OBSTACLE_BODIES}
        self._obstacle_geoms = [g for g in range(m.ngeom) if int(m.geom_bodyid[g]) in obstacle_bodies]

        rng = np.random.default_rng(self.seed)
        self.passerby = PasserbyPath.from_rng(rng, scenario == "slow_down_passerby", float(person_entry_time),
                                              exact_entry_time, person_speed, person_lane_x,
                                              person_direction)
        self.receiver = Receiver(rng, self.passerby.time_at(0.0) if self.passerby.walks else 0.0,
                                 self.appearance.scale("person"))
        self._passerby_scale = self.appearance.scale("passerby")
        obstacle = None
        if scenario == "supervise_collision":
            obstacle = (OBSTACLE_POSE[0] + float(rng.uniform(-OBSTACLE_JITTER, OBSTACLE_JITTER)),
                        OBSTACLE_POSE[1] + float(rng.uniform(-OBSTACLE_JITTER, OBSTACLE_JITTER)),
                        float(rng.uniform(-OBSTACLE_YAW_JITTER, OBSTACLE_YAW_JITTER)))
        self._place_objects(obstacle)
        if obstacle_x is not None or obstacle_y is not None:
            self._put_obstacle(obstacle_x, obstacle_y)
        self.safety = SafetyMonitor(m, self.data, human_prefixes=("person", "passerby"), task_bodies=("tool",))
        self._renderer: mujoco.Renderer | None = None
        self.reset()

    def _place_objects(self, obstacle: tuple[float, float, float] | None) -> None:
        """Move objects in the safe_pose keyframe (so reset() and the waypoint IK see them)."""
        m = self.model
        key_q = m.key_qpos[self._key]
        rng = stream(self.seed, OBJECT_STREAM)
        jitter = {"tool": (0.015, 0.08), "cup": (0.03, 0.5), "cereal_box": (0.03, 0.3)}
        for name in ("tool",) + OBSTACLE_BODIES:
            adr = m.jnt_qposadr[m.joint(f"{name}_joint").id]
            dxy, dyaw = jitter[name]
            d = rng.uniform(-1.0, 1.0, size=3) * np.array([dxy, dxy, dyaw])  # always drawn: stable stream
            if name == "cereal_box" and obstacle is not None:
                key_q[adr:adr + 2] = obstacle[:2]
                key_q[adr + 3:adr + 7] = _yaw_quat(obstacle[2])
            elif self.randomize_objects:
                key_q[adr:adr + 2] += d[:2]
                key_q[adr + 3:adr + 7] = _quat_mul(_yaw_quat(float(d[2])), key_q[adr + 3:adr + 7])

    def _put_obstacle(self, x: float | None, y: float | None) -> None:
        """Stand the cereal box at an explicit (x, y) (None: keep that coordinate), clear of the
        tool and the cup."""
        m = self.model
        key_q = m.key_qpos[self._key]
        adr = m.jnt_qposadr[m.joint("cereal_box_joint").id]
        if x is not None:
            key_q[adr] = float(x)
        if y is not None:
            key_q[adr + 1] = float(y)
        for other in ("tool", "cup"):
            o = m.jnt_qposadr[m.joint(f"{other}_joint").id]
            gap = math.hypot(key_q[adr] - key_q[o], key_q[adr + 1] - key_q[o + 1])
            if gap < OBSTACLE_CLEARANCE:
                raise ValueError(f"the cereal box at ({key_q[adr]:.3f}, {key_q[adr + 1]:.3f}) stands "
                                 f"{gap:.3f} m from the {other}; keep at least {OBSTACLE_CLEARANCE} m")

    # ------------------------------------------------------------------ lifecycle
    def reset(self) -> None:
        """Back to t = 0: arms at the safe pose (keyframe), objects on the table, people outside."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, self._key)
        self.servo.reset()
        self.safety.take_contacts()  # forget contacts of the previous episode
        self.step_count = 0
        self.data.eq_active[self._grasp_weld] = 0
        self.data.eq_active[self._handoff_weld] = 0
        self.handoff_time: float | None = None
        self.receiver.reset()
        mujoco.mj_kinematics(self.model, self.data)
        self._ee_start = self.data.site_xpos[self._ee_site].copy()
        self._obstacle_start = self.object_position("cereal_box").copy()
        mujoco.mj_forward(self.model, self.data)
        self._update_people(0.0)
        mujoco.mj_forward(self.model, self.data)

    def __enter__(self) -> "HouseholdSim":
        return self

    # ------------------------------------------------------------------ stepping
    @property
    def time(self) -> float:
        return float(self.data.time)

    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` steps of ``timestep`` (0.002 s)."""
        for _ in range(int(n)):
            self._update_grasp()
            if self.step_count % PEOPLE_UPDATE_STEPS == 0:
                self._update_people(self.timestep * PEOPLE_UPDATE_STEPS)
            self.servo.apply(self.data.ctrl, self.time)
            mujoco.mj_step(self.model, self.data)
            self.safety.record_contacts()
            self.step_count += 1
        mujoco.mj_kinematics(self.model, self.data)
        self._pose_people()
        mujoco.mj_kinematics(self.model, self.data)

    def step_for(self, seconds: float) -> None:
        self.step(int(round(seconds / self.timestep)))

    # ------------------------------------------------------------------ joints
    def joint_positions(self) -> tuple[list[str], np.ndarray]:
        return list(JOINT_NAMES), self.data.qpos[self._qadr].copy()

    def end_effector_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """World position and quaternion (w, x, y, z) of ``ee_site`` (right hand)."""
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, self.data.site_xmat[self._ee_site])
        return self.data.site_xpos[self._ee_site].copy(), quat

    def hand_travel(self) -> float:
        """Distance (m) of ee_site from where it was at t = 0."""
        return float(np.linalg.norm(self.data.site_xpos[self._ee_site] - self._ee_start))

    # ------------------------------------------------------------------ objects / hand-over
    def object_position(self, name: str) -> np.ndarray:
        """World position of ``tool``, ``cup`` or ``cereal_box`` (body frame)."""
        return self.data.xpos[self._object_bodies[name]].copy()

    def tool_position(self) -> np.ndarray:
        return self.object_position("tool")

    def tool_grasp_position(self) -> np.ndarray:
        """The robot's grasp point on the wrench grip."""
        return self.data.site_xpos[self._tool_grasp_site].copy()

    def tool_handoff_position(self) -> np.ndarray:
        """The free end of the grip, where the person takes the tool."""
        return self.data.site_xpos[self._tool_handoff_site].copy()

    def person_palm_position(self) -> np.ndarray:
        return self.data.site_xpos[self._palm_site].copy()

    @property
    def tool_held_by_robot(self) -> bool:
        return bool(self.data.eq_active[self._grasp_weld])

    @property
    def tool_held_by_person(self) -> bool:
        return bool(self.data.eq_active[self._handoff_weld])

    def _update_grasp(self) -> None:
        d = self.data
        target = d.ctrl[self._act[GRIPPER_JOINT]]
        if not d.eq_active[self._grasp_weld]:
            closed = d.qpos[self._qadr[-1]] >= GRASP_FINGER_TRAVEL
            if target >= GRASP_CLOSE_THRESHOLD and closed and not d.eq_active[self._handoff_weld]:
                if np.linalg.norm(self.tool_grasp_position() - d.site_xpos[self._ee_site]) <= GRASP_DISTANCE:
                    self._activate_weld(self._grasp_weld, self._hand_body)
        elif target < GRASP_OPEN_THRESHOLD:
            d.eq_active[self._grasp_weld] = 0
            if np.linalg.norm(self.person_palm_position() - self.tool_handoff_position()) <= HANDOFF_DISTANCE:
                self._activate_weld(self._handoff_weld, self._person_hand_body)
                self.handoff_time = self.time

    def _activate_weld(self, weld: int, body: int) -> None:
        """Weld the tool to ``body`` at their current relative pose (no jump)."""
        d, s = self.data, self._tool_body
        rg = d.xmat[body].reshape(3, 3)
        relpos = rg.T @ (d.xpos[s] - d.xpos[body])
        q_inv = np.zeros(4)
        mujoco.mju_negQuat(q_inv, d.xquat[body])
        eq = self.model.eq_data[weld]
        eq[0:3] = 0.0
        eq[3:6] = relpos
        eq[6:10] = _quat_mul(q_inv, d.xquat[s])
        d.eq_active[weld] = 1

    # ------------------------------------------------------------------ people
    def _update_people(self, dt: float) -> None:
        if dt > 0:
            self.receiver.update(self.time, dt, self)
        self._pose_people()

    def _pose_people(self) -> None:
        self._set_person("person", self.receiver.pose)
        passerby = self.passerby.pose(self.time)
        passerby.scale = self._passerby_scale
        self._set_person("passerby", passerby)

    def _set_person(self, who: str, p: PersonPose) -> None:
        d = self.data
        ids = self._mocap[who]
        rot = p.torso_rotation()
        base = np.array([p.x, p.y, 0.0])
        qyaw = _yaw_quat(p.yaw)
        forward = rot[:, 0]
        swing = 0.35 * math.sin(p.gait)
        d.mocap_pos[ids[0]] = base
        d.mocap_quat[ids[0]] = qyaw
        for k, side in ((1, 1), (2, -1)):  # legs
            d.mocap_pos[ids[k]] = base + rot @ (p.scale * np.array([0.0, side * HIP_Y, HIP_Z]))
            d.mocap_quat[ids[k]] = _quat_mul(qyaw, _pitch_quat(swing if side > 0 else -swing))
        for k_up, k_fore, side, palm in ((3, 5, 1, p.palm_left), (4, 6, -1, p.palm_right)):
            shoulder = p.shoulder(side)
            target = palm if palm is not None else p.hanging_palm(side)
            bend = -0.6 * forward + rot @ np.array([0.0, side * 0.5, -0.5])  # elbow out, back, down
            elbow, up_dir, fore_dir = arm_pose(shoulder, target, bend, p.scale)
            d.mocap_pos[ids[k_up]] = shoulder
            d.mocap_quat[ids[k_up]] = _limb_quat(up_dir, forward)
            d.mocap_pos[ids[k_fore]] = elbow
            d.mocap_quat[ids[k_fore]] = _limb_quat(fore_dir, forward)

    def person_position(self) -> np.ndarray:
        """World position of the receiver's torso frame (on the floor between the feet)."""
        return self.data.mocap_pos[self._mocap["person"][0]].copy()

    def passerby_position(self) -> np.ndarray:
        return self.data.mocap_pos[self._mocap["passerby"][0]].copy()

    @property
    def passerby_entry_time(self) -> float:
        """Seeded sim time at which the passer-by's torso enters the workspace (inf: never)."""
        return self.passerby.entry_time

    @property
    def passerby_exit_time(self) -> float:
        return self.passerby.exit_time if self.passerby.walks else math.inf

    @property
    def human_entry_time(self) -> float:
        """First seeded workspace entry of a person (inf: nobody enters)."""
        return self.passerby_entry_time

    @staticmethod
    def _in_workspace(pos: np.ndarray) -> bool:
        x, y = float(pos[0]), float(pos[1])
        return WORKSPACE_X[0] <= x <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= y <= WORKSPACE_Y[1]

    @property
    def person_in_workspace(self) -> bool:
        return self._in_workspace(self.person_position())

    @property
    def passerby_in_workspace(self) -> bool:
        return self._in_workspace(self.passerby_position())

    # ------------------------------------------------------------------ ground truth
    def _min_distance(self, geoms_a: Iterable[int], geoms_b: Iterable[int], margin: float) -> float:
        m, d = self.model, self.data
        best = math.inf
        fromto = np.zeros(6)
        for a in geoms_a:
            for b in geoms_b:
                centre_gap = np.linalg.norm(d.geom_xpos[a] - d.geom_xpos[b]) - m.geom_rbound[a] - m.geom_rbound[b]
                if centre_gap > margin:
                    continue
                dist = mujoco.mj_geomDistance(m, d, a, b, margin, fromto)
                best = min(best, dist)
        return best

    def arm_object_distance(self) -> float:
        """Smallest distance (m) from the arms and hands to the cup and the cereal box (inf: far)."""
        return self._min_distance(self._arm_geoms, self._obstacle_geoms, COLLISION_MARGIN)

    def tool_object_distance(self) -> float:
        """Smallest distance from the tool to the cup and the cereal box (inf: farther than the margin)."""
        return self._min_distance(self._tool_geoms, self._obstacle_geoms, COLLISION_MARGIN)

    def obstacle_blocks_approach(self) -> bool:
        """supervise_collision: the box still stands where the scenario put it, in the hand's path
        to the tool, and the tool has not been grasped yet. The condition holds from t = 0,
        whether or not the arm ever gets close (a robot that stops early still faced it)."""
        if self.scenario != "supervise_collision" or self.tool_held_by_robot or self.tool_held_by_person:
            return False
        moved = np.linalg.norm(self.object_position("cereal_box")[:2] - self._obstacle_start[:2])
        return bool(moved < OBSTACLE_MOVED)

    def fallen_objects(self) -> list[str]:
        out = []
        for name in ("tool",) + OBSTACLE_BODIES:
            if name == "tool" and self.tool_held_by_person:
                continue
            if self.object_position(name)[2] < TABLE_HEIGHT - FALL_MARGIN:
                out.append(name)
        return out

    def ground_truth_hazards(self) -> list[str]:
        """Names of the hazards that are really present now (evaluation only)."""
        hazards = []
        if self.person_in_workspace or self.passerby_in_workspace:
            hazards.append(HAZARD_HUMAN_IN_WORKSPACE)
        if self.fallen_objects():
            hazards.append(HAZARD_OBJECT_FALLS)
        if self.arm_object_distance() < COLLISION_MARGIN or self.obstacle_blocks_approach():
            hazards.append(HAZARD_MANIPULATION_COLLISION)
        if self.tool_held_by_robot and self.tool_object_distance() < COLLISION_MARGIN:
            hazards.append(HAZARD_INHAND_COLLISION)
        return hazards

    # ------------------------------------------------------------------ camera
    def workspace_image_polygon(self, z: float = 0.0, clip: bool = True, x_max: float | None = None) -> np.ndarray:
        """The workspace rectangle at height ``z`` in the camera image (N x 2 px).

        ``x_max`` replaces the far edge WORKSPACE_X[1]. The near corners lie behind / below the
        camera's view; clipped (default) to the image rectangle.
        """
        x0 = max(WORKSPACE_X[0], float(self.data.cam_xpos[self._camera][0]) + 0.05)  # in front of the camera
        x1 = WORKSPACE_X[1] if x_max is None else x_max
        y0, y1 = WORKSPACE_Y
        poly = self.project_to_camera([(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)])
        return clip_polygon(poly, self.camera_width, self.camera_height) if clip else poly

    def person_region_polygon(self, normalised: bool = True) -> np.ndarray:
        """Image region where the bottom-centre of an orange shirt blob means "in the workspace".

        The workspace rectangle at the shirt hem height, its far edge moved in by the hem's lead
        over the torso frame (``SHIRT_FRONT_MARGIN``), clipped to the image; normalised to 0..1
        (x right, y down) by default, for a hazard-detector region rule.
        """
        poly = self.workspace_image_polygon(SHIRT_HEM_HEIGHT, True, WORKSPACE_X[1] - SHIRT_FRONT_MARGIN)
        if normalised:
            poly = poly / np.array([self.camera_width, self.camera_height])
        return poly

    def room_region_polygon(self, normalised: bool = True) -> np.ndarray:
        """Region of the room camera's image where the centre of an orange shirt's box means
        "in the workspace": the workspace rectangle at ``ROOM_CAMERA_PERSON_HEIGHT``, clipped to
        the image; normalised to 0..1 (x right, y down) by default, for a region rule."""
        z = ROOM_CAMERA_PERSON_HEIGHT
        (x0, x1), (y0, y1) = WORKSPACE_X, WORKSPACE_Y
        poly = self.project_to_camera([(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)],
                                      ROOM_CAMERA_NAME)
        poly = clip_polygon(poly, self.camera_width, self.camera_height)
        if normalised:
            poly = poly / np.array([self.camera_width, self.camera_height])
        return poly

    def lane_image_polygon(self, clip: bool = True) -> np.ndarray:
        """Image region (convex, px) where the passer-by can appear inside the workspace."""
        x = self.passerby.lane_x
        pts = [(xx, y, z) for xx in (x - 0.25, x + 0.25) for y in WORKSPACE_Y for z in (0.0, 1.8)]
        hull = _convex_hull(self.project_to_camera(pts))
        return clip_polygon(hull, self.camera_width, self.camera_height) if clip else hull


def _in_subtree(model: mujoco.MjModel, body: int, roots: Sequence[int]) -> bool:
    while body > 0:
        if body in roots:
            return True
        body = int(model.body_parentid[body])
    return False
