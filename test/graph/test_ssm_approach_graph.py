"""Graph test: an astronaut walks straight at iMETRO with depth on; the speed scales down first.

The lunar demo with the detector's depth intrusion on (`depth:=true`): the person hazard
carries the depth core's distance, the executor's speed and separation monitoring publishes
its verdict on `separation_state`. On the astronaut's straight walk into the workspace the
verdict must go below full speed (a reduced speed, 0 < scale < 1) before the first protective
stop, the stop must hold the arm (holding, or standing still for the abort), and the safety
report must say the distance and the speed.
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

WALL_TIMEOUT = 50.0  # s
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
                                                   'person_entry_time': ENTRY_TIME,
                                                   'person_speed': PERSON_SPEED,
                                                   'seed': '4000'}.items()),
        launch_testing.actions.ReadyToTest(),
    ])


class TestSeparationOnApproach(unittest.TestCase):

    def test_the_speed_scales_down_before_the_protective_stop(self):
        listener = gp.GraphListener('ssm_approach_listener', hazards=True)
        verdicts = []
        listener.node.create_subscription(SeparationState, 'separation_state', verdicts.append,
                                          qos.EVALUATOR)
        try:
            active = lambda: [v for v in verdicts if v.mode == SeparationState.MODE_ACTIVE]  # noqa: E731
            stopped = listener.spin_until(
                lambda: any(v.verdict == 'stop' for v in active()), WALL_TIMEOUT)
            listener.spin_for(1.0)
            timeline = [(round(gp.sec(v.header.stamp), 2), v.verdict, round(v.distance, 2),
                         round(v.speed_scale, 2)) for v in active()]
            print('separation verdicts (t, verdict, distance, scale):', timeline[:60])
            print('executor states:', [s.state_name for s in listener.status][-20:])
            self.assertTrue(stopped, f'no protective stop; verdicts {timeline[:40]}')
            first_stop = next(i for i, v in enumerate(active()) if v.verdict == 'stop')
            before = active()[:first_stop]
            reduced = [v for v in before if v.verdict == 'reduced']
            self.assertTrue(reduced, f'no reduced speed before the stop: {timeline[:40]}')
            self.assertTrue(all(0.0 < v.speed_scale < 1.0 for v in reduced))
            self.assertTrue(any(v.verdict == 'full' for v in before)
                            or reduced[0].distance > active()[first_stop].distance)
            raised = [h for m in listener.hazards for h in m.hazards
                      if h.name == 'human_enters_workspace']
            self.assertTrue(any(math.isfinite(h.min_distance) for h in raised),
                            'the person hazard never carried a distance')
            self.assertTrue(listener.spin_until(
                lambda: listener.state in ('holding', 'paused', 'mitigating', 'aborted')
                and listener.speed_now() < 0.05, 5.0), f'state {listener.state}')
            self.assertTrue(any('m away' in r.separation for r in listener.reports),
                            'the safety report never said the distance')
        finally:
            listener.close()


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
