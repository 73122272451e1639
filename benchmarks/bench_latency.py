"""End-to-end latency over DDS across separate processes, on the running demo graph.

    source scripts/env.sh && python benchmarks/bench_latency.py [--runs 3] [--json out.json]

Each run launches the lunar demo graph (sim + four nodes, abort_on_astronaut, its own
ROS_DOMAIN_ID) and a listener process (this script). For every camera frame the listener
notes when the image arrived and when the hazard array and the decision carrying the same
stamp arrived (wall clock, one host): frame -> hazards and frame -> decision latency. For the
abort it notes when the executor's status turned to `paused` after the frame that triggered the
abort: frame -> motion change (the executor starts decelerating on the tick that reports it).
The listener's own receive of the image stands in for the capture time, so the figures leave
out the image's transport to the listener (the same transport the detector sees).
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


def one_run(domain: int, seconds: float = 20.0) -> dict:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import Image

    from safety_common import qos
    from safety_interfaces.msg import HazardArray, MitigationDecision, TaskStatus

    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    graph = subprocess.Popen(['ros2', 'launch', 'safety_bringup', 'lunar_habitat_demo.launch.py',
                              'console:=false'], env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
    os.environ['ROS_DOMAIN_ID'] = str(domain)
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain)
    node = rclpy.create_node('latency_listener', context=context)
    image_at, hazards_at, decision_at, actions = {}, {}, {}, {}
    paused_at = []

    def key(stamp):
        return (stamp.sec, stamp.nanosec)

    node.create_subscription(Image, 'camera/image_raw',
                             lambda m: image_at.setdefault(key(m.header.stamp), time.monotonic()),
                             qos.SENSOR_DATA)
    node.create_subscription(HazardArray, 'hazards',
                             lambda m: hazards_at.setdefault(key(m.header.stamp),
                                                             time.monotonic()), qos.LATCHED)

    def on_decision(m):
        decision_at.setdefault(key(m.header.stamp), time.monotonic())
        actions.setdefault(key(m.header.stamp), m.action)

    node.create_subscription(MitigationDecision, 'mitigation_decision', on_decision, qos.LATCHED)
    node.create_subscription(TaskStatus, 'task_status',
                             lambda m: m.state_name == 'paused' and paused_at.append(
                                 time.monotonic()), qos.LATCHED)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.01)
    node.destroy_node()
    rclpy.try_shutdown(context=context)
    os.killpg(graph.pid, signal.SIGINT)
    graph.wait(timeout=30)
    to_hazards = [hazards_at[k] - t for k, t in image_at.items() if k in hazards_at]
    to_decision = [decision_at[k] - t for k, t in image_at.items() if k in decision_at]
    aborts = sorted(k for k, a in actions.items() if a == 'abort_task')
    to_pause = []
    if aborts and paused_at and aborts[0] in image_at:
        to_pause = [paused_at[0] - image_at[aborts[0]]]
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
    parser.add_argument('--json', help='write the results here')
    args = parser.parse_args()
    merged: dict[str, list[float]] = {}
    for i in range(args.runs):
        print(f'run {i + 1}/{args.runs} ...', file=sys.stderr, flush=True)
        for k, v in one_run(90 + i).items():
            merged.setdefault(k, []).extend(v)
    result = {k: summary(v) for k, v in merged.items()}
    target = 50.0
    p99 = result['frame_to_decision'].get('p99_ms')
    result['target_frame_to_decision_p99_ms'] = target
    if p99 is not None:
        result['verdict'] = (f'met ({p99:.1f} ms <= {target:.0f} ms)' if p99 <= target else
                             f'missed by {p99 - target:.1f} ms ({p99:.1f} ms > {target:.0f} ms)')
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(result, f, indent=2)


if __name__ == '__main__':
    main()
