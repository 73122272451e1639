"""Regenerate the scenario bags in test/bags/ from the simulator.

    source scripts/env.sh && python test/bags/make_scenario_bags.py [scenario ...]

For each scenario it launches the lunar demo graph (sim + four nodes + auto operator) with a
160x120 camera, records the sim's output topics with `hrrt bag`'s recorder until the task has
ended, and writes test/bags/<scenario>/ (MCAP, zstd per message). The expected report
sequence of each scenario, expected.yaml, is written by hand from the scenario's definition,
not generated here.
"""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
TOPICS = ['/clock', '/camera/image_raw', '/joint_states', '/sim/end_effector_pose',
          '/sim/ground_truth_hazards']
SCENARIOS = {'imetro_safe_stowage': 'safe_stowage',
             'imetro_abort_on_astronaut': 'abort_on_astronaut'}


def make(name: str, scenario: str) -> None:
    import rclpy

    from safety_tools.bag import record

    out = HERE / name / 'bag'
    shutil.rmtree(out, ignore_errors=True)
    out.parent.mkdir(exist_ok=True)
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    graph = subprocess.Popen(
        ['ros2', 'launch', 'safety_bringup', 'lunar_habitat_demo.launch.py',
         f'scenario:={scenario}', 'camera_width:=160', 'camera_height:=120'],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        start_new_session=True)
    rclpy.init()
    node = rclpy.create_node('scenario_bag_recorder')
    try:
        counts = record(node, out, TOPICS, duration=90.0, should_stop=lambda: graph.poll() is not None)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        if graph.poll() is None:
            os.killpg(graph.pid, signal.SIGINT)
        output = graph.communicate(timeout=30)[0]
    print(output[-3000:])
    print(f'{name}: {counts}')


def main() -> None:
    chosen = sys.argv[1:] or list(SCENARIOS)
    for name in chosen:
        make(name, SCENARIOS[name])
        time.sleep(2.0)


if __name__ == '__main__':
    main()
