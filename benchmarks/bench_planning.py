"""Planning: the 400-task evaluation's time and throughput; pyperplan against Fast Downward.

    source scripts/env.sh && python benchmarks/bench_planning.py [--json out.json] [--quick]

1. **Table I** (`hrrt plan-table`): 8 domains × 50 seeded tasks (seed 0), each task planned on
   every hypothesis M0..MN of its domain with pyperplan (greedy best-first + hFF) and every plan
   replayed by hrrt.strips.validate. Timed around `hrrt.planreport.table1`, so the wall time
   covers what the command does: loading the models, drawing and compiling the tasks, planning
   and validating on `--jobs` worker processes, writing the Markdown, CSV and PNG. The
   planning-only wall time and the validated success of the last hypotheses are recorded too.
2. **Planners** (`hrrt plan-compare`): the last hypothesis of every domain on the same 400
   tasks with pyperplan (in-process) and Fast Downward (`up-fast-downward`, its compiled binary
   run as one subprocess per task) under the same search: greedy best-first with FF
   (gbf / fd-gbf) and A* with FF (astar / fd-astar). The ratio is Fast Downward's time over
   pyperplan's (mean and median per task, and wall time). Without Fast Downward the result says
   so and gives no ratio.

The outputs of both commands go to a temporary folder; models/plan_eval/ is not touched.
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'src' / 'hrrt'))

from hrrt.planeval import STATUSES, fast_downward_path  # noqa: E402
from hrrt.planreport import DOMAINS, compare_planners, table1  # noqa: E402
from targets import row  # noqa: E402

MODELS = ROOT / 'models' / 'hrrt'
FD_PACKAGE = 'up-fast-downward'
#: its pin and that of its one dependency, as requirements.lock.txt has them
FD_PINS = tuple(line.strip() for line in (ROOT / 'requirements.lock.txt').read_text().splitlines()
                if line.startswith((f'{FD_PACKAGE}==', 'fast-downward.translate==')))
FD_PIN = next((p.split('==')[1] for p in FD_PINS if p.startswith(FD_PACKAGE)), 'unpinned')
FD_INSTALL = (f"`make bench` (it installs the pins of requirements.lock.txt), or "
              f"`.venv/bin/pip install --no-deps {' '.join(FD_PINS)}`")
PAIRS = (('gbf', 'fd-gbf'), ('astar', 'fd-astar'))


def fast_downward() -> dict:
    """Return whether Fast Downward is installed, its version and driver, or how to install it."""
    driver = fast_downward_path()
    if driver is None:
        return {'available': False, 'why': f'{FD_PACKAGE} is not installed in this Python '
                                           f'({sys.executable})', 'install': FD_INSTALL}
    from importlib.metadata import PackageNotFoundError, version

    try:
        installed = version(FD_PACKAGE)
    except PackageNotFoundError:
        installed = 'unknown'
    info = {'available': True, 'package': f'{FD_PACKAGE}=={installed}',
            'driver': str(driver.relative_to(ROOT)) if driver.is_relative_to(ROOT) else str(driver)}
    if installed != FD_PIN:
        info['note'] = f'the pin is {FD_PIN}; install it with {FD_INSTALL}'
    return info


def bench_table1(out: Path, n: int, jobs: int) -> dict:
    t0 = time.perf_counter()
    r = table1(MODELS, out, seed=0, n=n, planner='gbf', jobs=jobs, progress=False,
               command='benchmarks/bench_planning.py')
    wall = time.perf_counter() - t0
    pairs = len(r['results'])
    tasks = len({x.task for x in r['results']})
    final = r['overall']['final']
    return {'domains': len(DOMAINS), 'tasks_per_domain': n, 'tasks': tasks,
            'hypothesis_task_pairs': pairs, 'jobs': jobs, 'planner': 'gbf (pyperplan)',
            'wall_s': round(wall, 2), 'planning_wall_s': round(r['wall'], 2),
            'pairs_per_s': round(pairs / wall, 1), 'tasks_per_s': round(tasks / wall, 1),
            'last_hypotheses_success': f"{final['success']}/{final['n']}",
            'statuses': {k: sum(1 for x in r['results'] if x.status == k) for k in STATUSES}}


def bench_planners(out: Path, n: int, jobs: int, fd: dict) -> dict:
    planners = [p for pair in PAIRS for p in pair] if fd['available'] else [a for a, _ in PAIRS]
    r = compare_planners(MODELS, out, planners=planners, seed=0, n=n, jobs=jobs,
                         progress=False, command='benchmarks/bench_planning.py')
    rows = {x['planner']: x for x in r['rows']}
    with open(out / 'results.csv', newline='', encoding='utf-8') as f:
        per_task = list(csv.DictReader(f))
    status = {(x['planner'], x['task']): x['status'] for x in per_task}
    detail = {x['planner']: x['detail'] for x in per_task if x['detail']}
    table = [{'planner': p, 'validated': f"{x['success']}/{sum(x[s] for s in STATUSES)}",
              'wall_s': round(x['wall_s'], 3), 'mean_s': round(x['mean_time_s'], 5),
              'median_s': round(x['median_time_s'], 5),
              'mean_plan_length': round(x['mean_plan_length'], 2)} for p, x in rows.items()]
    ratios = []
    for py, fdp in PAIRS:
        if fdp not in rows:
            continue
        a, b = rows[py], rows[fdp]
        tasks = [t for (p, t) in status if p == py]
        entry = {'pyperplan': py, 'fast_downward': fdp,
                 'same_status': f"{sum(status[(py, t)] == status.get((fdp, t)) for t in tasks)}"
                                f"/{len(tasks)}"}
        if b['success'] == 0:
            entry['error'] = (f'Fast Downward solved none of the tasks: '
                              f"{detail.get(fdp, 'no detail')}")
        else:
            entry.update(mean_ratio=round(b['mean_time_s'] / a['mean_time_s'], 1),
                         median_ratio=round(b['median_time_s'] / a['median_time_s'], 1),
                         wall_ratio=round(b['wall_s'] / a['wall_s'], 1))
        ratios.append(entry)
    return {'tasks': len({t for (_, t) in status}), 'jobs': jobs, 'planners': table,
            'ratios': ratios}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--json', help='write the results here')
    parser.add_argument('--jobs', type=int, default=2,
                        help='worker processes (default 2, as `hrrt plan-table`)')
    parser.add_argument('--quick', action='store_true',
                        help='3 tasks per domain (Table I) and 1 (planners): checks that it '
                             'runs; not a measurement')
    args = parser.parse_args()
    n_table, n_compare = (3, 1) if args.quick else (50, 50)
    fd = fast_downward()
    with tempfile.TemporaryDirectory(prefix='bench-planning-') as tmp:
        print('Table I ...', file=sys.stderr, flush=True)
        t1 = bench_table1(Path(tmp, 'table1'), n_table, args.jobs)
        print('planners ...', file=sys.stderr, flush=True)
        planners = bench_planners(Path(tmp, 'planners'), n_compare, args.jobs, fd)
    full = t1['tasks'] == 400
    result = {'quick': args.quick, 'cpus': os.cpu_count(), 'table1': t1,
              'fast_downward': fd, 'planners': planners,
              'targets': [row('plan_eval_400', t1['wall_s'] if full else None,
                              f"{t1['hypothesis_task_pairs']} (hypothesis, task) pairs, "
                              f"{args.jobs} worker processes" if full else
                              f"quick run: {t1['tasks']} tasks, not the 400")]}
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(result, f, indent=2)


if __name__ == '__main__':
    main()
