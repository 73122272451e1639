"""The report console ends a run that hears no safety report: later at start-up than after.

The first report may take `startup_timeout` wall seconds (a graph starting on a loaded machine
loads its models and renderers and discovers its peers); once reports come, a silence of
`report_timeout` means the reporter is gone. Real rclpy nodes in a private context.
"""
import time

import pytest
import rclpy
from rclpy.parameter import Parameter

from safety_common import qos
from safety_common.testing import RosHarness
from safety_interfaces.msg import SafetyReport
from safety_reporter.report_console_node import ReportConsole


@pytest.fixture
def console():
    harness = RosHarness()
    built = time.monotonic()  # the console's clock starts in its constructor
    node = harness.add(ReportConsole(context=harness.context, parameter_overrides=[
        Parameter('report_timeout', value=0.5), Parameter('startup_timeout', value=2.0)]))
    probe = harness.add(rclpy.create_node('probe', context=harness.context))
    reports = probe.create_publisher(SafetyReport, 'safety_report', qos.LATCHED)
    yield harness, node, reports, built
    harness.close()


def test_the_first_report_may_take_the_start_up_time(console, capsys):
    harness, node, _, built = console
    assert harness.spin_until(lambda: node.exit_code is not None, timeout=5.0)
    waited = time.monotonic() - built
    assert node.exit_code == 1 and waited >= 2.0  # not report_timeout's 0.5 s
    assert 'FAILED: no safety report within 2 s of the start' in capsys.readouterr().out


def test_once_reports_come_a_silence_of_the_report_timeout_fails(console, capsys):
    harness, node, reports, _ = console
    assert harness.spin_until(lambda: reports.get_subscription_count() > 0)
    reports.publish(SafetyReport(sequence=1, summary='all clear'))
    assert harness.spin_until(lambda: node._last_report is not None)
    heard = time.monotonic()
    assert harness.spin_until(lambda: node.exit_code is not None, timeout=3.0)
    assert node.exit_code == 1 and time.monotonic() - heard < 1.9  # before the start-up time
    assert 'FAILED: no safety report for 0.5 s' in capsys.readouterr().out
