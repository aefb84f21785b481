"""Grid world: the occupancy grid the drone plans on, its cells, map files and map families.

Conventions (docs/architecture.md): a cell is ``(x, y)`` with x east (column) and y north (row counted from
the SOUTH edge), so ``obstacles[y, x]`` and ``index = y * width + x`` as in
``nav_msgs/OccupancyGrid``. Metres are ENU. Moves are 4-connected (N, E, S, W). Text forms print
the top (north) row first, like an image and like ROS map_server PGMs.
"""

from __future__ import annotations

import json
import math
import zlib
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import ndimage

from skypilot.errors import ErrorKind, InfeasibleError, RefusedInputError, SkypilotError
from skypilot.validation import (
    DEFAULT_LIMITS,
    SizeLimits,
    ValidationError,
    check_map_size,
    check_number,
    check_origin,
    check_resolution,
)

Cell = tuple[int, int]

# N, E, S, W: the only moves a plan may make
MOVES: tuple[Cell, ...] = ((0, 1), (1, 0), (0, -1), (-1, 0))
_FOUR = ndimage.generate_binary_structure(2, 1)  # 4-connectivity for labelling

# Documented obstacle fractions of the map families (the paper only says sparse/medium/dense).
DENSITIES: dict[str, float] = {"sparse": 0.10, "medium": 0.20, "dense": 0.30}
FAMILIES: tuple[str, ...] = ("blocks", "scattered")


class GridError(RefusedInputError):
    """Any invalid map or cell; the message names the problem (the CLI prints it as is)."""


class UnreachableCellsError(GridError, InfeasibleError):
    """Free cells the start cannot reach (walled in by obstacles): a map error to the callers
    that catch GridError, and of kind INFEASIBLE (the map is well formed; it cannot be covered)."""

    kind = ErrorKind.INFEASIBLE


@dataclass(frozen=True, eq=False)
class GridMap:
    """A rectangular occupancy grid. ``obstacles[y, x]`` is True where the drone may not fly;
    row 0 is the SOUTH edge. ``origin`` is the ENU position (m) of the south-west corner of
    cell (0, 0); ``resolution`` is the cell side in metres."""

    obstacles: np.ndarray
    resolution: float = 2.0
    origin: tuple[float, float] = (0.0, 0.0)
    _free_list: list[Cell] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        obs = np.asarray(self.obstacles)
        if obs.ndim != 2:
            raise GridError(f"non-rectangular grid: expected a 2-D obstacle mask, got shape {obs.shape}")
        if obs.size == 0:
            raise GridError(f"empty map: {obs.shape[1] if obs.ndim == 2 else 0} x {obs.shape[0]} cells")
        if obs.dtype != bool:
            if not np.isin(obs, (0, 1)).all():
                raise GridError("obstacle mask must be boolean (or 0/1)")
            obs = obs.astype(bool)
        obs = obs.copy()
        obs.setflags(write=False)  # frozen means frozen: nobody edits a shared map in place
        if not (math.isfinite(self.resolution) and self.resolution > 0):
            raise GridError(f"resolution must be a positive number of metres, got {self.resolution}")
        try:
            origin = check_origin("origin", tuple(self.origin))
        except ValidationError as exc:
            raise GridError(str(exc)) from None
        object.__setattr__(self, "obstacles", obs)
        object.__setattr__(self, "origin", origin)
        object.__setattr__(self, "resolution", float(self.resolution))
        ys, xs = np.nonzero(~obs)
        object.__setattr__(self, "_free_list", [(int(x), int(y)) for y, x in zip(ys, xs)])

    # --- identity: arrays do not compare with ==, so compare contents -------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, GridMap):
            return NotImplemented
        return (
            self.obstacles.shape == other.obstacles.shape
            and bool(np.array_equal(self.obstacles, other.obstacles))
            and self.resolution == other.resolution
            and self.origin == other.origin
        )

    def __hash__(self) -> int:
        return hash((self.obstacles.shape, self.obstacles.tobytes(), self.resolution, self.origin))

    # --- shape ---------------------------------------------------------------------------------
    @property
    def width(self) -> int:
        return int(self.obstacles.shape[1])

    @property
    def height(self) -> int:
        return int(self.obstacles.shape[0])

    @property
    def free_count(self) -> int:
        return len(self._free_list)

    @property
    def obstacle_fraction(self) -> float:
        return 1.0 - self.free_count / self.obstacles.size

    def in_bounds(self, c: Cell) -> bool:
        return 0 <= c[0] < self.width and 0 <= c[1] < self.height

    def is_free(self, c: Cell) -> bool:
        return self.in_bounds(c) and not self.obstacles[c[1], c[0]]

    def neighbours(self, c: Cell) -> list[Cell]:
        """Free in-bounds 4-neighbours of ``c`` in the order N, E, S, W."""
        x, y = c
        return [(x + dx, y + dy) for dx, dy in MOVES if self.is_free((x + dx, y + dy))]

    def free_cells(self) -> list[Cell]:
        """All free cells, row by row from the south edge (index order)."""
        return list(self._free_list)

    def flyable(self, no_fly: frozenset[Cell] | set[Cell] = frozenset()) -> np.ndarray:
        """H x W bool: free cells outside ``no_fly`` (no-fly cells off the map are ignored)."""
        fly = ~self.obstacles
        for x, y in no_fly:
            if self.in_bounds((x, y)):
                fly[y, x] = False
        return fly

    def index(self, c: Cell) -> int:
        return c[1] * self.width + c[0]

    # --- metres --------------------------------------------------------------------------------
    def cell_center(self, c: Cell) -> tuple[float, float]:
        """ENU metres of the centre of cell ``c``."""
        return (
            self.origin[0] + (c[0] + 0.5) * self.resolution,
            self.origin[1] + (c[1] + 0.5) * self.resolution,
        )

    def cell_at(self, x_m: float, y_m: float, clamp: bool = False) -> Cell:
        """The cell containing ENU point (x_m, y_m). Outside the map: GridError, or the nearest
        border cell with ``clamp=True`` (a drone drifting just past the fence still has a cell)."""
        cx = math.floor((x_m - self.origin[0]) / self.resolution)
        cy = math.floor((y_m - self.origin[1]) / self.resolution)
        if clamp:
            return (min(max(cx, 0), self.width - 1), min(max(cy, 0), self.height - 1))
        if not self.in_bounds((cx, cy)):
            raise GridError(f"point ({x_m:.2f}, {y_m:.2f}) m is outside the {self.width} x {self.height} map")
        return (cx, cy)

    # --- text ----------------------------------------------------------------------------------
    @classmethod
    def from_text(cls, text: str, resolution: float = 2.0, origin: tuple[float, float] = (0.0, 0.0)) -> GridMap:
        """Parse a text map: one line per row, TOP (north) row FIRST, ``#`` obstacle, ``.`` free.
        Surrounding blank lines and indentation are ignored; every row must have the same length."""
        rows = [line.strip() for line in text.strip().splitlines()]
        rows = [r for r in rows if r]
        if not rows:
            raise GridError("empty map: no rows in text")
        width = len(rows[0])
        for i, r in enumerate(rows):
            if len(r) != width:
                raise GridError(f"non-rectangular grid: row {i} (from the top) has {len(r)} cells, expected {width}")
            bad = set(r) - {"#", "."}
            if bad:
                raise GridError(f"unknown map character(s) {sorted(bad)} in row {i}; use '#' and '.'")
        top_first = np.array([[ch == "#" for ch in r] for r in rows], dtype=bool)
        return cls(np.flipud(top_first), resolution=resolution, origin=origin)

    def to_text(self, marks: dict[Cell, str] | None = None) -> str:
        """Text form, TOP (north) row FIRST, ``#`` obstacle, ``.`` free; ``marks`` overrides cells."""
        marks = marks or {}
        lines = []
        for y in range(self.height - 1, -1, -1):
            lines.append("".join(marks.get((x, y), "#" if self.obstacles[y, x] else ".") for x in range(self.width)))
        return "\n".join(lines)

    # --- connectivity --------------------------------------------------------------------------
    def reachable_from(self, start: Cell, blocked: Iterable[Cell] = ()) -> set[Cell]:
        """Free cells reachable from ``start`` by 4-moves, never entering ``blocked``."""
        blocked = set(blocked)
        if not self.is_free(start) or start in blocked:
            return set()
        seen = {start}
        queue = deque([start])
        while queue:
            c = queue.popleft()
            for n in self.neighbours(c):
                if n not in seen and n not in blocked:
                    seen.add(n)
                    queue.append(n)
        return seen

    def is_connected(self) -> bool:
        """True when every free cell can reach every other (what the generators guarantee)."""
        _, count = ndimage.label(~self.obstacles, structure=_FOUR)
        return count == 1


# --- start checks shared by planners and the validator ----------------------------------------
def check_start(grid: GridMap, start: Cell) -> Cell:
    """Return ``start`` as an int tuple or raise GridError naming why it cannot be a start."""
    try:
        s = (int(start[0]), int(start[1]))
    except (TypeError, ValueError, IndexError):
        raise GridError(f"start must be a cell (x, y), got {start!r}") from None
    if grid.free_count == 0:
        raise GridError(f"empty map: the {grid.width} x {grid.height} map has no free cells")
    if not grid.in_bounds(s):
        raise GridError(f"start {s} is outside the {grid.width} x {grid.height} map")
    if grid.obstacles[s[1], s[0]]:
        raise GridError(f"start {s} is on an obstacle")
    return s


# Named regions (quadrants, halves, rows, columns, rectangles) live in skypilot.regions: they
# need only the field's size, and the instruction parser is their main user.


# --- files -----------------------------------------------------------------------------------
MAX_MAP_FILE_BYTES = 64 * 2**20  # a map YAML / JSON / image bigger than this is not a field map


def _read_bytes(path: Path, what: str) -> bytes:
    if path.is_dir():
        raise GridError(f"{what} {path} is a directory, not a file")
    if not path.exists():
        raise FileNotFoundError(f"{what} not found: {path}")
    try:
        size = path.stat().st_size
        if size > MAX_MAP_FILE_BYTES:
            raise GridError(f"{what} {path} is {size / 2**20:.0f} MB, over {MAX_MAP_FILE_BYTES // 2**20} MB")
        return path.read_bytes()
    except OSError as exc:
        raise GridError(f"cannot read {what} {path}: {exc.strerror or exc}") from None


def _read_pgm(path: Path, limits: SizeLimits = DEFAULT_LIMITS) -> np.ndarray:
    """8-bit PGM (P5 binary or P2 ASCII), or any image PIL reads, as a uint8 array, first row =
    top of the image. Sizes are checked against ``limits`` before any pixel is decoded."""
    data = _read_bytes(path, "map image")
    if not data:
        raise GridError(f"map image {path} is empty")
    magic = data[:2]
    if magic not in (b"P5", b"P2"):
        return _read_other_image(path, limits)
    tokens: list[bytes] = []
    i = 2
    # header: width, height, maxval, with '#' comments anywhere
    while len(tokens) < 3:
        while i < len(data) and data[i : i + 1].isspace():
            i += 1
        if i >= len(data):
            raise GridError(f"{path}: PGM header is truncated (needs width, height and maxval)")
        if data[i : i + 1] == b"#":
            while i < len(data) and data[i : i + 1] not in (b"\n", b"\r"):
                i += 1
            continue
        j = i
        while j < len(data) and not data[j : j + 1].isspace():
            j += 1
        tokens.append(data[i:j])
        i = j
    if not all(t.isdigit() for t in tokens):
        raise GridError(f"{path}: PGM header needs three positive integers, got {b' '.join(tokens)[:40]!r}")
    w, h, maxval = (int(t) for t in tokens)
    check_map_size(w, h, limits, what=f"{path.name}:")
    if not 0 < maxval <= 255:
        raise GridError(f"{path}: PGM maxval {maxval} is not supported (8-bit, 1..255)")
    if magic == b"P5":
        pixels = np.frombuffer(data[i + 1 : i + 1 + w * h], dtype=np.uint8)
    else:
        words = data[i:].split()[: w * h]
        if not all(t.isdigit() for t in words):
            raise GridError(f"{path}: ASCII PGM pixels must be integers")
        pixels = np.array([min(int(t), 255) for t in words], dtype=np.uint8)
    if pixels.size != w * h:
        raise GridError(f"{path}: PGM has {pixels.size} pixels, header says {w} x {h}")
    img = pixels.reshape(h, w)
    if maxval != 255:
        img = (np.minimum(img, maxval).astype(np.float64) * 255.0 / maxval).round().astype(np.uint8)
    return img


def _read_other_image(path: Path, limits: SizeLimits) -> np.ndarray:
    """PNG and the other formats map_server also accepts, through PIL."""
    from PIL import Image, UnidentifiedImageError  # noqa: PLC0415

    try:
        with Image.open(path) as im:
            check_map_size(im.width, im.height, limits, what=f"{path.name}:")
            return np.asarray(im.convert("L"), dtype=np.uint8)
    except UnidentifiedImageError:
        raise GridError(f"map image {path} is not an image (PGM, PNG, ...)") from None
    except (OSError, SyntaxError, ValueError, SkypilotError, Image.DecompressionBombError) as exc:
        if isinstance(exc, GridError):
            raise
        raise GridError(f"map image {path} cannot be decoded: {str(exc).splitlines()[0] if str(exc) else type(exc).__name__}") from None


def _map_error(path: Path, exc: ValueError | SkypilotError) -> GridError:
    return exc if isinstance(exc, GridError) and str(path) in str(exc) else GridError(f"{path}: {exc}")


def _load_json_map(path: Path, limits: SizeLimits) -> GridMap:
    text = _read_bytes(path, "map file")
    try:
        doc = json.loads(text)
    except RecursionError:
        raise GridError(f"{path}: JSON nested too deeply to be a map") from None
    except (ValueError, UnicodeDecodeError) as exc:
        raise GridError(f"{path}: not JSON ({exc})") from None
    if not isinstance(doc, dict):
        raise GridError(f"{path}: a JSON map is an object with 'rows', got {type(doc).__name__}")
    if "rows" not in doc:
        raise GridError(f"{path}: JSON map needs key 'rows'")
    rows = doc["rows"]
    if not isinstance(rows, list) or not all(isinstance(r, str) for r in rows):
        raise GridError(f"{path}: 'rows' must be a list of strings of '#' and '.', top row first")
    check_map_size(max((len(r.strip()) for r in rows), default=1) or 1, len(rows) or 1, limits, what=f"{path.name}:")
    try:
        resolution = check_resolution(doc.get("resolution", 2.0), limits)
        origin = check_origin("origin", doc.get("origin", (0.0, 0.0)))
        return GridMap.from_text("\n".join(rows), resolution=resolution, origin=origin)
    except (ValueError, SkypilotError) as exc:
        raise _map_error(path, exc) from None


def load_map(path: str | Path, limits: SizeLimits | None = None) -> GridMap:
    """Load a ROS map_server map (YAML + image, one pixel per cell) or a Skypilot JSON map.

    map_server rules: occupancy p = (255 - v) / 255 (or v / 255 with ``negate: 1``); p above
    ``occupied_thresh`` is an obstacle. Unknown pixels (between ``free_thresh`` and
    ``occupied_thresh``) are treated as obstacles too: a drone does not fly where nobody looked.
    ``origin`` is [x, y, yaw] of the lower-left pixel; a non-zero yaw is refused. Every field is
    checked (thresholds in [0, 1], free below occupied, finite origin, resolution and size
    within ``limits``): a bad file is a GridError naming the field, never a map with its
    obstacles freed.
    """
    import yaml

    limits = limits or DEFAULT_LIMITS
    path = Path(path)
    if path.suffix.lower() == ".json":
        return _load_json_map(path, limits)
    raw = _read_bytes(path, "map file")
    try:
        doc = yaml.safe_load(raw)
    except RecursionError:
        raise GridError(f"{path}: YAML nested too deeply to be a map") from None
    except yaml.YAMLError as exc:
        where = getattr(exc, "problem_mark", None)
        at = f" at line {where.line + 1}" if where is not None else ""
        raise GridError(f"{path}: not a map_server YAML (broken YAML{at})") from None
    if not isinstance(doc, dict) or "image" not in doc:
        raise GridError(f"{path}: not a map_server YAML (no 'image' key)")
    try:
        if not isinstance(doc["image"], str) or not doc["image"].strip():
            raise GridError(f"'image' must be a file name, got {doc['image']!r}")
        negate = doc.get("negate", 0)
        if negate not in (0, 1) or isinstance(negate, float):
            raise GridError(f"'negate' must be 0 or 1, got {negate!r}")
        occupied_thresh = check_number("occupied_thresh", doc.get("occupied_thresh", 0.65), 0.0, 1.0)
        free_thresh = check_number("free_thresh", doc.get("free_thresh", 0.196), 0.0, 1.0)
        if free_thresh > occupied_thresh:
            raise GridError(f"free_thresh {free_thresh:g} is above occupied_thresh {occupied_thresh:g}")
        resolution = check_resolution(doc.get("resolution", 2.0), limits)
        origin_doc = doc.get("origin", [0.0, 0.0, 0.0])
        origin = check_origin("origin", origin_doc)
        if len(origin_doc) > 2 and abs(float(origin_doc[2])) > 1e-9:
            raise GridError(f"rotated maps (origin yaw {origin_doc[2]}) are not supported")
    except (ValueError, SkypilotError) as exc:
        raise _map_error(path, exc) from None
    image = (path.parent / doc["image"]).resolve()
    if not image.exists():
        raise FileNotFoundError(f"map image not found: {image} (named by {path})")
    img = _read_pgm(image, limits).astype(np.float64)
    occ = img / 255.0 if int(negate) else (255.0 - img) / 255.0
    obstacles = (occ > occupied_thresh) | (occ >= free_thresh)  # unknown counts as obstacle
    return GridMap(np.flipud(obstacles), resolution=resolution, origin=origin)


def save_map(grid: GridMap, path: str | Path) -> Path:
    """Write ``grid`` as map_server YAML + PGM (``.yaml``; the PGM gets the same stem) or JSON."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() == ".json":
        doc = {
            "width": grid.width,
            "height": grid.height,
            "resolution": grid.resolution,
            "origin": list(grid.origin),
            "rows_note": "top (north) row first; '#' obstacle, '.' free",
            "rows": grid.to_text().splitlines(),
        }
        path.write_text(json.dumps(doc, indent=1) + "\n")
        return path
    if path.suffix.lower() not in (".yaml", ".yml"):
        raise GridError(f"save_map: unknown map format {path.suffix!r}; use .yaml or .json")
    pgm = path.with_suffix(".pgm")
    pixels = np.where(np.flipud(grid.obstacles), 0, 254).astype(np.uint8)
    pgm.write_bytes(b"P5\n%d %d\n255\n" % (grid.width, grid.height) + pixels.tobytes())
    path.write_text(
        f"image: {pgm.name}\nmode: trinary\nresolution: {grid.resolution}\n"
        f"origin: [{grid.origin[0]}, {grid.origin[1]}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    return path


# --- map families ----------------------------------------------------------------------------
def obstacle_shape(rng: np.random.Generator) -> np.ndarray:
    """One random obstacle: a 1-3 x 1-3 rectangle or an L (two bars sharing a corner)."""
    if rng.random() < 0.5:
        return np.ones((int(rng.integers(1, 4)), int(rng.integers(1, 4))), dtype=bool)
    h, w = int(rng.integers(2, 5)), int(rng.integers(2, 5))
    shape = np.zeros((h, w), dtype=bool)
    shape[:, 0] = True
    shape[0, :] = True
    return shape[:: rng.choice([1, -1]), :: rng.choice([1, -1])]


def generate_map(
    family: str, density: str, width: int = 10, height: int = 10, seed: int = 0, resolution: float = 2.0
) -> GridMap:
    """A seeded random map of ``family`` ('blocks': rectangles and L shapes like the paper's
    fields; 'scattered': single cells) at ``density`` ('sparse' 10 %, 'medium' 20 %, 'dense'
    30 % obstacle cells, exactly rounded). Obstacles that would cut the free space are refused,
    so every free cell is reachable from every other and CR over free cells = over reachable."""
    if family not in FAMILIES:
        raise GridError(f"unknown map family {family!r}; known: {', '.join(FAMILIES)}")
    if density not in DENSITIES:
        raise GridError(f"unknown density {density!r}; known: {', '.join(DENSITIES)}")
    if width < 2 or height < 2:
        raise GridError(f"map must be at least 2 x 2, got {width} x {height}")
    target = round(DENSITIES[density] * width * height)
    salt = zlib.crc32(f"{family}/{density}/{width}x{height}".encode())
    rng = np.random.default_rng([int(seed) & 0xFFFFFFFF, salt])
    obs = np.zeros((height, width), dtype=bool)
    count = 0
    for _ in range(200 * max(target, 1)):
        if count >= target:
            break
        if family == "scattered":
            shape = np.ones((1, 1), dtype=bool)
        else:
            shape = obstacle_shape(rng)
            extra = count + int(shape.sum()) - target
            if extra > 0:  # trim so the density is hit exactly
                ys, xs = np.nonzero(shape)
                keep = shape.copy()
                for k in range(extra):
                    keep[ys[-1 - k], xs[-1 - k]] = False
                shape = keep
                if not shape.any():
                    continue
        sh, sw = shape.shape
        if sh > height or sw > width:
            continue
        y0 = int(rng.integers(0, height - sh + 1))
        x0 = int(rng.integers(0, width - sw + 1))
        window = obs[y0 : y0 + sh, x0 : x0 + sw]
        if (window & shape).any():
            continue  # keep shapes distinct so the density is what we say
        trial = obs.copy()
        trial[y0 : y0 + sh, x0 : x0 + sw] |= shape
        _, parts = ndimage.label(~trial, structure=_FOUR)
        if parts != 1:
            continue  # would cut off free cells
        obs = trial
        count = int(obs.sum())
    if count < target:
        raise GridError(f"could not place {target} obstacle cells in a connected {width} x {height} {family} map")
    return GridMap(obs, resolution=resolution)
