"""Node tests of the executor's input watchdogs: silent reporter, stopped clock, sim restart.

The executor runs on sim time here; the probe plays the simulator (/clock, joint states), the
mitigator (decisions) and the reporter (safety reports), and stops each of them in turn.
"""
import re
import time

import pytest
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import MitigationDecision, SafetyReport, TaskStatus
from task_executor.task_executor_node import TaskExecutorNode

TASK = """
joint_names: [a, b]
safe_pose: [0.0, 0.0]
actions:
  - {name: reach, positions: [3.0, 2.0], gripper: 0.0}
  - {name: back, positions: [0.0, 0.0], gripper: 0.0}
"""


def stamp(t):
    return Time(sec=int(t), nanosec=int(round((t % 1.0) * 1e9)) % 1_000_000_000)


class FakeGraph:
    """The executor's surroundings, on a sim clock that the test advances."""

    def __init__(self, harness, probe):
        self.harness, self.probe = harness, probe
        self.sim = 0.0
        self.status, self.diagnostics = [], []
        probe.create_subscription(TaskStatus, 'task_status', self.status.append, qos.LATCHED)
        probe.create_subscription(DiagnosticArray, '/diagnostics', self._on_diagnostics,
                                  qos.EVENT_STREAM)
        self.clock = probe.create_publisher(Clock, '/clock', qos.CLOCK)
        self.joints = probe.create_publisher(JointState, 'joint_states', qos.SENSOR_DATA)
        self.decisions = probe.create_publisher(MitigationDecision, 'mitigation_decision',
                                                qos.LATCHED)
        self.reports = probe.create_publisher(SafetyReport, 'safety_report', qos.LATCHED)

    def _on_diagnostics(self, msg):
        self.diagnostics += [s for s in msg.status if s.name == 'task_executor: input watchdog']

    def run(self, seconds, clock=True, decide=True, report=True, until=None):
        """Advance sim time with wall time for `seconds`, publishing what is asked."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if clock:
                self.sim += 0.01
                self.clock.publish(Clock(clock=stamp(self.sim)))
                self.joints.publish(JointState(header=_header(self.sim), name=['a', 'b'],
                                               position=[0.0, 0.0]))
            if decide:
                self.decisions.publish(MitigationDecision(header=_header(self.sim),
                                                          action='continue_task'))
            if report:
                self.reports.publish(SafetyReport(header=_header(self.sim)))
            self.harness.spin_until(lambda: False, timeout=0.01)
            if until is not None and until():
                return True
        return until() if until is not None else True

    @property
    def state(self):
        return self.status[-1].state_name if self.status else None


def _header(t):
    from std_msgs.msg import Header
    return Header(stamp=stamp(t))


@pytest.fixture
def graph(tmp_path):
    task_file = tmp_path / 'task.yaml'
    task_file.write_text(TASK)
    harness = RosHarness()
    harness.add(TaskExecutorNode(context=harness.context, parameter_overrides=[
        Parameter('use_sim_time', value=True), Parameter('task_file', value=str(task_file)),
        Parameter('max_joint_velocity', value=[0.5, 0.5]),
        Parameter('max_joint_acceleration', value=[2.0, 2.0]),
        Parameter('tcp_lever_arms', value=[1.0, 1.0]),
        Parameter('report_timeout', value=0.5), Parameter('clock_timeout', value=0.5)]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    fake = FakeGraph(harness, probe)
    harness.spin_until(lambda: fake.joints.get_subscription_count() > 0)
    assert fake.run(5.0, until=lambda: fake.state == 'running'), fake.status[-1:]
    yield fake
    harness.close()


def test_silent_reporter_holds_and_its_return_resumes(graph):
    assert graph.run(3.0, report=False, until=lambda: graph.state == 'holding')
    assert 'no safety report' in graph.status[-1].reason
    assert 'safety_reporter' in graph.status[-1].reason
    assert graph.run(3.0, until=lambda: graph.state == 'running')


def test_stopped_clock_is_a_reported_fault_and_a_hold(graph):
    assert graph.run(3.0, clock=False, decide=False, report=False,
                     until=lambda: graph.state == 'holding')
    assert 'simulation clock' in graph.status[-1].reason
    assert graph.run(2.0, clock=False, decide=False, report=False,
                     until=lambda: graph.diagnostics and graph.diagnostics[-1].level == b'\x03')
    assert 'sim_node' in graph.diagnostics[-1].message
    # the clock runs again: fresh decisions newer than the hold resume the task
    assert graph.run(3.0, until=lambda: graph.state == 'running')


def test_sim_restart_starts_the_task_over_on_fresh_evidence(graph):
    graph.sim += 30.0  # an old world, well ahead of the restarted one
    graph.run(0.5)
    old_world = graph.sim
    graph.run(1.0, clock=False, decide=False, report=False)
    graph.sim = 0.0  # the simulator comes back with a fresh world at t = 0
    assert graph.run(3.0, decide=False, until=lambda: 'simulator restarted' in (
        graph.status[-1].reason if graph.status else ''))
    assert graph.state == 'idle'
    went_back_from = float(re.search(r'went back from ([\d.]+) s', graph.status[-1].reason)[1])
    assert went_back_from == pytest.approx(old_world, abs=0.1)
    # a decision of the old world, stamped ~30 s ahead of the clock, must not start it
    graph.decisions.publish(MitigationDecision(header=_header(old_world), action='continue_task'))
    graph.run(0.5, decide=False)
    assert graph.state == 'idle'
    assert graph.run(3.0, until=lambda: graph.state == 'running')
