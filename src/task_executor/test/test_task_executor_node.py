"""Node tests: decisions and joint states in, joint commands and task status out."""
import pytest

import rclpy  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from safety_common import qos  # noqa: E402
from safety_common.testing import RosHarness  # noqa: E402
from safety_interfaces.msg import MitigationDecision, TaskStatus  # noqa: E402
from task_executor.task_executor_node import TaskExecutorNode  # noqa: E402

TASK = """
joint_names: [a, b]
safe_pose: [0.0, 0.0]
actions:
  - {name: reach, positions: [0.3, 0.2], gripper: 0.0}
  - {name: grasp, positions: [0.3, 0.1], gripper: 0.025}
"""


@pytest.fixture
def graph(tmp_path):
    task_file = tmp_path / 'task.yaml'
    task_file.write_text(TASK)
    harness = RosHarness()
    harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
        Parameter('task_file', value=str(task_file)),
        Parameter('max_joint_velocity', value=[0.5, 0.5]),
        Parameter('max_joint_acceleration', value=[2.0, 2.0]),
        Parameter('tcp_lever_arms', value=[1.0, 1.0])]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    seen = {'status': [], 'command': []}
    probe.create_subscription(TaskStatus, 'task_status', seen['status'].append, qos.LATCHED)
    probe.create_subscription(JointState, 'joint_command', seen['command'].append, qos.COMMAND)
    joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
    decisions = probe.create_publisher(MitigationDecision, 'mitigation_decision', qos.LATCHED)
    harness.spin_until(lambda: joints.get_subscription_count() > 0)
    joints.publish(JointState(name=['a', 'b', 'gripper_joint'], position=[0.0, 0.0, 0.0]))

    def decide(action, status=MitigationDecision.STATUS_OK):
        msg = MitigationDecision(action=action, mitigate=action != 'continue_task', status=status)
        msg.header.stamp = probe.get_clock().now().to_msg()
        decisions.publish(msg)

    yield harness, seen, decide
    harness.close()


def latest_state(seen):
    return seen['status'][-1].state_name if seen['status'] else None


def test_without_decisions_the_arm_does_not_move(graph):
    harness, seen, _ = graph
    harness.spin_until(lambda: len(seen['command']) > 10, timeout=3.0)
    assert seen['command'], 'no joint command published'
    assert all(list(c.position[:2]) == [0.0, 0.0] for c in seen['command'])
    assert latest_state(seen) == 'idle'


def test_fresh_safe_decisions_run_the_task_and_an_abort_stops_it(graph):
    harness, seen, decide = graph
    for _ in range(15):
        decide('continue_task')
        harness.spin_until(lambda: False, timeout=0.05)
    assert latest_state(seen) == 'running'
    moving = seen['command'][-1]
    assert moving.position[0] > 0.0
    # the driver moves the setpoint on along its velocity (gripper last, at rest)
    assert len(moving.velocity) == len(moving.name) and any(moving.velocity[:2])
    assert moving.velocity[-1] == 0.0
    decide('abort_task')
    assert harness.spin_until(lambda: latest_state(seen) in ('paused', 'mitigating'), timeout=2.0)


def test_decisions_that_stop_arriving_make_it_hold(graph):
    harness, seen, decide = graph
    for _ in range(10):
        decide('continue_task')
        harness.spin_until(lambda: False, timeout=0.05)
    assert harness.spin_until(lambda: latest_state(seen) == 'holding', timeout=2.0)
    assert 'old' in seen['status'][-1].reason


def test_fault_decision_holds(graph):
    harness, seen, decide = graph
    for _ in range(5):
        decide('continue_task')
        harness.spin_until(lambda: False, timeout=0.05)
    decide('hold', MitigationDecision.STATUS_FAULT)
    assert harness.spin_until(lambda: latest_state(seen) == 'holding', timeout=2.0)


def test_stale_timeout_change_is_validated_and_applied(graph):
    harness, seen, decide = graph
    node = harness.nodes[0]
    rejected = node.set_parameters([Parameter('stale_timeout', value=50.0)])[0]
    assert not rejected.successful
    accepted = node.set_parameters([Parameter('stale_timeout', value=1.5)])[0]
    assert accepted.successful
    for _ in range(5):
        decide('continue_task')
        harness.spin_until(lambda: False, timeout=0.05)
    # 0.6 s without decisions: stale at the default 0.3 s, fresh at 1.5 s
    harness.spin_until(lambda: False, timeout=0.6)
    assert seen['status'][-1].state_name == 'running'
