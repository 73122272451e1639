"""Run every benchmark and write benchmarks/results/results.{json,md} with the machine described.

    make bench        (or: source scripts/env.sh && python benchmarks/run_all.py)

Benchmarks measure; nothing here passes or fails. Each figure comes from this run.
"""
from __future__ import annotations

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


def machine() -> dict:
    cpu = ''
    try:
        cpu = next(line.split(':', 1)[1].strip() for line in open('/proc/cpuinfo')
                   if line.startswith('model name'))
    except (OSError, StopIteration):
        pass
    import mujoco
    import numpy
    import sklearn
    return {'date': datetime.date.today().isoformat(), 'platform': platform.platform(),
            'cpu': cpu, 'cores': os.cpu_count(), 'python': platform.python_version(),
            'numpy': numpy.__version__, 'mujoco': mujoco.__version__,
            'sklearn': sklearn.__version__}


def run_json(script: str, *extra: str) -> dict:
    with tempfile.NamedTemporaryFile(suffix='.json') as f:
        subprocess.run([sys.executable, str(HERE / script), '--json', f.name, *extra],
                       check=True, stdout=subprocess.DEVNULL)
        return json.loads(Path(f.name).read_text())


def run_text(script: str, *extra: str) -> str:
    return subprocess.run([sys.executable, str(HERE / script), *extra], check=True,
                          capture_output=True, text=True).stdout


def main() -> None:
    OUT.mkdir(exist_ok=True)
    results = {'machine': machine()}
    print('RMAUM decisions ...', file=sys.stderr)
    results['rmaum_table'] = run_text('bench_rmaum.py')
    print('simulator and blob detector ...', file=sys.stderr)
    results['sim_and_detector'] = run_json('bench_sim_detector.py')
    print('end-to-end latency (launches the graph 3 times) ...', file=sys.stderr)
    results['latency'] = run_json('bench_latency.py', '--runs', '3')
    if (HERE / 'bench_hrrt2.py').exists():
        print('HRRT2 scaling ...', file=sys.stderr)
        results['hrrt2_table'] = run_text('bench_hrrt2.py')
    (OUT / 'results.json').write_text(json.dumps(results, indent=2) + '\n')
    m = results['machine']
    lines = ['# Benchmark results', '',
             f"{m['date']}, {m['cpu']} ({m['cores']} cores), {m['platform']}, Python "
             f"{m['python']}, numpy {m['numpy']}, MuJoCo {m['mujoco']}, sklearn {m['sklearn']}.",
             'Regenerate with `make bench`.', '', '## RMAUM decision time', '',
             results['rmaum_table'].strip(), '', '## End-to-end latency over DDS (wall clock)',
             '', '| path | n | p50 ms | p99 ms | max ms |', '|---|---|---|---|---|']
    for key in ('frame_to_hazards', 'frame_to_decision', 'frame_to_motion_change'):
        r = results['latency'][key]
        lines.append(f"| {key.replace('_', ' ')} | {r['n']} | {r.get('p50_ms', '')} | "
                     f"{r.get('p99_ms', '')} | {r.get('max_ms', '')} |")
    lines += ['', f"Target frame to decision p99 ≤ 50 ms: {results['latency'].get('verdict')}.",
              '', '## Simulator and blob detector', '']
    sd = results['sim_and_detector']
    lines += [f"- Real-time factor, physics only: {sd['sim_real_time_factor_physics_only']}×",
              f"- Real-time factor with the 320×240 camera at 10 Hz: "
              f"{sd['sim_real_time_factor_camera_10hz_320x240']}×"]
    lines += [f"- Blob detector at {d['image']}: median {d['median_ms']} ms, p99 {d['p99_ms']} ms"
              f" ({d['rate_hz']} Hz)" for d in sd['blob_detector']]
    if 'hrrt2_table' in results:
        lines += ['', '## HRRT2 enumeration scaling', '', results['hrrt2_table'].strip()]
    (OUT / 'results.md').write_text('\n'.join(lines) + '\n')
    print((OUT / 'results.md').read_text())


if __name__ == '__main__':
    main()
