"""The detector at run time needs neither torch nor ultralytics: its YOLO runs as ONNX.

Where the training dependencies are installed in the venv (`make setup-train`), nothing would
stop a module from importing them by accident; this checks, in a fresh interpreter, that loading the
node module and running the whole detector core with the shipped YOLO model does not.
"""
import json
import os
import subprocess
import sys
from importlib.util import find_spec
from pathlib import Path

import pytest

MODEL = Path(__file__).resolve().parents[3] / 'models' / 'detector' / 'hazard_yolo.onnx'
CONFIG_DIR = Path(__file__).resolve().parents[1] / 'config'
TRAINING_ONLY = ('torch', 'torchvision', 'ultralytics')

RUN_THE_DETECTOR = r"""
import json, sys
import numpy as np
import hazard_detector.hazard_detector_node  # the node module, as the console script loads it
from hazard_detector.detector import HazardDetector, load_detector_config, load_yolo
yolo, error = load_yolo(sys.argv[1])
assert yolo is not None, error
frame = np.full((240, 320, 3), 90, np.uint8)
frame[150:200, 150:170] = (190, 86, 10)
for env in ('lunar_habitat', 'household'):
    detector = HazardDetector(load_detector_config(f'{sys.argv[2]}/colours_{env}.yaml'), yolo=yolo)
    for _ in range(3):
        assessment = detector.assess(frame)
    assert assessment.status == 0, assessment.message
print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in %r)))
""" % (TRAINING_ONLY,)


@pytest.mark.skipif(not MODEL.is_file(), reason=f'no shipped model at {MODEL}')
def test_node_and_detector_core_import_no_training_dependency():
    run = subprocess.run([sys.executable, '-c', RUN_THE_DETECTOR, str(MODEL), str(CONFIG_DIR)],
                         capture_output=True, text=True, timeout=120,
                         env=dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p)))
    assert run.returncode == 0, run.stderr[-2000:]
    assert json.loads(run.stdout.strip().splitlines()[-1]) == []


@pytest.mark.train
def test_the_check_would_see_torch_if_it_were_imported():
    """The same probe reports a training module once one is imported (when installed)."""
    installed = [m for m in TRAINING_ONLY if find_spec(m) is not None]
    if not installed:
        pytest.skip('no training dependency installed to import')
    name = installed[0]
    code = (f'import sys, json, {name}\n'
            f'print(json.dumps(sorted(m for m in sys.modules if m.split(".")[0] in {TRAINING_ONLY!r})))')
    run = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    assert name in json.loads(run.stdout.strip().splitlines()[-1])
