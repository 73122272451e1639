"""Node tests: the executor against impostors on its decisions and its operator service."""
import pytest

import rclpy
from rclpy.parameter import Parameter
from rclpy.task import Future
from sensor_msgs.msg import JointState

from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import MitigationDecision, TaskStatus
from safety_interfaces.srv import OperatorRequest
from safety_reporter.auto_operator_node import AutoOperatorNode
from task_executor.task_executor_node import TaskExecutorNode

TASK = """
joint_names: [a, b]
safe_pose: [0.0, 0.0]
actions:
  - {name: reach, positions: [0.3, 0.2], gripper: 0.0}
  - {name: lift, positions: [0.3, 0.4], gripper: 0.0}
"""
ASK = 'ask_human_intervention_to_proceed'


def _graph(tmp_path, add_operator):
    task_file = tmp_path / 'task.yaml'
    task_file.write_text(TASK)
    harness = RosHarness()
    add_operator(harness)
    harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
        Parameter('task_file', value=str(task_file)), Parameter('pause_dwell', value=0.1),
        Parameter('max_joint_velocity', value=[0.5, 0.5]),
        Parameter('max_joint_acceleration', value=[2.0, 2.0]),
        Parameter('tcp_lever_arms', value=[1.0, 1.0]),
        Parameter('decision_publishers', value=['probe']),
        Parameter('operator_servers', value=['auto_operator'])]))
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

    return harness, status, decide


@pytest.fixture
def graph(tmp_path):
    harness, status, decide = _graph(
        tmp_path, lambda h: h.add(AutoOperatorNode(context=h.context)))
    yield harness, status, decide
    harness.close()


def _rogue(harness, name):
    return harness.add(rclpy.create_node(name, context=harness.context))


def _leave(harness, node):
    harness.nodes.remove(node)
    harness.executor.remove_node(node)
    node.destroy_node()


def test_a_second_operator_server_is_never_asked_and_the_executor_holds(graph):
    harness, status, decide = graph
    assert harness.spin_until(lambda: decide('continue_task') == 'running', timeout=5.0)
    asked = []
    rogue = _rogue(harness, 'hrrt_operator')

    def answer(request, response):
        asked.append(request)
        response.answer = OperatorRequest.Response.ANSWER_APPROVE
        return response
    rogue.create_service(OperatorRequest, 'operator_request', answer)
    assert harness.spin_until(lambda: decide('continue_task') == 'holding'
                              and '2 servers of operator_request' in status[-1].reason,
                              timeout=5.0), status[-1].reason
    # the robot needs help meanwhile: it holds and asks no one
    assert not harness.spin_until(lambda: decide(ASK) != 'holding', timeout=1.5)
    assert asked == [] and status[-1].operator_answer == ''
    _leave(harness, rogue)
    # once it is gone, the real operator is asked (the auto policy denies: the arm retreats)
    assert harness.spin_until(lambda: decide(ASK) in ('mitigating', 'aborted'), timeout=10.0), \
        status[-1].reason
    assert status[-1].operator_answer == 'deny' and status[-1].operator_automatic
    assert asked == []


def test_an_answer_that_comes_while_a_second_server_is_up_is_not_taken(tmp_path):
    # the trusted operator answers when the test says; a second server appears meanwhile
    calls, answers = [], []

    def add_operator(harness):
        node = harness.add(rclpy.create_node('auto_operator', context=harness.context))

        async def answer(request, response):
            calls.append(request)
            future = Future()
            answers.append(future)
            response.answer = await future
            return response
        node.create_service(OperatorRequest, 'operator_request', answer)
    harness, status, decide = _graph(tmp_path, add_operator)
    try:
        assert harness.spin_until(lambda: decide('continue_task') == 'running', timeout=5.0)
        assert harness.spin_until(lambda: decide(ASK) and calls, timeout=5.0), status[-1].reason
        rogue = _rogue(harness, 'hrrt_operator')
        rogue.create_service(OperatorRequest, 'operator_request',
                             lambda request, response: response)
        assert harness.spin_until(lambda: decide(ASK) and 'impostor' in status[-1].reason
                                  and '2 servers of operator_request' in status[-1].reason,
                                  timeout=5.0), status[-1].reason
        # the pending call is answered now: the answer may be anyone's, so it is not taken
        answers[0].set_result(OperatorRequest.Response.ANSWER_APPROVE)
        assert not harness.spin_until(lambda: decide(ASK) and status[-1].operator_answer,
                                      timeout=1.5), status[-1].operator_answer
        assert status[-1].state_name == 'holding'
        _leave(harness, rogue)
        # once it is gone the operator is asked again, and that answer is taken
        assert harness.spin_until(lambda: decide(ASK) and len(calls) == 2, timeout=10.0), \
            status[-1].reason
        answers[1].set_result(OperatorRequest.Response.ANSWER_APPROVE)
        assert harness.spin_until(lambda: decide(ASK) and status[-1].operator_answer == 'approve',
                                  timeout=5.0), status[-1].reason
        assert not status[-1].operator_automatic
    finally:
        harness.close()


def test_decisions_from_an_unexpected_publisher_hold_the_executor(graph):
    harness, status, decide = graph
    assert harness.spin_until(lambda: decide('continue_task') == 'running', timeout=5.0)
    rogue = _rogue(harness, 'rogue_decider')
    forged = rogue.create_publisher(MitigationDecision, 'mitigation_decision', qos.LATCHED)

    def forge():
        msg = MitigationDecision(action='continue_task')
        msg.header.stamp = rogue.get_clock().now().to_msg()
        forged.publish(msg)
    rogue.create_timer(0.02, forge)
    assert harness.spin_until(lambda: decide('continue_task') == 'holding'
                              and '/rogue_decider' in status[-1].reason, timeout=5.0), \
        status[-1].reason
    assert not harness.spin_until(lambda: decide('continue_task') == 'running', timeout=1.0)
    _leave(harness, rogue)
    assert harness.spin_until(lambda: decide('continue_task') == 'running', timeout=10.0), \
        status[-1].reason
