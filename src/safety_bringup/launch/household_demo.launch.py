"""The household tool hand-off with Valkyrie; by default a person walks through the workspace.

    ros2 launch safety_bringup household_demo.launch.py
        [scenario:=slow_down_passerby|safe_handoff|supervise_collision] [seed:=0] ...

Every argument of safety_graph.launch.py is available; see that file.
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource
from launch.substitutions import LaunchConfiguration


def generate_launch_description() -> LaunchDescription:
    graph = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                         'safety_graph.launch.py')
    return LaunchDescription([
        DeclareLaunchArgument('scenario', default_value='slow_down_passerby',
                              description='safe_handoff, slow_down_passerby or '
                                          'supervise_collision'),
        IncludeLaunchDescription(PythonLaunchDescriptionSource(graph), launch_arguments={
            'environment': 'household', 'robot': 'valkyrie', 'person_entry_time': '2.0',
            'scenario': LaunchConfiguration('scenario')}.items()),
    ])
