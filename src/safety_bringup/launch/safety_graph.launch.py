"""The safety graph on a simulated robot: MuJoCo sim + the four safety nodes, headless.

    ros2 launch safety_bringup safety_graph.launch.py [environment:=lunar_habitat]
        [robot:=imetro] [scenario:=abort_on_astronaut] [seed:=0] [console:=true]
        [model_path:=<RMAUM JSON>] [operator:=auto|none] [lighting_scale:=1.0]
        [respawn:=false] [yolo_mode:=async|sync] [appearance:=default|white_eva|...]
        [depth:=true|false] [<scenario parameter>:=<value> ...]
        [hazard_publishers:=[hazard_detector]] [decision_publishers:=[risk_mitigator]]
        [joint_command_publishers:=[task_executor]]
        [operator_servers:=[auto_operator, hrrt_operator]]

The scenario parameters of the simulator (safety_sim.parameters.SCENARIO_PARAMETERS: the
person's exact entry time, speed, path and direction, the lighting's intensity, tint and
direction, object places) are launch arguments of the same names, unset by default (-1.0, or
'default' for person_direction: as the seed draws them); `hrrt`'s scenario module writes them
(safety_tools.scenario.launch_arguments) so that a scenario found by a search replays here.

`lunar_habitat_demo.launch.py` (make demo) and `household_demo.launch.py` include this file
with their environment, robot and scenario.

Every node but the simulator runs on sim time (/clock). With console:=true the report console
prints each safety report as it happens and, once the task has ended, a one-screen summary;
its exit ends the launch. `ros2 launch` itself exits 0 whatever its processes do, so the
verdict is made here: the launch fails (exit code 1) when the console reports a failure or any
node of the graph dies. With console:=false the graph runs until Ctrl-C.

respawn:=true is for fault injection and long unattended runs: a node that dies (the sim or
one of the four safety nodes) is logged as a fault and started again after RESPAWN_DELAY
seconds, instead of ending the launch. The graph stays safe meanwhile without the launch's
help: the executor holds on the stale input (a protective stop), the reporter names the
silent node, and motion resumes only on a fresh, safe assessment once the node is back. A
restarted sim starts a fresh world at t = 0, and the executor starts the task over.

The `*_publishers` and `operator_servers` arguments (YAML lists of node names) say who may
publish hazards, decisions and joint commands and who may serve operator_request. Anyone else
on those channels, or a second node under an allowed name, is an impostor: the executor holds,
the simulator refuses joint commands, the report is ERROR and names it (safety_common's
publisher_watch; it detects, it does not authenticate). A test that inserts a relay names it
there. With operator:=auto, a person's `hrrt operator` is a second server: use operator:=none.
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, EmitEvent, LogInfo, RegisterEventHandler
from launch.conditions import IfCondition
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import EqualsSubstitution, LaunchConfiguration
from launch_ros.actions import Node
from safety_bringup.launch_parts import (DETECTOR_REMAPPINGS, config_file, robot_config,
                                         trusted, trusted_arguments)

#: the simulator's scenario parameters (safety_sim.parameters.SCENARIO_PARAMETERS), each a
#: launch argument of its name: name -> (unset value, what it is)
SCENARIO_ARGUMENTS = {
    'exact_entry_time': ('-1.0', 'sim time (s) the person enters, exactly (no seeded shift)'),
    'person_speed': ('-1.0', 'walking speed (m/s, 0.2 to 1.6) of the astronaut or passer-by'),
    'person_start_y': ('-1.0', 'lunar: y (m) where the walk starts, at x = 5.5'),
    'person_lane_y': ('-1.0', 'lunar: y (m) of the lane where the astronaut stops'),
    'person_stop_x': ('-1.0', 'lunar: x (m) where the astronaut stops'),
    'person_lane_x': ('-1.0', "household: x (m) of the passer-by's lane"),
    'person_direction': ('default', 'household: right_to_left or left_to_right'),
    'lighting_intensity': ('-1.0', 'light intensity 0.2 to 2.0 (replaces lighting_scale)'),
    'lighting_tint_r': ('-1.0', 'red factor of the lights, 0.8 to 1.2'),
    'lighting_tint_g': ('-1.0', 'green factor of the lights, 0.8 to 1.2'),
    'lighting_tint_b': ('-1.0', 'blue factor of the lights, 0.8 to 1.2'),
    'lighting_azimuth': ('-1.0', 'azimuth (deg) the key light shines towards'),
    'lighting_elevation': ('-1.0', 'elevation (deg, 35 to 88) of the key light'),
    'sample_x': ('-1.0', 'lunar: x (m) of the sample on the bench'),
    'sample_y': ('-1.0', 'lunar: y (m) of the sample on the bench'),
    'obstacle_x': ('-1.0', 'household: x (m) of the cereal box on the table'),
    'obstacle_y': ('-1.0', 'household: y (m) of the cereal box on the table'),
}


SIGNAL_EXITS = (0, -2, -15)  # clean exit, or stopped by launch's SIGINT / SIGTERM
# s before a dead node is started again (respawn:=true); longer than the executor's report_timeout
# (1.5 s) plus its stop bound, so even a dead reporter is a hold the arm has stopped in
RESPAWN_DELAY = 2.0


class GraphFailure(RuntimeError):
    """A process of the graph failed; raising it makes `ros2 launch` exit 1."""


def _on_console_exit(event, context):
    if event.returncode != 0:
        raise GraphFailure(f'the report console says the run failed (exit {event.returncode})')
    return [EmitEvent(event=Shutdown(reason='task ended'))]


def _on_node_exit(event, context):
    if event.returncode in SIGNAL_EXITS:
        return None
    if context.is_shutdown:
        # raising here would skip the event's other handlers (launch_testing's exit-code
        # record among them) in the middle of tear-down; the error is said, and the exit code
        # stays on the record for whoever checks it
        return [LogInfo(msg=f'ERROR: {event.action.name} exited {event.returncode} while the '
                            'graph was shutting down')]
    if context.launch_configurations.get('respawn', 'false').lower() == 'true':
        return [LogInfo(msg=f'FAULT: {event.action.name} died (exit {event.returncode}); '
                            f'restarting it in {RESPAWN_DELAY:.0f} s (respawn:=true). The robot '
                            'holds until it is back and a fresh, safe assessment arrives.')]
    raise GraphFailure(f'{event.action.name} died (exit {event.returncode}); '
                       'a safety graph with a dead node is not safe to run')


def _safety_node(package: str, executable: str, *overrides, remappings=()) -> Node:
    """Return a node with its package's config file, on sim time, showing only problems."""
    return Node(package=package, executable=executable, name=executable, output='screen',
                ros_arguments=['--log-level', 'warn'],  # the console shows the reports
                parameters=[config_file(package, f'{executable}.yaml'), {'use_sim_time': True},
                            *overrides],
                remappings=list(remappings),
                respawn=LaunchConfiguration('respawn'), respawn_delay=RESPAWN_DELAY)


ENVIRONMENT = {'environment': LaunchConfiguration('environment')}
ROBOT = {'robot': LaunchConfiguration('robot')}


def generate_launch_description() -> LaunchDescription:
    console = Node(
        package='safety_reporter', executable='report_console', name='report_console',
        output='screen',
        parameters=[config_file('safety_reporter', 'report_console.yaml'),
                    {'use_sim_time': True, 'timeout': LaunchConfiguration('timeout'),
                     'linger': LaunchConfiguration('linger')}],
        condition=IfCondition(LaunchConfiguration('console')))
    sim = Node(package='safety_sim', executable='sim_node', name='sim_node', output='screen',
               ros_arguments=['--log-level', 'warn'],
               respawn=LaunchConfiguration('respawn'), respawn_delay=RESPAWN_DELAY,
               parameters=[config_file('safety_sim', 'safety_sim.yaml'), ENVIRONMENT,
                           {'scenario': LaunchConfiguration('scenario'),
                            'seed': LaunchConfiguration('seed'),
                            'astronaut_entry_time': LaunchConfiguration('person_entry_time'),
                            'camera_width': LaunchConfiguration('camera_width'),
                            'camera_height': LaunchConfiguration('camera_height'),
                            'lighting_scale': LaunchConfiguration('lighting_scale'),
                            'appearance': LaunchConfiguration('appearance'),
                            'randomize_lighting': LaunchConfiguration('randomize_lighting'),
                            'randomize_objects': LaunchConfiguration('randomize_objects'),
                            'real_time_factor': LaunchConfiguration('real_time_factor'),
                            'wait_for_graph': True,
                            'wait_for_evaluators': LaunchConfiguration('wait_for_evaluators'),
                            **{name: LaunchConfiguration(name) for name in SCENARIO_ARGUMENTS}},
                           trusted('sim_node')])
    arguments = [
        DeclareLaunchArgument('environment', default_value='lunar_habitat',
                              description='lunar_habitat or household'),
        DeclareLaunchArgument('robot', default_value='imetro', description='imetro or valkyrie'),
        DeclareLaunchArgument('scenario', default_value='abort_on_astronaut',
                              description='a scenario of the environment (see sim/README.md)'),
        DeclareLaunchArgument('seed', default_value='0', description='randomisation seed'),
        DeclareLaunchArgument('person_entry_time', default_value='7.0',
                              description='sim time (s, +-1 by seed) at which the astronaut or '
                                          'passer-by enters, in scenarios that have one'),
        DeclareLaunchArgument('lighting_scale', default_value='1.0',
                              description='light intensity factor, 0.2 to 2.0'),
        DeclareLaunchArgument('appearance', default_value='default',
                              description="how the people look: default (orange), random, "
                                          'white_eva or blue_shirt (safety_sim.appearance)'),
        DeclareLaunchArgument('randomize_lighting', default_value='false',
                              description='true: intensity (0.2-2.0, overrides lighting_scale), '
                                          'tint and direction drawn from the seed'),
        DeclareLaunchArgument('randomize_objects', default_value='false',
                              description='true: object poses jittered by the seed'),
        DeclareLaunchArgument('real_time_factor', default_value='1.0',
                              description='sim seconds per wall second (trials run faster)'),
        DeclareLaunchArgument('camera_width', default_value='320',
                              description='camera image width (scenario bags use 160)'),
        DeclareLaunchArgument('camera_height', default_value='240',
                              description='camera image height (scenario bags use 120)'),
        DeclareLaunchArgument('console', default_value='true',
                              description='print reports and exit with a summary at task end'),
        DeclareLaunchArgument('wait_for_evaluators', default_value='0',
                              description='the sim starts only once this many nodes listen to '
                                          'its ground truth (bag recorders, trial evaluators)'),
        DeclareLaunchArgument('linger', default_value='1.0',
                              description='sim seconds the console keeps listening after the '
                                          'task ended (scenario bags use more)'),
        DeclareLaunchArgument('timeout', default_value='120.0',
                              description='wall seconds before the console gives up (exit 1)'),
        DeclareLaunchArgument('yolo_mode', default_value='async',
                              description='the detector\'s YOLO: async (each frame assessed at '
                                          'once with the newest finished YOLO boxes) or sync '
                                          '(each frame waits for its own YOLO pass)'),
        DeclareLaunchArgument('depth', default_value='false',
                              description="true: the detector's depth intrusion on the RGB-D "
                                          'streams, which sees people of any colour; false: '
                                          'colour detectors only, and the simulator renders no '
                                          'depth. Off by default: on a 2-core machine the depth '
                                          'path makes assessments late and the robot holds '
                                          '(docs/limits.md)'),
        DeclareLaunchArgument('model_path', default_value='',
                              description='RMAUM JSON; empty: the installed model of the environment'),
        DeclareLaunchArgument('operator', default_value='auto',
                              description='auto: answer operator requests from the auto-answer '
                                          'policy (marked automatic); none: a person answers '
                                          'with `hrrt operator` in another terminal'),
        DeclareLaunchArgument('respawn', default_value='false',
                              description='true: a node that dies is logged as a fault and '
                                          f'restarted after {RESPAWN_DELAY:.0f} s (fault '
                                          'injection); false: any death ends the launch, exit 1'),
        *trusted_arguments(),
        *(DeclareLaunchArgument(name, default_value=unset,
                                description=f'{meaning}; {unset}: unset, as the seed draws it')
          for name, (unset, meaning) in SCENARIO_ARGUMENTS.items()),
    ]
    auto_operator = Node(
        package='safety_reporter', executable='auto_operator', name='auto_operator',
        output='screen', ros_arguments=['--log-level', 'warn'],
        parameters=[config_file('safety_reporter', 'auto_operator.yaml'), {'use_sim_time': True}],
        condition=IfCondition(EqualsSubstitution(LaunchConfiguration('operator'), 'auto')))
    nodes = [
        sim,
        _safety_node('hazard_detector', 'hazard_detector', ENVIRONMENT,
                     robot_config('hazard_detector'),
                     {'yolo_mode': LaunchConfiguration('yolo_mode'),
                      'depth_enabled': LaunchConfiguration('depth')},
                     remappings=DETECTOR_REMAPPINGS),
        _safety_node('risk_mitigator', 'risk_mitigator', ENVIRONMENT,
                     {'model_path': LaunchConfiguration('model_path')}, trusted('risk_mitigator')),
        _safety_node('task_executor', 'task_executor', robot_config('task_executor'), ROBOT,
                     trusted('task_executor')),
        _safety_node('safety_reporter', 'safety_reporter', ENVIRONMENT, ROBOT,
                     trusted('safety_reporter')),
    ]
    return LaunchDescription([
        *arguments,
        *nodes,
        auto_operator,
        console,
        RegisterEventHandler(OnProcessExit(target_action=console, on_exit=_on_console_exit)),
        *(RegisterEventHandler(OnProcessExit(target_action=n, on_exit=_on_node_exit))
          for n in nodes),
    ])
