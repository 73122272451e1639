"""One trial scenario in one process, without ROS: the fast loop of a falsification search.

`run_scenario(env, scenario, seed, values)` runs the parts the full graph runs, each as its node
configures it, tick by tick on one sim-time axis:

* the simulator core (`safety_sim`) steps its physics (2 ms) with the scenario's parameters
  (`safety_tools.scenario.scenario_args`), lighting and object poses drawn by the seed as
  `hrrt trials` draws them (`randomize`), and the servo's `command_lookahead`;
* at the sim's `camera_rate` the detector core assesses the rendered frames as the node does
  (`hazard_detector_node._on_image`): the colour core `HazardDetector` with YOLO (where the
  model is installed) and the self-occlusion check, the second view (household: the room
  camera), and the depth intrusion core on every depth camera of the robot's configuration
  (`DepthWorker` + `join_depth`: depth sees a person of any appearance), with the node's
  parameters (`config/hazard_detector.yaml` and the robot's file) and k-of-n windows;
* the RMAUM decides on each assessment (`risk_mitigator.mitigator.RiskMitigator`, the installed
  model of the environment);
* at the executor's `control_rate` the arbiter and motion core (`TaskExecutor`, the robot's
  `config/task_executor*.yaml`, with speed and separation monitoring fed by the person distance
  of the assessments) ticks on the newest decision and the measured joints, and its command
  drives the arm through the sim's servo, stamped as the node stamps it;
* an operator question is answered at once by the auto-answer policy
  (`safety_reporter/config/auto_operator_policy.yaml`), as the graph's auto_operator answers.

It returns the trial's ground-truth `TrialSignals` (the columns `hrrt trials` records, sampled
at the sim's `joint_state_rate` like its GroundTruthSafety) and a dict of what happened: the
decisions, the executor's states and when they began, when each ground-truth hazard first held,
when the detector first raised each hazard and when the RMAUM first decided each action (which
`hrrt falsify --propose` routes a violation by), the judge's verdict (`trials.judge`, as a
full trial is judged), sim time, wall and CPU time, and the launch arguments that replay the
scenario on the full graph.

What it leaves out, compared with the full graph: DDS (no message latency, loss or reordering;
QoS and the publisher watches play no part), process scheduling (every part runs on time, in
order, on one thread but the depth worker's, which the loop waits for: no stalls, no late ticks,
no stale inputs unless `decision_latency` delays the decisions), the nodes' start-up (the sim
starts at t = 0 with everything ready, as wait_for_graph makes the graph do), the safety
reporter (its heartbeat never stops) and the operator's service round trip. YOLO runs on each
frame's own image (the node's sync mode; its default async mode uses the boxes of the newest
frame YOLO has finished). So a run here is an optimistic model of the graph: every violation
it finds must be confirmed on the full graph (`hrrt trials`, or the launch with the returned
`launch_arguments`) before it is reported, and a scenario it finds safe is not proven safe.
"""
from __future__ import annotations

import importlib
import math
import os
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from safety_tools.scenario import launch_arguments, scenario_args
from safety_tools.signals import TrialSignals
from safety_tools.trials import PERSON_HAZARD, signals_on

os.environ.setdefault('MUJOCO_GL', 'egl')

ROBOTS = {'lunar_habitat': 'imetro', 'household': 'valkyrie'}
#: s of sim time the loop runs on after the task ended (done or aborted), as the console lingers
LINGER = 1.0
#: s of sim time after which a scenario stops even if its task has not ended
MAX_DURATION = 90.0
GRIPPER_JOINT = 'gripper_joint'


def package_file(package: str, relative: str) -> Path:
    """Return a file of `package`: from its source tree where the package is imported from
    there (plain pytest), else from its installed share directory."""
    module = importlib.import_module(package)
    source = Path(module.__file__).resolve().parents[1] / relative
    if source.is_file():
        return source
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory(package)) / relative


def node_parameters(package: str, node: str, specs, robot_file: str = '') -> dict[str, Any]:
    """Return a node's parameters as the launch files give them: the declared defaults, its
    config/<node>.yaml and, if given, the robot's config file."""
    from safety_common.parameters import defaults, load_node_config

    params = defaults(specs)
    params.update(load_node_config(package_file(package, f'config/{node}.yaml'), node))
    if robot_file:
        params.update(load_node_config(package_file(package, f'config/{robot_file}'), node))
    return params


@dataclass
class _Decision:
    """A decision, and when the executor may see it (its stamp plus `decision_latency`)."""

    available: float
    view: Any
    action: str


class _Detector:
    """The hazard detector node's per-frame pipeline, on frames handed over directly."""

    def __init__(self, env: str, robot: str, yolo: bool):
        from hazard_detector.depth_intrusion import DepthIntrusionDetector, DepthSetup
        from hazard_detector.depth_worker import DepthRules, DepthWorker, choose_gl_backend
        from hazard_detector.detector import (HazardDetector, load_detector_config, load_yolo,
                                              self_occlusion_from_parameters)
        from hazard_detector.parameters import PARAMETERS
        from hazard_detector.views import SecondView
        from safety_common.paths import resolve_model_path

        choose_gl_backend()
        p = node_parameters('hazard_detector', 'hazard_detector', PARAMETERS,
                            f'hazard_detector_{robot}.yaml')
        self.params = p
        window = (p['confirm_window'], p['confirm_k_on'], p['confirm_k_off'])
        config = load_detector_config(p['colour_config']
                                      or package_file('hazard_detector',
                                                      f'config/colours_{env}.yaml'))
        self.colour = HazardDetector(config, window=window[0], k_on=window[1], k_off=window[2])
        self.yolo_problem = ''
        if yolo and p['use_yolo']:
            path = Path(p['yolo_model']) if p['yolo_model'] else \
                package_file('hazard_detector', 'models/hazard_yolo.onnx')
            if path.is_file():
                model, error = load_yolo(path, p['yolo_confidence'], p['yolo_iou'],
                                         p['yolo_backend'])
                self.colour.attach_yolo(model, error)
            else:
                self.yolo_problem = f'no YOLO model at {path}: colour blobs only'
        self.occlusion = None
        if p['self_model']:
            occlusion, error = self_occlusion_from_parameters(config, p)
            self.colour.attach_self_occlusion(occlusion, error)
            self.occlusion = occlusion
        self.second = self.second_detector = None
        if p['second_view_config']:
            second = load_detector_config(resolve_model_path(p['second_view_config']))
            self.second_detector = HazardDetector(second, window=window[0], k_on=window[1],
                                                  k_off=window[2])
            self.second = SecondView(p['second_view_name'], p['second_view_max_age'])
        path = p['depth_config'] or package_file('hazard_detector', f'config/depth_{env}.yaml')
        setup = DepthSetup.load(resolve_model_path(str(path)))
        core = replace(setup.config, max_invalid_fraction=p['depth_max_invalid_fraction'],
                       zone_min_fraction=p['depth_zone_min_fraction'])
        chosen = [c for c in p['depth_cameras'] if c]
        self.depth_cameras = tuple(c for c in setup.cameras if not chosen or c in chosen)
        self.main_depth_camera = setup.cameras[0]
        self.rules = DepthRules(p['depth_person_zone'], PERSON_HAZARD, p['depth_object_hazard'])
        self.worker = DepthWorker(setup.scene, {c: DepthIntrusionDetector(
            setup.zones, setup.swept_volume, core) for c in self.depth_cameras}, self.rules,
            window=window[0], k_on=window[1], k_off=window[2], name='fastloop_depth')
        error = self.worker.wait_ready(120.0)
        if error:
            self.worker.close()
            raise ValueError(f'depth set-up {path}: {error}')

    def set_joints(self, names, positions) -> None:
        """The joint state, as the node's joint_states subscription hands it on."""
        self.worker.set_joints(names, positions)
        if self.occlusion is not None:
            self.occlusion.set_joints(names, positions)

    def _table_hazard(self, name: str):
        from hazard_detector.detector import DetectedHazard

        return DetectedHazard.from_table(self.colour.knowledge, name, 'depth')

    @staticmethod
    def _assess(detector, rgb):
        from hazard_detector.detector import STATUS_ERROR, Assessment

        try:
            return detector.assess(rgb)
        except Exception as e:  # noqa: BLE001 - as the node: a failing detector is an ERROR
            detector.reset()
            return Assessment(STATUS_ERROR, f'detector failed: {e!r}')

    def assess(self, stamp: float, rgb: np.ndarray, second_rgb: np.ndarray | None,
               depth_frames: Mapping[str, tuple[np.ndarray, Any]]):
        """Return (the joined assessment, the nearest person's distance to the robot or None)
        of one instant's frames."""
        from hazard_detector.depth_worker import DepthFrame, depth_problem, join_depth
        from safety_sim.depth_sensor import DEPTH_ENCODING

        for camera, (depth, intrinsics) in depth_frames.items():
            self.worker.submit(DepthFrame(camera, stamp, depth, DEPTH_ENCODING, intrinsics))
        sizes = {self.main_depth_camera: rgb.shape[1::-1]}
        if self.second is not None:  # the sim publishes the extra views before the main one
            sizes[self.second.name] = second_rgb.shape[1::-1]
            self.second.update(stamp, self._assess(self.second_detector, second_rgb))
        assessment = self._assess(self.colour, rgb)
        if self.second is not None:
            assessment = self.second.join(stamp, assessment)
        if not self.worker.wait_idle(120.0):
            raise RuntimeError('the depth worker did not finish a frame within 120 s')
        results = {c: self.worker.latest(c) for c in self.depth_cameras}
        max_age = self.params['depth_max_age']
        near = [q for c, r in results.items() if not depth_problem(c, r, stamp, max_age)
                for q in r.persons]
        person = min(near, key=lambda q: q.min_distance_to_robot, default=None)
        joined = join_depth(stamp, assessment, results, max_age, self._table_hazard,
                            PERSON_HAZARD, self.params['depth_confirms_colour'],
                            self.params['depth_confirm_min_overlap'], self.main_depth_camera,
                            sizes, self.rules.person_zone)
        distance = None
        if person is not None and math.isfinite(person.min_distance_to_robot) \
                and any(h.name == PERSON_HAZARD for h in joined.hazards):
            distance = float(person.min_distance_to_robot)
        return joined, distance

    def close(self) -> None:
        self.worker.close()


@dataclass
class _Record:
    """What the loop saw, as the trial evaluator hears it on the graph."""

    t: list[float] = field(default_factory=list)
    distance: list[float] = field(default_factory=list)
    speed: list[float] = field(default_factory=list)
    truth: list[tuple[float, frozenset]] = field(default_factory=list)
    detections: list[tuple[float, bool]] = field(default_factory=list)
    statuses: list[Any] = field(default_factory=list)
    safety: list[Any] = field(default_factory=list)
    decisions: list[str] = field(default_factory=list)
    detector_messages: set[str] = field(default_factory=set)
    first_raised: dict[str, float] = field(default_factory=dict)  # hazard -> the detector's
    first_decided: dict[str, float] = field(default_factory=dict)  # action -> the RMAUM's


def _first_times(truth: list[tuple[float, frozenset]]) -> dict[str, float]:
    """Return when each ground-truth hazard was first true."""
    first: dict[str, float] = {}
    for t, names in truth:
        for name in names:
            first.setdefault(name, round(t, 3))
    return first


def _signals(rec: _Record) -> TrialSignals:
    return signals_on(np.asarray(rec.t), np.asarray(rec.distance), np.asarray(rec.speed),
                      rec.truth, rec.statuses, rec.detections)


def _make_sim(env: str, scenario: str, seed: int, sim_params: dict, randomize: bool):
    from safety_sim.household import HouseholdSim
    from safety_sim.parameters import scene_kwargs, validate
    from safety_sim.simulation import LunarHabitatSim

    p = dict(sim_params, scenario=scenario, seed=int(seed), randomize_lighting=randomize,
             randomize_objects=randomize)
    reasons = validate(p)
    if reasons:
        raise ValueError('; '.join(reasons))
    common = dict(seed=p['seed'], scenario=scenario, camera_width=p['camera_width'],
                  camera_height=p['camera_height'], lighting_scale=p['lighting_scale'],
                  randomize_lighting=randomize, randomize_objects=randomize,
                  appearance=p['appearance'], **scene_kwargs(p))
    if env == 'household':
        sim = HouseholdSim(person_entry_time=p['astronaut_entry_time'], **common)
    else:
        sim = LunarHabitatSim(astronaut_entry_time=p['astronaut_entry_time'], **common)
    sim.servo.lookahead = p['command_lookahead']
    sim.configure_depth(noise_seed=p['depth_noise_seed'])
    return sim, p


def _steps(period: float, timestep: float, what: str) -> int:
    n = int(round(period / timestep))
    if n < 1 or abs(n * timestep - period) > 1e-9:
        raise ValueError(f'{what} period {period} s is not a whole number of physics steps '
                         f'({timestep} s)')
    return n


def run_scenario(env: str, scenario_name: str, seed: int, values: Mapping[str, Any],
                 *, duration: float | None = None, randomize: bool = True, yolo: bool = True,
                 decision_latency: float = 0.0,
                 progress: Callable[[str], None] | None = None) -> tuple[TrialSignals, dict]:
    """Run one scenario of `env` in one process; return its TrialSignals and what happened.

    `values` is a point of `safety_tools.scenario.SEARCH_SPACE[env]` (names left out are drawn
    by `seed`). `duration` cuts the run at that sim time (default: `LINGER` after the task
    ends, at most `MAX_DURATION`); `randomize` draws lighting and object poses from the seed
    as `hrrt trials` does; `yolo` attaches the installed YOLO model as the node does;
    `decision_latency` (s) delays each decision before the executor sees it (0: at once).
    `progress` is called with a line every 5 s of sim time. ValueError for a bad input.
    """
    from hazard_detector.depth_intrusion import Intrinsics
    from hazard_detector.detector import STATUS_ERROR
    from hrrt.knowledge import load_environment
    from risk_mitigator.mitigator import (STATUS_OK, HazardInput, RiskMitigator,
                                          merge_confidences)
    from risk_mitigator.model_check import load_checked_model
    from risk_mitigator.parameters import PARAMETERS as MITIGATOR_PARAMETERS
    from safety_reporter.operator_policy import load_policy
    from safety_tools.trials import (LAUNCH_FILES, Observations, SafetySample, Status,
                                     TrialResult, detector_message, judge)
    from task_executor.arbitration import Arbiter, DecisionView, State
    from task_executor.executor import TaskExecutor
    from task_executor.kinematics import TcpJacobian
    from task_executor.parameters import PARAMETERS as EXECUTOR_PARAMETERS
    from task_executor.parameters import SEPARATION_OWN, SEPARATION_PREFIX
    from task_executor.separation import (SEPARATION_PARAMETERS, SeparationMonitor,
                                          SeparationParameters)
    from task_executor.task import load_task

    if env not in ROBOTS:
        raise ValueError(f'unknown environment {env!r}; expected one of {list(ROBOTS)}')
    if duration is not None and not (math.isfinite(duration) and duration > 0):
        raise ValueError(f'duration must be a positive number of sim seconds, got {duration}')
    if not (math.isfinite(decision_latency) and 0.0 <= decision_latency <= 5.0):
        raise ValueError(f'decision_latency must lie in 0 .. 5 s, got {decision_latency}')
    from safety_sim.parameters import ENVIRONMENTS, PARAMETERS as SIM_PARAMETERS

    if scenario_name not in ENVIRONMENTS[env]:
        raise ValueError(f'unknown {env} scenario {scenario_name!r}; expected one of '
                         f'{list(ENVIRONMENTS[env])}')
    robot = ROBOTS[env]
    args = scenario_args(env, values)
    from safety_common.parameters import defaults as spec_defaults

    sim_params = {**spec_defaults(SIM_PARAMETERS), **args}
    wall0, cpu0 = time.perf_counter(), time.process_time()

    sim, p = _make_sim(env, scenario_name, seed, sim_params, randomize)
    detector = None
    try:
        detector = _Detector(env, robot, yolo)
        mp = node_parameters('risk_mitigator', 'risk_mitigator', MITIGATOR_PARAMETERS)
        model_path = mp['model_path'] or package_file('risk_mitigator', f'models/{env}.json')
        threshold = mp['risk_threshold'] if mp['risk_threshold'] >= 0.0 else None
        mitigator = RiskMitigator(load_checked_model(model_path, env), threshold)
        ep = node_parameters('task_executor', 'task_executor', EXECUTOR_PARAMETERS,
                             f'task_executor_{robot}.yaml')
        task = load_task(ep['task_file'] or package_file('task_executor',
                                                         f'config/{robot}_task.yaml'))
        kinematics = (TcpJacobian(ep['kinematics_model'], task.joint_names, ep['tcp_site'])
                      if ep['kinematics_model'] else None)
        separation = SeparationMonitor(SeparationParameters(**{
            s.name: ep[s.name if s.name in SEPARATION_OWN else SEPARATION_PREFIX + s.name]
            for s in SEPARATION_PARAMETERS})) if ep['ssm_enabled'] else None
        policy = load_policy(package_file('safety_reporter',
                                          'config/auto_operator_policy.yaml'))
        load_environment(env)  # the judge's hazard table: fail before the run, not after

        dt = sim.timestep
        n_camera = _steps(1.0 / p['camera_rate'], dt, 'camera')
        n_joint = _steps(1.0 / p['joint_state_rate'], dt, 'joint state')
        n_control = _steps(1.0 / ep['control_rate'], dt, 'control')
        end_step = int(round((duration if duration is not None else MAX_DURATION) / dt))
        rec = _Record()
        pending: list[_Decision] = []
        decision = None
        executor = None
        last_tick = None
        last_ee = None
        ee_speed = 0.0
        asked = 0
        ended_at = None
        frames = 0
        next_progress = 5.0
        perception = 0.0  # CPU s of the cameras, detector and RMAUM
        cpu_setup = time.process_time() - cpu0  # loading the scene, the models, the renderers
        step = 0
        while step <= end_step:
            now = step * dt
            if step % n_joint == 0:  # joint_states, end-effector pose and the safety truth
                names, q = sim.joint_positions()
                detector.set_joints(names, q)
                ee, _ = sim.end_effector_pose()
                if last_ee is not None and now > last_ee[0]:
                    ee_speed = float(np.linalg.norm(ee - last_ee[1]) / (now - last_ee[0]))
                last_ee = (now, ee)
                distance, _ = sim.safety.human_separation()
                speed = sim.end_effector_speed()
                rec.t.append(now)
                rec.distance.append(distance)
                rec.speed.append(speed)
                rec.safety.append(SafetySample(now, distance, speed,
                                               tuple(sim.safety.take_contacts())))
            if step % n_camera == 0:  # the cameras, the ground truth, the detector, the RMAUM
                c0 = time.process_time()
                frames += 1
                rec.truth.append((now, frozenset(sim.ground_truth_hazards())))
                second = (sim.render_camera(detector.second.name)
                          if detector.second is not None else None)
                depth = {}
                for camera in detector.depth_cameras:
                    k = sim.camera_info(camera)
                    depth[camera] = (sim.render_depth(camera),
                                     Intrinsics(k.width, k.height, k.fx, k.fy, k.cx, k.cy))
                assessment, person = detector.assess(now, sim.render_camera(), second, depth)
                if assessment.message:
                    rec.detector_messages.add(detector_message(assessment.message))
                rec.detections.append((now, any(h.name == PERSON_HAZARD
                                                for h in assessment.hazards)))
                for h in assessment.hazards:
                    rec.first_raised.setdefault(h.name, now)
                record = mitigator.decide(HazardInput(
                    assessment.status, assessment.message,
                    merge_confidences((h.name, float(h.confidence)) for h in assessment.hazards),
                    env))
                rec.decisions.append(record.action)
                rec.first_decided.setdefault(record.action, now)
                pending.append(_Decision(now + decision_latency, DecisionView(
                    record.action, record.mitigate, record.status == STATUS_OK, now,
                    record.explanation), record.action))
                if separation is not None and assessment.status != STATUS_ERROR:
                    unmeasured = person is None and any(h.name == PERSON_HAZARD
                                                        for h in assessment.hazards)
                    if not (unmeasured and separation.tracking):
                        separation.observe(now, person)
                perception += time.process_time() - c0
            if step % n_control == 0:  # the executor's control tick
                while pending and pending[0].available <= now + 1e-9:
                    decision = pending.pop(0).view
                names, q = sim.joint_positions()
                joint = dict(zip(names, q))
                measured = [float(joint[n]) for n in task.joint_names]
                if executor is None:
                    executor = TaskExecutor(
                        task, Arbiter(len(task.actions), ep['stale_timeout'],
                                      ep['slow_speed_scale'], ep['retreat_speed_scale'],
                                      ep['pause_dwell'], ep['operator_timeout'],
                                      tuple(a.name for a in task.actions)),
                        start=measured, max_velocity=ep['max_joint_velocity'],
                        max_acceleration=ep['max_joint_acceleration'],
                        lever_arms=ep['tcp_lever_arms'], stop_time=ep['stop_time'],
                        tcp_speed_model=kinematics.speed if kinematics else None,
                        max_tick_time=ep['max_tick_time'])
                    rec.statuses.append(Status(now, 'idle'))
                else:
                    verdict = (separation.assess(now) if separation is not None
                               and separation.tracking else None)
                    command = executor.tick(now, now - last_tick, decision, measured, ee_speed,
                                            '', measured, verdict)
                    sim.set_joint_targets(
                        dict(zip([*command.joint_names, GRIPPER_JOINT],
                                 [*command.positions, command.gripper])),
                        dict(zip([*command.joint_names, GRIPPER_JOINT],
                                 [*command.velocities, 0.0])), stamp=now)
                    arbiter = executor.arbiter
                    question = arbiter.question
                    if question is not None and question.episode != asked \
                            and arbiter.state == State.WAITING_FOR_OPERATOR:
                        asked = question.episode
                        answer = policy.answer(question.kind, question.mitigation)
                        arbiter.operator_answered(question.episode, answer.answer, True,
                                                  answer.note, now)
                    rec.statuses.append(Status(
                        now, State(arbiter.state).name.lower(), arbiter.active_mitigation,
                        question.question if question is not None else '',
                        arbiter.answer if question is not None else '',
                        executor.current_action))
                    if ended_at is None and arbiter.is_terminal:
                        ended_at = now
                last_tick = now
            if duration is None and ended_at is not None and now >= ended_at + LINGER - 1e-9:
                break
            if progress is not None and now >= next_progress:
                progress(f'{env}/{scenario_name} seed {seed}: {now:.0f} s sim, '
                         f'{rec.statuses[-1].state if rec.statuses else "starting"}')
                next_progress += 5.0
            nxt = min((step // n + 1) * n for n in (n_joint, n_camera, n_control))
            if nxt > end_step:
                break
            sim.step(nxt - step)
            step = nxt
        sim_time = step * dt
    finally:
        if detector is not None:
            detector.close()
        sim.close()
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0

    signals = _signals(rec)
    obs = Observations(truth=rec.truth, safety=rec.safety, decisions=rec.decisions,
                       statuses=rec.statuses, detector=rec.detector_messages)
    lighting = sim.lighting
    result = judge(env, obs, TrialResult(0, int(seed), scenario_name, round(lighting.scale, 3),
                                         tuple(round(v, 3) for v in lighting.tint)))
    first_state: dict[str, float] = {}
    for s in rec.statuses:
        first_state.setdefault(s.state, s.t)
    replay = [f'scenario:={scenario_name}', f'seed:={int(seed)}',
              f'randomize_lighting:={str(randomize).lower()}',
              f'randomize_objects:={str(randomize).lower()}', 'depth:=true',
              *launch_arguments(args)]
    happened = {
        'environment': env, 'scenario': scenario_name, 'seed': int(seed), 'values': dict(values),
        'decisions': result.decisions, 'states': result.states,
        'state_times': {k: round(v, 3) for k, v in first_state.items()},
        'hazards': result.hazards, 'verdict': asdict(result),
        'first_truth': _first_times(rec.truth),
        'first_raised': {k: round(v, 3) for k, v in rec.first_raised.items()},
        'first_decided': {k: round(v, 3) for k, v in rec.first_decided.items()},
        'frames': frames, 'sim_time': round(sim_time, 3), 'wall_time': round(wall, 3),
        'cpu_time': round(cpu, 3),
        'cpu_per_sim_second': round(cpu / sim_time, 4) if sim_time > 0 else None,
        'cpu_setup': round(cpu_setup, 3),
        'cpu_perception': round(perception, 3),
        'yolo': bool(yolo and detector is not None and detector.colour.yolo is not None),
        'decision_latency': decision_latency,
        'launch_file': LAUNCH_FILES[env],
        'launch_arguments': replay,
    }
    return signals, happened
