<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>skypilot_fleet</name>
  <version>0.1.0</version>
  <description>Several drones over one field: the fleet_coordinator node (a thin adapter over skypilot.fleet).</description>
  <maintainer email="dev@skypilot-robotics.org">Skypilot developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>skypilot_msgs</exec_depend>
  <exec_depend>skypilot_common</exec_depend>
  <exec_depend>skypilot_planner</exec_depend>
  <exec_depend>skypilot_bridge</exec_depend>
  <exec_depend>skypilot_bringup</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <!-- the skypilot core (pip-installed) and what it needs at run time -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-regex</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
