"""A deterministic fault-injection relay for one topic: delay, drop and flood (ROS-free core).

The schedule is seeded: the i-th message to arrive is dropped with probability `loss`, or else
released `delay` seconds after it arrived, with `delay` drawn uniformly from
[delay_min, delay_max]. Every message consumes exactly two draws of a `random.Random(seed)`, so
its fate depends only on the seed and its position in the stream, never on timing, and a
failing run can be replayed. By default the link keeps order, as DDS does for one writer: a
message is never released before the one ahead of it. With `reorder`, a short delay may
overtake a long one. At most `max_pending` messages wait; more are dropped and counted, so
the relay's memory stays bounded whatever arrives.

`FloodClock` paces a babbling publisher: it says how many repeats are due at a steady rate,
in bursts when the timer that asks runs late, so the average rate holds under load.

Delays are in the node clock's seconds (sim time in simulation), which makes them comparable
with the stamps that the executor's staleness check reads; the flood rate is per wall second.
"""
from __future__ import annotations

import heapq
import math
import random
from dataclasses import dataclass, field
from typing import Generic, TypeVar

T = TypeVar('T')

MAX_DELAY = 2.0  # s


@dataclass(frozen=True)
class RelayConfig:
    """What the relay does to each message; validated on construction."""

    delay_min: float = 0.0  # s
    delay_max: float = 0.0  # s
    loss: float = 0.0  # probability that a message is dropped
    seed: int = 0
    reorder: bool = False
    max_pending: int = 1000

    def __post_init__(self):
        for name in ('delay_min', 'delay_max', 'loss'):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f'{name} must be finite, got {getattr(self, name)!r}')
        if not 0.0 <= self.delay_min <= self.delay_max <= MAX_DELAY:
            raise ValueError(f'need 0 <= delay_min <= delay_max <= {MAX_DELAY} s, got '
                             f'{self.delay_min} and {self.delay_max}')
        if not 0.0 <= self.loss <= 1.0:
            raise ValueError(f'loss must be a probability in [0, 1], got {self.loss}')
        if self.max_pending < 1:
            raise ValueError(f'max_pending must be at least 1, got {self.max_pending}')


@dataclass
class RelayStats:
    """Counts since the relay started."""

    received: int = 0
    dropped: int = 0  # by the loss schedule
    overflowed: int = 0  # dropped because max_pending were waiting
    forwarded: int = 0
    max_pending: int = 0


@dataclass(order=True)
class _Pending(Generic[T]):
    release: float
    sequence: int
    item: T = field(compare=False)


class RelaySchedule(Generic[T]):
    """Hold messages for their drawn delay and release them when due, dropping some."""

    def __init__(self, config: RelayConfig):
        self.config = config
        self._rng = random.Random(config.seed)
        self._pending: list[_Pending[T]] = []
        self._last_release = -math.inf
        self.stats = RelayStats()

    def reconfigure(self, config: RelayConfig) -> None:
        """Apply a new delay, loss or order rule to the messages that arrive from now on.

        The random stream goes on (a new seed restarts it); messages already waiting keep
        their release times.
        """
        if config.seed != self.config.seed:
            self._rng = random.Random(config.seed)
        self.config = config

    def fate(self) -> float | None:
        """Draw the next message's fate: its delay in seconds, or None if it is dropped."""
        drop, where = self._rng.random(), self._rng.random()
        if drop < self.config.loss:
            return None
        return self.config.delay_min + where * (self.config.delay_max - self.config.delay_min)

    def offer(self, item: T, now: float) -> bool:
        """Take a message that arrived at `now`; return whether it will be forwarded."""
        self.stats.received += 1
        delay = self.fate()
        if delay is None:
            self.stats.dropped += 1
            return False
        if len(self._pending) >= self.config.max_pending:
            self.stats.overflowed += 1
            return False
        release = now + delay
        if not self.config.reorder:
            release = max(release, self._last_release)
        self._last_release = max(self._last_release, release)
        heapq.heappush(self._pending, _Pending(release, self.stats.received, item))
        self.stats.max_pending = max(self.stats.max_pending, len(self._pending))
        return True

    def due(self, now: float) -> list[T]:
        """Return the messages due at `now`, in release order, and forget them."""
        out = []
        while self._pending and self._pending[0].release <= now:
            out.append(heapq.heappop(self._pending).item)
        self.stats.forwarded += len(out)
        return out

    def clear(self) -> int:
        """Drop every waiting message (the clock went back); return how many there were."""
        count = len(self._pending)
        self._pending.clear()
        self._last_release = -math.inf
        return count

    @property
    def pending(self) -> int:
        """Return how many messages wait."""
        return len(self._pending)


class FloodClock:
    """Say how many repeats are due to keep `rate` per second on average since `start`."""

    def __init__(self, rate: float, start: float, max_burst: int = 1000):
        if not math.isfinite(rate) or rate < 0:
            raise ValueError(f'flood rate must be a non-negative number, got {rate}')
        self.rate, self.start, self.max_burst = rate, start, max_burst
        self.sent = 0

    def due(self, now: float) -> int:
        """Return how many repeats to send now (at most `max_burst`; a backlog is dropped)."""
        if self.rate == 0:
            return 0
        wanted = int((now - self.start) * self.rate) - self.sent
        if wanted > self.max_burst:  # fell far behind: do not try to catch up for ever
            self.sent += wanted - self.max_burst
            wanted = self.max_burst
        wanted = max(0, wanted)
        self.sent += wanted
        return wanted
