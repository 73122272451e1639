"""Replay each scenario bag through the real detector, mitigator, executor and reporter.

The bags in test/bags/ hold the simulator's camera images, clock and joint states. The nodes
run as separate processes on the bag's sim time (replay.launch.py). The test compares what
they publish with the hand-written expectation next to each bag: which hazards, which
decisions and which executor states, in order, and what the reports say.
"""
import os
import sys
import time
import unittest
from pathlib import Path

import launch
import launch_testing
import launch_testing.actions
import pytest
import rclpy
import yaml
from ament_index_python.packages import get_package_share_directory
from launch.actions import IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource

from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from safety_interfaces.msg import HazardArray, MitigationDecision, SafetyReport, TaskStatus

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

BAGS = Path(__file__).resolve().parents[1] / 'bags'
SCENARIOS = sorted(p.name for p in BAGS.iterdir() if (p / 'expected.yaml').exists())
LEVELS = {0: 'OK', 1: 'WARN', 2: 'ERROR', 3: 'STALE'}
ALLOWED_ANYWHERE = {'holding', 'idle', 'waiting_for_operator'}  # fail-safe holds; start-up;
# the auto operator's answer (a state of a few ms that a listener may not see)
# keep every state change: the latched topics have depth 1 and change within milliseconds
LISTEN = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.TRANSIENT_LOCAL)


def is_subsequence(expected, observed):
    """Return whether `expected` appears in `observed` in order (gaps allowed)."""
    it = iter(observed)
    return all(any(x == y for y in it) for x in expected)


def distinct(values):
    out = []
    for v in values:
        if not out or out[-1] != v:
            out.append(v)
    return out


@pytest.mark.launch_test
@pytest.mark.graph
@launch_testing.parametrize('scenario', SCENARIOS)
def generate_test_description(scenario):
    expected = yaml.safe_load((BAGS / scenario / 'expected.yaml').read_text())
    replay = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                          'replay.launch.py')
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(replay), launch_arguments={
            'bag': str(BAGS / scenario / 'bag'),
            'environment': expected['environment'],
            'robot': expected.get('robot', 'imetro')}.items()),
        launch_testing.actions.ReadyToTest(),
    ]), {'expected': expected}


class TestReplay(unittest.TestCase):

    def test_report_sequence_matches_the_expectation(self, scenario, expected):
        context = rclpy.Context()
        rclpy.init(context=context)
        node = rclpy.create_node('replay_listener', context=context)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        hazards, decisions, reports, status = [], [], [], []
        node.create_subscription(HazardArray, 'hazards', hazards.append, LISTEN)
        node.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                                 LISTEN)
        node.create_subscription(SafetyReport, 'safety_report', reports.append, LISTEN)
        node.create_subscription(TaskStatus, 'task_status', status.append, LISTEN)
        deadline = time.monotonic() + 90.0
        final = expected['final_state']
        while time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            if status and status[-1].state_name == final and any(
                    all(m in r.summary for m in expected['report_mentions'][-1:])
                    for r in reports):
                break
        try:
            states = distinct(s.state_name for s in status)
            actions = distinct(d.action for d in decisions if d.action != 'hold')
            seen = sorted({h.name for a in hazards for h in a.hazards})
            levels = distinct(LEVELS[r.level] for r in reports if r.level != 3)
            summaries = [r.summary for r in reports]
            detail = (f'{scenario}: states {states}, decisions {actions}, hazards {seen}, '
                      f'levels {levels}')
            self.assertEqual(seen, sorted(expected['hazards']), detail)
            self.assertTrue(is_subsequence(expected['decisions'], actions), detail)
            self.assertTrue(set(expected['decisions']) <= set(actions) <= set(
                expected['decisions']) | set(expected.get('decisions_may_show', [])), detail)
            self.assertTrue(is_subsequence(expected['executor'], states), detail)
            allowed = set(expected['executor']) | set(expected.get('executor_may_show', []))
            self.assertTrue(set(states) <= allowed | ALLOWED_ANYWHERE, detail)
            self.assertEqual(states[-1], final, detail)
            self.assertTrue(is_subsequence(expected['report_levels'], levels), detail)
            for mention in expected['report_mentions']:
                self.assertTrue(any(mention in s for s in summaries), f'{mention!r}: {detail}')
        finally:
            node.destroy_node()
            rclpy.try_shutdown(context=context)


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_processes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
