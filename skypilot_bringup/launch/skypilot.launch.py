"""The whole graph on the vehicle: coverage_mapper, planner, radar_localizer, mavlink_bridge.

    ros2 launch skypilot_bringup skypilot.launch.py map_yaml:=/path/field.yaml \
        url:=serial:/dev/ttyTHS1:921600 origin_lat:=47.3977 origin_lon:=8.5456

Where ROS comes from PyPI wheels (no ``ros2`` CLI), ``skypilot_launch`` does what ``ros2 launch``
does: ``install/skypilot_bringup/lib/skypilot_bringup/skypilot_launch map_yaml:=... sim:=true``.

``sim:=true`` adds radar_sim (ray-cast scans) and the PX4-like vehicle (`skypilot sim vehicle`),
for a machine with neither radar nor autopilot: the vehicle stands at the centre of cell
``start`` (default 0,0) with the range finder as height reference, PX4 SITL's home is the
field's geodetic origin, and the localizer starts there. ``sih_truth:=true`` (PX4 SIH SITL as
the autopilot) adds sih_truth (SIH's true pose from UDP 19410) and radar_sim casting from it, with
the same placement. ``record:=true`` records the mission to ``record_path`` (rosbag2,
``record_storage`` mcap or sqlite3): every topic on the graph, with the map and the nodes'
parameter files in the bag's metadata, ready for `skypilot regress`.
``executive:=true`` (default) adds coverage_executive, the CoverageSearch action server
(``ros2 action send_goal /skypilot/coverage_search skypilot_msgs/action/CoverageSearch ...``);
it commands nothing until a goal arrives, and ``executive:=false`` leaves the graph as before.
``namespace:=uav2`` puts the whole graph under /uav2 (default ``skypilot``: /skypilot/...);
a second drone is a second launch with its own namespace, url and (sim) port, e.g.

    ros2 launch skypilot_bringup skypilot.launch.py namespace:=uav2 sim:=true sim_port:=14541 \
        url:=udpin:0.0.0.0:14541 map_yaml:=...

Each node reads its section (``coverage_mapper:`` ...) of its parameter file (the package's,
or ``planner_params:=``, ``localizer_params:=``, ``radar_sim_params:=``, ``bridge_params:=``)
and gets it as a dict, so the files need no namespace in their keys. A node that refuses its
parameters exits with its own one-line error; any process of the graph that exits ends the
launch (one graph, one unit: the bridge lands the vehicle when it is shut down in the air).
/initialpose is remapped into the namespace when it is not the default one (rviz: set the pose
tool's topic to /uav2/initialpose). Docs: docs/launch.md.
"""

import os

import yaml
from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess, OpaqueFunction, RegisterEventHandler, Shutdown
from launch.event_handlers import OnProcessExit
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from skypilot.grid import load_map
from skypilot.mavlink.frames import FieldFrame
from skypilot.sim.vehicle import PX4_SITL_HOME


def _share(package, *parts):
    return os.path.join(get_package_share_directory(package), *parts)


def _section(path, node):
    """The node's ``ros__parameters`` from a parameter YAML (keys without namespace)."""
    with open(path) as f:
        return yaml.safe_load(f)[node]["ros__parameters"]


def _flag(context, name):
    return LaunchConfiguration(name).perform(context).strip().lower() in ("true", "1", "yes")


def _given(context, name):
    """{name: value} when the launch argument is set, else {} (the parameter file's value)."""
    value = LaunchConfiguration(name).perform(context)
    return {name: value} if value else {}


def _initialpose_remap(ns):
    """Remap /initialpose into the drone's namespace unless it is the default drone."""
    return [] if ns.strip("/") in ("", "skypilot") else [("/initialpose", f"/{ns.strip('/')}/initialpose")]


def _sim_placement(map_yaml, start):
    """The simulated vehicle's home ("LAT,LON,ALT"), its ENU x and y, and the field's geodetic
    origin (lat, lon): the vehicle at the centre of cell ``start``, PX4 SITL's home as the origin
    (as mission_demo places them)."""
    grid = load_map(map_yaml)
    cx, cy = (int(v) for v in start.split(","))
    x, y = grid.cell_center((cx, cy))
    lat, lon = FieldFrame(geo_origin=PX4_SITL_HOME, resolution=grid.resolution, origin=grid.origin).enu_to_geo(x, y)
    return f"{lat:.9f},{lon:.9f},{PX4_SITL_HOME.alt_m}", x, y, (PX4_SITL_HOME.lat_deg, PX4_SITL_HOME.lon_deg)


def _graph(context):
    ns = LaunchConfiguration("namespace").perform(context)
    map_yaml = LaunchConfiguration("map_yaml").perform(context)
    sim, origin = _flag(context, "sim"), (LaunchConfiguration("origin_lat"), LaunchConfiguration("origin_lon"))
    params = {key: LaunchConfiguration(key).perform(context)
              for key in ("planner_params", "localizer_params", "radar_sim_params", "bridge_params")}
    localizer: dict = {}
    bridge: dict = {}
    actions = []
    if sim:
        home, x, y, origin = _sim_placement(map_yaml, LaunchConfiguration("start").perform(context))
        localizer = {"initial_x": x, "initial_y": y, "prior_topic": "vehicle_pose"}
        actions += [
            Node(package="skypilot_localization", executable="radar_sim", name="radar_sim", namespace=ns,
                 parameters=[_section(params["radar_sim_params"], "radar_sim"), {"map_yaml": map_yaml}],
                 output="screen"),
            ExecuteProcess(name="sim_vehicle", output="screen", cmd=[
                "skypilot", "sim", "vehicle", "--url", ["udpout:127.0.0.1:", LaunchConfiguration("sim_port")],
                "--home", home, "--range-height", "--startup", LaunchConfiguration("sim_startup")])]
    elif _flag(context, "sih_truth"):  # PX4 SIH: the radar sees SIH's own truth, not PX4's estimate
        _home, x, y, origin = _sim_placement(map_yaml, LaunchConfiguration("start").perform(context))
        # as mission_demo flies PX4 SIH on the localizer (docs/localization.md, docs/px4_vision.md):
        # no seed from PX4's estimate (it is the localizer's own pose) but across a gap in the fixes,
        # PX4's heading searched, only the newest scan fitted, loose fixes not published; the bridge
        # sends the poses when PX4 fuses them
        localizer = {"initial_x": x, "initial_y": y, "prior_topic": "vehicle_pose", "prior_after_gap_s": 0.5,
                     "yaw_search_deg": 16.0, "scan_queue_depth": 1, "max_sigma_m": 0.3}
        bridge = {"vision": "auto"}
        actions += [
            Node(package="skypilot_localization", executable="sih_truth", name="sih_truth", namespace=ns,
                 parameters=[{"origin_lat": origin[0], "origin_lon": origin[1]}], output="screen"),
            Node(package="skypilot_localization", executable="radar_sim", name="radar_sim", namespace=ns,
                 parameters=[_section(params["radar_sim_params"], "radar_sim"),
                             {"map_yaml": map_yaml, "pose_topic": "sim_truth_pose", "rate_hz": 10.0}],
                 output="screen")]
    actions += [
        Node(package="skypilot_planner", executable="coverage_mapper", name="coverage_mapper", namespace=ns,
             parameters=[_section(params["planner_params"], "coverage_mapper"), {"map_yaml": map_yaml}],
             output="screen"),
        Node(package="skypilot_planner", executable="planner", name="planner", namespace=ns,
             parameters=[_section(params["planner_params"], "planner")], output="screen"),
        Node(package="skypilot_localization", executable="radar_localizer", name="radar_localizer", namespace=ns,
             parameters=[_section(params["localizer_params"], "radar_localizer"), localizer],
             remappings=_initialpose_remap(ns), output="screen"),
        Node(package="skypilot_bridge", executable="mavlink_bridge", name="mavlink_bridge", namespace=ns,
             parameters=[_section(params["bridge_params"], "mavlink_bridge"),
                         {"url": LaunchConfiguration("url"), "origin_lat": origin[0], "origin_lon": origin[1],
                          **_given(context, "link_mode"), **bridge}],
             output="screen")]
    if _flag(context, "executive"):
        actions.append(Node(package="skypilot_bringup", executable="coverage_executive", name="coverage_executive",
                            namespace=ns, output="screen"))
    if _flag(context, "view"):  # the live view: console page and Foxglove on localhost (docs/live_view.md)
        actions.append(Node(package="skypilot_view", executable="live_view", name="live_view", namespace=ns,
                            output="screen"))
    if _flag(context, "record"):
        actions.append(Node(
            package="skypilot_bringup", executable="bag_record", name="bag_record", output="screen",
            arguments=[LaunchConfiguration("record_path"), "--all", "--storage", LaunchConfiguration("record_storage"),
                       "--map-yaml", map_yaml, "--params", params["planner_params"], params["localizer_params"],
                       params["bridge_params"]]))
    return actions


def _end_launch(event, context):
    """Any process of the graph that exits ends the launch; its own error is on its stderr."""
    return [Shutdown(reason=f"{event.action.name} exited with code {event.returncode}")]


def generate_launch_description():
    return LaunchDescription([
        DeclareLaunchArgument("map_yaml", description="map_server YAML of the field"),
        DeclareLaunchArgument("namespace", default_value="skypilot",
                              description="ROS namespace of this drone's graph (/NAMESPACE/...)"),
        DeclareLaunchArgument("sim_port", default_value="14540",
                              description="sim:=true: the UDP port the simulated vehicle sends to"),
        DeclareLaunchArgument("sim_startup", default_value="30",
                              description="sim:=true: seconds the simulated PX4 refuses to arm after boot"),
        DeclareLaunchArgument("start", default_value="0,0",
                              description="sim:=true: the cell X,Y the simulated vehicle stands in"),
        DeclareLaunchArgument("url", default_value="udpin:0.0.0.0:14540",
                              description="MAVLink URL of the autopilot (serial:DEV:BAUD or udpin:HOST:PORT)"),
        DeclareLaunchArgument("link_mode", default_value="",
                              description="mavlink_bridge link_mode (mission | offboard); empty = the bridge_params file's"),
        DeclareLaunchArgument("origin_lat", default_value=".nan",
                              description="field origin latitude (deg); .nan = PX4's home (sim: PX4 SITL's)"),
        DeclareLaunchArgument("origin_lon", default_value=".nan", description="field origin longitude (deg)"),
        DeclareLaunchArgument("sim", default_value="false", description="add radar_sim and the simulated vehicle"),
        DeclareLaunchArgument("sih_truth", default_value="false",
                              description="PX4 SIH: add sih_truth and radar_sim casting from SIH's truth (not with sim)"),
        DeclareLaunchArgument("record", default_value="false", description="record the mission to a rosbag2 bag"),
        DeclareLaunchArgument("executive", default_value="true",
                              description="add coverage_executive (the coverage_search action server)"),
        DeclareLaunchArgument("view", default_value="true",
                              description="add live_view (console http://127.0.0.1:8766/, Foxglove ws://127.0.0.1:8765)"),
        DeclareLaunchArgument("record_path", default_value="mission_bag", description="bag folder to create"),
        DeclareLaunchArgument("record_storage", default_value="mcap", description="mcap or sqlite3"),
        DeclareLaunchArgument("planner_params", default_value=_share("skypilot_planner", "config", "planner.yaml"),
                              description="parameter file of planner and coverage_mapper"),
        DeclareLaunchArgument("localizer_params",
                              default_value=_share("skypilot_localization", "config", "radar_localizer.yaml"),
                              description="parameter file of radar_localizer"),
        DeclareLaunchArgument("radar_sim_params",
                              default_value=_share("skypilot_localization", "config", "radar_sim.yaml"),
                              description="parameter file of radar_sim (sim:=true)"),
        DeclareLaunchArgument("bridge_params", default_value=_share("skypilot_bridge", "config", "mavlink_bridge.yaml"),
                              description="parameter file of mavlink_bridge"),
        RegisterEventHandler(OnProcessExit(on_exit=_end_launch)),
        OpaqueFunction(function=_graph),
    ])
