#!/usr/bin/env python3
"""Render a labelled YOLO dataset of the MuJoCo scenes (wraps hazard_detector_tools.dataset).

    source scripts/env.sh
    python tools/detector/make_dataset.py --out .yolo/datasets/hazards --n 600 --seed 0 --env auto

Runs from the source tree, so it works before the workspace is rebuilt. The dataset goes to a
gitignored folder (.yolo/); see tools/detector/README.md for the whole train/export/evaluate loop.
"""
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
for package in ('sim', 'src/hazard_detector', 'src/hazard_detector_tools', 'src/hrrt',
                'src/safety_common'):
    sys.path.insert(0, str(ROOT / package))
os.environ.setdefault('MUJOCO_GL', 'egl')

from hazard_detector_tools.dataset import main  # noqa: E402

if __name__ == '__main__':
    sys.exit(main())
