"""The measured targets of the benchmarks, and the one wording every benchmark uses for a verdict.

A verdict is a statement about a measurement, never a pass or a fail: `make bench` exits 0
whatever it measures. A missed target says by how much, in the unit and as a share of the
target ("missed by 12 ms (24 %)").
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Target:
    """One measured target: what it bounds, the bound and whether more is better."""

    what: str
    bound: float
    unit: str
    higher_is_better: bool = False

    @property
    def text(self) -> str:
        """Return the target as a person reads it, e.g. '≤ 50 ms'."""
        return f"{'≥' if self.higher_is_better else '≤'} {number(self.bound)} {self.unit}"


TARGETS = {
    'frame_to_decision_p99': Target('camera frame to mitigation decision over DDS, p99', 50.0,
                                    'ms'),
    'fused_detector_rate': Target('fused detector (blobs + YOLO) at 640×480, sustained frame '
                                  'rate', 15.0, 'Hz', higher_is_better=True),
    'node_depth_rate': Target("hazard_detector node's whole assessment with depth (YOLO, blobs, "
                              'depth intrusion, joined) at the sim camera size, sustained frame '
                              'rate', 15.0, 'Hz', higher_is_better=True),
    'sim_real_time_factor': Target('simulator with its camera at 10 Hz, sim seconds per wall '
                                   'second', 1.0, '×', higher_is_better=True),
    'rmaum_decision': Target('RMAUM decision (`decide`), median per call', 50.0, 'µs'),
    'plan_eval_400': Target('400-task evaluation (Table I, every hypothesis), wall time', 60.0,
                            's'),
    'plan_table_world_400': Target('Table I in the world: the world blue team\'s recorded runs, '
                                   '400 tasks, every plan also replayed in its world, wall time',
                                   60.0, 's'),
    'plan_eval_adl_300': Target('plan-eval, 6 hypotheses (ADL among them) x 50 tasks, every pair '
                                'accounted, wall time', 60.0, 's'),
    'protective_stop_max': Target('protective stop of iMETRO, stale input or fault to the end '
                                  'effector below 0.01 m/s, slowest of every stop', 300.0, 'ms'),
    'protective_stop_max_valkyrie': Target('protective stop of Valkyrie, stale input or fault '
                                           'to the end effector below 0.01 m/s, slowest of '
                                           'every stop', 300.0, 'ms'),
}


def number(x: float) -> str:
    """Return `x` with about three significant digits (50, 12.3, 0.0421)."""
    x = float(x)
    if x == int(x) and abs(x) < 1e6:
        return str(int(x))
    if abs(x) >= 100:
        return f'{x:.0f}'
    if abs(x) >= 10:
        return f'{x:.1f}'
    return f'{x:.3g}'


def verdict(measured: float | None, target: Target) -> str:
    """Return 'met', 'missed by X unit (Y %)' or 'not measured'."""
    if measured is None:
        return 'not measured'
    ok = measured >= target.bound if target.higher_is_better else measured <= target.bound
    if ok:
        return 'met'
    gap = abs(measured - target.bound)
    share = 100.0 * gap / target.bound
    share_text = f'{share:.0f}' if share >= 1 else f'{share:.1g}'
    return f'missed by {number(gap)} {target.unit} ({share_text} %)'


def row(key: str, measured: float | None, note: str = '') -> dict:
    """Return one target row: what, target, measured value, unit, verdict and a note."""
    target = TARGETS[key]
    return {'key': key, 'what': target.what, 'target': target.text,
            'measured': None if measured is None else round(float(measured), 4),
            'unit': target.unit, 'verdict': verdict(measured, target), 'note': note}
