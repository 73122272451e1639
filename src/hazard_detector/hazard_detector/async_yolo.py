"""YOLO off a frame's critical path: a worker thread runs it on the newest frame handed to it.

The colour blobs assess a 320x240 frame in a few ms; the YOLO forward pass takes 15-30 ms on two
shared cores. Waiting for it put the camera frame to decision p99 at 72.5 ms (target 50 ms).
In the node's `async` YOLO mode each frame is assessed at once from its own blobs and the boxes
of the newest frame YOLO has finished (one frame earlier at 10 Hz), and then handed to this
worker. Only the newest waiting frame is kept: when YOLO falls behind it skips frames, it never
queues them. onnxruntime and OpenCV release the GIL in the forward pass, so the worker runs
beside the blobs.
"""
from __future__ import annotations

import os
import threading
from dataclasses import dataclass
from typing import Sequence

import numpy as np


#: the worker's niceness above the node's: YOLO is the best-effort path, and on two cores it
#: must not starve the simulator or the nodes on the frame's critical path (boxes that come too
#: late are reported as stale, never used)
WORKER_NICENESS = 5


@dataclass(frozen=True)
class YoloResult:
    """The boxes YOLO found in one frame, or why it found none."""

    stamp: float  # the frame's stamp, s
    boxes: tuple = ()
    error: str = ''


class AsyncYolo:
    """Run `detector.detect` in a worker thread on the newest submitted frame."""

    def __init__(self, detector, name: str = 'yolo_worker'):
        self.detector = detector
        self._lock = threading.Condition()
        self._pending: tuple[float, np.ndarray] | None = None
        self._latest: YoloResult | None = None
        self._busy = False
        self._closed = False
        self.frames_done = 0
        self.frames_skipped = 0  # replaced by a newer frame before YOLO started on them
        self._started = threading.Event()
        self._thread = threading.Thread(target=self._work, name=name, daemon=True)
        self._thread.start()
        self._started.wait(5.0)  # its priority is set before the first frame comes

    @property
    def names(self) -> Sequence[str]:
        """The detector's class names."""
        return self.detector.names

    def submit(self, stamp: float, rgb: np.ndarray) -> None:
        """Hand the frame stamped `stamp` to YOLO (it replaces a frame still waiting)."""
        with self._lock:
            if self._closed:
                raise RuntimeError('the YOLO worker is closed')
            if self._pending is not None:
                self.frames_skipped += 1
            self._pending = (float(stamp), rgb)
            self._lock.notify_all()

    def latest(self) -> YoloResult | None:
        """The newest finished result, or None before the first."""
        with self._lock:
            return self._latest

    def wait_idle(self, timeout: float) -> bool:
        """Wait until every submitted frame is done; return whether that happened in time."""
        with self._lock:
            return self._lock.wait_for(lambda: self._pending is None and not self._busy,
                                       timeout)

    def close(self, timeout: float = 5.0) -> None:
        """Stop the worker after the frame it is on, and join it."""
        with self._lock:
            self._closed = True
            self._pending = None
            self._lock.notify_all()
        self._thread.join(timeout)

    def _work(self) -> None:
        try:  # Linux: a thread's niceness is its own (a no-op where that is not so)
            tid = threading.get_native_id()
            os.setpriority(os.PRIO_PROCESS, tid, os.getpriority(os.PRIO_PROCESS, tid)
                           + WORKER_NICENESS)
        except (AttributeError, OSError):
            pass
        self._started.set()
        while True:
            with self._lock:
                self._lock.wait_for(lambda: self._pending is not None or self._closed)
                if self._closed:
                    return
                stamp, rgb = self._pending
                self._pending, self._busy = None, True
            try:
                result = YoloResult(stamp, tuple(self.detector.detect(rgb)))
            except Exception as e:  # noqa: BLE001 - a failed frame is reported, never fatal
                lines = str(e).strip().splitlines()
                result = YoloResult(stamp, (), lines[-1] if lines else type(e).__name__)
            with self._lock:
                self._latest, self._busy = result, False
                self.frames_done += 1
                self._lock.notify_all()
