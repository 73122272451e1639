"""Replay a scenario bag through the real safety nodes (no simulator).

    ros2 launch safety_bringup replay.launch.py bag:=test/bags/imetro_abort_on_astronaut/bag
        [rate:=1.0] [environment:=lunar_habitat] [robot:=imetro] [depth:=false]

The bag supplies /clock, the camera images and the joint states; hazard_detector,
risk_mitigator, task_executor, safety_reporter and the auto operator run as in the demo, on the
bag's sim time. With depth:=true the detector runs its depth intrusion on the bag's depth
streams (the scenario bags hold them, 16UC1 millimetres); false, the default, runs it on colour
alone, as the demo's depth:=false does. The launch ends when the player has published the whole
bag. The executor's joint commands go nowhere: the arm in the bag moves as it did when the bag
was recorded.
As in safety_graph.launch.py, the `*_publishers` and `operator_servers` arguments say who may
publish (serve) the safety-critical channels; anyone else is an impostor.
"""
import sys

from launch import LaunchDescription
from launch.actions import (DeclareLaunchArgument, EmitEvent, ExecuteProcess, RegisterEventHandler,
                            TimerAction)
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from safety_bringup.launch_parts import (DETECTOR_REMAPPINGS, config_file, robot_config,
                                         trusted, trusted_arguments)


def _node(package: str, executable: str, *overrides, remappings=()) -> Node:
    return Node(package=package, executable=executable, name=executable, output='screen',
                ros_arguments=['--log-level', 'warn'],
                parameters=[config_file(package, f'{executable}.yaml'), {'use_sim_time': True},
                            *overrides],
                remappings=list(remappings))


def generate_launch_description() -> LaunchDescription:
    environment = {'environment': LaunchConfiguration('environment')}
    player = ExecuteProcess(
        cmd=[sys.executable, '-m', 'safety_tools', 'bag', 'play', LaunchConfiguration('bag'),
             '--rate', LaunchConfiguration('rate')],
        name='bag_player', output='screen')
    return LaunchDescription([
        DeclareLaunchArgument('bag', description='bag folder to replay'),
        DeclareLaunchArgument('rate', default_value='1.0', description='playback speed'),
        DeclareLaunchArgument('environment', default_value='lunar_habitat'),
        DeclareLaunchArgument('robot', default_value='imetro'),
        DeclareLaunchArgument('depth', default_value='false',
                              description="true: the detector's depth intrusion on the bag's "
                                          'depth streams; false: colour detectors only'),
        *trusted_arguments(),
        _node('hazard_detector', 'hazard_detector', environment, robot_config('hazard_detector'),
              {'depth_enabled': LaunchConfiguration('depth')}, remappings=DETECTOR_REMAPPINGS),
        _node('risk_mitigator', 'risk_mitigator', environment, trusted('risk_mitigator')),
        _node('task_executor', 'task_executor', robot_config('task_executor'),
              {'robot': LaunchConfiguration('robot')}, trusted('task_executor')),
        _node('safety_reporter', 'safety_reporter', environment,
              {'robot': LaunchConfiguration('robot')}, trusted('safety_reporter')),
        _node('safety_reporter', 'auto_operator'),
        # let the nodes start and discover each other before the first message
        TimerAction(period=2.0, actions=[player]),
        RegisterEventHandler(OnProcessExit(target_action=player, on_exit=[
            TimerAction(period=1.0, actions=[EmitEvent(event=Shutdown(reason='bag played'))])])),
    ])
