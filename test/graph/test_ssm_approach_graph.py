"""Graph test: an astronaut walks straight at iMETRO with depth on; the speed scales down first.

The lunar demo with the detector's depth intrusion on (`depth:=true`) and the white suit
(`appearance:=white_eva`, which the colour detectors do not see), so the person hazard is
raised from the same depth frames that measure the distance: the person hazard carries the
depth core's distance, and the executor's speed and separation monitoring publishes
its verdict on `separation_state`. On the astronaut's straight walk into the workspace the
verdict must go below full speed (a reduced speed, 0 < scale < 1) before the arm first stops
(the abort's pause or a protective stop, whichever comes first: the RMAUM decides the abort
on the same hazard), any protective stop verdict must come after a reduced one, and the
safety report must say the distance and the speed.
"""
import math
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

from safety_common import qos  # noqa: E402
from safety_interfaces.msg import SeparationState  # noqa: E402

WALL_TIMEOUT = 55.0  # s
ENTRY_TIME = '3.0'  # s sim: the astronaut's torso crosses x = 2.5 (seed 4000 shifts it)
# m/s: a slow walk crosses iMETRO's band between S_p at full speed (2.31 m) and standing still
# (1.58 m) in about 1.5 s, several of the detector's frames even on a loaded machine
PERSON_SPEED = '0.5'


@pytest.mark.launch_test
@pytest.mark.graph
def generate_test_description():
    demo = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'lunar_habitat_demo.launch.py')
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(demo),
                                 launch_arguments={'console': 'false',
                                                   'scenario': 'abort_on_astronaut',
                                                   'depth': 'true',
                                                   'appearance': 'white_eva',
                                                   'person_entry_time': ENTRY_TIME,
                                                   'person_speed': PERSON_SPEED,
                                                   'seed': '4000'}.items()),
        launch_testing.actions.ReadyToTest(),
    ])


class TestSeparationOnApproach(unittest.TestCase):

    def test_the_speed_scales_down_before_the_arm_stops(self):
        listener = gp.GraphListener('ssm_approach_listener', hazards=True)
        verdicts = []
        listener.node.create_subscription(SeparationState, 'separation_state', verdicts.append,
                                          qos.EVALUATOR)

        def active():
            return [v for v in verdicts if v.mode == SeparationState.MODE_ACTIVE]

        def first_stop():
            # the first status that stops the arm for the person: the mitigation's pause or a
            # protective stop (a loaded machine's late assessments hold it too, for no person)
            return next((s for s in listener.status if s.state_name == 'paused'
                         or s.state_name == 'holding' and 'protective stop' in s.reason), None)

        try:
            stopped = listener.spin_until(lambda: first_stop() is not None and any(
                'm away' in r.separation for r in listener.reports), WALL_TIMEOUT)
            timeline = [(round(gp.sec(v.header.stamp), 2), v.verdict, round(v.distance, 2),
                         round(v.speed_scale, 2)) for v in active()]
            print('separation verdicts (t, verdict, distance, scale):', timeline[:60])
            print('executor states:', [(round(gp.sec(st.header.stamp), 2), st.state_name,
                                        st.reason[:50]) for st in listener.status][-8:])
            print('person hazards (t, source, distance):', [
                (round(gp.sec(m.header.stamp), 2), h.source, round(h.min_distance, 2))
                for m in listener.hazards for h in m.hazards
                if h.name == 'human_enters_workspace'][:8])
            self.assertTrue(stopped, f'the arm never stopped, or no report said the distance; '
                            f'verdicts {timeline[:40]}')
            t_stop = gp.sec(first_stop().header.stamp)
            reduced = [v for v in active() if v.verdict == 'reduced']
            self.assertTrue(reduced and all(0.0 < v.speed_scale < 1.0 for v in reduced),
                            f'no reduced speed: {timeline[:40]}')
            t_reduced = gp.sec(reduced[0].header.stamp)
            # the arm had not stopped for the person yet: running, or holding for an input a
            # loaded machine delivers late (the clock, a decision), never for the person
            before = [st for st in listener.status if gp.sec(st.header.stamp) < t_reduced]
            self.assertTrue(before and (before[-1].state_name == 'running' or (
                before[-1].state_name == 'holding'
                and 'protective stop' not in before[-1].reason)),
                f'the arm had stopped for the person before the speed was reduced: '
                f'{[(st.state_name, st.reason[:40]) for st in before[-3:]]}')
            self.assertIn('running', [st.state_name for st in before])
            self.assertLessEqual(t_reduced, t_stop,
                                 f'the arm stopped ({first_stop().state_name}, t={t_stop:.2f}) '
                                 f'before the speed was reduced: {timeline[:40]}')
            stops = [i for i, v in enumerate(active()) if v.verdict == 'stop']
            if stops:
                self.assertIn('reduced', [v.verdict for v in active()[:stops[0]]], timeline)
            raised = [h for m in listener.hazards for h in m.hazards
                      if h.name == 'human_enters_workspace']
            self.assertTrue(any(math.isfinite(h.min_distance) for h in raised),
                            'the person hazard never carried a distance')
        finally:
            listener.close()


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
