"""ROS glue for the safety reporter: hazards, decision and task status in, latched reports out.

A timer (node clock, sim time in simulation) rebuilds the report every `check_period`. A report
that differs from the previous one gets the next sequence number and is published at once; an
unchanged one is repeated every `heartbeat_period`, so a listener can tell a quiet graph from a
dead one. Every report also goes out as diagnostic_msgs/DiagnosticArray on /diagnostics (one
status per component and one overall), so rqt_robot_monitor, the diagnostics aggregator and
Foxglove show it with the right levels.

The reporter keeps the run's timeline (reports, decisions, executor states) and writes it as
Markdown and JSON into `run_report_dir` when the task ends and again at shutdown.
Single-threaded executor: callbacks only store snapshots.

On sim time a second, wall-time timer watches the clock: when the simulator dies, /clock and
with it the sim-time timer stop, so the wall timer publishes the STALE report (input `clock`,
node sim_node) and repeats it every `heartbeat_period` wall seconds; while the clock runs
slower than the wall (a loaded machine), it repeats the report on wall time too, so a listener
that judges liveness in wall seconds hears the heartbeat. Sim time going back means
the simulator restarted: the snapshots of the old world are dropped, and the report is STALE
until the nodes have published again.

Impostors (safety_common.publisher_watch): the reporter watches who publishes hazards,
decisions and joint commands and who serves operator_request, against its `*_publishers` and
`operator_servers` lists. While anyone else is there the report is ERROR and names it (also as
"safety: publisher watch" on /diagnostics), and the hazards and decisions that come meanwhile
are suspect: they stay out of the report and out of the run's timeline.
"""
from __future__ import annotations

import dataclasses
import datetime
import json
import math
import os
import time
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from hrrt.knowledge import load_environment
from safety_common import qos
from safety_common.run import run_node
from safety_common.parameters import declare_all
from safety_common.publisher_watch import (PUBLISHER, SERVER, RosPublisherWatch,
                                           channel_watches, impostor_summary)
from safety_common.timeutil import stamp_to_sec
from safety_interfaces.msg import (Hazard, HazardArray, MitigationDecision, SafetyReport,
                                   SeparationState, TaskStatus)
from safety_reporter.parameters import NODE_NAME, PARAMETERS
from safety_reporter.report_builder import (ERROR, OK, WARN, ClockWatch, DecisionSnapshot,
                                            HazardsSnapshot, HazardView, Report, ReportBuilder,
                                            SeparationSnapshot,
                                            TaskSnapshot, diagnostics, risk_words)
from safety_reporter.run_summary import TERMINAL_STATES, RunRecorder

WALL_CHECK_PERIOD = 0.1  # wall seconds
WATCHED = {'hazard_publishers': ('hazards', PUBLISHER),
           'decision_publishers': ('mitigation_decision', PUBLISHER),
           'joint_command_publishers': ('joint_command', PUBLISHER),
           'operator_servers': ('operator_request', SERVER)}


class SafetyReporterNode(Node):
    """Publish safety reports on change and as a heartbeat."""

    def __init__(self, **node_options):
        super().__init__(NODE_NAME, **node_options)
        params = declare_all(self, PARAMETERS)
        labels = {}
        try:
            knowledge = load_environment(params['environment'])
            labels = {h.name: h.label for h in knowledge.hazards}
        except (ValueError, OSError) as e:  # reports still work, with generic wording
            self.get_logger().error(f'no hazard labels for {params["environment"]}: {e}')
        self._builder = ReportBuilder(params['environment'], params['robot'], labels,
                                      params['stale_after'])
        self._heartbeat = params['heartbeat_period']
        self._hazards: HazardsSnapshot | None = None
        self._hazard_msgs: list[Hazard] = []
        self._decision: DecisionSnapshot | None = None
        self._task: TaskSnapshot | None = None
        self._sequence = 0
        self._last_key = None
        self._last_publish = -math.inf
        self._last_wall_publish = -math.inf
        self._sim_time = bool(self.get_parameter('use_sim_time').value)
        self._clock_watch = ClockWatch(params['clock_timeout'])
        self._recorder = RunRecorder()
        self._run_report_dir = Path(params['run_report_dir'] or
                                    Path(os.environ.get('ROS_HOME', Path.home() / '.ros'))
                                    / 'hrrt_runs')
        started = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
        self._run_report_stem = f'run_{params["environment"]}_{started}'
        self._run_report_written = False
        self._publisher = self.create_publisher(SafetyReport, 'safety_report', qos.LATCHED)
        self._diagnostics = self.create_publisher(DiagnosticArray, '/diagnostics',
                                                  qos.EVENT_STREAM)
        self._watch = RosPublisherWatch(self, channel_watches(NODE_NAME, params, WATCHED),
                                        self._on_check)
        self.create_subscription(HazardArray, 'hazards',
                                 self._watch.callback('hazards', self._on_hazards), qos.LATCHED)
        self.create_subscription(MitigationDecision, 'mitigation_decision',
                                 self._watch.callback('mitigation_decision', self._on_decision),
                                 qos.LATCHED)
        self.create_subscription(TaskStatus, 'task_status', self._on_task_status, qos.LATCHED)
        self.create_subscription(SeparationState, 'separation_state', self._on_separation,
                                 qos.LATCHED)
        self.create_timer(params['check_period'], self._on_check)
        if self._sim_time:
            self.create_timer(WALL_CHECK_PERIOD, self._on_wall_check,
                              clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _on_hazards(self, msg: HazardArray, suspect: bool = False) -> None:
        if suspect:  # maybe the impostor's: not for the report
            return
        self._hazard_msgs = list(msg.hazards)
        self._hazards = HazardsSnapshot(
            stamp=stamp_to_sec(msg.header.stamp), detector_status=msg.detector_status,
            status_message=msg.status_message,
            hazards=tuple(HazardView(h.name, h.likelihood, h.consequence, h.risk, h.confidence)
                          for h in msg.hazards))

    def _on_decision(self, msg: MitigationDecision, suspect: bool = False) -> None:
        if suspect:  # maybe the impostor's: not for the report, nor for the run's timeline
            return
        self._recorder.on_decision(self._now(), msg.action, msg.explanation,
                                   tuple(msg.hazard_names))
        self._decision = DecisionSnapshot(
            stamp=stamp_to_sec(msg.header.stamp), status=msg.status, action=msg.action,
            mitigate=msg.mitigate, explanation=msg.explanation, total_risk=msg.total_risk,
            risk_threshold=msg.risk_threshold)

    def _on_separation(self, msg: SeparationState) -> None:
        self._builder.separation = SeparationSnapshot(
            stamp=stamp_to_sec(msg.header.stamp), active=msg.mode == SeparationState.MODE_ACTIVE,
            verdict=msg.verdict, distance=msg.distance, approach_speed=msg.approach_speed,
            protective_distance=msg.protective_distance, speed_scale=msg.speed_scale,
            reason=msg.reason)

    def _on_task_status(self, msg: TaskStatus) -> None:
        self._recorder.on_state(self._now(), msg.state_name, msg.reason, msg.at_safe_pose)
        if msg.state_name in TERMINAL_STATES and not self._run_report_written:
            self._write_run_report()
        self._task = TaskSnapshot(
            stamp=stamp_to_sec(msg.header.stamp), state_name=msg.state_name,
            current_action=msg.current_action, action_index=msg.action_index,
            action_count=msg.action_count, active_mitigation=msg.active_mitigation,
            reason=msg.reason, at_safe_pose=msg.at_safe_pose,
            operator_question=msg.operator_question, operator_answer=msg.operator_answer,
            operator_automatic=msg.operator_automatic, operator_note=msg.operator_note)

    def _clock_went_back(self, now: float) -> None:
        """On sim time: drop the old world's snapshots if the simulator restarted."""
        if not self._sim_time:
            return
        before = self._clock_watch.observe(now, time.monotonic())
        if before is not None:
            self.get_logger().error(f'the simulator restarted (sim time went back from '
                                    f'{before:.2f} s to {now:.2f} s): waiting for fresh inputs')
            self._hazards, self._hazard_msgs, self._decision, self._task = None, [], None, None
            self._builder.separation = None
            self._last_publish = -math.inf

    def _on_wall_check(self) -> None:
        """Report a stopped clock: the sim-time timer stops with it and cannot."""
        now_time = self.get_clock().now()
        now = now_time.nanoseconds * 1e-9
        self._clock_went_back(now)
        fault = self._clock_watch.fault(time.monotonic())
        # (after the first report: at start-up the sim-time timer publishes first, as before)
        wall_heartbeat_due = (self._last_publish > -math.inf
                              and time.monotonic() - self._last_wall_publish >= self._heartbeat)
        # a slow simulator (a loaded machine) stretches the sim-time heartbeat in wall time:
        # listeners judge liveness in wall time, so the heartbeat also comes every
        # `heartbeat_period` wall seconds
        if fault or wall_heartbeat_due:
            self._emit(self._builder.build(now, self._hazards, self._decision, self._task, fault),
                       now_time, wall_heartbeat_due)

    def _on_check(self) -> None:
        now_time = self.get_clock().now()
        now = now_time.nanoseconds * 1e-9
        self._clock_went_back(now)
        clock_fault = self._clock_watch.fault(time.monotonic()) if self._sim_time else ''
        report = self._builder.build(now, self._hazards, self._decision, self._task, clock_fault)
        self._emit(report, now_time, now - self._last_publish >= self._heartbeat)

    def _impostor_report(self, report: Report) -> Report:
        """Return `report` as an ERROR that names the impostor, while there is one."""
        problem = self._watch.problem()
        if not problem:
            return report
        summary, request = impostor_summary(problem)
        return dataclasses.replace(report, level=ERROR, summary=summary, operator_request=request)

    def _emit(self, report: Report, now_time, heartbeat_due: bool) -> None:
        """Publish `report` if it changed or a heartbeat is due."""
        now = now_time.nanoseconds * 1e-9
        report = self._impostor_report(report)
        key = report.content_key()
        if key != self._last_key:
            self._sequence += 1
            self._last_key = key
            # one call site per severity: rclpy refuses a call site whose severity changes
            text = f'#{self._sequence} {report.level_name}: {report.summary}'
            self._recorder.on_report(now, self._sequence, report.level_name, report.summary,
                                     {h.name: risk_words(h) for h in report.hazards})
            if report.level == OK:
                self.get_logger().info(text)
            elif report.level == WARN:
                self.get_logger().warning(text)
            else:
                self.get_logger().error(text)
        elif not heartbeat_due:
            return
        self._last_publish = now
        self._last_wall_publish = time.monotonic()
        self._publisher.publish(self._to_msg(report, now_time.to_msg()))
        self._publish_diagnostics(report, now_time.to_msg())

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _publish_diagnostics(self, report: Report, stamp) -> None:
        array = DiagnosticArray()
        array.header.stamp = stamp
        for entry in diagnostics(report, self._hazards, self._decision, self._task):
            array.status.append(DiagnosticStatus(
                level=bytes([entry.level]), name=entry.name, message=entry.message,
                hardware_id=self._builder.robot,
                values=[KeyValue(key=k, value=v) for k, v in entry.values]))
        if self._watch.watch.enabled:
            problems = self._watch.watch.problems()
            array.status.append(DiagnosticStatus(
                level=bytes([ERROR if problems else OK]), name='safety: publisher watch',
                message='; '.join(p for _, p in problems) or 'only the allowed publishers',
                hardware_id=self._builder.robot,
                values=[KeyValue(key=c, value=p) for c, p in problems]))
        self._diagnostics.publish(array)

    def _write_run_report(self) -> None:
        """Write the run's timeline as Markdown and JSON (again at shutdown, with the end)."""
        env, robot = self._builder.environment, self._builder.robot
        try:
            self._run_report_dir.mkdir(parents=True, exist_ok=True)
            stem = self._run_report_dir / self._run_report_stem
            stem.with_suffix('.md').write_text(self._recorder.markdown(env, robot))
            stem.with_suffix('.json').write_text(
                json.dumps(self._recorder.to_dict(env, robot), indent=2) + '\n')
            self._run_report_written = True
            self.get_logger().warning(f'run report written: {stem}.md, {stem}.json')
        except OSError as e:
            self.get_logger().error(f'cannot write the run report: {e}')

    def destroy_node(self) -> None:
        if self._recorder.events:
            self._write_run_report()
        super().destroy_node()

    def _to_msg(self, report: Report, stamp) -> SafetyReport:
        msg = SafetyReport()
        msg.header.stamp = stamp
        msg.sequence = self._sequence
        msg.level = report.level
        msg.environment = self._builder.environment
        msg.robot = self._builder.robot
        msg.summary = report.summary
        msg.hazards = self._hazard_msgs if 'hazards' not in report.stale_inputs else []
        msg.total_risk = float(report.total_risk)
        msg.risk_threshold = float(report.risk_threshold)
        msg.mitigation = report.mitigation
        msg.mitigation_reason = report.mitigation_reason
        msg.robot_activity = report.robot_activity
        msg.operator_request = report.operator_request
        msg.stale_inputs = list(report.stale_inputs)
        msg.separation = report.separation
        return msg


def main(args=None) -> None:
    run_node(SafetyReporterNode, args)


if __name__ == '__main__':
    main()
