"""Shared fixtures. ROS tests get a DDS domain of their own so parallel runs never cross-talk."""

from __future__ import annotations

import os
import random
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SAMPLE_MAP = REPO / "config" / "maps" / "sample_field.yaml"


def real_data_dir() -> Path:
    """Outside data (real rosbag2 bags, a real lidar log): $SKYPILOT_REAL_DATA, else the
    workspace's shared/data/real beside the repository, else /work/shared/data/real (a clone
    elsewhere on this machine)."""
    candidates = [os.environ.get("SKYPILOT_REAL_DATA", ""), REPO.parent / "shared" / "data" / "real",
                  "/work/shared/data/real"]
    for c in candidates:
        if c and Path(c).is_dir():
            return Path(c)
    return REPO.parent / "shared" / "data" / "real"


REAL_DATA = real_data_dir()

# Set before any rclpy.init(): one domain per pytest process, discovery kept on this host.
os.environ.setdefault("ROS_DOMAIN_ID", str(random.Random(os.getpid()).randint(1, 100)))
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def sample_map() -> Path:
    return SAMPLE_MAP


@pytest.fixture(scope="session")
def real_data() -> Path:
    return REAL_DATA
