<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>safety_bringup</name>
  <version>0.1.0</version>
  <description>Launch files that bring up the HRRT safety graph: the simulator plus hazard_detector, risk_mitigator, task_executor and safety_reporter.</description>
  <maintainer email="maintainers@hrrt-safety.dev">HRRT safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>safety_sim</exec_depend>
  <exec_depend>hazard_detector</exec_depend>
  <exec_depend>risk_mitigator</exec_depend>
  <exec_depend>task_executor</exec_depend>
  <exec_depend>safety_reporter</exec_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
