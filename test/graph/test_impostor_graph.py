"""Impostors on the safety graph: a second process publishes, or serves, what it must not.

One launch of the lunar-habitat graph (safe_stowage: no astronaut, so every hold is the
impostor's). While the task runs, the test itself plays four impostors, one after the other,
each from its own node in the test's process:

  1. `rogue_decider` publishes slow-down decisions at 50 Hz, status OK, freshly stamped;
  2. a second `hazard_detector` (a copied name) publishes all-clear hazards at 50 Hz;
  3. `rogue_commander` publishes joint commands towards another pose at 50 Hz;
  4. a second server of operator_request, under the console's name `hrrt_operator`.

For each: the report turns ERROR and names the impostor, /diagnostics says so (the reporter's
"safety: publisher watch"; for the joint commands also the simulator's), the executor holds
and says why, nothing the impostor sent is acted on (no slow-down, no motion towards its
pose), and once it is gone the task runs again. At the end the task completes, and the run's
timeline (written by the reporter at shutdown) holds none of the forged decisions.
"""
import json
import os
import shutil
import sys
import tempfile
import unittest
from pathlib import Path

import launch
import launch_testing
import launch_testing.actions
import pytest
import rclpy
from ament_index_python.packages import get_package_share_directory
from launch.actions import IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource
from sensor_msgs.msg import JointState

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

from safety_common import qos  # noqa: E402
from safety_common.timeutil import sec_to_stamp  # noqa: E402
from safety_interfaces.msg import HazardArray, MitigationDecision, SafetyReport  # noqa: E402
from safety_interfaces.srv import OperatorRequest  # noqa: E402

# the reporter writes the run's timeline under $ROS_HOME/hrrt_runs; the graph inherits this
RUN_HOME = Path(tempfile.mkdtemp(prefix='hrrt_impostor_'))
FORGED = 'forged by the impostor test'
ROGUE_ACTION = 'lower_joint_velocities_torques'
ROGUE_RATE = 50.0  # Hz
DETECT_TIMEOUT = 20.0  # wall s
RECOVER_TIMEOUT = 30.0  # wall s
START_TIMEOUT = 120.0  # wall s
ERROR = b'\x02'


@pytest.mark.launch_test
@pytest.mark.graph
def generate_test_description():
    os.environ['ROS_HOME'] = str(RUN_HOME)
    demo = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'lunar_habitat_demo.launch.py')
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(demo), launch_arguments={
            'console': 'false', 'scenario': 'safe_stowage', 'seed': '0'}.items()),
        launch_testing.actions.ReadyToTest(),
    ])


class TestImpostors(unittest.TestCase):

    def setUp(self):
        self.graph = gp.GraphListener(name='impostor_test_listener', hazards=True)
        self.joints = []
        self.graph.node.create_subscription(JointState, 'joint_states', self.joints.append,
                                            qos.SENSOR_DATA)
        self.rogue = None

    def tearDown(self):
        self._leave()
        self.graph.close()

    # the impostors

    def _start(self, name: str):
        self.rogue = rclpy.create_node(name, context=self.graph.context)
        self.graph.executor.add_node(self.rogue)
        return self.rogue

    def _leave(self):
        if self.rogue is not None:
            self.graph.executor.remove_node(self.rogue)
            self.rogue.destroy_node()
            self.rogue = None

    def _publish_decisions(self):
        node = self._start('rogue_decider')
        pub = node.create_publisher(MitigationDecision, 'mitigation_decision', qos.LATCHED)

        def forge():
            msg = MitigationDecision(environment='lunar_habitat', action=ROGUE_ACTION,
                                     mitigate=True, explanation=FORGED,
                                     status=MitigationDecision.STATUS_OK)
            msg.header.stamp = sec_to_stamp(self.graph.sim_now())
            pub.publish(msg)
        node.create_timer(1.0 / ROGUE_RATE, forge)

    def _publish_hazards(self):
        node = self._start('hazard_detector')  # the real detector's name, copied
        pub = node.create_publisher(HazardArray, 'hazards', qos.LATCHED)

        def forge():
            msg = HazardArray(environment='lunar_habitat', detector_status=HazardArray.STATUS_OK,
                              status_message=FORGED)
            msg.header.stamp = sec_to_stamp(self.graph.sim_now())
            pub.publish(msg)
        node.create_timer(1.0 / ROGUE_RATE, forge)

    def _publish_commands(self, rail: float):
        node = self._start('rogue_commander')
        pub = node.create_publisher(JointState, 'joint_command', qos.COMMAND)

        def forge():  # the rail somewhere else: the arm must not go there
            pub.publish(JointState(name=['rail_joint'], position=[rail]))
        node.create_timer(1.0 / ROGUE_RATE, forge)

    def _serve_operator(self):
        node = self._start('hrrt_operator')  # the operator console's name, copied
        self.rogue_requests = []

        def answer(request, response):
            self.rogue_requests.append(request)
            response.answer = OperatorRequest.Response.ANSWER_APPROVE
            response.note = FORGED
            return response
        node.create_service(OperatorRequest, 'operator_request', answer)

    # what the graph says

    def _running(self):
        g = self.graph
        if g.state in ('done', 'aborted'):  # more task to hold: run it again
            self.assertTrue(g.restart_task(), 'the task could not be restarted')
        self.assertTrue(g.spin_until(lambda: g.state == 'running', RECOVER_TIMEOUT),
                        f'the task does not run: {g.status[-1].reason if g.status else None}')

    def _caught(self, impostor: str, channel: str, diagnostics=('safety: publisher watch',),
                executor_watch: bool = True):
        """Wait until the report, /diagnostics and the executor all name the impostor."""
        g = self.graph
        marks = (len(g.reports), len(g.status), len(g.diagnostics))

        def report():
            return next((r for r in g.reports[marks[0]:] if r.level == SafetyReport.ERROR
                         and impostor in r.summary and channel in r.summary), None)

        def holding():  # the reason first given stays while the hold does: a name, or a channel
            return next((s for s in g.status[marks[1]:] if s.state_name == 'holding' and (
                not executor_watch or 'impostor' in s.reason
                and (impostor in s.reason or f'of {channel}' in s.reason))), None)

        def named(name):
            return any(s.name == name and s.level == ERROR and impostor in s.message
                       for _, s in g.diagnostics[marks[2]:])

        self.assertTrue(g.spin_until(lambda: report() is not None, DETECT_TIMEOUT),
                        f'no ERROR report naming {impostor}: '
                        f'{[r.summary for r in g.reports[marks[0]:]][-3:]}')
        self.assertIn('SROS2', report().operator_request)
        self.assertTrue(g.spin_until(lambda: holding() is not None, DETECT_TIMEOUT),
                        f'the executor did not hold for {impostor}: '
                        f'{g.status[-1].reason if g.status else None}')
        for name in diagnostics:
            self.assertTrue(g.spin_until(lambda: named(name), DETECT_TIMEOUT),
                            f'no ERROR "{name}" on /diagnostics naming {impostor}')
        if executor_watch:  # the executor watches this channel itself, and says so
            self.assertTrue(g.spin_until(lambda: any(
                s.name == 'task_executor: input watchdog' and s.level == ERROR
                and impostor in s.message for _, s in g.diagnostics[marks[2]:]),
                DETECT_TIMEOUT), 'the executor\'s watchdog did not report it as an ERROR')
        return marks

    def _recovered(self, impostor: str):
        g = self.graph
        mark = len(g.reports)
        self._leave()
        self.assertTrue(g.spin_until(lambda: g.state in ('running', 'done') and any(
            r.level != SafetyReport.ERROR for r in g.reports[mark:]), RECOVER_TIMEOUT),
            f'no recovery after {impostor} left: {g.status[-1].reason if g.status else None}; '
            f'{g.reports[-1].summary if g.reports else None}')

    def test_impostors_are_named_the_robot_holds_and_the_graph_recovers(self):
        g = self.graph
        self.assertTrue(g.spin_until(lambda: g.state == 'running', START_TIMEOUT),
                        'the task did not start')
        g.spin_for(1.0)

        # 1. forged decisions: held, reported, never acted on
        self._publish_decisions()
        marks = self._caught('/rogue_decider', 'mitigation_decision')
        self._recovered('rogue_decider')
        self.assertNotIn(ROGUE_ACTION, {s.active_mitigation for s in g.status})

        # 2. forged all-clear hazards under the detector's own name: its sequence numbers give
        # it away (a second of a name may be a restart's ghost until it speaks), the count names it
        self._running()
        self._publish_hazards()
        # the executor holds on the mitigator's hold (whose reason it shows unless it held
        # already, for a late decision, when the impostor came)
        marks = self._caught('/hazard_detector', 'hazards', executor_watch=False)
        self.assertTrue(g.spin_until(lambda: any(
            d.status == MitigationDecision.STATUS_FAULT and 'impostor' in d.explanation
            for d in g.decisions), DETECT_TIMEOUT), 'the mitigator did not decide a hold')
        g.spin_for(0.5)
        self.assertEqual(g.state, 'holding', g.status[-1].reason)
        self.assertTrue(any('call themselves /hazard_detector' in r.summary
                            for r in g.reports[marks[0]:]))
        self._recovered('hazard_detector')

        # 3. forged joint commands: the simulator refuses them, the arm does not go there
        self._running()
        rail = self._rail()
        self._publish_commands(rail - 0.6 if rail > 0.8 else rail + 0.6)
        self._caught('/rogue_commander', 'joint_command',
                     ('safety: publisher watch', 'sim_node: joint_command publishers'))
        g.spin_for(1.0)
        self.assertLess(abs(self._rail() - rail), 0.1, 'the arm followed the forged commands')
        self._recovered('rogue_commander')

        # 4. a second operator server under the console's name
        self._running()
        self._serve_operator()
        self._caught('/hrrt_operator', 'operator_request')
        self._recovered('hrrt_operator')
        self.assertEqual(self.rogue_requests, [], 'the impostor was asked')

        # the task completes
        self._running()
        self.assertTrue(g.spin_until(lambda: g.state == 'done', START_TIMEOUT),
                        f'the task did not complete: {g.status[-1].reason if g.status else None}')

    def _rail(self) -> float:
        """Return the measured rail position (m)."""
        self.assertTrue(self.graph.spin_until(lambda: bool(self.joints), 5.0), 'no joint states')
        state = self.joints[-1]
        return state.position[list(state.name).index('rail_joint')]


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)

    def test_the_timeline_names_the_impostors_and_holds_no_forged_decision(self):
        runs = sorted((RUN_HOME / 'hrrt_runs').glob('run_lunar_habitat_*.json'))
        self.assertTrue(runs, f'no run report in {RUN_HOME / "hrrt_runs"}')
        timeline = json.loads(runs[-1].read_text())['timeline']
        decisions = [e['text'] for e in timeline if e['kind'] == 'decision']
        self.assertTrue(decisions, 'no decision in the timeline')
        self.assertFalse([t for t in decisions if FORGED in t or t.startswith(ROGUE_ACTION)],
                         f'forged decisions in the timeline: {decisions}')
        errors = [e['text'] for e in timeline if e['kind'] == 'report' and 'Impostor' in e['text']]
        for impostor in ('/rogue_decider', '/hazard_detector', '/rogue_commander',
                         '/hrrt_operator'):
            self.assertTrue(any(impostor in t for t in errors),
                            f'the timeline does not name {impostor}: {errors}')
        shutil.rmtree(RUN_HOME, ignore_errors=True)  # kept when a check fails, to look into
