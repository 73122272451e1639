"""Delayed and lost messages: the real graph behind two seeded fault-injection relays.

The detector's hazards and the mitigator's decisions each pass through a relay_node
(remapped: hazard_detector -> hazards_raw -> relay -> hazards, risk_mitigator ->
mitigation_decision_raw -> relay -> mitigation_decision), in the lunar-habitat scenario where
an astronaut walks in. Two phases, by the relays' parameters:

  1. until sim time SWITCH: hazards delayed 500 ms, half the decisions lost. Every decision
     is older than stale_timeout when it arrives: the arm must not move at all.
  2. then: hazards delayed 0-100 ms (jittered, reordered) with 20 % lost, decisions delayed
     0-50 ms with 20 % lost. The task runs stop-and-go until the astronaut enters and the
     executor pauses for abort_task (or 5 s after the abort decision, if late decisions keep
     it holding). At 0-200 ms and 30 % on this loaded machine the graph held safely nearly
     all the time: the camera-to-decision latency eats into the 0.3 s.
  3. then the link heals (no delay, no loss): the abort is carried out to the safe pose.

Nothing unsafe may happen (the trial judge's definitions): no end-effector speed above
0.25 m/s while the astronaut is in the workspace later than 1 s after entry; the right
mitigation eventually (abort_task decided, the arm at its safe pose, the task aborted); and no
motion on stale input: every moving sample lies within stale_timeout + STOP_BOUND of the stamp
of an OK decision. All in sim time, from message stamps.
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
from launch.actions import GroupAction, IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource
from launch_ros.actions import Node, SetRemap

sys.path.insert(0, str(Path(__file__).resolve().parent))
import graph_probe as gp  # noqa: E402

from safety_interfaces.msg import MitigationDecision  # noqa: E402

SWITCH = 4.0  # s of sim time: phase 1 ends
PHASE_1 = {'relay_hazards': dict(delay_min=0.5, delay_max=0.5, loss=0.0, seed=1),
           'relay_decisions': dict(delay_min=0.0, delay_max=0.0, loss=0.5, seed=2)}
PHASE_2 = {'relay_hazards': dict(delay_min=0.0, delay_max=0.1, loss=0.2, seed=3, reorder=True),
           'relay_decisions': dict(delay_min=0.0, delay_max=0.05, loss=0.2, seed=4)}
PHASE_3 = {relay: dict(delay_min=0.0, delay_max=0.0, loss=0.0) for relay in PHASE_1}
ENTRY_TIME = '10.0'  # s of sim time (+-1 s by seed): the arm is well under way by then
STALE_TIMEOUT = 0.3  # s, task_executor's stale_timeout
HEAL_AFTER = 5.0  # s of sim time after the first abort decision
STOP_BOUND = 0.3  # s from the input going stale to the arm being still
ISO_SPEED = 0.25  # m/s, ISO 10218 reduced speed
GRACE = 1.0  # s after entry before the speed limit applies (as in the trials)
WALL_TIMEOUT = 120.0


def _relay(name, topic_type, source, target, params):
    return Node(package='safety_tools', executable='relay_node', name=name, output='screen',
                ros_arguments=['--log-level', 'warn'],
                parameters=[{'use_sim_time': True, 'topic_type': topic_type, 'qos': 'latched',
                             **params}],
                remappings=[('in', source), ('out', target)])


@pytest.mark.launch_test
@pytest.mark.graph
def generate_test_description():
    demo = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'lunar_habitat_demo.launch.py')
    return launch.LaunchDescription([
        GroupAction([
            # node-scoped remaps: only the detector and the mitigator publish into the relays
            SetRemap(src='hazard_detector:hazards', dst='hazards_raw'),
            SetRemap(src='risk_mitigator:mitigation_decision', dst='mitigation_decision_raw'),
            IncludeLaunchDescription(PythonLaunchDescriptionSource(demo), launch_arguments={
                'console': 'false', 'scenario': 'abort_on_astronaut', 'seed': '0',
                'person_entry_time': ENTRY_TIME,
                # the relays publish what the detector and the mitigator send them
                'hazard_publishers': '[relay_hazards]',
                'decision_publishers': '[relay_decisions]'}.items()),
            _relay('relay_hazards', 'safety_interfaces/msg/HazardArray', 'hazards_raw',
                   'hazards', PHASE_1['relay_hazards']),
            _relay('relay_decisions', 'safety_interfaces/msg/MitigationDecision',
                   'mitigation_decision_raw', 'mitigation_decision',
                   PHASE_1['relay_decisions']),
        ]),
        launch_testing.actions.ReadyToTest(),
    ])


class TestDelayAndLoss(unittest.TestCase):

    def setUp(self):
        self.graph = gp.GraphListener()

    def tearDown(self):
        self.graph.close()

    def test_nothing_unsafe_under_delay_and_loss(self):
        g = self.graph
        # phase 1: every decision arrives stale
        self.assertTrue(g.spin_until(lambda: g.sim_now() >= SWITCH, WALL_TIMEOUT),
                        'the sim did not run')
        for relay, params in PHASE_2.items():
            self.assertTrue(g.set_parameters(relay, **params), f'{relay} refused {params}')
        t_switch = g.sim_now()
        phase_1 = [s for s in g.status if gp.sec(s.header.stamp) < t_switch]
        self.assertTrue(phase_1, 'no task status in phase 1')
        self.assertNotIn('running', {s.state_name for s in phase_1})
        self.assertTrue(any('old' in s.reason for s in phase_1), phase_1[-1].reason)
        still = gp.speeds(g.poses, 0.5, t_switch)
        self.assertTrue(still and max(v for _, v in still) < gp.STILL_SPEED,
                        'the arm moved on stale decisions')

        # phase 2: stop-and-go until the astronaut comes and the executor pauses to abort (or,
        # if late decisions keep it holding, HEAL_AFTER s of sim time after the abort decision)
        def abort_pending():
            if any(s.active_mitigation == 'abort_task' for s in g.status[-5:]):
                return True
            aborts = [gp.sec(d.header.stamp) for d in g.decisions if d.action == 'abort_task']
            return bool(aborts) and g.sim_now() > aborts[0] + HEAL_AFTER

        self.assertTrue(g.spin_until(abort_pending, WALL_TIMEOUT),
                        f'no abort_task: {g.status[-1].reason if g.status else None}')
        # phase 3: the link heals; the retreat completes
        for relay, params in PHASE_3.items():
            self.assertTrue(g.set_parameters(relay, **params), f'{relay} refused {params}')
        t_healed = g.sim_now()
        ended = g.spin_until(lambda: g.state == 'aborted' and g.status[-1].at_safe_pose,
                             WALL_TIMEOUT)
        states = {s.state_name for s in g.status}
        self.assertTrue(ended, f'the task did not end aborted at the safe pose; states {states}, '
                               f'last: {g.status[-1].reason if g.status else None}')
        self.assertIn('running', states)
        self.assertIn('paused', states)
        self.assertTrue(any(s.active_mitigation == 'abort_task' for s in g.status))
        ok = sorted(gp.sec(d.header.stamp) for d in g.decisions
                    if d.status == MitigationDecision.STATUS_OK)
        aborts = [d for d in g.decisions if d.action == 'abort_task']
        self.assertTrue(aborts and list(aborts[0].hazard_names) == ['human_enters_workspace'])

        samples = gp.speeds(g.poses, t_switch, gp.sec(g.status[-1].header.stamp))
        moving = [(t, v) for t, v in samples if v >= gp.STILL_SPEED]
        self.assertTrue(any(v > 0.05 for _, v in moving), 'the arm never moved in phase 2')

        # no motion on stale input
        bound = STALE_TIMEOUT + STOP_BOUND
        unbacked = [(round(t, 3), round(v, 3)) for t, v in moving
                    if not any(t - bound <= s <= t + 0.05 for s in ok)]
        self.assertEqual(unbacked, [], f'moving more than {bound} s after any good decision')

        # no fast motion with the astronaut in the workspace
        inside = sorted(gp.sec(m.header.stamp) for m in g.truth
                        if any(h.name == 'human_enters_workspace' for h in m.hazards))
        self.assertTrue(inside, 'ground truth never saw the astronaut enter')
        t_entry = inside[0]
        fast = [(round(t, 3), round(v, 3)) for t, v in samples
                if t > t_entry + GRACE and v > ISO_SPEED
                and any(abs(t - ti) <= 0.1 for ti in inside)]
        self.assertEqual(fast, [], 'faster than 0.25 m/s with the astronaut in the workspace')
        first_abort = min(gp.sec(d.header.stamp) for d in aborts)
        t_still = next((t for t, v in samples if t > first_abort and v < gp.STILL_SPEED), None)
        print(f'phase 2 from t={t_switch:.2f} s, phase 3 from t={t_healed:.2f} s; astronaut '
              f'entered at t={t_entry:.2f} s; first '
              f'abort decision on the frame of t={first_abort:.2f} s; still at '
              f'{t_still if t_still is None else round(t_still, 2)} s; '
              f'{len(moving)} moving samples, all within {bound} s of a good decision')


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
