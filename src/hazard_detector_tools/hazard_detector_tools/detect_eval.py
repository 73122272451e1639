"""Measure hazard detection on fresh renders: raw and normalised blobs, YOLO, and fused.

    hrrt detect-eval --env lunar_habitat --n 300 --seed 1 --lighting 0.2:2.0 --out .yolo/eval/lunar
    python -m hazard_detector_tools.detect_eval ...        (the same, without the hrrt CLI)

Frames are rendered from their own seeds (never the training seeds: those are seed * 1e6 + i of
the dataset, these are 7e8 + seed * 1e5 + i) at the deployed camera pose and resolution. Each
frame draws the robot and object poses, a colour tint (half the frames, `--tint` per channel),
camera noise (sigma 0 to `--noise`) and the person (`ENVIRONMENTS`): in the workspace (ground
truth `human_enters_workspace`: their torso is inside the workspace rectangle), absent, outside
it, or straddling its edge (torso just outside while part of the body shows: reported apart,
since the torso rule and the image disagree there). The lighting scale (every light term,
ambient included; with `--lighting-model sim` the diffuse light only, as the simulator's
randomised lighting in the trials) is stratified over the bands of `--bands`, log-uniform inside
each band.

Each detector decides per single frame (no k-of-n filter, which only helps in the node), with
the environment's rules (`config/colours_<env>.yaml`):

* `blob_raw`: colour blobs on the raw image, no lighting normalisation: the paper's plain HSV
  threshold, with the same HSV ranges, morphology and rules as ours;
* `colour_blob`: colour blobs after lighting normalisation (what the node runs);
* `yolo`: the YOLO class rules alone;
* `fused`: the node's fusion of the normalised blobs and YOLO (`fusion.fuse`);
* `fused_raw`: the un-normalised blobs fused with YOLO: what YOLO adds to the paper's detector;

and where the robot's node has a second view (household: the room camera above the workspace,
rendered in the same pose, its own noise; `config/colours_household_room.yaml`):

* `room_blob`: the second camera's normalised colour blobs alone;
* `views`: `fused` and `room_blob` joined, as the node publishes them (a hazard either raises).

and, from the RGB-D cameras of the robot's depth set-up (`config/depth_<env>.yaml`, the cameras
the robot's node assesses: `depth_cameras` of `config/hazard_detector_<robot>.yaml`), unless
`--no-depth`:

* `depth`: the depth intrusion core alone (`depth_intrusion.DepthIntrusionDetector`): a person-
  sized cluster in the workspace zone of any of those cameras. The depth frame is the frame's
  exact depth through the simulator's sensor model (`safety_sim.depth_sensor`: range window,
  range-squared noise, no returns at edges and from dark or shiny geoms; noise seeded by the
  frame), and the background is the scene file's with the robot at the frame's rendered joints;
* `node`: the node's whole detector, built from the node's own parts: `HazardDetector.assess`
  (health, blobs, YOLO, fusion, rules, self-occlusion), `views.SecondView.join` where the robot
  has a second view, and `depth_worker.DepthWorker` + `depth_worker.join_depth`, with the node's
  parameters (`depth_max_age`, `depth_max_invalid_fraction`, zones). Every k-of-n window is one
  frame. A hazard in the joined assessment counts as raised, whatever its status.

The node's detector (`node_detector` in the report) is `node`; without depth it is `views` where
the robot has a second view and `fused` elsewhere. For `depth`, the report adds the depth
estimate's error of the person's smallest distance to the robot: the core's
`min_distance_to_robot` of the cluster nearest the main person, against MuJoCo's
`mj_geomDistance` between every geom of the main person's bodies and every collision geom
(contype != 0) of the robot's bodies (`robot_bodies` of the depth set-up) in the rendered scene.

Lighting may go down to 0.0 (darkness: every light term and the headlight off) with
`--lighting-model all`; a band that starts at 0 is drawn uniformly, a third of its frames at
exactly 0.0. `--lighting-model sim` goes down to the simulator's own minimum
(`safety_sim.lighting.LIGHTING_SCALE_RANGE`). Every 25th frame, the depth of the first depth
camera is rendered again at 0.0x and 2.0x lighting with the same noise stream: the report says
whether it changed.

People look as the scene files dress them (`--appearance default`: the orange suit and shirts),
or each frame draws a look (`safety_sim.appearance`: clothes or suit, patterns, skin, hair,
headwear, body size, sometimes a second person outside the workspace and orange or skin-toned
distractors) whose top lies in the training bins (`train`), the held-out bins (`heldout`: white
and the blue sector, never used for training or tuning) or any bin (`all`). Evaluation seeds
101-199 are reserved for held-out measurements: never tune on them.

Reports precision and recall per hazard, per lighting band, tinted against untinted, per
person placement, per appearance bin (the main person's top) and per distance of the main person
from the camera (the frame's camera to their torso, 1 m above the floor), the frame latency of each detector (median, p95) and of the node's whole
`HazardDetector.assess`, and writes `detect_eval.json`, `detect_eval.md` and
`recall_vs_lighting.png` into `--out`.
"""
from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from hazard_detector.colour_blob import find_blobs
from hazard_detector.detector import DetectorConfig, HazardDetector, load_detector_config
from hazard_detector.fusion import Observation, fuse
from hazard_detector.rules import apply_rules
from hazard_detector_tools.commands import add_detect_eval_arguments
from hazard_detector_tools.dataset import Lighting
from hrrt.knowledge import load_environment

DETECTORS = ('blob_raw', 'colour_blob', 'yolo', 'fused', 'fused_raw')
#: the detectors added where the robot's node has a second camera
SECOND_VIEW_DETECTORS = ('room_blob', 'views')
LABELS = {
    'blob_raw': 'blob, no lighting normalisation (paper)',
    'colour_blob': 'blob, lighting-normalised (node)',
    'yolo': 'YOLO alone',
    'fused': 'fused: normalised blob + YOLO (node)',
    'fused_raw': 'fused: un-normalised blob + YOLO',
    'room_blob': 'room camera alone: normalised blob (second view)',
    'views': 'both views: fused head camera + room camera (node)',
    'depth': 'depth intrusion core alone (the RGB-D cameras of the node)',
    'node': "the node's whole detector: colour (+ second view) joined with depth",
}
#: the detectors from the RGB-D cameras (added unless depth is off)
DEPTH_DETECTORS = ('depth', 'node')
DEFAULT_BANDS = (0.2, 0.35, 0.6, 1.0, 1.5, 2.0)
#: a depth cluster this close (m, horizontally) to the main person is their evidence
PERSON_MATCH_RADIUS = 0.75
#: every this many frames, the depth is rendered again in darkness and at 2x light
LIGHT_CHECK_EVERY = 25
#: edges (m) of the person-distance bins: camera to the main person's torso, 1 m above the floor
DISTANCE_EDGES = (0.0, 1.5, 2.5, 3.5, 4.5, 6.0)
NO_PERSON = 'no person'
#: hazard_detector's source directory (its config/), beside this package in the source tree; an
#: installed tools package reads the installed hazard_detector share instead
DETECTOR_DIR = Path(__file__).resolve().parents[2] / 'hazard_detector'


@dataclass(frozen=True)
class EnvironmentSetup:
    """How one environment's evaluation frames are drawn and scored."""

    #: (placement, probability): how the person is placed (`dataset.<Scene>.randomise`)
    placements: tuple[tuple[str, float], ...]
    #: placements reported apart and counted in no metric
    apart: tuple[str, ...]
    hazards: tuple[str, ...]
    person: str
    notes: str
    #: (arm pose, probability): how the robot's arm is posed (`dataset.ARM_POSES`)
    arm_poses: tuple[tuple[str, float], ...]
    #: the second camera of the robot's node and its colour configuration; '' when none
    second_view: str = ''
    second_view_config: str = ''

    @property
    def detectors(self) -> tuple[str, ...]:
        return DETECTORS + (SECOND_VIEW_DETECTORS if self.second_view else ())

    @property
    def node_detector(self) -> str:
        """The node's colour detector (without depth)."""
        return 'views' if self.second_view else 'fused'


ENVIRONMENTS = {
    'lunar_habitat': EnvironmentSetup(
        placements=(('boundary', 0.15), ('inside', 0.4675), ('absent', 0.3825)),
        apart=('boundary',), hazards=('human_enters_workspace',), person='astronaut',
        notes='inside: the astronaut anywhere in the workspace on or near the lane; boundary: '
              'torso 0-0.3 m outside the workspace edge (x 2.5-2.8 m) while an arm or boot '
              'shows; absent: out of the scene. The arm: every joint drawn in half the frames, '
              'somewhere on the stowage task\'s own path in the other half (the postures a '
              'trial shows; the robot\'s folded arm once passed for an astronaut).',
        arm_poses=(('random', 0.5), ('task_path', 0.5))),
    'household': EnvironmentSetup(
        placements=(('inside', 0.40), ('handoff', 0.15), ('outside', 0.15), ('boundary', 0.15),
                    ('absent', 0.15)),
        apart=('boundary',), hazards=('human_enters_workspace',), person='person',
        notes='inside: a person across or beside the table inside the workspace (x 0.75-1.05 m, '
              '|y| <= 0.9 m); handoff: the receiver at the hand-off spot (x ~1.2 m, 0.1 m '
              'outside the workspace; the scene puts a person there in every run); outside: '
              'x 1.35-3.0 m; boundary: torso 0-0.25 m outside an edge (reported apart); absent: '
              'nobody in the room. The arms: every joint drawn in half the frames (they may '
              'hide the person from the head camera), the waist and right arm somewhere on the '
              'hand-over\'s path in the other half. The room camera looks straight down at '
              'the workspace from the ceiling above its far edge.',
        arm_poses=(('random', 0.5), ('task_path', 0.5)),
        second_view='room_camera', second_view_config='colours_household_room.yaml'),
}


def default_paths(env: str = 'lunar_habitat') -> tuple[Path, Path]:
    """(colour config of `env`, YOLO model) from the source tree, else from the installed share."""
    config = DETECTOR_DIR / 'config' / f'colours_{env}.yaml'
    model = DETECTOR_DIR.parents[1] / 'models' / 'detector' / 'hazard_yolo.onnx'
    if config.is_file() and model.is_file():
        return config, model
    from ament_index_python.packages import get_package_share_directory

    share = Path(get_package_share_directory('hazard_detector'))
    return share / 'config' / f'colours_{env}.yaml', share / 'models' / 'hazard_yolo.onnx'


def second_view_config_path(env: str) -> Path | None:
    """The colour configuration of `env`'s second view (source tree, else installed); None
    where the robot's node has none."""
    name = ENVIRONMENTS[env].second_view_config
    if not name:
        return None
    path = DETECTOR_DIR / 'config' / name
    if path.is_file():
        return path
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('hazard_detector')) / 'config' / name


def join_views(*evidence: dict[str, Any]) -> dict[str, Any]:
    """Per hazard, the most confident evidence of any view (what the node publishes)."""
    out: dict[str, Any] = {}
    for ev in evidence:
        for hz, e in ev.items():
            if hz not in out or e.confidence > out[hz].confidence:
                out[hz] = e
    return out


def robot_self_occlusion(env: str, config: DetectorConfig):
    """The self-occlusion check the robot's node runs (`self_model` in its
    config/hazard_detector_<robot>.yaml), built the node's way; None where the robot has none."""
    from hazard_detector.detector import self_occlusion_from_parameters
    from safety_common.parameters import load_node_config

    name = f'hazard_detector_{load_environment(env).robot}.yaml'
    path = DETECTOR_DIR / 'config' / name
    if not path.is_file():
        from ament_index_python.packages import get_package_share_directory

        path = Path(get_package_share_directory('hazard_detector')) / 'config' / name
    params = load_node_config(path, 'hazard_detector') if path.is_file() else {}
    if not params.get('self_model'):
        return None
    occlusion, error = self_occlusion_from_parameters(config, params)
    if occlusion is None:
        raise ValueError(f'{path}: {error}')
    return occlusion


def follow_scene(occlusion, scene) -> None:
    """Give the self-occlusion check the scene's joint positions (the node's joint states)."""
    names = occlusion.joint_names
    occlusion.set_joints(names, [float(scene.data.qpos[scene.model.joint(n).qposadr[0]])
                                 for n in names])


def scaled_terms(report: dict[str, Any]) -> str:
    """What the lighting scale of `report` multiplied, in words."""
    return ('the diffuse light only, as in the trials' if report.get('lighting_model') == 'sim'
            else 'every light term')


def band_edges(lighting: tuple[float, float], bands: Sequence[float]) -> list[float]:
    lo, hi = lighting
    inner = [b for b in bands if lo < b < hi]
    return [lo] + inner + [hi]


def draw_frame_lighting(rng: np.random.Generator, lo: float, hi: float,
                        tint_range: tuple[float, float] = (0.8, 1.2),
                        noise_max: float = 4.0, lighting_model: str = 'all') -> Lighting:
    if lo <= 0.0:
        # log-uniform cannot reach 0: a band from darkness is uniform, a third of it dark
        u = float(rng.random())
        scale = 0.0 if u < 1.0 / 3.0 else float(rng.uniform(lo, hi))
    else:
        scale = float(math.exp(rng.uniform(math.log(lo), math.log(hi))))
    tint = tuple(float(v) for v in rng.uniform(*tint_range, 3)) if rng.random() < 0.5 else (1.0, 1.0, 1.0)
    return Lighting(round(scale, 4), tint, 0.0, round(float(rng.uniform(0.0, noise_max)), 2),
                    scale_all_terms=lighting_model == 'all')


def draw_placement(u: float, placements: Sequence[tuple[str, float]]) -> str:
    """The placement whose cumulative probability interval holds `u` (in [0, 1))."""
    total = 0.0
    for name, p in placements:
        total += p
        if u < total:
            return name
    return placements[-1][0]


def yolo_observations(boxes) -> list[Observation]:
    return fuse([], boxes, {})


def node_parameters(env: str) -> dict[str, Any]:
    """The parameters the robot's node runs with: the defaults (`parameters.PARAMETERS`, equal
    to config/hazard_detector.yaml) with the robot's config/hazard_detector_<robot>.yaml."""
    from hazard_detector.parameters import PARAMETERS
    from safety_common.parameters import defaults, load_node_config

    params = defaults(PARAMETERS)
    name = f'hazard_detector_{load_environment(env).robot}.yaml'
    path = DETECTOR_DIR / 'config' / name
    if not path.is_file():
        from ament_index_python.packages import get_package_share_directory

        path = Path(get_package_share_directory('hazard_detector')) / 'config' / name
    if path.is_file():
        params.update(load_node_config(path, 'hazard_detector'))
    return params


def depth_config_path(env: str, params: dict[str, Any]) -> Path:
    """The depth set-up the node loads (`depth_config`, else config/depth_<env>.yaml)."""
    if params.get('depth_config'):
        from safety_common.paths import resolve_model_path

        return Path(resolve_model_path(params['depth_config']))
    path = DETECTOR_DIR / 'config' / f'depth_{env}.yaml'
    if path.is_file():
        return path
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('hazard_detector')) / 'config' / f'depth_{env}.yaml'


def subtree_bodies(model, roots: Sequence[str]) -> set[int]:
    """Ids of the bodies at or below the bodies named `roots` (ValueError if one is missing)."""
    try:
        ids = {model.body(name).id for name in roots}
    except KeyError as e:
        raise ValueError(f'the rendered scene has no body {e.args[0]}') from None
    out = set()
    for body in range(model.nbody):
        b = body
        while b > 0 and b not in ids:
            b = int(model.body_parentid[b])
        if b in ids:
            out.add(body)
    return out


def person_robot_distance(model, data, person_root: str,
                          robot_roots: Sequence[str]) -> tuple[float, str, str]:
    """The simulator's truth of a person's smallest distance to the robot (m, signed: < 0 when
    they touch) with the two geoms that give it: `mj_geomDistance` between every geom of the
    person's bodies and every collision geom (contype != 0) of the robot's bodies."""
    import mujoco

    person = subtree_bodies(model, [person_root])
    robot = subtree_bodies(model, robot_roots)
    body = np.asarray(model.geom_bodyid)
    people = [g for g in range(model.ngeom) if int(body[g]) in person]
    robots = [g for g in range(model.ngeom) if int(body[g]) in robot and model.geom_contype[g] != 0]
    best, pair = math.inf, ('', '')
    fromto = np.zeros(6)
    for a in people:
        for b in robots:
            dist = mujoco.mj_geomDistance(model, data, a, b, 10.0, fromto)
            if dist < best:
                best, pair = float(dist), (model.geom(a).name or str(a), model.geom(b).name or str(b))
    return best, pair[0], pair[1]


class NodePipeline:
    """The robot's node's per-frame decision, built from the node's own parts.

    `HazardDetector.assess` (the node's colour core, given the frame's YOLO boxes as the node's
    asynchronous YOLO gives them), `views.SecondView` where the robot has a second camera, and
    a `depth_worker.DepthWorker` (its own thread, as in the node) joined by
    `depth_worker.join_depth`, with the robot's node parameters (`node_parameters`). Each
    k-of-n window is one frame (`window`), and the depth tracks are cleared before each frame:
    the frames are independent draws.
    """

    def __init__(self, env: str, config: DetectorConfig, yolo, occlusion,
                 room_config: DetectorConfig | None, window: tuple[int, int, int] = (1, 1, 0)):
        from dataclasses import replace

        from hazard_detector.depth_intrusion import DepthIntrusionDetector, DepthSetup
        from hazard_detector.depth_worker import DepthRules, DepthWorker
        from hazard_detector.views import SecondView

        params = node_parameters(env)
        self.params = params
        self.colour = HazardDetector(config, yolo=yolo, window=window[0], k_on=window[1],
                                     k_off=window[2])
        self.colour.attach_self_occlusion(occlusion)
        self.room = self.second = None
        if room_config is not None:
            self.room = HazardDetector(room_config, window=window[0], k_on=window[1],
                                       k_off=window[2])
            self.second = SecondView(params['second_view_name'], params['second_view_max_age'])
        path = depth_config_path(env, params)
        setup = DepthSetup.load(path)
        self.setup, self.depth_config = setup, path
        zone = params['depth_person_zone']
        if zone not in setup.zones:
            raise ValueError(f'{path}: no zone {zone!r} (depth_person_zone)')
        chosen = [c for c in params['depth_cameras'] if c]
        self.cameras = tuple(c for c in setup.cameras if not chosen or c in chosen)
        core = replace(setup.config, max_invalid_fraction=params['depth_max_invalid_fraction'])
        if 'depth_zone_min_fraction' in params:  # the node passes it where it has the parameter
            core = replace(core, zone_min_fraction=params['depth_zone_min_fraction'])
        self.core_config = core
        self.detectors = {c: DepthIntrusionDetector(setup.zones, setup.swept_volume, core)
                          for c in self.cameras}
        self.rules = DepthRules(zone, object_hazard=params['depth_object_hazard'])
        self.worker = DepthWorker(setup.scene, self.detectors, self.rules, window=window[0],
                                  k_on=window[1], k_off=window[2], name='detect_eval_depth',
                                  overhead_max_age=float(params['depth_max_age']))
        error = self.worker.wait_ready(120.0)
        if error:
            self.worker.close()
            raise ValueError(f'depth set-up {path}: {error}')
        self.max_age = float(params['depth_max_age'])

    def _table_hazard(self, name: str):
        from hazard_detector.detector import DetectedHazard

        return DetectedHazard.from_table(self.colour.knowledge, name, 'depth')

    def decide(self, stamp: float, rgb: np.ndarray, boxes, room_rgb: np.ndarray | None,
               depth_frames: dict[str, tuple[np.ndarray, Any]],
               joints: tuple[Sequence[str], Sequence[float]]):
        """Return (the joined assessment, each camera's DepthResult) of one frame."""
        from hazard_detector.depth_worker import DepthFrame, join_depth
        from safety_sim.depth_sensor import DEPTH_ENCODING

        for detector in self.detectors.values():
            detector.reset_tracks()
        self.worker.set_joints(*joints)
        for camera in self.cameras:
            depth, intrinsics = depth_frames[camera]
            self.worker.submit(DepthFrame(camera, stamp, depth, DEPTH_ENCODING, intrinsics))
        self.colour.reset()
        assessment = self.colour.assess(rgb, boxes=boxes)
        if self.second is not None:
            self.room.reset()
            self.second.update(stamp, self.room.assess(room_rgb))
            assessment = self.second.join(stamp, assessment)
        if not self.worker.wait_idle(120.0):
            raise RuntimeError('the depth worker did not finish a frame within 120 s')
        results = {c: self.worker.latest(c) for c in self.cameras}
        main = self.setup.cameras[0]  # as the node: the main colour camera's depth camera
        sizes = {main: rgb.shape[1::-1]}
        if room_rgb is not None and self.second is not None:
            sizes[self.second.name] = room_rgb.shape[1::-1]
        params = self.params
        return join_depth(stamp, assessment, results, self.max_age, self._table_hazard,
                          confirm=params['depth_confirms_colour'],
                          min_overlap=params['depth_confirm_min_overlap'],
                          main_camera=main, image_sizes=sizes,
                          person_zone=self.rules.person_zone), results

    def close(self) -> None:
        self.worker.close()


def render_depth_frames(scene, cameras: Sequence[str], noise_seed: int):
    """Each camera's depth frame of the scene's current pose through the simulator's sensor
    model, its noise stream seeded by `noise_seed`: {camera: (depth, Intrinsics)}."""
    from hazard_detector.depth_intrusion import Intrinsics

    sim = scene.sim
    sim.configure_depth(noise_seed=noise_seed)
    out = {}
    for camera in cameras:
        k = sim.camera_info(camera)
        out[camera] = (sim.render_depth(camera),
                       Intrinsics(k.width, k.height, k.fx, k.fy, k.cx, k.cy))
    return out


def robot_joints(model, data) -> tuple[list[str], list[float]]:
    """Every named hinge and slide joint of the rendered scene and its position (the joint
    states the node would get; the depth scene takes the robot's)."""
    import mujoco

    single = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    names, positions = [], []
    for j in range(model.njnt):
        if int(model.jnt_type[j]) in single and model.joint(j).name:
            names.append(model.joint(j).name)
            positions.append(float(data.qpos[model.jnt_qposadr[j]]))
    return names, positions


def persons_near(results, xy, radius: float = PERSON_MATCH_RADIUS) -> list:
    """The depth person evidence of every camera (any zone) within `radius` (m, horizontally)
    of the person at `xy`: what the depth cameras make of that person."""
    out = []
    for result in results.values():
        for person in (result.persons if result is not None else ()):
            if math.hypot(person.position[0] - xy[0], person.position[1] - xy[1]) <= radius:
                out.append(person)
    return out


@dataclass(frozen=True)
class _Raised:
    """A hazard a detector raised, with the confidence the report records."""

    confidence: float


#: the main person's root body in each scene (`dataset.LunarScene.ASTRONAUT`, `PEOPLE[0]`)
MAIN_PERSON = {'lunar_habitat': 'astronaut', 'household': 'person'}


def _depth_and_node(pipeline: NodePipeline, scene, env: str, frame_seed: int, i: int,
                    rgb: np.ndarray, boxes, room: np.ndarray | None, placement: str, sample,
                    light_checks: list) -> tuple[dict, dict, float, float]:
    """Run depth and the node's whole detector on one rendered frame.

    Return ({'depth': raised, 'node': raised}, the frame's depth record, the depth core's
    seconds (every camera), the node's seconds after YOLO (colour, second view, depth joined)).
    """
    joints = robot_joints(scene.model, scene.data)
    if pipeline.colour.self_occlusion is not None:
        follow_scene(pipeline.colour.self_occlusion, scene)  # the node's joint states
    frames = render_depth_frames(scene, pipeline.cameras, frame_seed)
    t0 = time.perf_counter()
    joined, results = pipeline.decide(float(i), rgb, boxes, room, frames, joints)
    node_seconds = time.perf_counter() - t0
    zone, hazard = pipeline.rules.person_zone, pipeline.rules.person_hazard
    seen = any(p.zone == zone for r in results.values() if r is not None and not r.reason
               for p in r.persons)
    raised = {'depth': {hazard: _Raised(1.0)} if seen else {},
              'node': {h.name: _Raised(h.confidence) for h in joined.hazards}}
    record: dict[str, Any] = {
        'node_status': int(joined.status), 'node_message': joined.message[:300],
        'cameras': {c: {'reason': r.reason if r is not None else 'no result',
                        'invalid_fraction': round(r.invalid_fraction, 3) if r is not None else None,
                        'persons': [{'zone': p.zone, 'position': [round(v, 2) for v in p.position],
                                     'size': [round(v, 2) for v in p.size], 'top': round(p.top, 2),
                                     'area': round(p.area, 3), 'points': p.points,
                                     'min_distance_to_robot': round(p.min_distance_to_robot, 3),
                                     'nearest_robot_geom': p.nearest_robot_geom}
                                    for p in (r.persons if r is not None else ())],
                        'objects': len(r.objects) if r is not None else 0}
                    for c, r in results.items()},
        'distance_truth': None, 'distance_depth': None, 'distance_occluded': None}
    xy = sample.meta.get('person_xy')
    if xy and isinstance(xy[0], list):
        xy = xy[0]
    if placement != 'absent' and xy:
        truth, person_geom, robot_geom = person_robot_distance(
            scene.model, scene.data, MAIN_PERSON[env], pipeline.setup.robot_bodies)
        record.update(distance_truth=round(truth, 4), truth_geoms=[person_geom, robot_geom])
        near = [p for p in persons_near(results, xy) if math.isfinite(p.min_distance_to_robot)]
        if near:
            record['distance_depth'] = round(min(p.min_distance_to_robot for p in near), 4)
            record['distance_occluded'] = round(min(p.min_distance_occluded for p in near), 4)
            record['depth_geom'] = min(near, key=lambda p: p.min_distance_to_robot).nearest_robot_geom
    if i % LIGHT_CHECK_EVERY == 0:
        # depth brings its own light: the same frame in darkness and at 2x must not change
        from hazard_detector_tools.dataset import Lighting

        first = pipeline.cameras[0]
        lit = frames[first][0]
        diffs = []
        for scale in (0.0, 2.0):
            scene.set_lighting(Lighting(scale))
            again = render_depth_frames(scene, [first], frame_seed)[first][0]
            same_nan = np.array_equal(np.isnan(again), np.isnan(lit))
            diffs.append(float(np.nanmax(np.abs(again - lit))) if same_nan else math.inf)
        light_checks.append({'seed': frame_seed, 'camera': first, 'lighting': sample.meta['lighting'],
                             'max_abs_diff_m': diffs, 'unchanged': all(d == 0.0 for d in diffs)})
    depth_seconds = sum(r.seconds for r in results.values() if r is not None)
    return raised, record, depth_seconds, node_seconds


def distance_errors(frames: Sequence[dict], apart: Sequence[str] = ('boundary',)) -> dict[str, Any]:
    """The depth estimate of the main person's smallest distance to the robot against the
    simulator's truth: error = estimate - truth (m), over the frames where depth saw them."""
    def stats(values):
        if not values:
            return None
        a = np.sort(np.abs(np.asarray(values, float)))
        return {'n': len(values), 'median_abs': round(float(np.median(a)), 4),
                'p95_abs': round(float(np.percentile(a, 95)), 4),
                'max_abs': round(float(a[-1]), 4),
                'median_signed': round(float(np.median(np.asarray(values, float))), 4)}

    present = [f for f in frames if f.get('depth') and f['depth'].get('distance_truth') is not None]
    matched = [f for f in present if f['depth'].get('distance_depth') is not None]
    inside = [f for f in matched if f['truth'] and f['person'] not in apart]
    err = [f['depth']['distance_depth'] - f['depth']['distance_truth'] for f in matched]
    occ = [f['depth']['distance_occluded'] - f['depth']['distance_truth'] for f in matched]
    near = [f for f in matched if f['depth']['distance_truth'] < 1.0]
    worst = sorted(matched, key=lambda f: -abs(f['depth']['distance_depth']
                                               - f['depth']['distance_truth']))[:10]
    return {
        'frames_with_person': len(present), 'frames_matched': len(matched),
        'truth': 'mj_geomDistance: every geom of the main person\'s bodies against every '
                 'collision geom (contype != 0) of the robot\'s bodies in the rendered scene',
        'estimate': "the depth core's min_distance_to_robot, smallest over the person clusters "
                    f'of every depth camera within {PERSON_MATCH_RADIUS} m of the person',
        'all': stats(err), 'in_workspace': stats([f['depth']['distance_depth']
                                                  - f['depth']['distance_truth'] for f in inside]),
        'truth_under_1m': stats([f['depth']['distance_depth'] - f['depth']['distance_truth']
                                 for f in near]),
        'occluded_estimate': stats(occ),
        'worst': [{'seed': f['seed'], 'person': f['person'], 'truth': f['depth']['distance_truth'],
                   'depth': f['depth']['distance_depth'],
                   'truth_geoms': f['depth'].get('truth_geoms'),
                   'depth_geom': f['depth'].get('depth_geom')} for f in worst]}


def clopper_pearson(k: int, n: int, level: float = 0.95) -> list[float] | None:
    """The exact (Clopper-Pearson) two-sided `level` interval of a rate of k successes in n
    trials, rounded to 4 places (`hrrt.stats.clopper_pearson`); None when n is 0."""
    from hrrt.stats import clopper_pearson as interval

    ci = interval(k, n, level)
    return None if ci is None else [round(ci[0], 4), round(ci[1], 4)]


def _pr(tp: int, fp: int, fn: int) -> dict[str, Any]:
    precision = tp / (tp + fp) if tp + fp else 1.0
    recall = tp / (tp + fn) if tp + fn else 1.0
    return {'precision': round(precision, 4), 'recall': round(recall, 4), 'tp': tp, 'fp': fp,
            'fn': fn, 'precision_ci95': clopper_pearson(tp, tp + fp),
            'recall_ci95': clopper_pearson(tp, tp + fn)}


def _latency(values: list[float]) -> dict[str, float]:
    if not values:
        return {}
    a = np.sort(np.asarray(values)) * 1e3
    return {'median': round(float(np.median(a)), 2), 'p95': round(float(a[int(0.95 * (len(a) - 1))]), 2),
            'mean': round(float(a.mean()), 2)}


def evaluate(env: str, n: int, seed: int, lighting: tuple[float, float], bands: Sequence[float],
             config_path: Path, model_path: Path, yolo_confidence: float = 0.35,
             resolution: tuple[int, int] = (320, 240), progress: bool = True, threads: int = 2,
             sweep: Sequence[float] = (0.25, 0.35, 0.5, 0.65),
             tint_range: tuple[float, float] = (0.8, 1.2), noise_max: float = 4.0,
             hazards: Sequence[str] | None = None, lighting_model: str = 'all',
             appearance: str = 'default', depth: bool = True) -> dict[str, Any]:
    import cv2

    from hazard_detector_tools.dataset import (APPEARANCES, add_camera_noise, draw_appearance,
                                         make_scene, render_sample)
    from hazard_detector.detector import load_yolo

    if env not in ENVIRONMENTS:
        raise ValueError(f'--env {env}: expected one of {", ".join(ENVIRONMENTS)}')
    if lighting_model not in ('all', 'sim'):
        raise ValueError(f'--lighting-model {lighting_model}: expected all or sim')
    if appearance not in APPEARANCES:
        raise ValueError(f'--appearance {appearance}: expected one of {", ".join(APPEARANCES)}')
    if not 0.0 <= lighting[0] <= lighting[1] or lighting[1] <= 0.0:
        raise ValueError(f'--lighting {lighting[0]}:{lighting[1]}: need 0 <= low <= high, high > 0')
    if lighting_model == 'sim':
        from safety_sim.lighting import LIGHTING_SCALE_RANGE

        if lighting[0] < LIGHTING_SCALE_RANGE[0]:
            raise ValueError(f'--lighting-model sim: the simulator\'s lighting goes down to '
                             f'{LIGHTING_SCALE_RANGE[0]}x, not {lighting[0]}x')
    setup = ENVIRONMENTS[env]
    cv2.setNumThreads(threads)
    config = load_detector_config(config_path)
    if config.environment != env:
        raise ValueError(f'{config_path} is the {config.environment} configuration, not {env}')
    yolo, error = load_yolo(model_path, yolo_confidence)
    if yolo is None:
        raise ValueError(f'cannot load the YOLO model: {error}')
    pairs = dict(config.fusion_pairs)
    detectors = setup.detectors + (DEPTH_DETECTORS if depth else ())
    room_config = None
    if setup.second_view:
        room_config = load_detector_config(second_view_config_path(env))
        if room_config.environment != env:
            raise ValueError(f'{setup.second_view_config} is the {room_config.environment} '
                             f'configuration, not {env}')
    edges = band_edges(lighting, bands)
    band_names = [f'{a:.2f}-{b:.2f}' for a, b in zip(edges[:-1], edges[1:])]
    scene = make_scene(env)
    # only hazards whose ground truth this evaluation draws (other rules still run)
    ruled = {r.hazard for r in config.rules}
    hazards_known = [hz for hz in (hazards or setup.hazards) if hz in ruled]
    frames = []
    lat: dict[str, list[float]] = {d: [] for d in detectors}
    occlusion = robot_self_occlusion(env, config)
    pipeline = (NodePipeline(env, config, yolo, robot_self_occlusion(env, config), room_config)
                if depth else None)
    light_checks = []
    load_before = _load_average()
    t_start = time.monotonic()

    def decide(observations, w, h):
        return apply_rules(config.rules, observations, w, h)

    for i in range(n):
        frame_seed = 700_000_000 + seed * 100_000 + i
        rng = np.random.default_rng([frame_seed, 0xE7])
        k = i % len(band_names)
        light = draw_frame_lighting(rng, edges[k], edges[k + 1], tint_range, noise_max,
                                    lighting_model)
        placement = draw_placement(float(rng.random()), setup.placements)
        # a stream of its own: the other draws of a frame stay those of earlier evaluations
        arm = draw_placement(float(np.random.default_rng([frame_seed, 0xA4]).random()),
                             setup.arm_poses)
        look = draw_appearance(env, frame_seed, appearance)
        sample = render_sample(scene, frame_seed, resolution=resolution, lighting=light,
                               person=placement, camera_jitter=False, arm=arm, appearance=look)
        rgb = sample.image
        h, w = rgb.shape[:2]
        t0 = time.perf_counter()
        raw_blobs = find_blobs(rgb, config.colours, normalise=False)
        raw_ev = decide(raw_blobs, w, h)
        t1 = time.perf_counter()
        blobs = find_blobs(rgb, config.colours, config.normalise_lighting)
        blob_ev = decide(blobs, w, h)
        t2 = time.perf_counter()
        all_boxes = yolo.detect(rgb, conf_threshold=min([yolo_confidence, *sweep]))
        boxes = [b for b in all_boxes if b.confidence >= yolo_confidence]
        yolo_ev = decide(yolo_observations(boxes), w, h)
        t3 = time.perf_counter()
        fused_ev = decide(fuse(blobs, boxes, pairs, config.fusion_min_overlap), w, h)
        t4 = time.perf_counter()
        fused_raw_ev = decide(fuse(raw_blobs, boxes, pairs, config.fusion_min_overlap), w, h)
        t5 = time.perf_counter()
        lat['blob_raw'].append(t1 - t0)
        lat['colour_blob'].append(t2 - t1)
        lat['yolo'].append(t3 - t2)
        lat['fused'].append((t2 - t1) + (t3 - t2) + (t4 - t3))
        lat['fused_raw'].append((t1 - t0) + (t3 - t2) + (t5 - t4))
        evidence = {'blob_raw': raw_ev, 'colour_blob': blob_ev, 'yolo': yolo_ev, 'fused': fused_ev,
                    'fused_raw': fused_raw_ev}
        if room_config is not None:
            # the same instant from the room camera, with noise of its own
            room = add_camera_noise(scene.render_view(setup.second_view, w, h),
                                    np.random.default_rng([frame_seed, 0x7C]), light.noise_sigma)
            t6 = time.perf_counter()
            room_ev = apply_rules(room_config.rules, find_blobs(room, room_config.colours,
                                                                room_config.normalise_lighting),
                                  w, h)
            t7 = time.perf_counter()
            lat['room_blob'].append(t7 - t6)
            lat['views'].append(lat['fused'][-1] + (t7 - t6))
            evidence.update(room_blob=room_ev, views=join_views(fused_ev, room_ev))
        depth_record = None
        if pipeline is not None:
            node_ev, depth_record, depth_seconds, node_seconds = _depth_and_node(
                pipeline, scene, env, frame_seed, i, rgb, boxes,
                room if room_config is not None else None, placement, sample, light_checks)
            lat['depth'].append(depth_seconds)
            lat['node'].append((t3 - t2) + node_seconds)
            evidence.update(node_ev)
        swept = {}
        for thr in sweep:
            kept = [b for b in all_boxes if b.confidence >= thr]
            swept[str(thr)] = {
                'yolo': sorted(decide(yolo_observations(kept), w, h)),
                'fused': sorted(decide(fuse(blobs, kept, pairs, config.fusion_min_overlap), w, h))}
        person_px = sum(b.visible_pixels for b in sample.labels if b.name == 'person')
        occluded = None
        if occlusion is not None:
            follow_scene(occlusion, scene)
            occluded = round(occlusion.fraction(w / h), 3)
        # where the lowest YOLO box of a paired class (the person) ends: the image row a region
        # rule for that class would test
        paired = [b for b in boxes if b.name in set(pairs.values())]
        frames.append({
            'seed': frame_seed, 'band': band_names[k], 'lighting': light.scale,
            'tinted': any(t != 1.0 for t in light.tint),
            'tint': [round(t, 3) for t in light.tint], 'noise': light.noise_sigma,
            'person': placement, 'arm': arm, 'person_xy': sample.meta.get('person_xy'),
            'appearance_bin': sample.meta['appearance']['bin'],
            'appearance_split': sample.meta['appearance']['split'],
            'appearance': sample.meta['appearance'],
            'person_distance': (sample.meta['person_camera_distance'] or [None])[0]
            if placement != 'absent' else None,
            'person_visible_px': person_px, 'truth': sample.meta['hazards'],
            'self_occluded': occluded,
            'degraded_by_self': occluded is not None and occluded >= config.self_occlusion_degraded,
            'yolo_box_bottom': round(max(b.y1 for b in paired) / h, 3) if paired else None,
            'found': {d: sorted(ev) for d, ev in evidence.items()},
            'depth': depth_record,
            'sweep': swept,
            'confidence': {d: {hz: round(e.confidence, 3) for hz, e in ev.items()}
                           for d, ev in evidence.items()},
        })
        if progress and (i + 1) % max(1, n // 10) == 0:
            print(f'[detect_eval] {env}: {i + 1}/{n} frames ({time.monotonic() - t_start:.0f} s)',
                  flush=True)
    # the node's whole per-frame core (health, blobs, YOLO, fusion, rules, filter) on 60 frames
    assess_times = []
    detector = HazardDetector(config, yolo=yolo)
    detector.attach_self_occlusion(occlusion)
    room_detector = HazardDetector(room_config) if room_config is not None else None
    for i in range(min(60, n)):
        sample = render_sample(scene, 700_000_000 + seed * 100_000 + i, resolution=resolution,
                               lighting=Lighting(1.0), person='inside', camera_jitter=False)
        if occlusion is not None:
            follow_scene(occlusion, scene)
        room = (scene.render_view(setup.second_view, *resolution)
                if room_detector is not None else None)
        t0 = time.perf_counter()
        detector.assess(sample.image)
        if room_detector is not None:
            room_detector.assess(room)
        assess_times.append(time.perf_counter() - t0)
    # the colour-blob budget at 640x480 and 320x240 (lighting normalisation included)
    blob_budget = {}
    for size in ((640, 480), (320, 240)):
        sample = render_sample(scene, 700_000_000 + seed * 100_000, resolution=size,
                               lighting=Lighting(1.0), person='inside', camera_jitter=False)
        times = []
        for _ in range(40):
            t0 = time.perf_counter()
            find_blobs(sample.image, config.colours, config.normalise_lighting)
            times.append(time.perf_counter() - t0)
        blob_budget[f'{size[0]}x{size[1]}'] = _latency(times)
    scene.close()
    if pipeline is not None:
        pipeline.close()
    report = summarise(frames, hazards_known, band_names, setup.apart, detectors)
    if pipeline is not None:
        report['min_distance'] = distance_errors(frames, setup.apart)
        report['depth_setup'] = {'config': str(pipeline.depth_config),
                                 'cameras': list(pipeline.cameras),
                                 'person_zone': pipeline.rules.person_zone,
                                 'robot_bodies': list(pipeline.setup.robot_bodies),
                                 'main_person': MAIN_PERSON[env],
                                 'depth_max_age': pipeline.max_age,
                                 'max_invalid_fraction':
                                     pipeline.params['depth_max_invalid_fraction'],
                                 'zone_min_fraction': pipeline.core_config.zone_min_fraction}
        report['depth_light_check'] = {
            'frames': len(light_checks),
            'unchanged': sum(c['unchanged'] for c in light_checks), 'checks': light_checks}
        report['node_status'] = {str(k): sum(1 for f in frames if f['depth']['node_status'] == k)
                                 for k in sorted({f['depth']['node_status'] for f in frames})}
    report['appearance'] = appearance
    report['blob_budget_ms'] = blob_budget
    report['threshold_sweep'] = sweep_table(frames, hazards_known, sweep, setup.apart)
    report['latency_ms'] = {d: _latency(v) for d, v in lat.items()}
    report['latency_ms']['node_assess'] = _latency(assess_times)
    median_assess = report['latency_ms']['node_assess'].get('median') or 0
    report['node_rate_hz'] = round(1000.0 / median_assess, 1) if median_assess else None
    report.update({'environment': env, 'n': n, 'seed': seed, 'lighting': list(lighting),
                   'bands': band_names, 'resolution': f'{resolution[0]}x{resolution[1]}',
                   'yolo_model': str(model_path), 'yolo_confidence': yolo_confidence,
                   'colour_config': str(config_path), 'threads': threads,
                   'tint_range': list(tint_range), 'noise_max': noise_max, 'hazards': hazards_known,
                   'lighting_model': lighting_model,
                   'placements': dict(setup.placements), 'apart': list(setup.apart),
                   'placement_notes': setup.notes, 'person_word': setup.person,
                   'detectors': {d: LABELS[d] for d in detectors},
                   'node_detector': 'node' if depth else setup.node_detector,
                   'colour_node_detector': setup.node_detector, 'depth': depth,
                   'second_view': setup.second_view,
                   'second_view_config': str(second_view_config_path(env) or ''),
                   'arm_poses': dict(setup.arm_poses),
                   'self_occlusion_degraded': (config.self_occlusion_degraded
                                               if occlusion is not None else None),
                   'self_occlusion_region': config.self_occlusion_region_name,
                   'rules': [{'hazard': r.hazard, 'colour': r.colour, 'class': r.yolo_class,
                              'inside': r.inside,
                              'yolo_alone_min_confidence': r.yolo_alone_min_confidence}
                             for r in config.rules],
                   'machine': f'{platform.machine()}, {_cpu_count()} CPU cores',
                   'load_average': {'before': load_before, 'after': _load_average()},
                   'seconds': round(time.monotonic() - t_start, 1), 'frames': frames})
    return report


def _load_average() -> list[float] | None:
    """The 1, 5 and 15 min load averages: the machine is shared, so timings need them."""
    import os

    try:
        return [round(v, 2) for v in os.getloadavg()]
    except OSError:
        return None


def _cpu_count() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, 'sched_getaffinity') else (os.cpu_count() or 0)


def _counts(subset: Sequence[dict], detector: str, hazards: Sequence[str]) -> tuple[int, int, int]:
    tp = fp = fn = 0
    for f in subset:
        for hz in hazards:
            truth, found = hz in f['truth'], hz in f['found'][detector]
            tp += truth and found
            fp += found and not truth
            fn += truth and not found
    return tp, fp, fn


def distance_bins(edges: Sequence[float] = DISTANCE_EDGES) -> list[str]:
    """Names of the person-distance bins, nearest first, then the frames with nobody."""
    return [f'{a:.1f}-{b:.1f} m' for a, b in zip(edges[:-1], edges[1:])] + [f'>{edges[-1]:.1f} m',
                                                                        NO_PERSON]


def distance_bin(distance: float | None, edges: Sequence[float] = DISTANCE_EDGES) -> str:
    """The bin of a camera-to-person distance (m; None: nobody in the scene)."""
    if distance is None:
        return NO_PERSON
    for a, b in zip(edges[:-1], edges[1:]):
        if a <= distance < b:
            return f'{a:.1f}-{b:.1f} m'
    return f'>{edges[-1]:.1f} m'


def summarise(frames: list[dict], hazards: Sequence[str], bands: Sequence[str],
              apart: Sequence[str] = ('boundary',),
              detectors: Sequence[str] = DETECTORS) -> dict[str, Any]:
    """Precision and recall per detector: overall, per hazard, lighting band, tint, placement."""
    scored = [f for f in frames if f['person'] not in apart]
    edge = [f for f in frames if f['person'] in apart]
    out: dict[str, Any] = {'overall': {}, 'per_hazard': {}, 'per_band': {}, 'per_tint': {},
                           'per_band_tint': {}, 'per_placement': {}, 'per_arm': {}}
    for d in detectors:
        for hz in hazards:
            out['per_hazard'].setdefault(hz, {})[d] = _pr(*_counts(scored, d, [hz]))
        out['overall'][d] = _pr(*_counts(scored, d, hazards))
    for band in bands:
        subset = [f for f in scored if f['band'] == band]
        out['per_band'][band] = {'frames': len(subset),
                                 'positives': sum(1 for f in subset if set(f['truth']) & set(hazards)),
                                 **{d: _pr(*_counts(subset, d, hazards)) for d in detectors}}
        out['per_band_tint'][band] = {}
        for tint in ('untinted', 'tinted'):
            part = [f for f in subset if f.get('tinted', False) == (tint == 'tinted')]
            out['per_band_tint'][band][tint] = {'frames': len(part),
                                                **{d: _pr(*_counts(part, d, hazards)) for d in detectors}}
    for tint in ('untinted', 'tinted'):
        part = [f for f in scored if f.get('tinted', False) == (tint == 'tinted')]
        out['per_tint'][tint] = {'frames': len(part),
                                 **{d: _pr(*_counts(part, d, hazards)) for d in detectors}}
    for arm in sorted({f.get('arm', 'random') for f in scored}):
        part = [f for f in scored if f.get('arm', 'random') == arm]
        out['per_arm'][arm] = {'frames': len(part),
                               'positives': sum(1 for f in part if set(f['truth']) & set(hazards)),
                               **{d: _pr(*_counts(part, d, hazards)) for d in detectors}}
    out['per_appearance_bin'] = {}
    for name in sorted({f.get('appearance_bin', 'red_mid') for f in scored}):
        part = [f for f in scored if f.get('appearance_bin', 'red_mid') == name]
        out['per_appearance_bin'][name] = {
            'frames': len(part), 'split': part[0].get('appearance_split', 'train'),
            'positives': sum(1 for f in part if set(f['truth']) & set(hazards)),
            **{d: _pr(*_counts(part, d, hazards)) for d in detectors}}
    out['per_distance'] = {}
    for name in distance_bins():
        part = [f for f in scored if distance_bin(f.get('person_distance')) == name]
        if part:
            out['per_distance'][name] = {
                'frames': len(part), 'positives': sum(1 for f in part if set(f['truth']) & set(hazards)),
                **{d: _pr(*_counts(part, d, hazards)) for d in detectors}}
    for placement in sorted({f['person'] for f in frames}):
        part = [f for f in frames if f['person'] == placement]
        out['per_placement'][placement] = {
            'frames': len(part), 'scored': placement not in apart,
            'positives': sum(1 for f in part if set(f['truth']) & set(hazards)),
            **{f'{d}_raised': sum(1 for f in part if set(f['found'][d]) & set(hazards))
               for d in detectors},
            'yolo_box_frames': sum(1 for f in part if f.get('yolo_box_bottom') is not None),
            'yolo_box_bottom': _spread([f['yolo_box_bottom'] for f in part
                                        if f.get('yolo_box_bottom') is not None])}
    out['edge_frames'] = {'frames': len(edge), 'placements': list(apart),
                          'note': 'torso just outside the workspace while part of the body shows: '
                                  'counted in no metric',
                          **{f'{d}_raised': sum(1 for f in edge if set(f['found'][d]) & set(hazards))
                             for d in detectors}}
    out['scored_frames'] = len(scored)
    out['positive_frames'] = sum(1 for f in scored if set(f['truth']) & set(hazards))
    out['invisible_positives'] = sum(1 for f in scored if set(f['truth']) & set(hazards)
                                     and f['person_visible_px'] == 0)
    # the scores without the positives whose person is mostly hidden (by the robot's own arm or
    # outside the image: under a quarter in view, so the renderer gives no label box)
    seen = [f for f in scored if not (set(f['truth']) & set(hazards) and f['person_visible_px'] == 0)]
    out['overall_visible'] = {d: _pr(*_counts(seen, d, hazards)) for d in detectors}

    def missed(f, d):
        return any(hz in f['truth'] and hz not in f['found'][d] for hz in hazards)

    if any(f.get('self_occluded') is not None for f in scored):
        # a frame the robot's own body hides too much of is DEGRADED: the node says it may miss
        positives = [f for f in scored if set(f['truth']) & set(hazards)]
        out['self_occlusion'] = {
            'degraded_frames': sum(f['degraded_by_self'] for f in scored),
            'degraded_per_arm': {arm: sum(f['degraded_by_self'] for f in scored
                                          if f.get('arm', 'random') == arm)
                                 for arm in out['per_arm']},
            'degraded_positives': sum(f['degraded_by_self'] for f in positives),
            'misses_said': {d: sum(1 for f in positives if missed(f, d) and f['degraded_by_self'])
                            for d in detectors},
            'misses_unsaid': {d: sum(1 for f in positives
                                     if missed(f, d) and not f['degraded_by_self'])
                              for d in detectors},
            'hidden_in_misses': {d: [f['self_occluded'] for f in positives if missed(f, d)][:20]
                                 for d in detectors},
        }

    def false_alarm(f, d):
        return any(hz not in f['truth'] and hz in f['found'][d] for hz in hazards)

    out['misses'] = {d: [{'seed': f['seed'], 'lighting': f['lighting'], 'tint': f.get('tint'),
                          'person_xy': f['person_xy'], 'visible_px': f['person_visible_px'],
                          'self_occluded': f.get('self_occluded'), 'arm': f.get('arm'),
                          'distance': f.get('person_distance'),
                          'appearance_bin': f.get('appearance_bin'),
                          'depth': _depth_brief(f.get('depth'))}
                         for f in scored if missed(f, d)][:40] for d in detectors}
    out['false_alarms'] = {d: [{'seed': f['seed'], 'lighting': f['lighting'], 'tint': f.get('tint'),
                                'person': f['person'], 'arm': f.get('arm', 'random'),
                                'person_xy': f['person_xy'],
                                'appearance_bin': f.get('appearance_bin'),
                                'depth': _depth_brief(f.get('depth'))}
                               for f in scored if false_alarm(f, d)][:40] for d in detectors}
    return out


def _ci(v: dict[str, Any], what: str) -> str:
    """A rate with its 95 % Clopper-Pearson interval, e.g. '0.990 [0.972, 0.998] (297/300)'."""
    k = v['tp']
    n = v['tp'] + (v['fp'] if what == 'precision' else v['fn'])
    ci = v.get(f'{what}_ci95')
    if not n or ci is None:
        return '-'
    return f'{v[what]:.3f} [{ci[0]:.3f}, {ci[1]:.3f}] ({k}/{n})'


def depth_lines(report: dict[str, Any]) -> list[str]:
    """Markdown on depth and the node's whole detector (none without depth)."""
    if not report.get('depth'):
        return []
    person = report.get('person_word', 'person')
    ds = report['depth_setup']
    lines = ['', '## Depth and the node\'s whole detector (95 % Clopper-Pearson intervals)', '',
             f'Depth set-up `{Path(ds["config"]).name}`: cameras {", ".join(ds["cameras"])}, zone '
             f'`{ds["person_zone"]}`, robot bodies {", ".join(ds["robot_bodies"])}; '
             f'depth_max_age {ds["depth_max_age"]} s, max invalid fraction '
             f'{ds["max_invalid_fraction"]}, a person in a zone with '
             f'{ds.get("zone_min_fraction")} of their points in it. Node status over all frames (0 OK, 1 DEGRADED, 2 '
             f'ERROR): ' + ', '.join(f'{k}: {v}' for k, v in report['node_status'].items()) + '.',
             '', '| detector | precision | recall |', '|---|---|---|']
    for d in ('depth', 'node', report['colour_node_detector']):
        v = report['overall'][d]
        lines.append(f'| {d} | {_ci(v, "precision")} | {_ci(v, "recall")} |')
    lines += ['', '| lighting | positives | depth recall | node recall | node precision |',
              '|---|---|---|---|---|']
    for band in report['bands']:
        v = report['per_band'][band]
        lines.append(f'| {band}x | {v["positives"]} | {_ci(v["depth"], "recall")} | '
                     f'{_ci(v["node"], "recall")} | {_ci(v["node"], "precision")} |')
    per_arm = report.get('per_arm', {})
    if per_arm:
        lines += ['', '| arm | frames | node precision | node recall | depth precision |',
                  '|---|---|---|---|---|']
        for arm, v in per_arm.items():
            lines.append(f'| {arm} | {v["frames"]} | {_ci(v["node"], "precision")} | '
                         f'{_ci(v["node"], "recall")} | {_ci(v["depth"], "precision")} |')
    per_distance = report.get('per_distance', {})
    if per_distance:
        lines += ['', f'| {person} distance | positives | depth recall | node recall | '
                  'node precision |', '|---|---|---|---|---|']
        for name, v in per_distance.items():
            lines.append(f'| {name} | {v["positives"]} | {_ci(v["depth"], "recall")} | '
                         f'{_ci(v["node"], "recall")} | {_ci(v["node"], "precision")} |')
    md = report.get('min_distance', {})

    def row(name, st):
        if not st:
            return f'| {name} | 0 | - | - | - | - |'
        return (f'| {name} | {st["n"]} | {100 * st["median_abs"]:.1f} | {100 * st["p95_abs"]:.1f} | '
                f'{100 * st["max_abs"]:.1f} | {100 * st["median_signed"]:+.1f} |')

    lines += ['', f'Smallest {person}-to-robot distance, depth against the simulator: truth '
              f'{md.get("truth")}; estimate {md.get("estimate")}. The {person} is in '
              f'{md.get("frames_with_person")} frames, depth has a cluster for them in '
              f'{md.get("frames_matched")}.', '',
              '| frames | n | median abs error (cm) | p95 (cm) | max (cm) | median signed (cm) |',
              '|---|---|---|---|---|---|',
              row('all with a depth cluster', md.get('all')),
              row(f'{person} in the workspace', md.get('in_workspace')),
              row('truth under 1 m', md.get('truth_under_1m')),
              row('the occlusion-allowing estimate (all)', md.get('occluded_estimate'))]
    lc = report.get('depth_light_check', {})
    lines += ['', f'Depth against light: {lc.get("unchanged")} of {lc.get("frames")} checked frames '
              'gave the same depth frame (every pixel, NaNs included) in darkness (0.0x) and at '
              '2.0x as at their own lighting.']
    return lines


def _depth_brief(record: dict | None) -> dict | None:
    """What each depth camera made of a frame, in short (for the misses and false alarms)."""
    if not record:
        return None
    return {c: {'reason': v['reason'], 'persons': [(p['zone'], p['position'], p['top'], p['area'])
                                                   for p in v['persons']]}
            for c, v in record['cameras'].items()}


def self_occlusion_lines(report: dict[str, Any]) -> list[str]:
    """Markdown lines on the frames the robot's own body hid too much of (none when unchecked)."""
    so = report.get('self_occlusion')
    if not so:
        return []
    person = report.get('person_word', 'person')
    per_arm = ', '.join(f'{n} with the arm {arm}' for arm, n in so['degraded_per_arm'].items())
    said, unsaid = so['misses_said']['fused'], so['misses_unsaid']['fused']
    hidden = ', '.join(f'{v:.0%}' for v in so['hidden_in_misses']['fused'])
    return ['', f'The robot\'s own body (its model at the frame\'s joint positions, as the node '
            f'checks it) hides at least {report["self_occlusion_degraded"]:.0%} of the image '
            f'region `{report.get("self_occlusion_region")}` in {so["degraded_frames"]} of {report["scored_frames"]} scored frames ({per_arm}); '
            f'the node reports those DEGRADED ("a {person} there may be missed"). '
            f'{so["degraded_positives"]} of them are positives. Of the fused detector\'s '
            f'{said + unsaid} misses, {said} came with that warning and {unsaid} without'
            + (f' (share of the region hidden in each miss: {hidden})' if hidden else '') + '.']


def _spread(values: Sequence[float]) -> dict[str, float] | None:
    if not values:
        return None
    a = np.asarray(values, float)
    return {'min': round(float(a.min()), 3), 'median': round(float(np.median(a)), 3),
            'max': round(float(a.max()), 3)}


def _r(v: dict[str, Any]) -> str:
    """Recall for a table; '-' when there was nothing to find."""
    return f'{v["recall"]:.3f}' if v['tp'] + v['fn'] else '-'


def _p(v: dict[str, Any]) -> str:
    """Precision for a table; '-' when nothing was raised."""
    return f'{v["precision"]:.3f}' if v['tp'] + v['fp'] else '-'


def sweep_table(frames: list[dict], hazards: Sequence[str], sweep: Sequence[float],
                apart: Sequence[str] = ('boundary',)) -> dict[str, Any]:
    """Overall precision/recall of YOLO and fused at each YOLO confidence threshold."""
    scored = [f for f in frames if f['person'] not in apart]
    out: dict[str, Any] = {}
    for thr in sweep:
        entry = {}
        for d in ('yolo', 'fused'):
            tp = fp = fn = 0
            for f in scored:
                found = f['sweep'][str(thr)][d]
                for hz in hazards:
                    tp += hz in f['truth'] and hz in found
                    fp += hz not in f['truth'] and hz in found
                    fn += hz in f['truth'] and hz not in found
            entry[d] = _pr(tp, fp, fn)
        out[str(thr)] = entry
    return out


def write_outputs(report: dict[str, Any], out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / 'detect_eval.json').write_text(json.dumps(report, indent=2) + '\n', encoding='utf-8')
    plot_recall(report, out / 'recall_vs_lighting.png')
    (out / 'detect_eval.md').write_text(markdown(report), encoding='utf-8')


# (line style, colour, marker size, hollow): hollow nested markers stay visible where lines meet
STYLES = {'blob_raw': ('x-', 'tab:red', 9, False), 'colour_blob': ('o-', 'tab:blue', 13, True),
          'yolo': ('s--', 'tab:green', 9, True), 'fused': ('^-', 'black', 5, False),
          'fused_raw': ('v:', 'tab:orange', 5, False), 'room_blob': ('D-.', 'tab:purple', 8, True),
          'views': ('*-', 'tab:brown', 10, False), 'depth': ('P-', 'tab:cyan', 9, True),
          'node': ('h-', 'tab:olive', 7, False)}


def plot_recall(report: dict[str, Any], path: Path) -> None:
    """Recall (left) and precision (right) of every detector against the lighting band."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter, NullLocator

    bands = report['bands']
    # geometric band centres on the log axis; a band from darkness (0) sits at half its top
    centres = [math.sqrt(lo * hi) if lo > 0 else hi / 2.0
               for lo, hi in (map(float, b.split('-')) for b in bands)]
    fig, (ax, axp) = plt.subplots(1, 2, figsize=(10.5, 4.4), dpi=100,
                                  gridspec_kw={'width_ratios': [3, 2]})
    yolo_rule = any(r.get('class') and r['hazard'] in report['hazards']
                    for r in report.get('rules', []))
    detectors = list(report['detectors'])
    for d in detectors:
        style, colour, size, hollow = STYLES[d]
        label = LABELS[d] + ('' if yolo_rule or d != 'yolo' else ': no YOLO rule here')
        kw = dict(color=colour, markersize=size, markerfacecolor='none' if hollow else colour,
                  markeredgewidth=1.5)
        per = [report['per_band'][b][d] for b in bands]
        # undefined (nothing to find, nothing raised) is a gap, not a 1.0
        ax.plot(centres, [v['recall'] if v['tp'] + v['fn'] else math.nan for v in per], style,
                label=label, **kw)
        axp.plot(centres, [v['precision'] if v['tp'] + v['fp'] else math.nan for v in per], style,
                 **kw)
    hz = ', '.join(report['hazards'])
    for a, what in ((ax, 'recall'), (axp, 'precision')):
        a.set_xscale('log')
        a.xaxis.set_minor_locator(NullLocator())
        a.xaxis.set_minor_formatter(NullFormatter())
        a.set_xticks(centres)
        a.set_xticklabels([b.replace('-', '-\n') for b in bands], fontsize=8)
        a.set_xlabel(f'lighting band (scale of {scaled_terms(report)}, log axis)')
        a.set_ylabel(f'{what} ({hz}, per frame)')
        a.set_ylim(-0.02, 1.02)
        a.grid(alpha=0.3)
    ax.axhline(0.99, color='grey', lw=0.8, ls='--')
    axp.axhline(0.98, color='grey', lw=0.8, ls='--')
    ax.legend(loc='lower center', fontsize=8)
    tinted = report['per_tint']['tinted']['frames']
    fig.suptitle(f'{report["environment"]}: {report["scored_frames"]} scored frames '
                 f'({report["positive_frames"]} positive, {tinted} tinted '
                 f'{report["tint_range"][0]}-{report["tint_range"][1]}), seed {report["seed"]}',
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def markdown(report: dict[str, Any]) -> str:
    """The evaluation report as Markdown (detect_eval.md)."""
    person = report.get('person_word', 'person')
    detectors = list(report['detectors'])
    lines = [f'# Hazard detection on fresh renders: {report["environment"]}', '',
             f'`{report.get("command", "")}`', '',
             f'{report["n"]} frames at {report["resolution"]}, lighting {report["lighting"][0]}x-'
             f'{report["lighting"][1]}x ({scaled_terms(report)}), seed {report["seed"]}; '
             f'{report["scored_frames"]} scored ({report["positive_frames"]} with the {person} in '
             f'the workspace, {report["invisible_positives"]} of them with the {person} mostly hidden), '
             f'{report["edge_frames"]["frames"]} edge frames apart. Single-frame decisions (no k-of-n '
             f'filter). Tint {report["tint_range"][0]}-{report["tint_range"][1]} per channel on half '
             f'the frames, camera noise sigma 0-{report["noise_max"]}. Scored hazards: '
             f'{", ".join(report["hazards"])}. YOLO confidence >= {report["yolo_confidence"]}. '
             f'{report["machine"]}, {report["threads"]} threads, load average (1/5/15 min) '
             f'{report.get("load_average", {}).get("before")} before, '
             f'{report.get("load_average", {}).get("after")} after.', '',
             f'Placements: {report.get("placement_notes", "")}', '',
             '| detector | precision | recall | TP | FP | FN | latency median (ms) | p95 (ms) |',
             '|---|---|---|---|---|---|---|---|']
    for d in detectors:
        v, lat = report['overall'][d], report['latency_ms'][d]
        lines.append(f'| {d}: {LABELS[d]} | {_p(v)} | {_r(v)} | {v["tp"]} | '
                     f'{v["fp"]} | {v["fn"]} | {lat["median"]} | {lat["p95"]} |')
    visible = report.get('overall_visible')
    if visible and report['invisible_positives']:
        lines += ['', f'Without the {report["invisible_positives"]} positives with under a quarter '
                  f'of the {person} in view (no label box): recall ' + ', '.join(
                      f'{d} {_r(visible[d])}' for d in detectors) + '.']
    lines += self_occlusion_lines(report)
    lines += depth_lines(report)
    a = report['latency_ms']['node_assess']
    bb = report.get('blob_budget_ms', {})
    lines += ['', f'Node core (`HazardDetector.assess` with YOLO: health, blobs, YOLO, fusion, rules, '
              f'filter): median {a.get("median")} ms, p95 {a.get("p95")} ms = '
              f'**{report["node_rate_hz"]} Hz**. Colour blobs alone (normalisation, HSV, '
              f'morphology): ' + ', '.join(f'{k} median {v["median"]} ms (p95 {v["p95"]})'
                                            for k, v in bb.items()) + '.', '',
              '## Recall per lighting band', '',
              '| lighting | frames | positives | ' + ' | '.join(detectors) + ' |',
              '|---|---|---|' + '---|' * len(detectors)]
    for band in report['bands']:
        v = report['per_band'][band]
        lines.append(f'| {band}x | {v["frames"]} | {v["positives"]} | ' + ' | '.join(
            _r(v[d]) for d in detectors) + ' |')
    lines += ['', '## Precision per lighting band', '',
              '| lighting | ' + ' | '.join(detectors) + ' |', '|---|' + '---|' * len(detectors)]
    for band in report['bands']:
        v = report['per_band'][band]
        lines.append(f'| {band}x | ' + ' | '.join(_p(v[d]) for d in detectors) + ' |')
    lines += ['', '## Tinted and untinted frames (precision / recall)', '',
              '| frames | n | ' + ' | '.join(detectors) + ' |', '|---|---|' + '---|' * len(detectors)]
    for tint, v in report['per_tint'].items():
        lines.append(f'| {tint} | {v["frames"]} | ' + ' | '.join(
            f'{_p(v[d])} / {_r(v[d])}' for d in detectors) + ' |')
    bt = report.get('per_band_tint', {})
    if bt:
        lines += ['', 'Recall per band, untinted / tinted:', '',
                  '| lighting | n | ' + ' | '.join(detectors) + ' |', '|---|---|' + '---|' * len(detectors)]
        for band, v in bt.items():
            u, t = v['untinted'], v['tinted']
            lines.append(f'| {band}x | {u["frames"]} / {t["frames"]} | ' + ' | '.join(
                f'{_r(u[d])} / {_r(t[d])}' for d in detectors) + ' |')
    lines += ['', '## Per placement (frames raising the hazard)', '',
              '| placement | frames | positives | scored | ' + ' | '.join(detectors)
              + ' | frames with a YOLO box | its lowest edge (row / height: min, median, max) |',
              '|---|---|---|---|' + '---|' * (len(detectors) + 2)]
    for placement, v in report.get('per_placement', {}).items():
        bottom = v.get('yolo_box_bottom')
        spread = f'{bottom["min"]}, {bottom["median"]}, {bottom["max"]}' if bottom else '-'
        lines.append(f'| {placement} | {v["frames"]} | {v["positives"]} | '
                     f'{"yes" if v["scored"] else "no"} | '
                     + ' | '.join(str(v[f"{d}_raised"]) for d in detectors)
                     + f' | {v.get("yolo_box_frames", "-")} | {spread} |')
    per_bin = report.get('per_appearance_bin', {})
    if per_bin and report.get('appearance', 'default') != 'default':
        lines += ['', f'## Per appearance bin (precision / recall; the main {person}\'s top, '
                  f'`--appearance {report["appearance"]}`)', '',
                  '| bin | split | frames | positives | ' + ' | '.join(detectors) + ' |',
                  '|---|---|---|---|' + '---|' * len(detectors)]
        for name, v in per_bin.items():
            lines.append(f'| {name} | {v["split"]} | {v["frames"]} | {v["positives"]} | '
                         + ' | '.join(f'{_p(v[d])} / {_r(v[d])}' for d in detectors) + ' |')
    per_distance = report.get('per_distance', {})
    if per_distance:
        lines += ['', f'## Per distance of the {person} from the camera (precision / recall; the '
                  f'camera to the torso, 1 m above the floor)', '',
                  '| distance | frames | positives | ' + ' | '.join(detectors) + ' |',
                  '|---|---|---|' + '---|' * len(detectors)]
        for name, v in per_distance.items():
            lines.append(f'| {name} | {v["frames"]} | {v["positives"]} | '
                         + ' | '.join(f'{_p(v[d])} / {_r(v[d])}' for d in detectors) + ' |')
    per_arm = report.get('per_arm', {})
    if len(per_arm) > 1:
        lines += ['', '## Per arm pose (precision / recall)', '',
                  '| arm | frames | positives | ' + ' | '.join(detectors) + ' |',
                  '|---|---|---|' + '---|' * len(detectors)]
        for arm, v in per_arm.items():
            lines.append(f'| {arm} | {v["frames"]} | {v["positives"]} | ' + ' | '.join(
                f'{_p(v[d])} / {_r(v[d])}' for d in detectors) + ' |')
    sw = report.get('threshold_sweep', {})
    if sw:
        alone = {r['hazard']: r['yolo_alone_min_confidence'] for r in report.get('rules', [])
                 if r.get('yolo_alone_min_confidence')}
        lines += ['', '## YOLO confidence threshold', '']
        if alone:
            lines += ['A box with no blob beside it needs, whatever the threshold: ' + ', '.join(
                f'{c} for {hz}' for hz, c in alone.items()) + ' (the rules\' '
                '`yolo_alone_min_confidence`).', '']
        lines += ['| threshold | yolo P / R | fused P / R |', '|---|---|---|']
        for thr, v in sw.items():
            lines.append(f'| {thr} | {_p(v["yolo"])} / {_r(v["yolo"])} | '
                         f'{_p(v["fused"])} / {_r(v["fused"])} |')
    lines += ['', '![recall against lighting](recall_vs_lighting.png)', '']
    for d in detectors:
        if report['misses'][d]:
            lines.append(f'- {d} misses (first {len(report["misses"][d])}): ' + ', '.join(
                f'seed {m["seed"]} at {m["lighting"]}x ({m["visible_px"]} px visible)'
                for m in report['misses'][d][:8]))
        if report['false_alarms'][d]:
            lines.append(f'- {d} false alarms (first {len(report["false_alarms"][d])}): ' + ', '.join(
                f'seed {m["seed"]} at {m["lighting"]}x ({m["person"]})'
                for m in report['false_alarms'][d][:8]))
    return '\n'.join(lines) + '\n'


def run(args: argparse.Namespace, command: str | None = None) -> int:
    """Evaluate as `args` asks (see `commands.add_detect_eval_arguments`); write the outputs."""
    config, model = default_paths(args.env)
    hazards = tuple(h for h in args.hazards.split(',') if h) or None
    report = evaluate(args.env, args.n, args.seed, args.lighting,
                      [float(b) for b in args.bands.split(',')], Path(args.config or config),
                      Path(args.model or model), args.yolo_confidence, threads=args.threads,
                      tint_range=args.tint, noise_max=args.noise, hazards=hazards,
                      progress=not args.quiet, lighting_model=args.lighting_model,
                      appearance=args.appearance, depth=getattr(args, 'depth', True))
    report['command'] = command or ('python -m hazard_detector_tools.detect_eval ' + ' '.join(sys.argv[1:]))
    write_outputs(report, Path(args.out))
    summary = {d: report['overall'][d] | {'latency_ms': report['latency_ms'][d]}
               for d in report['detectors']}
    print(json.dumps({'overall': summary, 'node_rate_hz': report['node_rate_hz']}, indent=2))
    print(f'[detect_eval] wrote {Path(args.out) / "detect_eval.md"}', flush=True)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog='python -m hazard_detector_tools.detect_eval',
                                description=__doc__.split('\n')[0])
    add_detect_eval_arguments(p)
    args = p.parse_args(argv)
    command = 'python -m hazard_detector_tools.detect_eval ' + ' '.join(
        argv if argv is not None else sys.argv[1:])
    try:
        return run(args, command)
    except ValueError as e:  # bad input: one line, no traceback
        print(f'detect_eval: error: {e}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
