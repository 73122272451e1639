"""Speed and separation monitoring beneath the mitigation: the executor core with the monitor.

The person is fed to a real SeparationMonitor (default terms: standing still S_p = 1.3308 m at
1.6 m/s, at full speed 1.8188 m; see test_separation.py) every 0.1 s, as the detector's frames
come; the executor ticks at 50 Hz. Two prismatic joints with lever arms 1: the end effector's
speed is |qdot_a| + |qdot_b| at most.
"""
import numpy as np
import pytest

from task_executor.arbitration import ABORT, CONTINUE, SLOW_DOWN, Arbiter, DecisionView, State
from task_executor.executor import TaskExecutor
from task_executor.separation import (FULL, REDUCED, STOP, SeparationMonitor,
                                      SeparationParameters)
from task_executor.task import Task, TaskAction

DT = 0.02  # s, one control tick
FRAME = 0.1  # s, one camera frame


def task(collaborative=False):
    return Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
                actions=(TaskAction('reach', (3.0, 0.0), 0.0, collaborative=collaborative),
                         TaskAction('back', (0.0, 0.0), 0.0)))


class Loop:
    """The executor and the monitor, ticked as the node ticks them."""

    def __init__(self, collaborative=False, monitored=True):
        t = task(collaborative)
        self.executor = TaskExecutor(t, Arbiter(len(t.actions), 0.3, pause_dwell=0.2),
                                     start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                                     max_acceleration=[4.0, 4.0], lever_arms=[1.0, 1.0])
        self.monitor = SeparationMonitor(SeparationParameters()) if monitored else None
        self.t = 0.0
        self.verdicts = []
        self.speeds = []  # commanded end-effector speed bound per tick

    def run(self, seconds, distance, action=CONTINUE, decision_stamp=None, ok=True):
        """Tick for `seconds` with the person at `distance` (m, None: nobody; callable of t);
        `ok` False: the mitigator's decisions are faults (its hold on a detector fault)."""
        for _ in range(int(round(seconds / DT))):
            self.t = round(self.t + DT, 9)
            d = distance(self.t) if callable(distance) else distance
            if self.monitor is not None and abs(self.t / FRAME - round(self.t / FRAME)) < 1e-6:
                self.monitor.observe(self.t, d)
            verdict = (self.monitor.assess(self.t)
                       if self.monitor is not None and self.monitor.tracking else None)
            self.verdicts.append(verdict)
            stamp = self.t if decision_stamp is None else decision_stamp
            command = self.executor.tick(self.t, DT, DecisionView(action, action != CONTINUE,
                                                                  ok, stamp),
                                         separation=verdict)
            self.speeds.append(float(np.sum(np.abs(command.velocities))))
        return self


def test_full_speed_while_the_person_is_beyond_the_protective_distance_at_full_speed():
    loop = Loop().run(1.5, 2.5)
    assert loop.verdicts[-1].kind == FULL and loop.verdicts[-1].speed_scale == 1.0
    assert loop.executor.arbiter.state == State.RUNNING
    assert max(loop.speeds) == pytest.approx(1.0)  # the joint's limit: the full speed


def test_a_reduced_speed_keeps_the_separation_above_the_protective_distance():
    loop = Loop().run(2.0, 1.6)  # between 1.3308 m (standing) and 1.8188 m (full speed)
    verdict = loop.verdicts[-1]
    assert verdict.kind == REDUCED and 0.0 < verdict.speed_scale < 1.0
    # S_p at the allowed speed is the separation: v = (1.6 - 1.3308) / 0.488
    assert verdict.speed == pytest.approx((1.6 - 1.3308) / 0.488, rel=1e-3)
    assert verdict.protective_distance == pytest.approx(1.6, abs=1e-6)
    assert loop.executor.arbiter.state == State.RUNNING
    assert max(loop.speeds[-50:]) <= verdict.speed + 1e-9
    assert min(loop.speeds[-50:]) > 0.5 * verdict.speed  # moving, not stopped


def test_a_protective_stop_when_even_standing_still_cannot_keep_the_separation():
    loop = Loop().run(1.0, 2.5)
    assert loop.speeds[-1] > 0.5
    loop.run(0.2, 1.2)  # inside 1.3308 m
    arbiter = loop.executor.arbiter
    assert arbiter.state == State.HOLDING
    assert arbiter.reason.startswith('holding: protective stop: a person is inside the '
                                     'protective separation distance')
    assert any(v is not None and v.kind == STOP for v in loop.verdicts[-10:])
    loop.run(0.12, 1.2)  # within the protective stop's stop_time (0.1 s)
    assert loop.executor.motion.is_stopped and loop.speeds[-1] == 0.0


def test_the_speed_scales_down_before_the_stop_on_a_straight_approach():
    # the person walks in at 1.0 m/s from 3 m; the executor slows before it stops
    loop = Loop().run(4.0, lambda t: max(0.3, 3.0 - 1.0 * t))
    kinds = [v.kind for v in loop.verdicts if v is not None]
    first_reduced, first_stop = kinds.index(REDUCED), kinds.index(STOP)
    assert kinds[0] == FULL and first_reduced < first_stop
    assert loop.executor.arbiter.state == State.HOLDING
    reduced = [s for v, s in zip(loop.verdicts, loop.speeds) if v is not None and v.kind == REDUCED]
    assert min(reduced) < 0.5 * max(loop.speeds)


def test_resumes_only_on_fresh_evidence_after_the_person_left():
    loop = Loop().run(1.0, 2.5).run(0.3, 1.0)
    assert loop.executor.arbiter.state == State.HOLDING
    held_at = loop.t
    # the person is gone, but no decision newer than the stop has come: still holding
    loop.run(0.5, None, decision_stamp=held_at - 0.05)
    assert loop.executor.arbiter.state == State.HOLDING and loop.speeds[-1] == 0.0
    loop.run(0.5, None)  # a fresh, safe assessment
    assert loop.executor.arbiter.state == State.RUNNING and loop.speeds[-1] > 0.0


def test_the_hand_over_is_bounded_by_power_and_force_limiting_not_separation():
    loop = Loop(collaborative=True).run(1.5, 0.4)  # a receiver within reach
    assert loop.executor.arbiter.state == State.RUNNING
    assert loop.executor.separation_exempt()
    limit = loop.executor.governor.limit * loop.executor.governor.margin  # 0.25 m/s PFL
    assert 0.5 * limit < max(loop.speeds) <= limit + 1e-9


def test_lower_velocities_is_the_monitored_speed():
    far = Loop().run(0.5, 2.5).run(1.5, 2.5, action=SLOW_DOWN)
    assert far.executor.arbiter.active_mitigation == SLOW_DOWN
    assert far.executor.arbiter.state == State.RUNNING
    assert max(far.speeds[-20:]) == pytest.approx(1.0)  # nobody near: full speed
    unmeasured = Loop(monitored=False).run(0.5, None).run(1.5, None, action=SLOW_DOWN)
    assert max(unmeasured.speeds[-20:]) <= 0.25 * 0.8 + 1e-9  # as without monitoring
    near = Loop().run(0.5, 2.5).run(1.5, 1.5, action=SLOW_DOWN)
    verdict = near.verdicts[-1]
    assert verdict.kind == REDUCED
    assert max(near.speeds[-20:]) <= verdict.speed + 1e-9


def test_an_abort_is_still_an_abort_even_with_the_person_inside_the_protective_distance():
    loop = Loop().run(1.0, 2.5).run(0.1, 1.0, action=ABORT)
    assert loop.executor.arbiter.state == State.PAUSED
    loop.run(1.0, 1.0, action=ABORT)  # the pause goes on to the retreat
    assert loop.executor.arbiter.state == State.MITIGATING
    assert loop.executor.separation_exempt()
    # the retreat runs under power and force limiting, as without monitoring
    assert 0.0 < max(loop.speeds[-10:]) <= 0.25 * 0.8 + 1e-9
    loop.run(20.0, 1.0, action=ABORT)
    assert loop.executor.arbiter.state == State.ABORTED and loop.executor.at_safe_pose()


def test_an_abort_decided_after_the_separation_stop_still_retreats():
    # the person is inside the protective distance before the abort is decided: the protective
    # stop holds first, then the fresh abort decision is followed (not held until they leave)
    loop = Loop().run(1.0, 2.5).run(0.3, 0.6)
    assert loop.executor.arbiter.state == State.HOLDING
    loop.run(1.0, 0.6, action=ABORT)  # the person stays beside the robot
    assert loop.executor.arbiter.state == State.MITIGATING
    loop.run(20.0, 0.6, action=ABORT)
    assert loop.executor.arbiter.state == State.ABORTED and loop.executor.at_safe_pose()


def test_an_abort_whose_pause_a_fault_interrupted_still_retreats():
    # the abort is decided with the person far off; before its pause ends, a detector fault
    # makes the mitigator hold, and the person comes inside the protective distance and stays:
    # once fresh abort decisions come again, the abort goes on to its retreat
    loop = Loop().run(1.0, 2.5).run(0.06, 2.5, action=ABORT)
    assert loop.executor.arbiter.state == State.PAUSED
    loop.run(0.1, 0.6, action=ABORT, ok=False)
    assert loop.executor.arbiter.state == State.HOLDING and not loop.executor.arbiter.aborting
    loop.run(1.0, 0.6, action=ABORT)
    assert loop.executor.arbiter.state == State.MITIGATING
    loop.run(20.0, 0.6, action=ABORT)
    assert loop.executor.arbiter.state == State.ABORTED and loop.executor.at_safe_pose()


def test_a_separation_stop_still_holds_a_mitigation_already_under_way():
    # lower velocities already active, the person comes too close: the stop holds, the same
    # decision again does not lift it
    loop = Loop().run(0.5, 2.5).run(1.5, 2.5, action=SLOW_DOWN)
    assert loop.executor.arbiter.state == State.RUNNING
    loop.run(1.0, 0.6, action=SLOW_DOWN)
    assert loop.executor.arbiter.state == State.HOLDING and loop.speeds[-1] == 0.0


def test_a_pause_brakes_within_the_stop_time_when_the_person_is_too_close():
    def stopping_time(distance):
        loop = Loop().run(1.0, 2.5)
        assert loop.speeds[-1] == pytest.approx(1.0)
        start = len(loop.speeds)
        loop.run(1.0, distance, action=ABORT)
        assert loop.executor.arbiter.state in (State.PAUSED, State.MITIGATING)
        stop = next((i for i in range(start, len(loop.verdicts))
                     if loop.verdicts[i].kind == STOP), start)
        return DT * next(i for i, v in enumerate(loop.speeds[stop:]) if v == 0.0)

    # from the stop verdict: 1 m/s at 4 m/s^2 takes 0.25 s, the protective stop 0.1 s
    assert stopping_time(1.0) <= 0.1 + 1e-9
    assert stopping_time(2.5) > 0.1 + 2 * DT  # at the acceleration limits: about 0.25 s


def test_without_a_measured_distance_the_executor_is_unchanged():
    a, b = Loop(monitored=False), Loop()
    a.run(1.0, None).run(1.0, None, action=SLOW_DOWN)
    b.run(1.0, None).run(1.0, None, action=SLOW_DOWN)  # the monitor sees nobody
    assert all(v is None for v in b.verdicts)
    assert a.speeds == b.speeds
    assert a.executor.arbiter.reason == b.executor.arbiter.reason
