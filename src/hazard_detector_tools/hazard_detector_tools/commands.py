"""Command-line arguments of `detect-eval` and `train-detector`, shared by two front ends.

`python -m hazard_detector_tools.detect_eval` / `python -m hazard_detector_tools.train_detector`
and the `hrrt detect-eval` / `hrrt train-detector` verbs build their parsers from these functions,
so the options are defined once. This module imports nothing but argparse: the `hrrt` CLI builds every
verb's parser on each call, and must not pay for OpenCV, MuJoCo or torch to do so.
"""
from __future__ import annotations

import argparse

ENVIRONMENTS = ('lunar_habitat', 'household')
DEFAULT_LIGHTING_BANDS = '0.2,0.35,0.6,1.0,1.5,2.0'
#: people's looks in the renders (hazard_detector_tools.dataset.APPEARANCES: kept equal by a test)
APPEARANCES = ('default', 'train', 'heldout', 'all')


def parse_range(text: str) -> tuple[float, float]:
    """Parse 'LOW:HIGH' (or a single value) into 0 < low <= high."""
    lo, _, hi = text.partition(':')
    try:
        lo_f, hi_f = float(lo), float(hi or lo)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected LOW:HIGH, got {text!r}') from None
    if not 0 < lo_f <= hi_f:
        raise argparse.ArgumentTypeError(f'need 0 < low <= high, got {text!r}')
    return lo_f, hi_f


def parse_lighting(text: str) -> tuple[float, float]:
    """Parse a lighting 'LOW:HIGH' (or a single value) into 0 <= low <= high, high > 0: the
    scale may go down to 0.0, darkness."""
    lo, _, hi = text.partition(':')
    try:
        lo_f, hi_f = float(lo), float(hi or lo)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected LOW:HIGH, got {text!r}') from None
    if not 0 <= lo_f <= hi_f or hi_f <= 0:
        raise argparse.ArgumentTypeError(f'need 0 <= low <= high and high > 0, got {text!r}')
    return lo_f, hi_f


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected a positive integer, got {text!r}') from None
    if value < 1:
        raise argparse.ArgumentTypeError(f'expected a positive integer, got {text!r}')
    return value


def add_detect_eval_arguments(p: argparse.ArgumentParser) -> None:
    """Add the options of the hazard-detection evaluation on fresh renders."""
    p.add_argument('--env', default='lunar_habitat', choices=ENVIRONMENTS,
                   help='scene to render and evaluate (default: lunar_habitat)')
    p.add_argument('--n', type=_positive_int, default=300, metavar='N',
                   help='frames to render (default: 300)')
    p.add_argument('--seed', type=int, default=0, help='evaluation seed (default: 0)')
    p.add_argument('--lighting', type=parse_lighting, default=(0.2, 2.0), metavar='LO:HI',
                   help='lighting scale range, down to 0.0 (darkness) with --lighting-model all '
                        "and to the simulator's minimum (0.2) with sim (default: 0.2:2.0)")
    p.add_argument('--lighting-model', default='all', choices=('all', 'sim'),
                   help='what the scale multiplies: all: every light term (diffuse, ambient, '
                        "specular; the default); sim: the diffuse only, as the simulator's "
                        'randomised lighting does in the trials')
    p.add_argument('--bands', default=DEFAULT_LIGHTING_BANDS, metavar='E1,E2,...',
                   help=f'band edges of the per-band tables (default: {DEFAULT_LIGHTING_BANDS})')
    p.add_argument('--out', required=True, metavar='DIR',
                   help='output folder: detect_eval.json, detect_eval.md, recall_vs_lighting.png')
    p.add_argument('--model', help='YOLO ONNX (default: models/detector/hazard_yolo.onnx)')
    p.add_argument('--config', help="colour/rule configuration (default: the environment's "
                                    'config/colours_<env>.yaml)')
    p.add_argument('--yolo-confidence', type=float, default=0.35,
                   help='YOLO confidence threshold, as the node (default: 0.35)')
    p.add_argument('--threads', type=_positive_int, default=2, help='OpenCV threads (default: 2)')
    p.add_argument('--tint', type=parse_range, default=(0.8, 1.2), metavar='LO:HI',
                   help='per-channel light tint range; half the frames are tinted (default: 0.8:1.2)')
    p.add_argument('--noise', type=float, default=4.0,
                   help='maximum camera noise sigma, grey levels (default: 4)')
    p.add_argument('--hazards', default='',
                   help="comma-separated hazards to score (default: the environment's hazards "
                        'with ground truth in this evaluation: human_enters_workspace)')
    p.add_argument('--appearance', default='default', choices=APPEARANCES,
                   help="how the people look: default (the scene files' orange suit and shirts); "
                        'or a look drawn per frame (clothes or suit, colours, patterns, skin, hair, '
                        'body size, a second person, distractors) with the top from the training '
                        'bins (train), the held-out bins (heldout: white and the blue hues, never '
                        'trained or tuned on) or any bin (all). The report adds precision/recall '
                        'per appearance bin. Seeds 101-199 are reserved for held-out evaluation')
    p.add_argument('--no-depth', dest='depth', action='store_false',
                   help="leave out the depth detectors: depth (the depth intrusion core on the "
                        "robot's RGB-D cameras) and node (the node's whole detector, colour and "
                        'depth joined); they are evaluated by default')
    p.add_argument('--quiet', action='store_true', help='no progress lines')


def add_train_arguments(p: argparse.ArgumentParser) -> None:
    """Add the options of YOLO training on our renders."""
    src = p.add_mutually_exclusive_group()
    src.add_argument('--data', help='an existing dataset folder (with data.yaml and meta.jsonl)')
    src.add_argument('--generate', type=int, default=600, help='render this many images first')
    p.add_argument('--dataset-dir', help='where --generate writes (default .yolo/datasets/...)')
    p.add_argument('--env', default='auto', help='lunar_habitat, household, all or auto')
    p.add_argument('--split-mode', default='seed', choices=('seed', 'cycle'),
                   help='split by image seed (80/10/10) or cycle (every 10th image: tiny sets)')
    p.add_argument('--appearance', default='default', choices=('default', 'train'),
                   help="people's looks in the rendered images: default (the scene files' orange) "
                        'or train (drawn per image from the training appearance bins; held-out '
                        'bins are never rendered for training)')
    p.add_argument('--model', default='yolo11n.yaml',
                   help='architecture yaml (yolo11n.yaml, yolov8n.yaml)')
    p.add_argument('--epochs', type=int, default=40)
    p.add_argument('--time-budget-min', type=float, default=0.0,
                   help='stop training after this many minutes (ultralytics "time"; overrides epochs)')
    p.add_argument('--imgsz', type=int, default=320)
    p.add_argument('--batch', type=int, default=16)
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--threads', type=int, default=2, help='torch CPU threads (2 at most here)')
    p.add_argument('--cache', default='', help="ultralytics image cache: '' or ram")
    p.add_argument('--optimizer', default='AdamW', help='ultralytics optimizer (AdamW, SGD, auto)')
    p.add_argument('--lr0', type=float, default=0.002, help='initial learning rate')
    p.add_argument('--nbs', type=int, default=16,
                   help='nominal batch size: with nbs = batch every batch is an optimizer step '
                        '(ultralytics defaults to 64, i.e. 4x fewer steps: too few for a short run)')
    p.add_argument('--warmup-epochs', type=float, default=1.0)
    p.add_argument('--out', default=None,
                   help='run folder: metrics.json, weights/ (default .yolo/runs/hazard_yolo)')
    p.add_argument('--export', default='', help='write the ONNX (+ .json sidecar, .md card) here')
    p.add_argument('--no-eval', action='store_true', help='skip the per-band test evaluation')
    p.add_argument('--heldout', type=int, default=0,
                   help='also evaluate on this many freshly rendered held-out images (seed + 1000)')
    p.add_argument('--eval-weights', help='evaluate these weights only (no training), with --data')
    p.add_argument('--config-dir', default=None, help='ultralytics config folder (default .yolo/)')
    p.add_argument('--card', nargs=2, metavar=('METRICS_JSON', 'CARD_MD'),
                   help="only (re)write a model card from a run's metrics.json")
    p.add_argument('--eval-json', action='append',
                   help='with --card: include this detect_eval report (repeatable)')
