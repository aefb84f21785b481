"""Small geometry conversions the nodes share."""

import math


def yaw_of(q) -> float:
    """Yaw (rad, about +z) of a geometry_msgs/Quaternion."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
