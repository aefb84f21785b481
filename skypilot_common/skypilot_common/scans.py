"""skypilot.localization.Scan -> sensor_msgs/LaserScan (the simulated radar and the tests)."""

from __future__ import annotations

import numpy as np
from sensor_msgs.msg import LaserScan

from skypilot.localization import Scan


def laser_scan_msg(scan: Scan, stamp=None, frame_id: str = "radar") -> LaserScan:
    msg = LaserScan()
    if stamp is not None:
        msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.angle_min = float(scan.angle_min)
    msg.angle_increment = float(scan.angle_increment)
    msg.angle_max = float(scan.angle_min + scan.angle_increment * (scan.ranges.size - 1))
    msg.range_min, msg.range_max = float(scan.range_min), float(scan.range_max)
    msg.ranges = scan.ranges.astype(np.float32).tolist()
    return msg
