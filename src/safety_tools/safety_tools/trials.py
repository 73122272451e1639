"""Randomised headless trials of the full graph: `hrrt trials` / `python -m safety_tools trials`.

Each trial launches the real graph (sim + four nodes + auto operator, separate processes) with
a seeded scenario and lighting, on its own ROS domain, and listens like an evaluator: the
simulator's ground truth (which the graph never reads), the decisions, the executor's states
and the end effector's pose. A trial is judged by:

* mitigation success: the mitigation the single-hazard policy generalisation prescribes for
  the hazards that really occurred (hrrt.rmaum.label_for) was decided and executed (the
  executor reached that mitigation's end state); a trial without hazards succeeds when nothing
  was mitigated and the task completed;
* task completion: the executor reached `done`;
* unsafe events: the end effector faster than 0.25 m/s (ISO 10218 reduced speed) while a person
  was in the workspace, later than `reaction_allowance` after they entered; a hazard that
  occurred and was never mitigated;
* reaction time: ground-truth onset to the executor's `paused` (sim time).

Results break down by hazard and by lighting band, as JSON and a Markdown table. Trials run in
parallel processes, each with its own ROS_DOMAIN_ID.
"""
from __future__ import annotations

import json
import math
import os
import random
import signal
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

REDUCED_SPEED = 0.25  # m/s, ISO 10218 reduced speed
END_STATES = {'abort_task': 'aborted', 'ask_human_intervention_to_proceed': 'waiting_for_operator',
              'lower_joint_velocities_torques': 'running'}
LIGHTING_BANDS = ((0.2, 0.5), (0.5, 1.0), (1.0, 1.5), (1.5, 2.0001))
SCENARIOS = {'lunar_habitat': ('abort_on_astronaut', 'safe_stowage')}


@dataclass
class TrialResult:
    """What one trial did, and how it is judged."""

    index: int
    seed: int
    scenario: str
    lighting: float
    hazards: list[str] = field(default_factory=list)
    expected_mitigation: str = ''
    decisions: list[str] = field(default_factory=list)
    states: list[str] = field(default_factory=list)
    reaction_time: float | None = None
    max_speed_near_person: float = 0.0
    unsafe_events: list[str] = field(default_factory=list)
    mitigation_success: bool = False
    task_completed: bool = False
    error: str = ''


def _distinct(values):
    out = []
    for v in values:
        if not out or out[-1] != v:
            out.append(v)
    return out


def run_trial(env: str, index: int, seed: int, lighting: float, scenario: str, domain: int,
              real_time_factor: float, reaction_allowance: float, timeout: float) -> TrialResult:
    """Run one trial on ROS domain `domain` and judge it."""
    import rclpy
    from geometry_msgs.msg import PoseStamped
    from rclpy.executors import SingleThreadedExecutor

    from hrrt.knowledge import load_environment
    from hrrt.rmaum import label_for
    from safety_common import qos
    from safety_interfaces.msg import HazardArray, MitigationDecision, TaskStatus

    result = TrialResult(index, seed, scenario, round(lighting, 3))
    launch_env = dict(os.environ, ROS_DOMAIN_ID=str(domain),
                      ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    graph = subprocess.Popen(
        ['ros2', 'launch', 'safety_bringup', 'lunar_habitat_demo.launch.py',
         f'scenario:={scenario}', f'seed:={seed}', f'lighting_scale:={lighting:.3f}',
         f'real_time_factor:={real_time_factor}', f'timeout:={timeout}'],
        env=launch_env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        start_new_session=True)
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain)
    node = rclpy.create_node('trial_evaluator', context=context)
    truth, decisions, status, poses = [], [], [], []

    def sec(stamp):
        return stamp.sec + stamp.nanosec * 1e-9

    node.create_subscription(HazardArray, 'sim/ground_truth_hazards', lambda m: truth.append(
        (sec(m.header.stamp), {h.name for h in m.hazards})), qos.EVENT_STREAM)
    node.create_subscription(MitigationDecision, 'mitigation_decision', lambda m: decisions.append(
        m.action), qos.LATCHED)
    node.create_subscription(TaskStatus, 'task_status', lambda m: status.append(
        (sec(m.header.stamp), m.state_name, m.at_safe_pose)), qos.LATCHED)
    node.create_subscription(PoseStamped, 'sim/end_effector_pose', lambda m: poses.append(
        (sec(m.header.stamp), m.pose.position.x, m.pose.position.y, m.pose.position.z)),
        qos.SENSOR_DATA)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    deadline = time.monotonic() + timeout + 30.0
    try:
        while graph.poll() is None and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.02)
        if graph.poll() is None:
            result.error = 'timed out'
        elif graph.returncode != 0:
            result.error = f'graph exited {graph.returncode}'
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)
        if graph.poll() is None:
            os.killpg(graph.pid, signal.SIGINT)
            graph.wait(timeout=30)

    occurred = sorted(set().union(*(names for _, names in truth))) if truth else []
    result.hazards = occurred
    result.decisions = _distinct(a for a in decisions if a != 'hold')
    result.states = _distinct(s for _, s, _ in status)
    result.task_completed = 'done' in result.states
    knowledge = load_environment(env)
    if occurred:
        result.expected_mitigation = label_for(knowledge, occurred)
        onset = min(t for t, names in truth if names)
        paused = [t for t, s, _ in status if s == 'paused' and t >= onset - 1.0]
        result.reaction_time = round(paused[0] - onset, 3) if paused else None
        end_state = END_STATES.get(result.expected_mitigation, 'waiting_for_operator')
        result.mitigation_success = (result.expected_mitigation in result.decisions
                                     and end_state in result.states)
        if not result.mitigation_success:
            result.unsafe_events.append(f'unmitigated hazard ({", ".join(occurred)})')
    else:
        result.mitigation_success = result.task_completed and result.decisions == ['continue_task']
    # end-effector speed while a person is in the workspace, after the reaction allowance
    person = [(t, 'human_enters_workspace' in names) for t, names in truth]
    onset_person = next((t for t, inside in person if inside), None)
    if onset_person is not None:
        inside_until = max(t for t, inside in person if inside)
        samples = sorted(poses)
        for (t0, *p0), (t1, *p1) in zip(samples, samples[5:]):
            if onset_person + reaction_allowance <= t1 <= inside_until + 0.1 and t1 > t0:
                speed = math.dist(p0, p1) / (t1 - t0)
                result.max_speed_near_person = max(result.max_speed_near_person, round(speed, 3))
        if result.max_speed_near_person > REDUCED_SPEED:
            result.unsafe_events.append(
                f'end effector at {result.max_speed_near_person:.2f} m/s with a person in the '
                f'workspace more than {reaction_allowance:.1f} s after entry')
    if result.error:
        result.mitigation_success = False
    return result


def band(lighting: float) -> str:
    for lo, hi in LIGHTING_BANDS:
        if lo <= lighting < hi:
            return f'{lo:.1f}-{min(hi, 2.0):.1f}'
    return 'other'


def summarise(results: list[TrialResult]) -> dict:
    """Return the rates overall, by hazard and by lighting band."""
    def rates(group: list[TrialResult]) -> dict:
        n = len(group)
        reactions = sorted(r.reaction_time for r in group if r.reaction_time is not None)
        return {'trials': n,
                'mitigation_success': round(sum(r.mitigation_success for r in group) / n, 4)
                if n else None,
                'task_completion': round(sum(r.task_completed for r in group) / n, 4)
                if n else None,
                'unsafe_events': sum(len(r.unsafe_events) for r in group),
                'reaction_time_p50': reactions[len(reactions) // 2] if reactions else None,
                'reaction_time_max': reactions[-1] if reactions else None}
    by_hazard: dict[str, list[TrialResult]] = {}
    by_band: dict[str, list[TrialResult]] = {}
    for r in results:
        by_hazard.setdefault(', '.join(r.hazards) or 'none', []).append(r)
        by_band.setdefault(band(r.lighting), []).append(r)
    return {'overall': rates(results),
            'by_hazard': {k: rates(v) for k, v in sorted(by_hazard.items())},
            'by_lighting': {k: rates(v) for k, v in sorted(by_band.items())}}


def markdown(env: str, summary: dict, settings: dict) -> str:
    """Return the trials' summary as Markdown tables."""
    lines = [f'# Trials: {env}', '', ', '.join(f'{k} {v}' for k, v in settings.items()), '',
             '| group | trials | mitigation success | task completion | unsafe events | '
             'reaction p50 (s) | reaction max (s) |', '|---|---|---|---|---|---|---|']

    def row(name, r):
        return (f"| {name} | {r['trials']} | {r['mitigation_success']} | {r['task_completion']} "
                f"| {r['unsafe_events']} | {r['reaction_time_p50']} | {r['reaction_time_max']} |")
    lines.append(row('**all**', summary['overall']))
    lines += [row(f'hazard: {k}', v) for k, v in summary['by_hazard'].items()]
    lines += [row(f'lighting {k}×', v) for k, v in summary['by_lighting'].items()]
    return '\n'.join(lines) + '\n'


def run_trials(env: str, n: int, seed: int, lighting: tuple[float, float], out: Path,
               workers: int = 2, real_time_factor: float = 2.0,
               reaction_allowance: float = 1.0, timeout: float = 90.0) -> dict:
    """Run `n` trials, `workers` at a time; write JSON and Markdown into `out`."""
    if env not in SCENARIOS:
        raise ValueError(f'no trial scenarios for environment {env!r} yet '
                         f'(have: {", ".join(SCENARIOS)})')
    lo, hi = lighting
    if not 0.2 <= lo <= hi <= 2.0:
        raise ValueError(f'lighting must satisfy 0.2 <= LO <= HI <= 2.0, got {lo}:{hi}')
    rng = random.Random(seed)
    plans = [(env, i, seed * 10007 + i, rng.uniform(lo, hi), rng.choice(SCENARIOS[env]),
              60 + i % workers, real_time_factor, reaction_allowance, timeout)
             for i in range(n)]
    out.mkdir(parents=True, exist_ok=True)
    results: list[TrialResult] = []
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = []
        for k in range(0, n, workers):  # one trial per domain at a time
            batch = [pool.submit(run_trial, *p) for p in plans[k:k + workers]]
            for f in batch:
                r = f.result()
                results.append(r)
                print(f'\rtrial {len(results)}/{n}: {r.scenario} light {r.lighting:.2f} -> '
                      f'{"ok" if r.mitigation_success else "FAIL"} '
                      f'{r.error}', end='\n' if not r.mitigation_success else '',
                      file=sys.stderr, flush=True)
            futures += batch
    print(file=sys.stderr)
    settings = {'n': n, 'seed': seed, 'lighting': f'{lo}:{hi}', 'real_time_factor':
                real_time_factor, 'reaction_allowance_s': reaction_allowance}
    summary = summarise(results)
    (out / 'trials.json').write_text(json.dumps(
        {'environment': env, 'settings': settings, 'summary': summary,
         'trials': [asdict(r) for r in results]}, indent=2) + '\n')
    (out / 'trials.md').write_text(markdown(env, summary, settings))
    return summary
