"""radar_localizer over real DDS on real scans of PX4 SIH's NE field corner (s15 v14,
test/fixtures/px4/corner_scans.json): a fix the scan cannot support (its covariance's sigma above
max_sigma_m) is not published, and counted as untrusted_fixes on /diagnostics; a good fix of the
same flight is published with its tight covariance."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot_common.maps import occupancy_from_grid
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from std_msgs.msg import Header

from skypilot.grid import load_map

pytestmark = pytest.mark.ros
FIXTURE = Path(__file__).parents[1] / "fixtures" / "px4" / "corner_scans.json"


def _run(graph, row, max_sigma_m: float):
    data = json.loads(FIXTURE.read_text())
    seed = row["fix"]
    graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=seed[0]), Parameter("initial_y", value=seed[1]),
        Parameter("max_sigma_m", value=max_sigma_m)]))
    probe = graph.node("corner_probe")
    probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(
        occupancy_from_grid(load_map(data["map"]), Header(frame_id="map")))
    att = QuaternionStamped()
    att.quaternion.z, att.quaternion.w = math.sin(row["yaw"] / 2), math.cos(row["yaw"] / 2)
    att_pub = probe.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
    scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
    d = row["scan"]
    scan = LaserScan(angle_min=d["angle_min"], angle_increment=d["angle_increment"], range_min=d["range_min"],
                     range_max=d["range_max"], ranges=[math.nan if v is None else v for v in d["ranges"]])
    poses: list[PoseWithCovarianceStamped] = []
    status: dict[str, str] = {}
    probe.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", poses.append, RELIABLE)

    def on_diag(msg: DiagnosticArray) -> None:
        for st in msg.status:
            if st.name.endswith("radar_localizer"):
                status.update({kv.key: kv.value for kv in st.values})
    probe.create_subscription(DiagnosticArray, "/diagnostics", on_diag, RELIABLE)

    def step() -> None:
        att_pub.publish(att)
        scan_pub.publish(scan)
    return poses, status, step


def test_an_untrusted_corner_fix_is_not_published_and_is_counted(graph):
    row = json.loads(FIXTURE.read_text())["bad"][10]  # 0.66 m off the truth, the flight said sigma 0.05
    poses, status, step = _run(graph, row, 0.15)
    assert graph.wait_for(lambda: int(status.get("untrusted_fixes", "0")) >= 3, timeout_s=20.0, step=step), status
    assert poses == []


def test_a_good_fix_of_the_same_flight_is_published_tight(graph):
    row = json.loads(FIXTURE.read_text())["good"][3]
    poses, status, step = _run(graph, row, 0.15)
    assert graph.wait_for(lambda: len(poses) >= 3 and "untrusted_fixes" in status, timeout_s=20.0, step=step), status
    p = poses[-1].pose
    tx, ty, _ = row["truth"]
    assert math.hypot(p.pose.position.x - tx, p.pose.position.y - ty) < 0.06
    cov = np.asarray(p.covariance).reshape(6, 6)[:2, :2]
    assert math.sqrt(float(np.max(np.linalg.eigvalsh(cov)))) < 0.06
    assert status.get("untrusted_fixes") == "0"
