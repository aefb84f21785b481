"""Shared fixtures. ROS tests get a DDS domain of their own so parallel runs never cross-talk."""

from __future__ import annotations

import os
import random
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SAMPLE_MAP = REPO / "config" / "maps" / "sample_field.yaml"

# Set before any rclpy.init(): one domain per pytest process, discovery kept on this host.
os.environ.setdefault("ROS_DOMAIN_ID", str(random.Random(os.getpid()).randint(1, 100)))
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def sample_map() -> Path:
    return SAMPLE_MAP
