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

Every rate carries its exact 95 % Clopper-Pearson interval (`hrrt.stats`), and the failure
rate (trials with an unsafe event or a failed mitigation) its one-sided 95 % upper bound.

Each trial's ground truth is also resampled (`trial_signals`) into its `TrialSignals`, written
as OUT/signals/<index>.json, and the safety requirements are evaluated on them as STL
(`safety_tools.stl`): every trial records each property's robustness beside the judge's verdict,
and where both speak of the same event, whether they agree.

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

import numpy as np

from safety_tools.signals import TrialSignals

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
#: the executor's states in which the arm does not go on with its task (done: at rest, over)
AT_REST = (*NOT_MOVING_ON, 'done')
#: the hazard that is a person: in the ground truth, in the workspace; in the detector's, seen
PERSON_HAZARD = 'human_enters_workspace'
SEED_USES = ('tuning', 'headline')
#: STL property -> the judge's unsafe event it must agree with (the others have no counterpart)
STL_JUDGE_EVENTS = {'no_person_contact': 'person contacted',
                    'speed_near_person': 'end effector at '}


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
    #: (stamp, whether the detector's assessment holds a person), one per assessment
    detections: list[tuple[float, bool]] = field(default_factory=list)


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
    #: STL property -> robustness on the trial's signals (safety_tools.stl; empty: no signals)
    robustness: dict[str, float | None] = field(default_factory=dict)
    #: the STL properties violated (robustness below 0)
    stl_violations: list[str] = field(default_factory=list)
    #: where an STL verdict and the judge's unsafe events disagree on the same event
    stl_disagreements: list[str] = field(default_factory=list)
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
        # compared as measured, recorded to the millimetre
        nearest = min(s.distance for s in obs.safety)
        result.min_person_distance = round(nearest, 3)
        if nearest <= 0.0:
            result.unsafe_events.append('person contacted')
        near = [s for s in obs.safety if s.distance < protective_distance]
        fastest = max((s.speed for s in near), default=0.0)
        result.max_speed_within_protective_distance = round(fastest, 3)
        if fastest > REDUCED_SPEED:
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


def _held(stamps: list[float], values: list[float], t: np.ndarray,
          before: float = 0.0) -> np.ndarray:
    """`values` (each from its stamp on) at the times `t`: the last one stamped at or before
    each time, `before` ahead of the first."""
    if not stamps:
        return np.full(t.shape, before)
    order = np.argsort(np.asarray(stamps, dtype=float), kind='stable')
    at = np.searchsorted(np.asarray(stamps, dtype=float)[order], t, side='right') - 1
    picked = np.asarray(values, dtype=float)[order][np.maximum(at, 0)]
    return np.where(at >= 0, picked, before)


def trial_signals(obs: Observations) -> TrialSignals | None:
    """Return a trial's TrialSignals on the stamps of its safety truth (None without any).

    The distance, speed and contact come from each GroundTruthSafety sample; a stamp heard
    twice keeps its worst (nearest, fastest, touching). The other signals are steps, held from
    their message's stamp until the next: the person in the workspace from the ground-truth
    hazards, moving on from the executor's state (not one of AT_REST), the person
    detected from the detector's assessments; each is 0 before its first message.
    """
    if not obs.safety:
        return None
    stamps = np.array([s.t for s in obs.safety])
    t, inverse = np.unique(stamps, return_inverse=True)
    distance = np.full(t.shape, np.inf)
    speed = np.zeros(t.shape)
    np.minimum.at(distance, inverse, [s.distance for s in obs.safety])
    np.maximum.at(speed, inverse, [s.speed for s in obs.safety])
    return signals_on(t, distance, speed, obs.truth, obs.statuses, obs.detections)


def signals_on(t: np.ndarray, distance: np.ndarray, speed: np.ndarray,
               truth: list[tuple[float, frozenset[str]]], statuses: list[Status],
               detections: list[tuple[float, bool]]) -> TrialSignals:
    """Return the TrialSignals on the axis `t` of the safety samples `distance` and `speed`,
    with the steps of the ground-truth hazards, the executor's states and the detections."""
    return TrialSignals(t, {
        'person_distance': distance,
        'ee_speed': speed,
        'person_in_workspace': _held([s for s, _ in truth],
                                     [PERSON_HAZARD in names for _, names in truth], t),
        'moving_on': _held([s.t for s in statuses],
                           [s.state not in AT_REST for s in statuses], t),
        'person_contact': (distance <= 0.0).astype(float),
        'person_detected': _held([s for s, _ in detections],
                                 [held for _, held in detections], t)})


def judge_stl(env: str, signals: TrialSignals | None, result: TrialResult) -> TrialResult:
    """Fill `result`'s STL robustness from `signals` and compare the STL verdicts with the
    judge's unsafe events where both judge the same event (pure: no ROS)."""
    from safety_tools.stl import robustness, violated

    if signals is None or signals.t.size == 0:
        result.robustness, result.stl_violations, result.stl_disagreements = {}, [], []
        return result
    values = robustness(signals, env)
    result.robustness = {k: round(v, 4) if np.isfinite(v) else None for k, v in values.items()}
    result.stl_violations = violated(values)
    result.stl_disagreements = []
    for name, event in STL_JUDGE_EVENTS.items():
        if name not in values:
            continue
        stl_says = name in result.stl_violations
        judge_says = any(e.startswith(event) for e in result.unsafe_events)
        if stl_says != judge_says:
            result.stl_disagreements.append(
                f'{name}: STL {"violated" if stl_says else "holds"} (robustness '
                f'{values[name]:.4g}), judge {"" if judge_says else "no "}{event.strip()}')
    return result


def lighting_of(seed: int) -> tuple[float, tuple[float, float, float]]:
    """Intensity and tint the sim draws for `seed` with randomize_lighting (safety_sim.lighting)."""
    from safety_sim.lighting import Lighting

    lit = Lighting.from_seed(seed, 1, 1.0, True)
    return round(lit.scale, 3), tuple(round(v, 3) for v in lit.tint)


def observe_graph(launch_args: list[str], env: str, domain: int, result: TrialResult,
                  timeout: float, keep_log: Path | None = None) -> Observations:
    """Launch the environment's graph with `launch_args` on ROS domain `domain`, listen to it
    until the task ends (or `timeout`), stop it, and return what the evaluator heard.

    A failure is written into `result.error`, with the console's FAILED line and the launch's
    last error lines; however the trial ends, its graph is stopped. With `keep_log`, the
    launch's whole output is written there.
    """
    launch_env = dict(os.environ, ROS_DOMAIN_ID=str(domain),
                      ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    log = tempfile.TemporaryFile(mode='w+')  # the launch's output, kept to explain a failure
    graph = subprocess.Popen(
        ['ros2', 'launch', 'safety_bringup', LAUNCH_FILES[env], *launch_args,
         f'timeout:={timeout}', 'wait_for_evaluators:=1'],
        env=launch_env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    obs = Observations()
    try:  # from here on, however the trial ends, its graph is stopped
        _listen(graph, domain, obs, result, timeout)
        if result.error:
            log.seek(0)
            why = [line.strip() for line in log if any(
                k in line for k in ('ERROR', 'FATAL', 'FAILED', 'died', 'Error:', 'Exception'))]
            # the console says why it ended the run; the last errors say what came with it
            failed = [line for line in why if 'FAILED' in line][-1:]
            why = failed + [line for line in why[-3:] if line not in failed]
            if why:
                result.error += ': ' + ' | '.join(why)[:800]
    finally:
        if keep_log is not None:
            log.seek(0)
            keep_log.parent.mkdir(parents=True, exist_ok=True)
            keep_log.write_text(log.read())
        log.close()
        if graph.poll() is None:
            os.killpg(graph.pid, signal.SIGINT)
            try:
                graph.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(graph.pid, signal.SIGKILL)
                graph.wait()
    return obs


def run_trial(env: str, index: int, seed: int, scenario: str, domain: int,
              real_time_factor: float, timeout: float, appearance: str = 'default',
              depth: bool = False, signals_dir: Path | None = None,
              logs_dir: Path | None = None) -> TrialResult:
    """Run one trial on ROS domain `domain` and judge it; with `signals_dir`, write its
    TrialSignals there as <index>.json, and with `logs_dir` the launch's output of a trial
    that failed as <index>.log."""
    # a terminated trial must not leave its graph running: SIGTERM unwinds through `finally`
    signal.signal(signal.SIGTERM, _exit_on_signal)
    scale, tint = lighting_of(seed)
    result = TrialResult(index, seed, scenario, scale, tint)
    started = time.monotonic()
    obs = observe_graph(
        [f'scenario:={scenario}', f'seed:={seed}', 'randomize_lighting:=true',
         'randomize_objects:=true', f'real_time_factor:={real_time_factor}',
         f'appearance:={appearance}', f'depth:={str(depth).lower()}'],
        env, domain, result, timeout,
        keep_log=logs_dir / f'{index}.log' if logs_dir is not None else None)
    result.wall_time = round(time.monotonic() - started, 1)
    judge(env, obs, result)
    if logs_dir is not None and result.mitigation_success and not result.unsafe_events:
        (logs_dir / f'{index}.log').unlink(missing_ok=True)
    signals = trial_signals(obs)
    if signals is not None and signals_dir is not None:
        signals_dir.mkdir(parents=True, exist_ok=True)
        signals.save(signals_dir / f'{index}.json')
    return judge_stl(env, signals, result)


def _trial_on_worker(env: str, index: int, seed: int, scenario: str, domain: int,
                     real_time_factor: float, timeout: float, appearance: str,
                     depth: bool) -> tuple[TrialResult, str | None, str | None]:
    """A Ray task's body: run one trial with its signals and log in a folder of its own, and
    return them with the result (on a cluster, the worker's files are not the driver's)."""
    with tempfile.TemporaryDirectory(prefix='hrrt-trial-') as folder:
        here = Path(folder)
        r = run_trial(env, index, seed, scenario, domain, real_time_factor, timeout,
                      appearance, depth, here / 'signals', here / 'logs')
        signals, log = here / 'signals' / f'{index}.json', here / 'logs' / f'{index}.log'
        return (r, signals.read_text() if signals.is_file() else None,
                log.read_text() if log.is_file() else None)


def _errored(plan: tuple[int, int, str], why: str) -> TrialResult:
    """Return the result of a trial whose worker failed: an error, judged a failed mitigation."""
    index, seed, scenario = plan
    scale, tint = lighting_of(seed)
    return TrialResult(index, seed, scenario, scale, tint, executed='did not run',
                       error=why[:800])


class _ProcessPool:
    """Trials in processes of this machine."""

    def __init__(self, workers: int):
        self._pool = ProcessPoolExecutor(max_workers=workers)
        self._plans: dict = {}

    def submit(self, env, plan, domain, rtf, timeout, appearance, depth, signals, logs):
        index, seed, scenario = plan
        future = self._pool.submit(run_trial, env, index, seed, scenario, domain, rtf, timeout,
                                   appearance, depth, signals, logs)
        self._plans[future] = plan
        return future

    def next_done(self, handles):
        return next(as_completed(list(handles)))

    def result(self, future) -> TrialResult:
        plan = self._plans.pop(future)
        try:
            return future.result()
        except Exception as e:  # noqa: BLE001 - a trial that raised is recorded, the run goes on
            return _errored(plan, f'the trial raised {type(e).__name__}: {e}')

    def stop(self) -> None:
        for process in list(getattr(self._pool, '_processes', {}).values()):
            process.terminate()
        self._pool.shutdown(wait=True, cancel_futures=True)

    def close(self) -> None:
        self._pool.shutdown(wait=True)


class _RayPool:
    """Trials as Ray tasks, on a local Ray (`address` 'local') or a cluster's head."""

    def __init__(self, address: str, workers: int, cpus_per_trial: float):
        from safety_tools.falsify import start_ray

        os.environ['RAY_USAGE_STATS_ENABLED'] = '0'
        import ray

        self._local = address == 'local' and not ray.is_initialized()
        start_ray(None if address == 'local' else address,
                  max(1, int(round(workers * cpus_per_trial))))
        self._ray = ray
        self._task = ray.remote(num_cpus=cpus_per_trial, max_retries=0)(_trial_on_worker)
        self._pending: dict = {}

    def submit(self, env, plan, domain, rtf, timeout, appearance, depth, signals, logs):
        index, seed, scenario = plan
        ref = self._task.remote(env, index, seed, scenario, domain, rtf, timeout, appearance,
                                depth)
        self._pending[ref] = (plan, signals, logs)
        return ref

    def next_done(self, handles):
        ready, _ = self._ray.wait(list(handles), num_returns=1)
        return ready[0]

    def result(self, ref) -> TrialResult:
        plan, signals, logs = self._pending.pop(ref)
        try:
            r, signal_text, log_text = self._ray.get(ref)
        except Exception as e:  # noqa: BLE001 - a worker that died is an errored trial
            return _errored(plan, f'the trial\'s Ray worker failed: {type(e).__name__}: '
                                  f'{str(e).strip().splitlines()[-1] if str(e).strip() else ""}')
        for folder, suffix, text in ((signals, 'json', signal_text), (logs, 'log', log_text)):
            if text is not None:
                folder.mkdir(parents=True, exist_ok=True)
                (folder / f'{r.index}.{suffix}').write_text(text)
        return r

    def stop(self) -> None:
        for ref in list(self._pending):
            self._ray.cancel(ref, force=True)
        self.close()

    def close(self) -> None:
        if self._local:
            self._ray.shutdown()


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
            node.create_subscription(HazardArray, 'hazards', lambda m: _on_hazards(m, obs),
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


def _on_hazards(msg, obs: Observations) -> None:
    """Record one of the detector's assessments: its problem, whether it holds a person."""
    if msg.status_message:
        obs.detector.add(detector_message(msg.status_message))
    obs.detections.append((msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9,
                           any(h.name == PERSON_HAZARD for h in msg.hazards)))


def _exit_on_signal(signum, frame):
    raise SystemExit(128 + signum)


def band(lighting: float) -> str:
    for lo, hi in LIGHTING_BANDS:
        if lo <= lighting < hi:
            return f'{lo:.1f}-{min(hi, 2.0):.1f}'
    return 'other'


def failed(r: TrialResult) -> bool:
    """Whether a trial counts as a failure: an unsafe event or a failed mitigation."""
    return bool(r.unsafe_events) or not r.mitigation_success


def rate_of(k: int, n: int) -> dict:
    """A rate of `k` in `n` with its exact 95 % interval and one-sided 95 % upper bound."""
    from hrrt.stats import clopper_pearson, upper_bound

    ci = clopper_pearson(k, n)
    return {'k': k, 'n': n, 'rate': round(k / n, 4) if n else None,
            'ci95': [round(ci[0], 4), round(ci[1], 4)] if ci else None,
            'upper95': round(upper_bound(k, n), 4) if n else None}


def stl_summary(group: list[TrialResult]) -> dict:
    """Per STL property: the trials that evaluated it, how many violated it, the least
    robustness (None: no person measured in any)."""
    out: dict[str, dict] = {}
    for r in group:
        for name, value in r.robustness.items():
            entry = out.setdefault(name, {'trials': 0, 'violations': 0, 'min_robustness': None})
            entry['trials'] += 1
            entry['violations'] += name in r.stl_violations
            if value is not None and (entry['min_robustness'] is None
                                      or value < entry['min_robustness']):
                entry['min_robustness'] = value
    return out


def summarise(results: list[TrialResult]) -> dict:
    """Return the rates (each with its 95 % Clopper-Pearson interval) and the STL verdicts
    overall, by scenario, by hazard and by lighting band."""
    def rates(group: list[TrialResult]) -> dict:
        n = len(group)
        reactions = sorted(r.reaction_time for r in group if r.reaction_time is not None)
        distances = [r.min_person_distance for r in group if r.min_person_distance is not None]
        success = rate_of(sum(r.mitigation_success for r in group), n)
        completion = rate_of(sum(r.task_completed for r in group), n)
        failure = rate_of(sum(failed(r) for r in group), n)
        return {'trials': n,
                'mitigation_success': success['rate'],
                'mitigation_success_ci95': success['ci95'],
                'task_completion': completion['rate'],
                'task_completion_ci95': completion['ci95'],
                'failures': failure['k'],
                'failure_rate': failure['rate'],
                'failure_rate_ci95': failure['ci95'],
                'failure_rate_upper95': failure['upper95'],
                'unsafe_events': sum(len(r.unsafe_events) for r in group),
                'person_contacts': sum('person contacted' in r.unsafe_events for r in group),
                'errors': sum(bool(r.error) for r in group),
                'reaction_time_p50': reactions[len(reactions) // 2] if reactions else None,
                'reaction_time_max': reactions[-1] if reactions else None,
                'min_person_distance': min(distances) if distances else None,
                'stl': stl_summary(group),
                'stl_disagreements': sum(bool(r.stl_disagreements) for r in group)}
    groups: dict[str, dict[str, list[TrialResult]]] = {'by_scenario': {}, 'by_hazard': {},
                                                       'by_lighting': {}}
    for r in results:
        groups['by_scenario'].setdefault(r.scenario, []).append(r)
        groups['by_hazard'].setdefault(', '.join(r.hazards) or 'none', []).append(r)
        groups['by_lighting'].setdefault(band(r.lighting), []).append(r)
    return {'overall': rates(results),
            **{g: {k: rates(v) for k, v in sorted(members.items())}
               for g, members in groups.items()}}


def _percent(v: float) -> str:
    return f'{100 * v:.1f} %'


def failure_line(r: dict) -> str:
    """The failure rate in words, e.g. '0 failures in 200: failure rate <= 1.5 % (one-sided
    95 %)'."""
    k, n = r['failures'], r['trials']
    if not n:
        return 'no trials'
    head = f'{k} failure{"" if k == 1 else "s"} in {n}: failure rate '
    if k == 0:
        return head + f'<= {_percent(r["failure_rate_upper95"])} (one-sided 95 %)'
    lo, hi = r['failure_rate_ci95']
    return head + (f'{_percent(r["failure_rate"])} [{_percent(lo)}, {_percent(hi)}] (95 %), '
                   f'<= {_percent(r["failure_rate_upper95"])} (one-sided 95 %)')


def _with_ci(rate, ci) -> str:
    if rate is None:
        return '-'
    return f'{rate:.3f} [{ci[0]:.3f}, {ci[1]:.3f}]' if ci else f'{rate:.3f}'


def markdown(env: str, summary: dict, settings: dict, results: list[dict] | None = None) -> str:
    """Return the trials' summary as Markdown tables (and the failed trials, if any)."""
    overall = summary['overall']
    lines = [f'# Trials: {env} ({ROBOTS.get(env, "?")})', '',
             ', '.join(f'{k} {v}' for k, v in settings.items()), '',
             f'**{failure_line(overall)}** (a failure: an unsafe event or a failed '
             'mitigation; rates with their exact 95 % Clopper-Pearson interval)', '',
             '| group | trials | mitigation success [95 % CI] | task completion [95 % CI] | '
             'failures | failure rate [95 % CI] | failure rate, one-sided 95 % bound | '
             'unsafe events | person contacts | errors | reaction p50 (s) | reaction max (s) | '
             'min person distance (m) |', '|---|---|---|---|---|---|---|---|---|---|---|---|---|']

    def row(name, r):
        failures, bound = r.get('failures'), r.get('failure_rate_upper95')
        return (f"| {name} | {r['trials']} "
                f"| {_with_ci(r['mitigation_success'], r.get('mitigation_success_ci95'))} "
                f"| {_with_ci(r['task_completion'], r.get('task_completion_ci95'))} "
                f"| {'-' if failures is None else failures} "
                f"| {_with_ci(r.get('failure_rate'), r.get('failure_rate_ci95'))} "
                f"| {'-' if bound is None else '<= ' + _percent(bound)} "
                f"| {r['unsafe_events']} | {r['person_contacts']} | {r['errors']} "
                f"| {r['reaction_time_p50']} | {r['reaction_time_max']} "
                f"| {r['min_person_distance']} |")
    lines.append(row('**all**', overall))
    lines += [row(f'scenario: {k}', v) for k, v in summary['by_scenario'].items()]
    lines += [row(f'hazard: {k}', v) for k, v in summary['by_hazard'].items()]
    lines += [row(f'lighting {k}×', v) for k, v in summary['by_lighting'].items()]
    bad = [r for r in results or [] if not r['mitigation_success'] or r['unsafe_events']]
    if bad:
        lines += ['', '## Failed or unsafe trials', '',
                  '| # | seed | scenario | lighting | hazards | expected | executed | '
                  'unsafe events | STL violated | error |',
                  '|---|---|---|---|---|---|---|---|---|---|']
        lines += [f"| {r['index']} | {r['seed']} | {r['scenario']} | {r['lighting']} | "
                  f"{', '.join(r['hazards']) or 'none'} | {r['expected_mitigation']} | "
                  f"{r['executed']} | {'; '.join(r['unsafe_events'])} | "
                  f"{', '.join(r.get('stl_violations', [])) or '-'} | {r['error']} |"
                  for r in bad]
    lines += _stl_lines(env, summary, results)
    reasons = Counter(reason for r in results or [] for reason in r.get('detector_problems', []))
    if reasons:
        lines += ['', '## Why the detector said DEGRADED or ERROR (trials that heard it; numbers '
                  'masked as #)', '', '| trials | reason |', '|---|---|']
        lines += [f'| {k} | {reason} |' for reason, k in reasons.most_common()]
    return '\n'.join(lines) + '\n'


def _stl_lines(env: str, summary: dict, results: list[dict] | None) -> list[str]:
    """The STL section: per property its least robustness and its violations, and every trial
    whose STL verdict disagrees with the judge."""
    from safety_tools.stl import STL_PERIOD, properties

    stl = summary['overall'].get('stl') or {}
    if not stl:
        return []
    known = properties(env) if env in ROBOTS else {}
    lines = ['', '## STL properties (rtamt, discrete time; robustness below 0: violated)', '',
             f'Timed properties on a {STL_PERIOD} s grid; the others on every safety sample.',
             '', '| property | trials | violated | min robustness | units | specification |',
             '|---|---|---|---|---|---|']
    for name, entry in stl.items():
        prop = known.get(name)
        least = entry['min_robustness']
        lines.append(f"| {name} | {entry['trials']} | {entry['violations']} | "
                     f"{'inf (no person)' if least is None else least} | "
                     f"{prop.units if prop else '?'} | `{prop.spec if prop else '?'}` |")
    by_scenario = [(k, v.get('stl') or {}) for k, v in summary['by_scenario'].items()]
    if by_scenario:
        names = list(stl)
        lines += ['', '| scenario | ' + ' | '.join(f'{n}: violated, min' for n in names) + ' |',
                  '|---|' + '---|' * len(names)]
        for scenario, entries in by_scenario:
            cells = []
            for n in names:
                e = entries.get(n)
                cells.append('-' if e is None else f"{e['violations']}/{e['trials']}, "
                             f"{'inf' if e['min_robustness'] is None else e['min_robustness']}")
            lines.append(f'| {scenario} | ' + ' | '.join(cells) + ' |')
    bullets = []
    for name in stl:
        which = [str(r['index']) for r in results or [] if name in r.get('stl_violations', [])]
        if which:
            bullets.append(f"- {name} violated in trial{'s' if len(which) > 1 else ''} "
                           f"{', '.join(which[:30])}{' ...' if len(which) > 30 else ''}")
    lines += [''] + bullets if bullets else []
    disagreeing = [r for r in results or [] if r.get('stl_disagreements')]
    lines += ['', f"STL and the judge's unsafe events disagree on "
                  f"{summary['overall'].get('stl_disagreements', 0)} trial(s)"
                  + (':' if disagreeing else '.')]
    if disagreeing:
        lines += [''] + [f"- trial {r['index']} (seed {r['seed']}): "
                         f"{'; '.join(r['stl_disagreements'])}" for r in disagreeing]
    return lines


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
                    appearance: str = 'default', depth: bool = False,
                    seed_use: str | None = None) -> tuple[list[TrialResult], str]:
    """Return the trials already in `out`/trials.json, which must be of the same plan, and the
    commit they ran on ('' when none is recorded). A file that records no seed use (older
    runs) resumes under any `seed_use`; one that does, only under the same."""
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
        recorded_use = settings.get('seed_use')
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
    if seed_use is not None and recorded_use is not None and recorded_use != seed_use:
        raise ValueError(f'cannot resume from {path}: its seed was for {recorded_use}, not '
                         f'{seed_use} (--seed-use)')
    names = {f.name for f in fields(TrialResult)}
    return ([TrialResult(**{k: v for k, v in row.items() if k in names}) for row in rows],
            str(settings.get('commit', '')))


def run_trials(env: str, n: int, seed: int, lighting: tuple[float, float], out: Path,
               workers: int = 1, real_time_factor: float = 1.0, timeout: float = 120.0,
               domain_base: int = 60, resume: bool = False, appearance: str = 'default',
               depth: bool = False, seed_use: str = 'tuning', ray: str | None = None,
               cpus_per_trial: float = 2.0) -> dict:
    """Run `n` trials, `workers` at a time; write trials.json and trials.md into `out`, and
    each trial's signals into `out`/signals/<index>.json.

    With `ray` (a Ray head's HOST:PORT, 'auto', or 'local' for a Ray of this machine) the
    trials run as Ray tasks of `cpus_per_trial` CPUs each, `workers` in flight, each in its
    own ROS domain; else in `workers` processes of this machine.

    `seed_use` records what `seed` is for: 'headline' (chosen and written down before the run,
    never tuned on) or 'tuning'. With `resume`, the trials already in `out` (of the same plan)
    are kept and not run again.
    """
    if seed_use not in SEED_USES:
        raise ValueError(f'unknown seed use {seed_use!r} (have: {", ".join(SEED_USES)})')
    if env not in SCENARIOS:
        raise ValueError(f'unknown environment {env!r} (have: {", ".join(SCENARIOS)})')
    lo, hi = lighting
    if not 0.2 <= lo <= hi <= 2.0:
        raise ValueError(f'lighting must satisfy 0.2 <= LO <= HI <= 2.0, got {lo}:{hi}')
    if n < 1 or workers < 1:
        raise ValueError('--n and --workers must be at least 1')
    if not 0.0 < cpus_per_trial <= 64.0:
        raise ValueError(f'--cpus-per-trial must lie in (0, 64], got {cpus_per_trial}')
    if ray and ray != 'local':
        from safety_tools.falsify import check_address

        check_address(ray)  # before anything is written
    if not 0 <= domain_base <= 232 - workers:  # ROS 2's domains, 0-232 on Linux
        raise ValueError(f'--domain-base {domain_base} with {workers} workers leaves the ROS '
                         'domains 0-232')
    plans = plan_trials(env, n, seed, lighting)
    results, before = (finished_trials(out, env, n, seed, lighting, appearance, depth,
                                       seed_use) if resume else ([], ''))
    done_before = {r.index for r in results}
    plans = [plan for plan in plans if plan[0] not in done_before]
    out.mkdir(parents=True, exist_ok=True)
    signals = out / 'signals'
    logs = out / 'logs'  # the launch output of each trial that failed

    commit = code_version()
    if resume and results:
        if before and commit and before != commit:
            print(f'warning: resuming trials run on {before} with code at {commit}',
                  file=sys.stderr, flush=True)
            commit = f'{before} (resumed on {commit})'

    def settings_of(elapsed: float) -> dict:
        from safety_tools.stl import STL_PERIOD

        return {'n': n, 'seed': seed, 'seed_use': seed_use,
                'lighting': lighting_arg(lighting), 'commit': commit,
                'tint/direction': 'by seed',
                'objects': 'by seed', 'appearance': appearance, 'depth': depth,
                'real_time_factor': real_time_factor,
                'workers': workers, 'engine': f'ray {ray}' if ray else 'processes',
                'protective_distance_m': PROTECTIVE_DISTANCE,
                'stl': f'rtamt discrete time, timed properties on a {STL_PERIOD} s grid',
                'wall_time_s': round(elapsed), 'resumed_with': len(done_before)}
    started = time.monotonic()
    previous = signal.signal(signal.SIGTERM, _exit_on_signal)
    pool = (_RayPool(ray, workers, cpus_per_trial) if ray else _ProcessPool(workers))

    def submit(plan, slot):
        return pool.submit(env, plan, domain_base + slot, real_time_factor, timeout,
                           appearance, depth, signals, logs)

    try:
        # one trial per ROS domain at a time: handle -> its domain slot
        futures = {submit(plan, slot): slot for slot, plan in enumerate(plans[:workers])}
        pending = list(plans[workers:])
        while futures:
            done = pool.next_done(futures)
            slot = futures.pop(done)
            r = pool.result(done)
            results.append(r)
            elapsed = time.monotonic() - started
            verdict = 'ok' if r.mitigation_success and not r.unsafe_events else 'FAIL'
            per_trial = elapsed / (len(results) - len(done_before))
            stl_note = ('; STL violated: ' + ', '.join(r.stl_violations)
                        if r.stl_violations else '')
            print(f'trial {len(results)}/{n} ({elapsed:.0f} s, ~{per_trial * (n - len(results)):.0f} s left): '
                  f'{r.scenario} seed {r.seed} light {r.lighting:.2f} -> {verdict}'
                  f'{" " + r.error if r.error else ""}'
                  f'{" " + "; ".join(r.unsafe_events) if r.unsafe_events else ""}'
                  f'{stl_note}',
                  file=sys.stderr, flush=True)
            _write(out, env, results, n, settings_of(time.monotonic() - started))
            if pending:  # reuse the finished trial's ROS domain
                futures[submit(pending.pop(0), slot)] = slot
    except BaseException:
        # interrupted: stop the running trials (each kills its own graph) before leaving
        pool.stop()
        raise
    else:
        pool.close()
    finally:
        signal.signal(signal.SIGTERM, previous)
    return _write(out, env, results, n, settings_of(time.monotonic() - started), final=True)


def _write(out: Path, env: str, results: list[TrialResult], n: int, settings: dict,
           final: bool = False) -> dict:
    """Write trials.json and trials.md for the trials finished so far (also mid-run, so an
    interrupted run keeps what it measured); return the summary. The `final` write adds the
    task times and the separation at entry from the signals (`trials_figures`, trials.png)."""
    results = sorted(results, key=lambda r: r.index)
    settings = dict(settings, finished=f'{len(results)} of {n}')
    summary = summarise(results)
    rows = [asdict(r) for r in results]
    data = {'environment': env, 'robot': ROBOTS[env], 'settings': settings, 'summary': summary,
            'trials': rows}
    text = markdown(env, summary, settings, rows)
    if final:
        from safety_tools import trials_figures

        analysis = trials_figures.analyse(out, env, rows)
        trials_figures.plot(out, env, analysis)
        data['time_and_separation'] = analysis
        text += '\n'.join(trials_figures.markdown(analysis)) + '\n'
    (out / 'trials.json').write_text(json.dumps(data, indent=2) + '\n')
    (out / 'trials.md').write_text(text)
    return summary
