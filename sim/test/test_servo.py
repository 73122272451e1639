"""Setpoints moved on along their velocity (safety_sim.servo), alone and driving the arm."""
import numpy as np
import pytest

from safety_sim.servo import COMMAND_LOOKAHEAD, JointServo


def _servo(lookahead=0.04):
    return JointServo(np.array([-1.0, 0.0]), np.array([1.0, 0.5]), lookahead)


def test_target_moves_on_along_the_velocity_until_the_lookahead_ends():
    servo, ctrl = _servo(), np.zeros(2)
    servo.set({0: (0.1, 2.0)}, stamp=1.0)
    servo.apply(ctrl, 1.01)
    assert ctrl[0] == pytest.approx(0.12)
    servo.apply(ctrl, 1.2)  # no new setpoint: it stops 0.04 s after the last one
    assert ctrl[0] == pytest.approx(0.18)
    servo.apply(ctrl, 0.99)  # a stamp ahead of the sim's time: the setpoint itself
    assert ctrl[0] == pytest.approx(0.1)


def test_only_commanded_actuators_are_written_and_ranges_hold():
    servo, ctrl = _servo(), np.array([0.3, 0.25])
    servo.apply(ctrl, 5.0)
    assert ctrl.tolist() == [0.3, 0.25]  # nothing commanded yet: the keyframe's targets stay
    servo.set({1: (0.49, 1.0)}, stamp=5.0)
    servo.apply(ctrl, 5.03)
    assert ctrl.tolist() == [0.3, 0.5]
    servo.set({0: (-3.0, 0.0)}, stamp=5.0)
    servo.apply(ctrl, 5.03)
    assert ctrl[0] == -1.0


def test_without_velocity_a_setpoint_is_a_step():
    servo, ctrl = _servo(), np.zeros(2)
    servo.set({0: (0.4, 0.0)}, stamp=0.0)
    servo.apply(ctrl, 10.0)
    assert ctrl[0] == 0.4


def test_bad_setpoints_and_lookaheads_are_refused():
    servo, ctrl = _servo(), np.zeros(2)
    servo.set({0: (0.2, 0.0)}, stamp=0.0)
    with pytest.raises(ValueError, match='finite'):
        servo.set({0: (0.3, 0.0), 1: (0.1, float('nan'))}, stamp=0.0)
    servo.apply(ctrl, 0.0)
    assert ctrl.tolist() == [0.2, 0.0]  # the refused message took nothing
    with pytest.raises(ValueError, match='lookahead'):
        servo.lookahead = -0.01
    servo.reset()
    ctrl[:] = 0.7
    servo.apply(ctrl, 1.0)
    assert ctrl.tolist() == [0.7, 0.7]


def _window_speeds(make_sim, lookahead, joint='elbow_joint', rate=0.15):
    """Drive one joint at `rate` rad/s with 50 Hz setpoints, 30 % of them a 10 ms tick late."""
    sim = make_sim(seed=0, scenario='safe_stowage')
    sim.servo.lookahead = lookahead
    rng = np.random.default_rng(0)
    q0 = sim.joint_position_dict()[joint]
    due, poses = 0.0, []
    for tick in range(150):  # the sim node's 10 ms ticks
        now = sim.time
        if now >= due - 1e-9 and rng.random() >= 0.3:
            sim.set_joint_targets({joint: q0 + rate * now}, {joint: rate}, now)
            due = now + 0.02
        sim.step(5)
        if tick % 2:
            poses.append((sim.time, sim.end_effector_pose()[0].copy()))
    t = np.array([p[0] for p in poses])
    x = np.array([p[1] for p in poses])
    speeds = np.linalg.norm(x[2:] - x[:-2], axis=1) / (t[2:] - t[:-2])  # over 40 ms
    return speeds[20:]  # past the start-up


def test_the_arm_moves_smoothly_between_setpoints(make_sim):
    steps = _window_speeds(make_sim, 0.0)
    smooth = _window_speeds(make_sim, COMMAND_LOOKAHEAD)
    # as a staircase the end effector runs well over its steady speed in places ...
    assert steps.max() > 1.1 * np.median(steps)
    # ... moved on along the velocity it keeps it
    assert smooth.max() < 1.02 * np.median(smooth)
    assert np.median(smooth) == pytest.approx(np.median(steps), rel=0.02)
