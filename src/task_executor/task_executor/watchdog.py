"""Heartbeat watchdogs of the executor's inputs other than the decision (ROS-free).

Why heartbeat stamps and not DDS deadline or liveliness QoS: the graph runs on sim time, while
DDS deadlines and liveliness leases count wall time; they tell whether a publisher is alive,
not how old its evidence is, and a live node repeating old evidence would pass them. Every
input here carries a stamp on the node clock (a decision: the stamp of the camera frame it
assessed; a safety report: when it was built), and the executor compares it with its clock.
Two inputs need more than the decision's stamp check:

* Safety reports. The executor moves only while the operator can see what it does. The
  watchdog arms at the first report (a bench test without a reporter still runs) and then
  holds once no report came for `report_timeout` (the reporter repeats every 1 s).
* The clock. When the simulator dies, /clock stops and so does every sim-time timer, so no
  sim-time check can notice; a wall-time timer watches the clock advance. Sim time going back
  means the simulator restarted and reset its world.
"""
from __future__ import annotations

JUMP_TOLERANCE = 1e-6  # s; a clock reading this much below the previous one went back


class HeartbeatWatch:
    """Say when an input that must keep arriving has been silent for too long (node clock)."""

    def __init__(self, what: str, source: str, timeout: float, consequence: str = ''):
        if timeout < 0:
            raise ValueError(f'timeout must not be negative, got {timeout}')
        self.what, self.source, self.timeout, self.consequence = what, source, timeout, consequence
        self.last: float | None = None

    def beat(self, stamp: float) -> None:
        """Record an arrival stamped `stamp` (s)."""
        self.last = stamp

    def reset(self) -> None:
        """Forget the arrivals (the clock went back: old stamps mean nothing now)."""
        self.last = None

    def age(self, now: float) -> float | None:
        """Return the seconds since the last arrival, None before the first."""
        return None if self.last is None else now - self.last

    def fault(self, now: float) -> str:
        """Return why the input counts as missing at `now` ('' when it does not)."""
        if self.timeout == 0 or self.last is None or abs(now - self.last) <= self.timeout:
            return ''
        when = 'stamped ahead of the clock' if self.last > now \
            else f'for more than {self.timeout:.1f} s'
        return (f'no {self.what} {when}: is {self.source} running?'
                + (f' {self.consequence}' if self.consequence else ''))


class ClockWatch:
    """Watch a sim clock on wall time: stopped (no advance for `timeout`) or gone back."""

    def __init__(self, timeout: float):
        if timeout <= 0:
            raise ValueError(f'timeout must be positive, got {timeout}')
        self.timeout = timeout
        self.sim: float | None = None
        self.advanced_at: float | None = None  # wall time of the last advance; None: not started

    def observe(self, sim_now: float, wall_now: float) -> float | None:
        """Record a reading of the sim clock; return the time it went back from, if it did."""
        went_back = None
        if self.sim is not None and sim_now < self.sim - JUMP_TOLERANCE:
            went_back = self.sim
        if self.sim is not None and sim_now != self.sim:
            # armed by the first advance: a clock waiting at 0 for the graph is no fault
            self.advanced_at = wall_now
        self.sim = sim_now
        return went_back

    def stalled_for(self, wall_now: float) -> float:
        """Return the wall seconds since the clock last advanced (0 before it first did)."""
        return 0.0 if self.advanced_at is None else wall_now - self.advanced_at

    def fault(self, wall_now: float) -> str:
        """Return why the clock counts as stopped at wall time `wall_now` ('' when it does not)."""
        if self.stalled_for(wall_now) <= self.timeout:
            return ''
        return (f'the simulation clock has not advanced for more than {self.timeout:.1f} s of '
                'wall time: is the simulator (sim_node) running?')
