"""Run every benchmark and write benchmarks/results/results.{json,md} with the machine described.

    make bench        (or: source scripts/env.sh && python benchmarks/run_all.py)
    python benchmarks/run_all.py --quick --out /tmp/bench   # does it run? (measures nothing)

Benchmarks measure; nothing here passes or fails on a number. Each figure comes from this run.
Every target gets a row with the target, the measured value and "met" or "missed by
X (Y %)" (benchmarks/targets.py). A benchmark script that crashes is recorded with its error,
the others still run, and the exit status is then 1.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE / 'results'
sys.path.insert(0, str(HERE))

from targets import number, row  # noqa: E402


def version(module: str) -> str:
    from importlib.metadata import PackageNotFoundError
    from importlib.metadata import version as dist_version

    try:
        return dist_version(module)
    except PackageNotFoundError:
        return 'not installed'


def machine() -> dict:
    cpu = ''
    try:
        cpu = next(line.split(':', 1)[1].strip() for line in open('/proc/cpuinfo')
                   if line.startswith('model name'))
    except (OSError, StopIteration):
        pass
    import cv2
    import mujoco
    import numpy
    import sklearn
    return {'date': datetime.date.today().isoformat(), 'platform': platform.platform(),
            'cpu': cpu, 'cores': os.cpu_count(), 'python': platform.python_version(),
            'numpy': numpy.__version__, 'mujoco': mujoco.__version__,
            'sklearn': sklearn.__version__, 'opencv': cv2.__version__,
            'pyperplan': version('pyperplan'), 'up_fast_downward': version('up-fast-downward'),
            'rmw': os.environ.get('RMW_IMPLEMENTATION', ''),
            'load_average_at_start': [round(x, 2) for x in os.getloadavg()]}


def run_json(script: str, *extra: str) -> dict:
    with tempfile.NamedTemporaryFile(suffix='.json') as f:
        proc = subprocess.run([sys.executable, str(HERE / script), '--json', f.name, *extra],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if proc.returncode:
            return {'error': f'{script} exited {proc.returncode}: '
                             + ' | '.join(proc.stderr.strip().splitlines()[-3:])}
        return json.loads(Path(f.name).read_text())


def run_text(script: str, *extra: str) -> str | dict:
    proc = subprocess.run([sys.executable, str(HERE / script), *extra], capture_output=True,
                          text=True)
    if proc.returncode:
        return {'error': f'{script} exited {proc.returncode}: '
                         + ' | '.join(proc.stderr.strip().splitlines()[-3:])}
    return proc.stdout


def failed(result) -> str | None:
    return result.get('error') if isinstance(result, dict) else None


def fmt(x) -> str:
    return '' if x is None else number(x)


def markdown(results: dict) -> list[str]:
    m = results['machine']
    lines = ['# Benchmark results', '']
    if results['quick']:
        lines += ['**Quick run (`--quick`): reduced sizes to check that the scripts run. These '
                  'are not results.**', '']
    lines += [f"{m['date']}, {m['cpu']} ({m['cores']} cores), {m['platform']}, Python "
              f"{m['python']}, numpy {m['numpy']}, MuJoCo {m['mujoco']}, OpenCV {m['opencv']}, "
              f"sklearn {m['sklearn']}, pyperplan {m['pyperplan']}, up-fast-downward "
              f"{m['up_fast_downward']}, {m['rmw']}. Load average (1, 5, 15 min) at the start "
              f"{m['load_average_at_start']}, at the end {m['load_average_at_end']}.",
              'Regenerate with `make bench`.', '', '## Targets', '',
              '| what | target | measured | verdict |', '|---|---|---|---|']
    for t in results['targets']:
        measured = f"{fmt(t['measured'])} {t['unit']}" if t['measured'] is not None else '—'
        note = f" ({t['note']})" if t['note'] else ''
        lines.append(f"| {t['what']}{note} | {t['target']} | {measured} | {t['verdict']} |")

    def verdicts(key: str) -> list[str]:
        return [f"Target {t['what']} {t['target']}: "
                + (f"{fmt(t['measured'])} {t['unit']}, " if t['measured'] is not None else '')
                + f"**{t['verdict']}**" + (f" ({t['note']})" if t['note'] else '') + '.'
                for t in results['targets'] if t['key'] == key]

    lat = results['latency']
    lines += ['', '## End-to-end latency over DDS, separate processes', '']
    if failed(lat):
        lines.append(f'Failed: {failed(lat)}')
    else:
        lines += [f"{lat['runs']} run(s) of the lunar demo graph, {lat['seconds_per_run']:g} s "
                  f"each; times from the {lat['clock']}.", '',
                  '| path | n | p50 ms | p99 ms | max ms |', '|---|---|---|---|---|']
        for key in ('frame_to_hazards', 'frame_to_decision', 'frame_to_motion_change'):
            r = lat[key]
            lines.append(f"| {key.replace('_', ' ')} | {r['n']} | {r.get('p50_ms', '')} | "
                         f"{r.get('p99_ms', '')} | {r.get('max_ms', '')} |")
        lines += [''] + verdicts('frame_to_decision_p99')

    sd = results['sim_and_detector']
    lines += ['', '## Detector frame rate (hazard_detector core, one frame with the astronaut)',
              '']
    if failed(sd):
        lines.append(f'Failed: {failed(sd)}')
    else:
        lines += [f"OpenCV {sd['opencv']} with {sd['opencv_threads']} threads.", '',
                  '| detector | image | network input | median ms | p99 ms | rate at median Hz | '
                  'sustained Hz | found on the last frame |', '|---|---|---|---|---|---|---|---|']
        for d in sd['detectors']:
            if 'error' in d:
                lines.append(f"| {d['detector']} | {d['image']} | | | | | | failed: "
                             f"{d['error']} |")
                continue
            lines.append(f"| {d['detector']} | {d['image']} | {d.get('network_input', '')} | "
                         f"{d['median_ms']} | {d['p99_ms']} | {d['rate_hz']} | "
                         f"{d['sustained_hz']} | {', '.join(d['found']) or 'nothing'} |")
        lines += [''] + verdicts('fused_detector_rate')
        lines += ['', '## Simulator real-time factor', '',
                  f"Sim seconds per wall second, physics only and with the scene's cameras at "
                  f"{sd['sim_camera']} (household: the head and the room camera).", '',
                  '| scene | physics only | with the cameras |',
                  '|---|---|---|']
        lines += [f"| {scene} | {v['physics_only']}× | {v['with_cameras']}× |"
                  for scene, v in sd['sim_real_time_factor'].items()]
        lines += [''] + verdicts('sim_real_time_factor')

    nd = results['node_depth']
    lines += ['', "## The detector node's whole assessment with depth", '']
    if failed(nd):
        lines.append(f'Failed: {failed(nd)}')
    else:
        lines += [f"`benchmarks/bench_node_depth.py`: detect-eval renders (seed {nd['seed']}, "
                  'random looks, lighting 0.0-2.0x), one frame at a time through the node\'s own '
                  'parts: YOLO, the colour core, the second view, the depth worker, the join.', '',
                  '| robot | image | depth cameras | frames | median ms | p95 ms | depth median ms '
                  '| depth p95 ms | sustained Hz |', '|---|---|---|---|---|---|---|---|---|']
        lines += [f"| {r['robot']} | {r['image']} | {', '.join(r['depth_cameras'])} | "
                  f"{r['frames']} | {r['node_median_ms']} | {r['node_p95_ms']} | "
                  f"{r['depth_median_ms']} | {r['depth_p95_ms']} | {r['sustained_hz']} |"
                  for r in nd['rows']]
        lines += [''] + verdicts('node_depth_rate')

    rm = results['rmaum']
    lines += ['', '## RMAUM decision time', '']
    if failed(rm):
        lines.append(f'Failed: {failed(rm)}')
    else:
        lines += ['| environment | call | median µs | p99 µs | calls |', '|---|---|---|---|---|']
        lines += [f"| {r['environment']} | {r['call']} | {r['median_us']} | {r['p99_us']} | "
                  f"{r['calls']} |" for r in rm['rows']]
        lines += [''] + verdicts('rmaum_decision')

    pl = results['planning']
    lines += ['', '## Planning', '']
    if failed(pl):
        lines.append(f'Failed: {failed(pl)}')
    else:
        t1 = pl['table1']
        lines += [f"Table I evaluation (`hrrt plan-table`): {t1['tasks']} tasks ({t1['domains']} "
                  f"domains × {t1['tasks_per_domain']}), {t1['hypothesis_task_pairs']} "
                  f"(hypothesis, task) pairs with {t1['planner']} on {t1['jobs']} worker "
                  f"processes: {t1['wall_s']} s for the whole command ({t1['planning_wall_s']} s "
                  f"of it planning and validating), {t1['pairs_per_s']} pairs/s, "
                  f"{t1['tasks_per_s']} tasks/s; last hypotheses "
                  f"{t1['last_hypotheses_success']} validated.", ''] + verdicts('plan_eval_400')
        tw, pe = pl.get('table1_world'), pl.get('plan_eval')
        if tw:
            lines += ['', f"Table I in the world (`hrrt plan-table --models {tw['runs']} --world "
                          f"...`): {tw['tasks']} tasks, {tw['hypothesis_task_pairs']} pairs, "
                          f"every plan also replayed in its world: {tw['wall_s']} s for the "
                          f"whole command, {tw.get('cpu_s')} s of CPU with its workers "
                          f"({tw['planning_wall_s']} s planning, "
                          f"{tw['world_replay_wall_s']} s world replay); in the world M0 "
                          f"{tw['m0_world']}, last hypotheses {tw['last_world']} (under "
                          f"themselves {tw['last_under_hypothesis']}).", '']
            lines += verdicts('plan_table_world_400')
        if pe:
            st = ', '.join(f'{k} {v}' for k, v in pe['statuses'].items())
            lines += ['', f"plan-eval (`hrrt plan-eval --hypothesis`): {pe['hypotheses']} door "
                          f"hypotheses (ADL among them) × {pe['tasks']} problems (seed "
                          f"{pe['seed']}) = {pe['pairs']} pairs, {pe['accounted']} accounted "
                          f"({st}); planners {pe['planners']}; {pe['wall_s']} s, "
                          f"{pe.get('cpu_s')} s of CPU with its workers and planners.", '']
            lines += verdicts('plan_eval_adl_300')
        fd, pc = pl['fast_downward'], pl['planners']
        lines += ['', f"### pyperplan against Fast Downward ({pc['tasks']} tasks, the last "
                      f"hypothesis of each domain, {pc['jobs']} worker processes)", '']
        if not fd['available']:
            lines += [f"Fast Downward is not available here: {fd['why']}. No ratio is given. "
                      f"Install it with {fd['install']}.", '']
        else:
            lines += [f"Fast Downward: {fd['package']} ({fd['driver']}), its compiled binary run "
                      'as one subprocess per task; pyperplan runs in-process.', '']
        lines += ['| planner | validated | wall s | mean s per task | median s | mean plan '
                  'length |', '|---|---|---|---|---|---|']
        lines += [f"| {p['planner']} | {p['validated']} | {p['wall_s']} | {p['mean_s']} | "
                  f"{p['median_s']} | {p['mean_plan_length']} |" for p in pc['planners']]
        if pc['ratios']:
            lines += ['', '| Fast Downward / pyperplan | same status | mean time ratio | '
                          'median time ratio | wall time ratio |', '|---|---|---|---|---|']
            for r in pc['ratios']:
                if 'error' in r:
                    lines.append(f"| {r['fast_downward']} / {r['pyperplan']} | "
                                 f"{r['same_status']} | {r['error']} | | |")
                else:
                    lines.append(f"| {r['fast_downward']} / {r['pyperplan']} | "
                                 f"{r['same_status']} | {r['mean_ratio']}× | "
                                 f"{r['median_ratio']}× | {r['wall_ratio']}× |")

    for source, robot, scene, key in (
            ('protective_stop', 'iMETRO', 'lunar scene', 'protective_stop_max'),
            ('protective_stop_valkyrie', 'Valkyrie', 'household',
             'protective_stop_max_valkyrie')):
        ps = results.get(source, {'error': 'not run'})
        lines += ['', f'## Protective stop ({robot}, in the loop)', '']
        if failed(ps):
            lines.append(f'Failed: {failed(ps)}')
            continue
        lines += [f"`benchmarks/bench_protective_stop.py --robot {ps.get('robot', 'imetro')}` "
                  f"(seed {ps['seed']}): the executor drives the {scene}'s physics tick by "
                  'tick; from stale decisions or a FAULT decision to the end effector below '
                  f"0.01 m/s until the task resumes, in sim time; {ps['over_300_ms']} of "
                  f"{ps['rows'][0]['n']} stops over 300 ms.", '',
                  '| control loop | stops | p50 ms | p99 ms | max ms |', '|---|---|---|---|---|']
        lines += [f"| {r['loop']} | {r['n']} | {r['p50_ms']} | {r['p99_ms']} | {r['max_ms']} |"
                  for r in ps['rows']]
        lines += [''] + verdicts(key)

    hr = results['hrrt2_table']
    lines += ['', '## HRRT2 enumeration scaling', '']
    lines.append(f'Failed: {failed(hr)}' if failed(hr) else hr.strip())
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--out', type=Path, default=None,
                        help='folder of results.{json,md} (default benchmarks/results; with '
                             '--quick a temporary folder)')
    parser.add_argument('--quick', action='store_true',
                        help='every benchmark at reduced size: checks that they run; the '
                             'results say they are not results')
    parser.add_argument('--domain', type=int, default=90,
                        help='first ROS_DOMAIN_ID of the latency runs (run i uses domain + i)')
    args = parser.parse_args()
    out = args.out or (Path(tempfile.mkdtemp(prefix='bench-quick-')) if args.quick else OUT)
    if args.quick and out.resolve() == OUT.resolve():
        parser.error(f'--quick does not write {OUT}: give another --out')
    out.mkdir(parents=True, exist_ok=True)
    quick = ['--quick'] if args.quick else []
    results = {'machine': machine(), 'quick': args.quick}
    print('RMAUM decisions ...', file=sys.stderr, flush=True)
    results['rmaum'] = run_json('bench_rmaum.py', *quick)
    print('simulator and detectors (blob, YOLO, fused) ...', file=sys.stderr, flush=True)
    results['sim_and_detector'] = run_json('bench_sim_detector.py', *quick)
    print("the detector node's whole assessment with depth ...", file=sys.stderr, flush=True)
    results['node_depth'] = run_json('bench_node_depth.py', *quick)
    print('end-to-end latency (launches the graph) ...', file=sys.stderr, flush=True)
    results['latency'] = run_json('bench_latency.py', '--runs', '3', '--domain',
                                  str(args.domain), *quick)
    print('planning (Table I; pyperplan against Fast Downward) ...', file=sys.stderr, flush=True)
    results['planning'] = run_json('bench_planning.py', *quick)
    print('protective stops in the loop ...', file=sys.stderr, flush=True)
    results['protective_stop'] = run_json('bench_protective_stop.py', *quick)
    results['protective_stop_valkyrie'] = run_json('bench_protective_stop.py', '--robot',
                                                   'valkyrie', *quick)
    print('HRRT2 scaling ...', file=sys.stderr, flush=True)
    results['hrrt2_table'] = run_text('bench_hrrt2.py', *quick)
    results['machine']['load_average_at_end'] = [round(x, 2) for x in os.getloadavg()]
    sources = {'frame_to_decision_p99': 'latency', 'fused_detector_rate': 'sim_and_detector',
               'sim_real_time_factor': 'sim_and_detector', 'node_depth_rate': 'node_depth',
               'rmaum_decision': 'rmaum', 'plan_eval_400': 'planning',
               'plan_table_world_400': 'planning', 'plan_eval_adl_300': 'planning',
               'protective_stop_max': 'protective_stop',
               'protective_stop_max_valkyrie': 'protective_stop_valkyrie'}
    targets = []
    for key, source in sources.items():
        got = [t for t in results[source].get('targets', []) if t['key'] == key]
        targets += got or [row(key, None, f"the {source} benchmark failed")]
    results['targets'] = targets
    (out / 'results.json').write_text(json.dumps(results, indent=2) + '\n')
    (out / 'results.md').write_text('\n'.join(markdown(results)) + '\n')
    print((out / 'results.md').read_text())
    print(f'wrote {out}/results.json and results.md', file=sys.stderr)
    crashed = [k for k in ('rmaum', 'sim_and_detector', 'node_depth', 'latency', 'planning',
                           'protective_stop', 'protective_stop_valkyrie', 'hrrt2_table')
               if failed(results[k])]
    if crashed:
        print(f"benchmarks that crashed: {', '.join(crashed)}", file=sys.stderr)
    return 1 if crashed else 0


if __name__ == '__main__':
    sys.exit(main())
