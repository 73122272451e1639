"""Measure hazard detection on fresh renders: colour blobs alone, YOLO alone and fused.

    python -m hazard_detector.detect_eval --env lunar_habitat --n 600 --seed 100 \\
        --lighting 0.2:2.0 --out .yolo/eval/lunar

Frames are rendered from their own seeds (never the training seeds: those are seed * 1e6 + i of
the dataset, these are 7e8 + seed * 1e5 + i) at the deployed camera pose and resolution. Each
frame draws the arm, sample and container poses, a colour tint (half the frames, 0.8-1.2 per
channel), camera noise (sigma 0-4) and the astronaut: inside the workspace (ground truth:
`human_enters_workspace`), absent, or straddling the workspace edge (torso just outside while
an arm or a boot already shows: reported separately, since the torso rule and the image disagree
there). The lighting scale (every light term, ambient included) is stratified over the bands
of `--bands` within `--lighting`, log-uniform inside each band.

Each detector decides per single frame (no k-of-n filter, which only helps in the node): the
blob detector with the colour rules, YOLO with the class rules, and the fusion of both
(`fusion.fuse`) with the same rules. Reports precision and recall per hazard and lighting band,
the frame latency of each (median, p95) and of the node's whole `HazardDetector.assess`, and
writes `detect_eval.json`, `detect_eval.md` and `recall_vs_lighting.png` into `--out`.
"""
from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from hazard_detector.colour_blob import find_blobs
from hazard_detector.dataset import Lighting
from hazard_detector.detector import HazardDetector, load_detector_config
from hazard_detector.fusion import Observation, fuse
from hazard_detector.rules import apply_rules

DETECTORS = ('colour_blob', 'yolo', 'fused')
DEFAULT_BANDS = (0.2, 0.35, 0.6, 1.0, 1.5, 2.0)
PACKAGE_DIR = Path(__file__).resolve().parents[1]


def default_paths() -> tuple[Path, Path]:
    """(colour config, YOLO model) from the source tree, else from the installed share."""
    config = PACKAGE_DIR / 'config' / 'colours_lunar_habitat.yaml'
    model = PACKAGE_DIR.parents[1] / 'models' / 'detector' / 'hazard_yolo.onnx'
    if config.is_file() and model.is_file():
        return config, model
    from ament_index_python.packages import get_package_share_directory

    share = Path(get_package_share_directory('hazard_detector'))
    return share / 'config' / 'colours_lunar_habitat.yaml', share / 'models' / 'hazard_yolo.onnx'


def parse_range(text: str) -> tuple[float, float]:
    lo, _, hi = text.partition(':')
    lo_f, hi_f = float(lo), float(hi or lo)
    if not 0 < lo_f <= hi_f:
        raise argparse.ArgumentTypeError(f'need 0 < low <= high, got {text!r}')
    return lo_f, hi_f


def band_edges(lighting: tuple[float, float], bands: Sequence[float]) -> list[float]:
    lo, hi = lighting
    inner = [b for b in bands if lo < b < hi]
    return [lo] + inner + [hi]


def draw_frame_lighting(rng: np.random.Generator, lo: float, hi: float,
                        tint_range: tuple[float, float] = (0.8, 1.2),
                        noise_max: float = 4.0) -> Lighting:
    scale = float(math.exp(rng.uniform(math.log(lo), math.log(hi))))
    tint = tuple(float(v) for v in rng.uniform(*tint_range, 3)) if rng.random() < 0.5 else (1.0, 1.0, 1.0)
    return Lighting(round(scale, 4), tint, 0.0, round(float(rng.uniform(0.0, noise_max)), 2))


def yolo_observations(boxes) -> list[Observation]:
    return fuse([], boxes, {})


def _pr(tp: int, fp: int, fn: int) -> dict[str, Any]:
    precision = tp / (tp + fp) if tp + fp else 1.0
    recall = tp / (tp + fn) if tp + fn else 1.0
    return {'precision': round(precision, 4), 'recall': round(recall, 4), 'tp': tp, 'fp': fp,
            'fn': fn}


def _latency(values: list[float]) -> dict[str, float]:
    if not values:
        return {}
    a = np.sort(np.asarray(values)) * 1e3
    return {'median': round(float(np.median(a)), 2), 'p95': round(float(a[int(0.95 * (len(a) - 1))]), 2),
            'mean': round(float(a.mean()), 2)}


def evaluate(env: str, n: int, seed: int, lighting: tuple[float, float], bands: Sequence[float],
             config_path: Path, model_path: Path, yolo_confidence: float = 0.35,
             resolution: tuple[int, int] = (320, 240), boundary_share: float = 0.15,
             progress: bool = True, threads: int = 2,
             sweep: Sequence[float] = (0.25, 0.35, 0.5, 0.65),
             tint_range: tuple[float, float] = (0.8, 1.2), noise_max: float = 4.0,
             hazards: Sequence[str] = ('human_enters_workspace',)) -> dict[str, Any]:
    import cv2

    from hazard_detector.dataset import make_scene, render_sample
    from hazard_detector.detector import load_yolo

    cv2.setNumThreads(threads)
    if env != 'lunar_habitat':
        raise SystemExit(f'--env {env}: only lunar_habitat has a colour/rule configuration and '
                         'ground truth in this evaluation so far')
    config = load_detector_config(config_path)
    yolo, error = load_yolo(model_path, yolo_confidence)
    if yolo is None:
        raise SystemExit(f'cannot load the YOLO model: {error}')
    pairs = dict(config.fusion_pairs)
    edges = band_edges(lighting, bands)
    band_names = [f'{a:.2f}-{b:.2f}' for a, b in zip(edges[:-1], edges[1:])]
    scene = make_scene(env)
    # only hazards whose ground truth this evaluation draws (other rules still run)
    hazards_known = [hz for hz in hazards if hz in {r.hazard for r in config.rules}]
    frames = []
    lat: dict[str, list[float]] = {d: [] for d in DETECTORS}
    t_start = time.monotonic()
    for i in range(n):
        frame_seed = 700_000_000 + seed * 100_000 + i
        rng = np.random.default_rng([frame_seed, 0xE7])
        k = i % len(band_names)
        light = draw_frame_lighting(rng, edges[k], edges[k + 1], tint_range, noise_max)
        u = rng.random()
        person = 'boundary' if u < boundary_share else ('inside' if u < boundary_share + (1 - boundary_share) * 0.55
                                                         else 'absent')
        sample = render_sample(scene, frame_seed, resolution=resolution, lighting=light,
                               person=person, camera_jitter=False)
        rgb = sample.image
        h, w = rgb.shape[:2]
        t0 = time.perf_counter()
        blobs = find_blobs(rgb, config.colours, config.normalise_lighting)
        blob_ev = apply_rules(config.rules, blobs, w, h)
        t1 = time.perf_counter()
        all_boxes = yolo.detect(rgb, conf_threshold=min([yolo_confidence, *sweep]))
        boxes = [b for b in all_boxes if b.confidence >= yolo_confidence]
        yolo_ev = apply_rules(config.rules, yolo_observations(boxes), w, h)
        t2 = time.perf_counter()
        fused_ev = apply_rules(config.rules, fuse(blobs, boxes, pairs, config.fusion_min_overlap), w, h)
        t3 = time.perf_counter()
        lat['colour_blob'].append(t1 - t0)
        lat['yolo'].append(t2 - t1)
        lat['fused'].append((t1 - t0) + (t2 - t1) + (t3 - t2))
        swept = {}
        for thr in sweep:
            kept = [b for b in all_boxes if b.confidence >= thr]
            swept[str(thr)] = {
                'yolo': sorted(apply_rules(config.rules, yolo_observations(kept), w, h)),
                'fused': sorted(apply_rules(config.rules, fuse(blobs, kept, pairs,
                                                                config.fusion_min_overlap), w, h))}
        person_label = [b for b in sample.labels if b.name == 'person']
        frames.append({
            'seed': frame_seed, 'band': band_names[k], 'lighting': light.scale,
            'tint': [round(t, 3) for t in light.tint], 'noise': light.noise_sigma,
            'person': person, 'person_xy': sample.meta.get('person_xy'),
            'person_visible_px': person_label[0].visible_pixels if person_label else 0,
            'truth': sample.meta['hazards'],
            'found': {'colour_blob': sorted(blob_ev), 'yolo': sorted(yolo_ev), 'fused': sorted(fused_ev)},
            'sweep': swept,
            'confidence': {d: {hz: round(e.confidence, 3) for hz, e in ev.items()}
                           for d, ev in (('colour_blob', blob_ev), ('yolo', yolo_ev), ('fused', fused_ev))},
        })
        if progress and (i + 1) % max(1, n // 10) == 0:
            print(f'[detect_eval] {i + 1}/{n} frames ({time.monotonic() - t_start:.0f} s)', flush=True)
    # the node's whole per-frame core (health, blobs, YOLO, fusion, rules, filter) on 60 frames
    assess_times = []
    detector = HazardDetector(config, yolo=yolo)
    for i in range(min(60, n)):
        sample = render_sample(scene, 700_000_000 + seed * 100_000 + i, resolution=resolution,
                               lighting=Lighting(1.0), person='inside', camera_jitter=False)
        t0 = time.perf_counter()
        detector.assess(sample.image)
        assess_times.append(time.perf_counter() - t0)
    # the colour-blob budget at 640x480 and 320x240 (lighting normalisation included)
    blob_budget = {}
    for size in ((640, 480), (320, 240)):
        sample = render_sample(scene, 700_000_000 + seed * 100_000, resolution=size,
                               lighting=Lighting(1.0), person='inside', camera_jitter=False)
        times = []
        for _ in range(40):
            t0 = time.perf_counter()
            find_blobs(sample.image, config.colours, config.normalise_lighting)
            times.append(time.perf_counter() - t0)
        blob_budget[f'{size[0]}x{size[1]}'] = _latency(times)
    scene.close()
    report = summarise(frames, hazards_known, band_names)
    report['blob_budget_ms'] = blob_budget
    report['threshold_sweep'] = sweep_table(frames, hazards_known, sweep)
    report['latency_ms'] = {d: _latency(v) for d, v in lat.items()}
    report['latency_ms']['node_assess'] = _latency(assess_times)
    median_assess = report['latency_ms']['node_assess'].get('median') or 0
    report['node_rate_hz'] = round(1000.0 / median_assess, 1) if median_assess else None
    report.update({'environment': env, 'n': n, 'seed': seed, 'lighting': list(lighting),
                   'bands': band_names, 'resolution': f'{resolution[0]}x{resolution[1]}',
                   'yolo_model': str(model_path), 'yolo_confidence': yolo_confidence,
                   'colour_config': str(config_path), 'threads': threads,
                   'tint_range': list(tint_range), 'noise_max': noise_max, 'hazards': hazards_known,
                   'machine': f'{platform.machine()}, {_cpu_count()} CPU cores',
                   'seconds': round(time.monotonic() - t_start, 1), 'frames': frames})
    return report


def _cpu_count() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, 'sched_getaffinity') else (os.cpu_count() or 0)


def summarise(frames: list[dict], hazards: Sequence[str], bands: Sequence[str]) -> dict[str, Any]:
    """Precision and recall per detector: overall, per hazard, per lighting band; edge frames apart."""
    def counts(subset, detector, hazard):
        tp = sum(1 for f in subset if hazard in f['truth'] and hazard in f['found'][detector])
        fp = sum(1 for f in subset if hazard not in f['truth'] and hazard in f['found'][detector])
        fn = sum(1 for f in subset if hazard in f['truth'] and hazard not in f['found'][detector])
        return tp, fp, fn

    scored = [f for f in frames if f['person'] != 'boundary']
    edge = [f for f in frames if f['person'] == 'boundary']
    out: dict[str, Any] = {'overall': {}, 'per_hazard': {}, 'per_band': {}}
    for d in DETECTORS:
        tot = [0, 0, 0]
        for hz in hazards:
            c = counts(scored, d, hz)
            out['per_hazard'].setdefault(hz, {})[d] = _pr(*c)
            tot = [a + b for a, b in zip(tot, c)]
        out['overall'][d] = _pr(*tot)
    for band in bands:
        subset = [f for f in scored if f['band'] == band]
        entry: dict[str, Any] = {'frames': len(subset),
                                 'positives': sum(1 for f in subset if f['truth'])}
        for d in DETECTORS:
            tot = [0, 0, 0]
            for hz in hazards:
                tot = [a + b for a, b in zip(tot, counts(subset, d, hz))]
            entry[d] = _pr(*tot)
        out['per_band'][band] = entry
    out['edge_frames'] = {'frames': len(edge), 'note': 'torso just outside the workspace '
                          '(x 2.5-2.8 m) while part of the body shows: counted in no metric',
                          **{f'{d}_raised': sum(1 for f in edge if any(hz in f['found'][d] for hz in hazards))
                             for d in DETECTORS}}
    out['scored_frames'] = len(scored)
    out['positive_frames'] = sum(1 for f in scored if f['truth'])
    out['invisible_positives'] = sum(1 for f in scored if f['truth'] and f['person_visible_px'] == 0)
    def missed(f, d):
        return any(hz in f['truth'] and hz not in f['found'][d] for hz in hazards)

    def false_alarm(f, d):
        return any(hz not in f['truth'] and hz in f['found'][d] for hz in hazards)

    out['misses'] = {d: [{'seed': f['seed'], 'lighting': f['lighting'], 'person_xy': f['person_xy'],
                          'visible_px': f['person_visible_px']}
                         for f in scored if missed(f, d)][:20] for d in DETECTORS}
    out['false_alarms'] = {d: [{'seed': f['seed'], 'lighting': f['lighting'], 'person': f['person']}
                               for f in scored if false_alarm(f, d)][:20] for d in DETECTORS}
    return out


def sweep_table(frames: list[dict], hazards: Sequence[str], sweep: Sequence[float]) -> dict[str, Any]:
    """Overall precision/recall of YOLO and fused at each YOLO confidence threshold."""
    scored = [f for f in frames if f['person'] != 'boundary']
    out: dict[str, Any] = {}
    for thr in sweep:
        entry = {}
        for d in ('yolo', 'fused'):
            tp = fp = fn = 0
            for f in scored:
                found = f['sweep'][str(thr)][d]
                for hz in hazards:
                    tp += hz in f['truth'] and hz in found
                    fp += hz not in f['truth'] and hz in found
                    fn += hz in f['truth'] and hz not in found
            entry[d] = _pr(tp, fp, fn)
        out[str(thr)] = entry
    return out


def write_outputs(report: dict[str, Any], out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / 'detect_eval.json').write_text(json.dumps(report, indent=2) + '\n', encoding='utf-8')
    plot_recall(report, out / 'recall_vs_lighting.png')
    (out / 'detect_eval.md').write_text(markdown(report), encoding='utf-8')


def plot_recall(report: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    bands = report['bands']
    centres = [math.sqrt(float(b.split('-')[0]) * float(b.split('-')[1])) for b in bands]
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    from matplotlib.ticker import NullFormatter, NullLocator

    for d, style, size in zip(DETECTORS, ('o-', 's--', '^:'), (10, 7, 5)):
        ax.plot(centres, [report['per_band'][b][d]['recall'] for b in bands], style,
                markersize=size, label=d)
    ax.set_xscale('log')
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xticks(centres)
    ax.set_xticklabels([f'{c:.2f}' for c in centres])
    ax.set_xlabel('lighting scale (every light term; band centre, log scale)')
    ax.set_ylabel('recall (human_enters_workspace, per frame)')
    ax.set_ylim(0, 1.02)
    ax.axhline(0.99, color='grey', lw=0.8, ls='--')
    ax.grid(alpha=0.3)
    ax.legend(loc='lower center')
    ax.set_title(f'{report["environment"]}: {report["scored_frames"]} scored frames, seed {report["seed"]}')
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def markdown(report: dict[str, Any]) -> str:
    lines = [f'# Hazard detection on fresh renders: {report["environment"]}', '',
             f'`{report.get("command", "")}`', '',
             f'{report["n"]} frames at {report["resolution"]}, lighting {report["lighting"][0]}x-'
             f'{report["lighting"][1]}x (every light term), seed {report["seed"]}; '
             f'{report["scored_frames"]} scored ({report["positive_frames"]} with the astronaut in '
             f'the workspace, {report["invisible_positives"]} of them with the astronaut hidden), '
             f'{report["edge_frames"]["frames"]} edge frames apart. Single-frame decisions (no k-of-n '
             f'filter). Tint {report["tint_range"][0]}-{report["tint_range"][1]} per channel on half '
             f'the frames, camera noise sigma 0-{report["noise_max"]}. Scored hazards: '
             f'{", ".join(report["hazards"])}. '
             f'YOLO confidence >= {report["yolo_confidence"]}. {report["machine"]}, '
             f'{report["threads"]} threads.', '',
             '| detector | precision | recall | TP | FP | FN | latency median (ms) | p95 (ms) |',
             '|---|---|---|---|---|---|---|---|']
    for d in DETECTORS:
        v, lat = report['overall'][d], report['latency_ms'][d]
        lines.append(f'| {d} | {v["precision"]:.3f} | {v["recall"]:.3f} | {v["tp"]} | {v["fp"]} | '
                     f'{v["fn"]} | {lat["median"]} | {lat["p95"]} |')
    a = report['latency_ms']['node_assess']
    bb = report.get('blob_budget_ms', {})
    lines += ['', f'Node core (`HazardDetector.assess` with YOLO: health, blobs, YOLO, fusion, rules, '
              f'filter): median {a.get("median")} ms, p95 {a.get("p95")} ms = '
              f'**{report["node_rate_hz"]} Hz**. Colour blobs alone (normalisation, HSV, '
              f'morphology): ' + ', '.join(f'{k} median {v["median"]} ms (p95 {v["p95"]})'
                                            for k, v in bb.items()) + '.', '',
              '## Per lighting band', '',
              '| lighting | frames | positives | ' + ' | '.join(f'{d} P / R' for d in DETECTORS) + ' |',
              '|---|---|---|' + '---|' * len(DETECTORS)]
    for band in report['bands']:
        v = report['per_band'][band]
        lines.append(f'| {band}x | {v["frames"]} | {v["positives"]} | ' + ' | '.join(
            f'{v[d]["precision"]:.3f} / {v[d]["recall"]:.3f}' for d in DETECTORS) + ' |')
    sw = report.get('threshold_sweep', {})
    if sw:
        lines += ['', '## YOLO confidence threshold', '',
                  '| threshold | yolo P / R | fused P / R |', '|---|---|---|']
        for thr, v in sw.items():
            lines.append(f'| {thr} | {v["yolo"]["precision"]:.3f} / {v["yolo"]["recall"]:.3f} | '
                         f'{v["fused"]["precision"]:.3f} / {v["fused"]["recall"]:.3f} |')
    e = report['edge_frames']
    lines += ['', f'Edge frames (torso 0-0.3 m outside the workspace edge, part of the body in view): '
              f'{e["frames"]}; raised by colour_blob {e["colour_blob_raised"]}, yolo {e["yolo_raised"]}, '
              f'fused {e["fused_raised"]}.', '', '![recall against lighting](recall_vs_lighting.png)', '']
    for d in DETECTORS:
        if report['misses'][d]:
            lines.append(f'- {d} misses (first {len(report["misses"][d])}): ' + ', '.join(
                f'seed {m["seed"]} at {m["lighting"]}x ({m["visible_px"]} px visible)'
                for m in report['misses'][d][:8]))
        if report['false_alarms'][d]:
            lines.append(f'- {d} false alarms (first {len(report["false_alarms"][d])}): ' + ', '.join(
                f'seed {m["seed"]} at {m["lighting"]}x' for m in report['false_alarms'][d][:8]))
    return '\n'.join(lines) + '\n'


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog='python -m hazard_detector.detect_eval', description=__doc__.split('\n')[0])
    p.add_argument('--env', default='lunar_habitat')
    p.add_argument('--n', type=int, default=600)
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--lighting', type=parse_range, default=(0.2, 2.0), help='LOW:HIGH scale range')
    p.add_argument('--bands', default=','.join(str(b) for b in DEFAULT_BANDS),
                   help='band edges for the per-band tables')
    p.add_argument('--out', required=True)
    p.add_argument('--model', help='YOLO ONNX (default models/detector/hazard_yolo.onnx)')
    p.add_argument('--config', help='colour/rule configuration (default the lunar one)')
    p.add_argument('--yolo-confidence', type=float, default=0.35)
    p.add_argument('--threads', type=int, default=2)
    p.add_argument('--tint', type=parse_range, default=(0.8, 1.2),
                   help='per-channel light tint range (half the frames are tinted)')
    p.add_argument('--noise', type=float, default=4.0, help='maximum camera noise sigma')
    p.add_argument('--hazards', default='human_enters_workspace',
                   help='comma-separated hazards to score (those with ground truth here)')
    args = p.parse_args(argv)
    config, model = default_paths()
    report = evaluate(args.env, args.n, args.seed, args.lighting,
                      [float(b) for b in args.bands.split(',')], Path(args.config or config),
                      Path(args.model or model), args.yolo_confidence, threads=args.threads,
                      tint_range=args.tint, noise_max=args.noise,
                      hazards=tuple(args.hazards.split(',')))
    report['command'] = 'python -m hazard_detector.detect_eval ' + ' '.join(
        argv if argv is not None else sys.argv[1:])
    write_outputs(report, Path(args.out))
    summary = {d: report['overall'][d] | {'latency_ms': report['latency_ms'][d]} for d in DETECTORS}
    print(json.dumps({'overall': summary, 'node_rate_hz': report['node_rate_hz']}, indent=2))
    print(f'[detect_eval] wrote {Path(args.out) / "detect_eval.md"}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
