"""Rosbag regression, the pure part: what a bag's output topics say (``streams``), how two of
them compare by topic within tolerances (``compare``), and the report (``report``).

Replaying a bag's inputs through the nodes needs rclpy and lives in
``skypilot_bringup.regress_runner``; the core never imports it.
"""

from skypilot.regress.compare import Comparison, Finding, compare_streams
from skypilot.regress.streams import CoverageSample, PlanSample, PoseSample, Streams, load_streams
from skypilot.regress.tolerances import Tolerances

__all__ = ["Comparison", "CoverageSample", "Finding", "PlanSample", "PoseSample", "Streams", "Tolerances",
           "compare_streams", "load_streams"]
