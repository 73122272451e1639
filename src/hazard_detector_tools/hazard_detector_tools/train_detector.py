"""Train the YOLO hazard detector from scratch on our own renders, on the CPU, fully offline.

    python -m hazard_detector_tools.train_detector --generate 600 --seed 0 --epochs 40 \\
        --out .yolo/runs/hazard_yolo --export models/detector/hazard_yolo.onnx

The steps: render a labelled dataset (`hazard_detector_tools.dataset`, unless `--data` names an existing
one), build the network from its yaml (`yolo11n.yaml`: no pretrained weights exist here), train
with ultralytics on the CPU (progress is ultralytics' own per-epoch bars), evaluate mAP50 and
mAP50-95 on the held-out test split, per class and per lighting band, export to ONNX (fixed
320x320 input, for onnxruntime or OpenCV DNN) and write `metrics.json` into the run folder and, with `--export`,
the model, its sidecar `<name>.json` (classes, input size) and its model card `<name>.md`.

Needs the training dependencies (requirements-train.txt: ultralytics, torch, onnx, ...); the
detector node itself never imports them. Nothing is downloaded: ultralytics runs with
YOLO_OFFLINE=1, no auto-install, its settings (sync, loggers) off and its config folder inside
the project (`.yolo/`, gitignored), with a local font for its plots.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import platform
import shutil
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from hazard_detector_tools.commands import add_train_arguments
from hazard_detector_tools.dataset import CLASSES, lighting_band



def _project_root() -> Path:
    """The repository root (holds requirements-train.txt), from the source tree or the cwd."""
    for start in (Path(__file__).resolve(), Path.cwd().resolve()):
        for d in (start, *start.parents):
            if (d / 'requirements-train.txt').is_file():
                return d
    return Path.cwd()


DEFAULT_CONFIG_DIR = _project_root() / '.yolo'
EVAL_BAND_EDGES = (0.15, 0.35, 0.6, 1.0, 1.5, 2.2)


def configure_offline(config_dir: str | Path | None = None) -> Path:
    """Make ultralytics work with no network at all; call before importing it."""
    config_dir = Path(config_dir or os.environ.get('YOLO_CONFIG_DIR') or DEFAULT_CONFIG_DIR).resolve()
    os.environ['YOLO_OFFLINE'] = '1'
    os.environ['YOLO_AUTOINSTALL'] = 'false'
    os.environ['YOLO_CONFIG_DIR'] = str(config_dir)
    os.environ.setdefault('YOLO_VERBOSE', 'true')
    fonts = config_dir / 'Ultralytics'
    fonts.mkdir(parents=True, exist_ok=True)
    for name in ('Arial.ttf', 'Arial.Unicode.ttf'):
        if not (fonts / name).exists():
            import matplotlib

            src = Path(matplotlib.get_data_path()) / 'fonts' / 'ttf' / 'DejaVuSans.ttf'
            shutil.copyfile(src, fonts / name)
    from ultralytics import settings

    settings.update({'sync': False, 'clearml': False, 'comet': False, 'dvc': False,
                     'mlflow': False, 'raytune': False, 'tensorboard': False, 'wandb': False,
                     'datasets_dir': str(config_dir / 'datasets'),
                     'runs_dir': str(config_dir / 'runs'),
                     'weights_dir': str(config_dir / 'weights')})
    return config_dir


def _limit_threads(threads: int) -> None:
    import torch

    torch.set_num_threads(max(1, threads))
    os.environ.setdefault('OMP_NUM_THREADS', str(threads))


def band_lists(dataset: Path, split: str = 'test', edges: Sequence[float] = EVAL_BAND_EDGES,
               env: str | None = None) -> dict[str, list[str]]:
    """Image paths of `split` grouped by lighting band, from the dataset's meta.jsonl."""
    groups: dict[str, list[str]] = {}
    for line in (dataset / 'meta.jsonl').read_text(encoding='utf-8').splitlines():
        m = json.loads(line)
        if m['split'] != split or (env and m['environment'] != env):
            continue
        groups.setdefault(lighting_band(m['lighting'], edges), []).append(str(dataset / m['file']))
    return dict(sorted(groups.items()))


def render_dataset(out: Path, n: int, seed: int, env: str, split_mode: str = 'seed',
                   appearance: str = 'default') -> dict[str, Any]:
    """Render the dataset in a child process and return its summary.

    MuJoCo's EGL context and torch do not share a process here: ultralytics' first prediction
    after an EGL render crashes (SIGSEGV), so rendering never happens in the training process.
    """
    import subprocess

    cmd = [sys.executable, '-m', 'hazard_detector_tools.dataset', '--out', str(out), '--n', str(n),
           '--seed', str(seed), '--env', env, '--split-mode', split_mode, '--appearance', appearance]
    subprocess.run(cmd, check=True, env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    return json.loads((out / 'summary.json').read_text(encoding='utf-8'))


def _val_metrics(model, data_yaml: Path, split: str, imgsz: int, batch: int) -> dict[str, Any]:
    r = model.val(data=str(data_yaml), split=split, imgsz=imgsz, batch=batch, device='cpu',
                  workers=0, plots=False, verbose=False, conf=0.001, iou=0.7)
    box = r.box
    per_class = {}
    for k, c in enumerate(box.ap_class_index):
        per_class[CLASSES[int(c)]] = {'mAP50': round(float(box.ap50[k]), 4),
                                      'mAP50-95': round(float(box.ap[k]), 4)}
    return {'mAP50': round(float(box.map50), 4), 'mAP50-95': round(float(box.map), 4),
            'precision': round(float(box.mp), 4), 'recall': round(float(box.mr), 4),
            'per_class': per_class}


def evaluate(model, dataset: Path, imgsz: int, batch: int, work: Path) -> dict[str, Any]:
    """mAP on the test split: overall, per class, per lighting band (and per environment)."""
    data_yaml = dataset / 'data.yaml'
    out: dict[str, Any] = {'test': _val_metrics(model, data_yaml, 'test', imgsz, batch)}
    bands = {}
    work.mkdir(parents=True, exist_ok=True)
    for band, files in band_lists(dataset).items():
        listing = work / f'test_{band}.txt'
        listing.write_text('\n'.join(files) + '\n', encoding='utf-8')
        yaml_path = work / f'data_{band}.yaml'
        yaml_path.write_text((dataset / 'data.yaml').read_text(encoding='utf-8').replace(
            'test: images/test', f'test: {listing}'), encoding='utf-8')
        metrics = _val_metrics(model, yaml_path, 'test', imgsz, batch)
        metrics['images'] = len(files)
        bands[band] = metrics
    out['per_lighting_band'] = bands
    return out


def export_onnx(weights: Path, imgsz: int, target: Path) -> Path:
    """Export `weights` to ONNX (static 1x3xSxS, opset 17, simplified) at `target`."""
    from ultralytics import YOLO

    exported = Path(YOLO(str(weights)).export(format='onnx', imgsz=imgsz, opset=17, simplify=True,
                                              dynamic=False, device='cpu'))
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(exported, target)
    return target


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def versions() -> dict[str, str]:
    import cv2
    import numpy
    import torch
    import ultralytics

    out = {'python': platform.python_version(), 'ultralytics': ultralytics.__version__,
           'torch': torch.__version__, 'opencv': cv2.__version__, 'numpy': numpy.__version__}
    try:
        import onnx

        out['onnx'] = onnx.__version__
    except ImportError:
        pass
    try:
        import mujoco

        out['mujoco'] = mujoco.__version__
    except ImportError:
        pass
    return out


def train(args: argparse.Namespace) -> dict[str, Any]:
    config_dir = configure_offline(args.config_dir)
    _limit_threads(args.threads)
    from ultralytics import YOLO

    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    t_start = time.monotonic()
    if args.data:
        dataset = Path(args.data).resolve()
        dataset_summary = json.loads((dataset / 'summary.json').read_text()) \
            if (dataset / 'summary.json').exists() else {'path': str(dataset)}
    else:
        dataset = (Path(args.dataset_dir) if args.dataset_dir else config_dir / 'datasets' /
                   f'hazards_n{args.generate}_s{args.seed}').resolve()
        print(f'[train] rendering {args.generate} labelled images into {dataset}', flush=True)
        dataset_summary = render_dataset(dataset, args.generate, args.seed, args.env, args.split_mode,
                                         args.appearance)
    t_data = time.monotonic()
    if args.eval_weights:
        return evaluate_only(args, dataset, dataset_summary, Path(args.eval_weights).resolve(), out)
    model = YOLO(args.model)  # built from its yaml: trained from scratch, nothing downloaded
    train_kwargs = dict(data=str(dataset / 'data.yaml'), epochs=args.epochs, imgsz=args.imgsz,
                        batch=args.batch, device='cpu', workers=0, amp=False, plots=False,
                        project=str(out.parent), name=out.name, exist_ok=True, seed=args.seed,
                        deterministic=True, pretrained=False, patience=max(args.epochs, 10),
                        close_mosaic=min(10, max(0, args.epochs // 4)), verbose=True,
                        fliplr=0.5, hsv_v=0.5, hsv_s=0.6, cache=args.cache or False,
                        optimizer=args.optimizer, lr0=args.lr0, nbs=args.nbs,
                        warmup_epochs=args.warmup_epochs)
    if args.time_budget_min:
        train_kwargs['time'] = args.time_budget_min / 60.0
    model.train(**train_kwargs)
    t_train = time.monotonic()
    weights = out / 'weights' / 'best.pt'
    if not weights.exists():
        weights = out / 'weights' / 'last.pt'
    best = YOLO(str(weights))
    metrics: dict[str, Any] = {}
    if not args.no_eval:
        metrics = evaluate(best, dataset, args.imgsz, args.batch, out / 'eval_lists')
        if args.heldout:
            metrics['heldout'] = heldout_metrics(best, dataset, args, out)
    t_eval = time.monotonic()
    result: dict[str, Any] = {
        'model': args.model, 'classes': list(CLASSES), 'imgsz': args.imgsz,
        'epochs': args.epochs, 'batch': args.batch, 'seed': args.seed,
        'time_budget_min': args.time_budget_min, 'dataset': dataset_summary,
        'weights': str(weights), 'metrics': metrics,
        'seconds': {'dataset': round(t_data - t_start, 1), 'train': round(t_train - t_data, 1),
                    'eval': round(t_eval - t_train, 1)},
        'command': args.command,
        'versions': versions(), 'threads': args.threads,
    }
    results_csv = out / 'results.csv'
    if results_csv.exists():
        result['epochs_run'] = max(0, len(results_csv.read_text().strip().splitlines()) - 1)
    if args.export:
        target = Path(args.export).resolve()
        export_onnx(weights, args.imgsz, target)
        sidecar = {'classes': list(CLASSES), 'imgsz': args.imgsz, 'architecture': args.model,
                   'input': 'RGB, 1x3xSxS float32 in [0, 1], letterboxed (pad value 114)',
                   'output': '1 x (4 + nc) x N: cx, cy, w, h (input pixels), class scores',
                   'onnx_sha256': sha256(target), 'trained_on': dataset_summary.get('environments')}
        target.with_suffix('.json').write_text(json.dumps(sidecar, indent=2) + '\n', encoding='utf-8')
        result['onnx'] = {'path': str(target), 'bytes': target.stat().st_size,
                          'sha256': sidecar['onnx_sha256']}
    (out / 'metrics.json').write_text(json.dumps(result, indent=2) + '\n', encoding='utf-8')
    print(f'[train] metrics: {out / "metrics.json"}', flush=True)
    if args.export:
        write_model_card(Path(args.export).resolve().with_suffix('.md'), result)
    return result


def heldout_metrics(model, dataset: Path, args: argparse.Namespace, out: Path) -> dict[str, Any]:
    """Render `args.heldout` fresh images (seed + 1000, all held out) and evaluate on them."""
    heldout = dataset.parent / f'{dataset.name}_heldout{args.heldout}_s{args.seed + 1000}'
    if not (heldout / 'summary.json').exists():
        print(f'[train] rendering {args.heldout} held-out images into {heldout}', flush=True)
        render_dataset(heldout, args.heldout, args.seed + 1000, args.env, 'test', args.appearance)
    summary = json.loads((heldout / 'summary.json').read_text(encoding='utf-8'))
    metrics = evaluate(model, heldout, args.imgsz, args.batch, out / 'heldout_lists')
    metrics['dataset'] = summary
    return metrics


def evaluate_only(args: argparse.Namespace, dataset: Path, dataset_summary: dict[str, Any],
                  weights: Path, out: Path) -> dict[str, Any]:
    """Evaluate existing weights (test split, and --heldout) into the run's metrics.json."""
    from ultralytics import YOLO

    model = YOLO(str(weights))
    t0 = time.monotonic()
    metrics = evaluate(model, dataset, args.imgsz, args.batch, out / 'eval_lists')
    if args.heldout:
        metrics['heldout'] = heldout_metrics(model, dataset, args, out)
    path = out / 'metrics.json'
    result = json.loads(path.read_text(encoding='utf-8')) if path.exists() else {}
    result['metrics'] = metrics
    result.setdefault('seconds', {})['eval'] = round(time.monotonic() - t0, 1)
    result['eval_command'] = args.command
    path.write_text(json.dumps(result, indent=2) + '\n', encoding='utf-8')
    print(f'[train] metrics: {path}', flush=True)
    return result


def _fmt(v: Any) -> str:
    return f'{v:.3f}' if isinstance(v, float) else str(v)


def write_model_card(path: Path, result: dict[str, Any],
                     evaluations: Sequence[dict[str, Any]] = (), command: str = '') -> None:
    """Write the Markdown model card of a trained detector (and its detect_eval numbers)."""
    m = result.get('metrics', {})
    ds = result.get('dataset', {})
    lines = [
        f'# YOLO hazard detector ({Path(path).stem})', '',
        f'A `{result["model"]}` network trained from scratch (no pretrained weights) on '
        f'{ds.get("images", "?")} labelled MuJoCo renders of our own scenes '
        f'({", ".join(ds.get("environments") or ["?"])}), exported to ONNX. '
        f'The node runs it at {result["imgsz"]}x{result["imgsz"]} on onnxruntime (or OpenCV DNN) '
        f'(`hazard_detector/yolo.py`: letterbox, decode, class-wise NMS) and fuses it with the '
        f'colour blobs (`hazard_detector/fusion.py`).', '',
        '## Classes', '',
        ', '.join(f'{i} `{c}`' for i, c in enumerate(result['classes'])), '',
        '## Data', '',
        'Each image is drawn from its own seed by `hazard_detector_tools.dataset`: random arm, sample, '
        'container and astronaut poses (inside the workspace, wandering, straddling its edge, '
        'absent), every light term scaled by 0.15x-2.2x (log-uniform) with a colour tint '
        '(0.7-1.3 per channel, 70 % of images) and a turn of the light directions, camera '
        'position/orientation jitter (5 cm, 2 deg), resolution 320x240 / 160x120 / 640x480 and '
        'Gaussian camera noise (sigma up to 9 grey levels), sometimes a slight blur. Boxes come '
        'from segmentation renders (geom id -> class; box = extent of the visible pixels); a box '
        'is dropped when under 12 visible pixels at 320x240 or under 25 % of the object visible. '
        'The split (train/val/test 80/10/10) is decided by each image\'s seed.', '',
        f'- images per split: {ds.get("splits")}',
        f'- instances: {ds.get("instances")}',
        f'- dataset seed: {ds.get("seed")}', '',
    ]
    if m.get('heldout'):
        h = m['heldout']
        lines += _metric_section(f'Held-out renders ({h["dataset"]["images"]} fresh images, seed '
                                 f'{h["dataset"]["seed"]}, never trained on)', h)
    if m.get('test'):
        lines += _metric_section(f'Test split of the training set ({ds.get("splits", {}).get("test")} '
                                 'images)', m)
    plotted = set()
    for ev in evaluations:
        env = ev.get('environment', '?')
        lines += ['', f'## Hazard detection on fresh renders: {env}, seed {ev.get("seed")}, '
                  f'{ev.get("n")} frames (detect_eval, tint '
                  f'{ev.get("tint_range", [0.8, 1.2])[0]}-{ev.get("tint_range", [0.8, 1.2])[1]}, '
                  f'noise sigma up to {ev.get("noise_max", 4.0)})', '']
        plot = recall_plot_name(env)
        # the plot beside the card is the first evaluation's of its environment
        if env not in plotted and (Path(path).parent / plot).is_file():
            lines += [f'![{env}: recall and precision against lighting]({plot})', '']
            plotted.add(env)
        lines += evaluation_table(ev)
        lines += ['', '### What it shows', '', *evaluation_findings(ev)]
    secs = result.get('seconds', {})
    lines += [
        '', '## Training', '',
        f'- command: `{result["command"]}`',
        *([f'- held-out evaluation: `{result["eval_command"]}`'] if result.get('eval_command') else []),
        f'- image size {result["imgsz"]}, batch {result["batch"]}, epochs {result.get("epochs_run", result["epochs"])}'
        f' (asked {result["epochs"]}), seed {result["seed"]}, CPU, {result.get("threads")} threads, '
        'workers 0, AMP off',
        f'- wall time: dataset {secs.get("dataset")} s, training {secs.get("train")} s, '
        f'evaluation {secs.get("eval")} s (2-core machine)',
        f'- ONNX: {result.get("onnx", {}).get("bytes", "?")} bytes, sha256 '
        f'`{result.get("onnx", {}).get("sha256", "?")}`',
        f'- versions: {result.get("versions")}',
        *([f'- this card was written by: `{command}`'] if command else []), '',
        '## Limits', '',
        '- Trained and tested on renders of our primitive-only scenes: it has never seen a real '
        'camera image. Treat real-camera performance as unknown.',
        '- The sample is 2-6 px wide at 320x240 and the wrench a thin sliver: their AP is the '
        'weakest, and no rule uses the YOLO `sample` or `tool` classes.',
        '- The edge frames (torso just outside the workspace while an arm or boot shows) are '
        'raised by the blob rule more often than by YOLO; the torso-based ground truth and the '
        'image disagree there, so they are counted in no metric.',
        '- Latencies were measured on a 2-core machine under varying load; with the load the '
        'medians vary by up to about 3.5x between runs (each evaluation records its load '
        'average).',
        '- The household\'s second view, the room camera above the workspace, was not in the '
        'training renders: the node runs colour blobs only there (`room_blob`), and the YOLO '
        'columns are the head and workspace cameras\' alone.',
    ]
    if evaluations and all(b['colour_blob']['recall'] >= 0.99 for ev in evaluations
                           for b in ev.get('per_band', {}).values()):
        lines.append('- On these renders our lighting-normalised colour blobs reach recall >= 0.99 '
                     'in every lighting band (their normalisation and HSV ranges were tuned on the '
                     'same renderer), so YOLO cannot rescue them here; the degradation the paper '
                     'saw appears only in the un-normalised baseline (`blob_raw`), and the gain '
                     'that YOLO brings is measured against that baseline (`fused_raw`).')
    for ev in {ev.get('environment'): ev for ev in evaluations}.values():
        if not any(r.get('class') and r['hazard'] in ev.get('hazards', [])
                   for r in ev.get('rules', [])):
            lines.append(f'- {ev.get("environment")}: no rule uses a YOLO class for '
                         f'{", ".join(ev.get("hazards", []))}, so YOLO alone raises nothing there '
                         '(see the colour configuration for why) and only adds confidence to '
                         'the fused blobs.')
    lines.append(f'- The ONNX was exported by the command above into `.yolo/` and copied to '
                 f'`models/detector/{Path(path).stem}.onnx` (same sha256).')
    if 'household' not in (ds.get('environments') or []):
        lines.append('- Lunar habitat only: the household scene was not available when this model '
                     'was trained, so the `tool` and `table_object` classes have no training data.')
    Path(path).write_text('\n'.join(lines) + '\n', encoding='utf-8')


def _metric_section(title: str, m: dict[str, Any]) -> list[str]:
    test = m.get('test', {})
    lines = ['', f'## {title}', '',
             f'mAP50 **{_fmt(test.get("mAP50"))}**, mAP50-95 **{_fmt(test.get("mAP50-95"))}** '
             f'(precision {_fmt(test.get("precision"))}, recall {_fmt(test.get("recall"))}; '
             'ultralytics val, conf 0.001, IoU 0.7).', '',
             '| class | mAP50 | mAP50-95 |', '|---|---|---|']
    for c, v in test.get('per_class', {}).items():
        lines.append(f'| {c} | {_fmt(v["mAP50"])} | {_fmt(v["mAP50-95"])} |')
    lines += ['', 'Per lighting band (scale of every light term):', '',
              '| lighting | images | mAP50 | mAP50-95 | person mAP50 | person mAP50-95 |',
              '|---|---|---|---|---|---|']
    for band, v in m.get('per_lighting_band', {}).items():
        person = v.get('per_class', {}).get('person', {})
        lines.append(f'| {band}x | {v.get("images")} | {_fmt(v["mAP50"])} | {_fmt(v["mAP50-95"])} '
                     f'| {_fmt(person.get("mAP50", "-"))} | {_fmt(person.get("mAP50-95", "-"))} |')
    return lines


def recall_plot_name(environment: str) -> str:
    """File name of an evaluation's plot beside the model card."""
    return 'recall_vs_lighting.png' if environment == 'lunar_habitat' else \
        f'recall_vs_lighting_{environment}.png'


def _rec(v: dict[str, Any]) -> str:
    return _fmt(v['recall']) if v.get('tp', 0) + v.get('fn', 0) else '-'


def _prec(v: dict[str, Any]) -> str:
    return _fmt(v['precision']) if v.get('tp', 0) + v.get('fp', 0) else '-'


def evaluation_table(ev: dict[str, Any]) -> list[str]:
    """Markdown lines summarising a detect_eval report."""
    a = ev.get('latency_ms', {}).get('node_assess', {})
    e = ev.get('edge_frames', {})
    person = ev.get('person_word', 'person')
    names = list(ev.get('overall', {}))
    labels = ev.get('detectors', {})
    load = ev.get('load_average') or {}
    lines = [f'`{ev.get("command", "")}`', '',
             f'{ev.get("n")} frames at {ev.get("resolution")}: {ev.get("scored_frames")} scored '
             f'({ev.get("positive_frames")} with the {person} in the workspace), '
             f'{e.get("frames")} edge frames apart (torso just outside the edge, part of the body '
             f'in view; raised by ' + ', '.join(f'{n} {e.get(n + "_raised")}' for n in names)
             + f'). Single-frame decisions, YOLO confidence >= {ev.get("yolo_confidence")}. '
             f'{ev.get("placement_notes", "")}', '',
             f'The node\'s whole `HazardDetector.assess` (both detectors'
             + (f', and the {ev["second_view"]}\'s blobs' if ev.get('second_view') else '')
             + f'): median '
             f'{a.get("median")} ms, p95 {a.get("p95")} ms (**{ev.get("node_rate_hz")} Hz**, '
             f'{ev.get("machine")}, load average {load.get("before")} before and '
             f'{load.get("after")} after the run). Colour blobs alone: ' + ', '.join(
                 f'{k} {v.get("median")} ms' for k, v in ev.get('blob_budget_ms', {}).items()) + '.',
             '', '| detector | precision | recall | TP / FP / FN | frame latency (ms, median / p95) |',
             '|---|---|---|---|---|']
    for name, v in ev.get('overall', {}).items():
        lat = ev.get('latency_ms', {}).get(name, {})
        label = f'`{name}`: {labels[name]}' if name in labels else f'`{name}`'
        lines.append(f'| {label} | {_prec(v)} | {_rec(v)} | {v.get("tp")} / {v.get("fp")} / '
                     f'{v.get("fn")} | {_fmt(lat.get("median"))} / {_fmt(lat.get("p95"))} |')
    bands = ev.get('per_band', {})
    if bands:
        from hazard_detector_tools.detect_eval import scaled_terms

        lines += ['', f'Recall / precision per lighting band (scale of {scaled_terms(ev)}):', '',
                  '| lighting | frames | positives | ' + ' | '.join(f'`{n}`' for n in names) + ' |',
                  '|---|---|---|' + '---|' * len(names)]
        for band, v in bands.items():
            lines.append(f'| {band}x | {v["frames"]} | {v.get("positives", "-")} | '
                         + ' | '.join(f'{_rec(v[n])} / {_prec(v[n])}' for n in names) + ' |')
    tints = ev.get('per_tint', {})
    if tints:
        lines += ['', 'Untinted against tinted frames (recall / precision):', '',
                  '| frames | n | ' + ' | '.join(f'`{n}`' for n in names) + ' |',
                  '|---|---|' + '---|' * len(names)]
        for tint, v in tints.items():
            lines.append(f'| {tint} | {v["frames"]} | '
                         + ' | '.join(f'{_rec(v[n])} / {_prec(v[n])}' for n in names) + ' |')
    arms = ev.get('per_arm', {})
    if len(arms) > 1:
        lines += ['', 'Per arm pose of the robot (recall / precision; `task_path`: on its own task\'s '
                  'path):', '', '| arm | frames | positives | ' + ' | '.join(f'`{n}`' for n in names)
                  + ' |', '|---|---|---|' + '---|' * len(names)]
        for arm, v in arms.items():
            lines.append(f'| {arm} | {v["frames"]} | {v["positives"]} | '
                         + ' | '.join(f'{_rec(v[n])} / {_prec(v[n])}' for n in names) + ' |')
    visible = ev.get('overall_visible')
    if visible and ev.get('invisible_positives'):
        lines += ['', f'In {ev["invisible_positives"]} positives less than a quarter of the '
                  f'{person} is in view (hidden by the robot or outside the image: the renderer '
                  f'gives no label box); without them the recall is ' + ', '.join(
                      f'`{n}` {_rec(visible[n])}' for n in names if n in visible) + '.']
    placements = ev.get('per_placement', {})
    if placements:
        lines += ['', f'Frames raising `{", ".join(ev.get("hazards", []))}` per placement of the '
                  f'{person}, and where the lowest YOLO `person` box ends (row / image height):', '',
                  '| placement | frames | positives | scored | ' + ' | '.join(f'`{n}`' for n in names)
                  + ' | with a YOLO box | box bottom min / median / max |',
                  '|---|---|---|---|' + '---|' * (len(names) + 2)]
        for placement, v in placements.items():
            b = v.get('yolo_box_bottom')
            spread = f'{b["min"]} / {b["median"]} / {b["max"]}' if b else '-'
            lines.append(f'| {placement} | {v["frames"]} | {v["positives"]} | '
                         f'{"yes" if v["scored"] else "no"} | '
                         + ' | '.join(str(v.get(f'{n}_raised')) for n in names)
                         + f' | {v.get("yolo_box_frames", "-")} | {spread} |')
    return lines


def evaluation_findings(ev: dict[str, Any]) -> list[str]:
    """Bullet lines stating what a detect_eval report measured, from its numbers alone."""
    bands = ev.get('per_band', {})
    names = list(ev.get('overall', {}))
    if not bands or not names:
        return []
    order = list(bands)

    def defined(v: dict[str, Any], key: str) -> bool:
        return bool(v['tp'] + (v['fn'] if key == 'recall' else v['fp']))

    def worst(name: str, key: str = 'recall') -> tuple[float, str] | None:
        values = [(v[name][key], band) for band, v in bands.items() if defined(v[name], key)]
        return min(values) if values else None

    def extremes_drop(name: str) -> tuple[float, float] | None:
        """(worst end-band recall, best recall between them) when the ends are lower by > 0.05."""
        if len(order) < 3:
            return None
        ends = min(bands[order[0]][name]['recall'], bands[order[-1]][name]['recall'])
        middle = max(bands[b][name]['recall'] for b in order[1:-1])
        return (ends, middle) if ends < middle - 0.05 else None

    yolo_rule = any(r.get('class') and r['hazard'] in ev.get('hazards', [])
                    for r in ev.get('rules', []))
    lines = []
    for name in names:
        o = ev['overall'][name]
        r, p = worst(name), worst(name, 'precision')
        recall = f'recall {_rec(o)} overall' + (f', lowest {r[0]:.3f} ({r[1]}x)' if r else '')
        precision = (f'precision {_prec(o)} overall' + (f', lowest {p[0]:.3f} ({p[1]}x)' if p else '')
                     if p else 'raised nothing in any band'
                     + ('' if yolo_rule or name != 'yolo' else ' (no YOLO rule for this hazard here)'))
        lines.append(f'- `{name}`: {recall}; {precision}.')
    if 'colour_blob' in names and 'blob_raw' in names:
        raw, norm = extremes_drop('blob_raw'), extremes_drop('colour_blob')
        span = [bands[b]['colour_blob']['recall'] for b in order]
        if raw and not norm:
            lines.append(f'- Our lighting-normalised blob does not degrade at the lighting extremes '
                         f'(band recall {min(span):.3f}-{max(span):.3f}, end bands '
                         f'{span[0]:.3f} and {span[-1]:.3f}). The target "blob alone visibly '
                         f'degrades at the extremes" holds only for the un-normalised baseline, the '
                         f'paper\'s plain HSV threshold: {raw[0]:.3f} at the worst end band against '
                         f'{raw[1]:.3f} in between.')
        elif norm:
            lines.append(f'- The normalised blob degrades at the extremes too: {norm[0]:.3f} at the '
                         f'worst end band against {norm[1]:.3f} in between.')
        else:
            lines.append('- Neither blob detector degrades at the lighting extremes here.')
    if 'fused_raw' in names and 'blob_raw' in names:
        r = worst('blob_raw')
        if r:
            fr = bands[r[1]]['fused_raw']['recall']
            gain = 'recovers' if fr > r[0] else 'does not improve'
            why = '' if yolo_rule else ' (no YOLO rule for this hazard here)'
            lines.append(f'- Fusing YOLO with the un-normalised blob {gain} it where it is worst'
                         f'{why} ({r[1]}x: recall {r[0]:.3f} -> {fr:.3f}).')
    node = ev.get('node_detector', 'fused')
    if node in names:
        r, p = worst(node), worst(node, 'precision')
        r_low = r[0] if r else 1.0
        p_low = p[0] if p else 1.0
        rate = ev.get('node_rate_hz') or 0.0
        loop_ms = ev.get('latency_ms', {}).get(node, {}).get('median') or 0.0
        loop_rate = round(1000.0 / loop_ms, 1) if loop_ms else 0.0
        loop = 'both views' if node == 'views' else 'blob + YOLO + fusion'
        lines.append(f'- Targets: the node\'s detector (`{node}`) recall >= 0.99 in every band: '
                     f'{"met" if r_low >= 0.99 else "NOT met"} ({r_low:.3f} lowest); precision '
                     f'>= 0.98 in every band: {"met" if p_low >= 0.98 else "NOT met"} ({p_low:.3f} '
                     f'lowest); >= 15 Hz with both detectors: '
                     f'{"met" if min(rate, loop_rate) >= 15 else "NOT met in this run"} (the node\'s '
                     f'`assess` {rate} Hz; {loop} over the evaluation frames '
                     f'{loop_rate} Hz, median {loop_ms} ms; see the load average above).')
        misses = ev.get('misses', {}).get(node, [])
        hidden = sum(1 for m in misses if m.get('visible_px') == 0)
        visible = ev.get('overall_visible', {}).get(node)
        if hidden and visible:
            lines.append(f'- In {hidden} of the {ev["overall"][node]["fn"]} misses less than a '
                         f'quarter of the {ev.get("person_word", "person")} is in view. Over the '
                         f'positives with more in view `{node}` recall is {_rec(visible)}.')
        so = ev.get('self_occlusion')
        if so:
            lines.append(f'- Of the {so["misses_said"][node] + so["misses_unsaid"][node]} '
                         f'misses, {so["misses_said"][node]} came with the node\'s warning that '
                         f'the robot\'s own body hid at least {ev["self_occlusion_degraded"]:.0%} of '
                         f'the image region `{ev.get("self_occlusion_region")}` (DEGRADED), '
                         f'{so["misses_unsaid"][node]} without; '
                         f'{so["degraded_frames"]} of {ev["scored_frames"]} scored frames had the '
                         'warning.')
        if misses:
            lines.append(f'- Frames the node\'s detector (`{node}`) missed (first {len(misses)}): '
                         + '; '.join(f'seed {m["seed"]} at {m["lighting"]}x, torso at '
                                     f'{m.get("person_xy")}, {m.get("visible_px")} px of the '
                                     f'{ev.get("person_word", "person")} labelled' for m in misses[:10])
                         + '.')
    return lines


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog='python -m hazard_detector_tools.train_detector',
                                description='Train the YOLO hazard detector on our renders (CPU, offline).')
    add_train_arguments(p)
    args = p.parse_args(argv)
    args.argv = list(argv if argv is not None else sys.argv[1:])
    return args


def run(args: argparse.Namespace, command: str | None = None) -> int:
    """Train (or only write a card) as `args` asks; `command` is recorded as the run's command."""
    if args.card:
        result = json.loads(Path(args.card[0]).read_text(encoding='utf-8'))
        evaluations = [json.loads(Path(p).read_text(encoding='utf-8')) for p in args.eval_json or []]
        write_model_card(Path(args.card[1]), result, evaluations,
                         command or 'python -m hazard_detector_tools.train_detector '
                         + ' '.join(getattr(args, 'argv', [])))
        print(f'[train] wrote {args.card[1]}', flush=True)
        return 0
    if args.out is None:
        args.out = str(DEFAULT_CONFIG_DIR / 'runs' / 'hazard_yolo')
    if command is None:
        command = 'python -m hazard_detector_tools.train_detector ' + ' '.join(getattr(args, 'argv', []))
    args.command = command.strip()
    result = train(args)
    test = result['metrics'].get('test', {})
    print(json.dumps({'mAP50': test.get('mAP50'), 'mAP50-95': test.get('mAP50-95'),
                      'seconds': result['seconds'], 'onnx': result.get('onnx')}, indent=2))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    return run(parse_args(argv))


if __name__ == '__main__':
    sys.exit(main())
