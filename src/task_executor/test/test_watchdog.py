"""Core tests of the fail-safe paths: input watchdogs, holds on other inputs, protective stop."""
import numpy as np
import pytest

from task_executor.arbitration import ABORT, CONTINUE, Arbiter, DecisionView, State
from task_executor.executor import TaskExecutor
from task_executor.motion import JointMotion
from task_executor.task import Task, TaskAction
from task_executor.watchdog import ClockWatch, HeartbeatWatch

TASK = Task(joint_names=('a', 'b'), safe_pose=(0.0, 0.0),
            actions=(TaskAction('reach', (3.0, 1.5), 0.0), TaskAction('back', (0.0, 0.0), 0.0)))


def ok(action, stamp):
    return DecisionView(action, action != CONTINUE, True, stamp)


# heartbeats and the clock

def test_heartbeat_arms_at_the_first_beat_and_names_the_source():
    watch = HeartbeatWatch('safety report', 'the safety_reporter', 1.5)
    assert watch.fault(100.0) == ''  # never seen: not armed
    watch.beat(10.0)
    assert watch.fault(11.5) == ''
    fault = watch.fault(11.6)
    assert 'no safety report for more than 1.5 s' in fault and 'safety_reporter' in fault
    assert 'ahead of the clock' in watch.fault(8.0)  # the clock went back past it
    watch.reset()
    assert watch.fault(50.0) == ''


def test_heartbeat_timeout_zero_disables_it():
    watch = HeartbeatWatch('safety report', 'the safety_reporter', 0.0)
    watch.beat(0.0)
    assert watch.fault(1e6) == ''


def test_clock_watch_is_armed_by_the_first_advance_and_sees_it_stop():
    watch = ClockWatch(timeout=1.0)
    assert watch.observe(0.0, wall_now=100.0) is None
    assert watch.fault(105.0) == ''  # waiting at t = 0 for the graph is no fault
    watch.observe(0.01, wall_now=105.0)
    watch.observe(0.02, wall_now=105.5)
    assert watch.fault(106.5) == ''
    assert 'sim_node' in watch.fault(106.6)
    assert watch.stalled_for(106.6) == pytest.approx(1.1)


def test_clock_watch_reports_a_clock_that_went_back():
    watch = ClockWatch(timeout=1.0)
    watch.observe(30.0, 0.0)
    watch.observe(30.5, 0.5)
    assert watch.observe(0.0, 3.0) == 30.5
    assert watch.fault(3.5) == ''  # it moved (back): running again
    assert watch.observe(0.02, 3.6) is None


# the arbiter

def test_input_fault_holds_and_resuming_needs_a_decision_newer_than_the_hold():
    arbiter = Arbiter(action_count=2, stale_timeout=0.3, pause_dwell=0.0)
    assert arbiter.tick(1.0, ok(CONTINUE, 1.0), True, False, False).target == 'task'
    request = arbiter.tick(1.1, ok(CONTINUE, 1.1), False, False, False, 'no safety report')
    assert request.target is None and arbiter.state == State.HOLDING
    assert 'no safety report' in arbiter.reason
    # the fault clears, but the decision still predates the hold: keep holding
    assert arbiter.tick(1.2, ok(CONTINUE, 1.1), True, False, False).target is None
    assert arbiter.tick(1.3, ok(CONTINUE, 1.25), True, False, False).target == 'task'
    assert arbiter.state == State.RUNNING


def test_input_fault_keeps_an_idle_task_from_starting_and_says_why():
    arbiter = Arbiter(action_count=2, stale_timeout=0.3)
    assert arbiter.tick(1.0, ok(CONTINUE, 1.0), True, False, False, 'clock stopped').target is None
    assert arbiter.state == State.IDLE and arbiter.reason == 'clock stopped'


def test_fault_from_outside_the_control_loop_holds_at_once():
    arbiter = Arbiter(action_count=2, stale_timeout=0.3, pause_dwell=0.0)
    arbiter.tick(1.0, ok(CONTINUE, 1.0), True, False, False)
    assert arbiter.fault(1.02, 'the simulation clock has not advanced')
    assert arbiter.state == State.HOLDING and 'clock' in arbiter.reason
    assert not arbiter.fault(1.02, 'again')  # already holding
    assert arbiter.tick(1.5, ok(CONTINUE, 1.5), True, False, False).target == 'task'


def test_fault_leaves_an_ended_task_ended():
    arbiter = Arbiter(action_count=1, stale_timeout=0.3, pause_dwell=0.0)
    arbiter.tick(1.0, ok(CONTINUE, 1.0), True, False, False)
    arbiter.tick(1.1, ok(CONTINUE, 1.1), True, True, False)
    assert arbiter.state == State.DONE
    assert not arbiter.fault(1.2, 'clock stopped') and arbiter.state == State.DONE


def test_a_decision_from_the_future_is_not_fresh():
    """After a sim restart the clock is back at 0 while the old decisions say 30 s."""
    arbiter = Arbiter(action_count=2, stale_timeout=0.3)
    assert not arbiter.fresh(ok(CONTINUE, 30.0), 0.1)
    assert arbiter.tick(0.1, ok(CONTINUE, 30.0), True, False, False).target is None
    assert 'ahead of the clock' in arbiter.reason
    assert arbiter.fresh(ok(CONTINUE, 0.15), 0.1)  # a few ms ahead: delivery order, fine


# the protective stop

@pytest.mark.parametrize('within', [0.05, 0.2, 0.3])
def test_brake_stops_every_joint_in_time_on_its_line(within):
    motion = JointMotion([2.0, 1.0], [1.0, 1.0], [0.0, 0.0])
    motion.velocity = np.array([2.0, -1.0])
    dt, t = 0.02, 0.0
    while not motion.is_stopped and t < 5.0:
        before = motion.velocity.copy()
        motion.brake(dt, within - t)
        t += dt
        if not motion.is_stopped:
            assert motion.velocity[0] / motion.velocity[1] == pytest.approx(before[0] / before[1])
    assert motion.is_stopped
    assert t < within + dt  # at the first control tick at or after the deadline


def test_brake_is_never_gentler_than_the_acceleration_limits():
    motion = JointMotion([2.0], [10.0], [0.0])
    motion.velocity = np.array([1.0])
    motion.brake(0.02, within=10.0)  # a late deadline: the limits stop it sooner
    assert motion.velocity[0] == pytest.approx(1.0 - 10.0 * 0.02)


def run_until_moving(executor, speed=0.9):
    t = 0.0
    while np.max(np.abs(executor.motion.velocity)) < speed:
        t += 0.02
        executor.tick(t, 0.02, ok(CONTINUE, t))
    return t


def test_a_hold_is_a_protective_stop_within_stop_time():
    executor = TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                            max_acceleration=[1.0, 1.0], stop_time=0.2)
    t = run_until_moving(executor)
    last = ok(CONTINUE, t)
    # decisions stop; the hold starts once the last one is stale
    while executor.arbiter.state != State.HOLDING:
        t += 0.02
        executor.tick(t, 0.02, last)
    held = t
    while not executor.motion.is_stopped:
        t += 0.02
        executor.tick(t, 0.02, last)
    assert t - held <= 0.2 + 1e-9  # at 1 rad/s^2 alone it would take 0.9 s


def test_a_pause_for_a_mitigation_stops_at_the_acceleration_limits():
    executor = TaskExecutor(TASK, Arbiter(2, 0.3, pause_dwell=0.0), start=[0.0, 0.0],
                            max_velocity=[1.0, 1.0], max_acceleration=[1.0, 1.0], stop_time=0.2)
    t = run_until_moving(executor)
    paused = t
    while not executor.motion.is_stopped:
        t += 0.02
        executor.tick(t, 0.02, ok(ABORT, t))
    assert executor.arbiter.state in (State.PAUSED, State.MITIGATING)
    assert t - paused > 0.8  # a controlled stop, not a protective one


def test_an_input_fault_holds_the_executor():
    executor = TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                            max_acceleration=[1.0, 1.0], stop_time=0.2)
    t = run_until_moving(executor)
    t += 0.02
    executor.tick(t, 0.02, ok(CONTINUE, t), input_fault='no safety report for more than 1.5 s')
    assert executor.arbiter.state == State.HOLDING


def test_stop_time_must_be_positive():
    with pytest.raises(ValueError, match='stop_time'):
        TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                     max_acceleration=[1.0, 1.0], stop_time=0.0)


def test_a_protective_stop_brakes_from_where_the_arm_is_only_while_it_moves():
    executor = TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                            max_acceleration=[1.0, 1.0])
    t = run_until_moving(executor)
    lagging = [p - 0.05 for p in executor.motion.position]  # the arm lags its command
    t += 0.02
    executor.tick(t, 0.02, ok(CONTINUE, t), input_fault='reporter silent', brake_from=lagging)
    assert executor.arbiter.state == State.HOLDING
    assert np.allclose(executor.motion.position, np.array(lagging) + executor.motion.velocity
                       * 0.02)


def test_a_protective_stop_at_rest_keeps_the_command():
    """At rest the measurement is off by the servo's droop: it never becomes the command."""
    executor = TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                            max_acceleration=[1.0, 1.0])
    executor.tick(0.02, 0.02, ok(CONTINUE, 0.02))
    assert executor.arbiter.state == State.RUNNING
    executor.motion.velocity[:] = 0.0  # standing still when the hold comes
    held = executor.motion.position.copy()
    executor.tick(0.04, 0.02, ok(CONTINUE, 0.04), input_fault='reporter silent',
                  brake_from=[-0.003, -0.003])
    assert executor.arbiter.state == State.HOLDING
    assert np.allclose(executor.motion.position, held)


def test_catch_up_moves_the_command_only_where_the_arm_ran_past_it():
    motion = JointMotion([1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0])
    motion.velocity = np.array([0.5, -0.5, 0.0])
    motion.catch_up([0.02, 0.02, 0.02])  # past along +, behind along -, and a joint at rest
    assert motion.position.tolist() == [0.02, 0.0, 0.0]
    motion.catch_up([0.01, -0.03, 0.0])  # behind along +, past along -
    assert motion.position.tolist() == [0.02, -0.03, 0.0]
    with pytest.raises(ValueError, match='finite'):
        motion.catch_up([0.0, float('nan'), 0.0])


@pytest.mark.parametrize('fresh', [True, False])
def test_a_late_tick_in_a_protective_stop_never_pulls_the_arm_back(fresh):
    """A tick that comes late finds the arm past its command: the driver moved the last
    setpoint on along its velocity meanwhile. Braking from the old command would pull the
    arm back against its motion (CI saw iMETRO rebound at 0.5 m/s); it goes on from the arm,
    from an old measurement too (fresh=False: no `brake_from`, only `measured`)."""
    executor = TaskExecutor(TASK, Arbiter(2, 0.3), start=[0.0, 0.0], max_velocity=[1.0, 1.0],
                            max_acceleration=[1.0, 1.0], stop_time=0.2)
    t = run_until_moving(executor)
    t += 0.02
    executor.tick(t, 0.02, ok(CONTINUE, t), input_fault='reporter silent',
                  brake_from=list(executor.motion.position))
    assert executor.arbiter.state == State.HOLDING and not executor.motion.is_stopped
    direction = np.sign(executor.motion.velocity)
    commanded = executor.motion.position.copy()
    ran_on = commanded + direction * 0.04  # 80 ms later, still at about 0.5 rad/s
    t += 0.08
    executor.tick(t, 0.08, ok(CONTINUE, t), ran_on, input_fault='reporter silent',
                  brake_from=ran_on if fresh else None)
    # the stop goes on from the arm, forward along its motion, never back to the old command
    assert np.all(direction * (executor.motion.position - ran_on) >= -1e-12)
    # ... and where the arm lags the command, the command stays where it is
    lagging = executor.motion.position - direction * 0.01
    held = executor.motion.position.copy()
    t += 0.02
    executor.tick(t, 0.02, ok(CONTINUE, t), lagging, input_fault='reporter silent',
                  brake_from=lagging if fresh else None)
    assert np.all(direction * (executor.motion.position - held) >= -1e-12)
