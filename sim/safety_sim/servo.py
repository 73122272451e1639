"""Joint commands taken as a robot driver takes them: setpoints moved on along their velocity.

A servo that jumps to each setpoint turns smooth commands into a staircase: the position
actuators finish each 20 ms step in a few ms, so the arm moves in bursts. On the iMETRO retreat,
commanded at 0.15 m/s, the end effector made up to 0.21 m/s over 40 ms on an idle machine, 0.24
m/s with a busy loop beside the graph and 0.30 m/s on CI (test_relay_graph). Like a driver's
setpoint interpolation (UR's servoj, ros2_control), the target here moves on from each setpoint
along the commanded velocity, from the setpoint's stamp, for at most `lookahead` seconds: smooth
while commands come, and at most velocity x lookahead beyond the last one when they stop. A
command without velocities is a plain setpoint.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

#: s a setpoint is moved on along its velocity: two of the executor's 20 ms control periods
COMMAND_LOOKAHEAD = 0.04


class JointServo:
    """Position-actuator targets from stamped (position, velocity) setpoints."""

    def __init__(self, ctrl_lo: np.ndarray, ctrl_hi: np.ndarray,
                 lookahead: float = COMMAND_LOOKAHEAD):
        self.lo = np.asarray(ctrl_lo, float)
        self.hi = np.asarray(ctrl_hi, float)
        self.lookahead = lookahead
        self.reset()

    @property
    def lookahead(self) -> float:
        return self._lookahead

    @lookahead.setter
    def lookahead(self, seconds: float) -> None:
        if not np.isfinite(seconds) or seconds < 0:
            raise ValueError(f'lookahead must be a finite, non-negative time, got {seconds}')
        self._lookahead = float(seconds)

    def reset(self) -> None:
        """Forget every setpoint: the actuators keep whatever targets they have."""
        n = self.lo.size
        self._commanded = np.zeros(n, bool)
        self._position = np.zeros(n)
        self._velocity = np.zeros(n)
        self._stamp = np.zeros(n)

    def set(self, setpoints: Mapping[int, tuple[float, float]], stamp: float) -> None:
        """Take (position, velocity) per actuator index, valid at sim time `stamp`.

        Raises ValueError (and takes nothing) if a value is not finite.
        """
        values = np.array(list(setpoints.values()), float).reshape(-1, 2)
        if not np.all(np.isfinite(values)) or not np.isfinite(stamp):
            raise ValueError('setpoints and their stamp must be finite')
        for a, (position, velocity) in zip(setpoints, values):
            self._commanded[a] = True
            self._position[a] = min(max(position, self.lo[a]), self.hi[a])
            self._velocity[a] = velocity
            self._stamp[a] = stamp

    def apply(self, ctrl: np.ndarray, now: float) -> None:
        """Write the targets at sim time `now` into `ctrl` (commanded actuators only)."""
        a = self._commanded
        if not np.any(a):
            return
        ahead = np.clip(now - self._stamp[a], 0.0, self._lookahead)
        ctrl[a] = np.clip(self._position[a] + self._velocity[a] * ahead, self.lo[a], self.hi[a])
