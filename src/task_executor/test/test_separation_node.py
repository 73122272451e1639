"""Node test: person distances on `hazards` govern the executor's speed (speed and separation).

The executor node with the monitoring's default terms (standing still S_p = 1.3308 m, at full
speed 1.8188 m), real rclpy messages in a private context: hazard arrays with the person's
min_distance every 0.1 s, fresh continue_task decisions, joint commands and the latched
separation_state and task_status out, and the monitoring on /diagnostics.
"""
import math

import pytest

import rclpy  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from safety_common import qos  # noqa: E402
from safety_common.testing import RosHarness  # noqa: E402
from safety_interfaces.msg import (Hazard, HazardArray, MitigationDecision,  # noqa: E402
                                   SeparationState, TaskStatus)
from task_executor.task_executor_node import TaskExecutorNode  # noqa: E402

TASK = """
joint_names: [a, b]
safe_pose: [0.0, 0.0]
actions:
  - {name: reach, positions: [20.0, 0.0], gripper: 0.0}
"""


@pytest.fixture
def graph(tmp_path):
    task_file = tmp_path / 'task.yaml'
    task_file.write_text(TASK)
    harness = RosHarness()
    harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
        Parameter('task_file', value=str(task_file)),
        Parameter('max_joint_velocity', value=[1.0, 1.0]),
        Parameter('max_joint_acceleration', value=[4.0, 4.0]),
        Parameter('tcp_lever_arms', value=[1.0, 1.0])]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    seen = {'status': [], 'command': [], 'separation': [], 'diagnostics': []}
    probe.create_subscription(TaskStatus, 'task_status', seen['status'].append, qos.LATCHED)
    probe.create_subscription(JointState, 'joint_command', seen['command'].append, qos.COMMAND)
    probe.create_subscription(SeparationState, 'separation_state', seen['separation'].append,
                              qos.LATCHED)
    probe.create_subscription(DiagnosticArray, '/diagnostics', seen['diagnostics'].append,
                              qos.EVENT_STREAM)
    joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
    decisions = probe.create_publisher(MitigationDecision, 'mitigation_decision', qos.LATCHED)
    hazards = probe.create_publisher(HazardArray, 'hazards', qos.LATCHED)
    harness.spin_until(lambda: joints.get_subscription_count() > 0
                       and hazards.get_subscription_count() > 0)
    joints.publish(JointState(name=['a', 'b', 'gripper_joint'], position=[0.0, 0.0, 0.0]))

    def frames(seconds, distance):
        """Publish a frame every 0.1 s for `seconds`: hazards (a person at `distance` m, None:
        nobody, NaN: a person without a measured distance) and a continue_task decision."""
        for _ in range(int(round(seconds / 0.1))):
            stamp = probe.get_clock().now().to_msg()
            array = HazardArray(environment='lunar_habitat')
            array.header.stamp = stamp
            if distance is not None:
                array.hazards.append(Hazard(name='human_enters_workspace', source='depth@cam',
                                            min_distance=float(distance)))
            hazards.publish(array)
            decision = MitigationDecision(action='continue_task', mitigate=False)
            decision.header.stamp = stamp
            decisions.publish(decision)
            harness.spin_until(lambda: False, timeout=0.1)

    yield harness, seen, frames
    harness.close()


def speed(command):
    return sum(abs(v) for v in command.velocity[:2])


def test_the_person_distance_governs_the_speed(graph):
    harness, seen, frames = graph
    frames(1.0, None)  # nobody: as without monitoring
    assert seen['status'][-1].state_name == 'running'
    assert seen['separation'][-1].mode == SeparationState.MODE_INACTIVE
    assert math.isnan(seen['separation'][-1].distance)
    assert speed(seen['command'][-1]) == pytest.approx(1.0)

    frames(1.0, 2.5)  # far: full speed
    state = seen['separation'][-1]
    assert (state.mode, state.verdict, state.speed_scale) == \
        (SeparationState.MODE_ACTIVE, 'full', 1.0)
    assert state.distance == pytest.approx(2.5)
    assert speed(seen['command'][-1]) == pytest.approx(1.0)

    frames(1.5, 1.6)  # between S_p standing and at full speed: reduced
    state = seen['separation'][-1]
    assert state.verdict == 'reduced' and 0.0 < state.speed_scale < 1.0
    assert state.protective_distance == pytest.approx(1.6, abs=1e-3)
    assert state.reason.startswith('person 1.60 m away, not approaching; protective distance '
                                   '1.60 m; speed ')
    assert 0.0 < speed(seen['command'][-1]) <= state.allowed_speed + 1e-6
    assert seen['status'][-1].state_name == 'running'

    frames(0.5, 1.0)  # inside S_p standing still: protective stop
    assert seen['separation'][-1].verdict == 'stop'
    assert seen['status'][-1].state_name == 'holding'
    assert 'protective stop' in seen['status'][-1].reason
    assert speed(seen['command'][-1]) == 0.0
    assert harness.spin_until(lambda: any(
        s.name == 'task_executor: speed and separation' and s.level == b'\x01'
        and s.message.startswith('person 1.00 m away')
        for d in seen['diagnostics'] for s in d.status), timeout=2.0)

    frames(1.0, 2.5)  # gone back: resumes on the fresh assessments
    assert seen['status'][-1].state_name == 'running'
    assert seen['separation'][-1].verdict == 'full'


def test_a_person_without_a_measured_distance_leaves_the_speed_as_without_monitoring(graph):
    harness, seen, frames = graph
    frames(1.5, math.nan)  # depth off: the person hazard has no distance
    assert seen['separation'][-1].mode == SeparationState.MODE_INACTIVE
    assert seen['status'][-1].state_name == 'running'
    assert speed(seen['command'][-1]) == pytest.approx(1.0)


def test_a_tracked_person_who_loses_their_distance_holds_the_arm(graph):
    harness, seen, frames = graph
    frames(1.0, 2.5)
    assert seen['separation'][-1].verdict == 'full'
    frames(0.6, math.nan)  # the person hazard stays, its distance is gone: never full speed
    assert seen['separation'][-1].verdict == 'hold'
    assert seen['status'][-1].state_name == 'holding'
    assert speed(seen['command'][-1]) == 0.0


def test_distances_from_an_impostor_are_not_taken_and_the_executor_holds(tmp_path):
    task_file = tmp_path / 'task.yaml'
    task_file.write_text(TASK)
    harness = RosHarness()
    try:
        harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
            Parameter('task_file', value=str(task_file)),
            Parameter('max_joint_velocity', value=[1.0, 1.0]),
            Parameter('max_joint_acceleration', value=[4.0, 4.0]),
            Parameter('tcp_lever_arms', value=[1.0, 1.0]),
            Parameter('hazard_publishers', value=['probe'])]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        rogue = harness.add(rclpy.create_node('rogue_detector', context=harness.context))
        status, separation = [], []
        probe.create_subscription(TaskStatus, 'task_status', status.append, qos.LATCHED)
        probe.create_subscription(SeparationState, 'separation_state', separation.append,
                                  qos.LATCHED)
        joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
        decisions = probe.create_publisher(MitigationDecision, 'mitigation_decision',
                                           qos.LATCHED)
        hazards = rogue.create_publisher(HazardArray, 'hazards', qos.LATCHED)
        harness.spin_until(lambda: joints.get_subscription_count() > 0)
        joints.publish(JointState(name=['a', 'b', 'gripper_joint'], position=[0.0, 0.0, 0.0]))
        for _ in range(15):
            stamp = probe.get_clock().now().to_msg()
            array = HazardArray(environment='lunar_habitat')
            array.header.stamp = stamp
            array.hazards.append(Hazard(name='human_enters_workspace', min_distance=5.0))
            hazards.publish(array)
            decision = MitigationDecision(action='continue_task', mitigate=False)
            decision.header.stamp = stamp
            decisions.publish(decision)
            harness.spin_until(lambda: False, timeout=0.1)
        assert status and status[-1].state_name in ('idle', 'holding')
        assert 'impostor' in status[-1].reason and 'rogue_detector' in status[-1].reason
        # once the graph shows the impostor (a message may come before), none of its
        # distances counts: the last one ages out into a hold
        assert separation[-1].verdict in ('', 'hold')
    finally:
        harness.close()
