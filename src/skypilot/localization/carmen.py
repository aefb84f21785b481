"""Reader for CARMEN logs (FLASER lines): real laser scans with their poses, for tests and tuning.

``FLASER n r1 ... rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp``;
180-degree scans from -90 to +90 degrees; in a corrected log x y theta is the SLAM pose.
"""

from __future__ import annotations

import gzip
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from skypilot.errors import RefusedInputError
from skypilot.localization.scan import Scan


@dataclass(frozen=True)
class CarmenScan:
    scan: Scan
    x: float
    y: float
    theta: float
    timestamp: float


def read_flaser(path: str | Path, range_max: float = 50.0) -> Iterator[CarmenScan]:
    opener = gzip.open if str(path).endswith(".gz") else open
    with opener(path, "rt") as fh:
        for lineno, line in enumerate(fh, 1):
            if not line.startswith("FLASER"):
                continue
            parts = line.split()
            try:
                n = int(parts[1])
                ranges = np.array([float(v) for v in parts[2:2 + n]])
                x, y, theta = (float(v) for v in parts[2 + n:5 + n])
                stamp = float(parts[8 + n])
            except (ValueError, IndexError) as exc:
                raise RefusedInputError(f"{path}:{lineno}: malformed FLASER line: {exc}") from None
            increment = math.pi / n  # 1 degree per beam for 180 beams: -90 .. +89 degrees
            ranges = np.where(ranges >= range_max, np.inf, ranges)  # max range = no return
            scan = Scan(ranges=ranges, angle_min=-math.pi / 2, angle_increment=increment,
                        range_min=0.05, range_max=range_max)
            yield CarmenScan(scan=scan, x=x, y=y, theta=theta, timestamp=stamp)
