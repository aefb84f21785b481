cmake_minimum_required(VERSION 3.8)
project(skypilot_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)
# actions: their goal / result / feedback wrap action_msgs types (GoalInfo, GoalStatus)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Cell.msg"
  "msg/CoverageMap.msg"
  "msg/PathPlan.msg"
  "msg/VehicleState.msg"
  "srv/PlanPath.srv"
  "srv/Takeoff.srv"
  "action/CoverageSearch.action"
  "action/FleetCoverageSearch.action"
  DEPENDENCIES std_msgs geometry_msgs builtin_interfaces action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
