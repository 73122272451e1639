<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>safety_tools</name>
  <version>0.1.0</version>
  <description>Operator and CI tools of the safety graph behind `hrrt bag` and `hrrt operator`: rosbag2 MCAP record and play with rosbags, and the interactive operator console.</description>
  <maintainer email="maintainers@hrrt-safety.dev">HRRT safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rosidl_runtime_py</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>safety_interfaces</exec_depend>
  <exec_depend>safety_common</exec_depend>
  <exec_depend>hrrt</exec_depend>
  <exec_depend>safety_sim</exec_depend>
  <exec_depend>task_executor</exec_depend>
  <exec_depend>safety_bringup</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
