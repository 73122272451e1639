"""The shipped ONNX detector against ultralytics' own predictions, and a training smoke test.

Both need the training dependencies (requirements-train.txt: ultralytics, torch, onnxruntime),
which `make setup-train` installs; `make test-train` runs them (marker `train`), `make test`
leaves them out. ultralytics always runs in a child process: in one process with MuJoCo's EGL
renderer its first prediction crashes (SIGSEGV).
"""
import json
import os
import subprocess
import sys
import time
from importlib.util import find_spec
from pathlib import Path

import cv2
import numpy as np
import pytest

from hazard_detector.yolo import YoloDetector

REPO = Path(__file__).resolve().parents[3]
MODEL = REPO / 'models' / 'detector' / 'hazard_yolo.onnx'
HAVE_TRAINING_DEPS = all(find_spec(m) is not None for m in ('ultralytics', 'torch', 'onnxruntime'))
needs_training_deps = pytest.mark.skipif(
    not HAVE_TRAINING_DEPS, reason='training dependencies not installed (requirements-train.txt; '
                                   '`make setup-train` installs them)')
pytestmark = pytest.mark.train

CONF, IOU = 0.25, 0.45

ULTRALYTICS_PREDICT = """
import json, sys
from hazard_detector_tools.train_detector import configure_offline
configure_offline(sys.argv[1])
from ultralytics import YOLO
model = YOLO(sys.argv[2], task='detect')
out = {}
for path in sys.argv[4:]:
    r = model.predict(path, imgsz=int(sys.argv[3]), conf=%r, iou=%r, device='cpu', verbose=False,
                      half=False, max_det=300)[0]
    b = r.boxes
    out[path] = [[int(c), float(s)] + [float(v) for v in xyxy]
                 for c, s, xyxy in zip(b.cls.tolist(), b.conf.tolist(), b.xyxy.tolist())]
print(json.dumps(out))
""" % (CONF, IOU)


def child_env(tmp_path):
    return dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p),
                YOLO_CONFIG_DIR=str(tmp_path / 'yolo'), YOLO_OFFLINE='1', YOLO_AUTOINSTALL='false')


def render_frames(tmp_path):
    """A few real renders (astronaut in, out, dim, bright; a household frame if available)."""
    from hazard_detector_tools.dataset import Lighting, LunarScene, render_sample

    scene = LunarScene()
    paths = []
    try:
        for i, (person, scale) in enumerate([('inside', 1.0), ('inside', 0.25), ('absent', 1.0),
                                             ('inside', 1.9)]):
            s = render_sample(scene, 4242 + i, resolution=(320, 240), lighting=Lighting(scale),
                              person=person, camera_jitter=False)
            path = tmp_path / f'frame_{i}.png'
            cv2.imwrite(str(path), cv2.cvtColor(s.image, cv2.COLOR_RGB2BGR))
            paths.append(path)
    finally:
        scene.close()
    s = render_sample(LunarScene(), 77, resolution=(160, 120), person='inside')
    path = tmp_path / 'frame_small.png'
    cv2.imwrite(str(path), cv2.cvtColor(s.image, cv2.COLOR_RGB2BGR))
    paths.append(path)
    return paths


@needs_training_deps
@pytest.mark.skipif(not MODEL.is_file(), reason=f'no shipped model at {MODEL}')
def test_onnx_postprocessing_matches_ultralytics(tmp_path):
    paths = render_frames(tmp_path)
    run = subprocess.run([sys.executable, '-c', ULTRALYTICS_PREDICT, str(tmp_path / 'yolo'),
                          str(MODEL), '320', *map(str, paths)], capture_output=True, text=True,
                         env=child_env(tmp_path), timeout=180)
    assert run.returncode == 0, run.stderr[-2000:]
    theirs = json.loads(run.stdout.strip().splitlines()[-1])
    for backend in ('onnxruntime', 'opencv'):  # both engines the node can run on
        detector = YoloDetector(MODEL, conf_threshold=CONF, iou_threshold=IOU, backend=backend)
        compared = 0
        for path in paths:
            rgb = cv2.cvtColor(cv2.imread(str(path)), cv2.COLOR_BGR2RGB)
            ours = [[b.cls, b.confidence, b.x0, b.y0, b.x1, b.y1] for b in detector.detect(rgb)]
            ref = theirs[str(path)]
            # a box within 0.01 of the threshold may fall either side between two runtimes
            near = lambda boxes: [b for b in boxes if b[1] > CONF + 0.01]  # noqa: E731
            assert len(near(ours)) == len(near(ref)), (backend, path.name, ours, ref)
            for r in near(ref):
                match = min(ours, key=lambda o: (o[0] != r[0],
                                                 np.abs(np.subtract(o[2:], r[2:])).max()))
                assert match[0] == r[0], (backend, path.name, match, r)
                assert match[1] == pytest.approx(r[1], abs=2e-3), (backend, path.name, match, r)
                assert np.abs(np.subtract(match[2:], r[2:])).max() < 0.5, (backend, match, r)
                compared += 1
        assert compared >= 3, backend  # the astronaut frames do produce detections


@needs_training_deps
@pytest.mark.slow
def test_training_smoke_one_short_epoch(tmp_path):
    """`hrrt train-detector`: render 10 frames, train one epoch at 160 px, export, load the
    ONNX with the node's engine."""
    t0 = time.monotonic()
    onnx = tmp_path / 'model' / 'hazard_yolo.onnx'
    cmd = [sys.executable, '-m', 'hrrt.cli', 'train-detector', '--generate', '10',
           '--split-mode', 'cycle', '--env', 'lunar_habitat', '--dataset-dir', str(tmp_path / 'data'),
           '--epochs', '1', '--imgsz', '160', '--batch', '4', '--no-eval',
           '--out', str(tmp_path / 'run'), '--export', str(onnx),
           '--config-dir', str(tmp_path / 'yolo')]
    run = subprocess.run(cmd, capture_output=True, text=True, env=child_env(tmp_path), timeout=300)
    assert run.returncode == 0, (run.stdout[-2000:], run.stderr[-3000:])
    assert '[train] rendering 10 labelled images' in run.stdout  # progress
    metrics = json.loads((tmp_path / 'run' / 'metrics.json').read_text())
    assert metrics['command'].startswith('hrrt train-detector --generate 10')
    assert metrics['epochs_run'] == 1 and metrics['dataset']['splits'] == {'train': 8, 'val': 1, 'test': 1}
    assert (tmp_path / 'data' / 'data.yaml').is_file()
    assert len(list((tmp_path / 'data' / 'labels' / 'train').glob('*.txt'))) == 8
    detector = YoloDetector(onnx)  # the sidecar says 160 px and the five classes
    assert detector.imgsz == 160 and detector.names[0] == 'person'
    assert isinstance(detector.detect(np.zeros((240, 320, 3), np.uint8)), list)
    assert 'YOLO hazard detector' in onnx.with_suffix('.md').read_text()
    print(f'training smoke test: {time.monotonic() - t0:.1f} s')
