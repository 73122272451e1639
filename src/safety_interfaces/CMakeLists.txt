cmake_minimum_required(VERSION 3.16)
project(safety_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(sensor_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Hazard.msg"
  "msg/HazardArray.msg"
  "msg/MitigationDecision.msg"
  "msg/TaskStatus.msg"
  "msg/SafetyReport.msg"
  "msg/GroundTruthSafety.msg"
  "msg/SeparationState.msg"
  "srv/OperatorRequest.srv"
  DEPENDENCIES std_msgs builtin_interfaces sensor_msgs geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
