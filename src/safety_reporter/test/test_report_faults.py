"""Faults in the reports: stale inputs name their node, a stopped clock, a restarted simulator."""
import time

import pytest
import rclpy
from builtin_interfaces.msg import Time
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import HazardArray, MitigationDecision, SafetyReport, TaskStatus
from safety_reporter.report_builder import (OK, STALE, ClockWatch, DecisionSnapshot,
                                            HazardsSnapshot, ReportBuilder, TaskSnapshot,
                                            diagnostics)
from safety_reporter.safety_reporter_node import SafetyReporterNode


@pytest.fixture
def builder():
    return ReportBuilder('lunar_habitat', 'imetro', {}, stale_after=1.0)


def inputs(t):
    return (HazardsSnapshot(t, 0, '', ()),
            DecisionSnapshot(t, 0, 'continue_task', False, 'all clear', 0.0, 0.32),
            TaskSnapshot(t, 'running', 'reach', 0, 2, '', 'because', False))


@pytest.mark.parametrize('missing, node', [(0, 'hazard_detector'), (1, 'risk_mitigator'),
                                           (2, 'task_executor')])
def test_a_stale_input_names_the_node_behind_it(builder, missing, node):
    snaps = list(inputs(10.0))
    snaps[missing] = None
    report = builder.build(10.0, *snaps)
    assert report.level == STALE
    assert node in report.summary and node in report.operator_request


def test_an_input_not_heard_yet_reads_apart_from_one_gone_quiet(builder):
    hazards, decision, task = inputs(10.0)
    starting = builder.build(10.0, None, decision, task)
    assert starting.level == STALE and starting.stale_inputs == ('hazards',)
    assert starting.summary.startswith('No hazards yet (from hazard_detector)')
    assert 'until they come' in starting.summary and 'for more than' not in starting.summary
    quiet = builder.build(12.0, hazards, None, inputs(12.0)[2])
    assert quiet.summary.startswith('No decision yet') and 'No fresh hazards for more than 1.0 s' \
        in quiet.summary and 'until they return' in quiet.summary


def test_a_stopped_clock_is_a_stale_input_of_the_sim(builder):
    report = builder.build(10.0, *inputs(10.0), clock_fault='No simulation clock for more than '
                                                            '1.0 s of wall time')
    assert report.level == STALE and report.stale_inputs == ('clock',)
    assert 'sim_node' in report.summary and 'No simulation clock' in report.summary
    names = {e.name: e.level for e in diagnostics(report, *inputs(10.0))}
    assert names['safety: sim_node'] == STALE


def test_inputs_from_a_clock_that_went_back_are_stale(builder):
    assert builder.build(0.5, *inputs(30.0)).stale_inputs == ('hazards', 'decision',
                                                              'task_status')
    assert builder.build(30.2, *inputs(30.0)).level == OK


def test_clock_watch():
    watch = ClockWatch(1.0)
    watch.observe(0.0, 10.0)
    assert watch.fault(20.0) == ''  # never advanced: the sim waits for the graph
    watch.observe(0.1, 20.0)
    assert watch.fault(21.0) == '' and watch.fault(21.1).startswith('No simulation clock')
    assert watch.observe(0.0, 22.0) == pytest.approx(0.1)


def _stamp(t):
    return Time(sec=int(t), nanosec=int(round((t % 1.0) * 1e9)) % 1_000_000_000)


def test_node_reports_a_stopped_clock_from_wall_time_and_drops_the_old_world(tmp_path):
    with RosHarness() as harness:
        harness.add(SafetyReporterNode(context=harness.context, parameter_overrides=[
            Parameter('use_sim_time', value=True), Parameter('clock_timeout', value=0.5),
            Parameter('heartbeat_period', value=0.5),
            Parameter('run_report_dir', value=str(tmp_path))]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        reports = []
        probe.create_subscription(SafetyReport, 'safety_report', reports.append, qos.LATCHED)
        clock = probe.create_publisher(Clock, '/clock', qos.CLOCK)
        pubs = [probe.create_publisher(m, n, qos.LATCHED) for m, n in [
            (HazardArray, 'hazards'), (MitigationDecision, 'mitigation_decision'),
            (TaskStatus, 'task_status')]]
        harness.spin_until(lambda: all(p.get_subscription_count() for p in pubs))
        sim = [0.0]

        def run(seconds, ticking=True, publish=True, until=lambda: False):
            deadline = time.monotonic() + seconds
            while time.monotonic() < deadline and not until():
                if ticking:
                    sim[0] += 0.01
                    clock.publish(Clock(clock=_stamp(sim[0])))
                if publish:
                    for pub, msg in zip(pubs, (HazardArray(), MitigationDecision(
                            action='continue_task'), TaskStatus(state_name='running'))):
                        msg.header.stamp = _stamp(sim[0])
                        pub.publish(msg)
                harness.spin_until(lambda: False, timeout=0.01)
            return until()

        assert run(3.0, until=lambda: reports and reports[-1].level == SafetyReport.OK)
        # the simulator dies: the sim-time timer is frozen, the wall-time one reports it
        assert run(3.0, ticking=False, publish=False,
                   until=lambda: reports[-1].level == SafetyReport.STALE)
        assert list(reports[-1].stale_inputs) == ['clock'] and 'sim_node' in reports[-1].summary
        count = len(reports)
        run(1.2, ticking=False, publish=False)
        assert len(reports) > count  # still repeated while the clock is stopped
        # it restarts at t = 0 but the nodes have not published yet: the old world is gone
        sim[0] = 0.0
        assert run(2.0, publish=False,
                   until=lambda: set(reports[-1].stale_inputs) == {'hazards', 'decision',
                                                                  'task_status'})
        assert run(3.0, until=lambda: reports[-1].level == SafetyReport.OK)


def test_node_heartbeats_on_wall_time_while_the_clock_runs_slow(tmp_path):
    """A loaded machine slows the simulator: the report still comes every heartbeat in wall
    seconds, so a listener that judges liveness in wall time does not take it for dead."""
    with RosHarness() as harness:
        harness.add(SafetyReporterNode(context=harness.context, parameter_overrides=[
            Parameter('use_sim_time', value=True), Parameter('heartbeat_period', value=0.5),
            Parameter('clock_timeout', value=5.0),
            Parameter('run_report_dir', value=str(tmp_path))]))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        heard = []  # wall time of every report
        probe.create_subscription(SafetyReport, 'safety_report',
                                  lambda r: heard.append(time.monotonic()), qos.LATCHED)
        clock = probe.create_publisher(Clock, '/clock', qos.CLOCK)
        harness.spin_until(lambda: clock.get_subscription_count() > 0)
        sim = 0.0

        def run(seconds, step):
            deadline = time.monotonic() + seconds
            while time.monotonic() < deadline:
                nonlocal sim
                sim += step
                clock.publish(Clock(clock=_stamp(sim)))
                harness.spin_until(lambda: False, timeout=0.01)

        run(1.5, 0.01)  # about real time: the sim-time timer publishes the first reports
        assert heard, 'no report at all'
        slow_from = time.monotonic()
        run(4.0, 0.0002)  # 0.01-0.02x real time: one sim heartbeat would take 25+ wall seconds
        late = [t for t in heard if t > slow_from]
        gaps = [b - a for a, b in zip([slow_from, *late], late)]
        assert len(late) >= 4 and max(gaps) < 1.5, gaps
