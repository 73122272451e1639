"""Planning: Table I's time, under the hypotheses and in the worlds; plan-eval; the planners.

    source scripts/env.sh && python benchmarks/bench_planning.py [--json out.json] [--quick]

1. **Table I** (`hrrt plan-table`): 8 domains × 50 seeded tasks (seed 0), each task planned on
   every hypothesis M0..MN of its domain with pyperplan (greedy best-first + hFF) and every plan
   replayed by hrrt.strips.validate. Timed around `hrrt.planreport.table1`, so the wall time
   covers what the command does: loading the models, drawing and compiling the tasks, planning
   and validating on `--jobs` worker processes, writing the Markdown, CSV and PNG. The
   planning-only wall time and the validated success of the last hypotheses are recorded too.
2. **Table I in the world** (`hrrt plan-table --models models/plan_eval/world_blue --world
   'models/hrrt/{domain}/world.pddl'`): the recorded runs of the world blue team, M0..MN of
   every domain on the same 400 tasks, every plan validated under its hypothesis and replayed
   in the domain's reference world (unified-planning's sequential simulator). Timed around
   `hrrt.planreport.table1` as a whole; the world replay's wall time and the world success of
   M0 and the last hypotheses are recorded too.
3. **plan-eval with ADL** (`hrrt plan-eval --hypothesis ...`): the six hypotheses of the `door`
   fixture (`src/hrrt/test/data/plan_eval/hyps`; model4 has a negative precondition, model5
   `or`, `=` and `when`, so Fast Downward plans them) on 50 seeded problems (seed 4000: rooms,
   start, goal), 300 pairs. Timed around `hrrt.planreport.plan_eval`; the statuses must add
   up to the 300 pairs, and the result says whether they do.
4. **Planners** (`hrrt plan-compare`): the last hypothesis of every domain on the same 400
   tasks with pyperplan (in-process) and Fast Downward (`up-fast-downward`, its compiled binary
   run as one subprocess per task) under the same search: greedy best-first with FF
   (gbf / fd-gbf) and A* with FF (astar / fd-astar). The ratio is Fast Downward's time over
   pyperplan's (mean and median per task, and wall time). Without Fast Downward the result says
   so and gives no ratio.

The outputs of every command go to a temporary folder; models/plan_eval/ is not touched.
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import random
import resource
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'src' / 'hrrt'))

from hrrt.planeval import STATUSES, fast_downward_path  # noqa: E402
from hrrt.planreport import DOMAINS, compare_planners, plan_eval, table1  # noqa: E402
from targets import row  # noqa: E402

MODELS = ROOT / 'models' / 'hrrt'
WORLD_RUNS = ROOT / 'models' / 'plan_eval' / 'world_blue'
WORLDS = str(MODELS / '{domain}' / 'world.pddl')
DOOR_HYPS = ROOT / 'src' / 'hrrt' / 'test' / 'data' / 'plan_eval' / 'hyps'
#: seed of the door problems of the plan-eval benchmark
DOOR_SEED = 4000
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


def cpu_seconds() -> float:
    """Return the CPU time of this process and of its waited-for children (workers, planners)."""
    me = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def bench_table1_world(out: Path, n: int, jobs: int) -> dict:
    c0 = cpu_seconds()
    t0 = time.perf_counter()
    r = table1(WORLD_RUNS, out, seed=0, n=n, planner='gbf', jobs=jobs, progress=False,
               command='benchmarks/bench_planning.py', world=WORLDS)
    wall = time.perf_counter() - t0
    cpu = cpu_seconds() - c0
    o = r['overall']
    return {'runs': str(WORLD_RUNS.relative_to(ROOT)),
            'tasks': len({x.task for x in r['results']}),
            'hypothesis_task_pairs': len(r['results']), 'jobs': jobs,
            'wall_s': round(wall, 2), 'cpu_s': round(cpu, 2),
            'planning_wall_s': round(r['wall'], 2),
            'world_replay_wall_s': round(r['world_wall'], 2),
            'm0_world': f"{o['M0']['world_success']}/{o['M0']['n']}",
            'last_under_hypothesis': f"{o['final']['success']}/{o['final']['n']}",
            'last_world': f"{o['final']['world_success']}/{o['final']['n']}"}


def door_problems(folder: Path, n: int, seed: int = DOOR_SEED) -> list[Path]:
    """Write ``n`` seeded problems of the fixture's `door` domain into ``folder``."""
    rng = random.Random(seed)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in range(n):
        rooms = [f'r{j}' for j in range(rng.randint(2, 5))]
        start, goal = rng.sample(rooms, 2)
        door = rng.choice(['(closed)', '(open)'])
        extra = rng.choice(['(closed)', '(open)', '(alarm)', ''])
        path = folder / f'door{i:02d}.pddl'
        path.write_text(f"(define (problem door{i:02d}) (:domain door)\n"
                        f"  (:objects {' '.join(rooms)} - room)\n"
                        f"  (:init (at {start}) {door})\n"
                        f"  (:goal (and (at {goal}) {extra})))\n", encoding='utf-8')
        paths.append(path)
    return paths


def bench_plan_eval(out: Path, n: int, jobs: int) -> dict:
    hyps = sorted(DOOR_HYPS.glob('model*.pddl'))
    door_problems(out / 'problems', n)
    c0 = cpu_seconds()
    t0 = time.perf_counter()
    r = plan_eval(hypotheses=hyps, task_specs=[str(out / 'problems')], out=out / 'scores',
                  jobs=jobs, progress=False, command='benchmarks/bench_planning.py')
    wall = time.perf_counter() - t0
    cpu = cpu_seconds() - c0
    planners: dict[str, int] = {}
    for x in r['results']:
        p = x.extra.get('planner', '') or 'none'
        planners[p] = planners.get(p, 0) + 1
    return {'hypotheses': r['hypotheses'], 'tasks': r['tasks'], 'pairs': r['pairs'],
            'expected_pairs': len(hyps) * n, 'accounted': sum(r['tally'].values()),
            'every_pair_accounted': sum(r['tally'].values()) == r['pairs'] == len(hyps) * n,
            'statuses': r['tally'], 'planners': planners, 'seed': DOOR_SEED, 'jobs': jobs,
            'parse_errors': sorted({f'{x.hypothesis}: {x.detail}' for x in r['results']
                                    if x.status == 'parse_error'}),
            'wall_s': round(wall, 2), 'cpu_s': round(cpu, 2),
            'planning_wall_s': round(r['wall'], 2)}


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
                        help='3 tasks per domain (Table I, both), 3 door problems (plan-eval) '
                             'and 1 task per domain (planners): checks that it runs; not a '
                             'measurement')
    args = parser.parse_args()
    n_table, n_compare, n_eval = (3, 1, 3) if args.quick else (50, 50, 50)
    fd = fast_downward()
    with tempfile.TemporaryDirectory(prefix='bench-planning-') as tmp:
        print('Table I ...', file=sys.stderr, flush=True)
        t1 = bench_table1(Path(tmp, 'table1'), n_table, args.jobs)
        print('Table I in the world ...', file=sys.stderr, flush=True)
        tw = bench_table1_world(Path(tmp, 'table1_world'), n_table, args.jobs)
        print('plan-eval, 6 hypotheses with ADL ...', file=sys.stderr, flush=True)
        pe = bench_plan_eval(Path(tmp, 'plan_eval'), n_eval, args.jobs)
        print('planners ...', file=sys.stderr, flush=True)
        planners = bench_planners(Path(tmp, 'planners'), n_compare, args.jobs, fd)
    full = t1['tasks'] == 400
    result = {'quick': args.quick, 'cpus': os.cpu_count(),
              'load_average_at_end': [round(x, 2) for x in os.getloadavg()], 'table1': t1,
              'table1_world': tw, 'plan_eval': pe,
              'fast_downward': fd, 'planners': planners,
              'targets': [row('plan_eval_400', t1['wall_s'] if full else None,
                              f"{t1['hypothesis_task_pairs']} (hypothesis, task) pairs, "
                              f"{args.jobs} worker processes" if full else
                              f"quick run: {t1['tasks']} tasks, not the 400"),
                          row('plan_table_world_400', tw['wall_s'] if tw['tasks'] == 400 else None,
                              f"{tw['hypothesis_task_pairs']} pairs, world replay "
                              f"{tw['world_replay_wall_s']} s" if tw['tasks'] == 400 else
                              f"quick run: {tw['tasks']} tasks, not the 400"),
                          row('plan_eval_adl_300', pe['wall_s'] if pe['pairs'] == 300
                              and pe['every_pair_accounted'] else None,
                              f"{pe['pairs']} pairs, {pe['accounted']} accounted"
                              if pe['pairs'] == 300 else
                              f"quick run: {pe['pairs']} pairs, not the 300")]}
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(result, f, indent=2)


if __name__ == '__main__':
    main()
