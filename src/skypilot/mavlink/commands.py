"""COMMAND_LONG with COMMAND_ACK matching (MAVLink command protocol).

An ACK matches when its ``command`` equals ours (and it is addressed to us or to everyone).
No ACK within ``timeout_s``: re-send with ``confirmation`` + 1, up to ``retries`` times.
``IN_PROGRESS`` means "still working": stop re-sending and wait ``in_progress_timeout_s`` more
for the final result. Every outcome carries what the autopilot said meanwhile, because PX4
explains a refusal only there: its STATUSTEXTs joined from their chunks and its EVENTs decoded
(``autopilot_reports``). PX4 may send them just after the ACK, so a refusal waits up to
``explain_wait_s`` more for them.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from dataclasses import dataclass, field

from skypilot.errors import RefusedInputError

from ..validation import check_int, check_number
from .autopilot_reports import AutopilotReports, Report, explain
from .events_wire import RequestEvent
from .link import MavLink
from .px4 import (
    MAV_CMD_COMPONENT_ARM_DISARM,
    MAV_CMD_DO_SET_MODE,
    MAV_RESULT_ACCEPTED,
    MAV_RESULT_IN_PROGRESS,
    px4_mode,
    result_name,
)

log = logging.getLogger("skypilot.mavlink.commands")

EVENT_HISTORY = 20  # events asked for again after a refused arm (PX4 keeps a short buffer)


@dataclass(frozen=True)
class CommandResult:
    command: int
    result: int           # MAV_RESULT, or -1 when no ACK came
    attempts: int
    status_text: tuple[str, ...] = ()
    progress: int = 0

    @property
    def ok(self) -> bool:
        return self.result == MAV_RESULT_ACCEPTED

    @property
    def result_name(self) -> str:
        return result_name(self.result)

    def describe(self) -> str:
        text = f"command {self.command}: {self.result_name} after {self.attempts} attempt(s)"
        if self.status_text:
            text += ": " + " | ".join(self.status_text)
        return text


@dataclass
class CommandTimeouts:
    timeout_s: float = 1.5
    retries: int = 3
    in_progress_timeout_s: float = 5.0
    explain_wait_s: float = 0.3   # after a refusal, how long to wait for PX4's reasons

    def validate(self) -> None:
        check_number("command_timeout_s", self.timeout_s, 0.0, 60.0, lo_open=True)
        check_int("command_retries", self.retries, 0, 100)
        check_number("command_in_progress_timeout_s", self.in_progress_timeout_s, 0.0, 600.0,
                     lo_open=True)
        check_number("command_explain_wait_s", self.explain_wait_s, 0.0, 10.0)


@dataclass
class CommandClient:
    link: MavLink
    timeouts: CommandTimeouts = field(default_factory=CommandTimeouts)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    # the PX4 mode (``AUTO.LOITER``) of the last set_mode PX4 accepted: what the caller last asked
    # for, against which a late HEARTBEAT's mode can be told apart from PX4's own choice
    mode_accepted: str = field(default="", init=False)

    def __post_init__(self) -> None:
        self.timeouts.validate()

    def command_long(self, command: int, params: tuple[float, ...] = ()) -> CommandResult:
        p = list(params) + [0.0] * (7 - len(params))
        if len(p) != 7:
            raise RefusedInputError("COMMAND_LONG has 7 params")
        # one command in flight at a time: ACKs carry only the command id, not a sequence
        with self._lock, self.link.subscribe({"COMMAND_ACK", *AutopilotReports.TYPES}) as sub:
            reports = AutopilotReports()
            said: list[Report] = []
            attempts = 0
            while attempts <= self.timeouts.retries and self.link.running:
                self.link.send(self.link.mav.command_long_encode(
                    self.link.target_system, self.link.target_component, command,
                    attempts, *p))  # confirmation = 0 first, +1 on every re-send
                attempts += 1
                deadline = time.monotonic() + self.timeouts.timeout_s
                while (remaining := deadline - time.monotonic()) > 0:
                    msg = sub.get(remaining)
                    if msg is None:
                        continue
                    if msg.get_type() != "COMMAND_ACK":
                        said += reports.feed(msg)
                        continue
                    if msg.command != command:
                        continue
                    if msg.result == MAV_RESULT_IN_PROGRESS:
                        # still working: no re-send, give it longer
                        deadline = time.monotonic() + self.timeouts.in_progress_timeout_s
                        log.info("command %d in progress (%d%%)", command, msg.progress)
                        continue
                    if msg.result != MAV_RESULT_ACCEPTED:
                        said += self._reasons(sub, reports, command)
                    res = CommandResult(command, msg.result, attempts, explain(said), msg.progress)
                    (log.info if res.ok else log.warning)("%s", res.describe())
                    return res
            res = CommandResult(command, -1, attempts, explain(said + reports.flush(math.inf)))
            log.warning("%s", res.describe())
            return res

    def _reasons(self, sub, reports: AutopilotReports, command: int) -> list[Report]:
        """PX4's texts and events that follow a refusal (its streams run after the ACK); for a
        refused arm also the failing checks of PX4's last arming check report."""
        said: list[Report] = []
        deadline = time.monotonic() + self.timeouts.explain_wait_s
        while (remaining := deadline - time.monotonic()) > 0:
            msg = sub.get(remaining)
            if msg is not None and msg.get_type() != "COMMAND_ACK":
                said += reports.feed(msg)
        said += reports.flush(math.inf)
        if command == MAV_CMD_COMPONENT_ARM_DISARM:
            said += self._failing_checks()
        return said

    def _failing_checks(self) -> list[Report]:
        """The checks of PX4's last arming check report that block arming in the current mode.
        PX4 sends that report at boot and when the checks change, so a client that came later
        asks PX4 for the events it missed (REQUEST_EVENT, the last ``EVENT_HISTORY``)."""
        link, mode = self.link, self.link.autopilot_mode
        blocking = link.reports.blocking(mode)
        last = link.reports.last_sequence
        if not blocking and last is not None:
            first = (last - EVENT_HISTORY) % 65536
            link.send(RequestEvent(link.target_system, link.target_component, first, last))
            deadline = time.monotonic() + self.timeouts.explain_wait_s + 0.5
            while not blocking and time.monotonic() < deadline:
                time.sleep(0.02)
                blocking = link.reports.blocking(mode)
        return [Report("event", 3, f"{text} ({mode})" if mode else text) for text in blocking]

    # --- the commands a PX4 user expects ---
    def set_mode(self, name: str) -> CommandResult:
        mode = px4_mode(name)
        res = self.command_long(MAV_CMD_DO_SET_MODE, mode.set_mode_params())
        if res.ok:
            self.mode_accepted = mode.name
        return res

    def arm(self, arm: bool = True) -> CommandResult:
        # param2 = 0: never the 21196 force magic; PX4's pre-arm checks stand
        return self.command_long(MAV_CMD_COMPONENT_ARM_DISARM, (1.0 if arm else 0.0, 0.0))

    def takeoff(self, altitude_amsl_m: float) -> CommandResult:
        from .px4 import MAV_CMD_NAV_TAKEOFF
        # PX4 reads param7 as AMSL altitude; params 5/6 NaN = here
        return self.command_long(MAV_CMD_NAV_TAKEOFF, (0.0, 0.0, 0.0, math.nan, math.nan,
                                                       math.nan, altitude_amsl_m))

    def request_message(self, message_id: int) -> CommandResult:
        from .px4 import MAV_CMD_REQUEST_MESSAGE
        return self.command_long(MAV_CMD_REQUEST_MESSAGE, (float(message_id),))
