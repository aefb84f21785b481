"""package.xml declares what the package's Python really needs, so `rosdep install` on a Jetson
installs it: every ROS package imported (or launched by name) is an <exec_depend>, every
third-party module its rosdep key, and a package that imports the skypilot core declares the
core's own dependencies (pyproject.toml: the core is pip-installed and has no rosdep key)."""

from __future__ import annotations

import ast
import re
import sys
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ["skypilot_common", "skypilot_localization", "skypilot_planner", "skypilot_bridge", "skypilot_bringup",
            "skypilot_view"]

# Python distribution / module -> rosdep key (each checked in ros/rosdistro rosdep/python.yaml).
ROSDEP_KEYS = {"numpy": "python3-numpy", "scipy": "python3-scipy", "yaml": "python3-yaml", "pyyaml": "python3-yaml",
               "tqdm": "python3-tqdm", "pytest": "python3-pytest", "hypothesis": "python3-hypothesis",
               "rosbags": "python3-rosbags-pip", "pymavlink": "python3-pymavlink-pip",
               "foxglove": "python3-foxglove-sdk-pip", "regex": "python3-regex"}
CORE = "skypilot"  # src/skypilot: pip-installed from pyproject.toml
# imported lazily with a one-line error when absent, and not declared: the imported package
# depends on the importer (skypilot_fleet runs on skypilot_bringup; mission_demo --drones N)
OPTIONAL_IMPORTS = {"skypilot_bringup": {"skypilot_fleet"}}


def imports_of(package: str) -> set[str]:
    """Top-level modules the package's Python imports (lazy imports inside functions too: they
    are needed at run time), setup.py left out (a build step, not the node)."""
    names: set[str] = set()
    for path in (REPO / package).rglob("*.py"):
        if "__pycache__" in path.parts or path.name == "setup.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
    return {n for n in names if n not in sys.stdlib_module_names and n != package}


def launched_packages(package: str) -> set[str]:
    """ROS packages its launch files start nodes of (``package="..."``)."""
    found: set[str] = set()
    for path in (REPO / package).glob("launch/*.py"):
        found |= set(re.findall(r"""package\s*=\s*["'](\w+)["']""", path.read_text()))
    return found - {package}


def declared(package: str, *tags: str) -> set[str]:
    root = ET.parse(REPO / package / "package.xml").getroot()
    return {e.text.strip() for tag in tags for e in root.iter(tag) if e.text}


def core_requirements() -> set[str]:
    """The rosdep keys of the core's run-time dependencies (pyproject [project].dependencies)."""
    deps = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["dependencies"]
    names = {re.split(r"[<>=!~ \[;]", d, maxsplit=1)[0].lower() for d in deps}
    unknown = names - set(ROSDEP_KEYS)
    assert not unknown, f"the core needs {sorted(unknown)}: add its rosdep key to ROSDEP_KEYS here"
    return {ROSDEP_KEYS[n] for n in names}


def required(package: str) -> set[str]:
    """What ``package`` must declare as <exec_depend> / <depend>."""
    need: set[str] = set()
    for name in (imports_of(package) | launched_packages(package)) - OPTIONAL_IMPORTS.get(package, set()):
        if name == CORE:
            need |= core_requirements()
        else:
            need.add(ROSDEP_KEYS.get(name, name))  # a ROS package by its own name
    return need


@pytest.mark.parametrize("package", PACKAGES)
def test_every_import_and_launched_package_is_declared(package):
    missing = required(package) - declared(package, "exec_depend", "depend")
    assert not missing, f"{package}/package.xml lacks <exec_depend> for {sorted(missing)}"


@pytest.mark.parametrize("package", PACKAGES)
def test_declares_the_test_dependencies_and_no_stale_ros_dependency(package):
    assert {"python3-pytest", "python3-hypothesis"} <= declared(package, "test_depend")
    # a ROS message / library package declared but never imported nor launched is stale
    ros = {d for d in declared(package, "exec_depend") if not d.startswith("python3-")}
    stale = ros - required(package)
    assert not stale, f"{package}/package.xml declares {sorted(stale)} but nothing in it uses them"


def test_the_check_sees_imports_launches_and_the_core(tmp_path, monkeypatch):
    """A planted package: the checks find its imports (a lazy one too), its launched package
    and the core's dependencies, so a missing declaration cannot pass unseen."""
    pkg = tmp_path / "demo_pkg"
    (pkg / "demo_pkg").mkdir(parents=True)
    (pkg / "launch").mkdir()
    (pkg / "demo_pkg" / "node.py").write_text(
        "import os\nimport numpy as np\nfrom nav_msgs.msg import Path\nfrom skypilot.grid import GridMap\n"
        "from demo_pkg import other\n\ndef f():\n    from std_srvs.srv import Trigger\n")
    (pkg / "launch" / "demo.launch.py").write_text('Node(package="skypilot_planner", executable="planner")\n')
    (pkg / "setup.py").write_text("from setuptools import setup\n")
    (pkg / "package.xml").write_text("<package format='3'><name>demo_pkg</name>"
                                     "<exec_depend>nav_msgs</exec_depend><exec_depend>rclpy</exec_depend></package>")
    (tmp_path / "pyproject.toml").write_text((REPO / "pyproject.toml").read_text())
    monkeypatch.setattr(sys.modules[__name__], "REPO", tmp_path)
    assert imports_of("demo_pkg") == {"numpy", "nav_msgs", "skypilot", "std_srvs"}
    assert launched_packages("demo_pkg") == {"skypilot_planner"}
    assert required("demo_pkg") - declared("demo_pkg", "exec_depend") == {
        "python3-numpy", "python3-scipy", "python3-yaml", "python3-tqdm", "python3-regex", "std_srvs", "skypilot_planner"}
    assert declared("demo_pkg", "exec_depend") - required("demo_pkg") == {"rclpy"}  # stale
