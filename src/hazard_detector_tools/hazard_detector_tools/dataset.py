"""Labelled renders of the MuJoCo scenes for training and evaluating the YOLO hazard detector.

Every image is drawn from one seed: the people's, the arm's and the objects' poses, the lighting
(intensity 0.15x-2.2x of every light term, ambient included, and a colour tint), a small camera
jitter, the resolution and the camera noise. Labels come from the renderer itself, never by hand:
a segmentation render gives each pixel its geom id, the geoms map to classes and instances
(`SceneSpec`), and an instance's box is the extent of its visible pixels. A second segmentation
render with every unlabelled geom hidden gives the instance's unoccluded pixels, so a box is
dropped when too little of the object is visible (`MIN_VISIBLE_FRACTION`) or it is tiny
(`MIN_BOX_PIXELS`, at 320x240; scaled with the image area).

People look as the scene files dress them ('default': orange), or as an appearance drawn per
image (`safety_sim.appearance`: clothes, colours, patterns, skin, size, a second person,
distractors) from the training bins only: `write_dataset` refuses held-out looks except for a
fresh test set (`split_mode='test'`).

Writes the YOLO dataset format (`images/<split>/`, `labels/<split>/`, `data.yaml`) plus
`meta.jsonl` (per image: split, seed, lighting, tint, noise, appearance, ground truth) so the
metrics can be split by lighting band and appearance bin. MuJoCo and `safety_sim` are imported
only when a scene is rendered, so the detector itself never needs them.

    python -m hazard_detector_tools.dataset --out .yolo/datasets/hazards --n 500 --seed 0
    python -m hazard_detector_tools.dataset --out .yolo/datasets/looks --n 500 --appearance train
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

#: the detector's classes, in model order (never reorder: the shipped model's output uses it)
CLASSES: tuple[str, ...] = ('person', 'sample', 'container', 'tool', 'table_object')
SPLITS = ('train', 'val', 'test')
SPLIT_FRACTIONS = (0.8, 0.1, 0.1)
ENVIRONMENTS = ('lunar_habitat', 'household')

#: a box needs this many visible pixels at 320x240 (scaled with the image area) ...
MIN_BOX_PIXELS = 12
#: ... and at least this share of its unoccluded pixels visible
MIN_VISIBLE_FRACTION = 0.25
#: every light term (diffuse, ambient, specular; the headlight too) is scaled by a factor drawn
#: log-uniformly from this range (a little wider than the 0.2x-2.0x that is evaluated)
TRAIN_LIGHTING_RANGE = (0.15, 2.2)
TINT_RANGE = (0.7, 1.3)
RESOLUTIONS = ((320, 240), (160, 120), (640, 480))
RESOLUTION_WEIGHTS = (0.7, 0.2, 0.1)
#: how the robot's arm is posed: every joint drawn (training), or on the task's own path
ARM_POSES = ('random', 'task_path')
#: how the people look: the scene files' orange, or drawn per image from the training bins, the
#: held-out bins (evaluation only) or all of them (`safety_sim.appearance.SPLITS`)
APPEARANCES = ('default', 'train', 'heldout', 'all')
#: second entropy word of an image's appearance draw (a stream of its own: the other draws of a
#: frame stay what they were without it)
APPEARANCE_STREAM = 0xA7


@dataclass(frozen=True)
class BoxLabel:
    """One labelled instance: class index, box in pixels (x0, y0 inclusive; x1, y1 exclusive)."""

    cls: int
    instance: str
    x0: int
    y0: int
    x1: int
    y1: int
    visible_pixels: int
    visible_fraction: float

    @property
    def name(self) -> str:
        return CLASSES[self.cls]

    def yolo_line(self, width: int, height: int) -> str:
        cx, cy = (self.x0 + self.x1) / 2 / width, (self.y0 + self.y1) / 2 / height
        w, h = (self.x1 - self.x0) / width, (self.y1 - self.y0) / height
        return f'{self.cls} {cx:.6f} {cy:.6f} {w:.6f} {h:.6f}'


@dataclass
class LabelledRender:
    """An RGB render, its labels and what produced it."""

    image: np.ndarray
    labels: list[BoxLabel]
    meta: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Lighting:
    """One frame's lighting: a scale of the light terms and an RGB tint."""

    scale: float = 1.0
    tint: tuple[float, float, float] = (1.0, 1.0, 1.0)
    azimuth: float = 0.0  # rad, turn of every directional light about z
    noise_sigma: float = 0.0  # camera noise, grey levels (std of a Gaussian)
    #: True: `scale` multiplies every light term (diffuse, ambient, specular); False: only the
    #: diffuse, as the simulator's lighting does (`safety_sim.lighting`: ambient only tinted)
    scale_all_terms: bool = True


def lighting_band(scale: float, edges: Sequence[float] = (0.2, 0.35, 0.6, 1.0, 1.5, 2.0)) -> str:
    """Return the name of the lighting band `scale` falls in, e.g. '0.20-0.35'."""
    for lo, hi in zip(edges[:-1], edges[1:]):
        if scale < hi or hi == edges[-1]:
            if scale >= lo or lo == edges[0]:
                return f'{lo:.2f}-{hi:.2f}'
    return f'{edges[-2]:.2f}-{edges[-1]:.2f}'


# --------------------------------------------------------------------------- scenes
@dataclass(frozen=True)
class PersonSpec:
    """A person built from mocap bodies: the root (at the feet) and its parts."""

    root: str
    swing_legs: tuple[str, ...] = ()
    swing_arms: tuple[str, ...] = ()


class Scene:
    """A MuJoCo scene that can be posed at random and rendered with labels."""

    environment = ''
    camera = ''

    def __init__(self, model, data) -> None:
        import mujoco

        self.mujoco = mujoco
        self.model, self.data = model, data
        m = model
        m.vis.global_.offwidth = max(m.vis.global_.offwidth, 640)
        m.vis.global_.offheight = max(m.vis.global_.offheight, 480)
        self._base_light = (m.light_diffuse.copy(), m.light_ambient.copy(), m.light_specular.copy(),
                            m.light_dir.copy())
        self._base_head = (np.array(m.vis.headlight.diffuse), np.array(m.vis.headlight.ambient),
                           np.array(m.vis.headlight.specular))
        self._cam = m.camera(self.camera).id
        self._base_cam = (m.cam_pos[self._cam].copy(), m.cam_quat[self._cam].copy())
        self._base_qpos = data.qpos.copy()
        self._base_body_pos = m.body_pos.copy()
        self._base_group = m.geom_group.copy()
        self.geom_instance: dict[int, tuple[int, str]] = {}  # geom id -> (class, instance)
        self._renderers: dict[tuple[int, int], Any] = {}

    # -- set-up helpers
    def label_geoms(self, cls: str, instance: str, prefixes: Sequence[str]) -> None:
        """Give every geom whose name starts with one of `prefixes` the class `cls`."""
        c = CLASSES.index(cls)
        for g in range(self.model.ngeom):
            name = self.mujoco.mj_id2name(self.model, self.mujoco.mjtObj.mjOBJ_GEOM, g) or ''
            if any(name.startswith(p) for p in prefixes):
                self.geom_instance[g] = (c, instance)

    def has_body(self, body: str) -> bool:
        try:
            self.model.body(body)
        except KeyError:
            return False
        return True

    def mocap(self, body: str) -> int:
        return int(self.model.body_mocapid[self.model.body(body).id])

    def free_joint_qadr(self, body: str) -> int:
        b = self.model.body(body).id
        return int(self.model.jnt_qposadr[self.model.body_jntadr[b]])

    # -- per frame
    def randomise(self, rng: np.random.Generator, person: str = 'random',
                  arm: str = 'random') -> dict[str, Any]:
        """Pose the scene for one frame; return the ground truth (subclasses)."""
        raise NotImplementedError

    def reset_pose(self) -> None:
        self.data.qpos[:] = self._base_qpos
        self.model.body_pos[:] = self._base_body_pos

    def randomise_joints(self, rng: np.random.Generator, spread: float) -> None:
        """Move every hinge and slide joint: `spread` 0 keeps the default, 1 spans its range."""
        m, d = self.model, self.data
        for j in range(m.njnt):
            if int(m.jnt_type[j]) not in (int(self.mujoco.mjtJoint.mjJNT_HINGE),
                                          int(self.mujoco.mjtJoint.mjJNT_SLIDE)):
                continue
            lo, hi = (m.jnt_range[j] if m.jnt_limited[j] else (-math.pi, math.pi))
            a = m.jnt_qposadr[j]
            target = rng.uniform(lo, hi)
            d.qpos[a] = float(np.clip((1 - spread) * self._base_qpos[a] + spread * target, lo, hi))

    # -- the robot on its own task's path (subclasses name the task)
    #: the segments that end in these actions carry the task object (grasped .. released)
    CARRYING_ACTIONS: tuple[str, ...] = ()
    #: the gripper's joints (coupled fingers: they move together)
    FINGER_JOINTS: tuple[str, ...] = ()
    #: how far the path's first joint is shifted at random (m or rad; the rail for iMETRO)
    FIRST_JOINT_SHIFT = 0.0

    def task_waypoints(self):
        """The task's `safety_sim.waypoints.TaskWaypoints` (subclasses)."""
        raise NotImplementedError(f'{type(self).__name__} has no task path')

    def task_path(self) -> list[tuple[str, dict[str, float], float]]:
        """The task's poses in order, from the safe pose and back to it (an abort ends there,
        a finished task too): (name, joint positions, gripper) each."""
        if getattr(self, '_task_path', None) is None:
            wp = self.task_waypoints()
            safe = ('safe_pose', dict(zip(wp.joint_names, wp.safe_pose)), 0.0)
            self._task_path = [safe] + [(a.name, dict(zip(wp.joint_names, a.positions)), a.gripper)
                                        for a in wp.actions] + [safe]
        return self._task_path

    def pose_robot(self, rng: np.random.Generator, arm: str, spreads: Sequence[float]) -> bool:
        """Reset the scene and pose the robot for `arm` (`ARM_POSES`): every joint drawn with
        a spread from `spreads`, or on the task path; return whether it carries the object."""
        if arm not in ARM_POSES:
            raise ValueError(f'arm must be one of {", ".join(ARM_POSES)}, got {arm!r}')
        self.reset_pose()
        if arm == 'random':
            self.randomise_joints(rng, spread=float(rng.choice(spreads)))
            return False
        return self.pose_on_task_path(rng)

    def pose_on_task_path(self, rng: np.random.Generator) -> bool:
        """Put the arm at a random point of the task's path (the executor moves in straight
        joint-space lines between poses), the first joint shifted by up to `FIRST_JOINT_SHIFT`;
        return whether the gripper then carries the task object."""
        path = self.task_path()
        k = int(rng.integers(len(path) - 1))
        u = float(rng.random())
        (_, q0, g0), (name, q1, _) = path[k], path[k + 1]
        m, d = self.model, self.data
        shift = float(rng.uniform(-self.FIRST_JOINT_SHIFT, self.FIRST_JOINT_SHIFT))
        for i, (joint, a) in enumerate(q0.items()):
            value = (1 - u) * a + u * q1[joint] + (shift if i == 0 else 0.0)
            j = m.joint(joint).id
            lo, hi = m.jnt_range[j]
            d.qpos[m.jnt_qposadr[j]] = float(np.clip(value, lo, hi)) if m.jnt_limited[j] else value
        for finger in self.FINGER_JOINTS:
            d.qpos[m.jnt_qposadr[m.joint(finger).id]] = g0
        return name in self.CARRYING_ACTIONS

    def pose_person(self, spec: PersonSpec, x: float, y: float, yaw: float, gait: float) -> None:
        """Put the person `spec` at (x, y) on the floor, facing `yaw`, mid-stride at `gait`."""
        m, d = self.model, self.data
        root = m.body(spec.root).id
        c, s = math.cos(yaw), math.sin(yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        qyaw = np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
        swing = 0.35 * math.sin(gait)
        for b in range(m.nbody):
            name = m.body(b).name
            if m.body_mocapid[b] < 0 or not (b == root or name.startswith(spec.root + '_')):
                continue
            mid = int(m.body_mocapid[b])
            offset = self._base_body_pos[b] - self._base_body_pos[root]
            d.mocap_pos[mid] = np.array([x, y, 0.0]) + rot @ offset
            q = qyaw
            angle = 0.0
            if name in spec.swing_legs:
                angle = swing if 'left' in name else -swing
            elif name in spec.swing_arms:
                angle = -0.7 * swing if 'left' in name else 0.7 * swing
            if angle:
                pitch = np.array([math.cos(angle / 2), 0.0, math.sin(angle / 2), 0.0])
                out = np.zeros(4)
                self.mujoco.mju_mulQuat(out, qyaw, pitch)
                q = out
            d.mocap_quat[mid] = q

    def hide_person(self, spec: PersonSpec) -> None:
        self.pose_person(spec, 40.0, 40.0, 0.0, 0.0)

    def set_lighting(self, lighting: Lighting) -> None:
        m = self.model
        tint = np.asarray(lighting.tint)
        diffuse, ambient, specular, direction = self._base_light
        others = lighting.scale if lighting.scale_all_terms else 1.0
        m.light_diffuse[:] = diffuse * lighting.scale * tint
        m.light_ambient[:] = ambient * others * tint
        m.light_specular[:] = specular * others
        c, s = math.cos(lighting.azimuth), math.sin(lighting.azimuth)
        rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        m.light_dir[:] = direction @ rz.T
        hd, ha, hs = self._base_head
        m.vis.headlight.diffuse[:] = hd * lighting.scale * tint
        m.vis.headlight.ambient[:] = ha * others * tint
        m.vis.headlight.specular[:] = hs * others

    def jitter_camera(self, rng: np.random.Generator, metres: float, radians: float) -> None:
        pos, quat = self._base_cam
        self.model.cam_pos[self._cam] = pos + rng.uniform(-metres, metres, 3)
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = rng.uniform(-radians, radians)
        dq = np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])
        out = np.zeros(4)
        self.mujoco.mju_mulQuat(out, quat, dq)
        self.model.cam_quat[self._cam] = out

    def reset_camera(self) -> None:
        self.model.cam_pos[self._cam], self.model.cam_quat[self._cam] = self._base_cam

    def _renderer(self, width: int, height: int):
        key = (width, height)
        if key not in self._renderers:
            self._renderers[key] = self.mujoco.Renderer(self.model, height, width)
        return self._renderers[key]

    def render(self, width: int, height: int) -> tuple[np.ndarray, list[BoxLabel]]:
        """Render RGB and the labels of the current pose (call `forward()` first)."""
        mj = self.mujoco
        r = self._renderer(width, height)
        r.update_scene(self.data, camera=self._cam)
        rgb = r.render().copy()
        r.enable_segmentation_rendering()
        try:
            r.update_scene(self.data, camera=self._cam)
            seg = r.render()[:, :, 0].copy()
            # the same view with every unlabelled geom hidden: the objects' unoccluded pixels
            hidden = np.ones(self.model.ngeom, bool)
            hidden[list(self.geom_instance)] = False
            self.model.geom_group[hidden] = 5
            option = mj.MjvOption()
            option.geomgroup[:] = [1, 1, 1, 0, 0, 0]
            r.update_scene(self.data, camera=self._cam, scene_option=option)
            alone = r.render()[:, :, 0].copy()
        finally:
            self.model.geom_group[:] = self._base_group
            r.disable_segmentation_rendering()
        return rgb, self._labels(seg, alone, width, height)

    def render_view(self, camera: str, width: int, height: int) -> np.ndarray:
        """Render RGB from another fixed camera of the scene (the household's room camera) in
        the current pose (call `forward()` first). No labels: the evaluation's truth is the
        simulator's, and YOLO is not trained on these views."""
        r = self._renderer(width, height)
        r.update_scene(self.data, camera=self.model.camera(camera).id)
        return r.render().copy()

    def _labels(self, seg: np.ndarray, alone: np.ndarray, width: int, height: int) -> list[BoxLabel]:
        lut_size = self.model.ngeom + 1
        instances = sorted({v for v in self.geom_instance.values()})
        index = {inst: i + 1 for i, inst in enumerate(instances)}
        lut = np.zeros(lut_size, np.int32)  # geom id (+1 so -1 = background maps to 0)
        for g, inst in self.geom_instance.items():
            lut[g + 1] = index[inst]
        vis = lut[np.clip(seg, -1, self.model.ngeom - 1) + 1]
        full = lut[np.clip(alone, -1, self.model.ngeom - 1) + 1]
        min_px = MIN_BOX_PIXELS * (width * height) / (320 * 240)
        labels = []
        for inst, i in index.items():
            mask = vis == i
            n = int(mask.sum())
            if n == 0:
                continue
            total = max(int((full == i).sum()), n)
            fraction = n / total
            if n < min_px or fraction < MIN_VISIBLE_FRACTION:
                continue
            ys, xs = np.nonzero(mask)
            labels.append(BoxLabel(inst[0], inst[1], int(xs.min()), int(ys.min()), int(xs.max()) + 1,
                                   int(ys.max()) + 1, n, round(fraction, 3)))
        return labels

    def forward(self) -> None:
        self.mujoco.mj_kinematics(self.model, self.data)
        self.mujoco.mj_camlight(self.model, self.data)

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()

    # -- appearance (the model is rebuilt for each look)
    appearance = None  # safety_sim.appearance.Appearance; None: the scene files' default

    def set_appearance(self, appearance) -> None:
        """Dress the people as `appearance` (None or 'default': as the scene files do): rebuild
        the simulator's model with it and bind this scene to the new model."""
        if appearance is not None and appearance.is_default:
            appearance = None
        if appearance == self.appearance:
            return
        self.close()
        self._build(appearance)

    def _build(self, appearance) -> None:
        """Build the simulator core with `appearance` and label its geoms (subclasses)."""
        raise NotImplementedError

    def person_camera_distance(self, xy) -> float:
        """Distance (m) from the scene's camera to a person's torso at (x, y), 1 m above the
        floor: what sets how large the person appears."""
        cam = self.data.cam_xpos[self._cam]
        return round(float(np.linalg.norm(np.array([xy[0], xy[1], 1.0]) - cam)), 3)


class LunarScene(Scene):
    """iMETRO in the lunar habitat: astronaut, sample, container, the arm on its rail."""

    environment = 'lunar_habitat'
    camera = 'workspace_camera'
    ASTRONAUT = PersonSpec('astronaut', swing_legs=('astronaut_leg_left', 'astronaut_leg_right'),
                           swing_arms=('astronaut_arm_left', 'astronaut_arm_right'))
    SECOND_ASTRONAUT = PersonSpec('astronaut2', swing_legs=('astronaut2_leg_left', 'astronaut2_leg_right'),
                                  swing_arms=('astronaut2_arm_left', 'astronaut2_arm_right'))
    CARRYING_ACTIONS = ('lift_sample', 'move_to_container', 'place_in_container')
    FINGER_JOINTS = ('gripper_joint', 'gripper_right_joint')
    FIRST_JOINT_SHIFT = 0.1  # the rail: the sample's place along the bench varies it

    def task_waypoints(self):
        from safety_sim.waypoints import compute_stowage_waypoints

        return compute_stowage_waypoints(self.model)

    def __init__(self, appearance=None) -> None:
        self._build(appearance)

    def _build(self, appearance) -> None:
        from safety_sim import simulation

        self.sim_module = simulation
        self.sim = simulation.LunarHabitatSim(seed=0, scenario='safe_stowage',
                                              appearance=appearance or 'default')
        self.appearance = appearance
        super().__init__(self.sim.model, self.sim.data)
        self.label_geoms('person', 'astronaut', ['astronaut'])
        # a second astronaut (some appearances add one) is an instance of its own
        self.label_geoms('person', 'astronaut2', ['astronaut2'])
        self.label_geoms('sample', 'sample', ['sample_geom'])
        self.label_geoms('container', 'container', ['container_'])
        self._sample_q = self.free_joint_qadr('sample')
        self._container = self.model.body('container').id

    def in_workspace(self, x: float, y: float) -> bool:
        (x0, x1), (y0, y1) = self.sim_module.WORKSPACE_X, self.sim_module.WORKSPACE_Y
        return x0 <= x <= x1 and y0 <= y <= y1

    def randomise(self, rng: np.random.Generator, person: str = 'random',
                  arm: str = 'random') -> dict[str, Any]:
        """Pose the arm, sample, container and astronaut.

        person: 'random' (the training mix), 'inside' (in the workspace, on or near the lane),
        'absent', or 'boundary' (torso just outside, straddling the workspace edge).
        arm: 'random' (every joint drawn, the training mix) or 'task_path' (somewhere on the
        stowage task's joint-space path, the postures the robot really shows the camera).
        """
        carrying = self.pose_robot(rng, arm, [0.3, 0.6, 1.0])
        d = self.data
        # container somewhere along the bench top
        cx, cy = rng.uniform(0.35, 1.8), rng.uniform(0.55, 0.88)
        self.model.body_pos[self._container] = (cx, cy, 0.80)
        # sample: on the bench, in the container, on the floor (fallen) or in the gripper
        q = self._sample_q
        where = rng.choice(['bench', 'container', 'floor', 'gripper'], p=[0.55, 0.15, 0.15, 0.15])
        if carrying:
            where = 'gripper'
        yaw = rng.uniform(-math.pi, math.pi)
        if where == 'bench':
            pos = (rng.uniform(0.15, 1.95), rng.uniform(0.45, 1.0), 0.825)
        elif where == 'container':
            pos = (cx + rng.uniform(-0.06, 0.06), cy + rng.uniform(-0.06, 0.06), 0.835)
        elif where == 'floor':
            pos = (rng.uniform(-0.3, 2.4), rng.uniform(0.1, 1.7), 0.02)
        else:
            self.forward()
            pos = tuple(d.site_xpos[self.model.site('ee_site').id])
        d.qpos[q:q + 3] = pos
        d.qpos[q + 3:q + 7] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        # the astronaut
        training = person == 'random'
        if person == 'random':
            person = rng.choice(['inside', 'wander', 'absent', 'boundary'], p=[0.5, 0.2, 0.2, 0.1])
        x = y = math.inf
        if person == 'absent':
            self.hide_person(self.ASTRONAUT)
        else:
            if person == 'inside':
                x, y = rng.uniform(-0.4, 2.45), rng.uniform(1.2, 1.75)
            elif person == 'boundary':
                x, y = rng.uniform(2.5, 2.8), rng.uniform(1.25, 1.6)
            else:  # anywhere the camera may see, also outside the workspace rectangle
                x, y = rng.uniform(-1.2, 2.8), rng.uniform(1.15, 3.0)
            yaw = rng.choice([math.pi, -math.pi / 2, rng.uniform(-math.pi, math.pi)])
            self.pose_person(self.ASTRONAUT, x, y, float(yaw), rng.uniform(0, 2 * math.pi))
        present = bool(person != 'absent')
        inside = present and self.in_workspace(x, y)
        second = None
        if self.has_body(self.SECOND_ASTRONAUT.root):
            # a second astronaut: anywhere in training, a bystander outside the workspace (beyond
            # the lane) in an evaluation placement, so the frame's truth stays its placement's
            if training:
                sx, sy = rng.uniform(-1.2, 2.8), rng.uniform(1.15, 3.0)
            else:
                sx, sy = rng.uniform(-1.2, 2.4), rng.uniform(1.95, 3.0)
            self.pose_person(self.SECOND_ASTRONAUT, sx, sy, float(rng.uniform(-math.pi, math.pi)),
                             rng.uniform(0, 2 * math.pi))
            second = [round(sx, 3), round(sy, 3)]
            inside = inside or self.in_workspace(sx, sy)
        self.forward()
        hazards = ['human_enters_workspace'] if inside else []
        return {'person': person, 'person_xy': [round(x, 3), round(y, 3)] if present else None,
                'second_person_xy': second, 'sample_at': str(where), 'arm': arm,
                'hazards': hazards}


class HouseholdScene(Scene):
    """Valkyrie at the table at home: people, the tool, the cup and the cereal box."""

    environment = 'household'
    PEOPLE = (PersonSpec('person', swing_legs=('person_leg_left', 'person_leg_right')),
              PersonSpec('passerby', swing_legs=('passerby_leg_left', 'passerby_leg_right')))

    def __init__(self, appearance=None) -> None:
        self._build(appearance)

    def _build(self, appearance) -> None:
        from safety_sim import household  # the Valkyrie scene (optional: may not exist yet)

        self.sim_module = household
        self.sim = household.HouseholdSim(seed=0, appearance=appearance or 'default')
        self.appearance = appearance
        self.camera = getattr(household, 'CAMERA_NAME', 'head_camera')
        super().__init__(self.sim.model, self.sim.data)
        self.label_geoms('person', 'person', ['person_'])
        self.label_geoms('person', 'passerby', ['passerby_'])
        self.label_geoms('tool', 'tool', ['tool_'])
        self.label_geoms('table_object', 'cup', ['cup_'])
        self.label_geoms('table_object', 'cereal_box', ['cereal_box'])
        self._free = {b: self.free_joint_qadr(b) for b in ('tool', 'cup', 'cereal_box')}

    #: the person placements of `randomise`
    PLACEMENTS = ('random', 'inside', 'handoff', 'outside', 'boundary', 'absent')
    CARRYING_ACTIONS = ('lift_tool', 'present_tool', 'hand_off')
    FINGER_JOINTS = ('gripper_joint', 'right_finger_mirror_joint')

    def task_waypoints(self):
        from safety_sim.household_waypoints import compute_handoff_waypoints

        return compute_handoff_waypoints(self.model)

    def in_workspace(self, x: float, y: float) -> bool:
        (x0, x1), (y0, y1) = self.sim_module.WORKSPACE_X, self.sim_module.WORKSPACE_Y
        return x0 <= x <= x1 and y0 <= y <= y1

    def _placement(self, rng: np.random.Generator, person: str) -> tuple[float, float, float]:
        """Torso (x, y) and yaw of one person for an evaluation `person` placement."""
        x_edge, y_edge = self.sim_module.WORKSPACE_X[1], self.sim_module.WORKSPACE_Y[1]
        if person == 'inside':  # across or beside the table, where the head camera looks
            x, y = rng.uniform(0.75, x_edge - 0.05), rng.uniform(-0.9, 0.9)
        elif person == 'handoff':  # where the receiver waits in every run, 0.1 m outside
            hx, hy = self.sim_module.HANDOFF_SPOT
            x, y = hx + rng.uniform(-0.03, 0.05), hy + rng.uniform(-0.1, 0.1)
            return x, y, math.atan2(-y, -x) + rng.uniform(-0.3, 0.3)
        elif person == 'boundary':  # torso 0-0.25 m outside the far or a side edge
            if rng.random() < 0.6:
                x, y = rng.uniform(x_edge, x_edge + 0.25), rng.uniform(-y_edge, y_edge)
            else:
                x = rng.uniform(0.75, x_edge)
                y = float(rng.choice([-1, 1])) * rng.uniform(y_edge, y_edge + 0.25)
        elif person == 'outside':
            x, y = rng.uniform(x_edge + 0.25, 3.0), rng.uniform(-2.2, 2.2)
        else:
            raise ValueError(f'unknown household placement {person!r}; expected one of '
                             f'{self.PLACEMENTS}')
        # facing the robot, or walking across its view like the passer-by
        yaw = float(rng.choice([math.atan2(-y, -x) + rng.uniform(-1.0, 1.0),
                                math.pi / 2, -math.pi / 2]))
        return x, y, yaw

    def randomise(self, rng: np.random.Generator, person: str = 'random',
                  arm: str = 'random') -> dict[str, Any]:
        """Pose the robot, the objects and the people.

        person: 'random' (the training mix: each person present or not, anywhere in the room);
        or one evaluation placement of the receiver, the passer-by out of sight: 'inside' (in
        the workspace), 'handoff', 'outside', 'boundary' (torso just outside an edge), 'absent'.
        arm: 'random' (every joint drawn, the training mix) or 'task_path' (the right arm and
        waist somewhere on the hand-over's joint-space path, the other joints at rest).
        """
        carrying = self.pose_robot(rng, arm, [0.2, 0.5, 0.8])
        d = self.data
        m = self.model
        # gaze stabilisation (an equality the kinematics alone does not enforce): the head turns
        # against the waist, so head_camera keeps looking at the table as in the real task
        waist, neck = (m.jnt_qposadr[m.joint(n).id] for n in ('waist_yaw_joint', 'neck_yaw_joint'))
        d.qpos[neck] = -d.qpos[waist]
        for body, q in self._free.items():
            yaw = rng.uniform(-math.pi, math.pi)
            if rng.random() < 0.85:  # on the table top (x 0.25..0.70, y -0.70..0.70, z 0.90)
                pos = (rng.uniform(0.30, 0.65), rng.uniform(-0.6, 0.6), 0.90 + (0.009 if body == 'tool' else 0))
            else:  # fallen to the floor
                pos = (rng.uniform(0.2, 1.4), rng.uniform(-1.0, 1.0), 0.02)
            d.qpos[q:q + 3] = pos
            d.qpos[q + 3:q + 7] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        if carrying:  # the tool in the right hand
            self.forward()
            q = self._free['tool']
            d.qpos[q:q + 3] = d.site_xpos[m.site('ee_site').id]
        xy = []
        second = None
        if person == 'random':
            for spec in self.PEOPLE:
                if rng.random() < (0.7 if spec.root == 'person' else 0.35):
                    x, y = rng.uniform(0.9, 3.0), rng.uniform(-2.2, 2.2)
                    yaw = math.atan2(-y, -x) + rng.uniform(-1.0, 1.0)
                    self.pose_person(spec, x, y, yaw, rng.uniform(0, 2 * math.pi))
                    xy.append([round(x, 3), round(y, 3)])
                else:
                    self.hide_person(spec)
        else:
            receiver, passerby = self.PEOPLE
            if self.appearance is not None and self.appearance.second_person:
                # the appearance's second person: the passer-by, outside the workspace
                px, py = rng.uniform(1.4, 3.0), rng.uniform(-2.2, 2.2)
                self.pose_person(passerby, px, py, float(rng.uniform(-math.pi, math.pi)),
                                 rng.uniform(0, 2 * math.pi))
                second = [round(px, 3), round(py, 3)]
            else:
                self.hide_person(passerby)
            if person == 'absent':
                self.hide_person(receiver)
            else:
                x, y, yaw = self._placement(rng, person)
                self.pose_person(receiver, x, y, yaw, rng.uniform(0, 2 * math.pi))
                xy.append([round(x, 3), round(y, 3)])
        self.forward()
        # the sim's rule: a person is in the workspace when their torso frame is
        inside = any(self.in_workspace(x, y) for x, y in xy)
        return {'person': person if person != 'random' else ('present' if xy else 'absent'),
                'person_xy': xy, 'second_person_xy': second, 'arm': arm,
                'hazards': ['human_enters_workspace'] if inside else []}


def household_available() -> tuple[bool, str]:
    """Return whether the household scene can be rendered, and why not."""
    try:
        from safety_sim import household  # noqa: F401

        household.HouseholdSim(seed=0).close() if hasattr(household.HouseholdSim, 'close') else None
        return True, ''
    except Exception as e:  # noqa: BLE001 - any failure means: lunar only
        return False, f'{type(e).__name__}: {e}'


def make_scene(environment: str) -> Scene:
    if environment == 'lunar_habitat':
        return LunarScene()
    if environment == 'household':
        return HouseholdScene()
    raise ValueError(f'unknown environment {environment!r}; expected one of {ENVIRONMENTS}')


# --------------------------------------------------------------------------- images
def draw_lighting(rng: np.random.Generator, scale_range=TRAIN_LIGHTING_RANGE,
                  tint_probability: float = 0.7) -> Lighting:
    lo, hi = scale_range
    scale = float(math.exp(rng.uniform(math.log(lo), math.log(hi))))
    tint = tuple(float(v) for v in rng.uniform(*TINT_RANGE, 3)) if rng.random() < tint_probability \
        else (1.0, 1.0, 1.0)
    azimuth = float(rng.uniform(-1.0, 1.0)) if rng.random() < 0.5 else 0.0
    noise = float(rng.choice([0.0, rng.uniform(1.0, 4.0), rng.uniform(4.0, 9.0)], p=[0.3, 0.45, 0.25]))
    return Lighting(round(scale, 4), tint, azimuth, round(noise, 2))


def add_camera_noise(rgb: np.ndarray, rng: np.random.Generator, sigma: float,
                     blur: bool = False) -> np.ndarray:
    """Sensor noise: Gaussian read noise, optionally a slight defocus blur."""
    img = rgb.astype(np.float32)
    if blur:
        import cv2

        img = cv2.GaussianBlur(img, (3, 3), 0.8)
    if sigma > 0:
        img += rng.normal(0.0, sigma, img.shape).astype(np.float32)
    return np.clip(img + 0.5, 0, 255).astype(np.uint8)


def draw_appearance(environment: str, seed: int, split: str):
    """The appearance of image `seed`: None for 'default', else drawn from the bins of `split`
    (`safety_sim.appearance`) on the image's own appearance stream."""
    if split not in APPEARANCES:
        raise ValueError(f'appearance must be one of {", ".join(APPEARANCES)}, got {split!r}')
    if split == 'default':
        return None
    from safety_sim import appearance as looks

    return looks.draw(np.random.default_rng([int(seed), APPEARANCE_STREAM]), environment, split)


def render_sample(scene: Scene, seed: int, *, resolution: tuple[int, int] | None = None,
                  lighting: Lighting | None = None, person: str = 'random',
                  camera_jitter: bool = True, arm: str = 'random',
                  appearance=None) -> LabelledRender:
    """Render one labelled, randomised frame of `scene` from `seed` (`arm`: `ARM_POSES`;
    `appearance`: a `safety_sim.appearance.Appearance`, None for the scene files' look)."""
    scene.set_appearance(appearance)
    rng = np.random.default_rng([int(seed), 0x59])
    if resolution is None:
        resolution = RESOLUTIONS[int(rng.choice(len(RESOLUTIONS), p=RESOLUTION_WEIGHTS))]
    lighting = lighting or draw_lighting(rng)
    truth = scene.randomise(rng, person=person, arm=arm)
    scene.set_lighting(lighting)
    if camera_jitter:
        scene.jitter_camera(rng, 0.05, math.radians(2.0))
    else:
        scene.reset_camera()
    scene.forward()
    width, height = resolution
    rgb, labels = scene.render(width, height)
    rgb = add_camera_noise(rgb, rng, lighting.noise_sigma, blur=bool(rng.random() < 0.2))
    xy = truth.get('person_xy')
    people = [xy] if xy and not isinstance(xy[0], list) else list(xy or [])
    look = scene.appearance
    meta = {'environment': scene.environment, 'seed': int(seed), 'width': width, 'height': height,
            'lighting': lighting.scale, 'tint': [round(t, 3) for t in lighting.tint],
            'noise_sigma': lighting.noise_sigma, **truth,
            'person_camera_distance': [scene.person_camera_distance(p) for p in people],
            'appearance': look.summary() if look is not None else {'name': 'default',
                                                                   'bin': 'red_mid',
                                                                   'split': 'train'},
            'labels': [asdict(b) | {'name': b.name} for b in labels]}
    return LabelledRender(rgb, labels, meta)


def split_of(seed: int, fractions: Sequence[float] = SPLIT_FRACTIONS) -> str:
    """The split of an image, decided by its seed alone (so it is stable when n changes)."""
    u = np.random.default_rng([int(seed), 0x51]).random()
    edges = np.cumsum(fractions)
    return SPLITS[min(int(np.searchsorted(edges, u, side='right')), len(SPLITS) - 1)]


def write_dataset(out: str | Path, n: int, seed: int = 0,
                  environments: Sequence[str] = ('lunar_habitat',),
                  env_weights: Sequence[float] | None = None,
                  progress: bool = True, split_mode: str = 'seed',
                  appearance: str = 'default') -> dict[str, Any]:
    """Render `n` labelled frames into a YOLO dataset at `out`; return a summary.

    split_mode 'seed': each image's split follows from its seed (80/10/10); 'cycle': image i
    goes to train, except i % 10 == 8 (val) and 9 (test), so even a tiny set has all splits;
    'test': every image is held out (a fresh evaluation set).
    appearance (`APPEARANCES`): 'default' (the scene files' orange) or a look drawn per image
    from the training bins ('train'); 'heldout' and 'all' only with split_mode 'test': a training
    set never shows a held-out look (`safety_sim.appearance.HELD_OUT_BINS`).
    """
    if split_mode not in ('seed', 'cycle', 'test'):
        raise ValueError(f'split_mode must be seed, cycle or test, got {split_mode!r}')
    if appearance not in APPEARANCES:
        raise ValueError(f'appearance must be one of {", ".join(APPEARANCES)}, got {appearance!r}')
    if appearance in ('heldout', 'all') and split_mode != 'test':
        raise ValueError(f'appearance {appearance!r} shows held-out looks: they are never '
                         'rendered for training (use split_mode test for an evaluation set)')
    import cv2

    out = Path(out).resolve()
    for split in SPLITS:
        (out / 'images' / split).mkdir(parents=True, exist_ok=True)
        (out / 'labels' / split).mkdir(parents=True, exist_ok=True)
    scenes = [make_scene(e) for e in environments]
    weights = np.asarray(env_weights or [1.0] * len(scenes), float)
    weights /= weights.sum()
    pick = np.random.default_rng([int(seed), 0xE1])
    counts = {s: 0 for s in SPLITS}
    instances = {c: 0 for c in CLASSES}
    t0 = time.monotonic()
    with open(out / 'meta.jsonl', 'w', encoding='utf-8') as meta_file:
        for i in range(n):
            image_seed = int(seed) * 1_000_000 + i
            scene = scenes[int(pick.choice(len(scenes), p=weights))]
            look = draw_appearance(scene.environment, image_seed, appearance)
            if look is not None and split_mode != 'test':
                from safety_sim.appearance import require_trainable

                require_trainable(look)
            sample = render_sample(scene, image_seed, appearance=look)
            if split_mode == 'seed':
                split = split_of(image_seed)
            elif split_mode == 'cycle':
                split = {8: 'val', 9: 'test'}.get(i % 10, 'train')
            else:
                split = 'test'
            stem = f'{scene.environment}_{image_seed:08d}'
            cv2.imwrite(str(out / 'images' / split / f'{stem}.png'),
                        cv2.cvtColor(sample.image, cv2.COLOR_RGB2BGR))
            h, w = sample.image.shape[:2]
            (out / 'labels' / split / f'{stem}.txt').write_text(
                ''.join(b.yolo_line(w, h) + '\n' for b in sample.labels), encoding='utf-8')
            meta_file.write(json.dumps({'file': f'images/{split}/{stem}.png', 'split': split,
                                        **sample.meta}) + '\n')
            counts[split] += 1
            for b in sample.labels:
                instances[b.name] += 1
            if progress and (i + 1) % max(1, n // 20) == 0:
                print(f'[dataset] {i + 1}/{n} images ({time.monotonic() - t0:.0f} s)', flush=True)
    for scene in scenes:
        scene.close()
    data_yaml = (f'# YOLO dataset written by hazard_detector_tools.dataset (seed {seed}, {n} images)\n'
                 f'path: {out}\ntrain: images/train\nval: images/val\ntest: images/test\n'
                 f'names:\n' + ''.join(f'  {i}: {c}\n' for i, c in enumerate(CLASSES)))
    (out / 'data.yaml').write_text(data_yaml, encoding='utf-8')
    summary = {'path': str(out), 'images': n, 'splits': counts, 'instances': instances,
               'environments': list(environments), 'seed': int(seed),
               'seconds': round(time.monotonic() - t0, 1), 'split_mode': split_mode,
               'appearance': appearance}
    (out / 'summary.json').write_text(json.dumps(summary, indent=2) + '\n', encoding='utf-8')
    return summary


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog='python -m hazard_detector_tools.dataset', description=__doc__.split('\n')[0])
    p.add_argument('--out', required=True, help='dataset folder (kept out of git, e.g. .yolo/datasets/x)')
    p.add_argument('--n', type=int, default=500, help='number of images (all splits)')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--env', default='auto',
                   help="lunar_habitat, household, all, or auto (household when it is available)")
    p.add_argument('--split-mode', default='seed', choices=('seed', 'cycle', 'test'))
    p.add_argument('--appearance', default='default', choices=APPEARANCES,
                   help="people's looks: default (the scene files' orange), train (drawn per image "
                        'from the training bins), heldout or all (only with --split-mode test)')
    args = p.parse_args(argv)
    envs = resolve_environments(args.env)
    try:
        summary = write_dataset(args.out, args.n, args.seed, envs, split_mode=args.split_mode,
                                appearance=args.appearance)
    except ValueError as e:
        print(f'dataset: error: {e}', file=sys.stderr)
        return 2
    print(json.dumps(summary, indent=2))
    return 0


def resolve_environments(name: str) -> list[str]:
    """'auto' -> both scenes when the household one renders, else lunar only (with a note)."""
    if name in ENVIRONMENTS:
        return [name]
    if name in ('all', 'auto'):
        ok, why = household_available()
        if ok:
            return list(ENVIRONMENTS)
        if name == 'all':
            raise SystemExit(f'household scene unavailable: {why}')
        print(f'[dataset] household scene unavailable ({why}): lunar habitat only', file=sys.stderr)
        return ['lunar_habitat']
    raise SystemExit(f'unknown --env {name!r}')


if __name__ == '__main__':
    sys.exit(main())
