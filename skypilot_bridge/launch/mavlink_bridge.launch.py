"""mavlink_bridge with its YAML parameters (needs launch_ros: a full ROS 2 install).

A lifecycle node: with ``autostart:=true`` (the default) it configures and activates itself;
``autostart:=false`` leaves it unconfigured for a lifecycle manager or ``ros2 lifecycle set``.

    ros2 launch skypilot_bridge mavlink_bridge.launch.py url:=serial:/dev/ttyTHS1:921600 link_mode:=offboard

``namespace:=uav2`` runs it under /uav2 (default ``skypilot``: /skypilot/...); the YAML section
is passed as a dict, so its keys need no namespace.
"""

import os

import yaml
from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue


def _section(path, node):
    with open(path) as f:
        return yaml.safe_load(f)[node]["ros__parameters"]


def generate_launch_description():
    params = os.path.join(get_package_share_directory("skypilot_bridge"), "config", "mavlink_bridge.yaml")
    ns = LaunchConfiguration("namespace")
    return LaunchDescription([
        DeclareLaunchArgument("namespace", default_value="skypilot",
                              description="ROS namespace of this drone's graph (/NAMESPACE/...)"),
        DeclareLaunchArgument("url", default_value="udpin:0.0.0.0:14540",
                              description="MAVLink URL of the autopilot"),
        DeclareLaunchArgument("link_mode", default_value="mission",
                              description="mission (AUTO.MISSION) or offboard (setpoints)"),
        DeclareLaunchArgument("autostart", default_value="true",
                              description="configure and activate at start (false: wait for ChangeState)"),
        Node(package="skypilot_bridge", executable="mavlink_bridge", name="mavlink_bridge", namespace=ns,
             parameters=[_section(params, "mavlink_bridge"), {"url": LaunchConfiguration("url"),
                                  "link_mode": LaunchConfiguration("link_mode"),
                                  "autostart": ParameterValue(LaunchConfiguration("autostart"), value_type=bool)}],
             output="screen"),
    ])
