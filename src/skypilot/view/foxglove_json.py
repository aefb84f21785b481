"""The live view as Foxglove messages, JSON-encoded (Foxglove reads its ``foxglove.*``
schemas in JSON as well as protobuf; JSON keeps every message readable by any WebSocket client).

:data:`CHANNELS` is the table the node advertises (topic, schema name, message builder);
each builder takes a :class:`~skypilot.view.state.ViewState` and returns a dict, or None when
there is nothing to show yet. Bytes fields (grid and image data) are base64, as Foxglove's
JSON encoding has them.
"""

from __future__ import annotations

import base64
import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from skypilot.view.picture import rgb_north_up
from skypilot.view.state import Point, ViewState, focus_sweeps

FRAME = "map"
UINT8 = 1  # foxglove.NumericType
LINE_STRIP = 0  # foxglove.LinePrimitive.Type
IMAGE_SCALE = 8  # pixels per cell of the coverage picture


def _stamp(now_s: float | None = None) -> dict[str, int]:
    t = time.time() if now_s is None else now_s
    return {"sec": int(t), "nsec": int((t % 1) * 1e9)}


def _pose(x: float = 0.0, y: float = 0.0, z: float = 0.0, yaw: float = 0.0) -> dict[str, Any]:
    return {"position": {"x": x, "y": y, "z": z},
            "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2), "w": math.cos(yaw / 2)}}


def _line(points: list[Point], rgba: tuple[float, float, float, float], thickness: float, z: float) -> dict[str, Any]:
    return {"type": LINE_STRIP, "pose": _pose(), "thickness": thickness, "scale_invariant": False,
            "points": [{"x": x, "y": y, "z": z} for x, y in points],
            "color": dict(zip("rgba", rgba)), "colors": [], "indices": []}


def _entity(eid: str, lines: list[dict[str, Any]], spheres: list[dict[str, Any]] | None = None) -> dict[str, Any]:
    return {"timestamp": _stamp(), "frame_id": FRAME, "id": eid, "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": False, "metadata": [], "arrows": [], "cubes": [], "spheres": spheres or [],
            "cylinders": [], "lines": lines, "triangles": [], "texts": [], "models": []}


def coverage_grid(state: ViewState) -> dict[str, Any] | None:
    classes, f = state.classes(), state.field_
    if classes is None or f is None:
        return None
    return {"timestamp": _stamp(), "frame_id": FRAME, "pose": _pose(f.origin[0], f.origin[1]),
            "column_count": f.width, "cell_size": {"x": f.resolution, "y": f.resolution},
            "row_stride": f.width, "cell_stride": 1, "fields": [{"name": "class", "offset": 0, "type": UINT8}],
            "data": base64.b64encode(bytes(classes)).decode()}


def coverage_image(state: ViewState) -> dict[str, Any] | None:
    classes, f = state.classes(), state.field_
    if classes is None or f is None:
        return None
    w, h = f.width * IMAGE_SCALE, f.height * IMAGE_SCALE
    return {"timestamp": _stamp(), "frame_id": FRAME, "width": w, "height": h, "encoding": "rgb8", "step": 3 * w,
            "data": base64.b64encode(rgb_north_up(f.width, f.height, classes, IMAGE_SCALE)).decode()}


def plan_scene(state: ViewState) -> dict[str, Any] | None:
    plan, f = state.plan, state.field_
    if plan is None or f is None:
        return None
    path = [f.centre(plan.start), *plan.waypoints]
    lines = [_line(path, (0.12, 0.47, 0.71, 1.0), 0.12, 1.0)]
    lines += [_line(run, (0.8, 0.1, 0.7, 1.0), 0.2, 1.05) for run in focus_sweeps(f, plan.waypoints)]
    return {"deletions": [], "entities": [_entity("plan", lines)]}


def track_scene(state: ViewState) -> dict[str, Any] | None:
    track = list(state.track)
    if not track:
        return None
    sphere = None
    if state.pose is not None:
        x, y, _ = state.pose
        sphere = [{"pose": _pose(x, y, 1.0), "size": {"x": 0.8, "y": 0.8, "z": 0.8},
                   "color": {"r": 1.0, "g": 0.8, "b": 0.0, "a": 1.0}}]
    return {"deletions": [], "entities": [_entity("track", [_line(track, (0.1, 0.1, 0.1, 1.0), 0.08, 0.95)], sphere)]}


def vehicle_pose(state: ViewState) -> dict[str, Any] | None:
    if state.pose is None:
        return None
    x, y, yaw = state.pose
    return {"timestamp": _stamp(), "frame_id": FRAME, "pose": _pose(x, y, 1.0, yaw)}


def laser_scan(state: ViewState) -> dict[str, Any] | None:
    s = state.scan
    if s is None:
        return None
    ranges = [r if math.isfinite(r) else 0.0 for r in s["ranges"]]  # JSON has no inf: 0 = no return
    return {"timestamp": _stamp(), "frame_id": FRAME, "pose": _pose(s["x"], s["y"], 1.0, s["yaw"]),
            "start_angle": s["angle_min"], "end_angle": s["angle_max"], "ranges": ranges, "intensities": []}


def mission_spec(state: ViewState) -> dict[str, Any] | None:
    snap = state.snapshot()["spec"]
    if not snap["json"]:
        return None
    try:
        spec = json.loads(snap["json"])
    except (json.JSONDecodeError, RecursionError):
        spec = None
    return {"words": snap["words"], "spec": spec}


def metrics(state: ViewState) -> dict[str, Any] | None:
    m = state.metrics()
    return {**m, "vehicle": state.vehicle, "action": state.action} if m else None


def diagnostics(state: ViewState) -> dict[str, Any] | None:
    if not state.diagnostics:
        return None
    return {"statuses": [{"name": n, **d} for n, d in sorted(state.diagnostics.items())]}


@dataclass(frozen=True)
class ChannelSpec:
    topic: str  # relative: the node puts its namespace in front (/skypilot/view/...)
    schema_name: str
    build: Callable[[ViewState], dict[str, Any] | None]


CHANNELS: tuple[ChannelSpec, ...] = (
    ChannelSpec("view/coverage_grid", "foxglove.Grid", coverage_grid),
    ChannelSpec("view/coverage_image", "foxglove.RawImage", coverage_image),
    ChannelSpec("view/plan", "foxglove.SceneUpdate", plan_scene),
    ChannelSpec("view/track", "foxglove.SceneUpdate", track_scene),
    ChannelSpec("view/vehicle_pose", "foxglove.PoseInFrame", vehicle_pose),
    ChannelSpec("view/scan", "foxglove.LaserScan", laser_scan),
    ChannelSpec("view/mission_spec", "skypilot.MissionSpecWords", mission_spec),
    ChannelSpec("view/metrics", "skypilot.Metrics", metrics),
    ChannelSpec("view/diagnostics", "skypilot.Diagnostics", diagnostics),
)
INSTRUCTION_TOPIC = "instruction"  # what a Foxglove client publishes on: {"data": "...", "token": "..."}
