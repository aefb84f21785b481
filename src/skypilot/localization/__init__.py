"""Radar localization of the paper (Sec. III-A): scan endpoints pulled onto the zero level of the
occupancy grid's signed-distance field by least squares, with a covariance.

``SignedDistanceField`` (sdf.py) turns a GridMap into a smooth field; ``Scan`` (scan.py) is a
LaserScan without ROS; ``localize`` (scan_matcher.py) solves for the position.
"""

from skypilot.localization.scan import Scan, ScanError
from skypilot.localization.scan_matcher import LocalizationError, LocalizationResult, MatcherConfig, localize
from skypilot.localization.sdf import SignedDistanceField

__all__ = [
    "LocalizationError",
    "LocalizationResult",
    "MatcherConfig",
    "Scan",
    "ScanError",
    "SignedDistanceField",
    "localize",
]
