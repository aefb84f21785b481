"""nav_msgs/OccupancyGrid <-> skypilot.grid.GridMap, one map cell per grid cell."""

from __future__ import annotations

import math

import numpy as np
from geometry_msgs.msg import Pose
from nav_msgs.msg import OccupancyGrid
from std_msgs.msg import Header

from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap
from skypilot.validation import (
    DEFAULT_LIMITS,
    SizeLimits,
    ValidationError,
    check_map_size,
    check_origin,
    check_resolution,
)
from skypilot_common.geometry import yaw_of

OCCUPIED, FREE, UNKNOWN = 100, 0, -1


def grid_from_occupancy(msg: OccupancyGrid, occupied_thresh: int = 65, limits: SizeLimits = DEFAULT_LIMITS) -> GridMap:
    """One OccupancyGrid cell per coverage cell; unknown (-1) counts as an obstacle (safe side).
    Size, resolution and origin are checked (``limits``) before anything is allocated; a
    rotated origin is refused (cells would be read in the wrong place)."""
    info = msg.info
    if info.width == 0 or info.height == 0:
        raise RefusedInputError("OccupancyGrid is empty (width or height is 0)")
    check_map_size(info.width, info.height, limits, what="OccupancyGrid")
    check_resolution(info.resolution, limits, name="OccupancyGrid resolution")
    check_origin("OccupancyGrid origin", (info.origin.position.x, info.origin.position.y))
    check_unrotated("OccupancyGrid origin", info.origin.orientation)
    if len(msg.data) != info.width * info.height:
        raise RefusedInputError(
            f"OccupancyGrid has {len(msg.data)} cells, expected {info.width} x {info.height}"
        )
    data = np.asarray(msg.data, dtype=np.int16).reshape(info.height, info.width)
    obstacles = (data >= occupied_thresh) | (data < 0)
    origin = (float(info.origin.position.x), float(info.origin.position.y))
    return GridMap(obstacles=obstacles, resolution=float(info.resolution), origin=origin)


def check_unrotated(name: str, q) -> None:
    """A map origin's orientation must be the identity (or unset: all zeros)."""
    values = (q.x, q.y, q.z, q.w)
    if not all(math.isfinite(v) for v in values):
        raise ValidationError(f"{name} orientation is not finite: {values}")
    if any(values) and abs(yaw_of(q)) > 1e-6:
        raise ValidationError(f"{name} is rotated (yaw {yaw_of(q):.3f} rad): rotated maps are not supported")


def occupancy_from_grid(grid: GridMap, header: Header, visits: np.ndarray | None = None) -> OccupancyGrid:
    """Obstacles 100; with visits: visited free cells 0, unvisited free -1 (rviz shows coverage)."""
    msg = OccupancyGrid()
    msg.header = header
    msg.info.resolution = float(grid.resolution)
    msg.info.width, msg.info.height = grid.width, grid.height
    msg.info.origin = origin_pose(grid)
    data = np.where(grid.obstacles, OCCUPIED, FREE).astype(np.int8)
    if visits is not None:
        data = np.where(~grid.obstacles & (visits == 0), UNKNOWN, data).astype(np.int8)
    msg.data = data.ravel().tolist()
    return msg



def origin_pose(grid: GridMap) -> Pose:
    """Pose of the south-west corner of cell (0, 0), as OccupancyGrid.info.origin carries it."""
    pose = Pose()
    pose.position.x, pose.position.y = float(grid.origin[0]), float(grid.origin[1])
    pose.orientation.w = 1.0
    return pose
