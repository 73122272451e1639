"""`make demo`: the lunar-habitat sample stowage; an astronaut walks in and the arm aborts.

    ros2 launch safety_bringup lunar_habitat_demo.launch.py [scenario:=abort_on_astronaut]
        [seed:=0] [console:=true] [operator:=auto|none] ...

The iMETRO arm (UR10e on a rail and lift) in the simulated lunar habitat, with every argument
of safety_graph.launch.py available; see that file.
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import IncludeLaunchDescription
from launch.launch_description_sources import PythonLaunchDescriptionSource


def generate_launch_description() -> LaunchDescription:
    graph = os.path.join(get_package_share_directory('safety_bringup'), 'launch',
                         'safety_graph.launch.py')
    return LaunchDescription([IncludeLaunchDescription(
        PythonLaunchDescriptionSource(graph),
        launch_arguments={'environment': 'lunar_habitat', 'robot': 'imetro'}.items())])
