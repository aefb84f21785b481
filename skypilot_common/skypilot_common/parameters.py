"""One declaration per node parameter: name, default, description, range, read-only or dynamic.

A node lists its parameters once, as ``PARAMETERS`` (a tuple of :class:`ParamSpec`) at module
level, and declares them with :func:`declare`. Each becomes a real ``rcl_interfaces``
``ParameterDescriptor`` (``ros2 param describe`` shows the description, the range and the
constraints), read-only unless the spec is ``dynamic``: rclpy itself refuses a set of a
read-only parameter. Dynamic ones are checked again by :func:`on_set` when they change in
flight, and refused with a reason (``SetParametersResult(successful=False, reason=...)``).
Defaults that have a core dataclass are taken from it (``MatcherConfig().max_rmse_m``), so the
core, the node, the package YAML (:func:`yaml_disagreements`) and ``docs/parameters.md``
(generated from the specs: ``python -m skypilot_common.parameters docs/parameters.md``) cannot
disagree.

Example (a node with one read-only and one runtime parameter)::

    from skypilot_common import parameters as P

    PARAMETERS = (
        P.ParamSpec("frame_id", "map", "frame of everything published"),
        P.ParamSpec("speed_m_s", 2.0, "cruise speed", lo=0.0, hi=20.0, lo_open=True, dynamic=True),
        *P.LIMIT_SPECS,
    )

    class MyNode(Node):
        def __init__(self, **kwargs):
            super().__init__("my_node", **kwargs)
            values = P.declare(self, PARAMETERS)      # ValueError naming a bad start value
            self.speed = values["speed_m_s"]
            self.limits = P.limits_from(values)
            P.on_set(self, PARAMETERS, self._apply)   # after every declare

        def _apply(self, changes: dict) -> None:       # raise RefusedInputError to refuse the set
            if "speed_m_s" in changes:
                self.speed = changes["speed_m_s"]

Ranges: ``lo`` / ``hi`` become a ``FloatingPointRange`` / ``IntegerRange`` (closed, as ROS
ranges are); an open end (``lo_open``) and NaN are refused by :meth:`ParamSpec.check`, with the
core's messages (``c1 must be a finite number in (0, 1e+06], got nan``), and said in
``additional_constraints``. ``choices`` restrict a string.
"""

from __future__ import annotations

import importlib
import math
import re
import sys
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Union

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.exceptions import InvalidParameterValueException, ParameterException

from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.validation import DEFAULT_LIMITS, SizeLimits, check_int, check_number

ParamValue = Union[bool, int, float, str, list]  # noqa: UP007 - a runtime alias (py310 target)

_ARRAY_TYPES = {bool: ParameterType.PARAMETER_BOOL_ARRAY, int: ParameterType.PARAMETER_INTEGER_ARRAY,
                float: ParameterType.PARAMETER_DOUBLE_ARRAY, str: ParameterType.PARAMETER_STRING_ARRAY}
_TYPE_NAMES = {ParameterType.PARAMETER_BOOL: "bool", ParameterType.PARAMETER_INTEGER: "integer",
               ParameterType.PARAMETER_DOUBLE: "double", ParameterType.PARAMETER_STRING: "string",
               ParameterType.PARAMETER_BOOL_ARRAY: "bool[]", ParameterType.PARAMETER_INTEGER_ARRAY: "integer[]",
               ParameterType.PARAMETER_DOUBLE_ARRAY: "double[]", ParameterType.PARAMETER_STRING_ARRAY: "string[]"}


@dataclass(frozen=True)
class ParamSpec:
    """One node parameter. ``dynamic``: may change in flight (through the node's on-set
    callback); everything else is read-only once the node has started."""

    name: str
    default: ParamValue
    description: str
    lo: float | None = None  # closed range ends (FloatingPointRange / IntegerRange) ...
    hi: float | None = None
    lo_open: bool = False  # ... except these: > lo, < hi (checked here, said in the constraints)
    hi_open: bool = False
    choices: tuple[str, ...] = ()  # a string parameter's allowed values
    dynamic: bool = False
    constraints: str = ""  # what a range cannot say ("negative = off", "x, y pairs")

    def __post_init__(self) -> None:
        if isinstance(self.default, list) and not self.default:
            raise RefusedInputError(f"{self.name}: an empty list default has no ROS type; give one element")
        if self.choices and self.default not in self.choices:
            raise RefusedInputError(f"{self.name}: default {self.default!r} is not one of {self.choices}")
        if (self.lo is not None or self.hi is not None) and self.type not in (
                ParameterType.PARAMETER_INTEGER, ParameterType.PARAMETER_DOUBLE):
            raise RefusedInputError(f"{self.name}: a range needs an integer or double parameter")
        try:
            self.check(self.default)
        except SkypilotError as exc:  # a spec whose own default it refuses is a bug
            raise RefusedInputError(f"{self.name}: default {self.default!r} refused: {exc}") from None

    @property
    def type(self) -> int:
        """The ``rcl_interfaces/ParameterType`` of the default (static: rclpy refuses another)."""
        d = self.default
        if isinstance(d, bool):
            return ParameterType.PARAMETER_BOOL
        if isinstance(d, int):
            return ParameterType.PARAMETER_INTEGER
        if isinstance(d, float):
            return ParameterType.PARAMETER_DOUBLE
        if isinstance(d, str):
            return ParameterType.PARAMETER_STRING
        if isinstance(d, list) and type(d[0]) in _ARRAY_TYPES and all(type(v) is type(d[0]) for v in d):
            return _ARRAY_TYPES[type(d[0])]
        raise RefusedInputError(f"{self.name}: unsupported default {d!r}")

    @property
    def type_name(self) -> str:
        return _TYPE_NAMES[self.type]

    def requirement(self) -> str:
        """The range or choices in words ("" if none): ``(0, 1e+06]``, ``one of: a, b``."""
        if self.choices:
            return "one of: " + ", ".join(self.choices)
        if self.lo is None and self.hi is None:
            return ""
        num = (lambda v: str(int(v))) if self.type == ParameterType.PARAMETER_INTEGER else (lambda v: f"{v:g}")
        lo = "(-inf" if self.lo is None else ("(" if self.lo_open else "[") + num(self.lo)
        hi = "inf)" if self.hi is None else num(self.hi) + (")" if self.hi_open else "]")
        return f"{lo}, {hi}"

    def descriptor(self) -> ParameterDescriptor:
        """The ROS descriptor: description, type, range, read-only unless dynamic, constraints."""
        d = ParameterDescriptor(name=self.name, type=self.type, description=self.description,
                                read_only=not self.dynamic)
        if self.lo is not None or self.hi is not None:
            if self.type == ParameterType.PARAMETER_INTEGER:
                lo = -(2**63) if self.lo is None else int(self.lo)
                hi = 2**63 - 1 if self.hi is None else int(self.hi)
                d.integer_range = [IntegerRange(from_value=lo, to_value=hi, step=1)]
            else:
                lo_f = -sys.float_info.max if self.lo is None else float(self.lo)
                hi_f = sys.float_info.max if self.hi is None else float(self.hi)
                d.floating_point_range = [FloatingPointRange(from_value=lo_f, to_value=hi_f, step=0.0)]
        notes = [n for n in (self._open_note(), self.requirement() if self.choices else "", self.constraints) if n]
        d.additional_constraints = "; ".join(notes)
        return d

    def _open_note(self) -> str:
        notes = [f"greater than {self.lo:g}" if self.lo_open and self.lo is not None else "",
                 f"less than {self.hi:g}" if self.hi_open and self.hi is not None else ""]
        return ", ".join(n for n in notes if n)

    def check(self, value: Any) -> Any:
        """``value`` if this parameter takes it, else ValueError naming the parameter (the core's
        messages: the same words at start, in a YAML and in a runtime set)."""
        t = self.type
        if t == ParameterType.PARAMETER_DOUBLE and (self.lo is not None or self.hi is not None):
            return check_number(self.name, value, self.lo, self.hi, lo_open=self.lo_open, hi_open=self.hi_open)
        if t == ParameterType.PARAMETER_INTEGER and (self.lo is not None or self.hi is not None):
            lo = None if self.lo is None else int(self.lo) + (1 if self.lo_open else 0)
            hi = None if self.hi is None else int(self.hi) - (1 if self.hi_open else 0)
            return check_int(self.name, value, lo, hi)
        if self.choices and value not in self.choices:
            raise RefusedInputError(f"{self.name} must be {_either(self.choices)}, not {value!r}")
        return value


def _either(choices: Sequence[str]) -> str:
    return ", ".join(choices[:-1]) + " or " + choices[-1] if len(choices) > 1 else choices[0]


# The biggest map a node takes (skypilot.validation.SizeLimits), declared by every map-taking node.
LIMIT_SPECS: tuple[ParamSpec, ...] = (
    ParamSpec("max_cells_per_side", DEFAULT_LIMITS.max_cells_per_side,
              "biggest map accepted: cells per side (a bigger map is refused and counted on /diagnostics)",
              lo=1, hi=1 << 20),
    ParamSpec("max_cells", DEFAULT_LIMITS.max_cells, "biggest map accepted: cells in all", lo=1, hi=1 << 32),
    ParamSpec("max_memory_mb", float(DEFAULT_LIMITS.max_memory_mb),
              "memory a map may need in this node (planners' closure, the localizer's distance field)",
              lo=0.0, lo_open=True),
)


def limits_from(values: Mapping[str, Any]) -> SizeLimits:
    """The :class:`SizeLimits` of declared :data:`LIMIT_SPECS` values."""
    return SizeLimits.from_mapping({s.name: values[s.name] for s in LIMIT_SPECS}, "node parameters")


def declare(node: Any, specs: Iterable[ParamSpec]) -> dict[str, Any]:
    """Declare every spec on ``node`` (overrides from the command line / YAML apply) and return
    the values, each checked by its spec. A bad value stops the node here: ValueError naming the
    parameter (``run_node`` prints it on one line and exits 2)."""
    values: dict[str, Any] = {}
    for spec in specs:
        try:
            try:
                value = node.declare_parameter(spec.name, spec.default, spec.descriptor()).value
            except InvalidParameterValueException as exc:  # outside the range: rclpy's words name no rule
                # A refused declaration declares nothing: declare it again without the range
                # to read the value and refuse it with the core's message.
                loose = ParameterDescriptor(name=spec.name, type=spec.type, description=spec.description)
                spec.check(node.declare_parameter(spec.name, spec.default, loose).value)
                raise RefusedInputError(f"{spec.name}: {exc}") from None
        except ParameterException as exc:  # a YAML / -p value of another type
            raise RefusedInputError(f"{spec.name} must be a {spec.type_name}: {exc}") from None
        values[spec.name] = spec.check(value)
    return values


def on_set(node: Any, specs: Iterable[ParamSpec], apply: Callable[[dict[str, Any]], None]) -> None:
    """Register the node's on-set callback: each changed dynamic parameter is checked by its
    spec, then ``apply(changes)`` (name -> new value) may refuse the whole set by raising
    ValueError (its message is the reason) or adopt it; rclpy stores the values only after.
    Read-only and undeclared ones never get here (rclpy refuses them first). Call it after
    every :func:`declare`: rclpy runs on-set callbacks on declarations too."""
    by_name = {s.name: s for s in specs}

    def callback(parameters: Sequence[Any]) -> SetParametersResult:
        try:
            changes = {p.name: by_name[p.name].check(p.value) for p in parameters if p.name in by_name}
            apply(changes)
        except SkypilotError as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        except Exception as exc:  # noqa: BLE001 - a fault: refused with its type, the node keeps running
            return SetParametersResult(successful=False, reason=f"{type(exc).__name__}: {exc}")
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(callback)


# -- the package YAML and the docs ----------------------------------------------------------------
def _same(a: Any, b: Any) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return type(a) is type(b) and a == b


def yaml_disagreements(section: Mapping[str, Any], specs: Iterable[ParamSpec], where: str) -> list[str]:
    """How a node's ``ros__parameters`` section disagrees with its specs: a missing key, another
    default or type (rclpy would refuse an integer for a double), a key no spec declares."""
    specs = list(specs)
    out = []
    for s in specs:
        if s.name not in section:
            out.append(f"{where}: {s.name} missing (default {format_value(s.default)})")
        elif not _same(section[s.name], s.default):
            out.append(f"{where}: {s.name} is {section[s.name]!r}, the node's default is {s.default!r}")
    names = {s.name for s in specs}
    out += [f"{where}: {k} is not a parameter of the node" for k in section if k not in names]
    return out


def format_value(value: Any) -> str:
    """A default as YAML writes it: ``""``, ``true``, ``0.8``, ``.nan``, ``[-1, -1]``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and math.isnan(value):
        return ".nan"
    if isinstance(value, str):
        return '""' if value == "" else value
    if isinstance(value, list):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    return repr(value)


def markdown_table(specs: Iterable[ParamSpec]) -> str:
    """The parameters as a Markdown table (docs/parameters.md is generated from these)."""
    rows = ["| parameter | type | default | range | in flight | meaning |", "|---|---|---|---|---|---|"]
    for s in specs:
        rng = s.requirement().replace("|", "\\|")
        if s.constraints:
            rng = f"{rng}; {s.constraints}" if rng else s.constraints
        rows.append(f"| `{s.name}` | {s.type_name} | `{format_value(s.default)}` | {rng} | "
                    f"{'yes' if s.dynamic else 'read-only'} | {s.description.replace('|', '/')} |")
    return "\n".join(rows)


_BLOCK = re.compile(r"(<!-- parameters: (?P<ref>[\w.]+:\w+) -->\n)(?P<body>.*?)(<!-- end parameters -->)", re.S)


def render_docs(text: str) -> str:
    """``text`` with every ``<!-- parameters: module:ATTRIBUTE -->`` ... ``<!-- end parameters -->``
    block replaced by the table of that module's specs (imported by name: this module does
    not depend on the node packages)."""

    def table(match: re.Match) -> str:
        module, attr = match["ref"].split(":")
        specs = getattr(importlib.import_module(module), attr)
        return match.group(1) + markdown_table(specs) + "\n" + match.group(4)

    return _BLOCK.sub(table, text)


def main(argv: list[str] | None = None) -> int:
    """``python -m skypilot_common.parameters [--check] docs/parameters.md``: regenerate the
    tables in place, or (``--check``) exit 1 if the file is not what the specs give."""
    args = list(sys.argv[1:] if argv is None else argv)
    check = "--check" in args
    paths = [a for a in args if a != "--check"]
    if len(paths) != 1:
        print("usage: python -m skypilot_common.parameters [--check] FILE.md", file=sys.stderr)
        return 2
    path = Path(paths[0])
    text = path.read_text()
    new = render_docs(text)
    if check:
        if new != text:
            print(f"{path} is stale: run python -m skypilot_common.parameters {path}", file=sys.stderr)
            return 1
        return 0
    if new != text:
        path.write_text(new)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
