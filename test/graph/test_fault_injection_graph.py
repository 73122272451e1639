"""Fault injection: kill each node of the running graph, for both robots, and watch it recover.

One graph launch per robot (respawn:=true: a dead node is restarted after 2 s). While the arm
carries out its task, the test SIGKILLs, one after another, the hazard detector, the risk
mitigator, the safety reporter and the simulator, and after each asserts

  * the arm stops: from `stop_bound` sim seconds after the input went stale, until the
    executor resumes, the end effector is still (< 0.01 m/s). The input goes stale
    `stale_timeout` (0.3 s) after the stamp of the last good decision (detector, mitigator
    killed), `report_timeout` (1.5 s) after the last safety report (reporter killed);
  * the fault is reported, naming the node: a STALE report with the input (hazards,
    decision, clock) and the node's name; for the reporter, which cannot report its own
    death, the executor's task status and its watchdog on /diagnostics;
  * the run recovers once the node is back: the executor runs the task again and the arm
    moves. A restarted simulator brings a fresh world at t = 0, and the task starts over.

Timings are read from message stamps (sim time), never from the wall clock. The simulator
is killed last: its restart resets the world, and the task starts over from its first action.
"""
import os
import sys
import unittest
from pathlib import Path

import launch
import launch_testing
import launch_testing.actions
import pytest
from ament_index_python.packages import get_package_share_directory
from launch.actions import IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

from safety_interfaces.msg import MitigationDecision, SafetyReport  # noqa: E402

ROBOTS = {'imetro': ('lunar_habitat_demo.launch.py', 'safe_stowage'),
          'valkyrie': ('household_demo.launch.py', 'safe_handoff')}
STALE_TIMEOUT = 0.3  # s, task_executor's stale_timeout
REPORT_TIMEOUT = 1.5  # s, task_executor's report_timeout
STOP_BOUND = 0.3  # s of sim time from the input going stale to the arm being still
MOVING = 0.05  # m/s: the arm counts as moving at the kill
PHASE_TIMEOUT = 40.0  # wall seconds for any one wait
# the last action index (of the task's count) at which a node may be killed: the reporter's
# hold comes 1.5 s after its kill, in the first half of the task; the others', 0.3 s after
LATEST_ACTION = {'safety_reporter': lambda count: count // 2 - 1}


@pytest.mark.launch_test
@pytest.mark.graph
@launch_testing.parametrize('robot', list(ROBOTS))
def generate_test_description(robot):
    demo, scenario = ROBOTS[robot]
    path = os.path.join(get_package_share_directory('safety_bringup'), 'launch', demo)
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(path), launch_arguments={
            'console': 'false', 'respawn': 'true', 'scenario': scenario}.items()),
        launch_testing.actions.ReadyToTest(),
    ])


class TestKillEachNode(unittest.TestCase):

    def setUp(self):
        self.graph = gp.GraphListener()

    def tearDown(self):
        self.graph.close()

    def test_each_killed_node_is_a_reported_fault_the_arm_stops_and_the_run_recovers(self, robot):
        g = self.graph
        for node in ('hazard_detector', 'risk_mitigator', 'safety_reporter', 'sim_node'):
            with self.subTest(node=node):
                self._wait_until_moving(node)
                marks = (len(g.status), len(g.reports))  # what came before the kill
                t_kill = g.sim_now()
                pid = gp.kill(node)
                if node == 'sim_node':
                    self._sim_killed(marks, t_kill)
                else:
                    self._node_killed(node, marks, t_kill)
                # the node is back under a new pid
                self.assertTrue(g.spin_until(lambda: gp.node_pids(node) not in ([], [pid]),
                                             PHASE_TIMEOUT), f'{node} was not restarted')

    # one kill

    def _wait_until_moving(self, node):
        g = self.graph
        # the input goes stale after the last good decision: one must have been heard (the
        # probe's subscription can match the mitigator's publisher after the arm first moves)
        self.assertTrue(g.spin_until(lambda: any(
            d.status == MitigationDecision.STATUS_OK for d in g.decisions), PHASE_TIMEOUT),
            f'the probe heard no good decision before killing {node}')
        # enough of the task must be left for the hold to come before it ends: the reporter's
        # comes 1.5 s after its kill (CI once saw Valkyrie finish its task first)
        latest = LATEST_ACTION.get(node, lambda count: count - 2)

        def ready():
            s = g.status[-1] if g.status else None
            return (s is not None and s.state_name == 'running' and g.speed_now() > MOVING
                    and s.action_index <= latest(s.action_count))

        if not g.spin_until(ready, PHASE_TIMEOUT / 2):
            # too late in the task, or it ended between two kills: run it again from the start
            g.spin_until(lambda: g.state == 'done', PHASE_TIMEOUT)
            if g.state == 'done':
                self.assertTrue(g.restart_task(), 'task_executor/restart failed')
        self.assertTrue(g.spin_until(ready, PHASE_TIMEOUT),
                        f'the arm was not moving early enough in the task before killing '
                        f'{node}: {g.state}, action {g.status[-1].action_index if g.status else "-"}, '
                        f'{g.status[-1].reason if g.status else ""}')

    def _node_killed(self, node, marks, t_kill):
        g = self.graph
        status0, reports0 = marks
        # the executor holds and says why; without new decisions any hold is this one, while
        # the reporter is away the decisions go on, and a late camera frame may hold it first
        cause = 'safety_reporter' if node == 'safety_reporter' else ''

        def hold():
            return next((s for s in g.status[status0:]
                         if s.state_name == 'holding' and cause in s.reason), None)

        self.assertTrue(g.spin_until(lambda: hold() is not None, PHASE_TIMEOUT),
                        f'no hold after killing {node}: {g.status[-1].reason}')
        t_hold = gp.sec(hold().header.stamp)
        # the fault is reported, naming the node
        if node == 'safety_reporter':
            self.assertTrue(g.spin_until(lambda: any(
                e.level == b'\x03' and 'safety_reporter' in e.message
                for e in g.watchdog_entries()), PHASE_TIMEOUT), 'the executor did not report it')
        else:
            stale_input = {'hazard_detector': 'hazards', 'risk_mitigator': 'decision'}[node]
            self.assertTrue(g.spin_until(lambda: any(
                r.level == SafetyReport.STALE and stale_input in r.stale_inputs
                and node in r.summary for r in g.reports[reports0:]), PHASE_TIMEOUT),
                f'no STALE report naming {node}: {[r.summary for r in g.reports[reports0:]]}')
        # recovery: running again, and moving
        self.assertTrue(g.spin_until(lambda: any(
            s.state_name == 'running' and gp.sec(s.header.stamp) > t_hold
            for s in g.status[status0:]), PHASE_TIMEOUT),
            f'the executor did not resume after {node} came back: {g.status[-1].reason}')
        t_resume = min(gp.sec(s.header.stamp) for s in g.status[status0:]
                       if s.state_name == 'running' and gp.sec(s.header.stamp) > t_hold)
        self.assertTrue(g.spin_until(lambda: g.speed_now() > MOVING / 2, PHASE_TIMEOUT),
                        f'the arm did not move again after {node} came back')
        # when the input went stale, and the stop
        if node == 'safety_reporter':
            t_last = max(gp.sec(r.header.stamp) for r in g.reports
                         if gp.sec(r.header.stamp) <= t_hold)
            t_stale = t_last + REPORT_TIMEOUT
        else:
            t_last = max(gp.sec(d.header.stamp) for d in g.decisions
                         if d.status == MitigationDecision.STATUS_OK
                         and gp.sec(d.header.stamp) <= t_hold)
            t_stale = t_last + STALE_TIMEOUT
        before = [v for t, v in gp.speeds(g.poses, t_kill - 0.3, t_kill)]
        self.assertTrue(before and max(before) > MOVING,
                        f'the arm was not moving when {node} was killed: {before[-3:]}')
        after = gp.speeds(g.poses, t_stale + STOP_BOUND, t_resume)
        moving = [(round(t, 3), round(v, 3)) for t, v in after if v >= gp.STILL_SPEED]
        print(f'{node} killed at t={t_kill:.2f} s (sim); input stale at {t_stale:.2f} s; hold '
              f'at {t_hold:.2f} s; resumed at {t_resume:.2f} s; still from '
              f'{_still_from(g.poses, t_kill, t_resume):.2f} s')
        self.assertTrue(after, 'no end-effector poses during the hold')
        self.assertEqual(moving, [], f'the arm moved more than {STOP_BOUND} s after the input '
                                     f'went stale at {t_stale:.2f} s')

    def _sim_killed(self, marks, t_kill):
        g = self.graph
        status0, reports0 = marks
        # the clock stops: the reporter (wall-time watchdog) names the simulator ...
        self.assertTrue(g.spin_until(lambda: any(
            r.level == SafetyReport.STALE and 'clock' in r.stale_inputs
            and 'sim_node' in r.summary for r in g.reports[reports0:]), PHASE_TIMEOUT),
            'no STALE report naming sim_node')
        # ... and the executor holds for it and reports it too
        self.assertTrue(g.spin_until(lambda: any(
            s.state_name == 'holding' and 'simulation clock' in s.reason
            for s in g.status[status0:]), PHASE_TIMEOUT), 'the executor did not hold')
        self.assertTrue(g.spin_until(lambda: any('simulation clock' in e.message
                                                 for e in g.watchdog_entries()), PHASE_TIMEOUT))
        # it comes back with a fresh world at t = 0; the task starts over on fresh evidence
        self.assertTrue(g.spin_until(lambda: any(
            'simulator restarted' in s.reason for s in g.status[status0:]), PHASE_TIMEOUT),
            f'the executor did not notice the restart: {g.status[-1].reason}')
        restarted = next(i for i, s in enumerate(g.status) if i >= status0
                         and 'simulator restarted' in s.reason)
        self.assertTrue(g.spin_until(lambda: any(
            s.state_name == 'running' for s in g.status[restarted:]), PHASE_TIMEOUT),
            'the task did not start over')
        first = next(s for s in g.status[restarted:] if s.state_name == 'running')
        self.assertEqual(first.action_index, 0, 'the task did not start from its first action')
        self.assertTrue(g.spin_until(lambda: g.sim_now() < t_kill and g.speed_now() > MOVING,
                                     PHASE_TIMEOUT), 'the arm did not move in the new world')


def _still_from(poses, t0, t1):
    """Return the sim time from which the arm stayed still until `t1` (for the log)."""
    samples = gp.speeds(poses, t0, t1)
    moving = [t for t, v in samples if v >= gp.STILL_SPEED]
    return max(moving) if moving else t0


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
