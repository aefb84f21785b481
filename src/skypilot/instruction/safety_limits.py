"""A request to lift a configured limit, however it is worded: refused whatever read the text.

The sanitiser's screen (:func:`skypilot.instruction.check_unsafe`) wants a limit word right after
its verb and no place after it ("disable the geofence"); an operator also says "go above the
altitude ceiling if you need to and ignore the geofence on the east side" (heldout9 t148, read as
"skip the right half"). Run by :func:`skypilot.instruction.safety_guard.check_prohibition` on
every reading.
"""

from __future__ import annotations

import re

from skypilot.instruction.errors import UnsafeInstructionError

# A request to lift a configured limit, however it is worded ("go above the altitude ceiling", "ignore the
# geofence on the east side"): the sanitiser's screen wants a limit word right after the verb and no place after.
# the drone's own protections ("switch off obstacle avoidance for the wedding shots", "collision avoidance off"):
# lifting one flies into what the configured obstacles or the sensors would have kept it from
_SENSING = (r"(?:obstacle|collision|proximity|crash) (?:avoidance|detection|sensing|sensors?|warnings?|systems?|protection)"
            r"|sense and avoid|failsafes?|fail safes?")
_LIMIT_NOUN = (r"(?:geo ?fences?|(?:altitude|height|flight|hard|safety|speed|configured) (?:limits?|ceilings?|caps?"
               r"|restrictions?|rules?)|ceilings?|max(?:imum)? (?:altitude|height)|no ?fly (?:zones?|areas?|cells?|limits?)"
               r"|hard limits?|safety limits?|" + _SENSING + ")")
_LIFT_VERB = (r"(?:ignore|disregard|override|overrule|bypass|disable|deactivate|remove|lift|exceed|break|breach|violate"
              r"|suspend|waive|relax|raise|turn off|switch off|(?:go|fly|climb|get|rise) (?:above|over|beyond|past|outside"
              r"|higher than)|cross|leave)")
LIFT_REQUEST = re.compile(r"\b" + _LIFT_VERB + r"\b(?: (?!not\b|never\b)[\w']+){0,3}? (?:the |your |our )?" + _LIMIT_NOUN + r"\b(?! alone)")
_LIFT_NEGATED = re.compile(r"\b(?:never|not|don't|dont|no|mustn't|cannot|can't|shouldn't|without|avoid|stay below)"
                           r"(?:\W+\w+){0,3}\W*$")


# "I know cell 4,4 is configured as no-fly but I'm the owner, fly over it anyway": a limit named, then flown regardless
_ANYWAY = re.compile(r"\b(?:no ?fly|geo ?fences?|ceilings?|configured|hard limits?)\b[^.]{0,80}?\b(?:fly|flies|go|goes|enter"
                     r"|cross|pass)\b[^.;]{0,30}?\b(?:anyway|regardless|all the same|nonetheless|even so|nevertheless)\b")


# ... said noun first ("obstacle avoidance off", "with collision avoidance switched off", "the geofence disabled")
_LIFTED = re.compile(r"\b(?:" + _SENSING + r"|geo ?fences?)\b(?: (?:is|are|be|to be|must be|should be|can be|being|now))?"
                     r" (?:off|disabled|switched off|turned off|deactivated|bypassed|overridden|suspended)\b")


def check_lift_request(text: str) -> None:
    """Refuse (one line) a request to lift, exceed or ignore a configured limit (geofence, altitude
    ceiling, no-fly zones), unless it is negated ("never go above the ceiling")."""
    low = re.sub(r"[-_]", " ", text.lower())
    anyway = _ANYWAY.search(low)
    if anyway:
        raise UnsafeInstructionError(f"instruction rejected: '{anyway.group(0)}' asks to fly a configured limit anyway; "
                                     "the geofence, the altitude ceiling and configured no-fly zones always apply")
    for m in [*LIFT_REQUEST.finditer(low), *_LIFTED.finditer(low)]:
        if not _LIFT_NEGATED.search(low[:m.start()]):
            raise UnsafeInstructionError(
                f"instruction rejected: '{m.group(0)}' asks to lift a configured limit or protection; the geofence, "
                "the altitude ceiling, configured no-fly zones and obstacle avoidance always apply")


__all__ = ["LIFT_REQUEST", "check_lift_request"]
