"""Where the Skypilot nodes live in the ROS graph: one namespace per drone.

Every node uses relative topic and service names (``coverage_map``, ``plan``, ...) and private
ones for its own controls (``~/arm``), so one drone's graph is ``/skypilot/...`` (the default
namespace) and a second runs beside it as ``/uav2/...`` (the constructor's ``namespace=``
keyword, ``--ros-args -r __ns:=/uav2``, or a launch file's namespace argument). Three names
stay global, as in ROS 2 convention: ``/diagnostics`` (one aggregator watches every node, the
status names carry the namespace), ``/clock`` (one simulated time for the whole process) and
``/initialpose`` (where rviz's "2D Pose Estimate" publishes; a multi-drone launch remaps it,
``-r /initialpose:=initialpose``).
"""

from __future__ import annotations

DEFAULT_NAMESPACE = "skypilot"


def node_kwargs(kwargs: dict) -> dict:
    """The keyword arguments for ``Node.__init__`` with the default namespace unless one is given."""
    return {"namespace": DEFAULT_NAMESPACE, **kwargs}


def status_prefix(namespace: str) -> str:
    """The namespace as a diagnostics prefix: ``/skypilot`` -> ``skypilot``, ``/uav2`` -> ``uav2``."""
    return namespace.strip("/") or DEFAULT_NAMESPACE
