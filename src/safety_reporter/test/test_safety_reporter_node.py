"""Node test: hazards, decision and task status in, a latched plain-language report out."""
import pytest

import rclpy  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402

from safety_common import qos  # noqa: E402
from safety_common.testing import RosHarness  # noqa: E402
from safety_interfaces.msg import (Hazard, HazardArray, MitigationDecision,  # noqa: E402
                                   SafetyReport, TaskStatus)
from safety_reporter.safety_reporter_node import SafetyReporterNode  # noqa: E402


def test_abort_report_is_published_latched_and_reaches_a_late_subscriber(tmp_path):
    with RosHarness() as harness:
        reporter = harness.add(SafetyReporterNode(
            context=harness.context,
            parameter_overrides=[Parameter('run_report_dir', value=str(tmp_path))]))
        diagnostics = []
        reporter.create_subscription(DiagnosticArray, '/diagnostics', diagnostics.append,
                                     qos.EVENT_STREAM)
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        pubs = {t: probe.create_publisher(m, n, qos.LATCHED) for t, m, n in [
            ('hazards', HazardArray, 'hazards'),
            ('decision', MitigationDecision, 'mitigation_decision'),
            ('status', TaskStatus, 'task_status')]}
        harness.spin_until(lambda: all(p.get_subscription_count() for p in pubs.values()))
        stamp = probe.get_clock().now().to_msg()
        hazards = HazardArray(hazards=[Hazard(name='human_enters_workspace', likelihood=1,
                                              consequence=5, risk=0.2, confidence=1.0)])
        hazards.header.stamp = stamp
        decision = MitigationDecision(action='abort_task', mitigate=True, total_risk=0.2,
                                      risk_threshold=0.32, explanation='person present')
        decision.header.stamp = stamp
        status = TaskStatus(state=TaskStatus.STATE_ABORTED, state_name='aborted',
                            current_action='move_to_container', action_index=3, action_count=6,
                            active_mitigation='abort_task', reason='at safe pose',
                            at_safe_pose=True)
        status.header.stamp = stamp
        pubs['hazards'].publish(hazards)
        pubs['decision'].publish(decision)
        pubs['status'].publish(status)
        harness.spin_until(lambda: False, timeout=0.5)

        late = harness.add(rclpy.create_node('late_listener', context=harness.context))
        reports = []
        late.create_subscription(SafetyReport, 'safety_report', reports.append, qos.LATCHED)
        assert harness.spin_until(lambda: any(r.level == SafetyReport.WARN for r in reports))
        report = [r for r in reports if r.level == SafetyReport.WARN][-1]
        assert report.summary.startswith('Astronaut entered the workspace (risk 1×5/25 = 0.20)')
        assert 'task aborted' in report.summary and report.mitigation == 'abort_task'
        assert report.hazards[0].name == 'human_enters_workspace'
        assert report.operator_request
        # the same state on /diagnostics, and the end-of-run report once the task ended
        assert harness.spin_until(lambda: any(
            s.name == 'safety: overall' and s.level == bytes([1]) for a in diagnostics
            for s in a.status))
        written = sorted(p.name for p in tmp_path.iterdir())
        assert len(written) == 2 and written[0].endswith('.json') and written[1].endswith('.md')
        assert 'aborted' in (tmp_path / written[1]).read_text()


def test_no_inputs_is_stale():
    with RosHarness() as harness:
        harness.add(SafetyReporterNode(context=harness.context))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        reports = []
        probe.create_subscription(SafetyReport, 'safety_report', reports.append, qos.LATCHED)
        assert harness.spin_until(lambda: bool(reports))
        assert reports[-1].level == SafetyReport.STALE
        assert list(reports[-1].stale_inputs) == ['hazards', 'decision', 'task_status']


def test_levels_can_change_in_any_order_without_killing_the_node():
    """STALE (error log) -> OK (info) -> WARN (warning) -> ERROR, all from one node."""
    with RosHarness() as harness:
        harness.add(SafetyReporterNode(context=harness.context))
        probe = harness.add(rclpy.create_node('probe', context=harness.context))
        reports = []
        probe.create_subscription(SafetyReport, 'safety_report', reports.append, qos.LATCHED)
        hazards_pub = probe.create_publisher(HazardArray, 'hazards', qos.LATCHED)
        decision_pub = probe.create_publisher(MitigationDecision, 'mitigation_decision',
                                              qos.LATCHED)
        status_pub = probe.create_publisher(TaskStatus, 'task_status', qos.LATCHED)
        assert harness.spin_until(lambda: reports and reports[-1].level == SafetyReport.STALE)

        def publish(hazards, action, status=MitigationDecision.STATUS_OK, detector=0):
            stamp = probe.get_clock().now().to_msg()
            h = HazardArray(hazards=hazards, detector_status=detector,
                            status_message='bad image' if detector else '')
            d = MitigationDecision(action=action, mitigate=action != 'continue_task',
                                   status=status)
            t = TaskStatus(state_name='running', current_action='approach_sample',
                           action_count=6)
            for msg, pub in ((h, hazards_pub), (d, decision_pub), (t, status_pub)):
                msg.header.stamp = stamp
                pub.publish(msg)

        astronaut = [Hazard(name='human_enters_workspace', likelihood=1, consequence=5,
                            risk=0.2)]
        for hazards, action, status, detector, level in [
                ([], 'continue_task', 0, 0, SafetyReport.OK),
                (astronaut, 'abort_task', 0, 0, SafetyReport.WARN),
                ([], 'hold', 1, 2, SafetyReport.ERROR)]:
            def arrived():
                publish(hazards, action, status, detector)
                return reports[-1].level == level
            assert harness.spin_until(arrived, timeout=5.0), f'no report at level {level}'
