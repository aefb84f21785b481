"""Areas the operator names in the instruction itself: "Zone 4 is the north-east quadrant. Avoid
zone 4.", "Sector B: columns 5 to 9. Search sector B carefully.", "area C = rows 1-3".

A name is a noun of an area ("zone", "sector", "area", "plot", "paddock", "block" ...) and a label
(a number, one capital letter, a roman numeral or a radio letter word: "Zone 4", "sector B", "plot
Alpha"). Its definition is the name, "is" / "are" / "=" / ":" / "means" / "covers", then a region
the region reader reads; each later mention of the name is replaced by that region's words (a note
says so) and the definition's own "<name> is" is folded away, leaving the region where it was said.
Only a name defined once, by a region read whole, is replaced: a name with no definition here (a
zone of some other map) or two definitions stays as it was, and the reader refuses it as before."""

from __future__ import annotations

from dataclasses import replace

from skypilot.instruction.regions import _RegionReader
from skypilot.instruction.tokens import Token
from skypilot.regions import Region, RegionError

_AREA_NOUNS = {"zone", "sector", "area", "plot", "paddock", "parcel", "block", "section", "patch", "box", "field"}
_DEFINE = {"is", "are", "=", ":", "means", "covers", "spans"}
_RADIO = {"alpha", "bravo", "charlie", "delta", "echo", "foxtrot", "golf", "hotel", "india", "juliet", "kilo", "lima"}
_ROMAN = {"i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix", "x"}


def fold_named_areas(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """``toks`` with each area the instruction names and defines replaced by its region's tokens."""
    defs: dict[str, list[tuple[int, int, int]]] = {}  # label -> [(name start, region start, region end)]
    for i in range(len(toks) - 2):
        label = _label(clean, toks, i)
        if label and toks[i + 2].text in _DEFINE and (i == 0 or toks[i - 1].text in (".", ";", "\n", ",", "the", ":")):
            span = _region_span(toks, i + 3, width, height)
            if span is not None:
                defs.setdefault(label, []).append((i, i + 3, span))
    defined = {k: v[0] for k, v in defs.items() if len(v) == 1}
    if not defined:
        return toks, []
    out: list[Token] = []
    notes: list[str] = []
    i = 0
    while i < len(toks):
        label = _label(clean, toks, i)
        d = defined.get(label) if label else None
        if d is not None and i == d[0]:
            notes.append(f"'{clean[toks[i].start:toks[i + 2].end]}' read as a name for the region after it")
            i += 3  # "Zone 4 is": the region said next stays where it was said
            continue
        if d is not None and i > d[0]:
            words = toks[d[1]:d[2]]
            notes.append(f"'{clean[toks[i].start:toks[i + 1].end]}' read as "
                         f"'{clean[words[0].start:words[-1].end]}', as the instruction names it")
            out += [replace(w, start=toks[i].start, end=toks[i + 1].end) for w in words]
            i += 2
            continue
        out.append(toks[i])
        i += 1
    return out, notes


def _label(clean: str, toks: list[Token], i: int) -> str:
    """The name "<area noun> <label>" at ``i`` ("zone 4", "sector b"), or ""."""
    if i + 1 >= len(toks) or toks[i].text not in _AREA_NOUNS:
        return ""
    lab = toks[i + 1]
    said = clean[lab.start:lab.end]
    ok = lab.is_num or (len(said) == 1 and said.isupper()) or lab.text in _RADIO or (lab.text in _ROMAN and said.isupper())
    return f"{toks[i].text} {lab.text}" if ok else ""


def _region_span(toks: list[Token], k: int, width: int, height: int) -> int | None:
    """The end of the region read whole at ``k`` (to a clause's end), or None."""
    try:
        found = _RegionReader(toks, width, height).read(k)
    except RegionError:
        return None
    if found is None or not isinstance(found[0], Region):
        return None
    end = found[1]
    return end if end >= len(toks) or toks[end].text in (".", ";", ",", "!", "?", "\n", ":") else None
