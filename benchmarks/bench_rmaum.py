"""Benchmark one RMAUM decision (features, dot product, softmax, explanation), per environment.

    python benchmarks/bench_rmaum.py [--n 20000] [--json out.json] [--quick]

Prints the median and 99th percentile of `RmaumModel.decide` over random hazard states, and of
`utilities` alone, and the verdict on the target (the median of `decide`). A benchmark, not a
test: nothing here passes or fails.
"""
from __future__ import annotations

import argparse
import json
import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'src' / 'hrrt'))

from hrrt.rmaum import RmaumModel  # noqa: E402
from targets import TARGETS, row  # noqa: E402


def measure(fn, states, repeat: int) -> list[float]:
    """Return per-call times in microseconds."""
    out = []
    for i in range(repeat):
        state = states[i % len(states)]
        t0 = time.perf_counter_ns()
        fn(state)
        out.append((time.perf_counter_ns() - t0) / 1000.0)
    return sorted(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--n', type=int, default=20000, help='calls per measurement')
    parser.add_argument('--json', help='write the results here')
    parser.add_argument('--quick', action='store_true',
                        help='2000 calls: checks that the script runs; not a measurement')
    args = parser.parse_args()
    if args.quick:
        args.n = 2000
    rng = random.Random(0)
    rows, targets = [], []
    print(f'| environment | call | median µs | p99 µs | calls |')
    print('|---|---|---|---|---|')
    for env in ('lunar_habitat', 'household'):
        model = RmaumModel.load(ROOT / 'models' / 'rmaum' / f'{env}.json')
        names = model.knowledge.hazard_names
        states = [{n: rng.uniform(0.5, 1.0) for n in names if rng.random() < 0.4}
                  for _ in range(1000)]
        for label, fn in (('decide', model.decide), ('utilities', model.utilities)):
            measure(fn, states, 1000)  # warm up
            t = measure(fn, states, args.n)
            median, p99 = t[len(t) // 2], t[int(len(t) * 0.99)]
            rows.append({'environment': env, 'call': label, 'median_us': round(median, 2),
                         'p99_us': round(p99, 2), 'calls': args.n})
            print(f'| {env} | {label} | {median:.1f} | {p99:.1f} | {args.n} |')
            if label == 'decide':
                targets.append(row('rmaum_decision', median, f'{env}; p99 {p99:.1f} µs'))
    print()
    for r in targets:
        print(f"Target {TARGETS['rmaum_decision'].text} ({r['note']}): median "
              f"{r['measured']:.1f} µs: {r['verdict']}")
    if args.json:
        with open(args.json, 'w') as f:
            json.dump({'rows': rows, 'targets': targets, 'quick': args.quick}, f, indent=2)


if __name__ == '__main__':
    main()
