"""A protective stop that a stalled control loop sends late ends where the driver holds the arm.

While the loop stalls, the scene's servo moves the last setpoint on for its lookahead and then
holds it: the arm is already stopping. A loop that wakes on a fresh clock must end the stop
there instead of ramping the command on from where it left it: before, a 120 ms stall let
iMETRO's end effector go from 0.10 m/s back up to 0.21 m/s. The in-the-loop harness of
test_protective_stop_in_the_loop drives the simulated arm.
"""
import numpy as np
import pytest

from task_executor.arbitration import CONTINUE, Arbiter, DecisionView, State
from task_executor.executor import TaskExecutor
from task_executor.task import Task, TaskAction
from test_protective_stop_in_the_loop import HOLD_AT, run

RISE = 0.02  # m/s the end effector may speed up again after the wake (the servo's settling)
TASK = Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
            actions=(TaskAction('reach', (3.0, 1.5), 0.0), TaskAction('back', (0.0, 0.0), 0.0)))


def _good(t):
    return DecisionView(CONTINUE, False, True, t)


@pytest.mark.parametrize('stall', [0.08, 0.12, 0.16])
def test_the_arm_stopping_during_a_stall_is_not_set_going_again(stall):
    loop = run(stall, 'fresh')
    t = np.array([e[0] for e in loop.ee])
    speed = np.array([e[2] for e in loop.ee])
    woke = np.searchsorted(t, HOLD_AT + stall - 1e-9)
    assert speed[woke] < 0.5 * speed[np.searchsorted(t, HOLD_AT)], \
        'the arm did not slow down during the stall'
    after = speed[woke:]
    rise = float(np.max(after - np.minimum.accumulate(after)))
    assert rise <= RISE, f'the end effector sped up by {rise:.3f} m/s after the loop woke'


@pytest.mark.parametrize('first', [True, False])
def test_a_late_tick_in_a_stop_ends_it_where_the_driver_holds_the_setpoint(first):
    """Later than max_tick_time, the driver has moved the last setpoint on for its lookahead
    and held it there: the command stops at that point, at once (first: the hold's first tick
    is the late one; else a tick while the stop ramps down)."""
    executor = TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                            max_acceleration=[1.0, 1.0], stop_time=0.2, max_tick_time=0.04)
    t = 0.0
    while np.max(np.abs(executor.motion.velocity)) < 0.9:
        t += 0.02
        executor.tick(t, 0.02, _good(t))
    if not first:  # the stop has begun, on time
        t += 0.02
        executor.tick(t, 0.02, _good(t), input_fault='reporter silent')
        assert executor.arbiter.state == State.HOLDING and not executor.motion.is_stopped
    position, velocity = executor.motion.position.copy(), executor.motion.velocity.copy()
    t += 0.12
    behind = list(position)  # the measurement: where the arm was, behind the setpoint
    executor.tick(t, 0.12, _good(t), behind, input_fault='reporter silent', brake_from=behind)
    assert executor.arbiter.state == State.HOLDING and executor.motion.is_stopped
    assert np.allclose(executor.motion.position, position + velocity * 0.04)


def test_a_late_tick_stops_a_joint_the_arm_ran_past_where_the_arm_is():
    executor = TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                            max_acceleration=[1.0, 1.0], stop_time=0.2, max_tick_time=0.04)
    t = 0.0
    while np.max(np.abs(executor.motion.velocity)) < 0.9:
        t += 0.02
        executor.tick(t, 0.02, _good(t))
    t += 0.02
    executor.tick(t, 0.02, _good(t), input_fault='reporter silent')
    position, velocity = executor.motion.position.copy(), executor.motion.velocity.copy()
    ran_on = position + np.sign(velocity) * np.array([0.1, 0.0])  # joint a ran past
    t += 0.1
    executor.tick(t, 0.1, _good(t), list(ran_on), input_fault='reporter silent')
    assert executor.motion.is_stopped
    assert executor.motion.position[0] == pytest.approx(ran_on[0])  # never pulled back
    assert executor.motion.position[1] == pytest.approx(position[1] + velocity[1] * 0.04)
