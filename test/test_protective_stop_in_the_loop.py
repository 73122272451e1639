"""A protective stop on the simulated iMETRO arm, with the control loop stalled at the hold.

The executor (its configured limits and kinematics) drives the lunar scene's physics through
the scene's servo, tick by tick, as the graph does, but deterministically: the arm swings
toward the sample at full speed (about 0.8 m/s at the end effector) when a hold comes. The
loop may stall right then, as it did on a loaded 2-core CI machine (for 80-150 ms): the servo
moves the last setpoint on along its velocity for its lookahead, and the arm runs on. After a
stall the loop wakes either on a clock as old as its measurement ('stale': the command it
computes lands `stall` later) or on a fresh clock with a measurement 50 ms old ('fresh'). The
node offers no `brake_from` to a late loop ('none'); the executor must cope with one offered
from the stale measurement too ('offered': what the node did before it checked wall time).

Each stop must bring the end effector to rest without moving it back against its travel:
before the fix a late tick braked from where the arm had been, and the servo pulled iMETRO back
(up to 0.56 m/s in the graph; here up to 20 mm).
"""
import numpy as np
import pytest

from safety_common.parameters import load_node_config
from safety_sim.simulation import LunarHabitatSim
from task_executor.arbitration import CONTINUE, Arbiter, DecisionView
from task_executor.executor import TaskExecutor
from task_executor.kinematics import TcpJacobian
from task_executor.task import load_task
from test_parameter_files import ROOT

PERIOD = 0.02  # s, the control loop's 50 Hz
HOLD_AT = 2.5  # s of sim time: the arm swings at full speed
BACK_TOLERANCE = 0.005  # m the end effector may settle back (servo overshoot)
STILL = 0.01  # m/s


def _params():
    cfg = ROOT / 'src/task_executor/config'
    return {**load_node_config(cfg / 'task_executor.yaml', 'task_executor'),
            **load_node_config(cfg / 'task_executor_imetro.yaml', 'task_executor')}


class Loop:
    """The scene, the executor, and a history of the arm's state for stale measurements."""

    def __init__(self, offer_when_late: bool):
        p = _params()
        self.offer_when_late = offer_when_late
        self.task = load_task(ROOT / 'src/task_executor/config/imetro_task.yaml')
        self.sim = LunarHabitatSim(seed=1, scenario='safe_stowage', astronaut_entry_time=1e6)
        kinematics = TcpJacobian('package://safety_sim/scenes/lunar_habitat.xml',
                                 self.task.joint_names, p['tcp_site'])
        names = self.task.joint_names
        self.executor = TaskExecutor(
            self.task, Arbiter(len(self.task.actions), p['stale_timeout']),
            start=[self.sim.joint_position_dict()[n] for n in names],
            max_velocity=p['max_joint_velocity'], max_acceleration=p['max_joint_acceleration'],
            lever_arms=p['tcp_lever_arms'], stop_time=p['stop_time'],
            tcp_speed_model=kinematics.speed, max_tick_time=p['max_tick_time'])
        self.site = self.sim.model.site(p['tcp_site']).id
        self.history = [(0.0, self.arm())]
        self.ee = []  # (t, position, speed)
        self.last_tick = None

    def arm(self):
        q = self.sim.joint_position_dict()
        return [q[n] for n in self.task.joint_names]

    def arm_at(self, t):
        return min(self.history, key=lambda h: abs(h[0] - t))[1]

    def run_until(self, t_end):
        while self.sim.time < t_end - 1e-9:
            self.sim.step(1)
            self.history.append((self.sim.time, self.arm()))
            self.ee.append((self.sim.time, self.sim.data.site_xpos[self.site].copy(),
                            self.sim.end_effector_speed()))

    def tick(self, now, measured_at, late=False):
        measured = self.arm_at(measured_at)
        brake_from = not late or self.offer_when_late
        dt = 0.0 if self.last_tick is None else now - self.last_tick
        self.last_tick = now
        fault = 'the safety reports stopped' if now >= HOLD_AT - 1e-9 else ''
        return self.executor.tick(now, dt, DecisionView(CONTINUE, False, True, now), measured,
                                  0.0, fault, measured if brake_from else None)

    def apply(self, command, stamp):
        names = command.joint_names
        self.sim.set_joint_targets(dict(zip(names, command.positions)),
                                   dict(zip(names, command.velocities)), stamp=stamp)


def run(stall, mode, offer_when_late=False):
    loop = Loop(offer_when_late)
    with loop.sim:
        while loop.sim.time < HOLD_AT + 1.0:
            now = loop.sim.time
            if stall and abs(now - HOLD_AT) < 1e-9:
                if mode == 'stale':  # computed for `now` on a measurement of `now`, lands late
                    command = loop.tick(now, now, late=True)
                    loop.run_until(now + stall)
                    loop.apply(command, now)
                    t = now
                    while t + PERIOD < loop.sim.time:  # the backlog's ticks, at once
                        t += PERIOD
                        loop.apply(loop.tick(t, loop.sim.time), t)
                else:  # wakes `stall` late on a fresh clock, its measurement 50 ms old
                    loop.run_until(now + stall)
                    t = loop.sim.time
                    loop.apply(loop.tick(t, t - 0.05, late=True), t)
                loop.run_until((np.floor(loop.sim.time / PERIOD) + 1) * PERIOD)
                continue
            loop.apply(loop.tick(now, now), now)
            loop.run_until(now + PERIOD)
    return loop


@pytest.mark.parametrize('brake_from', ['none', 'offered'])
@pytest.mark.parametrize('mode', ['stale', 'fresh'])
@pytest.mark.parametrize('stall', [0.0, 0.04, 0.08, 0.12])
def test_a_stop_after_a_stall_never_moves_the_arm_back(stall, mode, brake_from):
    loop = run(stall, mode, offer_when_late=brake_from == 'offered')
    t = np.array([e[0] for e in loop.ee])
    position = np.array([e[1] for e in loop.ee])
    speed = np.array([e[2] for e in loop.ee])
    at_hold = np.searchsorted(t, HOLD_AT)
    assert speed[at_hold] > 0.6, 'the arm was not swinging fast at the hold'
    travel = position[at_hold] - position[at_hold - 10]  # direction over the last 20 ms
    travel /= np.linalg.norm(travel)
    along = (position[at_hold:] - position[at_hold]) @ travel
    back = float(np.max(np.maximum.accumulate(along) - along))
    assert back <= BACK_TOLERANCE, f'the end effector went {back * 1000:.0f} mm back'
    moving = t[at_hold:][speed[at_hold:] >= STILL]
    # at rest within the stall, the servo's lookahead and the stop (0.18 s without a stall)
    assert moving[-1] - HOLD_AT <= stall + 0.25, \
        f'still only {moving[-1] - HOLD_AT:.2f} s after the hold'
