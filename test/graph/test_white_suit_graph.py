"""Graph test: a white-suited astronaut, whom no colour detector sees, makes iMETRO abort.

The lunar demo runs with the simulator's `appearance:=white_eva` (the white surface EVA suit:
the colour blobs key on orange, and YOLO was trained on the orange suit). The depth intrusion
detector of the workspace camera must raise human_enters_workspace, the mitigator decide
abort_task on it, and the task end aborted with the arm at its safe pose.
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

WALL_TIMEOUT = 180.0  # s: the graph renders RGB-D for two cameras on two shared cores


@pytest.mark.launch_test
@pytest.mark.graph
def generate_test_description():
    demo = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                        'lunar_habitat_demo.launch.py')
    return launch.LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(demo),
                                 launch_arguments={'console': 'false',
                                                   'scenario': 'abort_on_astronaut',
                                                   'appearance': 'white_eva',
                                                   'depth': 'true',
                                                   'seed': '0'}.items()),
        launch_testing.actions.ReadyToTest(),
    ])


class TestWhiteSuitAbort(unittest.TestCase):

    def test_depth_sees_the_white_suit_and_the_arm_aborts(self):
        listener = gp.GraphListener('white_suit_listener', hazards=True)
        try:
            ended = listener.spin_until(
                lambda: listener.status and listener.status[-1].state_name == 'aborted'
                and listener.status[-1].at_safe_pose, WALL_TIMEOUT)
            states = sorted({s.state_name for s in listener.status})
            self.assertTrue(ended, f'task did not end aborted at the safe pose; states: {states}')
            entry = next((m for m in listener.truth
                          if any(h.name == 'human_enters_workspace' for h in m.hazards)), None)
            self.assertIsNotNone(entry, 'ground truth never saw the astronaut enter')
            raised = [(gp.sec(m.header.stamp), h.source) for m in listener.hazards
                      for h in m.hazards if h.name == 'human_enters_workspace']
            self.assertTrue(raised, 'the detector never raised human_enters_workspace')
            t_raised, source = raised[0]
            print(f'astronaut (white suit) entered at t={gp.sec(entry.header.stamp):.2f} s; '
                  f'raised at t={t_raised:.2f} s by {source}')
            self.assertIn('depth@workspace_camera', source)
            self.assertGreaterEqual(t_raised, gp.sec(entry.header.stamp) - 1.0)
            aborts = [d for d in listener.decisions if d.action == 'abort_task']
            self.assertTrue(aborts, 'no abort_task decision')
            self.assertEqual(list(aborts[0].hazard_names), ['human_enters_workspace'])
        finally:
            listener.close()


@launch_testing.post_shutdown_test()
class TestShutdown(unittest.TestCase):

    def test_nodes_exit_cleanly(self, proc_info, proc_output):
        gp.assert_clean_exits(proc_info, proc_output)
