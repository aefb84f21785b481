"""Synthetic flight logs as rosbag2 bags: the golden bags of the regression tests.

A vehicle flies a cell path at constant speed; every radar period the log gets the ray-cast
scan (/skypilot/scan, sensor_msgs/LaserScan), the attitude (/skypilot/attitude,
geometry_msgs/QuaternionStamped) and the true pose (/skypilot/vehicle_pose,
geometry_msgs/PoseStamped), all in ENU. Ground truth is exact, so replaying the bag through
the localizer and the coverage mapper measures them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from skypilot.bags import BagWriter
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.sim.radar import RadarModel, simulate_scan


@dataclass(frozen=True)
class FlightSample:
    t_s: float
    x: float
    y: float
    yaw: float


def fly_path(grid: GridMap, cells: Sequence[Cell], speed_m_s: float, rate_hz: float) -> list[FlightSample]:
    """Samples at ``rate_hz`` along straight legs between cell centres, heading along the leg."""
    if len(cells) < 2:
        raise RefusedInputError("a flight needs at least two cells")
    pts = [grid.cell_center(c) for c in cells]
    samples, t, dt = [], 0.0, 1.0 / rate_hz
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        yaw = math.atan2(y1 - y0, x1 - x0)
        steps = max(1, int(round(length / (speed_m_s * dt))))
        for k in range(steps):
            f = k / steps
            samples.append(FlightSample(t, x0 + f * (x1 - x0), y0 + f * (y1 - y0), yaw))
            t += dt
    samples.append(FlightSample(t, *pts[-1], samples[-1].yaw))
    return samples


def write_flight_bag(path: str | Path, grid: GridMap, cells: Sequence[Cell], speed_m_s: float = 2.0,
                     rate_hz: float = 10.0, radar: RadarModel | None = None, seed: int = 0,
                     storage: str = "mcap", start_ns: int = 1_700_000_000_000_000_000) -> list[FlightSample]:
    """Write the bag; returns the true samples (one per scan)."""
    rng = np.random.default_rng(seed)
    samples = fly_path(grid, cells, speed_m_s, rate_hz)
    with BagWriter(path, storage) as bag:
        ts = bag.store.types
        Header, Time = ts["std_msgs/msg/Header"], ts["builtin_interfaces/msg/Time"]
        LaserScan, Quat = ts["sensor_msgs/msg/LaserScan"], ts["geometry_msgs/msg/Quaternion"]
        QStamped, PoseStamped = ts["geometry_msgs/msg/QuaternionStamped"], ts["geometry_msgs/msg/PoseStamped"]
        Pose, Point = ts["geometry_msgs/msg/Pose"], ts["geometry_msgs/msg/Point"]
        for s in samples:
            stamp_ns = start_ns + int(round(s.t_s * 1e9))
            stamp = Time(sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
            scan = simulate_scan(grid, s.x, s.y, s.yaw, radar, rng)
            q = Quat(x=0.0, y=0.0, z=math.sin(s.yaw / 2), w=math.cos(s.yaw / 2))
            # Attitude first: a consumer then has the heading when the scan of that instant comes.
            bag.write("/skypilot/attitude", "geometry_msgs/msg/QuaternionStamped", stamp_ns,
                      QStamped(header=Header(stamp=stamp, frame_id="map"), quaternion=q))
            bag.write("/skypilot/scan", "sensor_msgs/msg/LaserScan", stamp_ns, LaserScan(
                header=Header(stamp=stamp, frame_id="radar"), angle_min=float(scan.angle_min),
                angle_max=float(scan.angle_min + scan.angle_increment * (scan.ranges.size - 1)),
                angle_increment=float(scan.angle_increment), time_increment=0.0, scan_time=1.0 / rate_hz,
                range_min=float(scan.range_min), range_max=float(scan.range_max),
                ranges=scan.ranges.astype(np.float32), intensities=np.zeros(0, dtype=np.float32)))
            bag.write("/skypilot/vehicle_pose", "geometry_msgs/msg/PoseStamped", stamp_ns,
                      PoseStamped(header=Header(stamp=stamp, frame_id="map"),
                                  pose=Pose(position=Point(x=s.x, y=s.y, z=0.8), orientation=q)))
    return samples
