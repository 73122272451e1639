"""The simulator's real-time factor (with and without the camera) and the blob detector's rate.

    source scripts/env.sh && python benchmarks/bench_sim_detector.py [--json out.json]
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault('MUJOCO_GL', 'egl')
ROOT = Path(__file__).resolve().parents[1]
for package in ('sim', 'src/hazard_detector', 'src/hrrt', 'src/safety_common'):
    sys.path.insert(0, str(ROOT / package))

from hazard_detector.detector import HazardDetector, load_detector_config  # noqa: E402
from safety_sim.simulation import LunarHabitatSim  # noqa: E402


def real_time_factor(camera_rate: float, seconds: float = 10.0) -> float:
    sim = LunarHabitatSim(seed=0, scenario='abort_on_astronaut')
    steps_per_frame = int(round(1.0 / camera_rate / sim.timestep)) if camera_rate else 0
    start, n = time.perf_counter(), int(seconds / sim.timestep)
    for i in range(n):
        sim.step()
        if steps_per_frame and i % steps_per_frame == 0:
            sim.render_camera()
    rtf = seconds / (time.perf_counter() - start)
    sim.close()
    return rtf


def detector_rate(width: int, height: int, frames: int = 200) -> dict:
    sim = LunarHabitatSim(seed=0, scenario='abort_on_astronaut', camera_width=width,
                          camera_height=height)
    sim.step_for(9.0)  # the astronaut is inside
    image = sim.render_camera()
    sim.close()
    config = load_detector_config(ROOT / 'src/hazard_detector/config/colours_lunar_habitat.yaml')
    detector = HazardDetector(config)
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        detector.assess(image)
        times.append(time.perf_counter() - t0)
    times.sort()
    return {'image': f'{width}x{height}', 'median_ms': round(times[len(times) // 2] * 1e3, 2),
            'p99_ms': round(times[int(len(times) * 0.99)] * 1e3, 2),
            'rate_hz': round(1.0 / times[len(times) // 2], 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--json', help='write the results here')
    args = parser.parse_args()
    result = {
        'sim_real_time_factor_physics_only': round(real_time_factor(0.0), 2),
        'sim_real_time_factor_camera_10hz_320x240': round(real_time_factor(10.0), 2),
        'blob_detector': [detector_rate(320, 240), detector_rate(640, 480)],
    }
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(result, f, indent=2)


if __name__ == '__main__':
    main()
