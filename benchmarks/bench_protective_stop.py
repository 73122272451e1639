"""Benchmark the protective stop of a simulated robot: from stale input or a fault to rest.

    python benchmarks/bench_protective_stop.py [--robot imetro|valkyrie] [--stops 210]
                                               [--seed 211] [--json out.json] [--quick]

The executor (the robot's configured limits and kinematics) drives the scene's physics through
the scene's servo tick by tick, as test/test_protective_stop_in_the_loop.py does, through the
robot's whole task again and again: iMETRO's sample stowage in the lunar scene, or Valkyrie's
tool hand-off in the household (every action collaborative, so at the reduced end-effector
speed, with nobody in the room to see). While the arm moves, a stop comes: either the decisions
stop (their stamp freezes; the input is stale `stale_timeout` after the last one) or a FAULT
decision comes (a detector fault). Each stop is timed from that instant (the stale instant, or
the fault's tick) to the end effector's speed staying below 0.01 m/s until the task resumes,
1 s later: the quantity test/graph/test_fault_injection_graph.py bounds by 0.3 s on the graph.

The control loop runs on time, or stalls at the stop for 40, 80 or 120 ms, as it did on a
loaded 2-core CI machine: waking on a clock as old as its measurement (the command it computes
lands late, then the backlog's ticks come at once) or on a fresh clock with a measurement 50 ms
old (no `brake_from`). Each stop draws its loop condition and trigger from the seed; the
report gives p50, p99 and max per condition and over all stops. Sim time only: the figures do
not depend on the machine's load. A benchmark, not a test: nothing here passes or fails.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
for path in ('src/safety_common', 'src/task_executor', 'sim'):
    sys.path.insert(0, str(ROOT / path))

from safety_common.parameters import load_node_config  # noqa: E402
from safety_sim.household import HouseholdSim  # noqa: E402
from safety_sim.simulation import LunarHabitatSim  # noqa: E402
from task_executor.arbitration import CONTINUE, Arbiter, DecisionView, State  # noqa: E402
from task_executor.executor import TaskExecutor  # noqa: E402
from task_executor.kinematics import TcpJacobian  # noqa: E402
from task_executor.task import load_task  # noqa: E402

from targets import TARGETS, row  # noqa: E402

PERIOD = 0.02  # s, the control loop's 50 Hz
STILL = 0.01  # m/s
#: m/s: a stop comes only while the end effector moves at least this fast: iMETRO's task runs
#: near 1 m/s; Valkyrie's collaborative actions, under the lever-arm bound, near 0.05 m/s
MOVING = {'imetro': 0.1, 'valkyrie': 0.03}
HOLD_FOR = 1.0  # s from the stop's start until fresh decisions let the task resume
MEASUREMENT_AGE = 0.05  # s: the measurement a loop waking on a fresh clock has
LOOPS = ('on time', 'stall 40 ms, old clock', 'stall 80 ms, old clock',
         'stall 120 ms, old clock', 'stall 40 ms, fresh clock', 'stall 80 ms, fresh clock',
         'stall 120 ms, fresh clock')
STALLS = {'on time': (0.0, '')} | {
    name: (int(name.split()[1]) / 1000.0, name.split(', ')[1].split()[0]) for name in LOOPS[1:]}
TRIGGERS = ('stale decisions', 'fault decision')


#: robot -> (its name in words, its scene's world with nobody about)
ROBOTS = {
    'imetro': ('iMETRO', lambda: LunarHabitatSim(seed=1, scenario='safe_stowage',
                                                 astronaut_entry_time=1e6)),
    'valkyrie': ('Valkyrie', lambda: HouseholdSim(seed=1, scenario='safe_handoff',
                                                  person_entry_time=1e6)),
}


def _params(robot: str) -> dict:
    cfg = ROOT / 'src/task_executor/config'
    return {**load_node_config(cfg / 'task_executor.yaml', 'task_executor'),
            **load_node_config(cfg / f'task_executor_{robot}.yaml', 'task_executor')}


class Run:
    """The robot's scene and the executor, stopped again and again while the arm moves."""

    def __init__(self, rng: np.random.Generator, robot: str = 'imetro'):
        p = _params(robot)
        self.rng = rng
        self.robot = robot
        self.stale_timeout = p['stale_timeout']
        self.task = load_task(ROOT / f'src/task_executor/config/{robot}_task.yaml')
        # the reduced speed's bound: the arm's Jacobian where the robot has a kinematics
        # model, else the executor's per-joint lever arms, as the node does
        self.kinematics = (TcpJacobian(p['kinematics_model'], self.task.joint_names,
                                       p['tcp_site']) if p.get('kinematics_model') else None)
        self.p = p
        self.sim: LunarHabitatSim | None = None
        self._new_world()

    def _new_world(self) -> None:
        if self.sim is not None:
            self.sim.close()
        p = self.p
        self.sim = ROBOTS[self.robot][1]()
        self.site = self.sim.model.site(p['tcp_site']).id
        self.executor = TaskExecutor(
            self.task, Arbiter(len(self.task.actions), p['stale_timeout']),
            start=self.arm(), max_velocity=p['max_joint_velocity'],
            max_acceleration=p['max_joint_acceleration'], lever_arms=p['tcp_lever_arms'],
            stop_time=p['stop_time'],
            tcp_speed_model=self.kinematics.speed if self.kinematics else None,
            max_tick_time=p['max_tick_time'])
        self.history = [(self.sim.time, self.arm())]
        self.ee: list[tuple[float, float]] = []  # (t, end-effector speed)
        self.last_tick: float | None = None

    def arm(self) -> list[float]:
        q = self.sim.joint_position_dict()
        return [q[n] for n in self.task.joint_names]

    def arm_at(self, t: float) -> list[float]:
        i = min(range(len(self.history) - 1, max(-1, len(self.history) - 200), -1),
                key=lambda k: abs(self.history[k][0] - t))
        return self.history[i][1]

    def run_until(self, t_end: float) -> None:
        while self.sim.time < t_end - 1e-9:
            self.sim.step(1)
            self.history.append((self.sim.time, self.arm()))
            self.ee.append((self.sim.time, self.sim.end_effector_speed()))
        del self.history[:-300]

    def tick(self, now: float, decision: DecisionView, measured_at: float,
             brake_from: bool) -> None:
        """Compute one command at `now` (it lands when `apply` says)."""
        measured = self.arm_at(measured_at)
        dt = 0.0 if self.last_tick is None else now - self.last_tick
        self.last_tick = now
        return self.executor.tick(now, dt, decision, measured, 0.0, '',
                                  measured if brake_from else None)

    def apply(self, command, stamp: float) -> None:
        names = command.joint_names
        self.sim.set_joint_targets(dict(zip(names, command.positions)),
                                   dict(zip(names, command.velocities)), stamp=stamp)

    def stop(self, trigger: str, loop: str) -> float:
        """Run the task until the arm moves, stop it, resume it; return the stop's time, s."""
        stall, clock = STALLS[loop]
        # run on fresh decisions until the arm moves fast, then a random while longer
        while True:
            if self.executor.arbiter.state == State.DONE:
                self._new_world()
            self._on_time(self._good(self.sim.time))
            if self.ee and self.ee[-1][1] >= MOVING[self.robot] and self.executor.arbiter.state \
                    == State.RUNNING and self.rng.random() < 0.1:
                break
        if trigger == 'stale decisions':
            # the last good decision's stamp, between the last tick and this one: the input
            # goes stale stale_timeout later
            last = self.sim.time - self.rng.uniform(0.0, PERIOD)
            frozen = self._good(last)
            while self.sim.time < last + self.stale_timeout - 1e-9:
                self._on_time(frozen)
            start = last + self.stale_timeout
            decision = frozen
        else:
            start = self.sim.time
            decision = DecisionView('hold', False, False, start, 'the detector failed')
        self.started = start
        resume = start + HOLD_FOR
        if stall:
            now = self.sim.time
            if clock == 'old':  # computed for `now` on a measurement of `now`, lands late
                command = self.tick(now, decision, now, brake_from=False)
                self.run_until(now + stall)
                self.apply(command, now)
                t = now
                while t + PERIOD < self.sim.time:  # the backlog's ticks, at once
                    t += PERIOD
                    self.apply(self.tick(t, decision, self.sim.time, brake_from=True), t)
            else:  # wakes `stall` late on a fresh clock, its measurement 50 ms old
                self.run_until(now + stall)
                t = self.sim.time
                self.apply(self.tick(t, decision, t - MEASUREMENT_AGE, brake_from=False), t)
            self.run_until((np.floor(self.sim.time / PERIOD + 1e-6) + 1) * PERIOD)
        first = len(self.ee)
        while self.sim.time < resume - 1e-9:
            self._on_time(decision)
        speeds = [(t, v) for t, v in self.ee[max(0, first - 400):] if t >= start - 1e-9]
        moving = [t for t, v in speeds if v >= STILL]
        return (max(moving) - start) if moving else 0.0

    def _good(self, stamp: float) -> DecisionView:
        return DecisionView(CONTINUE, False, True, stamp)

    def _on_time(self, decision: DecisionView) -> None:
        now = self.sim.time
        self.apply(self.tick(now, decision, now, brake_from=True), now)
        self.run_until(now + PERIOD)


def percentiles(values: list[float]) -> dict:
    """Return n, p50, p99 and max in ms."""
    v = np.asarray(values) * 1000.0
    return {'n': int(v.size), 'p50_ms': round(float(np.percentile(v, 50)), 1),
            'p99_ms': round(float(np.percentile(v, 99)), 1), 'max_ms': round(float(v.max()), 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--robot', choices=tuple(ROBOTS), default='imetro',
                        help='whose protective stop (default imetro)')
    parser.add_argument('--stops', type=int, default=210, help='stops to time')
    parser.add_argument('--seed', type=int, default=211,
                        help='draws each stop\'s moment, trigger and loop condition')
    parser.add_argument('--json', help='write the results here')
    parser.add_argument('--quick', action='store_true',
                        help='14 stops: checks that the script runs; not a measurement')
    args = parser.parse_args()
    if args.quick:
        args.stops = 14
    rng = np.random.default_rng(args.seed)
    run = Run(rng, args.robot)
    stops = []
    for i in range(args.stops):
        # every condition equally often, in a random order within each round
        if i % len(LOOPS) == 0:
            order = rng.permutation(len(LOOPS))
        loop = LOOPS[order[i % len(LOOPS)]]
        trigger = TRIGGERS[int(rng.integers(len(TRIGGERS)))]
        stops.append({'loop': loop, 'trigger': trigger, 'stop_s': run.stop(trigger, loop)})
    run.sim.close()
    rows = [{'loop': 'all', **percentiles([s['stop_s'] for s in stops])}]
    rows += [{'loop': loop, **percentiles([s['stop_s'] for s in stops if s['loop'] == loop])}
             for loop in LOOPS if any(s['loop'] == loop for s in stops)]
    over = sum(s['stop_s'] > 0.3 for s in stops)
    print(f'{len(stops)} protective stops of {ROBOTS[args.robot][0]} (seed {args.seed}): stale '
          'input or a fault to the end effector below 0.01 m/s, sim time')
    print()
    print('| control loop | stops | p50 ms | p99 ms | max ms |')
    print('|---|---|---|---|---|')
    for r in rows:
        print(f"| {r['loop']} | {r['n']} | {r['p50_ms']} | {r['p99_ms']} | {r['max_ms']} |")
    print()
    key = 'protective_stop_max' if args.robot == 'imetro' else f'protective_stop_max_{args.robot}'
    target = row(key, rows[0]['max_ms'],
                 f'{over} of {len(stops)} stops over 300 ms; p99 {rows[0]["p99_ms"]} ms')
    print(f"Target {TARGETS[key].text}: max {target['measured']} ms: "
          f"{target['verdict']}")
    if args.json:
        with open(args.json, 'w') as f:
            json.dump({'robot': args.robot, 'seed': args.seed, 'rows': rows, 'stops': stops,
                       'over_300_ms': over,
                       'targets': [target], 'quick': args.quick}, f, indent=2)


if __name__ == '__main__':
    main()
