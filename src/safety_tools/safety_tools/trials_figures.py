"""Time and separation of a trials run, from its recorded signals (OUT/signals/<index>.json).

* **Task time**: the sim time of the last sample at which the executor went on with its task
  (`moving_on`): when a task that ends `done` finished, or when an abort, pause or hold stopped
  it for good. Per scenario, against the person's closest approach: `trials.png`.
* **Separation at entry**: at the first sample with a person inside the workspace, their
  distance to the robot, the protective separation distance S_p = A + B * v_r at the end
  effector's speed then (the executor's configured terms for the robot, `stl.protective_separation`)
  and the margin between them. A negative margin means the person was already inside S_p when
  they entered.

Trials without signals (older runs) are left out and counted.
"""
from __future__ import annotations

import statistics
from pathlib import Path
from typing import Sequence

import numpy as np

from safety_tools.signals import TrialSignals


def task_time(signals: TrialSignals) -> float | None:
    """Return the sim time (s) of the last sample at which the task went on, None if never."""
    going = np.flatnonzero(signals['moving_on'] >= 0.5)
    return float(signals.t[going[-1]]) if len(going) else None


def entry(signals: TrialSignals, sp: tuple[float, float]) -> dict | None:
    """Return the separation when a person first entered the workspace, None if nobody did.

    `sp` is (A, B) of S_p = A + B * v_r (m, v_r in m/s)."""
    inside = np.flatnonzero(signals['person_in_workspace'] >= 0.5)
    if not len(inside):
        return None
    i = int(inside[0])
    distance, speed = float(signals['person_distance'][i]), float(signals['ee_speed'][i])
    protective = sp[0] + sp[1] * speed
    return {'t': round(float(signals.t[i]), 3), 'distance': round(distance, 3),
            'ee_speed': round(speed, 4), 'protective_distance': round(protective, 3),
            'margin': round(distance - protective, 3)}


def analyse(out: Path, env: str, rows: Sequence[dict]) -> dict:
    """Return per trial its task time and separation at entry, and their summaries."""
    from safety_tools.stl import protective_separation

    sp = protective_separation(env)
    per_trial, missing = {}, 0
    for r in rows:
        path = out / 'signals' / f'{r["index"]}.json'
        if not path.is_file():
            missing += 1
            continue
        signals = TrialSignals.load(path)
        per_trial[r['index']] = {'scenario': r['scenario'], 'task_time': task_time(signals),
                                 'closest': r.get('min_person_distance'),
                                 'entry': entry(signals, sp)}
    times: dict[str, list[float]] = {}
    for v in per_trial.values():
        if v['task_time'] is not None:
            times.setdefault(v['scenario'], []).append(v['task_time'])
    margins = [v['entry']['margin'] for v in per_trial.values() if v['entry']]
    return {'protective_separation': {'A_m': round(sp[0], 3), 'B_s': round(sp[1], 3)},
            'trials_with_signals': len(per_trial), 'trials_without_signals': missing,
            'task_time_by_scenario': {k: {'n': len(v), 'median_s': round(statistics.median(v), 2),
                                          'max_s': round(max(v), 2)} for k, v in times.items()},
            'entries': len(margins),
            'entry_margin': ({'median_m': round(statistics.median(margins), 3),
                              'min_m': round(min(margins), 3),
                              'inside_protective_distance': sum(m < 0 for m in margins)}
                             if margins else None),
            'per_trial': per_trial}


def markdown(analysis: dict) -> list[str]:
    """Return the analysis as a Markdown section."""
    sp = analysis['protective_separation']
    lines = ['', '## Time and separation', '',
             f"From the signals of {analysis['trials_with_signals']} trials"
             + (f" ({analysis['trials_without_signals']} without signals left out)"
                if analysis['trials_without_signals'] else '')
             + '; `trials.png` plots each trial\'s task time against its closest approach.', '',
             '| scenario | trials | task time median (s) | task time max (s) |', '|---|---|---|---|']
    lines += [f"| {k} | {v['n']} | {v['median_s']} | {v['max_s']} |"
              for k, v in analysis['task_time_by_scenario'].items()]
    m = analysis['entry_margin']
    lines += ['', f"Separation when a person entered the workspace ({analysis['entries']} "
                  f"entries), against S_p = {sp['A_m']} m + {sp['B_s']} s × the end effector's "
                  'speed then: ' + (
                      f"margin median {m['median_m']} m, smallest {m['min_m']} m; "
                      f"{m['inside_protective_distance']} entered inside S_p." if m else
                      'nobody entered.')]
    return lines


def plot(out: Path, env: str, analysis: dict) -> Path | None:
    """Draw trials.png: task time against closest approach, one marker per scenario."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    points: dict[str, list[tuple[float, float]]] = {}
    for v in analysis['per_trial'].values():
        if v['task_time'] is not None and v['closest'] is not None:
            points.setdefault(v['scenario'], []).append((v['closest'], v['task_time']))
    if not points:
        return None
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    for (scenario, xy), marker in zip(sorted(points.items()), 'os^vD<>'):
        x, y = zip(*xy)
        ax.scatter(x, y, s=14, marker=marker, alpha=0.7, label=f'{scenario} ({len(xy)})')
    ax.set_xlabel("person's closest approach to the robot (m; 2.0: the sim's cap)")
    ax.set_ylabel('task time (s of sim time)')
    ax.set_title(f'{env}: task time against closest approach')
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = out / 'trials.png'
    fig.savefig(path)
    plt.close(fig)
    return path
