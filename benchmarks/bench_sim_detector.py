"""The simulator's real-time factor (with and without the camera) and the detector's frame rate.

    source scripts/env.sh && python benchmarks/bench_sim_detector.py [--json out.json] [--quick]

Real-time factor: sim seconds per wall second of both scenes (`LunarHabitatSim` with its
workspace camera, `HouseholdSim` with Valkyrie's head camera and the room camera, which the
graph's detector also subscribes to), physics only and with the cameras rendered at the sim
node's default rate and size (sim/config/safety_sim.yaml), each scene stepping the task's joint
targets through the servo as the sim node does.

Detector: the ROS-free core of the hazard_detector node on one rendered 640×480 frame with the
astronaut in the workspace, three ways:

* blob: `HazardDetector.assess` with colour blobs only (image health, blobs, rules, k-of-n);
* yolo: `YoloDetector.detect` alone (letterbox to the model's configured input, the forward pass on
  the node's engine, decode, NMS) with the shipped models/detector/hazard_yolo.onnx;
* fused: `HazardDetector.assess` with that YOLO detector attached: both detectors' work on one
  frame (the node's sync mode; in async mode it splits the same work over two threads).

YOLO's confidence and IoU thresholds are the node's defaults (hazard_detector/parameters.py).
Per call: median and p99; the sustained rate is frames over their summed time. What the last
frame found is recorded, so the timing is known to be of a frame with a detection in it.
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

import cv2  # noqa: E402

from hazard_detector.detector import HazardDetector, load_detector_config, load_yolo  # noqa: E402
from hazard_detector.parameters import PARAMETERS as DETECTOR_PARAMETERS  # noqa: E402
from safety_sim.parameters import PARAMETERS as SIM_PARAMETERS  # noqa: E402
from safety_sim.household import HouseholdSim  # noqa: E402
from safety_sim.simulation import LunarHabitatSim  # noqa: E402
from targets import row  # noqa: E402

YOLO_MODEL = ROOT / 'models' / 'detector' / 'hazard_yolo.onnx'
COLOURS = ROOT / 'src' / 'hazard_detector' / 'config' / 'colours_lunar_habitat.yaml'
WARM_UP = 5


def default(params, name: str):
    """Return the declared default of parameter `name`."""
    return next(p.default for p in params if p.name == name)


#: each scene with the scenario whose person walks in (the sim node's default for the lunar one)
SCENES = {'lunar_habitat': (LunarHabitatSim, 'abort_on_astronaut'),
          'household': (HouseholdSim, 'slow_down_passerby')}


def real_time_factor(scene: str, camera_rate: float, width: int, height: int,
                     seconds: float) -> float:
    cls, scenario = SCENES[scene]
    sim = cls(seed=0, scenario=scenario, camera_width=width, camera_height=height)
    # a moving setpoint, so the servo does its per-step work as under the executor
    targets = sim.joint_targets()
    sim.set_joint_targets(targets, {name: 0.1 for name in targets})
    steps_per_frame = int(round(1.0 / camera_rate / sim.timestep)) if camera_rate else 0
    start, n = time.perf_counter(), int(seconds / sim.timestep)
    for i in range(n):
        sim.step()
        if steps_per_frame and i % steps_per_frame == 0:
            for camera in (None, *sim.extra_camera_names):
                sim.render_camera(camera)
    rtf = seconds / (time.perf_counter() - start)
    sim.close()
    return rtf


def astronaut_frame(width: int, height: int):
    sim = LunarHabitatSim(seed=0, scenario='abort_on_astronaut', camera_width=width,
                          camera_height=height)
    sim.step_for(9.0)  # the astronaut is inside
    image = sim.render_camera()
    sim.close()
    return image


def timed(fn, image, frames: int) -> tuple[list[float], object]:
    """Return the sorted per-call times (s) of `fn(image)` after a warm-up, and its last output."""
    for _ in range(WARM_UP):
        out = fn(image)
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        out = fn(image)
        times.append(time.perf_counter() - t0)
    return sorted(times), out


def found(out) -> list[str]:
    """What one call found: hazards with their evidence source, or YOLO class names."""
    if hasattr(out, 'hazards'):
        return [f'{h.name} ({h.source})' for h in out.hazards]
    return [f'{b.name} {b.confidence:.2f}' for b in out]


def detector_rate(mode: str, image, frames: int) -> dict:
    config = load_detector_config(COLOURS)
    height, width = image.shape[:2]
    entry = {'detector': mode, 'image': f'{width}x{height}'}
    if mode == 'blob':
        fn = HazardDetector(config).assess
    else:
        yolo, error = load_yolo(YOLO_MODEL, default(DETECTOR_PARAMETERS, 'yolo_confidence'),
                                default(DETECTOR_PARAMETERS, 'yolo_iou'))
        if yolo is None:
            return {**entry, 'error': f'YOLO model unusable: {error}'}
        entry['network_input'] = f'{yolo.imgsz}x{yolo.imgsz}'
        if mode == 'yolo':
            fn = yolo.detect
        else:
            detector = HazardDetector(config, yolo=yolo)
            if detector.yolo is None:
                return {**entry, 'error': detector.yolo_error}
            fn = detector.assess
    times, out = timed(fn, image, frames)
    median = times[len(times) // 2]
    return {**entry, 'frames': frames, 'median_ms': round(median * 1e3, 2),
            'p99_ms': round(times[min(int(len(times) * 0.99), len(times) - 1)] * 1e3, 2),
            'rate_hz': round(1.0 / median, 1),
            'sustained_hz': round(len(times) / sum(times), 1), 'found': found(out)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--json', help='write the results here')
    parser.add_argument('--quick', action='store_true',
                        help='2 sim seconds and 20 frames: checks that it runs; not a measurement')
    args = parser.parse_args()
    seconds, frames = (2.0, 20) if args.quick else (10.0, 200)
    rate = float(default(SIM_PARAMETERS, 'camera_rate'))
    width = int(default(SIM_PARAMETERS, 'camera_width'))
    height = int(default(SIM_PARAMETERS, 'camera_height'))
    small, large = astronaut_frame(320, 240), astronaut_frame(640, 480)
    detectors = [detector_rate('blob', small, frames)]
    detectors += [detector_rate(mode, large, frames) for mode in ('blob', 'yolo', 'fused')]
    fused = next(d for d in detectors if d['detector'] == 'fused')
    rtf = {scene: {'physics_only': round(real_time_factor(scene, 0.0, width, height, seconds), 2),
                   'with_cameras': round(real_time_factor(scene, rate, width, height, seconds), 2)}
           for scene in SCENES}
    slowest = min(rtf, key=lambda scene: rtf[scene]['with_cameras'])
    result = {
        'quick': args.quick,
        'opencv': cv2.__version__, 'opencv_threads': cv2.getNumThreads(),
        'sim_camera': f'{width}x{height} at {rate:g} Hz (sim time)',
        'sim_real_time_factor': rtf,
        'detectors': detectors,
        'targets': [row('fused_detector_rate', fused.get('sustained_hz'),
                        fused.get('error', f"median {fused.get('median_ms')} ms per frame")),
                    row('sim_real_time_factor', rtf[slowest]['with_cameras'],
                        f'{slowest}, the slower scene; one simulator process')],
    }
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(result, f, indent=2)


if __name__ == '__main__':
    main()
