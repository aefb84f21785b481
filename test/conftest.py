"""Shared fixtures. ROS tests get a DDS domain of their own so parallel runs never cross-talk."""

from __future__ import annotations

import os
import random
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SAMPLE_MAP = REPO / "config" / "maps" / "sample_field.yaml"


def real_data_dir() -> Path:
    """Outside data (real rosbag2 bags, a real lidar log): $SKYPILOT_REAL_DATA when set, else
    shared/data/real beside the repository (the workspace layout). Nothing else is guessed: a
    clone elsewhere sets the variable, or the tests that need the data skip and say why."""
    env = os.environ.get("SKYPILOT_REAL_DATA", "")
    return Path(env) if env else REPO.parent / "shared" / "data" / "real"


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
    """The real-data directory; the test skips, naming where it looked, when it is not there."""
    if not REAL_DATA.is_dir():
        pytest.skip(f"real data not found at {REAL_DATA} (set SKYPILOT_REAL_DATA to the directory)")
    return REAL_DATA
