"""The lunar-habitat sample-stowage scenario: MuJoCo sim + the four safety nodes, headless.

    ros2 launch safety_bringup lunar_habitat_demo.launch.py [scenario:=abort_on_astronaut]
        [seed:=0] [console:=true]

Every node but the simulator runs on sim time (/clock). With console:=true the report console
prints each safety report as it happens and, once the task has ended, a one-screen summary;
its exit ends the launch (exit code 0). With console:=false the graph runs until Ctrl-C.
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, EmitEvent, RegisterEventHandler
from launch.conditions import IfCondition
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def _config(package: str, name: str) -> str:
    return os.path.join(get_package_share_directory(package), 'config', name)


def generate_launch_description() -> LaunchDescription:
    scenario = LaunchConfiguration('scenario')
    seed = LaunchConfiguration('seed')
    sim_time = {'use_sim_time': True}
    quiet = ['--log-level', 'warn']  # the console shows the reports; nodes show only problems
    console = Node(
        package='safety_reporter', executable='report_console', name='report_console',
        output='screen', parameters=[sim_time, {'timeout': LaunchConfiguration('timeout')}],
        condition=IfCondition(LaunchConfiguration('console')))
    return LaunchDescription([
        DeclareLaunchArgument('scenario', default_value='abort_on_astronaut',
                              description='safe_stowage or abort_on_astronaut'),
        DeclareLaunchArgument('seed', default_value='0', description='randomisation seed'),
        DeclareLaunchArgument('console', default_value='true',
                              description='print reports and exit with a summary at task end'),
        DeclareLaunchArgument('timeout', default_value='120.0',
                              description='wall seconds before the console gives up (exit 1)'),
        Node(package='safety_sim', executable='sim_node', name='sim_node', output='screen', ros_arguments=quiet,
             parameters=[_config('safety_sim', 'safety_sim.yaml'),
                         {'scenario': scenario, 'seed': seed}]),
        Node(package='hazard_detector', executable='hazard_detector', name='hazard_detector',
             output='screen', ros_arguments=quiet, parameters=[_config('hazard_detector', 'hazard_detector.yaml'),
                                       sim_time]),
        Node(package='risk_mitigator', executable='risk_mitigator', name='risk_mitigator',
             output='screen', ros_arguments=quiet, parameters=[_config('risk_mitigator', 'risk_mitigator.yaml'),
                                       sim_time]),
        Node(package='task_executor', executable='task_executor', name='task_executor',
             output='screen', ros_arguments=quiet, parameters=[_config('task_executor', 'task_executor.yaml'), sim_time]),
        Node(package='safety_reporter', executable='safety_reporter', name='safety_reporter',
             output='screen', ros_arguments=quiet, parameters=[_config('safety_reporter', 'safety_reporter.yaml'),
                                       sim_time]),
        console,
        RegisterEventHandler(OnProcessExit(target_action=console,
                                           on_exit=[EmitEvent(event=Shutdown(reason='task ended'))])),
    ])
