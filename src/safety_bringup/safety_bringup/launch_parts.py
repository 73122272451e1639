"""What the safety graph's launch files share: where configs live, the detector's remapping."""
import os

from ament_index_python.packages import get_package_share_directory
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
