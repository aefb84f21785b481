"""Ranges beside a line said before: "The hedge runs along x = 12; everything east of it ...",
"the road is row 4, stay north of it", "the ferry lane (columns 9 to 11) ... east of the lane".

The line is the place said last before the range ("it", "that", "this") or a thing named again
by the noun it was said with ("the lane" after "the ferry lane runs along columns 9 to 11"). It
must be whole rows or whole columns of the range's axis; the range starts beyond it ("east of
columns 9 to 11" is x > 11), the line itself excluded as in "east of x = 11". A place that is no
band of lines, a direction of the other axis, or a thing that stands up into the flight level
said before (a wire, a mast: the line itself may be the hazard) leaves the words to the other
readers, which refuse them as before.

The range read is an :class:`AnchoredRegion`: the parser drops the line's own mention (a place
named with no action) as the range's anchor, not a place left without a task; so are blocks
placed by a place said before them (:meth:`_AnchorForms.placed_on`)."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.region_base import _ReaderBase
from skypilot.instruction.region_cuts import _lines_axis
from skypilot.instruction.region_words import _AXIS_WORDS, _RELATIVE, AnchoredRegion, anchored
from skypilot.regions import Region, RegionError

__all__ = ["AnchoredRegion", "_AnchorForms"]

_POINTERS = {"it", "that", "this", "them"}
# things that stand up into the flight level or carry current, and words of height ("a tall hedge"): a line
# said with one is never only a landmark
_STANDING = {"wire", "wires", "cable", "cables", "power", "powerline", "powerlines", "mast", "masts", "pylon", "pylons",
             "antenna", "antennas", "aerial", "aerials", "tower", "towers", "crane", "cranes", "turbine", "turbines",
             "chimney", "chimneys", "pole", "poles", "overhead", "zipline", "kite", "kites", "tall", "high", "towering"}
_NOT_THINGS = set(_AXIS_WORDS) | set(_RELATIVE) | {"field", "map", "grid", "centre", "center", "middle", "rest", "whole",
                                                  "half", "quadrant", "edge", "border", "boundary", "corner", "line"}


class _AnchorForms(_ReaderBase):
    """A relative range whose line is a place said before."""

    def standing_before(self, j: int) -> bool:
        """Whether a thing that stands up into the flight level is named before token ``j``."""
        return any(self.tok(i) in _STANDING for i in range(j))

    def placed_on(self, region: Region, place: Region, j: int) -> Region:
        """``region`` (read at ``j``) placed by ``place``, said before it ("the 3x3 block centred on
        it", "the 4 by 4 block in that corner"): anchored there, so the place's own mention is no
        place left without a task; never where a standing thing was named (it may be the place)."""
        return region if self.standing_before(j) else anchored(region, place.cells, region.name)

    def _beside_said_line(self, j: int, k: int) -> tuple[Region, int] | None:
        """The range "<side word at j> of <it / the noun at k>" beside the line said before, or None.
        "past there" is never read: past the line on which side ("keep south of row 15, ... not past
        there" is north of it, "don't fly east of column 34 ... past there" east)."""
        t = self.tok
        want, op = _RELATIVE[t(j)]
        if not want or self.looking_back or t(j) in ("under", "beneath"):
            return None  # "beyond it": which way is not said; "under the panels": beneath a thing, no side of it
        noun = t(k + 1) if t(k) == "the" else ""
        if t(k) in _POINTERS:
            end = k + 1
        elif noun.isalpha() and noun not in _NOT_THINGS and any(t(i) == noun for i in range(k)):
            end = k + 2  # "the lane", the noun said with its line before
        else:
            return None
        said = self.places_before(j, strict=True)
        line = said[-1] if said else None
        if line is None or _lines_axis(line, self.w, self.h) != want:
            return None
        if self.standing_before(j):  # "the power line runs along x = 12; east of it ...": the line may be the hazard
            raise RegionError(f"'{t(j)} of {t(k)}': {line.name} is said with a thing that stands up or a height; "
                              f"say what to do there too, e.g. 'avoid {line.name} and everything {t(j)} of it'")
        vals = {c[0] if want == "x" else c[1] for c in line.cells}
        bound = max(vals) if op == ">" else min(vals)
        try:
            ranged = R.beyond(want, op, bound, self.w, self.h)
        except RegionError:
            return None  # nothing lies beyond it: not this form ("... below the south half")
        return anchored(ranged, line.cells, f"{ranged.name} ({t(j)} of {line.name})"), end
