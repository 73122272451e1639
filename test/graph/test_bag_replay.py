"""Replay each scenario bag through the real detector, mitigator, executor and reporter.

The bags in test/bags/ hold the simulator's camera images and camera_info, its depth streams
(16UC1 millimetres), clock and joint states. The nodes run as separate processes on the bag's
sim time (replay.launch.py). The test compares what they publish with the hand-written
expectation next to each bag: which hazards, which decisions and which executor states, in
order, and what the reports say.

Every bag is replayed with the detector on colour alone (the launch's default). A bag whose
expectation has a `depth_replay` section is replayed a second time with the detector's depth
intrusion on (depth:=true): the same expectation, with the section's keys replacing the
colour replay's, and `depth_sources` naming the hazards that depth must be among the sources
of (the hazard's source says `depth@<camera>`). An expectation's `rate` is the playback speed
(default 1): the depth replays play slower, as the depth path on two shared cores assesses
late and the robot would hold through the whole bag (docs/limits.md).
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
#: (scenario, depth on): every bag on colour alone, and those with a depth_replay section with
#: depth on as well
CASES = [(s, False) for s in SCENARIOS] + [
    (s, True) for s in SCENARIOS
    if 'depth_replay' in yaml.safe_load((BAGS / s / 'expected.yaml').read_text())]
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


def expectation(scenario: str, depth: bool) -> dict:
    """Return the expectation of a replay: expected.yaml, with its depth_replay keys if depth."""
    expected = yaml.safe_load((BAGS / scenario / 'expected.yaml').read_text())
    with_depth = expected.pop('depth_replay', None) or {}
    return {**expected, **with_depth} if depth else expected


@pytest.mark.launch_test
@pytest.mark.graph
@launch_testing.parametrize('scenario, depth', CASES)
def generate_test_description(scenario, depth):
    expected = expectation(scenario, depth)
    replay = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                          'replay.launch.py')
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(replay), launch_arguments={
            'bag': str(BAGS / scenario / 'bag'),
            'environment': expected['environment'],
            'robot': expected.get('robot', 'imetro'),
            'depth': str(depth).lower(),
            'rate': str(expected.get('rate', 1.0))}.items()),
        launch_testing.actions.ReadyToTest(),
    ]), {'expected': expected}


class TestReplay(unittest.TestCase):

    def test_report_sequence_matches_the_expectation(self, scenario, depth, expected):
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
        deadline = time.monotonic() + 90.0 / expected.get('rate', 1.0)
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
            from_depth = sorted({h.name for a in hazards for h in a.hazards
                                 if 'depth@' in h.source})
            detail = (f'{scenario} (depth {"on" if depth else "off"}): states {states}, '
                      f'decisions {actions}, hazards {seen} (from depth: {from_depth}), '
                      f'levels {levels}')
            self.assertEqual(seen, sorted(expected['hazards']), detail)
            if depth:
                self.assertTrue(set(expected.get('depth_sources', [])) <= set(from_depth),
                                detail)
            else:
                self.assertEqual(from_depth, [], detail)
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
