"""coverage_mapper + planner with their YAML parameters (needs launch_ros: a full ROS 2 install).

    ros2 launch skypilot_planner planner.launch.py map_yaml:=/path/to/field.yaml
"""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def generate_launch_description():
    params = os.path.join(get_package_share_directory("skypilot_planner"), "config", "planner.yaml")
    map_yaml = LaunchConfiguration("map_yaml")
    return LaunchDescription([
        DeclareLaunchArgument("map_yaml", description="map_server YAML of the field"),
        Node(package="skypilot_planner", executable="coverage_mapper", name="coverage_mapper",
             parameters=[params, {"map_yaml": map_yaml}], output="screen"),
        Node(package="skypilot_planner", executable="planner", name="planner",
             parameters=[params], output="screen"),
    ])
