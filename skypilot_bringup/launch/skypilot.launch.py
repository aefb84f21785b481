"""The whole graph on the vehicle: coverage_mapper, planner, radar_localizer, mavlink_bridge.

    ros2 launch skypilot_bringup skypilot.launch.py map_yaml:=/path/field.yaml \
        url:=serial:/dev/ttyTHS1:921600 origin_lat:=47.3977 origin_lon:=8.5456

``sim:=true`` adds radar_sim (ray-cast scans) and the PX4-like vehicle (`skypilot sim vehicle`),
for a machine with neither radar nor autopilot. ``record:=true`` records the mission to
``record_path`` (rosbag2, ``record_storage`` mcap or sqlite3): every topic on the graph, with
the map and the nodes' parameter files in the bag's metadata, ready for `skypilot regress`.
``executive:=true`` (default) adds coverage_executive, the CoverageSearch action server
(``ros2 action send_goal /skypilot/coverage_search skypilot_msgs/action/CoverageSearch ...``);
it commands nothing until a goal arrives, and ``executive:=false`` leaves the graph as before.
``namespace:=uav2`` puts the whole graph under /uav2 (default ``skypilot``: /skypilot/...);
a second drone is a second launch with its own namespace, url and (sim) port, e.g.

    ros2 launch skypilot_bringup skypilot.launch.py namespace:=uav2 sim:=true sim_port:=14541 \
        url:=udpin:0.0.0.0:14541 map_yaml:=...

Each node reads its YAML section (``coverage_mapper:`` ...) here and gets it as a dict, so
the parameter files need no namespace in their keys. /initialpose is remapped into the
namespace when it is not the default one (rviz: set the pose tool's topic to /uav2/initialpose).
Needs launch_ros (a full ROS 2 install).
"""

import os

import yaml
from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess, OpaqueFunction
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def _share(package, *parts):
    return os.path.join(get_package_share_directory(package), *parts)


def _section(path, node):
    """The node's ``ros__parameters`` from a package YAML (keys without namespace)."""
    with open(path) as f:
        return yaml.safe_load(f)[node]["ros__parameters"]


def _initialpose_remap(context):
    """Remap /initialpose into the drone's namespace unless it is the default drone."""
    ns = context.perform_substitution(LaunchConfiguration("namespace")).strip("/")
    return [] if ns in ("", "skypilot") else [("/initialpose", f"/{ns}/initialpose")]


def generate_launch_description():
    map_yaml = LaunchConfiguration("map_yaml")
    sim = LaunchConfiguration("sim")
    ns = LaunchConfiguration("namespace")
    planner_params = _share("skypilot_planner", "config", "planner.yaml")
    localizer_params = _share("skypilot_localization", "config", "radar_localizer.yaml")
    radar_sim_params = _share("skypilot_localization", "config", "radar_sim.yaml")
    bridge_params = _share("skypilot_bridge", "config", "mavlink_bridge.yaml")
    return LaunchDescription([
        DeclareLaunchArgument("map_yaml", description="map_server YAML of the field"),
        DeclareLaunchArgument("namespace", default_value="skypilot",
                              description="ROS namespace of this drone's graph (/NAMESPACE/...)"),
        DeclareLaunchArgument("sim_port", default_value="14540",
                              description="sim:=true: the UDP port the simulated vehicle sends to"),
        DeclareLaunchArgument("url", default_value="udpin:0.0.0.0:14540",
                              description="MAVLink URL of the autopilot (serial:DEV:BAUD or udpin:HOST:PORT)"),
        DeclareLaunchArgument("origin_lat", default_value="nan", description="field origin latitude (deg)"),
        DeclareLaunchArgument("origin_lon", default_value="nan", description="field origin longitude (deg)"),
        DeclareLaunchArgument("sim", default_value="false", description="add radar_sim and the simulated vehicle"),
        DeclareLaunchArgument("record", default_value="false", description="record the mission to a rosbag2 bag"),
        DeclareLaunchArgument("executive", default_value="true",
                              description="add coverage_executive (the coverage_search action server)"),
        DeclareLaunchArgument("record_path", default_value="mission_bag", description="bag folder to create"),
        DeclareLaunchArgument("record_storage", default_value="mcap", description="mcap or sqlite3"),
        Node(package="skypilot_planner", executable="coverage_mapper", name="coverage_mapper", namespace=ns,
             parameters=[_section(planner_params, "coverage_mapper"), {"map_yaml": map_yaml}], output="screen"),
        Node(package="skypilot_planner", executable="planner", name="planner", namespace=ns,
             parameters=[_section(planner_params, "planner")], output="screen"),
        OpaqueFunction(function=lambda context: [Node(
            package="skypilot_localization", executable="radar_localizer", name="radar_localizer", namespace=ns,
            parameters=[_section(localizer_params, "radar_localizer")], remappings=_initialpose_remap(context),
            output="screen")]),
        Node(package="skypilot_bridge", executable="mavlink_bridge", name="mavlink_bridge", namespace=ns,
             parameters=[_section(bridge_params, "mavlink_bridge"), {"url": LaunchConfiguration("url"),
                                         "origin_lat": LaunchConfiguration("origin_lat"),
                                         "origin_lon": LaunchConfiguration("origin_lon")}],
             output="screen"),
        Node(package="skypilot_bringup", executable="coverage_executive", name="coverage_executive", namespace=ns,
             output="screen", condition=IfCondition(LaunchConfiguration("executive"))),
        Node(package="skypilot_localization", executable="radar_sim", name="radar_sim", namespace=ns,
             parameters=[_section(radar_sim_params, "radar_sim"), {"map_yaml": map_yaml}], output="screen",
             condition=IfCondition(sim)),
        ExecuteProcess(cmd=["skypilot", "sim", "vehicle", "--url",
                            ["udpout:127.0.0.1:", LaunchConfiguration("sim_port")]],
                       output="screen", condition=IfCondition(sim)),
        Node(package="skypilot_bringup", executable="bag_record", name="bag_record", output="screen",
             arguments=[LaunchConfiguration("record_path"), "--all", "--storage", LaunchConfiguration("record_storage"),
                        "--map-yaml", map_yaml, "--params", planner_params, localizer_params, bridge_params],
             condition=IfCondition(LaunchConfiguration("record"))),
    ])
