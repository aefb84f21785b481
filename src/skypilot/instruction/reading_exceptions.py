"""What an exception's skip becomes once the whole instruction is read (session 20, R2).

"Search everything carefully except row 0" reads as the task over the field without row 0 and a skip
of row 0 (``parser._add_directive``). Two things said later change that skip:

* the operator gives the exception a task of its own ("..., which only needs a normal pass"): the
  skip was the reader's, not the operator's, so it yields to the task that names exactly its cells
  (it was a contradiction, skip against the pass). A skip the operator said ("skip row 3 and search
  row 3 quickly") is no exception's and stays a contradiction; an avoid of the exception wins anyway.
* an obstacle is said of the exception ("..., where the pylons are"): a skip may be flown over, so
  the exception is avoided, as "skip row 3, it has wires" always was (``parser._read_task``).
"""

from __future__ import annotations

from skypilot.instruction.lexicon import It
from skypilot.instruction.reading_state import _Reading
from skypilot.instruction.regions import Item
from skypilot.mission import Directive, DirectiveKind
from skypilot.regions import Region

_TASKS = (DirectiveKind.COVER, DirectiveKind.FOCUS, DirectiveKind.RAPID)


def _is_exception_skip(resolved: list[Directive], i: int) -> bool:
    """``resolved[i]`` is the skip a task's "except X" made: it follows its task directly, with the task's
    own words as its source and none of the task's cells (the task's region is the rest without X)."""
    d = resolved[i]
    if d.kind is not DirectiveKind.SKIP or i == 0:
        return False
    task = resolved[i - 1]
    return task.kind in (DirectiveKind.COVER, DirectiveKind.FOCUS) and task.source == d.source and not (
        task.cells & d.cells)


def settle_exceptions(r: _Reading, resolved: list[Directive], items: list[Item]) -> None:
    """Each exception's skip in ``resolved`` (in place): dropped where a task said after it names exactly its
    cells, made an avoid where an obstacle word is said of it (``r.obstacle_after``)."""
    for i in range(len(resolved) - 1, -1, -1):
        if not _is_exception_skip(resolved, i):
            continue
        d = resolved[i]
        obstacle = next((r.obstacle_after[x.start] for x in items if x.kind is It.REGION
                         and isinstance(x.value, Region) and x.value.cells == d.cells and x.start in r.obstacle_after),
                        None)
        if obstacle is not None:
            resolved[i] = Directive(DirectiveKind.AVOID, d.region, d.order, d.focus_factor, d.source)
            r.notes.append(f"'{d.source}': '{obstacle}' is said of the exception, read as avoid")
        elif any(t.kind in _TASKS and t.cells == d.cells for t in resolved[i + 1:]):
            del resolved[i]
            r.notes.append(f"'{d.source}': the exception is given its own task after it")
