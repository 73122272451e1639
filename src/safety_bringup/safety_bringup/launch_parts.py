"""What the safety graph's launch files share: where configs live, the detector's remapping,
which nodes may publish (serve) each safety-critical channel."""
import os

from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution, PythonExpression

#: the detector's second view is the household's room camera (lunar has none: unused there)
DETECTOR_REMAPPINGS = [('second_camera/image_raw', 'room_camera/image_raw')]


def config_file(package: str, name: str) -> str:
    """Return the path of a node's config file: <share of package>/config/<name>."""
    return os.path.join(get_package_share_directory(package), 'config', name)


def robot_config(package: str) -> PathJoinSubstitution:
    """Return the robot's overrides of a node's config: config/<package>_<robot>.yaml."""
    return PathJoinSubstitution([
        get_package_share_directory(package), 'config',
        PythonExpression([f"'{package}_' + '", LaunchConfiguration('robot'), "' + '.yaml'"])])


#: the nodes that may publish (serve) each safety-critical channel, by the parameter that says
#: so (safety_common.publisher_watch): anyone else there is an impostor, and the graph holds.
#: Each is a launch argument too, a YAML list: a test that puts a relay in between names the
#: relay (`decision_publishers:=[relay_decisions]`). hrrt_operator is the operator console.
TRUSTED = {
    'hazard_publishers': ('hazard_detector',),
    'decision_publishers': ('risk_mitigator',),
    'joint_command_publishers': ('task_executor',),
    'operator_servers': ('auto_operator', 'hrrt_operator'),
}
#: which of them each node watches
WATCHES = {
    'risk_mitigator': ('hazard_publishers',),
    'task_executor': ('decision_publishers', 'hazard_publishers', 'joint_command_publishers',
                      'operator_servers'),
    'safety_reporter': tuple(TRUSTED),
    'sim_node': ('joint_command_publishers',),
}


def trusted_arguments() -> list[DeclareLaunchArgument]:
    """Return the launch arguments of TRUSTED, each defaulting to its nodes as a YAML list."""
    return [DeclareLaunchArgument(
        name, default_value=f'[{", ".join(nodes)}]',
        description=f'the nodes allowed as {name.replace("_", " ")}, a YAML list; anyone else '
                    "is an impostor (\"['*']\" watches nothing)")
        for name, nodes in TRUSTED.items()]


def trusted(node: str) -> dict:
    """Return the allowed-publisher parameters `node` watches, from the launch arguments."""
    return {name: LaunchConfiguration(name) for name in WATCHES[node]}
