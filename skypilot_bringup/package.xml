<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>skypilot_bringup</name>
  <version>0.1.0</version>
  <description>Launch files for the Skypilot graph and the simulated coverage mission.</description>
  <maintainer email="dev@skypilot-robotics.org">Skypilot developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>skypilot_msgs</exec_depend>
  <exec_depend>skypilot_common</exec_depend>
  <exec_depend>skypilot_planner</exec_depend>
  <exec_depend>skypilot_localization</exec_depend>
  <exec_depend>skypilot_bridge</exec_depend>
  <exec_depend>skypilot_view</exec_depend>
  <!-- The skypilot core (src/skypilot, pip-installed from pyproject.toml: no rosdep key) and
       what it needs at run time (pyproject's dependencies), so rosdep installs them. -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-regex</exec_depend>
  <!-- bag_record / bag_play / regress read and write bags with the core's rosbags extra -->
  <exec_depend>python3-rosbags-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
