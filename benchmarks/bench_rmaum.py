"""Benchmark one RMAUM decision (features, dot product, softmax, explanation), per environment.

    python benchmarks/bench_rmaum.py [--n 20000]

Prints the median and 99th percentile of `RmaumModel.decide` over random hazard states, and of
`utilities` alone. A benchmark, not a test: nothing here passes or fails.
"""
from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'src' / 'hrrt'))

from hrrt.rmaum import RmaumModel  # noqa: E402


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
    args = parser.parse_args()
    rng = random.Random(0)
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
            print(f'| {env} | {label} | {t[len(t) // 2]:.1f} | {t[int(len(t) * 0.99)]:.1f} '
                  f'| {args.n} |')


if __name__ == '__main__':
    main()
