<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>risk_mitigator</name>
  <version>0.1.0</version>
  <description>Runs the risk mitigating action-utility model (RMAUM) on each hazard assessment and publishes the latched mitigation decision; fails safe to hold.</description>
  <maintainer email="maintainers@hrrt-safety.dev">HRRT safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>safety_interfaces</exec_depend>
  <exec_depend>safety_common</exec_depend>
  <exec_depend>hrrt</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
