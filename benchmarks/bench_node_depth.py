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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--json', help='write the results here')
    parser.add_argument('--quick', action='store_true',
                        help='4 frames per robot: checks that it runs; not a measurement')
    args = parser.parse_args()
    n = 4 if args.quick else 60
    resolution = (int(default('camera_width')), int(default('camera_height')))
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
