"""End-to-end latency over DDS across separate processes, on the running demo graph.

    source scripts/env.sh && python benchmarks/bench_latency.py [--runs 3] [--json out.json]
        [--domain 90] [--seconds 20] [--quick]

Each run launches the lunar demo graph (sim + four nodes, abort_on_astronaut, its own
ROS_DOMAIN_ID) and a listener process (this script). The times are the DDS source timestamps
that each publisher's middleware writes into a message (system clock; all processes are on one
host, so they share it): when the sim published a camera frame, when the detector published the
hazard array carrying that frame's stamp, when the mitigator published the decision carrying
it. So frame -> hazards and frame -> decision run from the frame's publication, through its
transport to the detector, detection, the hazard array's transport and the RMAUM decision, to
the decision's publication; the listener's own delays do not enter. Frame -> motion change runs
from the frame that made the mitigator decide `abort_task` to the executor's publication of
status `paused` (it starts decelerating on the tick that reports it). Rendering the frame,
before its publication, is the simulator's cost and is left out.
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np

from targets import row


def one_run(domain: int, seconds: float = 20.0, yolo_mode: str = 'async') -> dict:
    """Return the latencies (s) of one run of the demo graph in ROS domain `domain`."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import Image

    from safety_common import qos
    from safety_interfaces.msg import HazardArray, MitigationDecision, TaskStatus

    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    graph = subprocess.Popen(['ros2', 'launch', 'safety_bringup', 'lunar_habitat_demo.launch.py',
                              'console:=false', f'yolo_mode:={yolo_mode}'], env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
    os.environ.update(ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain)
    node = rclpy.create_node('latency_listener', context=context)
    image_at, hazards_at, decision_at, actions = {}, {}, {}, {}
    paused_at: list[int] = []

    def key(stamp):
        return (stamp.sec, stamp.nanosec)

    def sent(info) -> int:
        """Return the publisher's source timestamp (ns, system clock) of a message."""
        return int(info['source_timestamp'])

    def on_image(m, info):
        image_at.setdefault(key(m.header.stamp), sent(info))

    def on_hazards(m, info):
        hazards_at.setdefault(key(m.header.stamp), sent(info))

    def on_decision(m, info):
        decision_at.setdefault(key(m.header.stamp), sent(info))
        actions.setdefault(key(m.header.stamp), m.action)

    def on_status(m, info):
        if m.state_name == 'paused':
            paused_at.append(sent(info))

    node.create_subscription(Image, 'camera/image_raw', on_image, qos.SENSOR_DATA)
    node.create_subscription(HazardArray, 'hazards', on_hazards, qos.LATCHED)
    node.create_subscription(MitigationDecision, 'mitigation_decision', on_decision, qos.LATCHED)
    node.create_subscription(TaskStatus, 'task_status', on_status, qos.LATCHED)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    end = time.monotonic() + seconds
    try:
        while time.monotonic() < end:
            executor.spin_once(timeout_sec=0.01)
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)
        os.killpg(graph.pid, signal.SIGINT)
        graph.wait(timeout=30)
    if any(t <= 0 for t in image_at.values()):
        raise RuntimeError(f"{os.environ.get('RMW_IMPLEMENTATION')} gave no source timestamps")
    to_hazards = [(hazards_at[k] - t) * 1e-9 for k, t in image_at.items() if k in hazards_at]
    to_decision = [(decision_at[k] - t) * 1e-9 for k, t in image_at.items() if k in decision_at]
    aborts = sorted(k for k, a in actions.items() if a == 'abort_task')
    to_pause = []
    if aborts and aborts[0] in image_at:
        start = image_at[aborts[0]]
        later = [t for t in paused_at if t >= start]
        to_pause = [(later[0] - start) * 1e-9] if later else []
    return {'frame_to_hazards': to_hazards, 'frame_to_decision': to_decision,
            'frame_to_motion_change': to_pause}


def summary(values: list[float]) -> dict:
    if not values:
        return {'n': 0}
    ms = np.array(values) * 1000.0
    return {'n': int(ms.size), 'p50_ms': round(float(np.percentile(ms, 50)), 2),
            'p99_ms': round(float(np.percentile(ms, 99)), 2),
            'max_ms': round(float(ms.max()), 2)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--runs', type=int, default=3)
    parser.add_argument('--seconds', type=float, default=20.0,
                        help='wall seconds each run listens (the abort comes at about 7 s of '
                             'sim time)')
    parser.add_argument('--domain', type=int, default=90,
                        help='ROS_DOMAIN_ID of the first run; run i uses domain + i')
    parser.add_argument('--yolo-mode', choices=('async', 'sync'), default='async',
                        help="the detector's yolo_mode (async: each frame assessed at once with "
                             'the newest finished YOLO boxes; sync: each frame waits for YOLO)')
    parser.add_argument('--json', help='write the results here')
    parser.add_argument('--quick', action='store_true',
                        help='one run of 15 s: checks that it runs; not a measurement')
    args = parser.parse_args()
    if args.quick:
        args.runs, args.seconds = 1, 15.0
    merged: dict[str, list[float]] = {}
    for i in range(args.runs):
        print(f'run {i + 1}/{args.runs} ...', file=sys.stderr, flush=True)
        for k, v in one_run(args.domain + i, args.seconds, args.yolo_mode).items():
            merged.setdefault(k, []).extend(v)
    result = {k: summary(v) for k, v in merged.items()}
    result.update(runs=args.runs, seconds_per_run=args.seconds, quick=args.quick,
                  yolo_mode=args.yolo_mode,
                  clock='DDS source timestamps of the publishers (system clock, one host)')
    decision = result['frame_to_decision']
    result['targets'] = [row('frame_to_decision_p99', decision.get('p99_ms'),
                             f"{decision['n']} frames over {args.runs} run(s)")]
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(result, f, indent=2)


if __name__ == '__main__':
    main()
