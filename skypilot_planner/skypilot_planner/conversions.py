"""Messages <-> core types. The only place that knows both worlds' layouts."""

from __future__ import annotations

import math

import numpy as np
from geometry_msgs.msg import Point, Pose, PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Path
from skypilot_common.maps import check_unrotated, origin_pose
from skypilot_msgs.msg import Cell as CellMsg
from skypilot_msgs.msg import CoverageMap, PathPlan
from std_msgs.msg import Header

from skypilot.coverage import CoverageState, evaluate_trajectory
from skypilot.grid import Cell, GridMap
from skypilot.session import PlanResult
from skypilot.validation import (
    DEFAULT_LIMITS,
    SizeLimits,
    ValidationError,
    check_cell,
    check_map_size,
    check_origin,
    check_resolution,
)


def coverage_map_msg(grid: GridMap, coverage: CoverageState, trajectory: list[Cell], header: Header) -> CoverageMap:
    msg = CoverageMap()
    msg.header = header
    msg.width, msg.height = grid.width, grid.height
    msg.resolution = float(grid.resolution)
    msg.origin = origin_pose(grid)
    msg.obstacles = grid.obstacles.ravel().tolist()
    msg.visit_counts = np.clip(coverage.visits, 0, 65535).astype(np.uint16).ravel().tolist()
    if trajectory:
        metrics = evaluate_trajectory(grid, trajectory)
        msg.coverage_rate = float(metrics.coverage_rate)
        msg.duplicate_rate = float(metrics.duplicate_rate)
        msg.current_cell = cell_msg(trajectory[-1])
        msg.has_current_cell = True
    msg.trajectory_length = len(trajectory)
    return msg


def grid_from_coverage_map(msg: CoverageMap, limits: SizeLimits = DEFAULT_LIMITS) -> tuple[GridMap, np.ndarray]:
    """The map and visit counts of a CoverageMap, its size, resolution, origin and current
    cell checked first (a 5000 x 5000 map is refused before anything is built from it)."""
    n = msg.width * msg.height
    if n:
        check_map_size(msg.width, msg.height, limits, what="CoverageMap")
        check_resolution(msg.resolution, limits, name="CoverageMap resolution")
        check_origin("CoverageMap origin", (msg.origin.position.x, msg.origin.position.y))
        check_unrotated("CoverageMap origin", msg.origin.orientation)
    if msg.has_current_cell:
        check_cell("CoverageMap current_cell", (msg.current_cell.x, msg.current_cell.y), msg.width, msg.height)
    if n == 0 or len(msg.obstacles) != n or len(msg.visit_counts) != n:
        raise ValidationError(
            f"CoverageMap {msg.width} x {msg.height} carries {len(msg.obstacles)} obstacle and "
            f"{len(msg.visit_counts)} visit entries"
        )
    shape = (msg.height, msg.width)
    obstacles = np.asarray(msg.obstacles, dtype=bool).reshape(shape)
    visits = np.asarray(msg.visit_counts, dtype=np.int32).reshape(shape)
    grid = GridMap(obstacles=obstacles, resolution=float(msg.resolution),
                   origin=(float(msg.origin.position.x), float(msg.origin.position.y)))
    return grid, visits


def cell_msg(cell: Cell) -> CellMsg:
    return CellMsg(x=int(cell[0]), y=int(cell[1]))


def cell_of_pose(grid: GridMap, pose: Pose) -> Cell:
    x, y = float(pose.position.x), float(pose.position.y)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ValidationError(f"pose is not finite: ({x}, {y})")
    return grid.cell_at(x, y)


def path_msg(points: list[Point], header: Header) -> Path:
    """nav_msgs/Path through ENU points (the plan's waypoints), for rviz and path followers."""
    msg = Path()
    msg.header = header
    for point in points:
        pose = PoseStamped()
        pose.header = header
        pose.pose.position = point
        pose.pose.orientation.w = 1.0
        msg.poses.append(pose)
    return msg


def cell_pose_msg(grid: GridMap, cell: Cell, frame_id: str = "map") -> PoseWithCovarianceStamped:
    """A pose at the centre of ``cell``, heading east (what an operator or a test publishes as
    the drone's position)."""
    msg = PoseWithCovarianceStamped()
    msg.header.frame_id = frame_id
    msg.pose.pose.position.x, msg.pose.pose.position.y = grid.cell_center(cell)
    msg.pose.pose.orientation.w = 1.0
    return msg


def path_plan_msg(result: PlanResult, header: Header, altitude_m: float) -> PathPlan:
    """The PathPlan of a successful result: a pure function of it (start, cells and waypoints
    are the result's own, never the node's live pose or map)."""
    plan = result.plan
    assert plan is not None and result.start is not None, "a successful result has a plan and a start"
    msg = PathPlan()
    msg.header = header
    msg.plan_id = result.plan_id
    msg.start = cell_msg(result.start)
    msg.cells = [cell_msg(c) for c in result.cells]
    msg.waypoints = [Point(x=float(x), y=float(y), z=float(altitude_m)) for x, y in result.waypoints]
    msg.instruction = result.instruction
    msg.mission_spec_json = result.spec_json
    msg.backend = plan.planner
    msg.predicted_coverage_rate = float(plan.predicted_coverage_rate)
    msg.predicted_duplicate_rate = float(plan.predicted_duplicate_rate)
    msg.compliance = float(result.compliance)
    msg.planning_latency_s = float(plan.latency_s)
    msg.explanation = plan.explanation
    return msg
