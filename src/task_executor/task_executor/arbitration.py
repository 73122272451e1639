"""The arbitration state machine between the task and the chosen mitigation.

```mermaid
stateDiagram-v2
    [*] --> idle
    idle --> running: fresh decision continue_task
    idle --> paused: fresh decision to mitigate
    running --> paused: decision to mitigate
    running --> holding: decision stale, missing or FAULT; another input silent
    running --> done: last action reached
    paused --> mitigating: still for pause_dwell, mitigation is abort_task (retreat)
    paused --> running: still for pause_dwell, mitigation is lower_joint_velocities_torques
    paused --> waiting_for_operator: still for pause_dwell, operator-assisted mitigation
    mitigating --> aborted: safe pose reached
    mitigating --> holding: decision stale or FAULT
    waiting_for_operator --> running: operator approves, or a fresh continue_task
    waiting_for_operator --> mitigating: operator denies (abort: retreat to safe pose)
    waiting_for_operator --> holding: operator takes over (until hand_back), or no answer
    running --> holding: separation below the protective distance standing still (SSM)
    holding --> running: decision newer than the hold says continue_task
    holding --> paused: decision newer than the hold says mitigate
    aborted --> idle: restart by the operator
    done --> idle: restart by the operator
```

Every mitigation first pauses the task: decelerate to standstill and stay still for
`pause_dwell` seconds, so the arm visibly stops before any mitigating motion. Resuming from a hold needs
a decision stamped after the hold began, so stale evidence can never restart motion. A decision
stamped ahead of the clock by more than `stale_timeout` is not fresh either: after the simulator
restarts, sim time goes back and the old world's decisions would otherwise look fresh for ever.
Inputs the arbiter cannot judge from the decision (the safety reports, the clock) come in as an
`input_fault` reason, or through `fault` when the control loop itself cannot tick. An abort
is final: the arm retreats to its safe pose and waits for the operator to restart the task.
Operator-assisted mitigations (ask for help, supervised or shared autonomy, teleoperation)
raise one `OperatorQuestion` per episode, which the node sends to the operator service; the
arm holds still until the answer: approve (go on; the same mitigation is not asked about again
until the hazard changes), deny (abort), or take over (hold until `hand_back`). No answer
within `operator_timeout` is a safe hold. A fresh assessment that the hazard has cleared also
ends the wait.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

CONTINUE = 'continue_task'
ABORT = 'abort_task'
SLOW_DOWN = 'lower_joint_velocities_torques'
ASK_HELP = 'ask_human_intervention_to_proceed'

KIND_HELP, KIND_SUPERVISION, KIND_TAKE_OVER = 0, 1, 2  # OperatorRequest.KIND_*
APPROVE, DENY, TAKE_OVER = 'approve', 'deny', 'take_over'


def operator_kind(mitigation: str) -> int:
    """Return the OperatorRequest kind that an operator-assisted mitigation asks for."""
    if mitigation.startswith('supervised_'):
        return KIND_SUPERVISION
    if mitigation.startswith(('teleoperated_', 'shared_autonomy_')):
        return KIND_TAKE_OVER
    return KIND_HELP


@dataclass(frozen=True)
class OperatorQuestion:
    """One request to the operator; `episode` tells answers to old questions apart."""

    episode: int
    kind: int
    mitigation: str
    question: str


class State(enum.IntEnum):
    """Executor states; the values are the TaskStatus.STATE_* constants."""

    IDLE = 0
    RUNNING = 1
    PAUSED = 2
    MITIGATING = 3
    HOLDING = 4
    ABORTED = 5
    DONE = 6
    WAITING_FOR_OPERATOR = 7


@dataclass(frozen=True)
class DecisionView:
    """What the arbiter needs of a mitigation decision."""

    action: str
    mitigate: bool
    ok: bool
    stamp: float  # seconds, the stamp of the assessment it was made from
    explanation: str = ''


@dataclass(frozen=True)
class MotionRequest:
    """What the motion generator should do this tick."""

    target: str | None  # 'task' (current action), 'safe_pose', or None to stop
    speed_scale: float
    reduced_speed: bool = False  # cap the end effector's speed (a person may be near)


class Arbiter:
    """Decide, tick by tick, between the task and the mitigation."""

    def __init__(self, action_count: int, stale_timeout: float = 0.3,
                 slow_speed_scale: float = 0.25, retreat_speed_scale: float = 0.5,
                 pause_dwell: float = 0.5, operator_timeout: float = 30.0,
                 action_names: tuple[str, ...] = ()):
        if action_count < 1:
            raise ValueError(f'a task needs at least one action, got {action_count}')
        if stale_timeout <= 0:
            raise ValueError(f'stale_timeout must be positive, got {stale_timeout}')
        self.action_count = action_count
        self.action_names = tuple(action_names)
        self.stale_timeout = stale_timeout
        self.slow_speed_scale = slow_speed_scale
        self.retreat_speed_scale = retreat_speed_scale
        if pause_dwell < 0:
            raise ValueError(f'pause_dwell must not be negative, got {pause_dwell}')
        self.pause_dwell = pause_dwell
        if operator_timeout <= 0:
            raise ValueError(f'operator_timeout must be positive, got {operator_timeout}')
        self.operator_timeout = operator_timeout
        self.question: OperatorQuestion | None = None  # open or last question
        self.answer = ''
        self.answer_automatic = False
        self.answer_note = ''
        self._asked_at = 0.0
        self._episode = 0
        self._approved = ''  # mitigation the operator approved going on with
        self._handed_over = False
        self._still_since: float | None = None
        self.state = State.IDLE
        self.action_index = 0
        self.active_mitigation = ''
        self.reason = 'waiting for a first safe assessment'
        self.speed_scale = 1.0
        self._hold_since = float('-inf')
        self._held_for_input = False  # the current hold's reason is an input fault
        self._pending_mitigation = ''
        self._pause_why = ''
        self._now = 0.0
        self._aborting = False

    @property
    def is_terminal(self) -> bool:
        """Return whether the task has ended (done, or aborted awaiting the operator)."""
        return self.state in (State.ABORTED, State.DONE)

    def fresh(self, decision: DecisionView | None, now: float) -> bool:
        """Return whether `decision` is trustworthy at time `now`."""
        return (decision is not None and decision.ok
                and abs(now - decision.stamp) <= self.stale_timeout)

    def decision_fault(self, decision: DecisionView | None, now: float) -> str:
        """Return why `decision` cannot be acted on at time `now` ('' when it can)."""
        return '' if self.fresh(decision, now) else self._stale_reason(decision, now)

    @property
    def aborting(self) -> bool:
        """Return whether an abort's retreat is under way (it survives holds on the way)."""
        return self._aborting

    def tick(self, now: float, decision: DecisionView | None, stopped: bool,
             action_reached: bool, at_safe_pose: bool, input_fault: str = '',
             separation_stop: str = '') -> MotionRequest:
        """Advance the state machine once; return the motion to command.

        `input_fault` says why another input the motion depends on is missing ('' if none).
        `separation_stop` says why speed and separation monitoring demands a protective stop
        ('' if it does not): while the task runs (or is about to), a hold like an input
        fault's, which resumes only on a decision newer than the hold. A fresh decision to
        mitigate that the executor has not begun is still followed into its pause, a pause
        goes on (the executor brakes it within its stop time), the arm waiting for the operator
        is still already, and an abort's retreat is a mitigation of its own: they go on.
        """
        self._now = now
        state = self.state
        if state in (State.ABORTED, State.DONE):
            return MotionRequest(None, 0.0)
        # a fresh decision to mitigate is taken through a separation stop: its pause is a stop
        # too, and the mitigation (an abort's retreat) must not wait for the person to leave
        # an abort whose pause a hold interrupted has not begun either: its retreat is still due
        interrupted_abort = (state == State.HOLDING and not self._aborting
                             and decision is not None and decision.action == ABORT)
        new_mitigation = (decision is not None and not self.decision_fault(decision, now)
                          and decision.mitigate
                          and (decision.action not in (self.active_mitigation, self._approved)
                               or interrupted_abort))
        if separation_stop and not new_mitigation and (
                state in (State.IDLE, State.RUNNING)
                or state == State.HOLDING and not self._aborting):
            input_fault = input_fault or separation_stop
        problem = input_fault or self.decision_fault(decision, now)
        if problem and state != State.IDLE:
            if state != State.HOLDING:
                self._hold(now, problem)
            elif input_fault or self._held_for_input:
                # the hold goes on, for another cause now (the first reason otherwise stays,
                # so a decision's age does not change the status every tick)
                self.reason = f'holding: {problem}'
            self._held_for_input = bool(input_fault)
            return MotionRequest(None, 0.0)
        self._held_for_input = False
        if state == State.IDLE:
            if problem:
                self.reason = problem
                return MotionRequest(None, 0.0)
            return self._follow(decision, now, stopped)
        if state == State.HOLDING:
            if self._handed_over or decision.stamp <= self._hold_since:
                return MotionRequest(None, 0.0)
            return self._follow(decision, now, stopped)
        if state == State.PAUSED:
            if not stopped:
                self._still_since = None
                return MotionRequest(None, 0.0)
            if self._still_since is None:
                self._still_since = now
            if now - self._still_since < self.pause_dwell:
                return MotionRequest(None, 0.0)
            return self._start_mitigation()
        if state == State.MITIGATING:
            if at_safe_pose:
                self.state = State.ABORTED
                self.reason = ('task aborted, arm at its safe pose; waiting for the operator '
                               'before restarting')
                return MotionRequest(None, 0.0)
            return MotionRequest('safe_pose', self.retreat_speed_scale, reduced_speed=True)
        if state == State.WAITING_FOR_OPERATOR:
            if decision.action == CONTINUE:
                self.reason = 'hazard cleared on a fresh assessment; resuming the task'
                self._close_question('', False, 'hazard cleared before an answer')
                self.active_mitigation = ''
                self.state = State.RUNNING
                self.speed_scale = 1.0
                return self._run(action_reached)
            if now - self._asked_at > self.operator_timeout:
                self._close_question('timeout', False, '')
                self._hold(now, f'no operator answer within {self.operator_timeout:.0f} s; '
                                'holding safely (asking again on the next assessment)')
            return MotionRequest(None, 0.0)
        # RUNNING
        if decision.action != self._approved:
            self._approved = ''  # the hazard changed: a new question if it needs one
        if decision.mitigate and decision.action not in (self.active_mitigation, self._approved):
            return self._pause(decision.action, decision.explanation)
        if not decision.mitigate and self.active_mitigation == SLOW_DOWN:
            self.active_mitigation = ''
            self.speed_scale = 1.0
            self.reason = 'hazard cleared on a fresh assessment; full speed again'
        return self._run(action_reached)

    def _follow(self, decision: DecisionView, now: float, stopped: bool) -> MotionRequest:
        if self._aborting:  # an abort is final: a hold during the retreat resumes the retreat
            self.state = State.MITIGATING
            self.reason = 'task aborted; retreating to the safe pose'
            return MotionRequest('safe_pose', self.retreat_speed_scale, reduced_speed=True)
        if decision.mitigate and decision.action != self._approved:
            return self._pause(decision.action, decision.explanation)
        self.state = State.RUNNING
        self.speed_scale = 1.0
        self.active_mitigation = ''
        self.reason = 'executing the task; the latest assessment is safe'
        return MotionRequest('task', self.speed_scale)

    def _run(self, action_reached: bool) -> MotionRequest:
        if action_reached:
            if self.action_index + 1 >= self.action_count:
                self.state = State.DONE
                self.reason = 'all task actions completed'
                return MotionRequest(None, 0.0)
            self.action_index += 1
        return MotionRequest('task', self.speed_scale,
                             reduced_speed=self.active_mitigation == SLOW_DOWN)

    def _pause(self, mitigation: str, why: str) -> MotionRequest:
        self.state = State.PAUSED
        self._still_since = None
        self._pending_mitigation = mitigation
        self._pause_why = why
        self.active_mitigation = mitigation
        self.reason = f'task paused for {mitigation}' + (f': {why}' if why else '')
        return MotionRequest(None, 0.0)

    def _start_mitigation(self) -> MotionRequest:
        mitigation = self._pending_mitigation
        if mitigation == ABORT:
            self._aborting = True
            self.state = State.MITIGATING
            self.reason = 'task aborted; retreating to the safe pose'
            return MotionRequest('safe_pose', self.retreat_speed_scale, reduced_speed=True)
        if mitigation == SLOW_DOWN:
            self.state = State.RUNNING
            self.speed_scale = self.slow_speed_scale
            self.reason = f'continuing at {self.slow_speed_scale:.0%} speed while the hazard lasts'
            return MotionRequest('task', self.speed_scale, reduced_speed=True)
        self.state = State.WAITING_FOR_OPERATOR
        self._episode += 1
        kind = operator_kind(mitigation)
        verb = {KIND_HELP: 'needs help', KIND_SUPERVISION: 'asks for supervision',
                KIND_TAKE_OVER: 'offers you control'}[kind]
        self.question = OperatorQuestion(
            self._episode, kind, mitigation,
            f'The robot {verb} ({mitigation}) at {self._current_action_words()}: '
            f'{self._pause_why or "a hazard is present"}. Approve to go on, deny to abort, '
            'or take over.')
        self.answer, self.answer_automatic, self.answer_note = '', False, ''
        self._asked_at = self._now
        self.reason = f'{mitigation}: holding still until the operator answers'
        return MotionRequest(None, 0.0)

    def operator_answered(self, episode: int, answer: str, automatic: bool, note: str,
                          now: float) -> bool:
        """Apply the operator's answer to question `episode`; return whether it applied."""
        if self.state != State.WAITING_FOR_OPERATOR or self.question is None \
                or episode != self.question.episode:
            return False  # late answer to an old question: ignore it
        if answer not in (APPROVE, DENY, TAKE_OVER):
            raise ValueError(f'unknown operator answer {answer!r}')
        mitigation = self.question.mitigation
        who = 'the auto-answer policy' if automatic else 'the operator'
        self._close_question(answer, automatic, note)
        if answer == APPROVE:
            self._approved = mitigation
            self.active_mitigation = ''
            self.state = State.RUNNING
            self.speed_scale = 1.0
            self.reason = f'{who} approved going on despite {mitigation}'
        elif answer == DENY:
            self._aborting = True
            self.state = State.MITIGATING
            self.reason = f'{who} denied going on: task aborted; retreating to the safe pose'
        else:
            self._handed_over = True
            self._hold(now, f'{who} has taken over ({mitigation}); the robot holds still until '
                            'control is handed back')
        return True

    def hand_back(self, now: float) -> bool:
        """Take control back from the operator; return whether control had been handed over."""
        if not self._handed_over:
            return False
        self._handed_over = False
        self._hold(now, 'control handed back; resuming on a fresh assessment')
        return True

    def fault(self, now: float, reason: str) -> bool:
        """Hold at once for `reason`; return whether this started a hold.

        For faults the control loop cannot see itself: when the clock stops, so do its ticks.
        An ended task stays ended; a task not started yet only says why it waits.
        """
        if self.state == State.IDLE:
            self.reason = reason
        if self.state in (State.IDLE, State.HOLDING, State.ABORTED, State.DONE):
            return False
        self._hold(now, reason)
        self._held_for_input = True
        return True

    def restart(self) -> bool:
        """Restart an ended task from its first action; return whether it had ended."""
        if not self.is_terminal:
            return False
        self.state = State.IDLE
        self.action_index = 0
        self.active_mitigation = ''
        self._aborting = False
        self._approved = ''
        self.reason = 'restarted by the operator; waiting for a first safe assessment'
        return True

    def _close_question(self, answer: str, automatic: bool, note: str) -> None:
        self.answer, self.answer_automatic, self.answer_note = answer, automatic, note

    def _current_action_words(self) -> str:
        if self.action_index < len(self.action_names):
            return f'{self.action_names[self.action_index]} ({self.action_index + 1}/' \
                   f'{self.action_count})'
        return f'action {self.action_index + 1} of {self.action_count}'

    def _hold(self, now: float, reason: str) -> None:
        self.state = State.HOLDING
        self._hold_since = now
        self.reason = f'holding: {reason}'

    def _stale_reason(self, decision: DecisionView | None, now: float) -> str:
        if decision is None:
            return 'no mitigation decision received'
        if not decision.ok:
            return decision.explanation or 'the risk mitigator reports a fault'
        if decision.stamp > now:
            return (f'the latest decision is stamped {decision.stamp - now:.2f} s ahead of the '
                    'clock (did the clock go back?)')
        return (f'the latest decision is {now - decision.stamp:.2f} s old '
                f'(limit {self.stale_timeout:.2f} s)')
