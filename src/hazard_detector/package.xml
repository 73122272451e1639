<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hazard_detector</name>
  <version>0.1.0</version>
  <description>Finds hazards in camera images (lighting-normalised colour blobs), filters them over time and publishes the hazard array with the detector's health.</description>
  <maintainer email="maintainers@hrrt-safety.dev">HRRT safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>safety_interfaces</exec_depend>
  <exec_depend>safety_common</exec_depend>
  <exec_depend>hrrt</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- depth_intrusion: 3-D connected components -->
  <exec_depend>python3-scipy</exec_depend>
  <!-- depth_intrusion's tests render depth frames from the scenes; nothing the node runs
       imports safety_sim or hazard_detector_tools (test_on_robot_imports checks). The node,
       YOLO-worker and self-occlusion tests render their frames with hazard_detector_tools,
       which is not a test_depend: it exec_depends on this package, and colcon refuses the
       cycle. -->
  <test_depend>safety_sim</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
