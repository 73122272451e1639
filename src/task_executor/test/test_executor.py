import numpy as np
import pytest

from task_executor.arbitration import ABORT, CONTINUE, Arbiter, DecisionView, State
from task_executor.executor import TaskExecutor
from task_executor.task import Task, TaskAction

TASK = Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
            actions=(TaskAction('reach', (0.5, 0.5), 0.0), TaskAction('grasp', (0.5, 0.3), 0.025),
                     TaskAction('lift', (0.5, 0.6), 0.025)))


def make():
    return TaskExecutor(TASK, Arbiter(len(TASK.actions), 0.3), start=[0.0, 0.0],
                        max_velocity=[1.0, 1.0], max_acceleration=[4.0, 4.0])


def run(executor, t0, seconds, action, dt=0.02):
    t = t0
    command = None
    for _ in range(int(round(seconds / dt))):
        t += dt
        command = executor.tick(t, dt, DecisionView(action, action != CONTINUE, True, t))
    return t, command


def test_runs_the_whole_task_and_closes_the_gripper_in_place():
    executor = make()
    t, command = run(executor, 0.0, 10.0, CONTINUE)
    assert executor.arbiter.state == State.DONE
    assert np.allclose(command.positions, (0.5, 0.6)) and command.gripper == 0.025


def test_abort_stops_then_returns_to_safe_pose():
    executor = make()
    t, _ = run(executor, 0.0, 0.3, CONTINUE)
    assert not executor.motion.is_stopped
    t, _ = run(executor, t, 0.02, ABORT)
    assert executor.arbiter.state == State.PAUSED
    t, _ = run(executor, t, 5.0, ABORT)
    assert executor.arbiter.state == State.ABORTED
    assert executor.at_safe_pose()


def test_abort_retreat_passes_the_via_pose_of_the_action_it_caught_the_arm_in():
    # 'place' goes down into a box from above it; straight back to the safe pose would cross
    # the box's wall, so its abort retreats up through 'above' first
    task = Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
                actions=(TaskAction('above', (1.0, 1.0), 0.0),
                         TaskAction('place', (1.0, 0.2), 0.0, retreat_via='above')))
    executor = TaskExecutor(task, Arbiter(2, 0.3), start=[0.0, 0.0],
                            max_velocity=[1.0, 1.0], max_acceleration=[4.0, 4.0])
    t = 0.0
    while not (executor.current_action == 'place' and executor.motion.position[1] < 0.6):
        t, _ = run(executor, t, 0.02, CONTINUE)  # until part of the way down
    caught_b = executor.motion.position[1]
    assert 0.2 < caught_b < 1.0
    path = []
    for _ in range(400):
        t, command = run(executor, t, 0.02, ABORT)
        path.append(command.positions)
        if executor.arbiter.state == State.ABORTED:
            break
    assert executor.arbiter.state == State.ABORTED and executor.at_safe_pose()
    path = np.array(path)
    # up to 'above' before any move towards the safe pose: 'a' stays put until b is back at 1
    leaving = np.flatnonzero(path[:, 0] < 1.0 - 1e-6)[0]
    assert path[leaving - 1, 1] > 1.0 - 2e-3
    # the pause before it stops within (1 m/s)^2 / (2 x 4 m/s^2) of where the abort came
    assert np.all(path[:leaving, 1] >= caught_b - 0.125 - 1e-3)


def test_direct_retreat_without_a_via_pose():
    task = Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
                actions=(TaskAction('above', (1.0, 1.0), 0.0),
                         TaskAction('place', (1.0, 0.2), 0.0)))
    executor = TaskExecutor(task, Arbiter(2, 0.3), start=[0.0, 0.0],
                            max_velocity=[1.0, 1.0], max_acceleration=[4.0, 4.0])
    t = 0.0
    while not (executor.current_action == 'place' and executor.motion.position[1] < 0.6):
        t, _ = run(executor, t, 0.02, CONTINUE)
    path = []
    for _ in range(400):
        t, command = run(executor, t, 0.02, ABORT)
        path.append(command.positions)
    assert max(p[1] for p in path) < 1.0 - 0.1  # straight to the safe pose, never back up


def test_missing_decision_never_moves():
    executor = make()
    for i in range(50):
        command = executor.tick(0.02 * (i + 1), 0.02, None)
    assert command.positions == (0.0, 0.0)


def test_collaborative_actions_run_under_the_lever_arm_speed_bound():
    """A hand-over action is held to the reduced end-effector speed with no hazard at all."""
    arms = [0.8, 0.4]
    task = Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
                actions=(TaskAction('reach', (1.0, 1.0), 0.0),
                         TaskAction('hand_over', (2.0, 0.0), 0.0, collaborative=True)))
    executor = TaskExecutor(task, Arbiter(len(task.actions), 0.3), start=[0.0, 0.0],
                            max_velocity=[1.0, 1.0], max_acceleration=[4.0, 4.0],
                            lever_arms=arms)
    limit = executor.governor.limit * executor.governor.margin
    bound = {'reach': 0.0, 'hand_over': 0.0}
    t, dt = 0.0, 0.02
    while executor.arbiter.state != State.DONE and t < 30.0:
        t += dt
        executor.tick(t, dt, DecisionView(CONTINUE, False, True, t))
        name = executor.current_action
        bound[name] = max(bound[name], float(np.dot(arms, np.abs(executor.motion.velocity))))
    assert executor.arbiter.state == State.DONE
    assert bound['reach'] > limit  # full speed where nobody is near
    assert 0.0 < bound['hand_over'] <= limit + 1e-9


def test_with_a_kinematic_model_the_command_keeps_slack_below_the_limit():
    """An exact (model) cap leaves no room for the arm's tracking, so the command stays at
    MODEL_SPEED_MARGIN of the reduced-speed limit; the model here: TCP speed = |qdot|."""
    from task_executor.executor import MODEL_SPEED_MARGIN

    task = Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
                actions=(TaskAction('hand_over', (2.0, 1.0), 0.0, collaborative=True),))
    executor = TaskExecutor(task, Arbiter(len(task.actions), 0.3), start=[0.0, 0.0],
                            max_velocity=[1.0, 1.0], max_acceleration=[4.0, 4.0],
                            lever_arms=[5.0, 5.0],  # ignored when a model is given
                            tcp_speed_model=lambda q, qdot: float(np.linalg.norm(qdot)))
    limit = executor.governor.limit * MODEL_SPEED_MARGIN
    fastest, t, dt = 0.0, 0.0, 0.02
    while executor.arbiter.state != State.DONE and t < 60.0:
        t += dt
        executor.tick(t, dt, DecisionView(CONTINUE, False, True, t))
        fastest = max(fastest, float(np.linalg.norm(executor.motion.velocity)))
    assert executor.arbiter.state == State.DONE
    assert 0.95 * limit < fastest <= limit + 1e-9


def test_a_late_tick_moves_the_command_no_further_than_max_tick_time():
    executor = make()
    t, before = run(executor, 0.0, 0.3, CONTINUE)  # cruising at 1 rad/s on joint a
    velocity = np.asarray(before.velocities)
    assert np.max(np.abs(velocity)) > 0.5
    late = executor.tick(t + 0.25, 0.25, DecisionView(CONTINUE, False, True, t + 0.25))
    travel = np.abs(np.asarray(late.positions) - np.asarray(before.positions))
    assert np.all(travel <= np.abs(velocity) * 0.04 + 4.0 * 0.04 ** 2 + 1e-9)
    assert np.max(travel) > 0.0  # it still moves on
    assert np.allclose(late.velocities, executor.motion.velocity)
    with pytest.raises(ValueError, match='max_tick_time'):
        TaskExecutor(TASK, Arbiter(3, 0.3), [0, 0], [1, 1], [1, 1], max_tick_time=0.0)
