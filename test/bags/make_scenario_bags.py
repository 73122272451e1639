"""Regenerate the scenario bags in test/bags/ from the simulator.

    source scripts/env.sh && python test/bags/make_scenario_bags.py [scenario ...]

For each scenario it launches the demo graph of its robot (sim + four nodes + auto operator)
with a 160x120 camera (320x240 for the fallen sample, which is only ~16 px at that size), records the sim's output topics with `hrrt bag`'s recorder until the task has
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
#: the household's second view (the room camera above the workspace), recorded beside the head's
EXTRA_TOPICS = {'household_demo.launch.py': ['/room_camera/image_raw']}
# bag name: (launch file, scenario, camera width, height)
SCENARIOS = {
    'imetro_safe_stowage': ('lunar_habitat_demo.launch.py', 'safe_stowage', 160, 120),
    'imetro_abort_on_astronaut': ('lunar_habitat_demo.launch.py', 'abort_on_astronaut', 160, 120),
    'imetro_help_sample_falls': ('lunar_habitat_demo.launch.py', 'help_sample_falls', 320, 240),
    'valkyrie_safe_handoff': ('household_demo.launch.py', 'safe_handoff', 160, 120),
    'valkyrie_slow_down_passerby': ('household_demo.launch.py', 'slow_down_passerby', 160, 120),
    'valkyrie_supervise_collision': ('household_demo.launch.py', 'supervise_collision', 160, 120),
}


def make(name: str, launch_file: str, scenario: str, width: int, height: int) -> None:
    import rclpy

    from safety_tools.bag import record

    out = HERE / name / 'bag'
    shutil.rmtree(out, ignore_errors=True)
    out.parent.mkdir(exist_ok=True)
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    graph = subprocess.Popen(
        ['ros2', 'launch', 'safety_bringup', launch_file, f'scenario:={scenario}',
         f'camera_width:={width}', f'camera_height:={height}',
         'linger:=2.0',  # frames after the task ended, so a replay can finish it too
         'wait_for_evaluators:=1'],  # the sim starts once this recorder listens: t = 0 is in
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        start_new_session=True)
    rclpy.init()
    node = rclpy.create_node('scenario_bag_recorder')
    try:
        counts = record(node, out, TOPICS + EXTRA_TOPICS.get(launch_file, []), duration=90.0, should_stop=lambda: graph.poll() is not None)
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
        make(name, *SCENARIOS[name])
        time.sleep(2.0)


if __name__ == '__main__':
    main()
