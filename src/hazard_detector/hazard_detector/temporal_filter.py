"""k-of-n confirmation with hysteresis, so a hazard is neither lost nor flickering.

A hazard turns on when it was seen in at least `k_on` of the last `n` frames and turns off only
when it was seen in at most `k_off` of them (k_off < k_on). One missed frame therefore cannot
clear a person from the workspace, and one spurious frame cannot raise an alarm.
"""
from __future__ import annotations

from collections import deque


class HysteresisFilter:
    """Confirm per-hazard detections over a sliding window of frames."""

    def __init__(self, window: int = 3, k_on: int = 2, k_off: int = 0):
        if not 0 <= k_off < k_on <= window:
            raise ValueError(f'need 0 <= k_off < k_on <= window, got k_off={k_off}, '
                             f'k_on={k_on}, window={window}')
        self._window, self._k_on, self._k_off = window, k_on, k_off
        self._history: dict[str, deque[float]] = {}
        self._active: set[str] = set()

    def update(self, confidences: dict[str, float]) -> dict[str, float]:
        """Add one frame's raw detections; return the confirmed hazards and their confidence.

        The confidence of a confirmed hazard is the mean over the frames of the window in which
        it was seen.
        """
        for name in set(self._history) | set(confidences):
            history = self._history.setdefault(name, deque(maxlen=self._window))
            history.append(float(confidences.get(name, 0.0)))
        confirmed = {}
        for name, history in list(self._history.items()):
            seen = [c for c in history if c > 0.0]
            if name in self._active:
                if len(seen) <= self._k_off:
                    self._active.discard(name)
            elif len(seen) >= self._k_on:
                self._active.add(name)
            if name in self._active:
                confirmed[name] = sum(seen) / len(seen) if seen else 0.0
            elif not seen:
                del self._history[name]  # keep memory bounded by the hazards seen lately
        return confirmed

    def reset(self) -> None:
        """Forget every frame, e.g. after the camera was lost."""
        self._history.clear()
        self._active.clear()
