"""Smooth, limited joint motion: velocity- and acceleration-bounded, joints synchronised.

Each control tick moves the commanded joint vector toward a target along a straight line in
joint space. The speed along the line is the largest one for which no joint exceeds its
velocity limit (times a speed scale) and every joint can still stop at the target with its
acceleration limit; the commanded velocity then changes by at most the acceleration limit per
tick. The result is a synchronised trapezoidal profile that can be interrupted at any tick:
a target of None decelerates to standstill at the acceleration limits.

With per-joint lever arms (upper bounds on each joint's distance to the end effector, m; 1 for
a prismatic joint), a `tcp_limit` caps the speed along the line so that
sum_i arm_i * |qdot_i| <= tcp_limit: a guaranteed bound on the end effector's speed in any
configuration, without a kinematic model. With a kinematic model (`tcp_speed_model`, e.g.
`kinematics.TcpJacobian.speed`), the cap uses the end effector's speed at the current
configuration instead: exact where the summed lever arms are conservative.
"""
from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

#: (joint positions, joint velocity) -> end-effector speed, m/s
TcpSpeed = Callable[[np.ndarray, np.ndarray], float]


class JointMotion:
    """Generate joint position commands under per-joint velocity and acceleration limits."""

    def __init__(self, max_velocity: Sequence[float], max_acceleration: Sequence[float],
                 start: Sequence[float], lever_arms: Sequence[float] | None = None,
                 tcp_speed_model: TcpSpeed | None = None):
        self.max_velocity = np.asarray(max_velocity, float)
        self.tcp_speed_model = tcp_speed_model
        self.lever_arms = (None if lever_arms is None or len(lever_arms) == 0
                           else np.asarray(lever_arms, float))
        if self.lever_arms is not None and (self.lever_arms.shape != self.max_velocity.shape
                                            or np.any(~np.isfinite(self.lever_arms))
                                            or np.any(self.lever_arms <= 0)):
            raise ValueError(f'lever arms must be {self.max_velocity.size} positive lengths, '
                             f'got {list(lever_arms)}')
        self.max_acceleration = np.asarray(max_acceleration, float)
        self.position = np.asarray(start, float).copy()
        if not (self.max_velocity.shape == self.max_acceleration.shape == self.position.shape):
            raise ValueError('velocity limits, acceleration limits and start must have the same '
                             f'length, got {self.max_velocity.size}, {self.max_acceleration.size}'
                             f' and {self.position.size}')
        if np.any(self.max_velocity <= 0) or np.any(self.max_acceleration <= 0):
            raise ValueError('velocity and acceleration limits must be positive')
        if not np.all(np.isfinite(self.position)):
            raise ValueError(f'start position must be finite, got {self.position}')
        self.velocity = np.zeros_like(self.position)

    @property
    def is_stopped(self) -> bool:
        """Return whether the commanded velocity is (numerically) zero."""
        return bool(np.all(np.abs(self.velocity) < 1e-6))

    def distance_to(self, target: Sequence[float]) -> float:
        """Return the largest per-joint distance from the command to `target`."""
        return float(np.max(np.abs(np.asarray(target, float) - self.position)))

    def catch_up(self, arm: Sequence[float]) -> bool:
        """Move the command to the arm's position for every joint that has run past it.

        A joint has run past its command when it is further along the commanded velocity's
        direction than the command: the driver moved an earlier setpoint on while a late one
        was on its way. Left there, the command would pull the joint back against its motion.
        Return whether any joint had run past.
        """
        arm = np.asarray(arm, float)
        if arm.shape != self.position.shape or not np.all(np.isfinite(arm)):
            raise ValueError(f'arm position must be {self.position.size} finite values, got '
                             f'{arm.tolist()}')
        past = np.sign(self.velocity) * (arm - self.position) > 0
        self.position = np.where(past, arm, self.position)
        return bool(np.any(past))

    def brake(self, dt: float, within: float) -> np.ndarray:
        """Decelerate so that every joint is at rest `within` seconds from now; return the command.

        A protective stop: a linear ramp to standstill that ends in time, or the acceleration
        limits where they stop sooner. All joints slow by one common factor, so the arm stays
        on its line in joint space while it stops.
        """
        if dt <= 0:
            return self.position.copy()
        moving = np.abs(self.velocity) > 0
        if np.any(moving):
            fraction = max(min(1.0, dt / max(within, dt)), float(np.min(
                self.max_acceleration[moving] * dt / np.abs(self.velocity[moving]))))
            self.velocity = self.velocity * (1.0 - min(1.0, fraction))
        self.position = self.position + self.velocity * dt
        return self.position.copy()

    def halt(self, dt: float, arm: Sequence[float] | None = None) -> np.ndarray:
        """Move the command on by `dt` at its velocity and stop it there; return the command.

        Where a driver moved the last setpoint on for its lookahead (`dt`) and has held it
        since: the arm is already stopping toward that point. A joint of `arm` (its measured
        position) found further along is stopped where it is instead, never pulled back.
        """
        self.position = self.position + self.velocity * max(dt, 0.0)
        if arm is not None:
            self.catch_up(arm)
        self.velocity = np.zeros_like(self.velocity)
        return self.position.copy()

    def step(self, dt: float, target: Sequence[float] | None, speed_scale: float = 1.0,
             tcp_limit: float | None = None) -> np.ndarray:
        """Advance the command by `dt` seconds toward `target` (None: stop); return it.

        `tcp_limit` (m/s) bounds the end effector's speed through the lever arms (if any).
        """
        if dt <= 0:
            return self.position.copy()
        desired = np.zeros_like(self.position)
        if target is not None:
            delta = np.asarray(target, float) - self.position
            if np.max(np.abs(delta)) > 1e-9:
                desired = self._desired_velocity(delta, float(np.clip(speed_scale, 0.0, 1.0)), dt,
                                                 tcp_limit)
        # one common factor for all joints keeps the motion on its line in joint space
        change = desired - self.velocity
        with np.errstate(divide='ignore', invalid='ignore'):
            limits = np.where(change != 0, self.max_acceleration * dt / np.abs(change), np.inf)
        self.velocity += change * min(1.0, float(np.min(limits)))
        step = self.velocity * dt
        if target is not None:
            # a joint that would pass its target this tick lands on it and stops there
            delta = np.asarray(target, float) - self.position
            passing = (np.sign(step) == np.sign(delta)) & (np.abs(step) >= np.abs(delta))
            step = np.where(passing, delta, step)
            self.velocity = np.where(passing, 0.0, self.velocity)
        self.position = self.position + step
        return self.position.copy()

    def _desired_velocity(self, delta: np.ndarray, speed_scale: float, dt: float,
                          tcp_limit: float | None = None) -> np.ndarray:
        distance = np.abs(delta)
        direction = delta / np.max(distance)  # largest component is +-1
        # fastest speed along the line that respects every joint's velocity limit ...
        with np.errstate(divide='ignore', invalid='ignore'):
            speed = np.min(np.where(direction != 0,
                                    self.max_velocity * speed_scale / np.abs(direction), np.inf))
            # ... and lets every joint stop in time, in ticks of dt: the discrete form of
            # v^2 <= 2 a d, so the last tick before the target needs at most a*dt of braking
            a_dt = self.max_acceleration * dt
            stoppable = a_dt * (np.sqrt(0.25 + 2.0 * distance / (a_dt * dt)) - 0.5)
            braking = np.min(np.where(direction != 0, stoppable / np.abs(direction), np.inf))
        if tcp_limit is not None and self.tcp_speed_model is not None:
            # m/s at unit speed on the line, at both ends of this tick's step: the Jacobian
            # changes along the step, and at its start alone the chord ran 3 % over the cap
            reach = (float(np.max(np.abs(self.velocity))) + float(np.max(a_dt))) * dt
            per_unit = max(self.tcp_speed_model(self.position, direction),
                           self.tcp_speed_model(self.position + direction * reach, direction))
            if per_unit > 1e-9:
                speed = min(speed, tcp_limit / per_unit)
        elif tcp_limit is not None and self.lever_arms is not None:
            speed = min(speed, tcp_limit / float(np.sum(self.lever_arms * np.abs(direction))))
        return direction * min(speed, braking)


class TcpSpeedGovernor:
    """Keep the measured end-effector speed under a limit by scaling the joint speed.

    While active, the scale starts low and rises by `rise` per tick as long as the measured
    speed stays under `margin * limit`; a faster measurement cuts it in proportion at once.
    The limit is ISO 10218's reduced speed, 0.25 m/s, by default. Measuring instead of
    predicting keeps the executor free of a kinematic model; starting low bounds the
    overshoot before the first measurement.
    """

    def __init__(self, limit: float = 0.25, margin: float = 0.8, start: float = 0.15,
                 rise: float = 1.04):
        if limit <= 0 or not 0 < margin <= 1 or not 0 < start <= 1 or rise < 1:
            raise ValueError('need limit > 0, 0 < margin <= 1, 0 < start <= 1 and rise >= 1')
        self.limit, self.margin, self.start, self.rise = limit, margin, start, rise
        self._scale = start

    def scale(self, active: bool, measured_speed: float) -> float:
        """Return the speed scale for this tick (1 when inactive)."""
        if not active:
            self._scale = self.start
            return 1.0
        target = self.limit * self.margin
        if measured_speed > target:
            self._scale = max(0.02, self._scale * target / measured_speed)
        else:
            self._scale = min(1.0, self._scale * self.rise)
        return self._scale
