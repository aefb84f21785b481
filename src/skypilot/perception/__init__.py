"""Radar perception: a log-odds occupancy grid from scans (occupancy.py) and the coverage
map's obstacles derived from it (obstacles.py): what the prior map does not know is detected,
mapped and handed to the planner."""

from skypilot.perception.obstacles import (
    Detection,
    ObstacleMapper,
    PromotionConfig,
    ScanRejected,
    ScanUpdate,
    scan_from_fields,
)
from skypilot.perception.occupancy import BeamSplit, LogOddsGrid, OccupancyConfig

__all__ = [
    "BeamSplit",
    "Detection",
    "LogOddsGrid",
    "ObstacleMapper",
    "OccupancyConfig",
    "PromotionConfig",
    "ScanRejected",
    "ScanUpdate",
    "scan_from_fields",
]
