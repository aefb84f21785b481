<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>skypilot_view</name>
  <version>0.1.0</version>
  <description>The live view: Foxglove WebSocket server and the operator console page.</description>
  <maintainer email="dev@skypilot-robotics.org">Skypilot developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>skypilot_msgs</exec_depend>
  <exec_depend>skypilot_common</exec_depend>
  <!-- foxglove-sdk from PyPI (pinned in requirements/core.txt), as rosdep's pip keys name it -->
  <exec_depend>python3-foxglove-sdk-pip</exec_depend>
  <!-- the skypilot core (src/skypilot, pip-installed from pyproject.toml) and what it needs -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-regex</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-rosbags-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
