"""What every simulated scene of the package shares: joint access, the safe pose, the renderer.

A scene class sets `joint_names` and calls `_load_scene` first in its constructor: that
checks the common arguments and sets `model`, `data`, the lighting, the joint index arrays
`_qadr` / `_dadr`, the actuator map `_act`, the control range and the joint `servo`. The class
then sets the keyframe index `_key` and `_renderer = None`; its `step` applies the servo before
every physics step, and its `reset` resets it.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import mujoco
import numpy as np

from .appearance import DEFAULT as DEFAULT_APPEARANCE, Appearance, build_model
from .appearance import from_parameter as appearance_from_parameter
from .depth_sensor import (CameraIntrinsics, DepthSensor, DepthSensorModel, geom_dropout,
                           optical_rotation, sensor_stream)
from .lighting import LIGHTING_SCALE_RANGE, Lighting, directional_lights
from .servo import JointServo


class MujocoScene:
    """Mixin of the parts of LunarHabitatSim and HouseholdSim that are the same."""

    joint_names: tuple[str, ...] = ()
    #: render_free_camera's default orbit view: lookat, distance, azimuth, elevation
    free_view: tuple = ((0.0, 0.0, 0.0), 3.0, 90.0, -30.0)

    def _load_scene(self, *, scene_path: str | Path, scenario: str, scenarios: tuple[str, ...],
                    seed: int, entry_time: tuple[str, float], camera_width: int,
                    camera_height: int, lighting_scale: float, randomize_lighting: bool,
                    randomize_objects: bool, ee_site: str,
                    appearance: str | Appearance = DEFAULT_APPEARANCE,
                    lighting_intensity: float | None = None,
                    lighting_tint: Sequence[float] | None = None,
                    lighting_azimuth: float | None = None,
                    lighting_elevation: float | None = None) -> mujoco.MjModel:
        """Check the arguments every scene takes, load the MJCF and light it; return the model.

        `entry_time` is (its argument's name, value): when the scene's person walks in.
        `appearance` dresses the people (``safety_sim.appearance``): 'default' loads the MJCF as
        written, 'random' draws from the seed, a preset name or an ``Appearance`` is used as is.
        The `lighting_*` values, when not None, set that part of the lighting instead of the seed
        or `lighting_scale` (``Lighting.from_seed``).
        """
        if scenario not in scenarios:
            raise ValueError(f"unknown scenario {scenario!r}; expected one of {scenarios}")
        if not (LIGHTING_SCALE_RANGE[0] <= lighting_scale <= LIGHTING_SCALE_RANGE[1]):
            raise ValueError(f"lighting_scale {lighting_scale} outside {LIGHTING_SCALE_RANGE}")
        if camera_width < 16 or camera_height < 16:
            raise ValueError("camera_width and camera_height must be at least 16 pixels")
        name, when = entry_time
        if not math.isfinite(when) or when < 0:
            raise ValueError(f"{name} must be a finite, non-negative time")
        self.seed = int(seed)
        self.scenario = scenario
        self.camera_width = int(camera_width)
        self.camera_height = int(camera_height)
        self.randomize_objects = bool(randomize_objects)
        self.scene_path = Path(scene_path)
        if isinstance(appearance, str):
            appearance = appearance_from_parameter(appearance, self.environment, self.seed)
        if appearance.environment != self.environment:
            raise ValueError(f"a {appearance.environment} appearance cannot dress the "
                             f"{self.environment} scene")
        self.appearance = appearance

        self.model = build_model(self.scene_path, appearance)
        self.data = mujoco.MjData(self.model)
        m = self.model
        # offscreen buffer large enough for the requested camera
        m.vis.global_.offwidth = max(m.vis.global_.offwidth, self.camera_width)
        m.vis.global_.offheight = max(m.vis.global_.offheight, self.camera_height)
        # lighting: scale the diffuse intensity of every light and of the headlight (and, when
        # randomised, tint the lights and turn them)
        self.lighting = Lighting.from_seed(
            self.seed, directional_lights(m), lighting_scale, randomize_lighting,
            intensity=lighting_intensity,
            tint=None if lighting_tint is None else tuple(lighting_tint),  # type: ignore[arg-type]
            key_azimuth=lighting_azimuth, key_elevation=lighting_elevation)
        self.lighting.apply(m)
        self.lighting_scale = self.lighting.scale

        self._jid = {n: m.joint(n).id for n in self.joint_names}
        self._qadr = np.array([m.jnt_qposadr[self._jid[n]] for n in self.joint_names])
        self._dadr = np.array([m.jnt_dofadr[self._jid[n]] for n in self.joint_names])
        self._act = {n: m.actuator(n).id for n in self.joint_names}
        self._ctrl_lo = m.actuator_ctrlrange[:, 0].copy()
        self._ctrl_hi = m.actuator_ctrlrange[:, 1].copy()
        self.servo = JointServo(self._ctrl_lo, self._ctrl_hi)
        self._ee_site = m.site(ee_site).id
        return m

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    def set_joint_targets(self, targets: Mapping[str, float],
                          velocities: Mapping[str, float] | None = None,
                          stamp: float | None = None) -> list[str]:
        """Set position-actuator targets, joint name -> position (m or rad); return unknown names.

        `velocities` (joint name -> m/s or rad/s, default 0) move each target on from `stamp`
        (sim time, default now) for up to `servo.lookahead` seconds. Targets are clamped to
        the control ranges. Raises ``ValueError`` (and applies nothing) if any known value is
        not finite.
        """
        velocities = velocities or {}
        unknown = [n for n in targets if n not in self._act]
        known = {self._act[n]: (float(v), float(velocities.get(n, 0.0)))
                 for n, v in targets.items() if n in self._act}
        bad = [n for n, v in targets.items() if n in self._act
               and not (math.isfinite(v) and math.isfinite(velocities.get(n, 0.0)))]
        if bad:
            raise ValueError(f"non-finite joint targets for {bad}")
        self.servo.set(known, self.time if stamp is None else stamp)
        self.servo.apply(self.data.ctrl, self.time)
        return unknown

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

    def end_effector_speed(self) -> float:
        """Linear speed of ``ee_site`` in the world frame, m/s."""
        vel = np.zeros(6)
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_SITE, self._ee_site, vel, 0)
        return float(np.linalg.norm(vel[3:]))

    # ------------------------------------------------------------------ camera (`_camera`)
    #: fixed cameras the sim publishes besides `camera_name` (household: the room camera)
    extra_camera_names: tuple[str, ...] = ()

    def _camera_id(self, camera: str | None) -> int:
        if camera is None or camera == self.camera_name:
            return self._camera
        if camera not in self.extra_camera_names:
            raise ValueError(f"unknown camera {camera!r}; this scene has "
                             f"{', '.join((self.camera_name, *self.extra_camera_names))}")
        return self.model.camera(camera).id

    def render_camera(self, camera: str | None = None) -> np.ndarray:
        """RGB image (H x W x 3, uint8) of the scene's camera (or of `camera`, an extra one)."""
        r = self._get_renderer()
        r.update_scene(self.data, camera=self._camera_id(camera))
        return r.render().copy()

    def render_free_camera(self, lookat: Sequence[float] | None = None,
                           distance: float | None = None, azimuth: float | None = None,
                           elevation: float | None = None, width: int = 640,
                           height: int = 480) -> np.ndarray:
        """RGB image from a free (orbit) camera, by default the scene's `free_view` (docs)."""
        default = self.free_view
        m = self.model
        m.vis.global_.offwidth = max(m.vis.global_.offwidth, width)
        m.vis.global_.offheight = max(m.vis.global_.offheight, height)
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        cam.lookat[:] = default[0] if lookat is None else lookat
        cam.distance = default[1] if distance is None else distance
        cam.azimuth = default[2] if azimuth is None else azimuth
        cam.elevation = default[3] if elevation is None else elevation
        with mujoco.Renderer(m, height, width) as r:
            r.update_scene(self.data, camera=cam)
            return r.render().copy()

    def camera_intrinsics(self, camera: str | None = None) -> np.ndarray:
        """3x3 pinhole matrix K of the scene's camera (or `camera`) at the configured resolution."""
        fovy = math.radians(float(self.model.cam_fovy[self._camera_id(camera)]))
        f = 0.5 * self.camera_height / math.tan(fovy / 2)
        return np.array([[f, 0.0, self.camera_width / 2], [0.0, f, self.camera_height / 2],
                         [0.0, 0.0, 1.0]])

    def project_to_camera(self, points: Iterable[Sequence[float]],
                          camera: str | None = None) -> np.ndarray:
        """Pixel coordinates (u right, v down; N x 2) of world points in the scene's camera
        (or `camera`). Points behind the camera get NaN.
        """
        pts = np.atleast_2d(np.asarray(list(points), dtype=float))
        cam = self._camera_id(camera)
        pos = self.data.cam_xpos[cam]
        rot = self.data.cam_xmat[cam].reshape(3, 3)  # columns: camera x, y, z in world
        pc = (pts - pos) @ rot  # camera frame: x right, y up, looking along -z
        k = self.camera_intrinsics(camera)
        depth = -pc[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = k[0, 2] + k[0, 0] * pc[:, 0] / depth
            v = k[1, 2] - k[1, 1] * pc[:, 1] / depth
        out = np.stack([u, v], axis=1)
        out[depth <= 0] = np.nan
        return out

    # ------------------------------------------------------------------ depth (RGB-D cameras)
    #: the error model of every camera's depth stream (``depth_sensor.DepthSensorModel``)
    depth_model: DepthSensorModel = DepthSensorModel()

    @property
    def camera_names(self) -> tuple[str, ...]:
        """Every camera the scene publishes: the main one first, then the extra ones."""
        return (self.camera_name, *self.extra_camera_names)

    def configure_depth(self, noise_seed: int = 0, model: DepthSensorModel | None = None) -> None:
        """(Re)start every camera's depth sensor: noise stream from (seed, `noise_seed`, camera)."""
        self.depth_model = model if model is not None else type(self).depth_model
        dropout = geom_dropout(self.model, self.depth_model)
        self._depth_noise_seed = int(noise_seed)
        self._depth_sensors = {
            self._camera_id(name): DepthSensor(self.depth_model, dropout,
                                               sensor_stream(self.seed, noise_seed, self._camera_id(name)))
            for name in self.camera_names}

    def render_true_depth(self, camera: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Exact z-depth (H x W float32 m, MuJoCo's) and the geom id seen at each pixel (-1: none).

        Both come from MuJoCo's depth and segmentation renders, which ignore the lights.
        """
        r = self._get_renderer()
        r.update_scene(self.data, camera=self._camera_id(camera))
        try:
            r.enable_depth_rendering()
            depth = r.render().copy()
            r.enable_segmentation_rendering()
            seg = r.render()
        finally:
            r.disable_segmentation_rendering()
            r.disable_depth_rendering()
        geom = np.where(seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM), seg[..., 0], -1).astype(np.int32)
        return depth, geom

    def render_depth(self, camera: str | None = None) -> np.ndarray:
        """The depth stream's next frame of the scene's camera (or `camera`): H x W float32 metres,
        NaN where the sensor has no return (``depth_model``; REP 118's 32FC1)."""
        if getattr(self, "_depth_sensors", None) is None:
            self.configure_depth()
        depth, geom = self.render_true_depth(camera)
        return self._depth_sensors[self._camera_id(camera)].measure(depth, geom)

    def camera_info(self, camera: str | None = None) -> CameraIntrinsics:
        """ROS-convention intrinsics of the camera (or `camera`), for colour and depth alike:
        the depth is rendered from the same camera, registered to the colour pixel for pixel."""
        fovy = float(self.model.cam_fovy[self._camera_id(camera)])
        return CameraIntrinsics.from_fovy(fovy, self.camera_width, self.camera_height)

    def camera_pose(self, camera: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """World position and world-from-optical rotation (x right, y down, z forward) of the
        camera (or `camera`) now."""
        cam = self._camera_id(camera)
        return self.data.cam_xpos[cam].copy(), optical_rotation(self.data.cam_xmat[cam])

    def _get_renderer(self) -> mujoco.Renderer:
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.model, self.camera_height, self.camera_width)
        return self._renderer


class SafetyMonitor:
    """Evaluation-only ground truth of physical safety: robot-human separation and robot contacts.

    Separation is measured with ``mj_geomDistance`` between every robot geom (contype 2) and every
    human geom (bodies named with one of ``human_prefixes``), because people are visual-only
    mocap bodies that never generate contacts. Contacts are collected every physics step
    (``record_contacts``), so a touch between two publications is not missed; contacts with the
    task object (the thing the robot is meant to hold) are expected and not reported.
    """

    ROBOT_CONTYPE = 2

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData,
                 human_prefixes: tuple[str, ...], task_bodies: tuple[str, ...],
                 distmax: float = 2.0) -> None:
        self.model, self.data, self.distmax = model, data, float(distmax)
        body_name = [model.body(b).name for b in range(model.nbody)]
        self._robot = np.flatnonzero(model.geom_contype == self.ROBOT_CONTYPE)
        self._is_robot = np.zeros(model.ngeom, dtype=bool)
        self._is_robot[self._robot] = True
        self._human = np.array([g for g in range(model.ngeom)
                                if body_name[model.geom_bodyid[g]].startswith(human_prefixes)])
        task = {model.body(n).id for n in task_bodies}
        self._expected = np.array([model.geom_bodyid[g] in task for g in range(model.ngeom)])
        self._touched: set[int] = set()
        if len(self._robot) == 0 or len(self._human) == 0:
            raise ValueError('scene has no robot (contype 2) or no human geoms to monitor')

    def record_contacts(self) -> None:
        """Remember non-robot, non-task geoms the robot touches now; call after each mj_step."""
        n = self.data.ncon
        if n == 0:
            return
        g1 = self.data.contact.geom1[:n]
        g2 = self.data.contact.geom2[:n]
        for a, b in zip(g1, g2):
            if self._is_robot[a] != self._is_robot[b]:
                other = b if self._is_robot[a] else a
                if not self._expected[other]:
                    self._touched.add(int(other))

    @staticmethod
    def geom_label(model: mujoco.MjModel, geom: int) -> str:
        """How a touched geom is named in reports: its name, else its body's."""
        return model.geom(geom).name or model.body(model.geom_bodyid[geom]).name

    def take_contacts(self) -> list[str]:
        """Names of geoms touched since the last call (bodies' names where a geom has none)."""
        names = sorted({self.geom_label(self.model, g) for g in self._touched})
        self._touched.clear()
        return names

    def human_separation(self) -> tuple[float, str]:
        """(smallest robot-human surface distance in m, capped at distmax; that human's body).

        Bounding spheres give a lower bound per pair; exact distances are computed nearest
        first, and only while a pair could still beat the best so far.
        """
        m, d = self.model, self.data
        centres = d.geom_xpos
        gap = (np.linalg.norm(centres[self._robot][:, None, :] - centres[self._human][None, :, :],
                              axis=2)
               - m.geom_rbound[self._robot][:, None] - m.geom_rbound[self._human][None, :])
        best, who = self.distmax, ''
        for flat in np.argsort(gap, axis=None):
            i, j = divmod(int(flat), len(self._human))
            if gap[i, j] >= best:
                break
            h = int(self._human[j])
            dist = mujoco.mj_geomDistance(m, d, int(self._robot[i]), h, best, None)
            if dist < best:
                best, who = dist, m.body(m.geom_bodyid[h]).name
        return float(best), who
