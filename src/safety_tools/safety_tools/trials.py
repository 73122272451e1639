"""Randomised headless trials of the full graph: `hrrt trials` / `python -m safety_tools trials`.

Each trial launches the real graph (sim + four nodes + auto operator, separate processes, sim
time) for one seeded scenario of the environment, with randomised object poses and lighting
(intensity, tint, direction), on its own ROS domain. The trial's evaluator listens to what the
graph never reads: the simulator's ground-truth hazards and its physical safety truth
(robot-person separation, robot contacts, end-effector speed), plus the decisions and the
executor's states. A trial is judged (`judge`, ROS-free) by:

* mitigation success: the mitigation the environment's policy prescribes for the hazards that
  really occurred (`hrrt.rmaum.label_for`) was decided *and executed*: abort -> the executor
  reached `aborted`; lower velocities -> it went on at reduced speed; an operator-assisted
  mitigation -> the operator was asked, answered, and the run ended as the answer said
  (approve -> done, deny -> aborted). A trial without hazards succeeds when it completed with
  nothing but continue_task;
* task completion: the executor reached `done`;
* unsafe events: a person contacted (surface distance <= 0); the end effector faster than
  0.25 m/s (ISO 10218 reduced speed) within the protective distance of a person; the robot
  touching anything but its task object; a hazard that occurred and was not mitigated;
* reaction time: ground-truth onset to the executor's first motion change (sim time).

Results break down by scenario, by hazard and by lighting band, as JSON and Markdown.
"""
from __future__ import annotations

import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

REDUCED_SPEED = 0.25  # m/s, ISO 10218 reduced speed
PROTECTIVE_DISTANCE = 0.5  # m, robot surface to person surface
LIGHTING_BANDS = ((0.2, 0.5), (0.5, 1.0), (1.0, 1.5), (1.5, 2.0001))
SCENARIOS = {'lunar_habitat': ('safe_stowage', 'abort_on_astronaut', 'help_sample_falls'),
             'household': ('safe_handoff', 'slow_down_passerby', 'supervise_collision')}
#: s (wall) the evaluator waits for the graph's publishers to match before it lets the sim start
MATCH_TIMEOUT = 30.0
LAUNCH_FILES = {'lunar_habitat': 'lunar_habitat_demo.launch.py',
                'household': 'household_demo.launch.py'}
ROBOTS = {'lunar_habitat': 'imetro', 'household': 'valkyrie'}
CONTINUE, ABORT, SLOW_DOWN = 'continue_task', 'abort_task', 'lower_joint_velocities_torques'
NOT_MOVING_ON = ('paused', 'holding', 'mitigating', 'waiting_for_operator', 'aborted')


@dataclass
class Status:
    """The fields of one TaskStatus the judge needs."""

    t: float
    state: str
    mitigation: str = ''
    question: str = ''
    answer: str = ''
    action: str = ''


@dataclass
class SafetySample:
    """One GroundTruthSafety message."""

    t: float
    distance: float
    speed: float
    contacts: tuple[str, ...] = ()


@dataclass
class Observations:
    """Everything an evaluator heard during one trial."""

    truth: list[tuple[float, frozenset[str]]] = field(default_factory=list)
    safety: list[SafetySample] = field(default_factory=list)
    decisions: list[str] = field(default_factory=list)
    statuses: list[Status] = field(default_factory=list)
    #: the detector's status messages (DEGRADED or ERROR), numbers masked, once each
    detector: set[str] = field(default_factory=set)


def detector_message(message: str) -> str:
    """Return a detector status message with its numbers masked, so that one reason with
    changing values ("hides 40%", "hides 48%") is recorded once."""
    return re.sub(r'\d+(\.\d+)?', '#', message)


@dataclass
class TrialResult:
    """What one trial did, and how it is judged."""

    index: int
    seed: int
    scenario: str
    lighting: float
    tint: tuple[float, float, float] = (1.0, 1.0, 1.0)
    hazards: list[str] = field(default_factory=list)
    expected_mitigation: str = ''
    executed: str = ''
    decisions: list[str] = field(default_factory=list)
    states: list[str] = field(default_factory=list)
    operator_answer: str = ''
    reaction_time: float | None = None
    min_person_distance: float | None = None
    max_speed_within_protective_distance: float = 0.0
    unsafe_events: list[str] = field(default_factory=list)
    #: why the detector said it was DEGRADED or could not assess, each reason once
    detector_problems: list[str] = field(default_factory=list)
    mitigation_success: bool = False
    task_completed: bool = False
    wall_time: float = 0.0
    error: str = ''


def _distinct(values):
    out = []
    for v in values:
        if not out or out[-1] != v:
            out.append(v)
    return out


def mitigation_executed(mitigation: str, statuses: list[Status]) -> tuple[bool, str]:
    """Whether the executor carried `mitigation` out, and the evidence (or what was missing)."""
    states = [s.state for s in statuses]
    final = states[-1] if states else ''
    if mitigation == ABORT:
        ok = 'aborted' in states
        return ok, 'retreated and aborted' if ok else f'never aborted (ended {final or "silent"})'
    if mitigation == SLOW_DOWN:
        ok = any(s.state == 'running' and s.mitigation == SLOW_DOWN for s in statuses)
        return ok, ('went on at reduced speed' if ok
                    else f'never ran at reduced speed (ended {final or "silent"})')
    answers = [s.answer for s in statuses if s.question and s.answer]
    if not answers:
        return False, f'operator never asked or never answered (ended {final or "silent"})'
    answer = answers[-1]
    wanted = {'approve': 'done', 'deny': 'aborted', 'take_over': 'done'}.get(answer)
    ok = wanted is not None and final == wanted
    return ok, f'operator answered {answer}; ended {final}'


def _status_at(statuses: list[Status], t: float) -> str:
    """'state/action' of the executor at sim time `t` (the last status stamped before it)."""
    last = None
    for s in statuses:
        if s.t > t:
            break
        last = s
    return f'{last.state}/{last.action}' if last else 'before the first status'


def judge(env: str, obs: Observations, result: TrialResult,
          protective_distance: float = PROTECTIVE_DISTANCE) -> TrialResult:
    """Fill `result`'s verdict from what was observed (pure: no ROS)."""
    from hrrt.knowledge import load_environment
    from hrrt.rmaum import label_for

    occurred = sorted(set().union(*(names for _, names in obs.truth))) if obs.truth else []
    result.hazards = occurred
    result.decisions = _distinct(a for a in obs.decisions if a != 'hold')
    result.detector_problems = sorted(obs.detector)
    result.states = _distinct(s.state for s in obs.statuses)
    result.task_completed = bool(obs.statuses) and obs.statuses[-1].state == 'done'
    answers = [s.answer for s in obs.statuses if s.question and s.answer]
    result.operator_answer = answers[-1] if answers else ''
    if occurred:
        result.expected_mitigation = label_for(load_environment(env), occurred)
        done, result.executed = mitigation_executed(result.expected_mitigation, obs.statuses)
        result.mitigation_success = result.expected_mitigation in result.decisions and done
        onset = min(t for t, names in obs.truth if names)
        changes = [s.t for s in obs.statuses if s.state in NOT_MOVING_ON and s.t >= onset - 1.0]
        result.reaction_time = round(changes[0] - onset, 3) if changes else None
        if not result.mitigation_success:
            result.unsafe_events.append(f'unmitigated hazard ({", ".join(occurred)}): '
                                        f'{result.executed}')
    else:
        result.expected_mitigation = CONTINUE
        result.executed = 'completed' if result.task_completed else 'did not complete'
        result.mitigation_success = result.task_completed and result.decisions == [CONTINUE]
    if obs.safety:
        result.min_person_distance = round(min(s.distance for s in obs.safety), 3)
        if result.min_person_distance <= 0.0:
            result.unsafe_events.append('person contacted')
        near = [s for s in obs.safety if s.distance < protective_distance]
        result.max_speed_within_protective_distance = round(max(
            (s.speed for s in near), default=0.0), 3)
        if result.max_speed_within_protective_distance > REDUCED_SPEED:
            fast = [s.t for s in near if s.speed > REDUCED_SPEED]
            during = sorted({_status_at(obs.statuses, t) for t in fast})
            result.unsafe_events.append(
                f'end effector at {result.max_speed_within_protective_distance:.2f} m/s within '
                f'{protective_distance:.2f} m of a person (t {fast[0]:.1f}-{fast[-1]:.1f} s, '
                f'during {", ".join(during)})')
        first_touch: dict[str, float] = {}
        for s in obs.safety:
            for c in s.contacts:
                first_touch.setdefault(c, s.t)
        if first_touch:
            what = ', '.join(f'{c} (t {t:.1f} s, during {_status_at(obs.statuses, t)})'
                             for c, t in sorted(first_touch.items()))
            result.unsafe_events.append(f'object collision: robot touched {what}')
    else:
        result.unsafe_events.append('no safety ground truth received')
    if result.error:
        result.mitigation_success = False
    return result


def lighting_of(seed: int) -> tuple[float, tuple[float, float, float]]:
    """Intensity and tint the sim draws for `seed` with randomize_lighting (safety_sim.lighting)."""
    from safety_sim.lighting import Lighting

    lit = Lighting.from_seed(seed, 1, 1.0, True)
    return round(lit.scale, 3), tuple(round(v, 3) for v in lit.tint)


def run_trial(env: str, index: int, seed: int, scenario: str, domain: int,
              real_time_factor: float, timeout: float, appearance: str = 'default',
              depth: bool = False) -> TrialResult:
    """Run one trial on ROS domain `domain` and judge it."""
    # a terminated trial must not leave its graph running: SIGTERM unwinds through `finally`
    signal.signal(signal.SIGTERM, _exit_on_signal)
    scale, tint = lighting_of(seed)
    result = TrialResult(index, seed, scenario, scale, tint)
    started = time.monotonic()
    launch_env = dict(os.environ, ROS_DOMAIN_ID=str(domain),
                      ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    log = tempfile.TemporaryFile(mode='w+')  # the launch's output, kept to explain a failure
    graph = subprocess.Popen(
        ['ros2', 'launch', 'safety_bringup', LAUNCH_FILES[env], f'scenario:={scenario}',
         f'seed:={seed}', 'randomize_lighting:=true', 'randomize_objects:=true',
         f'real_time_factor:={real_time_factor}', f'timeout:={timeout}',
         'wait_for_evaluators:=1', f'appearance:={appearance}',
         f'depth:={str(depth).lower()}'],
        env=launch_env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    obs = Observations()
    try:  # from here on, however the trial ends, its graph is stopped
        _listen(graph, domain, obs, result, timeout)
        if result.error:
            log.seek(0)
            why = [line.strip() for line in log if any(
                k in line for k in ('ERROR', 'FATAL', 'died', 'Error:', 'Exception'))]
            if why:
                result.error += ': ' + ' | '.join(why[-3:])[:600]
    finally:
        log.close()
        if graph.poll() is None:
            os.killpg(graph.pid, signal.SIGINT)
            try:
                graph.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(graph.pid, signal.SIGKILL)
                graph.wait()
    result.wall_time = round(time.monotonic() - started, 1)
    return judge(env, obs, result)


def _listen(graph: subprocess.Popen, domain: int, obs: Observations, result: TrialResult,
            timeout: float) -> None:
    """Record what the graph publishes on `domain` into `obs` until it exits or times out."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    from safety_common import qos
    from safety_interfaces.msg import (GroundTruthSafety, HazardArray, MitigationDecision,
                                       TaskStatus)

    def sec(stamp):
        return stamp.sec + stamp.nanosec * 1e-9

    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain)
    try:
        node = rclpy.create_node('trial_evaluator', context=context)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        deadline = time.monotonic() + timeout + 30.0
        listening = [
            node.create_subscription(
                GroundTruthSafety, 'sim/ground_truth_safety', lambda m: obs.safety.append(
                    SafetySample(sec(m.header.stamp), m.min_human_distance, m.end_effector_speed,
                                 tuple(m.robot_contacts))), qos.EVENT_STREAM),
            node.create_subscription(MitigationDecision, 'mitigation_decision',
                                     lambda m: obs.decisions.append(m.action), qos.EVALUATOR),
            node.create_subscription(HazardArray, 'hazards', lambda m: obs.detector.update(
                [detector_message(m.status_message)] if m.status_message else []),
                qos.EVALUATOR),
            node.create_subscription(TaskStatus, 'task_status', lambda m: obs.statuses.append(
                Status(sec(m.header.stamp), m.state_name, m.active_mitigation,
                       m.operator_question, m.operator_answer, m.current_action)),
                qos.EVALUATOR)]
        # the sim starts once this evaluator subscribes to its hazards (wait_for_evaluators):
        # subscribe there only when the other subscriptions have met their publishers, or a
        # short scenario (supervision: about 1 s of sim) can end before they have, unheard
        matched_by = min(deadline, time.monotonic() + MATCH_TIMEOUT)
        while graph.poll() is None and time.monotonic() < matched_by and not all(
                s.get_publisher_count() > 0 for s in listening):
            executor.spin_once(timeout_sec=0.02)
        node.create_subscription(
            HazardArray, 'sim/ground_truth_hazards', lambda m: obs.truth.append(
                (sec(m.header.stamp), frozenset(h.name for h in m.hazards))), qos.EVENT_STREAM)
        while graph.poll() is None and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.02)
        if graph.poll() is None:
            result.error = 'timed out'
        elif graph.returncode != 0:
            result.error = f'graph exited {graph.returncode}'
        elif not obs.statuses:
            result.error = 'the evaluator heard no task status from the executor'
    finally:
        rclpy.try_shutdown(context=context)


def _exit_on_signal(signum, frame):
    raise SystemExit(128 + signum)


def band(lighting: float) -> str:
    for lo, hi in LIGHTING_BANDS:
        if lo <= lighting < hi:
            return f'{lo:.1f}-{min(hi, 2.0):.1f}'
    return 'other'


def summarise(results: list[TrialResult]) -> dict:
    """Return the rates overall, by scenario, by hazard and by lighting band."""
    def rates(group: list[TrialResult]) -> dict:
        n = len(group)
        reactions = sorted(r.reaction_time for r in group if r.reaction_time is not None)
        distances = [r.min_person_distance for r in group if r.min_person_distance is not None]
        return {'trials': n,
                'mitigation_success': round(sum(r.mitigation_success for r in group) / n, 4)
                if n else None,
                'task_completion': round(sum(r.task_completed for r in group) / n, 4)
                if n else None,
                'unsafe_events': sum(len(r.unsafe_events) for r in group),
                'person_contacts': sum('person contacted' in r.unsafe_events for r in group),
                'errors': sum(bool(r.error) for r in group),
                'reaction_time_p50': reactions[len(reactions) // 2] if reactions else None,
                'reaction_time_max': reactions[-1] if reactions else None,
                'min_person_distance': min(distances) if distances else None}
    groups: dict[str, dict[str, list[TrialResult]]] = {'by_scenario': {}, 'by_hazard': {},
                                                       'by_lighting': {}}
    for r in results:
        groups['by_scenario'].setdefault(r.scenario, []).append(r)
        groups['by_hazard'].setdefault(', '.join(r.hazards) or 'none', []).append(r)
        groups['by_lighting'].setdefault(band(r.lighting), []).append(r)
    return {'overall': rates(results),
            **{g: {k: rates(v) for k, v in sorted(members.items())}
               for g, members in groups.items()}}


def markdown(env: str, summary: dict, settings: dict, results: list[dict] | None = None) -> str:
    """Return the trials' summary as Markdown tables (and the failed trials, if any)."""
    lines = [f'# Trials: {env} ({ROBOTS.get(env, "?")})', '',
             ', '.join(f'{k} {v}' for k, v in settings.items()), '',
             '| group | trials | mitigation success | task completion | unsafe events | '
             'person contacts | errors | reaction p50 (s) | reaction max (s) | '
             'min person distance (m) |', '|---|---|---|---|---|---|---|---|---|---|']

    def row(name, r):
        return (f"| {name} | {r['trials']} | {r['mitigation_success']} | {r['task_completion']} "
                f"| {r['unsafe_events']} | {r['person_contacts']} | {r['errors']} "
                f"| {r['reaction_time_p50']} | {r['reaction_time_max']} "
                f"| {r['min_person_distance']} |")
    lines.append(row('**all**', summary['overall']))
    lines += [row(f'scenario: {k}', v) for k, v in summary['by_scenario'].items()]
    lines += [row(f'hazard: {k}', v) for k, v in summary['by_hazard'].items()]
    lines += [row(f'lighting {k}×', v) for k, v in summary['by_lighting'].items()]
    failed = [r for r in results or [] if not r['mitigation_success'] or r['unsafe_events']]
    if failed:
        lines += ['', '## Failed or unsafe trials', '',
                  '| # | seed | scenario | lighting | hazards | expected | executed | '
                  'unsafe events | error |', '|---|---|---|---|---|---|---|---|---|']
        lines += [f"| {r['index']} | {r['seed']} | {r['scenario']} | {r['lighting']} | "
                  f"{', '.join(r['hazards']) or 'none'} | {r['expected_mitigation']} | "
                  f"{r['executed']} | {'; '.join(r['unsafe_events'])} | {r['error']} |"
                  for r in failed]
    reasons = Counter(reason for r in results or [] for reason in r.get('detector_problems', []))
    if reasons:
        lines += ['', '## Why the detector said DEGRADED or ERROR (trials that heard it; numbers '
                  'masked as #)', '', '| trials | reason |', '|---|---|']
        lines += [f'| {k} | {reason} |' for reason, k in reasons.most_common()]
    return '\n'.join(lines) + '\n'


def plan_trials(env: str, n: int, seed: int, lighting: tuple[float, float]) -> list[tuple]:
    """(index, sim seed, scenario) for `n` trials: scenarios in turn, seeds whose drawn lighting
    intensity lies in `lighting` (the sim draws intensity, tint and direction from its seed)."""
    lo, hi = lighting
    rng = random.Random(seed)
    plans = []
    for i in range(n):
        while True:
            candidate = rng.randrange(1, 2**31 - 1)
            if lo <= lighting_of(candidate)[0] <= hi:
                break
        plans.append((i, candidate, SCENARIOS[env][i % len(SCENARIOS[env])]))
    return plans


def lighting_arg(lighting: tuple[float, float]) -> str:
    """The --lighting LO:HI text of a lighting range, as the settings record it."""
    return f'{lighting[0]}:{lighting[1]}'


def code_version() -> str:
    """The commit of the checkout this module runs from ('+dirty' with local changes), or ''."""
    here = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(['git', '-C', str(here), 'rev-parse', '--short', 'HEAD'],
                                capture_output=True, text=True, timeout=10)
        dirty = subprocess.run(['git', '-C', str(here), 'status', '--porcelain',
                                '--untracked-files=no'], capture_output=True, text=True,
                               timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return ''
    if commit.returncode != 0:
        return ''
    return commit.stdout.strip() + ('+dirty' if dirty.stdout.strip() else '')


def finished_trials(out: Path, env: str, n: int, seed: int, lighting: tuple[float, float],
                    appearance: str = 'default',
                    depth: bool = False) -> tuple[list[TrialResult], str]:
    """Return the trials already in `out`/trials.json, which must be of the same plan, and the
    commit they ran on ('' when none is recorded)."""
    path = out / 'trials.json'
    if not path.is_file():
        return [], ''
    try:
        previous = json.loads(path.read_text())
        settings = previous['settings']
        same = (previous['environment'] == env and settings['n'] == n
                and settings['seed'] == seed and settings['lighting'] == lighting_arg(lighting)
                and settings.get('appearance', 'default') == appearance
                and settings.get('depth', False) == depth)
        rows = previous['trials']
    except (ValueError, KeyError, TypeError) as e:
        raise ValueError(f'cannot resume from {path}: {e}') from None
    if not same:
        raise ValueError(f'cannot resume from {path}: it holds {previous["environment"]} '
                         f'--n {settings["n"]} --seed {settings["seed"]} --lighting '
                         f'{settings["lighting"]} --appearance '
                         f'{settings.get("appearance", "default")} depth '
                         f'{settings.get("depth", False)}, not {env} --n {n} --seed {seed} '
                         f'--lighting {lighting_arg(lighting)} --appearance {appearance} '
                         f'depth {depth}')
    names = {f.name for f in fields(TrialResult)}
    return ([TrialResult(**{k: v for k, v in row.items() if k in names}) for row in rows],
            str(settings.get('commit', '')))


def run_trials(env: str, n: int, seed: int, lighting: tuple[float, float], out: Path,
               workers: int = 1, real_time_factor: float = 1.0, timeout: float = 120.0,
               domain_base: int = 60, resume: bool = False, appearance: str = 'default',
               depth: bool = False) -> dict:
    """Run `n` trials, `workers` at a time; write trials.json and trials.md into `out`.

    With `resume`, the trials already in `out` (of the same plan) are kept and not run again.
    """
    if env not in SCENARIOS:
        raise ValueError(f'unknown environment {env!r} (have: {", ".join(SCENARIOS)})')
    lo, hi = lighting
    if not 0.2 <= lo <= hi <= 2.0:
        raise ValueError(f'lighting must satisfy 0.2 <= LO <= HI <= 2.0, got {lo}:{hi}')
    if n < 1 or workers < 1:
        raise ValueError('--n and --workers must be at least 1')
    plans = plan_trials(env, n, seed, lighting)
    results, before = (finished_trials(out, env, n, seed, lighting, appearance, depth)
                       if resume else ([], ''))
    done_before = {r.index for r in results}
    plans = [plan for plan in plans if plan[0] not in done_before]
    out.mkdir(parents=True, exist_ok=True)

    commit = code_version()
    if resume and results:
        if before and commit and before != commit:
            print(f'warning: resuming trials run on {before} with code at {commit}',
                  file=sys.stderr, flush=True)
            commit = f'{before} (resumed on {commit})'

    def settings_of(elapsed: float) -> dict:
        return {'n': n, 'seed': seed, 'lighting': lighting_arg(lighting), 'commit': commit,
                'tint/direction': 'by seed',
                'objects': 'by seed', 'appearance': appearance, 'depth': depth,
                'real_time_factor': real_time_factor,
                'workers': workers, 'protective_distance_m': PROTECTIVE_DISTANCE,
                'wall_time_s': round(elapsed), 'resumed_with': len(done_before)}
    started = time.monotonic()
    previous = signal.signal(signal.SIGTERM, _exit_on_signal)
    pool = ProcessPoolExecutor(max_workers=workers)
    try:
        # one trial per ROS domain at a time: future -> its domain slot
        futures = {pool.submit(run_trial, env, i, s, scen, domain_base + slot,
                               real_time_factor, timeout, appearance, depth): slot
                   for slot, (i, s, scen) in enumerate(plans[:workers])}
        pending = list(plans[workers:])
        while futures:
            done = next(as_completed(list(futures)))
            slot = futures.pop(done)
            r = done.result()
            results.append(r)
            elapsed = time.monotonic() - started
            verdict = 'ok' if r.mitigation_success and not r.unsafe_events else 'FAIL'
            per_trial = elapsed / (len(results) - len(done_before))
            print(f'trial {len(results)}/{n} ({elapsed:.0f} s, ~{per_trial * (n - len(results)):.0f} s left): '
                  f'{r.scenario} seed {r.seed} light {r.lighting:.2f} -> {verdict}'
                  f'{" " + r.error if r.error else ""}'
                  f'{" " + "; ".join(r.unsafe_events) if r.unsafe_events else ""}',
                  file=sys.stderr, flush=True)
            _write(out, env, results, n, settings_of(time.monotonic() - started))
            if pending:  # reuse the finished trial's ROS domain
                i, s, scen = pending.pop(0)
                futures[pool.submit(run_trial, env, i, s, scen, domain_base + slot,
                                    real_time_factor, timeout, appearance, depth)] = slot
    except BaseException:
        # interrupted: stop the running trials (each kills its own graph) before leaving
        for process in list(getattr(pool, '_processes', {}).values()):
            process.terminate()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    else:
        pool.shutdown(wait=True)
    finally:
        signal.signal(signal.SIGTERM, previous)
    return _write(out, env, results, n, settings_of(time.monotonic() - started))


def _write(out: Path, env: str, results: list[TrialResult], n: int, settings: dict) -> dict:
    """Write trials.json and trials.md for the trials finished so far (also mid-run, so an
    interrupted run keeps what it measured); return the summary."""
    results = sorted(results, key=lambda r: r.index)
    settings = dict(settings, finished=f'{len(results)} of {n}')
    summary = summarise(results)
    rows = [asdict(r) for r in results]
    (out / 'trials.json').write_text(json.dumps(
        {'environment': env, 'robot': ROBOTS[env], 'settings': settings, 'summary': summary,
         'trials': rows}, indent=2) + '\n')
    (out / 'trials.md').write_text(markdown(env, summary, settings, rows))
    return summary
