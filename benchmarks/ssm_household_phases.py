"""Where speed and separation monitoring could speed up Valkyrie's hand-off, phase by phase.

    source scripts/env.sh && python benchmarks/ssm_household_phases.py [--seeds 7101:7111]
                                                                       [--json out.json]

Every action of Valkyrie's household task is collaborative: the receiver stands within reach
from the start, so power and force limiting bounds the end effector at 0.25 m/s whatever the
detector sees. This measures what speed and separation monitoring (SSM) would allow instead,
and what the executor's Jacobian speed model alone gives.

The executor core (Valkyrie's configured limits, fresh continue_task decisions at 50 Hz) drives
the household scene's physics through the whole `safe_handoff` task, per seed (object poses
drawn from the seed), twice: with the per-joint lever arms that bound the end-effector speed
today, and with the arm's Jacobian (`kinematics_model`: the household MJCF). Each tick records
the action, the end-effector speed and the receiver's true smallest distance to the robot
(`mj_geomDistance`, uncapped). A `SeparationMonitor` with Valkyrie's measured terms reads that
distance at the camera's 10 Hz, as if the detector measured it without error (Z_d covers the
error): its verdict (full, reduced, stop) is what SSM would let the robot do in that phase had
the action not been collaborative. Sim time only: the figures do not depend on the machine's
load. An analysis, not a test.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
for path in ('src/safety_common', 'src/task_executor', 'sim'):
    sys.path.insert(0, str(ROOT / path))

from safety_sim.household import HouseholdSim  # noqa: E402
from task_executor.arbitration import CONTINUE, Arbiter, DecisionView, State  # noqa: E402
from task_executor.executor import TaskExecutor  # noqa: E402
from task_executor.kinematics import TcpJacobian  # noqa: E402
from task_executor.separation import SeparationMonitor  # noqa: E402
from task_executor.task import load_task  # noqa: E402

sys.path.insert(0, str(ROOT / 'src/task_executor/tools'))
from ssm_figure import robot_parameters  # noqa: E402

from bench_protective_stop import _params  # noqa: E402

PERIOD = 0.02  # s, the control loop's 50 Hz
CAMERA_PERIOD = 0.1  # s, the detector's 10 Hz
TIME_LIMIT = 120.0  # s of sim time a task may take
MODELS = ('lever arms', 'Jacobian')


def run_task(seed: int, speed_model: str) -> dict:
    """Run the hand-off once; return per tick (t, action, end-effector speed, distance, SSM)."""
    p = _params('valkyrie')
    task = load_task(ROOT / 'src/task_executor/config/valkyrie_task.yaml')
    kinematics = (TcpJacobian('package://safety_sim/scenes/household.xml', task.joint_names,
                              p['tcp_site']) if speed_model == 'Jacobian' else None)
    monitor = SeparationMonitor(robot_parameters('task_executor_valkyrie.yaml'))
    with HouseholdSim(seed=seed, scenario='safe_handoff', person_entry_time=1e6,
                      randomize_objects=True) as sim:
        sim.safety.distmax = 10.0  # the figure needs distances beyond S_p at full speed

        def arm():
            q = sim.joint_position_dict()
            return [q[n] for n in task.joint_names]

        executor = TaskExecutor(
            task, Arbiter(len(task.actions), p['stale_timeout']), start=arm(),
            max_velocity=p['max_joint_velocity'], max_acceleration=p['max_joint_acceleration'],
            lever_arms=p['tcp_lever_arms'], stop_time=p['stop_time'],
            tcp_speed_model=kinematics.speed if kinematics else None,
            max_tick_time=p['max_tick_time'])
        ticks, last_ee, ee_speed, next_frame, verdict = [], None, 0.0, 0.0, None
        while sim.time < TIME_LIMIT and executor.arbiter.state not in (State.DONE,
                                                                       State.ABORTED):
            now = sim.time
            ee, _ = sim.end_effector_pose()
            if last_ee is not None and now > last_ee[0]:
                ee_speed = float(np.linalg.norm(ee - last_ee[1]) / (now - last_ee[0]))
            last_ee = (now, ee)
            distance, _ = sim.safety.human_separation()
            if now >= next_frame - 1e-9:
                monitor.observe(now, distance)
                next_frame += CAMERA_PERIOD
            verdict = monitor.assess(now)
            # the task's own speed governs (collaborative: power and force limiting); the
            # verdict is recorded, not applied
            command = executor.tick(now, PERIOD, DecisionView(CONTINUE, False, True, now),
                                    arm(), ee_speed, '', arm())
            names = command.joint_names
            sim.set_joint_targets(dict(zip(names, command.positions)),
                                  dict(zip(names, command.velocities)), stamp=now)
            ticks.append((now, executor.current_action, sim.end_effector_speed(), distance,
                          verdict.kind, verdict.speed_scale))
            sim.step_for(PERIOD)
        done = executor.arbiter.state == State.DONE
    return {'seed': seed, 'speed_model': speed_model, 'done': done,
            'task_time': round(ticks[-1][0], 2) if ticks else None, 'ticks': ticks}


def phases(runs: list[dict]) -> list[dict]:
    """Per action, over the runs: its time, the receiver's distance and SSM's verdicts."""
    order = list(dict.fromkeys(t[1] for r in runs for t in r['ticks']))
    rows = []
    for action in order:
        times, low, mid, vmax, verdicts = [], [], [], [], {'full': 0, 'reduced': 0, 'stop': 0,
                                                           'hold': 0}
        for r in runs:
            ticks = [t for t in r['ticks'] if t[1] == action]
            if not ticks:
                continue
            times.append(len(ticks) * PERIOD)
            low.append(min(t[3] for t in ticks))
            mid.append(statistics.median(t[3] for t in ticks))
            vmax.append(max(t[2] for t in ticks))
            for t in ticks:
                verdicts[t[4]] += 1
        total = sum(verdicts.values()) or 1
        rows.append({'action': action, 'time_s_median': round(statistics.median(times), 2),
                     'distance_min_m': round(min(low), 3),
                     'distance_median_m': round(statistics.median(mid), 3),
                     'ee_speed_max_m_s': round(max(vmax), 3),
                     **{f'ssm_{k}_share': round(v / total, 3) for k, v in verdicts.items()}})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--seeds', default='7101:7111',
                        help='LO:HI, the scene seeds (object poses) LO..HI-1 (default 7101:7111)')
    parser.add_argument('--json', help='write the results here')
    args = parser.parse_args()
    lo, hi = (int(v) for v in args.seeds.split(':'))
    params = robot_parameters('task_executor_valkyrie.yaml')
    result = {'seeds': [lo, hi], 'protective_distance_standing_m': round(
        params.protective_distance(0.0, params.human_speed), 3),
        'protective_distance_full_speed_m': round(
            params.protective_distance(params.full_speed, params.human_speed), 3),
        'models': {}}
    for model in MODELS:
        runs = []
        for seed in range(lo, hi):
            runs.append(run_task(seed, model))
            print(f'{model}: seed {seed}: {"done" if runs[-1]["done"] else "NOT DONE"} in '
                  f'{runs[-1]["task_time"]} s', file=sys.stderr, flush=True)
        times = [r['task_time'] for r in runs if r['done']]
        result['models'][model] = {
            'done': f'{len(times)} of {len(runs)}',
            'task_time_s_median': round(statistics.median(times), 2) if times else None,
            'task_times_s': [r['task_time'] for r in runs], 'phases': phases(runs)}
    base = result['models']['lever arms']['task_time_s_median']
    fast = result['models']['Jacobian']['task_time_s_median']
    result['jacobian_speed_up'] = round(base / fast, 2) if base and fast else None
    print(f"Valkyrie's hand-off, seeds {lo}-{hi - 1}: S_p {result['protective_distance_standing_m']} m "
          f"standing, {result['protective_distance_full_speed_m']} m at full speed")
    for model, m in result['models'].items():
        print(f"\n{model}: task done {m['done']}, median {m['task_time_s_median']} s\n")
        print('| action | time s (median) | receiver distance min / median m | end effector max '
              'm/s | SSM full / reduced / stop |')
        print('|---|---|---|---|---|')
        for r in m['phases']:
            print(f"| {r['action']} | {r['time_s_median']} | {r['distance_min_m']} / "
                  f"{r['distance_median_m']} | {r['ee_speed_max_m_s']} | "
                  f"{100 * r['ssm_full_share']:.0f} / {100 * r['ssm_reduced_share']:.0f} / "
                  f"{100 * (r['ssm_stop_share'] + r['ssm_hold_share']):.0f} % |")
    print(f"\nThe Jacobian alone: {result['jacobian_speed_up']}x faster at the median.")
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1) + '\n')


if __name__ == '__main__':
    main()
