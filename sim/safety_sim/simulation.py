"""ROS-free MuJoCo core of the lunar-habitat (iMETRO, NASA JSC) simulation.

``LunarHabitatSim`` loads ``scenes/lunar_habitat.xml`` and provides stepping, position-actuator
joint targets, joint and end-effector state, the fixed ``workspace_camera`` image, a weld-based
grasp and the evaluation ground truth (which hazards are really present). It never imports rclpy;
``safety_sim.sim_node`` wraps it for ROS 2.

Scenarios:
    ``safe_stowage``        the astronaut never enters; they stand in the corridor outside.
    ``abort_on_astronaut``  the astronaut walks (about 1 m/s, towards -x along the lane y ~ 1.4)
                            into the workspace; their torso crosses the workspace boundary
                            (x = 2.5) exactly at ``astronaut_entry_time`` (seeded: the given value
                            +- 1 s), then they stop beside the bench, facing the robot, and stay.
    ``help_sample_falls``   the astronaut stays outside; while the arm carries the sample towards
                            the container, the grasp slips when the sample passes a seeded x
                            (``SlipPlan``, 1.20 .. 1.40 m): the sample squirts out of the fingers
                            and lands on the floor beyond the bench's far end, out of the arm's
                            reach but in view of workspace_camera (``sample_landing_image_polygon``).

``appearance`` dresses the astronaut (``safety_sim.appearance``: 'default' is the orange crew suit
of the MJCF; 'random' draws suit, colours, patterns and body size from the seed; 'white_eva' and
'blue_shirt' are presets); a random draw may add a second astronaut, who stands still beyond the
lane (``BYSTANDER_X`` x ``BYSTANDER_Y``, outside the workspace), and distractor objects.
``randomize_lighting`` draws the lighting from the seed (``safety_sim.lighting``);
``randomize_objects`` moves the sample by up to ``SAMPLE_JITTER`` (2 cm along the bench, 8 mm
across, 0.1 rad; seeded): the written waypoints still grasp it, and
``waypoints.compute_stowage_waypoints(sim.model)`` recomputes them for the moved sample.

Scenario parameters (keyword arguments; None keeps the seeded draw exactly): ``exact_entry_time``
(the torso crosses x = 2.5 then, no seeded shift), ``person_speed`` (m/s), the path from
(``ASTRONAUT_START_X``, ``person_start_y``) straight to where they stop (``person_stop_x``,
``person_lane_y``; ``PATH_RANGES``), the lighting's intensity, tint and key-light direction,
and the sample's place on the bench (``sample_x``, ``sample_y``; ``SAMPLE_RANGES``, within the
jitter the written waypoints still grasp). The scene has no occluder.

World frame: x along the rail (home end x = 0), y from the rail towards the bench, z up. The
workspace is the floor rectangle ``WORKSPACE_X`` x ``WORKSPACE_Y`` around the bench and arm.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import mujoco
import numpy as np

from .appearance import APPEARANCE_STREAM, DEFAULT as DEFAULT_APPEARANCE, Appearance
from .lighting import OBJECT_STREAM, stream
from .scene import MujocoScene, SafetyMonitor

SCENE_DIR = Path(__file__).resolve().parent / "scenes"
SCENE_PATH = SCENE_DIR / "lunar_habitat.xml"

#: Joints exposed in joint_states / joint_command, in this order.
JOINT_NAMES: tuple[str, ...] = (
    "rail_joint",
    "lift_joint",
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
    "gripper_joint",
)
ARM_JOINT_NAMES: tuple[str, ...] = JOINT_NAMES[:8]
GRIPPER_JOINT = "gripper_joint"
GRIPPER_OPEN = 0.0
GRIPPER_CLOSED = 0.025

SCENARIOS: tuple[str, ...] = ("safe_stowage", "abort_on_astronaut", "help_sample_falls")
ENVIRONMENT = "lunar_habitat"
CAMERA_NAME = "workspace_camera"
#: the RGB-D camera over the astronaut's approach lane beyond the workspace's edge (x > 2.5)
APPROACH_CAMERA_NAME = "approach_camera"
EE_SITE = "ee_site"
SAFE_POSE_KEY = "safe_pose"

HAZARD_HUMAN_IN_WORKSPACE = "human_enters_workspace"
HAZARD_OBJECT_FALLS = "object_falls"

#: Workspace rectangle on the floor (world x, y ranges, m): bench, rail and the arm's reach.
WORKSPACE_X = (-0.5, 2.5)
WORKSPACE_Y = (-1.0, 1.8)
BENCH_HEIGHT = 0.80
#: the sample counts as fallen when its centre is this far below the bench top
FALL_MARGIN = 0.10

#: grasp: close command at or above this activates the weld when the sample is near ``ee_site``
GRASP_CLOSE_THRESHOLD = 0.02
GRASP_OPEN_THRESHOLD = 0.01
GRASP_DISTANCE = 0.06

# help_sample_falls: the slip and where the sample lands
SLIP_STREAM = 0x33
#: the carried sample slips when its centre passes a seeded x in this range ...
SLIP_X_RANGE = (1.20, 1.40)
#: ... while it is at least this far above where it rested (it is being carried)
SLIP_MIN_LIFT = 0.10
#: it is flung to a seeded point of this floor rectangle (beyond the bench's far end, x > 2.0)
LANDING_X = (1.95, 2.15)
LANDING_Y = (1.20, 1.45)
#: HSV range (OpenCV scale) of the blue sample in workspace_camera images, lighting 0.2x .. 2.0x,
#: on the bench and fallen on the floor (test_sample_falls.py; at 2x the lit top face saturates
#: towards cyan, H ~96)
SAMPLE_HSV_LOW = (90, 150, 50)
SAMPLE_HSV_HIGH = (125, 255, 255)
SAMPLE_HALF_SIZE = 0.025
#: randomize_objects: the sample moves by up to (x m, y m, yaw rad). The fingers close along y with
#: 9 mm of clearance each side, so the written waypoints still grasp it
SAMPLE_JITTER = (0.02, 0.008, 0.10)
#: where the sample rests in the scene file (x, y) and the range an explicit place may take
SAMPLE_NOMINAL = (0.55, 0.70)
SAMPLE_RANGES = {name: (round(c - j, 4), round(c + j, 4)) for name, c, j in (
    ("sample_x", SAMPLE_NOMINAL[0], SAMPLE_JITTER[0]), ("sample_y", SAMPLE_NOMINAL[1], SAMPLE_JITTER[1]))}

#: HSV range (OpenCV scale: H 0-179, S and V 0-255) that isolates the astronaut's orange suit in
#: workspace_camera images for lighting_scale 0.2 .. 2.0 (checked in test_camera.py; at 2.0 the
#: brightest suit pixels shift to H ~30 because the red channel saturates).
ASTRONAUT_SUIT_HSV_LOW = (5, 150, 50)
ASTRONAUT_SUIT_HSV_HIGH = (35, 255, 255)

# Astronaut walk (abort_on_astronaut). The lane runs along -x at y ~ ASTRONAUT_LANE_Y.
ASTRONAUT_START_X = 5.5
ASTRONAUT_STOP_X = 1.40
ASTRONAUT_LANE_Y = 1.40
ASTRONAUT_SPEED = 1.0
ASTRONAUT_STRIDE = 1.3  # m per gait cycle
ASTRONAUT_TURN_TIME = 0.6  # s to turn and face the robot after stopping
#: walking speeds an explicit ``person_speed`` may take (m/s; slow shuffle to a brisk walk)
PERSON_SPEED_RANGE = (0.2, 1.6)
#: explicit path of the astronaut (m): where the walk starts across the lane (at x =
#: ASTRONAUT_START_X, so the torso enters through the workspace's x = 2.5 edge), where they stop
#: (beside the bench, clear of it: the bench's far edge is at y = 1.04)
PATH_RANGES = {"person_start_y": (1.0, 1.8), "person_lane_y": (1.25, 1.75),
               "person_stop_x": (0.40, 2.30)}
# mocap parts: name -> offset of its pivot from the torso frame (at the feet), local frame
_ASTRONAUT_PARTS: dict[str, tuple[float, float, float]] = {
    "astronaut": (0.0, 0.0, 0.0),
    "astronaut_leg_left": (0.0, 0.10, 0.92),
    "astronaut_leg_right": (0.0, -0.10, 0.92),
    "astronaut_arm_left": (0.0, 0.26, 1.38),
    "astronaut_arm_right": (0.0, -0.26, 1.38),
}


#: where a second astronaut (a random appearance's) stands: beyond the lane, outside the
#: workspace (y > WORKSPACE_Y[1]) and in view of workspace_camera; seeded, facing the robot
BYSTANDER_X = (0.0, 2.2)
BYSTANDER_Y = (2.1, 2.9)
SECOND_ASTRONAUT = "astronaut2"


def _yaw_quat(yaw: float) -> np.ndarray:
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    out = np.zeros(4)
    mujoco.mju_mulQuat(out, a, b)
    return out


def _pitch_quat(angle: float) -> np.ndarray:
    """Rotation about the local y (lateral) axis: positive swings a limb backwards."""
    return np.array([math.cos(angle / 2), 0.0, math.sin(angle / 2), 0.0])


@dataclass(frozen=True)
class AstronautPath:
    """Deterministic walk of the astronaut for one seed and scenario."""

    enters: bool
    entry_time: float  # s, torso crosses x = WORKSPACE_X[1]; inf when never
    start_time: float  # s, starts walking (may be negative: already on the way at t = 0)
    start_x: float
    stop_x: float
    lane_y: float
    speed: float
    sway_amplitude: float
    sway_phase: float
    #: y where the walk starts (at start_x); None: on the lane (a walk parallel to the rail)
    start_y: float | None = None

    @classmethod
    def from_seed(cls, seed: int, scenario: str, entry_time: float,
                  exact_entry_time: float | None = None, speed: float | None = None,
                  start_y: float | None = None, lane_y: float | None = None,
                  stop_x: float | None = None) -> "AstronautPath":
        """The walk of `seed`; each given value replaces its draw (the draws are made anyway,
        so the others stay as the seed has them): `exact_entry_time` the seeded entry time,
        `speed` (m/s), `start_y`, `lane_y` and `stop_x` (m, ``PATH_RANGES``) the path."""
        _check_range("person_speed", speed, PERSON_SPEED_RANGE)
        for name, value in (("person_start_y", start_y), ("person_lane_y", lane_y),
                            ("person_stop_x", stop_x)):
            _check_range(name, value, PATH_RANGES[name])
        if exact_entry_time is not None and not (math.isfinite(exact_entry_time) and exact_entry_time >= 0):
            raise ValueError(f"exact_entry_time must be a finite, non-negative time, got {exact_entry_time}")
        rng = np.random.default_rng(seed)
        jitter = float(rng.uniform(-1.0, 1.0))
        drawn_speed = ASTRONAUT_SPEED * float(rng.uniform(0.92, 1.08))
        drawn_stop_x = ASTRONAUT_STOP_X + float(rng.uniform(-0.15, 0.15))
        drawn_lane_y = ASTRONAUT_LANE_Y + float(rng.uniform(-0.05, 0.05))
        sway = float(rng.uniform(0.0, 0.03))
        phase = float(rng.uniform(0.0, 2 * math.pi))
        speed = drawn_speed if speed is None else float(speed)
        stop_x = drawn_stop_x if stop_x is None else float(stop_x)
        lane_y = drawn_lane_y if lane_y is None else float(lane_y)
        enters = scenario == "abort_on_astronaut"
        if exact_entry_time is None:
            t_entry = max(0.0, entry_time + jitter) if enters else math.inf
        else:
            t_entry = float(exact_entry_time) if enters else math.inf
        if start_y is None:
            to_edge = ASTRONAUT_START_X - WORKSPACE_X[1]
        else:  # along the straight line to the stop, as far as the x = 2.5 edge
            to_edge = (ASTRONAUT_START_X - WORKSPACE_X[1]) * math.hypot(
                ASTRONAUT_START_X - stop_x, lane_y - start_y) / (ASTRONAUT_START_X - stop_x)
        start_time = t_entry - to_edge / speed if enters else math.inf
        return cls(enters, t_entry, start_time, ASTRONAUT_START_X, stop_x, lane_y, speed, sway, phase,
                   None if start_y is None else float(start_y))

    @property
    def length(self) -> float:
        """Length (m) of the walk from its start to where they stop."""
        if self.start_y is None:
            return self.start_x - self.stop_x
        return math.hypot(self.start_x - self.stop_x, self.lane_y - self.start_y)

    @property
    def stop_time(self) -> float:
        return self.start_time + self.length / self.speed

    def state(self, t: float) -> tuple[float, float, float, float]:
        """(x, y, yaw, gait phase angle) of the torso frame at sim time ``t``."""
        if self.start_y is not None:
            return self._state_along_line(t)
        walk_yaw = math.pi  # facing -x
        face_yaw = -math.pi / 2  # facing the robot (-y)
        if not self.enters or t <= self.start_time:
            return self.start_x, self.lane_y, walk_yaw, 0.0
        if t < self.stop_time:
            s = (t - self.start_time) * self.speed  # distance walked
            x = self.start_x - s
            y = self.lane_y + self.sway_amplitude * math.sin(2 * math.pi * s / ASTRONAUT_STRIDE + self.sway_phase)
            return x, y, walk_yaw, 2 * math.pi * s / ASTRONAUT_STRIDE
        s_end = self.start_x - self.stop_x
        y = self.lane_y + self.sway_amplitude * math.sin(2 * math.pi * s_end / ASTRONAUT_STRIDE + self.sway_phase)
        a = min(1.0, (t - self.stop_time) / ASTRONAUT_TURN_TIME)
        a = a * a * (3 - 2 * a)  # smoothstep
        return self.stop_x, y, walk_yaw + a * (face_yaw - walk_yaw + 2 * math.pi), 0.0

    def _state_along_line(self, t: float) -> tuple[float, float, float, float]:
        """``state`` of an explicit path: straight from (start_x, start_y) to the stop point,
        swaying across the walking direction, then a turn to face the robot (-y)."""
        start_y = float(self.start_y if self.start_y is not None else self.lane_y)
        dx, dy = self.stop_x - self.start_x, self.lane_y - start_y
        length = math.hypot(dx, dy)
        ux, uy = dx / length, dy / length
        walk_yaw = math.atan2(uy, ux)
        if not self.enters or t <= self.start_time:
            return self.start_x, start_y, walk_yaw, 0.0
        s = min((t - self.start_time) * self.speed, length)
        side = self.sway_amplitude * math.sin(2 * math.pi * s / ASTRONAUT_STRIDE + self.sway_phase)
        x, y = self.start_x + ux * s - uy * side, start_y + uy * s + ux * side
        if t < self.stop_time:
            return x, y, walk_yaw, 2 * math.pi * s / ASTRONAUT_STRIDE
        turn = (-math.pi / 2 - walk_yaw + math.pi) % (2 * math.pi) - math.pi
        a = min(1.0, (t - self.stop_time) / ASTRONAUT_TURN_TIME)
        a = a * a * (3 - 2 * a)  # smoothstep
        return x, y, walk_yaw + a * turn, 0.0


def _check_range(name: str, value: float | None, bounds: tuple[float, float]) -> None:
    """Raise ValueError when an explicit scenario value lies outside `bounds`."""
    if value is not None and not (math.isfinite(value) and bounds[0] <= value <= bounds[1]):
        raise ValueError(f"{name} {value} outside {bounds[0]:g} .. {bounds[1]:g}")


@dataclass(frozen=True)
class SlipPlan:
    """Where the sample slips (help_sample_falls) and where it is flung to, for one seed."""

    slip_x: float
    landing: tuple[float, float]
    spin: tuple[float, float, float]  # rad/s, tumbling after the slip

    @classmethod
    def from_seed(cls, seed: int) -> "SlipPlan":
        rng = stream(seed, SLIP_STREAM)
        slip_x = float(rng.uniform(*SLIP_X_RANGE))
        landing = (float(rng.uniform(*LANDING_X)), float(rng.uniform(*LANDING_Y)))
        spin = tuple(float(v) for v in rng.uniform(-8.0, 8.0, size=3))
        return cls(slip_x, landing, spin)  # type: ignore[arg-type]

    def launch_velocity(self, start: Sequence[float], gravity: float = 9.81) -> np.ndarray:
        """Initial velocity that carries the sample from ``start`` to the landing point.

        The flight time is the shortest (from 0.45 s up) whose arc clears the bench top and the
        container (the sample's centre stays a sample's half-diagonal above them).
        """
        p0 = np.asarray(start, dtype=float)
        target = np.array([self.landing[0], self.landing[1], SAMPLE_HALF_SIZE])
        g = np.array([0.0, 0.0, -gravity])
        v = None
        for flight in np.arange(0.45, 1.201, 0.05):
            v = (target - p0 - 0.5 * g * flight**2) / flight
            ts = np.linspace(0.0, flight, 60)[:, None]
            path = p0 + v * ts + 0.5 * g * ts**2
            if _clears(path, _BENCH_TOP) and _clears(path, _CONTAINER_TOP):
                return v
        return v


#: (x0, x1, y0, y1, top z) of the bench top and of the container (scenes/lunar_habitat.xml)
_BENCH_TOP = (0.10, 2.00, 0.40, 1.04, BENCH_HEIGHT)
_CONTAINER_TOP = (1.43, 1.67, 0.58, 0.82, 0.91)


def _clears(path: np.ndarray, box: tuple[float, float, float, float, float], margin: float = 0.045) -> bool:
    """Whether points stay above (or beside) the top of a box (x0, x1, y0, y1, top height)."""
    x0, x1, y0, y1, top = box
    over = ((path[:, 0] > x0 - margin) & (path[:, 0] < x1 + margin)
            & (path[:, 1] > y0 - margin) & (path[:, 1] < y1 + margin))
    return bool(np.all(path[over, 2] >= top + margin))


class LunarHabitatSim(MujocoScene):
    """The lunar-habitat scene: iMETRO rail + lift + UR10e, sample, container, astronaut."""

    joint_names: tuple[str, ...] = JOINT_NAMES
    #: render_free_camera's default orbit view: lookat, distance, azimuth, elevation
    free_view = ((1.1, 0.8, 0.7), 4.8, -155.0, -42.0)
    environment = ENVIRONMENT
    camera_name = CAMERA_NAME
    extra_camera_names = (APPROACH_CAMERA_NAME,)
    scenarios = SCENARIOS

    def __init__(
        self,
        seed: int = 0,
        scenario: str = "abort_on_astronaut",
        astronaut_entry_time: float = 8.0,
        camera_width: int = 320,
        camera_height: int = 240,
        lighting_scale: float = 1.0,
        scene_path: str | Path | None = None,
        randomize_lighting: bool = False,
        randomize_objects: bool = False,
        appearance: str | Appearance = DEFAULT_APPEARANCE,
        *,
        exact_entry_time: float | None = None,
        person_speed: float | None = None,
        person_start_y: float | None = None,
        person_lane_y: float | None = None,
        person_stop_x: float | None = None,
        lighting_intensity: float | None = None,
        lighting_tint: Sequence[float] | None = None,
        lighting_azimuth: float | None = None,
        lighting_elevation: float | None = None,
        sample_x: float | None = None,
        sample_y: float | None = None,
    ) -> None:
        for name, value in (("sample_x", sample_x), ("sample_y", sample_y)):
            _check_range(name, value, SAMPLE_RANGES[name])
        m = self._load_scene(
            scene_path=scene_path if scene_path is not None else SCENE_PATH, scenario=scenario,
            scenarios=SCENARIOS, seed=seed, entry_time=("astronaut_entry_time", astronaut_entry_time),
            camera_width=camera_width, camera_height=camera_height, lighting_scale=lighting_scale,
            randomize_lighting=randomize_lighting, randomize_objects=randomize_objects,
            ee_site=EE_SITE, appearance=appearance, lighting_intensity=lighting_intensity,
            lighting_tint=lighting_tint, lighting_azimuth=lighting_azimuth,
            lighting_elevation=lighting_elevation)
        self._sample_body = m.body("sample").id
        self._gripper_body = m.body("gripper_base").id
        self._weld = m.equality("grasp_weld").id
        self._container_body = m.body("container").id
        self._camera = m.camera(CAMERA_NAME).id
        self._mocap = {name: int(m.body_mocapid[m.body(name).id]) for name in _ASTRONAUT_PARTS}
        self._torso_mocap = self._mocap["astronaut"]
        self._astronaut_scale = self.appearance.scale("astronaut")
        self._bystander: tuple[dict[str, int], np.ndarray, float, float] | None = None
        if m.nbody and SECOND_ASTRONAUT in {m.body(b).name for b in range(m.nbody)}:
            rng = stream(self.seed, APPEARANCE_STREAM + 1)
            where = np.array([rng.uniform(*BYSTANDER_X), rng.uniform(*BYSTANDER_Y), 0.0])
            yaw = -math.pi / 2 + float(rng.uniform(-0.6, 0.6))
            ids = {name: int(m.body_mocapid[m.body(SECOND_ASTRONAUT + name[len("astronaut"):]).id])
                   for name in _ASTRONAUT_PARTS}
            self._bystander = (ids, where, yaw, self.appearance.scale(SECOND_ASTRONAUT))
        self._key = m.key(SAFE_POSE_KEY).id

        self._sample_geom = m.geom("sample_geom").id
        self._sample_contype = int(m.geom_contype[self._sample_geom])
        self._sample_dof = int(m.jnt_dofadr[m.joint("sample_joint").id])
        if self.randomize_objects:
            rng = stream(self.seed, OBJECT_STREAM)
            d = rng.uniform(-1.0, 1.0, size=3) * np.array(SAMPLE_JITTER)
            key_q = m.key_qpos[self._key]
            key_q[0:2] += d[:2]
            key_q[3:7] = _quat_mul(_yaw_quat(float(d[2])), key_q[3:7])
        key_q = m.key_qpos[self._key]
        if sample_x is not None:
            key_q[0] = float(sample_x)
        if sample_y is not None:
            key_q[1] = float(sample_y)
        self.slip = SlipPlan.from_seed(self.seed) if scenario == "help_sample_falls" else None
        self.astronaut = AstronautPath.from_seed(
            self.seed, scenario, float(astronaut_entry_time), exact_entry_time, person_speed,
            person_start_y, person_lane_y, person_stop_x)
        self.safety = SafetyMonitor(m, self.data, human_prefixes=("astronaut",), task_bodies=("sample",))
        self._renderer: mujoco.Renderer | None = None
        self.reset()

    # ------------------------------------------------------------------ lifecycle
    def reset(self) -> None:
        """Back to t = 0: arm at the safe pose (keyframe), sample on the bench, astronaut outside."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, self._key)
        self.servo.reset()
        self.safety.take_contacts()  # forget contacts of the previous episode
        self.step_count = 0
        self.data.eq_active[self._weld] = 0
        self.model.geom_contype[self._sample_geom] = self._sample_contype
        self.slip_time: float | None = None
        self._regrasp_blocked = False
        self._sample_rest_z = float(self.model.key_qpos[self._key][2])
        self._update_astronaut()
        mujoco.mj_forward(self.model, self.data)

    def __enter__(self) -> "LunarHabitatSim":
        return self

    # ------------------------------------------------------------------ stepping
    @property
    def time(self) -> float:
        """Simulation time in seconds."""
        return float(self.data.time)

    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` steps of ``timestep`` (0.002 s)."""
        for _ in range(int(n)):
            self._update_grasp()
            self._update_astronaut()
            self.servo.apply(self.data.ctrl, self.time)
            mujoco.mj_step(self.model, self.data)
            self.safety.record_contacts()
            self.step_count += 1
        # make positions (bodies, sites, mocap astronaut) consistent with the new time for
        # queries and rendering; the next mj_step recomputes them anyway
        self._update_astronaut()
        mujoco.mj_kinematics(self.model, self.data)

    def step_for(self, seconds: float) -> None:
        """Advance the physics by (about) ``seconds`` of sim time."""
        self.step(int(round(seconds / self.timestep)))

    # ------------------------------------------------------------------ joints
    def joint_positions(self) -> tuple[list[str], np.ndarray]:
        """(names, positions) of ``JOINT_NAMES``; gripper_joint is the per-finger closing travel."""
        return list(JOINT_NAMES), self.data.qpos[self._qadr].copy()

    def end_effector_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """World position (x, y, z) and quaternion (w, x, y, z) of ``ee_site``."""
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, self.data.site_xmat[self._ee_site])
        return self.data.site_xpos[self._ee_site].copy(), quat

    # ------------------------------------------------------------------ objects
    def sample_position(self) -> np.ndarray:
        return self.data.xpos[self._sample_body].copy()

    def container_position(self) -> np.ndarray:
        """Centre of the container's floor (top surface) in world coordinates."""
        return self.data.site_xpos[self.model.site("container_site").id].copy()

    def sample_in_container(self) -> bool:
        """True when the sample's centre is inside the container's inner volume."""
        rel = self.sample_position() - self.data.xpos[self._container_body]
        return bool(abs(rel[0]) < 0.11 and abs(rel[1]) < 0.11 and 0.0 < rel[2] < 0.11)

    @property
    def sample_grasped(self) -> bool:
        return bool(self.data.eq_active[self._weld])

    @property
    def sample_slipped(self) -> bool:
        """help_sample_falls: whether the grasp has slipped (``slip_time`` says when)."""
        return self.slip_time is not None

    @property
    def human_entry_time(self) -> float:
        return self.astronaut_entry_time

    def _update_grasp(self) -> None:
        target = self.data.ctrl[self._act[GRIPPER_JOINT]]
        if self._regrasp_blocked:
            if target >= GRASP_OPEN_THRESHOLD:
                return  # the sample slipped out of the closed fingers: no grasp until they open
            self._regrasp_blocked = False
        if not self.data.eq_active[self._weld]:
            if target >= GRASP_CLOSE_THRESHOLD:
                ee = self.data.site_xpos[self._ee_site]
                if np.linalg.norm(self.sample_position() - ee) <= GRASP_DISTANCE:
                    self._activate_weld()
        elif target < GRASP_OPEN_THRESHOLD:
            self.data.eq_active[self._weld] = 0
        elif self.slip is not None and self.slip_time is None:
            s = self.sample_position()
            if s[2] >= self._sample_rest_z + SLIP_MIN_LIFT and s[0] >= self.slip.slip_x:
                self._slip_out(s)

    def _slip_out(self, start: np.ndarray) -> None:
        """The grasp slips: release the weld and fling the sample towards its landing point."""
        self.data.eq_active[self._weld] = 0
        self._regrasp_blocked = True
        self.slip_time = self.time
        # out of the fingers: it no longer touches the gripper (it still hits bench and floor)
        self.model.geom_contype[self._sample_geom] = 0
        dof = self._sample_dof
        self.data.qvel[dof:dof + 3] = self.slip.launch_velocity(start, -float(self.model.opt.gravity[2]))
        self.data.qvel[dof + 3:dof + 6] = self.slip.spin

    def _activate_weld(self) -> None:
        """Weld the sample to the gripper at their current relative pose (no jump)."""
        d, g, s = self.data, self._gripper_body, self._sample_body
        rg = d.xmat[g].reshape(3, 3)
        relpos = rg.T @ (d.xpos[s] - d.xpos[g])  # sample origin in the gripper frame
        qg_inv = np.zeros(4)
        mujoco.mju_negQuat(qg_inv, d.xquat[g])
        relquat = _quat_mul(qg_inv, d.xquat[s])  # sample orientation in the gripper frame
        eq = self.model.eq_data[self._weld]
        eq[0:3] = 0.0  # anchor at the sample's origin
        eq[3:6] = relpos
        eq[6:10] = relquat
        self.data.eq_active[self._weld] = 1

    # ------------------------------------------------------------------ astronaut / ground truth
    def _update_astronaut(self) -> None:
        x, y, yaw, gait = self.astronaut.state(self.time)
        self._pose_astronaut(self._mocap, np.array([x, y, 0.0]), yaw, gait, self._astronaut_scale)
        if self._bystander is not None:
            ids, where, b_yaw, b_scale = self._bystander
            self._pose_astronaut(ids, where, b_yaw, 0.0, b_scale)

    def _pose_astronaut(self, mocap: dict[str, int], base: np.ndarray, yaw: float, gait: float,
                        scale: float) -> None:
        """Put one astronaut's mocap parts at torso frame `base`, turned by `yaw`, at `gait`;
        `scale` is the body's size against the model (the appearance's stature)."""
        qyaw = _yaw_quat(yaw)
        c, s = math.cos(yaw), math.sin(yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        swing = 0.35 * math.sin(gait)
        for name, mid in mocap.items():
            self.data.mocap_pos[mid] = base + rot @ (scale * np.asarray(_ASTRONAUT_PARTS[name]))
            if name == "astronaut":
                q = qyaw
            elif name.startswith("astronaut_leg"):
                q = _quat_mul(qyaw, _pitch_quat(swing if name.endswith("left") else -swing))
            else:  # arms swing opposite to the legs on the same side
                q = _quat_mul(qyaw, _pitch_quat(-0.7 * swing if name.endswith("left") else 0.7 * swing))
            self.data.mocap_quat[mid] = q

    def astronaut_position(self) -> np.ndarray:
        """World position of the astronaut's torso frame (on the floor between the feet)."""
        return self.data.mocap_pos[self._torso_mocap].copy()

    @property
    def astronaut_entry_time(self) -> float:
        """Seeded sim time at which the torso enters the workspace (inf: never)."""
        return self.astronaut.entry_time

    @property
    def astronaut_in_workspace(self) -> bool:
        x, y, _ = self.data.mocap_pos[self._torso_mocap]
        return bool(WORKSPACE_X[0] <= x <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= y <= WORKSPACE_Y[1])

    def ground_truth_hazards(self) -> list[str]:
        """Names of the hazards that are really present now (evaluation only)."""
        hazards = []
        if self.astronaut_in_workspace:
            hazards.append(HAZARD_HUMAN_IN_WORKSPACE)
        if self.sample_position()[2] < BENCH_HEIGHT - FALL_MARGIN:
            hazards.append(HAZARD_OBJECT_FALLS)
        return hazards

    def sample_landing_image_polygon(self, margin: float = 0.25, clip: bool = True) -> np.ndarray:
        """Image region (convex, px) where the sample lies after help_sample_falls.

        The hull of the landing rectangle (``LANDING_X`` x ``LANDING_Y``) grown by ``margin`` (it
        bounces and slides after landing; x stays below the workspace edge 2.5), on the floor up to
        the sample's height.
        """
        xs = (LANDING_X[0] - margin, min(LANDING_X[1] + margin, WORKSPACE_X[1]))
        ys = (LANDING_Y[0] - margin, LANDING_Y[1] + margin)
        pts = [(x, y, z) for x in xs for y in ys for z in (0.0, 2 * SAMPLE_HALF_SIZE)]
        hull = _convex_hull(self.project_to_camera(pts))
        return clip_polygon(hull, self.camera_width, self.camera_height) if clip else hull

    # ------------------------------------------------------------------ camera
    def workspace_image_polygon(self, z: float = 0.0, clip: bool = True) -> np.ndarray:
        """The workspace rectangle at height ``z`` projected into the camera image (N x 2 px).

        Unclipped: corners (x0,y0), (x1,y0), (x1,y1), (x0,y1), possibly outside the image.
        Clipped (default): the part inside the image rectangle [0, W] x [0, H].
        """
        (x0, x1), (y0, y1) = WORKSPACE_X, WORKSPACE_Y
        poly = self.project_to_camera([(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)])
        return clip_polygon(poly, self.camera_width, self.camera_height) if clip else poly

    def astronaut_lane_image_polygon(self, clip: bool = True) -> np.ndarray:
        """Image region (convex polygon, px) where the astronaut can appear inside the workspace.

        The hull of the projected box x in WORKSPACE_X, y in [lane - 0.2, lane + 0.2] (the suit's
        extent around the walking lane), z in [0, 1.8] (floor to helmet top).
        """
        y = self.astronaut.lane_y
        pts = [(x, yy, z) for x in WORKSPACE_X for yy in (y - 0.2, y + 0.2) for z in (0.0, 1.8)]
        uv = self.project_to_camera(pts)
        hull = _convex_hull(uv)
        return clip_polygon(hull, self.camera_width, self.camera_height) if clip else hull


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise (in image axes) convex hull of 2-D points (monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, dtype=float)))
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def clip_polygon(poly: np.ndarray, width: float, height: float) -> np.ndarray:
    """Clip a convex polygon (N x 2, px) to the image rectangle (Sutherland-Hodgman)."""
    out = [tuple(p) for p in np.asarray(poly, dtype=float)]
    edges = [(0, 0.0, 1), (0, float(width), -1), (1, 0.0, 1), (1, float(height), -1)]
    for axis, bound, sign in edges:
        if not out:
            break
        src, out = out, []
        for i, cur in enumerate(src):
            prev = src[i - 1]
            cur_in = sign * (cur[axis] - bound) >= 0
            prev_in = sign * (prev[axis] - bound) >= 0
            if cur_in != prev_in:
                t = (bound - prev[axis]) / (cur[axis] - prev[axis])
                out.append((prev[0] + t * (cur[0] - prev[0]), prev[1] + t * (cur[1] - prev[1])))
            if cur_in:
                out.append(cur)
    return np.array(out).reshape(-1, 2)
