<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hazard_detector_tools</name>
  <version>0.1.0</version>
  <description>Offline tooling of the hazard detector, kept off the robot: labelled YOLO datasets rendered from the MuJoCo scenes, the detect-eval measurement of the detectors against the simulator's ground truth, and YOLO training (hrrt detect-eval, hrrt train-detector).</description>
  <maintainer email="maintainers@hrrt-safety.dev">HRRT safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>hazard_detector</exec_depend>
  <exec_depend>safety_sim</exec_depend>
  <exec_depend>safety_common</exec_depend>
  <exec_depend>hrrt</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- mujoco comes from pip (requirements.lock.txt); training's torch and ultralytics from
       requirements-train.txt (make setup-train) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
