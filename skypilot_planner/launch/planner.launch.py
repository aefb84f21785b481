"""coverage_mapper + planner with their YAML parameters (needs launch_ros: a full ROS 2 install).

    ros2 launch skypilot_planner planner.launch.py map_yaml:=/path/to/field.yaml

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


def _section(path, node):
    with open(path) as f:
        return yaml.safe_load(f)[node]["ros__parameters"]


def generate_launch_description():
    params = os.path.join(get_package_share_directory("skypilot_planner"), "config", "planner.yaml")
    map_yaml = LaunchConfiguration("map_yaml")
    ns = LaunchConfiguration("namespace")
    return LaunchDescription([
        DeclareLaunchArgument("namespace", default_value="skypilot",
                              description="ROS namespace of this drone's graph (/NAMESPACE/...)"),
        DeclareLaunchArgument("map_yaml", description="map_server YAML of the field"),
        Node(package="skypilot_planner", executable="coverage_mapper", name="coverage_mapper", namespace=ns,
             parameters=[_section(params, "coverage_mapper"), {"map_yaml": map_yaml}], output="screen"),
        Node(package="skypilot_planner", executable="planner", name="planner", namespace=ns,
             parameters=[_section(params, "planner")], output="screen"),
    ])
