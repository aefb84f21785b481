<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>skypilot_bringup</name>
  <version>0.1.0</version>
  <description>Launch files for the Skypilot graph and the simulated coverage mission.</description>
  <maintainer email="dev@skypilot-robotics.org">Skypilot developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>skypilot_msgs</exec_depend>
  <exec_depend>skypilot_common</exec_depend>
  <exec_depend>skypilot_planner</exec_depend>
  <exec_depend>skypilot_localization</exec_depend>
  <exec_depend>skypilot_bridge</exec_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
