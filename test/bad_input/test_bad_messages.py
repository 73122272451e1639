"""Messages with NaN, inf, unknown names or impossible stamps, through the real nodes.

Design (documented in docs/reliability-security.md, "Bad input"):

* risk_mitigator: a confidence that is NaN, infinite or outside [0, 1], a detector status that
  is not one of HazardArray's constants, an assessment for another environment, or one stamped
  more than 10 s ahead of the node clock is a FAULT `hold` that says why. An unknown hazard
  name is not a fault: it counts at the maximum consequence and forces the least autonomous
  action, with a warning. A repeated hazard name keeps its highest confidence.
* task_executor: a decision with non-finite numbers, an action it does not know, a mitigate
  flag that contradicts the action, or a stamp more than 10 s ahead of its clock is rejected:
  the arm holds and the task status says why. A non-finite end-effector pose makes its speed
  unknown, which the TCP speed governor treats as too fast; non-finite joint states are ignored.
* Both: a stamp a little ahead of the node clock (a lagging clock) ages from its arrival, so no
  stamp can keep an assessment or a decision fresh beyond its timeout.
"""
import math

from pathlib import Path

import pytest
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter
from sensor_msgs.msg import JointState

from risk_mitigator.risk_mitigator_node import RiskMitigatorNode
from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import Hazard, HazardArray, MitigationDecision, TaskStatus
from task_executor.motion import TcpSpeedGovernor
from task_executor.parameters import PARAMETERS as EXECUTOR_PARAMETERS
from task_executor.task_executor_node import TaskExecutorNode

MODEL = str(Path(__file__).resolve().parents[2] / 'models' / 'rmaum' / 'lunar_habitat.json')
HUMAN = 'human_enters_workspace'
TASK = """
joint_names: [a, b]
safe_pose: [0.0, 0.0]
actions:
  - {name: reach, positions: [30.0, 20.0], gripper: 0.0}
"""


def executor_overrides(task_file, **values):
    """Parameters for TASK's two joints: every per-joint list cut to two values."""
    out = [Parameter('task_file', value=str(task_file))]
    for spec in EXECUTOR_PARAMETERS:
        if isinstance(spec.default, list):
            out.append(Parameter(spec.name, value=values.pop(spec.name, spec.default[:2])))
    return out + [Parameter(k, value=v) for k, v in values.items()]


# ------------------------------------------------------------------------------ risk_mitigator

@pytest.fixture(scope='module')
def mitigator():
    harness = RosHarness()
    harness.add(RiskMitigatorNode(context=harness.context, parameter_overrides=[
        Parameter('model_path', value=MODEL), Parameter('input_timeout', value=5.0)]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    decisions = []
    probe.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                              qos.LATCHED)
    publisher = probe.create_publisher(HazardArray, 'hazards', qos.LATCHED)
    assert harness.spin_until(lambda: publisher.get_subscription_count() > 0)

    def send(*hazards, ahead=0.0, **fields):
        """Publish a hazard array; return the decision made from it."""
        msg = HazardArray(environment=fields.pop('environment', 'lunar_habitat'),
                          hazards=list(hazards), **fields)
        now = probe.get_clock().now().nanoseconds + int(ahead * 1e9)
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(now, 10 ** 9)
        count = len(decisions)

        def answer():  # the watchdog's STALE holds (no input yet) are not answers
            return next((d for d in decisions[count:]
                         if d.status != MitigationDecision.STATUS_STALE), None)

        publisher.publish(msg)
        assert harness.spin_until(lambda: answer() is not None, timeout=10.0)
        return answer()

    yield send
    harness.close()


@pytest.mark.parametrize('confidence', [math.nan, math.inf, -math.inf, -0.5, 1.5])
def test_non_finite_or_out_of_range_confidence_is_a_fault_hold(mitigator, confidence):
    decision = mitigator(Hazard(name=HUMAN, confidence=confidence))
    assert decision.status == MitigationDecision.STATUS_FAULT and decision.action == 'hold'
    assert f"confidence of '{HUMAN}' must be a finite number in [0, 1]" in decision.explanation
    assert mitigator(Hazard(name=HUMAN, confidence=1.0)).action == 'abort_task'  # still deciding


def test_unknown_hazard_name_forces_the_least_autonomous_action_with_a_warning(mitigator):
    decision = mitigator(Hazard(name='meteor_shower', confidence=0.7))
    assert decision.status == MitigationDecision.STATUS_OK
    assert decision.action == 'abort_task' and decision.mitigate
    assert "Unknown hazard 'meteor_shower'" in decision.explanation
    assert any("unknown hazard 'meteor_shower'" in w for w in decision.warnings)


def test_unknown_detector_status_is_a_fault_hold(mitigator):
    decision = mitigator(detector_status=7)
    assert decision.action == 'hold' and decision.status == MitigationDecision.STATUS_FAULT
    assert 'unknown detector status 7' in decision.explanation


def test_assessment_for_another_environment_is_a_fault_hold(mitigator):
    decision = mitigator(Hazard(name=HUMAN, confidence=1.0), environment='household')
    assert decision.action == 'hold'
    assert "is for 'household', this RMAUM decides for 'lunar_habitat'" in decision.explanation


def test_a_repeated_hazard_name_cannot_hide_the_hazard(mitigator):
    decision = mitigator(Hazard(name=HUMAN, confidence=1.0), Hazard(name=HUMAN, confidence=0.0))
    assert decision.action == 'abort_task' and list(decision.hazard_names) == [HUMAN]


def test_assessment_stamped_far_in_the_future_is_a_fault_hold(mitigator):
    decision = mitigator(ahead=3600.0)
    assert decision.action == 'hold' and decision.status == MitigationDecision.STATUS_FAULT
    assert "s ahead of this node's clock (limit 10 s)" in decision.explanation
    assert mitigator().action == 'continue_task'


def test_a_stamp_a_little_ahead_cannot_keep_the_input_fresh():
    with RosHarness() as harness:
        harness.add(RiskMitigatorNode(context=harness.context, parameter_overrides=[
            Parameter('model_path', value=MODEL), Parameter('input_timeout', value=0.2)]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        decisions = []
        probe.create_subscription(MitigationDecision, 'mitigation_decision', decisions.append,
                                  qos.LATCHED)
        publisher = probe.create_publisher(HazardArray, 'hazards', qos.LATCHED)
        assert harness.spin_until(lambda: publisher.get_subscription_count() > 0)
        msg = HazardArray(environment='lunar_habitat')
        sec, nanosec = divmod(probe.get_clock().now().nanoseconds + 5 * 10 ** 9, 10 ** 9)
        msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
        publisher.publish(msg)
        assert harness.spin_until(lambda: any(d.header.stamp == msg.header.stamp
                                              for d in decisions), timeout=10.0)
        decided = next(d for d in decisions if d.header.stamp == msg.header.stamp)
        assert decided.action == 'continue_task'  # decided: 5 s is a lagging clock, not a fault
        # ... but it ages from its arrival: stale after input_timeout (0.2 s), not after 5.2 s
        count = len(decisions)
        assert harness.spin_until(lambda: any(
            d.status == MitigationDecision.STATUS_STALE for d in decisions[count:]), timeout=4.0)


# ------------------------------------------------------------------------------- task_executor

@pytest.fixture(scope='module')
def executor(tmp_path_factory):
    task_file = tmp_path_factory.mktemp('task') / 'task.yaml'
    task_file.write_text(TASK)
    harness = RosHarness()
    harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=executor_overrides(
        task_file, max_joint_velocity=[0.5, 0.5], max_joint_acceleration=[20.0, 20.0],
        stale_timeout=5.0)))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    seen = {'status': [], 'command': []}
    probe.create_subscription(TaskStatus, 'task_status', seen['status'].append, qos.LATCHED)
    probe.create_subscription(JointState, 'joint_command', seen['command'].append, qos.COMMAND)
    joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
    pose = probe.create_publisher(PoseStamped, 'sim/end_effector_pose', qos.SENSOR_DATA)
    decisions = probe.create_publisher(MitigationDecision, 'mitigation_decision', qos.LATCHED)
    assert harness.spin_until(lambda: joints.get_subscription_count() > 0)
    joints.publish(JointState(name=['a', 'b', 'gripper_joint'], position=[0.0, 0.0, 0.0]))

    def decide(action='continue_task', mitigate=None, ahead=0.0, **fields):
        msg = MitigationDecision(action=action, status=MitigationDecision.STATUS_OK,
                                 mitigate=action != 'continue_task' if mitigate is None
                                 else mitigate, **fields)
        now = probe.get_clock().now().nanoseconds + int(ahead * 1e9)
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(now, 10 ** 9)
        decisions.publish(msg)

    def state():
        return seen['status'][-1] if seen['status'] else None

    def run_until_moving():
        decide()
        assert harness.spin_until(lambda: state() is not None and state().state_name == 'running'
                                  and seen['command'] and seen['command'][-1].position[0] > 0.0,
                                  timeout=10.0)

    yield harness, seen, decide, state, run_until_moving, pose
    harness.close()


BAD_DECISIONS = {
    'nan_autonomy': (dict(autonomy_level=math.nan), 'non-finite fields (autonomy_level=nan)'),
    'inf_total_risk': (dict(total_risk=math.inf), 'total_risk=inf'),
    'nan_utility': (dict(action_names=['abort_task'], action_utilities=[math.nan]),
                    'action_utilities[0]=nan'),
    'unknown_action': (dict(action='dance'), "unknown action 'dance'"),
    'hold_with_status_ok': (dict(action='hold'), "unknown action 'hold'"),
    'abort_without_mitigate': (dict(action='abort_task', mitigate=False),
                               'abort_task without mitigate set'),
    'continue_with_mitigate': (dict(action='continue_task', mitigate=True),
                               'continue_task with mitigate set'),
    'stamped_far_in_the_future': (dict(ahead=3600.0), "s ahead of this node's clock (limit 10 s)"),
}


@pytest.mark.parametrize('case', list(BAD_DECISIONS))
def test_bad_decision_makes_the_arm_hold_and_say_why(executor, case):
    harness, seen, decide, state, run_until_moving, _ = executor
    run_until_moving()
    fields, reason = BAD_DECISIONS[case]
    decide(**fields)
    assert harness.spin_until(lambda: state().state_name == 'holding', timeout=10.0)
    assert state().reason.startswith('holding: rejected decision: ') and reason in state().reason
    # no motion on it: the command comes to rest and stays there
    harness.spin_until(lambda: False, timeout=0.5)
    n = len(seen['command'])
    harness.spin_until(lambda: False, timeout=0.3)
    assert len(seen['command']) > n
    assert {tuple(c.position) for c in seen['command'][n - 1:]} == {tuple(seen['command'][-1]
                                                                         .position)}
    assert state().state_name == 'holding'


def test_a_decision_stamped_a_little_ahead_ages_from_its_arrival(executor):
    harness, _, decide, state, run_until_moving, _ = executor
    run_until_moving()
    decide(ahead=8.0)  # below the 10 s limit: acted on, as from a lagging clock
    harness.spin_until(lambda: False, timeout=0.2)
    assert state().state_name == 'running'
    # stale_timeout is 5 s here: without ageing from its arrival it would stay fresh for 13 s
    assert harness.spin_until(lambda: state().state_name == 'holding', timeout=8.0)
    assert 'the latest decision is' in state().reason and 's old (limit 5.00 s)' in state().reason


def test_non_finite_end_effector_pose_makes_its_speed_unknown(executor):
    harness, seen, _, state, run_until_moving, pose = executor
    run_until_moving()
    msg = PoseStamped()
    msg.pose.position.x = math.nan
    pose.publish(msg)
    assert harness.spin_until(lambda: state().end_effector_speed == math.inf, timeout=10.0)
    # an unknown speed counts as too fast: the governor cuts to its minimum scale
    governor = TcpSpeedGovernor()
    assert governor.scale(True, math.inf) == pytest.approx(0.02)


def test_non_finite_joint_states_are_ignored(tmp_path):
    task_file = tmp_path / 'task.yaml'
    task_file.write_text(TASK)
    with RosHarness() as harness:
        harness.add(TaskExecutorNode(context=harness.context,
                                     parameter_overrides=executor_overrides(task_file)))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        status = []
        probe.create_subscription(TaskStatus, 'task_status', status.append, qos.LATCHED)
        joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
        assert harness.spin_until(lambda: joints.get_subscription_count() > 0)
        for _ in range(5):
            joints.publish(JointState(name=['a', 'b'], position=[math.nan, math.inf]))
            harness.spin_until(lambda: False, timeout=0.05)
        assert status and status[-1].state_name == 'idle'
        assert status[-1].reason == 'waiting for joint states'
