"""The planner node's parameters (``PARAMETERS``: one declaration each, with descriptors) and
the pure functions that turn their values into the core's inputs: the planning session (its
hard no-fly cells, planner parameters and instruction reader), whether plans are computed in the
background. No ROS I/O here."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from skypilot_common import parameters as P
from skypilot_common.diagnostics import ERROR
from skypilot_common.sources import source_specs

from skypilot.errors import RefusedInputError, UnavailableError
from skypilot.instruction.llm_parser import PARSER_MODES, InstructionReader
from skypilot.instruction.reader_factory import READER_PARAMETERS, reader_from_parameters
from skypilot.planners import PLANNER_NAMES, planner_parameters
from skypilot.planners.mission import MissionPlanner
from skypilot.session import PlanningSession
from skypilot.validation import WEIGHT_RANGES, check_cell

SLOW_PLANNERS = frozenset({"llm", "mcts"})  # background_planning "auto" puts these on the worker
READER_HELP = {  # the instruction reader's parameters (defaults and checks: skypilot.instruction.reader_factory)
    "instruction_parser": "rules, llm, or rules_then_llm (default, the best measured: the built-in model reads "
                          "only what the rules refuse softly); the model's reading passes the same checks and "
                          "hard limits",
    "llm_backend": "the reader's backend: local (the built-in SmolLM2 reader, docs/instruction_reader.md), openai (GPT-4o, "
                   "vLLM, llama-server, Ollama) or transformers (a local directory)",
    "llm_model": "served model name (openai; empty = default) or model directory (transformers; local: empty = "
                 "models/smollm2-135m-instruct)",
    "llm_base_url": "the OpenAI-compatible server (vLLM's default; llama-server :8080/v1, Ollama :11434/v1)",
    "llm_api_key_env": "environment variable holding the key (local servers need none)",
    "llm_timeout_s": "per request; the instruction callback waits at most timeout x (retries + 1)",
    "llm_retries": "on 429 / 5xx / timeouts / junk bodies, with exponential back-off",
    "llm_max_tokens": "the reader's answer length (16 to 8192)",
    "llm_extra_body": "JSON object merged into each request, e.g. vLLM's chat_template_kwargs",
    "llm_device": "transformers: empty = cuda when present, else cpu",
    "llm_cache_dir": "empty = no cache; a directory = identical instructions are answered from disk",
}
_READER_CHOICES = {"instruction_parser": PARSER_MODES, "llm_backend": ("local", "openai", "transformers")}
# What a runtime set may change (the on-set callback checks them together, the next plan uses them).
PLAN_SHAPING = ("planner", "c1", "c2", "c3", "dr_budget", "search_nodes", "horizon", "llm_samples")

PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("planner", "mission", "planning backend: mission obeys the instruction (grounded's plan without "
                "one); llm needs model_dir", choices=PLANNER_NAMES, dynamic=True),
    P.ParamSpec("horizon", 0, "cells per plan; 0 = all remaining coverage", lo=0, hi=1_000_000, dynamic=True),
    P.ParamSpec("replan_on_cell_change", True, "the paper's receding horizon: replan whenever the vehicle enters "
                "a new cell (unless it is the plan's next cell)", dynamic=True),
    P.ParamSpec("replan_when_on_course", False, "true: re-send a plan at every cell, as the paper does", dynamic=True),
    P.ParamSpec("altitude_m", 0.8, "z of path and waypoint (the paper flies 0.8 m)", lo=0.0, hi=1000.0),
    P.ParamSpec("hysteresis_m", 0.2, "a pose counts in a new cell once it is this far inside it, as the "
                "coverage_mapper counts it: border jitter replans nothing", lo=0.0, hi=100.0),
    P.ParamSpec("edge_margin_m", 0.5, "waypoints (focus sweeps) stay this far inside the field: the bridge's "
                "plan_margin_m", lo=0.0, hi=1000.0),
    P.ParamSpec("frame_id", "map", "frame of everything published"),
    P.ParamSpec("no_fly_cells", [-1, -1], "hard no-fly cells; no instruction lifts them",
                constraints="flat x, y pairs, e.g. [3, 4, 3, 5]; [-1, -1] = none"),
    P.ParamSpec("c1", float(MissionPlanner.c1), "weight of CR in the score c1 CR - c2 DR + c3 E",
                lo=WEIGHT_RANGES["c1"][0], hi=WEIGHT_RANGES["c1"][1], lo_open=WEIGHT_RANGES["c1"][2], dynamic=True),
    P.ParamSpec("c2", float(MissionPlanner.c2), "weight of DR; > 0 stops before back-tracking that costs more DR than "
                "it gains CR", lo=WEIGHT_RANGES["c2"][0], hi=WEIGHT_RANGES["c2"][1], dynamic=True),
    P.ParamSpec("c3", float(MissionPlanner.c3), "weight of compliance E", lo=WEIGHT_RANGES["c3"][0],
                hi=WEIGHT_RANGES["c3"][1], dynamic=True),
    P.ParamSpec("dr_budget", -1.0, "grounded / mission: the highest CR whose mission DR stays within this fraction "
                "(0.015 = 1.5 %)", hi=1.0, dynamic=True, constraints="negative = off"),
    P.ParamSpec("search_nodes", 0, "grounded / mission: the fixed search effort of a plan in kernel nodes (the same "
                "inputs give the same plans, as the rosbag regression needs); 0 = the planner's default fixed "
                "effort (also fixed; only a time_budget_s, not a node parameter, makes plans depend on the load)",
                lo=0, hi=10**9, dynamic=True),
    P.ParamSpec("search_threads", 0, "grounded / mission on large fields (600+ free cells): a cold plan runs this many "
                "searches at once, one a thread, and keeps the shortest walk; 0 = 2 where the node may use 2 cores; "
                "1 where the cores are busy", lo=0, hi=64),
    P.ParamSpec("instruction", "", "instruction in force at start (operators publish on instruction)"),
    P.ParamSpec("model_dir", "", "planner llm: the model directory, loaded once at node start"),
    # 8, not LLMPlanner's 1: best of 8 walks is 1.07 x the proved minimum instead of 1.13 x, 0.74 s instead of 0.26 s
    P.ParamSpec("llm_samples", 8, "planner llm, egocentric models: best of N walks decoded in one batch (greedy + "
                "sampled, the shortest complete one kept); 1 = the single greedy answer", lo=1, hi=64, dynamic=True),
    P.ParamSpec("instruction_min_interval_s", 0.1, "a flood of instructions is coalesced: at most one parsed and "
                "planned per interval, the latest wins", lo=0.0, hi=60.0),
    P.ParamSpec("background_planning", "auto", "auto: slow planners (llm, mcts) plan on a worker thread, so inputs "
                "and /diagnostics keep flowing; on / off: always / never", choices=("auto", "on", "off")),
    # .get: a reader parameter new in the core still declares (test_parameters_docs asks for its help text)
    *(P.ParamSpec(name, default, READER_HELP.get(name, "instruction reader (skypilot.instruction.reader_factory)"),
                  choices=_READER_CHOICES.get(name, ()))
      for name, default in READER_PARAMETERS.items()),
    *P.LIMIT_SPECS,
    # who may publish each input, instructions only operators (skypilot_common.sources, docs/deployment.md)
    *source_specs({"coverage_map": ["coverage_mapper"], "pose": ["radar_localizer"]}, operators=True),
)


def hard_no_fly(flat: list[int]) -> frozenset[tuple[int, int]]:
    """The cells of ``no_fly_cells`` (flat x, y pairs; the pair (-1, -1) is none)."""
    if len(flat) % 2:
        raise RefusedInputError(f"no_fly_cells needs x, y pairs; got {len(flat)} numbers")
    cells = (check_cell("no_fly_cells", (flat[i], flat[i + 1])) for i in range(0, len(flat), 2))
    return frozenset(c for c in cells if c != (-1, -1))


def planner_params(values: dict[str, Any]) -> dict[str, Any]:
    """The planner's parameters from the node's. The node declares every planner's parameters
    whatever the backend (with descriptors, so none is misspelt); each goes to the planners that
    take it (``planner_parameters``: lawnmower takes none), and ``make_planner`` refuses any
    other, never drops it."""
    every: dict[str, Any] = {"c1": values["c1"], "c2": values["c2"], "c3": values["c3"]}
    if values["dr_budget"] >= 0:  # off by default; the planner refuses a budget outside [0, 1]
        every["dr_budget"] = float(values["dr_budget"])
    if values["search_nodes"]:
        every["search_nodes"] = int(values["search_nodes"])
    if values["search_threads"]:
        every["search_threads"] = int(values["search_threads"])
    if values["model_dir"]:
        every["model"] = str(values["model_dir"])  # planner llm: loaded once, here at start
        every["samples"] = int(values["llm_samples"])
    takes = planner_parameters(values["planner"])
    return {k: v for k, v in every.items() if k in takes}


def plans_in_background(mode: str, planner: str) -> bool:
    """Whether plans are computed on the worker thread (background_planning, the planner)."""
    if mode not in ("auto", "on", "off"):
        raise RefusedInputError(f"background_planning must be auto, on or off, not {mode!r}")
    return mode == "on" or (mode == "auto" and planner in SLOW_PLANNERS)



def instruction_reader(values: dict[str, Any], say_error: Callable[[str], object]) -> InstructionReader | None:
    """The LLM instruction reader from the node's values, or None (the rule parser). A bad mode
    or parameter stops the node at start (RefusedInputError); a backend that cannot be built (a
    missing or corrupt model) leaves the node on the rule parser, said loudly (``say_error``,
    and ReaderHealth on /diagnostics). Not a stop: the rules are the reading rules_then_llm
    keeps, the model only reads what they refuse softly, so without it those stay refused,
    which flies nothing (docs/instruction_reader.md, session 20)."""
    try:
        reader = reader_from_parameters({k: values[k] for k in READER_PARAMETERS})
    except UnavailableError as exc:  # LLMError, ReaderModelError: the server or the local model is missing
        say_error(f"instruction_parser {values['instruction_parser']} unavailable ({exc}); "
                  "reading instructions with the rule parser")
        return None
    return None if reader.mode == "rules" else reader


class ReaderHealth:
    """The reader in use, on /diagnostics (``instruction_reader``, a Health check): the
    configured mode, or ERROR with the reason while a model reader that could not be built
    leaves the rules reading (until the node restarts with the model)."""

    def __init__(self, mode: str, log_error: Callable[[str], object]) -> None:
        self.mode, self.fault = mode, ""
        self._log_error = log_error

    def unavailable(self, message: str) -> None:
        self.fault = message
        self._log_error(message)

    def check(self) -> tuple[bytes | None, str, dict[str, object]]:
        if self.fault:
            return ERROR, self.fault, {"instruction_reader": "rules (fallback)"}
        return None, "", {"instruction_reader": self.mode}


def new_session(values: dict[str, Any], say_error: Callable[[str], object]) -> PlanningSession:
    """The node's planning session from its parameter values: the planner and its parameters,
    the hard no-fly cells, the limits, the instruction reader (``instruction_reader``)."""
    return PlanningSession(values["planner"], planner_params=planner_params(values),
                           hard_no_fly=hard_no_fly(list(values["no_fly_cells"])), limits=P.limits_from(values),
                           instruction_reader=instruction_reader(values, say_error),
                           edge_margin_m=values["edge_margin_m"])
