"""Executor and auto operator together: a request for help is answered, marked automatic."""
import rclpy
from rclpy.parameter import Parameter
from sensor_msgs.msg import JointState

from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import MitigationDecision, TaskStatus
from safety_reporter.auto_operator_node import AutoOperatorNode
from task_executor.task_executor_node import TaskExecutorNode

TASK = """
joint_names: [a, b]
safe_pose: [0.0, 0.0]
actions:
  - {name: reach, positions: [0.3, 0.2], gripper: 0.0}
  - {name: lift, positions: [0.3, 0.4], gripper: 0.0}
"""


def test_request_for_help_is_denied_automatically_and_the_arm_retreats(tmp_path):
    task_file = tmp_path / 'task.yaml'
    task_file.write_text(TASK)
    with RosHarness() as harness:
        harness.add(AutoOperatorNode(context=harness.context))
        harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
            Parameter('task_file', value=str(task_file)), Parameter('pause_dwell', value=0.1),
            Parameter('max_joint_velocity', value=[0.5, 0.5]),
            Parameter('max_joint_acceleration', value=[2.0, 2.0]),
            Parameter('tcp_lever_arms', value=[1.0, 1.0])]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        status = []
        probe.create_subscription(TaskStatus, 'task_status', status.append, qos.LATCHED)
        joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
        decisions = probe.create_publisher(MitigationDecision, 'mitigation_decision', qos.LATCHED)
        harness.spin_until(lambda: joints.get_subscription_count() > 0)
        joints.publish(JointState(name=['a', 'b'], position=[0.0, 0.0]))

        def decide(action):
            msg = MitigationDecision(action=action, mitigate=action != 'continue_task')
            msg.header.stamp = probe.get_clock().now().to_msg()
            decisions.publish(msg)
            return bool(status) and status[-1].state_name

        assert harness.spin_until(lambda: decide('continue_task') == 'running', timeout=5.0)
        assert harness.spin_until(
            lambda: decide('ask_human_intervention_to_proceed') in ('mitigating', 'aborted'),
            timeout=5.0)
        last = status[-1]
        assert last.operator_answer == 'deny' and last.operator_automatic
        assert 'needs help' in last.operator_question
