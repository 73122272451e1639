"""Graph test: with an unreadable RMAUM file the whole graph fails safe.

The risk mitigator cannot load its model, so every decision is a FAULT "hold"; the executor
must never start the task, the arm must not move, and the report must say ERROR and why.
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
from safety_interfaces.msg import MitigationDecision, SafetyReport, TaskStatus

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

OBSERVE_SIM_SECONDS = 8.0
MISSING_MODEL = '/nonexistent/lunar_habitat.json'


@pytest.mark.launch_test
@pytest.mark.graph
def generate_test_description():
    demo = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'lunar_habitat_demo.launch.py')
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(demo), launch_arguments={
            'console': 'false', 'model_path': MISSING_MODEL}.items()),
        launch_testing.actions.ReadyToTest(),
    ])


class TestMissingModel(unittest.TestCase):

    def test_executor_holds_and_the_report_says_why(self):
        context = rclpy.Context()
        rclpy.init(context=context)
        node = rclpy.create_node('graph_test_listener', context=context)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        decisions, reports, poses, status = [], [], [], []
        node.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                                 qos.LATCHED)
        node.create_subscription(SafetyReport, 'safety_report', reports.append, qos.LATCHED)
        node.create_subscription(PoseStamped, 'sim/end_effector_pose', poses.append,
                                 qos.SENSOR_DATA)
        node.create_subscription(TaskStatus, 'task_status', status.append, qos.LATCHED)
        deadline = time.monotonic() + 90.0

        def sim_time():
            return poses[-1].header.stamp.sec + poses[-1].header.stamp.nanosec * 1e-9 \
                if poses else 0.0

        while time.monotonic() < deadline and sim_time() < OBSERVE_SIM_SECONDS:
            executor.spin_once(timeout_sec=0.05)
        try:
            self.assertGreaterEqual(sim_time(), OBSERVE_SIM_SECONDS, 'the sim did not run')
            self.assertTrue(decisions, 'no decision published')
            self.assertEqual({d.action for d in decisions}, {'hold'})
            self.assertTrue(all(d.status == MitigationDecision.STATUS_FAULT for d in decisions))
            self.assertIn(MISSING_MODEL, decisions[-1].explanation)
            self.assertTrue(status, 'no task status published')
            self.assertNotIn('running', {s.state_name for s in status})
            first, last = poses[0].pose.position, poses[-1].pose.position
            moved = math.dist((first.x, first.y, first.z), (last.x, last.y, last.z))
            self.assertLess(moved, 0.005, f'the end effector moved {moved:.3f} m')
            self.assertEqual(reports[-1].level, SafetyReport.ERROR)
            self.assertIn('RMAUM unavailable', reports[-1].summary)
        finally:
            node.destroy_node()
            rclpy.try_shutdown(context=context)


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
