"""A terminal view of the safety graph: prints reports as they happen, then a run summary.

`make demo` runs it in the launch file; when `exit_on_task_end` is set it prints the one-screen
summary and exits 0 once the task has ended (done, or aborted with the arm at its safe pose),
which ends the launch. It exits 1 if the task has not ended within `timeout` wall seconds, if
no report comes within `startup_timeout` wall seconds of its start (a graph starting on a
loaded machine takes seconds to load its models and renderers and to discover its peers), or if
the reports stop after that (none for `report_timeout` wall seconds: the reporter heartbeats
every second, so silence means it is gone).
"""
from __future__ import annotations

import sys
import time

from rclpy.node import Node

from safety_common import qos
from safety_common.parameters import declare_all
from safety_common.run import run_node
from safety_interfaces.msg import MitigationDecision, SafetyReport, TaskStatus
from safety_reporter.parameters import CONSOLE_NODE_NAME, CONSOLE_PARAMETERS
from safety_reporter.report_builder import LEVEL_NAMES, HazardView, risk_words
from safety_reporter.run_summary import RunRecorder


COLOURS = {'OK': '\033[32m', 'WARN': '\033[33m', 'ERROR': '\033[31m', 'STALE': '\033[35m'}
RESET = '\033[0m'


class ReportConsole(Node):
    """Print safety reports and decisions; summarise the run at its end."""

    def __init__(self, **node_options):
        super().__init__(CONSOLE_NODE_NAME, **node_options)
        self._params = declare_all(self, CONSOLE_PARAMETERS)
        self._recorder = RunRecorder()
        self._environment, self._robot = '', ''
        self._started = time.monotonic()
        self._last_report: float | None = None  # wall time of the newest report
        self.exit_code: int | None = None
        self._colour = sys.stdout.isatty()
        self.create_subscription(SafetyReport, 'safety_report', self._on_report, qos.LATCHED)
        self.create_subscription(MitigationDecision, 'mitigation_decision', self._on_decision,
                                 qos.LATCHED)
        self.create_subscription(TaskStatus, 'task_status', self._on_status, qos.LATCHED)
        self.create_timer(0.1, self._on_check)

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _on_report(self, msg: SafetyReport) -> None:
        self._last_report = time.monotonic()
        self._environment, self._robot = msg.environment, msg.robot
        level = LEVEL_NAMES.get(msg.level, str(msg.level))
        hazards = {h.name: risk_words(HazardView(h.name, h.likelihood, h.consequence, h.risk,
                                                 h.confidence)) for h in msg.hazards}
        event = self._recorder.on_report(self._now(), msg.sequence, level, msg.summary, hazards)
        if event is not None:
            tag = f'{COLOURS[level]}{level:5}{RESET}' if self._colour else f'{level:5}'
            print(f'[t={event.time:7.2f}s] report #{msg.sequence} {tag} {msg.summary}', flush=True)
            if msg.operator_request:
                print(f'{"":13}operator: {msg.operator_request}', flush=True)

    def _on_decision(self, msg: MitigationDecision) -> None:
        self._recorder.on_decision(self._now(), msg.action, msg.explanation,
                                   tuple(msg.hazard_names))

    def _on_status(self, msg: TaskStatus) -> None:
        self._recorder.on_state(self._now(), msg.state_name, msg.reason, msg.at_safe_pose)

    def _on_check(self) -> None:
        if self.exit_code is not None:
            return
        if self._params['exit_on_task_end'] and self._recorder.finished(
                self._now(), self._params['linger']):
            self.exit_code = 0
        elif self._params['timeout'] and time.monotonic() - self._started > self._params['timeout']:
            print(f'FAILED: the task did not end within {self._params["timeout"]:.0f} s', flush=True)
            self.exit_code = 1
        elif self._last_report is None:
            if time.monotonic() - self._started > self._params['startup_timeout']:
                print(f'FAILED: no safety report within {self._params["startup_timeout"]:g} s '
                      'of the start; is safety_reporter running?', flush=True)
                self.exit_code = 1
        elif time.monotonic() - self._last_report > self._params['report_timeout']:
            print(f'FAILED: no safety report for {self._params["report_timeout"]:g} s; '
                  'is safety_reporter running?', flush=True)
            self.exit_code = 1
        if self.exit_code is not None:
            print(self._recorder.summary(self._environment or '?', self._robot or '?'), flush=True)


def main(args=None) -> None:
    run_node(ReportConsole, args)


if __name__ == '__main__':
    main()
