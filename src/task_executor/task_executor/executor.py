"""The executor core: arbitration plus motion, ticked by the node at its control rate.

Speed and separation monitoring (task_executor.separation) is the continuous layer beneath the
mitigation the RMAUM chooses. With a measured person distance, each tick's `SeparationResult`
caps the motion: its speed scale bounds the joints' speed scale and its allowed speed the end
effector's (the motion's TCP cap), a protective stop (or a distance that cannot be used) holds
the arbiter, which resumes only on a decision newer than the hold; a pause for a mitigation
goes on, braked to rest within `stop_time`. "Lower velocities" then means the monitored speed
instead of the fixed slow_speed_scale. An abort is still an abort: its retreat to the safe pose
runs as before, under power and force limiting (the governor's 0.25 m/s), since a person
standing within S_p would otherwise hold the arm beside them for good. During a collaborative
action (the household hand-over) power and force limiting bounds the end effector too, and the
monitoring does not apply. Without a measured distance (`separation` None: depth off, or no
person), every tick is as without monitoring.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from task_executor.arbitration import SLOW_DOWN, Arbiter, DecisionView, State
from task_executor.motion import JointMotion, TcpSpeed, TcpSpeedGovernor
from task_executor.separation import FULL, HOLD, REDUCED, STOP, SeparationResult
from task_executor.task import Task

#: the arbiter's hold reasons for the monitoring's verdicts (stable, so the status does not
#: change on every reading; the numbers are on the separation state topic)
SEPARATION_STOP_REASONS = {
    STOP: 'protective stop: a person is inside the protective separation distance (speed and '
          'separation monitoring)',
    HOLD: 'protective stop: the person distance cannot be used (speed and separation '
          'monitoring)'}


#: fraction of the reduced-speed limit the command may reach when a kinematic model caps it
MODEL_SPEED_MARGIN = 0.6


@dataclass(frozen=True)
class Command:
    """Joint and gripper positions to command this tick, and the joints' commanded velocities."""

    joint_names: tuple[str, ...]
    positions: tuple[float, ...]
    gripper: float
    velocities: tuple[float, ...]


class TaskExecutor:
    """Run a task under the arbiter: one `tick` per control period."""

    def __init__(self, task: Task, arbiter: Arbiter, start: Sequence[float],
                 max_velocity: Sequence[float], max_acceleration: Sequence[float],
                 reach_tolerance: float = 1e-3, gripper_settle_time: float = 0.6,
                 safe_pose_tolerance: float = 0.02,
                 governor: TcpSpeedGovernor | None = None,
                 lever_arms: Sequence[float] | None = None, stop_time: float = 0.1,
                 tcp_speed_model: TcpSpeed | None = None, max_tick_time: float = 0.04):
        if stop_time <= 0:
            raise ValueError(f'stop_time must be positive, got {stop_time}')
        if max_tick_time <= 0:
            raise ValueError(f'max_tick_time must be positive, got {max_tick_time}')
        # s of motion a tick adds at most: after a late tick the command goes on from where the
        # driver has moved the last setpoint to, instead of stepping ahead (safety_sim/servo.py)
        self.max_tick_time = max_tick_time
        self.task = task
        self.stop_time = stop_time  # s: a hold brings every joint to rest within this
        self.arbiter = arbiter
        self.motion = JointMotion(max_velocity, max_acceleration, start, lever_arms,
                                  tcp_speed_model)
        self.reach_tolerance = reach_tolerance
        self.gripper_settle_time = gripper_settle_time
        self.safe_pose_tolerance = safe_pose_tolerance
        self.governor = governor or TcpSpeedGovernor()
        self.gripper = 0.0
        self._settle_until = None  # time the gripper has finished moving for the current action
        self._stop_deadline: float | None = None  # when the current protective stop must end
        self._pause_stop_deadline: float | None = None  # the monitoring's, during a pause
        self._retreating = False  # an abort's retreat has begun (it survives holds on the way)
        self._retreat_via: np.ndarray | None = None  # the via pose still to reach on the way

    @property
    def current_action(self) -> str:
        """Return the name of the task action being executed (or last executed)."""
        return self.task.actions[self.arbiter.action_index].name

    def at_safe_pose(self, measured: Sequence[float] | None = None) -> bool:
        """Return whether the measured (or commanded) joints are within tolerance of the safe pose."""
        q = self.motion.position if measured is None else np.asarray(measured, float)
        return bool(np.max(np.abs(q - np.asarray(self.task.safe_pose))) <= self.safe_pose_tolerance)

    def tick(self, now: float, dt: float, decision: DecisionView | None,
             measured: Sequence[float] | None = None, tcp_speed: float = 0.0,
             input_fault: str = '', brake_from: Sequence[float] | None = None,
             separation: SeparationResult | None = None) -> Command:
        """Advance arbitration and motion by one control period ending at `now`.

        `tcp_speed` is the measured end-effector speed (m/s); while the arbiter asks for
        reduced speed, or the action is collaborative, the governor keeps it under its limit.
        `input_fault` says why another input is missing (the arbiter holds). A hold is a
        protective stop: every joint at rest within `stop_time`, braking harder than the
        acceleration limits if it must; a pause for a mitigation stops at those limits.
        `brake_from` is the arm's joint positions now (a fresh measurement, or None): the
        stop starts from there, since the arm lags its command; while it ramps down, it goes on
        from wherever a late tick finds the arm (`brake_from`, else `measured`) past the command.
        The motion advances by `dt` but at most `max_tick_time`; arbitration and the stop's
        deadline go by `now`. A stop's tick later than `max_tick_time`, or one that finds the
        arm past the command, ends the stop at once where the driver has held the setpoint
        (the arm is already stopping there), never behind the arm.
        `separation` is this tick's speed and separation verdict, None without a measured
        person distance (see the module docstring).
        """
        # the driver has held the last setpoint still since its lookahead ran out, and the arm
        # has been stopping toward it: a stop that starts or goes on now ends there
        late = dt > self.max_tick_time
        dt = min(dt, self.max_tick_time)
        action = self.task.actions[self.arbiter.action_index]
        reached = self._action_reached(now, action)
        separation = None if self.separation_exempt() else separation
        stop = SEPARATION_STOP_REASONS.get(separation.kind, '') if separation is not None else ''
        request = self.arbiter.tick(now, decision, self.motion.is_stopped, reached,
                                    self.at_safe_pose(measured), input_fault, stop)
        if self.arbiter.state != State.HOLDING:
            self._stop_deadline = None
        elif self._stop_deadline is None:
            self._stop_deadline = now + self.stop_time
            if brake_from is not None and not self.motion.is_stopped and not late:
                # only while moving: at rest the measurement differs by the servo's droop, and
                # taking it as the command would let the arm sag a little with every hold
                self.motion.position = np.asarray(brake_from, float)
        elif not self.motion.is_stopped and not late \
                and (brake_from is not None or measured is not None):
            # while the stop ramps down, a late tick finds the arm past the command (the
            # driver moved the last setpoint on): the stop goes on from there, never back. An
            # old measurement will do: where the arm was past the command, it is past it now.
            # The ticks were late, so the driver has held that setpoint, and the arm has been
            # stopping there: ramping on from it would set the arm going again
            late = self.motion.catch_up(brake_from if brake_from is not None else measured)
        action = self.task.actions[self.arbiter.action_index]
        speed_scale, reduced = request.speed_scale, request.reduced_speed
        monitored = separation is not None and separation.kind in (FULL, REDUCED) \
            and request.target is not None and not action.collaborative
        if monitored and request.target == 'task' and self.arbiter.active_mitigation == SLOW_DOWN:
            speed_scale, reduced = 1.0, False  # lower velocities: the monitored speed
        if monitored:
            speed_scale = min(speed_scale, separation.speed_scale)
        reduced = reduced or (request.target == 'task' and action.collaborative)
        scale = speed_scale * self.governor.scale(reduced, tcp_speed)
        # the measured governor trims; the kinematic model (exact at the current configuration)
        # or the lever arms (a bound in every configuration) cap the commanded speed. An exact
        # cap leaves no slack for the arm's tracking: commanded at 0.8 x 0.25 m/s, the iMETRO
        # arm reached 0.262 m/s with the astronaut near, resuming from holds under message
        # delay and loss (test_relay_graph), so with a model the command stays at 0.6 x
        margin = MODEL_SPEED_MARGIN if self.motion.tcp_speed_model else self.governor.margin
        tcp_limit = self.governor.limit * margin if reduced else None
        if monitored:
            tcp_limit = separation.speed if tcp_limit is None else min(tcp_limit,
                                                                       separation.speed)
        if request.target == 'task':
            self._retreating, self._retreat_via = False, None
            if action.gripper != self.gripper and self.motion.distance_to(action.positions) \
                    <= self.reach_tolerance:
                self.gripper = action.gripper  # close/open only once the arm is in place
                self._settle_until = now + self.gripper_settle_time
            self.motion.step(dt, action.positions, scale, tcp_limit)
        elif request.target == 'safe_pose':
            self.motion.step(dt, self._retreat_goal(action), scale, tcp_limit)
        elif self._stop_deadline is not None and late:
            # moving the command on again would set the stopping arm going (at 0.1 m/s to 0.2
            # m/s after a 120 ms stall): it stays where the driver holds the setpoint
            self.motion.halt(dt, brake_from if brake_from is not None else measured)
        elif self._stop_deadline is not None:
            self.motion.brake(dt, self._stop_deadline - now)
        elif stop and self.arbiter.state == State.PAUSED and not self.motion.is_stopped:
            # the monitoring's protective stop during a pause: at rest within stop_time
            if self._pause_stop_deadline is None:
                self._pause_stop_deadline = now + self.stop_time
            self.motion.brake(dt, self._pause_stop_deadline - now)
        else:
            self.motion.step(dt, None)
        if self.arbiter.state != State.PAUSED or self.motion.is_stopped:
            self._pause_stop_deadline = None
        return Command(self.task.joint_names, tuple(self.motion.position), self.gripper,
                       tuple(self.motion.velocity))

    def separation_exempt(self) -> bool:
        """Return whether power and force limiting bounds the motion instead of speed and
        separation monitoring: a collaborative action, or an abort's retreat."""
        action = self.task.actions[self.arbiter.action_index]
        return action.collaborative or self.arbiter.aborting \
            or self.arbiter.state == State.MITIGATING

    def _retreat_goal(self, action) -> Sequence[float]:
        """The safe pose, or first the via pose of the action the abort caught the arm in."""
        if not self._retreating:
            self._retreating = True
            self._retreat_via = (np.asarray(self.task.positions_of(action.retreat_via), float)
                                 if action.retreat_via else None)
        if self._retreat_via is not None \
                and self.motion.distance_to(self._retreat_via) <= self.reach_tolerance:
            self._retreat_via = None
        return self.task.safe_pose if self._retreat_via is None else self._retreat_via

    def _action_reached(self, now: float, action) -> bool:
        if self.arbiter.state != State.RUNNING:
            return False
        if self.motion.distance_to(action.positions) > self.reach_tolerance \
                or not self.motion.is_stopped:
            return False
        if action.gripper != self.gripper:
            return False
        if self._settle_until is not None and now < self._settle_until:
            return False
        self._settle_until = None
        return True
