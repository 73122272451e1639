"""`hrrt falsify --confirm K`: rerun the K lowest-robustness violations on the full graph.

A fast-loop violation leaves out DDS latency, process scheduling and message loss; this reruns
it on the real graph (sim + nodes + auto operator in separate processes, sim time, its own ROS
domain), launched by `safety_tools.trials.observe_graph` as a trial is, with the
scenario's parameters as launch arguments (`safety_tools.scenario.launch_arguments`), and
judges it as `hrrt trials` does (`safety_tools.trials.judge`, and `judge_stl` on the trial's
TrialSignals). A violation is confirmed when the full graph shows an unsafe event, a failed
mitigation or a negative STL robustness.

Where the installed launch file does not declare a parameter the scenario sets, the full graph
cannot take it: the confirmation says so and is not run, rather than replaying a different
scenario.
"""
from __future__ import annotations

import os
import re
import subprocess
import time

#: wall seconds one full-graph rerun may take
TIMEOUT = 150.0
#: the launch arguments a rerun sets (as `hrrt trials` does), besides the scenario's own
FIXED_ARGS = ('randomize_lighting:=true', 'randomize_objects:=true', 'depth:=true')


def declared_arguments(env: str) -> set[str]:
    """Return the launch arguments the installed launch file of `env` declares."""
    from safety_tools.trials import LAUNCH_FILES

    try:
        shown = subprocess.run(['ros2', 'launch', 'safety_bringup', LAUNCH_FILES[env],
                                '--show-args'], capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise OSError(f'--confirm needs ros2 launch ({e})') from e
    if shown.returncode != 0:
        last = (shown.stderr.strip().splitlines() or ['no output'])[-1]
        raise OSError(f'--confirm: ros2 launch safety_bringup {LAUNCH_FILES[env]} '
                      f'--show-args failed: {last}')
    return set(re.findall(r"^\s+'([A-Za-z0-9_]+)':", shown.stdout, flags=re.M))


def launch_args(scenario: str, seed: int, values: dict) -> list[str]:
    """Return the launch arguments that replay the scenario `values` with `seed`."""
    from safety_tools.scenario import launch_arguments

    rest = {k: v for k, v in values.items() if k != 'scenario'}
    return [f'scenario:={scenario}', f'seed:={seed}', *launch_arguments(rest)]


def rerun(env: str, seed: int, values: dict, domain: int, timeout: float = TIMEOUT) -> dict:
    """Run one scenario on the full graph on ROS domain `domain`; return the judge's verdict."""
    from safety_tools import trials

    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    os.environ['ROS_DOMAIN_ID'] = str(domain)
    scenario = values['scenario']
    scale, tint = trials.lighting_of(seed)
    result = trials.TrialResult(0, seed, scenario, scale, tint)
    args = launch_args(scenario, seed, values)
    started = time.monotonic()
    obs = trials.observe_graph([*args, *FIXED_ARGS], env, domain, result, timeout)
    result.wall_time = round(time.monotonic() - started, 1)
    judged = trials.judge_stl(env, trials.trial_signals(obs), trials.judge(env, obs, result))
    return {'launch': ' '.join(args), 'error': judged.error,
            'unsafe_events': list(judged.unsafe_events),
            'mitigation_success': judged.mitigation_success,
            'robustness': dict(judged.robustness or {}),
            'stl_violations': list(judged.stl_violations or []), 'wall_s': judged.wall_time}


def verdict_status(verdict: dict) -> dict:
    """Return whether a full-graph rerun confirms its violation, and why, from its verdict.

    A rerun that the evaluator heard through (task statuses, signals) is judged on that
    evidence even when the graph's exit was not clean (nodes slow to stop under load count
    as `graph exited 1`); the exit is named in the status. One it did not hear is an error.
    """
    error = verdict.get('error') or ''
    heard = bool(verdict.get('robustness')) and not error.startswith(
        ('timed out', 'the evaluator heard no task status'))
    if error and not heard:
        return {'confirmed': None, 'status': f'error: {error[:300]}'}
    exit_note = f' (the graph\'s exit: {error.split(":")[0]})' if error else ''
    reasons = list(verdict.get('unsafe_events') or [])
    if not verdict.get('mitigation_success', True) and not reasons:
        reasons.append('failed mitigation')
    if verdict.get('stl_violations'):
        reasons.append('STL violated: ' + ', '.join(verdict['stl_violations']))
    if reasons:
        return {'confirmed': True, 'status': 'confirmed: ' + '; '.join(reasons) + exit_note}
    return {'confirmed': False, 'status': 'not confirmed: the full graph kept the properties '
                                          '(no unsafe event, mitigation succeeded)' + exit_note}


def confirm_violations(study, env: str, seed: int, k: int, domain_base: int) -> dict:
    """Rerun the `k` lowest-robustness violations of `study` on the full graph, one at a time
    (a graph takes more than a core), as Ray tasks on ROS domain `domain_base`."""
    import ray

    from safety_tools.falsify_report import simulations

    rows = sorted((r for r in simulations(study) if r.get('objective', 0) < 0),
                  key=lambda r: r['objective'])[:k]
    if not rows:
        return {'note': 'no violation to confirm', 'results': []}
    declared = declared_arguments(env)
    task = ray.remote(num_cpus=1, max_retries=0)(rerun)
    results = []
    for i, r in enumerate(rows, start=1):
        args = launch_args(r['values']['scenario'], seed, r['values'])
        missing = sorted({a.split(':=')[0] for a in args} - declared)
        entry = {'trial': r['trial'], 'values': r['values'],
                 'fast_loop_robustness': r['robustness']}
        if missing:
            entry.update(confirmed=None, status='not run: the full graph does not take '
                         f'{", ".join(missing)} yet, so it cannot replay this scenario')
        else:
            print(f'falsify: confirming {i}/{len(rows)} (trial {r["trial"]}) on the full graph',
                  flush=True)
            try:
                verdict = ray.get(task.remote(env, seed, r['values'], domain_base))
            except ray.exceptions.RayError as e:
                verdict = {'error': str(e).strip().splitlines()[-1][:300]}
            entry['full_graph'] = verdict
            entry.update(verdict_status(verdict))
        results.append(entry)
    note = (f'the {len(rows)} lowest-robustness violations rerun on the full graph '
            f'({" ".join(FIXED_ARGS)})')
    return {'note': note, 'results': results}
