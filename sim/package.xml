<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>safety_sim</name>
  <version>0.1.0</version>
  <description>MuJoCo simulation of the iMETRO lunar-habitat testbed (rail + lift + UR10e, sample stowage, astronaut): a ROS-free core and an rclpy node that is the /clock source.</description>
  <maintainer email="maintainers@hrrt-safety.dev">HRRT safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>safety_interfaces</exec_depend>
  <exec_depend>safety_common</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- mujoco comes from pip (requirements.lock.txt) -->

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-opencv</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
