"""Two graphs started at once with the default environment never meet: each program claims a
domain of its own (skypilot.domain) before rclpy.init, as demo, mission_demo and regress do."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

pytestmark = pytest.mark.ros

GRAPH = """
import time, rclpy
from skypilot.domain import isolate
from geometry_msgs.msg import PoseWithCovarianceStamped
claim = isolate()
print(claim.describe("graph"), flush=True)
rclpy.init()
node = rclpy.create_node("radar_localizer", namespace="skypilot")
pub = node.create_publisher(PoseWithCovarianceStamped, "pose", 10)
seen, end = 0, time.monotonic() + 4.0
while time.monotonic() < end:
    pub.publish(PoseWithCovarianceStamped())
    rclpy.spin_once(node, timeout_sec=0.05)
    seen = max(seen, node.count_publishers("/skypilot/pose"), len(node.get_node_names_and_namespaces()))
print("most publishers or nodes seen", seen, flush=True)
"""


def _run(env: dict[str, str]) -> list[subprocess.Popen]:
    return [subprocess.Popen([sys.executable, "-c", GRAPH], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True) for _ in range(2)]


def test_two_graphs_with_the_default_environment_each_see_only_themselves():
    env = {k: v for k, v in os.environ.items() if k not in ("ROS_DOMAIN_ID", "ROS_AUTOMATIC_DISCOVERY_RANGE")}
    outs = [p.communicate(timeout=60)[0] for p in _run(env)]
    domains = [next(line for line in out.splitlines() if line.startswith("graph: ROS domain")) for out in outs]
    assert domains[0] != domains[1] and all("claimed for this run" in d and "LOCALHOST" in d for d in domains), domains
    assert all("most publishers or nodes seen 1" in out for out in outs), outs


def test_the_same_domain_set_by_the_user_is_shared_and_said_so():
    # the control: what the claim prevents (two same-named graphs on one domain meet)
    env = {**os.environ, "ROS_DOMAIN_ID": os.environ.get("ROS_DOMAIN_ID", "0")}
    outs = [p.communicate(timeout=60)[0] for p in _run(env)]
    assert all("(from ROS_DOMAIN_ID as set by the user)" in out for out in outs), outs
    seen = [int(out.rsplit("most publishers or nodes seen", 1)[1].split()[0]) for out in outs]
    assert all(n >= 2 for n in seen), outs  # each sees the other (and anything else on the domain)
