"""The hazard_detector node's whole assessment with depth on, per robot, at the sim's camera size.

    source scripts/env.sh && python benchmarks/bench_node_depth.py [--json out.json] [--quick]

One frame's work as the robot's node does it, built from the node's own parts by
`hazard_detector_tools.detect_eval.NodePipeline`: YOLO on the colour image (the shipped ONNX
model, the node's engine), the colour core (blobs, rules, self-occlusion), Valkyrie's second
view (the room camera), the depth intrusion core on every depth camera the node subscribes to
(iMETRO `workspace_camera`; Valkyrie `head_camera` and `room_camera`) in the depth worker's
thread, and `join_depth`. The frames are `hrrt detect-eval` renders (random looks, the lighting
0.0-2.0x, people inside, outside and absent) at the sim node's default camera size.

The time per frame runs from YOLO's start to the joined assessment, with the colour core and
YOLO in sequence (the node runs YOLO in a thread of its own, so the node is at least this fast)
and the depth worker in parallel, as in the node. The rendering is not timed. The sustained
rate is frames over their summed time.

`--cpu` measures what a loaded machine can still compare: the CPU time (`time.process_time`)
of the depth path per frame, each camera's background render and its core's assessment, as the
worker runs them (BLAS on one thread), on the same rendered frames, best of three passes. It
is the work, not a rate: on two cores the node's frame takes about YOLO's time plus the depth
path's, less what the two cameras' assessments overlap.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault('MUJOCO_GL', 'egl')
ROOT = Path(__file__).resolve().parents[1]
for package in ('sim', 'src/hazard_detector', 'src/hazard_detector_tools', 'src/hrrt',
                'src/safety_common'):
    sys.path.insert(0, str(ROOT / package))

from hazard_detector_tools import detect_eval  # noqa: E402
from safety_sim.parameters import PARAMETERS as SIM_PARAMETERS  # noqa: E402
from targets import row  # noqa: E402

#: the frames' seed: a timing seed, not an evaluation seed (the rate does not depend on it)
SEED = 0
ROBOTS = {'lunar_habitat': 'iMETRO', 'household': 'Valkyrie'}


def default(name: str):
    return next(p.default for p in SIM_PARAMETERS if p.name == name)


def node_rate(env: str, n: int, resolution: tuple[int, int]) -> dict:
    config, model = detect_eval.default_paths(env)
    report = detect_eval.evaluate(env, n, SEED, (0.0, 2.0), [2.0], Path(config), Path(model),
                                  resolution=resolution, progress=False, appearance='all',
                                  depth=True)
    node, depth = report['latency_ms']['node'], report['latency_ms']['depth']
    return {'environment': env, 'robot': ROBOTS[env], 'frames': n,
            'image': f'{resolution[0]}x{resolution[1]}',
            'depth_cameras': report['depth_setup']['cameras'],
            'node_median_ms': node['median'], 'node_p95_ms': node['p95'],
            'node_mean_ms': node['mean'], 'depth_median_ms': depth['median'],
            'depth_p95_ms': depth['p95'],
            'rate_at_median_hz': round(1000.0 / node['median'], 1),
            'sustained_hz': round(1000.0 / node['mean'], 1)}


def depth_cpu(env: str, n: int, resolution: tuple[int, int], passes: int = 3) -> dict:
    """CPU milliseconds per frame of the depth path (render and assess, per camera)."""
    import time
    from dataclasses import replace

    import numpy as np

    from hazard_detector.depth_intrusion import DepthIntrusionDetector, DepthSetup
    from hazard_detector.depth_worker import one_blas_thread
    from hazard_detector_tools.dataset import draw_appearance, make_scene, render_sample
    from safety_sim.depth_sensor import DEPTH_ENCODING

    params = detect_eval.node_parameters(env)
    setup = DepthSetup.load(detect_eval.depth_config_path(env, params))
    chosen = [c for c in params['depth_cameras'] if c]
    cameras = tuple(c for c in setup.cameras if not chosen or c in chosen)
    core = replace(setup.config, max_invalid_fraction=params['depth_max_invalid_fraction'])
    if 'depth_zone_min_fraction' in params:
        core = replace(core, zone_min_fraction=params['depth_zone_min_fraction'])
    placements, arms = (detect_eval.ENVIRONMENTS[env].placements,
                        detect_eval.ENVIRONMENTS[env].arm_poses)
    edges = detect_eval.band_edges((0.0, 2.0), [2.0])
    scene, frames = make_scene(env), []
    for i in range(n):  # the frames `node_rate`'s evaluation draws
        frame_seed = 700_000_000 + SEED * 100_000 + i
        rng = np.random.default_rng([frame_seed, 0xE7])
        light = detect_eval.draw_frame_lighting(rng, edges[0], edges[1], (0.8, 1.2), 4.0, 'all')
        placement = detect_eval.draw_placement(float(rng.random()), placements)
        arm = detect_eval.draw_placement(float(np.random.default_rng([frame_seed, 0xA4]).random()), arms)
        render_sample(scene, frame_seed, resolution=resolution, lighting=light, person=placement,
                      camera_jitter=False, arm=arm, appearance=draw_appearance(env, frame_seed, 'all'))
        frames.append((detect_eval.render_depth_frames(scene, cameras, frame_seed),
                       detect_eval.robot_joints(scene.model, scene.data)))
    depth_scene = setup.scene()
    detectors = {c: DepthIntrusionDetector(setup.zones, setup.swept_volume, core) for c in cameras}
    best = None
    try:
        with one_blas_thread()():
            for run in range(passes + 1):  # the first warms the renderer up
                cpu = {f'{what}_{c}': 0.0 for c in cameras for what in ('render', 'assess')}
                for depth_frames, joints in frames:
                    depth_scene.set_joints(*joints)
                    for c in cameras:
                        detectors[c].reset_tracks()
                        depth, intrinsics = depth_frames[c]
                        t0 = time.process_time()
                        position, rotation = depth_scene.camera_pose(c)
                        background = depth_scene.background(c)(position, rotation, intrinsics)
                        robot = depth_scene.robot_geometry()
                        t1 = time.process_time()
                        detectors[c].assess(depth, DEPTH_ENCODING, intrinsics, position, rotation,
                                            0.0, background, robot)
                        cpu[f'render_{c}'] += t1 - t0
                        cpu[f'assess_{c}'] += time.process_time() - t1
                if run > 0 and (best is None or sum(cpu.values()) < sum(best.values())):
                    best = cpu
    finally:
        depth_scene.close()
    per_frame = {k: round(1000.0 * v / n, 2) for k, v in best.items()}
    return {'environment': env, 'robot': ROBOTS[env], 'frames': n,
            'image': f'{resolution[0]}x{resolution[1]}', 'cpu_ms_per_frame': per_frame,
            'cpu_ms_total': round(sum(per_frame.values()), 2)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--json', help='write the results here')
    parser.add_argument('--quick', action='store_true',
                        help='4 frames per robot: checks that it runs; not a measurement')
    parser.add_argument('--cpu', action='store_true',
                        help="the depth path's CPU time per frame instead of the node's rate "
                             '(24 frames per robot)')
    args = parser.parse_args()
    n = 4 if args.quick else 60
    resolution = (int(default('camera_width')), int(default('camera_height')))
    if args.cpu:
        result = {'quick': args.quick, 'seed': SEED, 'measure': 'cpu',
                  'rows': [depth_cpu(env, 4 if args.quick else 24, resolution) for env in ROBOTS]}
        print(json.dumps(result, indent=2))
        if args.json:
            with open(args.json, 'w') as f:
                json.dump(result, f, indent=2)
        return
    rows = [node_rate(env, n, resolution) for env in ROBOTS]
    result = {'quick': args.quick, 'seed': SEED, 'rows': rows,
              'targets': [row('node_depth_rate', r['sustained_hz'],
                              f"{r['robot']}, {r['image']}, depth on {', '.join(r['depth_cameras'])}; "
                              f"median {r['node_median_ms']} ms per frame")
                          for r in rows]}
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(result, f, indent=2)


if __name__ == '__main__':
    main()
