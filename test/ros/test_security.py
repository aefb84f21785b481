"""DDS security (SROS2) for the graph: a keystore from scripts/make_keystore.sh, then either

* the RMW has the DDS-Security plugins (a full ROS install): a node in the enclave talks to
  another in it, and a node without security hears nothing; or
* it has not (the PyPI wheels here: Fast DDS built without -DSECURITY=ON): with
  ROS_SECURITY_ENABLE=true and the Enforce strategy a node refuses to start, saying why, and
  never runs unsecured. docs/deployment.md says what a full install needs.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.ros
REPO = Path(__file__).resolve().parents[2]
NO_PLUGINS = "doesn't have the security libraries"

TALKER = """
import sys, time, rclpy
from std_msgs.msg import String
rclpy.init(args=sys.argv)
node = rclpy.create_node(sys.argv[1])
print("started", flush=True)
if sys.argv[2] == "talk":
    pub = node.create_publisher(String, "/secure_chatter", 10)
    end = time.monotonic() + float(sys.argv[3])
    while time.monotonic() < end:
        pub.publish(String(data="secret"))
        rclpy.spin_once(node, timeout_sec=0.05)
else:
    got = []
    node.create_subscription(String, "/secure_chatter", got.append, 10)
    end = time.monotonic() + float(sys.argv[3])
    while time.monotonic() < end and not got:
        rclpy.spin_once(node, timeout_sec=0.05)
    print("heard", len(got), flush=True)
"""


@pytest.fixture(scope="module")
def keystore(tmp_path_factory) -> Path:
    if shutil.which("openssl") is None:
        pytest.skip("openssl not on PATH: the keystore cannot be made")
    path = tmp_path_factory.mktemp("sros2") / "keystore"
    domain = os.environ.get("ROS_DOMAIN_ID", "0")
    proc = subprocess.run(["bash", str(REPO / "scripts" / "make_keystore.sh"), str(path), domain],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return path


def _env(keystore: Path | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("ROS_SECURITY_")}
    if keystore is not None:
        env.update(ROS_SECURITY_ENABLE="true", ROS_SECURITY_STRATEGY="Enforce", ROS_SECURITY_KEYSTORE=str(keystore))
    return env


def _node(name: str, role: str, seconds: float, keystore: Path | None) -> subprocess.Popen:
    args = [sys.executable, "-c", TALKER, name, role, str(seconds)]
    if keystore is not None:
        args += ["--ros-args", "--enclave", "/skypilot"]
    return subprocess.Popen(args, env=_env(keystore), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def test_the_keystore_is_a_valid_dds_security_keystore(keystore):
    enclave = keystore / "enclaves" / "skypilot"
    for name in ("cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem", "governance.p7s",
                 "permissions.p7s"):
        assert (enclave / name).is_file(), name
    ca = keystore / "public" / "ca.cert.pem"
    verify = subprocess.run(["openssl", "verify", "-CAfile", str(ca), str(enclave / "cert.pem")],
                            capture_output=True, text=True)
    assert verify.returncode == 0 and ": OK" in verify.stdout, verify.stderr
    for signed in ("governance.p7s", "permissions.p7s"):
        check = subprocess.run(["openssl", "smime", "-verify", "-in", str(enclave / signed), "-CAfile", str(ca),
                                "-out", os.devnull], capture_output=True, text=True)
        assert check.returncode == 0, (signed, check.stderr)


def test_a_secured_graph_talks_and_an_unsecured_node_hears_nothing_or_security_fails_closed(keystore):
    probe = _node("secure_probe", "listen", 0.1, keystore)
    out, _ = probe.communicate(timeout=60)
    if NO_PLUGINS in out:
        # this RMW cannot do DDS security: Enforce must refuse to start, never run unsecured
        assert probe.returncode != 0 and "started" not in out, out
        assert "-DSECURITY=ON" in out
        return
    assert probe.returncode == 0 and "started" in out, out
    talker = _node("secure_talker", "talk", 20.0, keystore)
    try:
        secure = _node("secure_listener", "listen", 15.0, keystore)
        plain = _node("plain_listener", "listen", 15.0, None)
        secure_out, _ = secure.communicate(timeout=60)
        plain_out, _ = plain.communicate(timeout=60)
    finally:
        talker.kill()
        talker.wait(timeout=10)
    assert "heard 0" not in secure_out and "heard" in secure_out, secure_out
    assert "heard 0" in plain_out, plain_out
