"""Measure hazard detection on fresh renders: raw and normalised blobs, YOLO, and fused.

    hrrt detect-eval --env lunar_habitat --n 300 --seed 1 --lighting 0.2:2.0 --out .yolo/eval/lunar
    python -m hazard_detector.detect_eval ...        (the same, without the hrrt CLI)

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

The node's detector (`node_detector` in the report) is `views` there and `fused` elsewhere.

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
from hazard_detector.commands import add_detect_eval_arguments
from hazard_detector.dataset import Lighting
from hazard_detector.detector import DetectorConfig, HazardDetector, load_detector_config
from hazard_detector.fusion import Observation, fuse
from hazard_detector.rules import apply_rules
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
}
DEFAULT_BANDS = (0.2, 0.35, 0.6, 1.0, 1.5, 2.0)
#: edges (m) of the person-distance bins: camera to the main person's torso, 1 m above the floor
DISTANCE_EDGES = (0.0, 1.5, 2.5, 3.5, 4.5, 6.0)
NO_PERSON = 'no person'
PACKAGE_DIR = Path(__file__).resolve().parents[1]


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
    config = PACKAGE_DIR / 'config' / f'colours_{env}.yaml'
    model = PACKAGE_DIR.parents[1] / 'models' / 'detector' / 'hazard_yolo.onnx'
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
    path = PACKAGE_DIR / 'config' / name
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
    path = PACKAGE_DIR / 'config' / name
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


def _pr(tp: int, fp: int, fn: int) -> dict[str, Any]:
    precision = tp / (tp + fp) if tp + fp else 1.0
    recall = tp / (tp + fn) if tp + fn else 1.0
    return {'precision': round(precision, 4), 'recall': round(recall, 4), 'tp': tp, 'fp': fp,
            'fn': fn}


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
             appearance: str = 'default') -> dict[str, Any]:
    import cv2

    from hazard_detector.dataset import (APPEARANCES, add_camera_noise, draw_appearance,
                                         make_scene, render_sample)
    from hazard_detector.detector import load_yolo

    if env not in ENVIRONMENTS:
        raise ValueError(f'--env {env}: expected one of {", ".join(ENVIRONMENTS)}')
    if lighting_model not in ('all', 'sim'):
        raise ValueError(f'--lighting-model {lighting_model}: expected all or sim')
    if appearance not in APPEARANCES:
        raise ValueError(f'--appearance {appearance}: expected one of {", ".join(APPEARANCES)}')
    setup = ENVIRONMENTS[env]
    cv2.setNumThreads(threads)
    config = load_detector_config(config_path)
    if config.environment != env:
        raise ValueError(f'{config_path} is the {config.environment} configuration, not {env}')
    yolo, error = load_yolo(model_path, yolo_confidence)
    if yolo is None:
        raise ValueError(f'cannot load the YOLO model: {error}')
    pairs = dict(config.fusion_pairs)
    detectors = setup.detectors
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
    report = summarise(frames, hazards_known, band_names, setup.apart, detectors)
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
                   'node_detector': setup.node_detector,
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
                          'self_occluded': f.get('self_occluded')}
                         for f in scored if missed(f, d)][:20] for d in detectors}
    out['false_alarms'] = {d: [{'seed': f['seed'], 'lighting': f['lighting'], 'tint': f.get('tint'),
                                'person': f['person'], 'arm': f.get('arm', 'random'),
                                'person_xy': f['person_xy']}
                               for f in scored if false_alarm(f, d)][:20] for d in detectors}
    return out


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
          'views': ('*-', 'tab:brown', 10, False)}


def plot_recall(report: dict[str, Any], path: Path) -> None:
    """Recall (left) and precision (right) of every detector against the lighting band."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter, NullLocator

    bands = report['bands']
    centres = [math.sqrt(float(b.split('-')[0]) * float(b.split('-')[1])) for b in bands]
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
                      appearance=args.appearance)
    report['command'] = command or ('python -m hazard_detector.detect_eval ' + ' '.join(sys.argv[1:]))
    write_outputs(report, Path(args.out))
    summary = {d: report['overall'][d] | {'latency_ms': report['latency_ms'][d]}
               for d in report['detectors']}
    print(json.dumps({'overall': summary, 'node_rate_hz': report['node_rate_hz']}, indent=2))
    print(f'[detect_eval] wrote {Path(args.out) / "detect_eval.md"}', flush=True)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog='python -m hazard_detector.detect_eval',
                                description=__doc__.split('\n')[0])
    add_detect_eval_arguments(p)
    args = p.parse_args(argv)
    command = 'python -m hazard_detector.detect_eval ' + ' '.join(
        argv if argv is not None else sys.argv[1:])
    try:
        return run(args, command)
    except ValueError as e:  # bad input: one line, no traceback
        print(f'detect_eval: error: {e}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
