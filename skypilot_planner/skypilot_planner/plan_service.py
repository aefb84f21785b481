"""The planner node's ``plan`` service (skypilot_msgs/PlanPath): a request is a command (its
instruction and its plan become the ones in force and the plan is published) unless ``dry_run``
makes it a query; ``timeout_s`` abandons a slow plan; ``error_code`` names why there is no
plan (skypilot.session.PlanCode).

Functions of the node (``PlannerNode``, planner_node.py), which owns the lock, the session, the
runner and the ReadWorker; the service's own callback group runs them beside the node's input
callbacks, so each step takes the node's lock itself and never holds it while a model reads or a
plan is waited for."""

from __future__ import annotations

from concurrent.futures import CancelledError
from typing import TYPE_CHECKING, Any

from skypilot_msgs.srv import PlanPath

from skypilot.errors import SkypilotError
from skypilot.plan_runner import PlanOrder
from skypilot.session import PlanCode, code_of, parse_mission, spec_document
from skypilot_planner.plan_worker import wait_for, wait_for_plan

if TYPE_CHECKING:
    from skypilot_planner.planner_node import PlannerNode

SHUTTING_DOWN = "the planner is shutting down"


def answer(node: PlannerNode, request: PlanPath.Request, response: PlanPath.Response) -> PlanPath.Response:
    """The service callback: never raises (a refusal or a fault is answered)."""
    try:
        return _answer(node, request, response)
    except SkypilotError as exc:  # refused (a horizon, the instruction): the request's fault
        return respond(response, False, code_of(exc), exc.one_line())
    except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, answered UNKNOWN
        return respond(response, False, PlanCode.UNKNOWN, node._fault(exc, "plan_requests"))


def _answer(node: PlannerNode, request: PlanPath.Request, response: PlanPath.Response) -> PlanPath.Response:
    """Read the request's instruction (adopted, or for this query alone), then plan through
    the runner, waiting at most ``timeout_s``."""
    reading = None
    if request.instruction:
        refused, reading = request_instruction(node, request.instruction, adopt=not request.dry_run)
        if refused is not None:
            code = (PlanCode.UNAVAILABLE if refused == SHUTTING_DOWN else
                    PlanCode.NO_MAP if node.session.grid is None else PlanCode.INVALID_REQUEST)
            return respond(response, False, code, f"instruction refused: {refused}")
    order = PlanOrder(int(request.horizon) or node.horizon, "plan request", adopt=not request.dry_run,
                      reading=reading)
    ticket = node.runner.submit(order)
    result = wait_for_plan(node.runner, ticket, float(request.timeout_s), node._stopping.is_set)
    if result is None and node._stopping.is_set():
        return respond(response, False, PlanCode.UNAVAILABLE, SHUTTING_DOWN)
    if result is None:
        return respond(response, False, PlanCode.TIMEOUT,
                       f"no plan within timeout_s {request.timeout_s:g} s: abandoned (nothing adopted or published)")
    respond(response, result.success, result.code, result.message)
    if result.success:
        response.plan = node.to_msg(result)  # this request's plan (a later replan may be out already)
    return response


def request_instruction(node: PlannerNode, text: str, adopt: bool) -> tuple[str | None, Any]:
    """A plan request's instruction, read (on the ReadWorker with a model reader) and
    adopted, or for a query returned as (text, spec, JSON). Returns (why refused, reading)."""
    with node._lock:
        on_worker = node._on_worker(text)
    if on_worker and node.reading is not None:
        try:
            spec, grid = wait_for(node.reading.submit(text), node._stopping.is_set)
        except CancelledError:
            return SHUTTING_DOWN, None
        except SkypilotError as exc:
            node._rejected("instructions", f"instruction refused: {exc}")
            return str(exc), None
    else:
        with node._lock:
            grid = node.session.grid
            if adopt:
                return node.adopt_instruction(text), None
            if grid is None:
                return "no map yet: an instruction names places on the map", None
            try:
                spec = parse_mission(text, grid, node.session.hard_no_fly, node.session.instruction_reader)
            except SkypilotError as exc:
                return str(exc), None
    if not adopt:
        return None, (text, spec, spec_document(spec))
    with node._lock:
        return node._adopt_spec(text, spec, grid), None


def respond(response: PlanPath.Response, success: bool, code: PlanCode, message: str) -> PlanPath.Response:
    response.success, response.error_code, response.message = success, int(code), message
    return response
