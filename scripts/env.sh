# Source this file to use the workspace: `source scripts/env.sh`.
# It sets up the underlay (a sourced /opt/ros/jazzy, or the .venv with the ros-jazzy-* wheels)
# and, unless --underlay-only is given, the colcon overlay in ros2_ws/install.
_hrrt_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ "${ROS_DISTRO:-}" = "jazzy" ] && [ -z "${HRRT_FORCE_WHEELS:-}" ] && [ -z "${_HRRT_VENV_UNDERLAY:-}" ]; then
  : # system ROS already sourced: it is the underlay
else
  export _HRRT_VENV_UNDERLAY=1
  export AMENT_PREFIX_PATH="$_hrrt_root/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
  export CMAKE_PREFIX_PATH="$_hrrt_root/.venv${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
  export ROS_DISTRO=jazzy
fi
export VIRTUAL_ENV="$_hrrt_root/.venv"
case ":$PATH:" in *":$VIRTUAL_ENV/bin:"*) ;; *) export PATH="$VIRTUAL_ENV/bin:$PATH" ;; esac
export MUJOCO_GL=${MUJOCO_GL:-egl}
export RMW_IMPLEMENTATION=${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}
export HOME=${HOME:-$_hrrt_root}
if [ "${1:-}" != "--underlay-only" ] && [ -f "$_hrrt_root/ros2_ws/install/setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$_hrrt_root/ros2_ws/install/setup.bash"
fi
unset _hrrt_root
