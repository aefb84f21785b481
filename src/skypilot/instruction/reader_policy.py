"""When the model reads too, and how its reading meets the rules' (the ``rules_then_llm`` policy):
:data:`FORBIDS` (a text the model alone never reads), :data:`MODEL_REFUSALS` (the rules' refusals the
built-in model reads), :func:`model_reasons` (a reading the model reads too) and :func:`reconcile`
(the two readings merged: every cell either avoids is avoided). Used by
:class:`~skypilot.instruction.llm_parser.InstructionReader`; measured in docs/instruction_reader.md."""

from __future__ import annotations

import re
from dataclasses import replace

from skypilot import regions as R
from skypilot.instruction import ContradictionError
from skypilot.instruction.echo import said_back
from skypilot.instruction.safety_guard import PROHIBITION
from skypilot.mission import Directive, DirectiveKind, MissionSpec, MissionSpecError

# Any wording that may forbid a place (wider than PROHIBITION: plain "avoid", negations; "n't" has no
# word boundary before it: "don't" never matched "\bn't", so "... Don't overfly them" reached the model alone).
FORBIDS = re.compile(PROHIBITION.pattern + r"|\bavoid\w*|\bnot\b|n['\u2019]t\b|\bno\b|\bnothing\b|\bneither\b"
                     r"|\bnor\b|\bban\w*|\bbar\b", re.IGNORECASE)


# The soft refusals the built-in model reads: the rules' "which row / column / quadrant / corner?"
# (a region word whose number or side they could not read), by refusal reason on the fix split (dev,
# heldout .. heldout18: docs/instruction_reader.md, session 20 (D1)): there the model read 5 of 13
# exactly (+4 over the rules, 1 missed refusal); on every other soft reason it gained nothing or lost:
# a place off the field 0 of 40 and 5 read that had to be refused, "could not understand" -1 and 4,
# a place with unread words and no action +1 for 10 wrong readings, "avoid what?" 0 for 4 wrong. Session 21 (M1),
# with model_checks on the solo readings: fix split (dev, heldout .. heldout20) 6 exact, 2 wrong, 0 missed; validation
# (heldout21 + 22) all 6 refused, as by the rules; no other reason right clearly more often than wrong.
MODEL_REFUSALS = re.compile(r"^(?:which |how wide )")


def model_reasons(text: str, spec: MissionSpec | None) -> list[str]:
    """Why the model should read ``text`` after the rules read it as ``spec`` (None: refused):
    the rules refused it or left words unread. A hazard the rules read whole is not a reason:
    asking the model too only added its wrong avoids (dev set: 91.6 % exact with, see
    docs/instruction_reader.md); :func:`check_prohibition` guards every reading."""
    if spec is None:
        return ["the rules refused it"]
    if spec.unparsed:
        return [f"the rules left {len(spec.unparsed)} span(s) unread"]
    return []


def reconcile(base: MissionSpec, other: MissionSpec, names: tuple[str, str] = ("model", "rules")) -> MissionSpec:
    """``base``'s reading, with every cell ``other``'s reading avoids avoided too (where the two
    disagree on whether a cell is avoided, it is avoided); other disagreements are noted with
    both readings (``names``: what to call them). A merged spec that contradicts itself is
    refused, both readings named."""
    extra = other.avoid_cells() - base.avoid_cells()
    notes = list(base.notes)
    out = base
    b, o = names
    if extra:
        region = R.cells_region(extra, base.width, base.height, name=f"cells the {o} reading avoids")
        out = replace(base, directives=(*base.directives, Directive(DirectiveKind.AVOID, region, source=o)))
        notes.append(f"{len(extra)} cell(s) avoided by the {o} reading are avoided too")
    if other.effective_kinds() != base.effective_kinds():
        notes.append(f"readings differ: {o}: " + said_back(other) + f" | {b}: " + said_back(base))
    try:
        return replace(out, notes=tuple(notes)).validate()
    except MissionSpecError as exc:
        raise ContradictionError(f"the two readings cannot both hold ({exc}): {o}: {said_back(other)} | "
                                 f"{b}: {said_back(base)}") from None


__all__ = ["FORBIDS", "MODEL_REFUSALS", "model_reasons", "reconcile"]
