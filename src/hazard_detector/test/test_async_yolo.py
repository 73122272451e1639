"""The YOLO worker thread: newest frame wins, failures are reported, the node uses fresh boxes."""
from pathlib import Path

import numpy as np
import pytest

from hazard_detector.async_yolo import AsyncYolo
from hazard_detector_tools.dataset import make_scene, render_sample
from hazard_detector.yolo import YoloDetector

MODEL = Path(__file__).resolve().parents[3] / 'models' / 'detector' / 'hazard_yolo.onnx'


@pytest.fixture(scope='module')
def yolo():
    return YoloDetector(MODEL, conf_threshold=0.35)


@pytest.fixture(scope='module')
def astronaut_frame():
    return render_sample(make_scene('lunar_habitat'), 700100003, resolution=(320, 240),
                         person='inside', camera_jitter=False).image


def test_the_worker_finds_what_yolo_finds_on_the_same_frame(yolo, astronaut_frame):
    worker = AsyncYolo(yolo)
    try:
        assert worker.latest() is None
        worker.submit(12.5, astronaut_frame)
        assert worker.wait_idle(10.0)
        result = worker.latest()
        assert result.stamp == 12.5 and result.error == ''
        direct = yolo.detect(astronaut_frame)
        assert [(b.name, round(b.confidence, 4)) for b in result.boxes] == \
            [(b.name, round(b.confidence, 4)) for b in direct]
        assert 'person' in [b.name for b in result.boxes]
    finally:
        worker.close()


def test_a_frame_waiting_for_yolo_is_replaced_by_a_newer_one(yolo, astronaut_frame):
    worker = AsyncYolo(yolo)
    try:
        for i in range(8):
            worker.submit(float(i), astronaut_frame)
        assert worker.wait_idle(10.0)
        assert worker.latest().stamp == 7.0  # the newest frame is never the one dropped
        assert worker.frames_done + worker.frames_skipped == 8 and worker.frames_skipped >= 1
    finally:
        worker.close()


def test_a_frame_yolo_cannot_take_is_reported_and_the_worker_goes_on(yolo, astronaut_frame):
    worker = AsyncYolo(yolo)
    try:
        worker.submit(1.0, np.zeros((0, 0, 3), np.uint8))
        assert worker.wait_idle(10.0)
        failed = worker.latest()
        assert failed.stamp == 1.0 and failed.error and failed.boxes == ()
        worker.submit(2.0, astronaut_frame)
        assert worker.wait_idle(10.0)
        assert worker.latest().error == '' and worker.latest().boxes
    finally:
        worker.close()


def test_a_closed_worker_refuses_frames_and_its_thread_is_gone(yolo):
    worker = AsyncYolo(yolo)
    worker.close()
    assert not worker._thread.is_alive()
    with pytest.raises(RuntimeError, match='closed'):
        worker.submit(0.0, np.zeros((240, 320, 3), np.uint8))


def test_the_worker_runs_at_a_lower_priority_than_the_node(yolo):
    import os
    import sys

    from hazard_detector.async_yolo import WORKER_NICENESS

    if not sys.platform.startswith('linux'):
        pytest.skip('per-thread niceness is Linux behaviour')
    worker = AsyncYolo(yolo)
    try:
        tid = worker._thread.native_id
        assert tid is not None
        assert os.getpriority(os.PRIO_PROCESS, tid) == \
            min(19, os.getpriority(os.PRIO_PROCESS, 0) + WORKER_NICENESS)
    finally:
        worker.close()
