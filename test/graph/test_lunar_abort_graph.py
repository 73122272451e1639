"""Graph test of the demo scenario: sim + the four safety nodes as separate processes.

An astronaut walks into the lunar-habitat workspace while the arm carries the sample. The test
listens like an operator's tool would and asserts that
  * the risk mitigator decides abort_task,
  * a latched WARN report says so (and reaches a late subscriber),
  * the end effector, moving when the astronaut entered, stands still within a bounded number
    of sim steps of the entry (ground truth, evaluation-only topic), and
  * the arm then reaches its safe pose and the task ends aborted.
"""
import math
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
from ament_index_python.packages import get_package_share_directory
from geometry_msgs.msg import PoseStamped
from launch.actions import IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource

from safety_common import qos
from safety_interfaces.msg import HazardArray, MitigationDecision, SafetyReport, TaskStatus

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

SIM_TIMESTEP = 0.002  # seconds, the MJCF's <option timestep>
STOP_BOUND_STEPS = 1000  # 2 s of sim time: camera period + k-of-n frames + deceleration
STILL_SPEED = 0.01  # m/s
WALL_TIMEOUT = 120.0  # seconds


@pytest.mark.launch_test
@pytest.mark.graph
def generate_test_description():
    demo = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'lunar_habitat_demo.launch.py')
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(demo),
                                 launch_arguments={'console': 'false',
                                                   'scenario': 'abort_on_astronaut',
                                                   'seed': '0'}.items()),
        launch_testing.actions.ReadyToTest(),
    ])


class TestAbortOnAstronaut(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.context = rclpy.Context()
        rclpy.init(context=cls.context)
        cls.node = rclpy.create_node('graph_test_listener', context=cls.context)
        cls.executor = rclpy.executors.SingleThreadedExecutor(context=cls.context)
        cls.executor.add_node(cls.node)

    @classmethod
    def tearDownClass(cls):
        cls.node.destroy_node()
        rclpy.try_shutdown(context=cls.context)

    def spin_until(self, condition, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not condition():
            self.executor.spin_once(timeout_sec=0.05)
        return condition()

    def test_abort_decision_report_and_stop(self):
        truth, decisions, reports, poses, status = [], [], [], [], []
        node = self.node
        node.create_subscription(HazardArray, 'sim/ground_truth_hazards', truth.append,
                                 qos.EVENT_STREAM)
        node.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                                 qos.LATCHED)
        node.create_subscription(SafetyReport, 'safety_report', reports.append, qos.LATCHED)
        node.create_subscription(PoseStamped, 'sim/end_effector_pose', poses.append,
                                 qos.SENSOR_DATA)
        node.create_subscription(TaskStatus, 'task_status', status.append, qos.LATCHED)

        ended = self.spin_until(
            lambda: status and status[-1].state_name == 'aborted' and status[-1].at_safe_pose,
            WALL_TIMEOUT)
        states = [s.state_name for s in status]
        self.assertTrue(ended, f'task did not end aborted at the safe pose; states seen: '
                               f'{sorted(set(states))}, last: {status[-1].reason if status else None}')

        # the decision
        self.assertIn('abort_task', [d.action for d in decisions])
        self.assertEqual(self._first(decisions, lambda d: d.action == 'abort_task').hazard_names,
                         ['human_enters_workspace'])

        # the report
        warn = [r for r in reports if r.level == SafetyReport.WARN and r.mitigation == 'abort_task']
        self.assertTrue(warn, 'no WARN report with the abort')
        self.assertIn('Astronaut entered the workspace', warn[-1].summary)
        self.assertIn('risk 1×5/25', warn[-1].summary)
        self.assertTrue(any('safe pose' in r.summary for r in warn))

        # the stop, measured on sim time from the ground-truth entry
        entry = self._first(truth, lambda m: any(h.name == 'human_enters_workspace'
                                                 for h in m.hazards))
        self.assertIsNotNone(entry, 'ground truth never saw the astronaut enter')
        t_entry = _sec(entry.header.stamp)
        speeds = _speeds(poses)
        before = [v for t, v in speeds if t_entry - 0.3 <= t < t_entry]
        self.assertTrue(before and max(before) > 0.05,
                        f'the arm was not moving when the astronaut entered: {before[-5:]}')
        t_still = next((t for t, v in speeds if t > t_entry and v < STILL_SPEED), None)
        self.assertIsNotNone(t_still, 'the end effector never stood still after the entry')
        steps = (t_still - t_entry) / SIM_TIMESTEP
        first_abort = self._first(decisions, lambda d: d.action == 'abort_task')
        print(f'astronaut entered at t={t_entry:.2f} s (sim); abort decided on the frame of '
              f't={_sec(first_abort.header.stamp):.2f} s; end effector still at '
              f't={t_still:.2f} s: {steps:.0f} sim steps after the entry')
        self.assertLessEqual(steps, STOP_BOUND_STEPS,
                             f'stopped {steps:.0f} sim steps after the entry')
        self.assertIn('paused', states)

    def test_report_reaches_a_late_subscriber(self):
        late = rclpy.create_node('late_operator', context=self.context)
        self.executor.add_node(late)
        got = []
        late.create_subscription(SafetyReport, 'safety_report', got.append, qos.LATCHED)
        self.assertTrue(self.spin_until(lambda: bool(got), 20.0))
        self.executor.remove_node(late)
        late.destroy_node()

    @staticmethod
    def _first(messages, predicate):
        return next((m for m in messages if predicate(m)), None)


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)


def _sec(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def _speeds(poses):
    """Return (t, speed) over windows of about 0.1 s of sim time."""
    samples = sorted((_sec(p.header.stamp), p.pose.position) for p in poses)
    out, j = [], 0
    for i, (t, p) in enumerate(samples):
        while j < i and t - samples[j][0] > 0.1:
            j += 1
        if j < i and t - samples[j][0] >= 0.05:
            q = samples[j][1]
            d = math.dist((p.x, p.y, p.z), (q.x, q.y, q.z))
            out.append((t, d / (t - samples[j][0])))
    return out
