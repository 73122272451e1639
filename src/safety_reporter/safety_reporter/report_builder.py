"""Build plain-language safety reports from the latest hazards, decision and task status.

The builder is pure: it takes snapshots of the three inputs and the current time and returns a
`Report`. Levels follow diagnostic_msgs: OK, WARN (a hazard or a mitigation), ERROR (a fault:
the detector or the mitigator cannot be trusted) and STALE (an input is missing or old). The
wording uses each environment's own hazard labels ("Astronaut entered the workspace" in the
lunar habitat, "Person entered the workspace" at home). A stale input is reported with the node
behind it, so a crashed node is a named fault; a stopped simulation clock is one more stale
input, `clock`, which the node detects on wall time (`ClockWatch`).

Speed and separation monitoring (the executor's `separation_state`, set as the builder's
`separation`) adds its verdict in words to the summary while it governs the speed ("person
1.42 m away, approaching at 0.8 m/s; protective distance 1.10 m; speed 60 %"); the report
counts as changed when the verdict, the speed in tens of per cent or the distance in tenths of
a metre change, not on every reading.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

OK, WARN, ERROR, STALE = 0, 1, 2, 3
LEVEL_NAMES = {OK: 'OK', WARN: 'WARN', ERROR: 'ERROR', STALE: 'STALE'}
DETECTOR_ERROR = 2
DECISION_FAULT = 1
DECISION_STALE = 2  # the mitigator's own hazard input is stale
# the node behind each input, so that a report names what to check
SOURCES = {'clock': 'sim_node', 'hazards': 'hazard_detector', 'decision': 'risk_mitigator',
           'task_status': 'task_executor'}
JUMP_TOLERANCE = 1e-6  # s; a clock reading this much below the previous one went back


class ClockWatch:
    """Watch a sim clock on wall time: stopped (no advance for `timeout`) or gone back.

    The same rule as task_executor.watchdog.ClockWatch: armed by the first advance, so a
    clock waiting at 0 for the graph to start is no fault.
    """

    def __init__(self, timeout: float):
        if timeout <= 0:
            raise ValueError(f'timeout must be positive, got {timeout}')
        self.timeout = timeout
        self.sim: float | None = None
        self.advanced_at: float | None = None  # wall time of the last advance

    def observe(self, sim_now: float, wall_now: float) -> float | None:
        """Record a reading of the sim clock; return the time it went back from, if it did."""
        went_back = self.sim if self.sim is not None and sim_now < self.sim - JUMP_TOLERANCE \
            else None
        if self.sim is not None and sim_now != self.sim:
            self.advanced_at = wall_now
        self.sim = sim_now
        return went_back

    def fault(self, wall_now: float) -> str:
        """Return why the clock counts as stopped at wall time `wall_now` ('' when it does not)."""
        if self.advanced_at is None or wall_now - self.advanced_at <= self.timeout:
            return ''
        return f'No simulation clock for more than {self.timeout:.1f} s of wall time'


@dataclass(frozen=True)
class HazardView:
    """A hazard as the report shows it."""

    name: str
    likelihood: int
    consequence: int
    risk: float
    confidence: float


@dataclass(frozen=True)
class HazardsSnapshot:
    """The latest hazard array."""

    stamp: float
    detector_status: int
    status_message: str
    hazards: tuple[HazardView, ...]


@dataclass(frozen=True)
class DecisionSnapshot:
    """The latest mitigation decision."""

    stamp: float
    status: int
    action: str
    mitigate: bool
    explanation: str
    total_risk: float
    risk_threshold: float


@dataclass(frozen=True)
class TaskSnapshot:
    """The latest task status."""

    stamp: float
    state_name: str
    current_action: str
    action_index: int
    action_count: int
    active_mitigation: str
    reason: str
    at_safe_pose: bool
    operator_question: str = ''
    operator_answer: str = ''  # '', approve, deny, take_over, timeout
    operator_automatic: bool = False
    operator_note: str = ''

    def operator_words(self) -> str:
        """Return the operator's answer in words, marked automatic when it was; '' if none."""
        if not self.operator_answer:
            return ''
        if self.operator_answer == 'timeout':
            return 'no operator answer in time'
        who = 'answered automatically by the auto-answer policy' if self.operator_automatic \
            else 'answered by the operator'
        note = f': {self.operator_note}' if self.operator_note else ''
        return f'operator {self.operator_answer.replace("_", " ")} ({who}{note})'


@dataclass(frozen=True)
class SeparationSnapshot:
    """The latest speed and separation verdict (safety_interfaces/SeparationState)."""

    stamp: float
    active: bool  # mode MODE_ACTIVE: the monitoring governs the speed
    verdict: str  # full, reduced, stop, hold
    distance: float  # m, NaN when none
    approach_speed: float  # m/s
    protective_distance: float  # m, NaN when none
    speed_scale: float  # 0..1
    reason: str

    def words(self) -> str:
        """Return the verdict as the report says it."""
        if self.verdict == 'hold' or not math.isfinite(self.distance):
            return f'speed and separation: {self.reason}'
        moving = (f'approaching at {self.approach_speed:.1f} m/s' if self.approach_speed > 0
                  else 'not approaching')
        what = 'protective stop' if self.verdict == 'stop' \
            else f'speed {100.0 * self.speed_scale:.0f} %'
        return (f'person {self.distance:.2f} m away, {moving}; protective distance '
                f'{self.protective_distance:.2f} m; {what}')

    def key(self) -> tuple:
        """Return what makes two verdicts differ for the report (coarse)."""
        return (self.verdict, round(self.speed_scale, 1),
                round(self.distance, 1) if math.isfinite(self.distance) else None)


@dataclass(frozen=True)
class Report:
    """A safety report without ROS types; equality ignores nothing but the build time."""

    level: int
    summary: str
    hazards: tuple[HazardView, ...]
    total_risk: float
    risk_threshold: float
    mitigation: str
    mitigation_reason: str
    robot_activity: str
    operator_request: str
    stale_inputs: tuple[str, ...] = field(default=())
    separation: str = ''  # the speed and separation verdict in words ('' when not monitored)
    separation_key: tuple = ()

    @property
    def level_name(self) -> str:
        """Return the level as OK, WARN, ERROR or STALE."""
        return LEVEL_NAMES[self.level]

    def content_key(self) -> tuple:
        """Return what decides whether two reports differ (confidences and risk rounded)."""
        summary = self.summary.replace(self.separation, '') if self.separation else self.summary
        return (self.level, summary, tuple((h.name, h.likelihood, h.consequence)
                                           for h in self.hazards),
                self.mitigation, self.robot_activity, self.operator_request, self.stale_inputs,
                self.separation_key)


def risk_words(h: HazardView) -> str:
    """Return the risk of `h` as the operator reads it: 'risk 1×5/25 = 0.20'."""
    return f'risk {h.likelihood}×{h.consequence}/25 = {h.risk:.2f}'


class ReportBuilder:
    """Turn input snapshots into reports for one environment and robot."""

    def __init__(self, environment: str, robot: str, labels: Mapping[str, str],
                 stale_after: float = 1.0):
        if stale_after <= 0:
            raise ValueError(f'stale_after must be positive, got {stale_after}')
        self.environment = environment
        self.robot = robot
        self.labels = dict(labels)
        self.stale_after = stale_after
        self.separation: SeparationSnapshot | None = None  # the latest, set by the node

    def label(self, hazard_name: str) -> str:
        """Return the environment's plain-language label of a hazard."""
        return self.labels.get(hazard_name, hazard_name.replace('_', ' ').capitalize())

    def build(self, now: float, hazards: HazardsSnapshot | None,
              decision: DecisionSnapshot | None, task: TaskSnapshot | None,
              clock_fault: str = '') -> Report:
        """Return the report for the current inputs at time `now`.

        An input stamped ahead of `now` by more than `stale_after` is stale too: it belongs to
        a clock that has gone back. `clock_fault` says why the clock counts as stopped.
        """
        snaps = {'hazards': hazards, 'decision': decision, 'task_status': task}
        stale = (('clock',) if clock_fault else ()) + tuple(
            name for name, snap in snaps.items()
            if snap is None or abs(now - snap.stamp) > self.stale_after
            or (name == 'hazards' and decision is not None
                and decision.status == DECISION_STALE))
        present = hazards.hazards if hazards is not None else ()
        activity = self._activity(task)
        mitigation = decision.action if decision is not None else ''
        reason = decision.explanation if decision is not None else ''
        total = decision.total_risk if decision is not None else 0.0
        threshold = decision.risk_threshold if decision is not None else 0.0

        if stale:
            level = STALE
            nodes = ', '.join(dict.fromkeys(SOURCES[name] for name in stale))
            # never heard (the graph is starting, or a node never came up) reads apart from
            # heard and then gone quiet
            never = [name for name in stale if name != 'clock' and snaps[name] is None]
            old = [name for name in stale if name != 'clock' and snaps[name] is not None]
            parts = [f'{clock_fault} (from sim_node)'] if clock_fault else []
            if never:
                parts.append(f'No {", ".join(never)} yet (from '
                             f'{", ".join(SOURCES[name] for name in never)})')
            if old:
                parts.append(f'No fresh {", ".join(old)} for more than '
                             f'{self.stale_after:.1f} s (from '
                             f'{", ".join(SOURCES[name] for name in old)})')
            summary = '; '.join(parts) + (': the robot holds still until they come.'
                                          if never and not old and not clock_fault else
                                          ': the robot holds still until they return.')
            request = (f'Check {nodes}: restart what has stopped; the robot resumes only on a '
                       'fresh, safe assessment.')
        elif hazards.detector_status == DETECTOR_ERROR or decision.status == DECISION_FAULT:
            level = ERROR
            what = hazards.status_message if hazards.detector_status == DETECTOR_ERROR \
                else decision.explanation
            summary = f'Safety assessment unavailable ({what}): the robot holds still.'
            request = 'Fix the fault; the robot resumes only after a fresh, safe assessment.'
        else:
            level, summary, request = self._assessed(present, task)
        ssm = self.separation
        words, key = '', ()
        if level in (OK, WARN) and ssm is not None and ssm.active \
                and abs(now - ssm.stamp) <= self.stale_after:
            words, key = ssm.words(), ssm.key()
            summary = f'{summary.rstrip(".")}; {words}.'
            if ssm.verdict != 'full':
                level = WARN
        return Report(level=level, summary=summary, hazards=tuple(present), total_risk=total,
                      risk_threshold=threshold, mitigation=mitigation, mitigation_reason=reason,
                      robot_activity=activity, operator_request=request, stale_inputs=stale,
                      separation=words, separation_key=key)

    def _assessed(self, present, task: TaskSnapshot) -> tuple[int, str, str]:
        state = task.state_name
        what_done = {
            'paused': f'task paused for {task.active_mitigation}',
            'mitigating': 'task aborted, arm retreating to its safe pose',
            'aborted': 'task aborted, arm retreated to its safe pose',
            'waiting_for_operator': f'task paused for {task.active_mitigation}, '
                                    'waiting for the operator',
            'holding': 'robot holding still',
            'running': f'continuing with {task.current_action}',
            'idle': 'task not started',
            'done': 'task complete',
        }.get(state, state)
        if state == 'running' and task.active_mitigation:
            what_done = f'continuing {task.current_action} at reduced speed'
        request = ''
        if state == 'aborted':
            request = ('Confirm the workspace is clear, then restart the task '
                       '(service task_executor/restart).')
        elif state == 'waiting_for_operator':
            request = f'Answer the robot (approve, deny or take over): {task.operator_question}'
        elif state == 'holding' and task.operator_answer == 'take_over':
            request = 'You have control; hand it back with the service task_executor/hand_back.'
        answer = task.operator_words()
        if answer and state != 'waiting_for_operator':
            what_done += f'; {answer}'
        if present:
            seen = '; '.join(f'{self.label(h.name)} ({risk_words(h)})' for h in present)
            summary = f'{seen}: {what_done}.'
            if state == 'aborted':
                summary += ' Waiting for the operator before restarting.'
            return WARN, summary, request
        if state in ('aborted', 'paused', 'mitigating', 'waiting_for_operator'):
            summary = f'No hazard in view now; {what_done}.'
            if state == 'aborted':
                summary += ' Waiting for the operator before restarting.'
            return WARN, summary, request
        if state == 'done':
            return OK, f'All clear: task complete ({task.action_count} actions).', request
        if state == 'running':
            return OK, (f'All clear: {task.current_action} '
                        f'({task.action_index + 1}/{task.action_count}).'), request
        return OK, f'All clear: {what_done}.', request

    def _activity(self, task: TaskSnapshot | None) -> str:
        if task is None:
            return 'unknown (no task status)'
        where = f'{task.current_action} ({task.action_index + 1}/{task.action_count})' \
            if task.current_action else 'no action'
        pose = ', at safe pose' if task.at_safe_pose else ''
        return f'{task.state_name}: {where}{pose}; {task.reason}'


@dataclass(frozen=True)
class DiagnosticEntry:
    """One diagnostic_msgs/DiagnosticStatus, without ROS types."""

    name: str
    level: int
    message: str
    values: tuple[tuple[str, str], ...] = ()


def diagnostics(report: Report, hazards: HazardsSnapshot | None,
                decision: DecisionSnapshot | None,
                task: TaskSnapshot | None) -> list[DiagnosticEntry]:
    """Return one diagnostic status per component plus the overall safety state.

    Levels use the diagnostic_msgs values (OK, WARN, ERROR, STALE); a component whose input is
    stale is STALE, so rqt_robot_monitor and the diagnostics aggregator show it as such.
    """
    stale = set(report.stale_inputs)
    entries = [DiagnosticEntry('safety: overall', report.level, report.summary, (
        ('mitigation', report.mitigation), ('total_risk', f'{report.total_risk:.2f}'),
        ('risk_threshold', f'{report.risk_threshold:.2f}'),
        ('operator_request', report.operator_request),
        ('stale_inputs', ', '.join(report.stale_inputs))))]
    if 'clock' in stale:
        entries.append(DiagnosticEntry('safety: sim_node', STALE, 'the simulation clock stopped'))
    if 'hazards' in stale or hazards is None:
        entries.append(DiagnosticEntry('safety: hazard_detector', STALE, 'no fresh assessment'))
    else:
        level = {0: OK, 1: WARN}.get(hazards.detector_status, ERROR)
        message = hazards.status_message or f'{len(hazards.hazards)} hazard(s) present'
        entries.append(DiagnosticEntry('safety: hazard_detector', level, message, tuple(
            (h.name, risk_words(h)) for h in hazards.hazards)))
    if 'decision' in stale or decision is None:
        entries.append(DiagnosticEntry('safety: risk_mitigator', STALE, 'no fresh decision'))
    else:
        level = OK if decision.status == 0 else ERROR
        entries.append(DiagnosticEntry('safety: risk_mitigator', level,
                                       f'{decision.action}: {decision.explanation}'))
    if report.separation:
        verdict = report.separation_key[0] if report.separation_key else ''
        entries.append(DiagnosticEntry('safety: speed and separation',
                                       OK if verdict == 'full' else WARN, report.separation,
                                       (('verdict', verdict),)))
    if 'task_status' in stale or task is None:
        entries.append(DiagnosticEntry('safety: task_executor', STALE, 'no fresh task status'))
    else:
        level = WARN if task.state_name in ('holding', 'paused', 'mitigating', 'aborted',
                                            'waiting_for_operator') else OK
        entries.append(DiagnosticEntry('safety: task_executor', level,
                                       f'{task.state_name}: {task.reason}', (
                                           ('action', task.current_action),
                                           ('at_safe_pose', str(task.at_safe_pose)))))
    return entries
