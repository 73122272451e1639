import numpy as np
import pytest

from task_executor.motion import JointMotion

VMAX = [0.5, 1.0]
AMAX = [1.0, 2.0]


def run(motion, target, dt=0.01, steps=2000, scale=1.0):
    positions, velocities = [], []
    for _ in range(steps):
        positions.append(motion.step(dt, target, scale))
        velocities.append(motion.velocity.copy())
    return np.array(positions), np.array(velocities)


def test_reaches_target_without_exceeding_limits():
    motion = JointMotion(VMAX, AMAX, [0.0, 0.0])
    positions, _ = run(motion, [0.8, -1.5])
    assert np.allclose(positions[-1], [0.8, -1.5])
    # limits hold for the commanded positions themselves (finite differences)
    velocities = np.diff(np.vstack([[0.0, 0.0], positions]), axis=0) / 0.01
    assert np.all(np.abs(velocities) <= np.array(VMAX) + 1e-9)
    accelerations = np.diff(np.vstack([[0.0, 0.0], velocities]), axis=0) / 0.01
    assert np.all(np.abs(accelerations) <= np.array(AMAX) + 1e-6)
    assert motion.is_stopped


def test_joints_move_synchronised_along_a_line():
    motion = JointMotion(VMAX, AMAX, [0.0, 0.0])
    positions, _ = run(motion, [0.4, 0.8], steps=300)
    ratios = positions[5:, 1] / positions[5:, 0]
    assert np.allclose(ratios, 2.0, atol=0.05)


def test_speed_scale_limits_velocity():
    motion = JointMotion(VMAX, AMAX, [0.0, 0.0])
    _, velocities = run(motion, [2.0, 0.0], steps=400, scale=0.25)
    assert np.max(np.abs(velocities[:, 0])) <= 0.125 + 1e-9


def test_stop_request_decelerates_to_standstill_within_braking_distance():
    motion = JointMotion(VMAX, AMAX, [0.0, 0.0])
    run(motion, [5.0, 0.0], steps=100)  # cruising at 0.5 m/s
    assert motion.velocity[0] == pytest.approx(0.5)
    start = motion.position[0]
    positions, velocities = run(motion, None, steps=100)
    assert motion.is_stopped
    # v^2 / 2a = 0.125 m, plus one tick of discretisation
    assert positions[-1, 0] - start <= 0.125 + 0.5 * 0.01 + 1e-9


@pytest.mark.parametrize('vmax, amax, start', [
    ([0.5], [1.0, 1.0], [0.0, 0.0]),
    ([0.0, 1.0], [1.0, 1.0], [0.0, 0.0]),
    ([1.0, 1.0], [1.0, 1.0], [float('nan'), 0.0]),
])
def test_rejects_bad_limits(vmax, amax, start):
    with pytest.raises(ValueError):
        JointMotion(vmax, amax, start)


def test_governor_cuts_at_once_and_rises_slowly():
    from task_executor.motion import TcpSpeedGovernor

    governor = TcpSpeedGovernor(limit=0.25, margin=0.8, start=0.15, rise=1.04)
    assert governor.scale(False, 1.0) == 1.0
    assert governor.scale(True, 0.0) == pytest.approx(0.156)
    assert governor.scale(True, 0.4) == pytest.approx(0.156 * 0.2 / 0.4)
    for _ in range(200):
        governor.scale(True, 0.1)
    assert governor.scale(True, 0.1) == 1.0
    assert governor.scale(False, 0.1) == 1.0 and governor.scale(True, 0.0) < 0.2


def test_rejects_lever_arms_of_the_wrong_length_or_sign():
    with pytest.raises(ValueError, match='lever arms'):
        JointMotion(VMAX, AMAX, [0.0, 0.0], [1.0])
    with pytest.raises(ValueError, match='lever arms'):
        JointMotion(VMAX, AMAX, [0.0, 0.0], [1.0, -0.2])


def test_tcp_limit_bounds_the_summed_lever_arm_speed():
    arms = np.array([0.9, 0.3])
    motion = JointMotion(VMAX, AMAX, [0.0, 0.0], arms)
    peak = 0.0
    for _ in range(2000):
        motion.step(0.01, [1.0, -1.0], 1.0, tcp_limit=0.2)
        peak = max(peak, float(np.dot(arms, np.abs(motion.velocity))))
    assert np.allclose(motion.position, [1.0, -1.0])
    assert 0.19 < peak <= 0.2 + 1e-9
