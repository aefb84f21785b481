"""Stages 4c-6: tokens -> items -> phrases (cues attach to regions, lists, ordering), and the
directive kind of each phrase; plus the small passes the entry point chains."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from skypilot.instruction.errors import ContradictionError, InstructionError
from skypilot.instruction.lexicon import _FILLER, _LEX, VOCABULARY, Cat, It, correct_word
from skypilot.instruction.regions import Item, Special, _num, _RegionReader
from skypilot.instruction.tokens import _WORD_SPLITS, Token
from skypilot.mission import DirectiveKind
from skypilot.regions import Region, RegionError

_SEPARATORS = {".", ";", "!", "?", "\n"}
_CONFIGURED_WORDS = {("no", "fly", "zone"), ("no", "fly", "zones"), ("no", "fly", "area"),
                     ("no", "fly", "areas"), ("geofence",), ("geo", "fence"), ("restricted", "area"),
                     ("restricted", "areas"), ("restricted", "zone"), ("restricted", "zones"),
                     ("no", "go", "zone"), ("no", "go", "zones")}


def _lex(toks: list[Token], width: int, height: int, text: str = "") -> list[Item]:
    reader = _RegionReader(toks, width, height)
    items: list[Item] = []
    i, n = 0, len(toks)
    while i < n:
        t = toks[i].text
        if t == "?" and _avoid_cue_at(toks, i + 1):
            i += 1  # "the southern half? no-go": the question names what the prohibition is about
            continue
        if t in _SEPARATORS:
            items.append(Item(It.SEP, t, i, i + 1))
            i += 1
            continue
        if t == ",":
            items.append(Item(It.CONN, ",", i, i + 1))
            i += 1
            continue
        if t in (":", '"', "'", "(", ")", "-", "[", "]", "=") and not reader.cell(i):
            i += 1  # punctuation with no meaning of its own
            continue
        # "the no-fly zone" with nothing after it names the configured zones
        configured = None
        if t in ("the", "any", "all", "our", "configured", "existing", "known"):
            for p in sorted(_CONFIGURED_WORDS, key=len, reverse=True):
                if tuple(x.text for x in toks[i + 1:i + 1 + len(p)]) == p:
                    after = toks[i + 1 + len(p)].text if i + 1 + len(p) < n else ""
                    if after not in ("at", "in", "on", ":", "(", "[", "covering", "around", "from", "between"):
                        configured = (Special.CONFIGURED, i + 1 + len(p))
                    break
        try:
            found = configured or reader.read(i)
        except RegionError as exc:
            shown = text[toks[i].start:toks[min(i + 6, n) - 1].end] if text else _span(toks, i, min(i + 6, n))
            raise InstructionError(f"{exc} (in '{shown}')") from None
        if found is not None and toks[i].is_num and len(items) >= 2 and items[-1].value == "," and (
            items[-2].kind is It.UNKNOWN and str(items[-2].value).isdigit()
        ):
            found = None  # "3, 4, 5": the pair after a stray number is a guess, not a cell
        if found is not None:
            region, j = found
            items.append(Item(It.REGION, region, i, j))
            i = j
            continue
        # factor: "factor 3", "at factor of 3", "3 times denser", "3x"
        if t == "factor":
            k = i + 1 + (i + 1 < n and toks[i + 1].text == "of")
            f = _num(toks[k]) if k < n else None
            if f is not None:
                items.append(Item(It.FACTOR, f, i, k + 1))
                i = k + 1
                continue
        if toks[i].is_num and i + 1 < n and toks[i + 1].text in ("x", "times") and (
            i + 2 >= n or toks[i + 2].text in ("denser", "finer", "density", "dense", "more", ",", ".")
        ):
            k = i + 2 + (i + 2 < n and toks[i + 2].text in ("denser", "finer", "density", "dense"))
            items.append(Item(It.FACTOR, _num(toks[i]), i, k))
            i = k
            continue
        keep = _keep_cue(toks, i, reader)
        if keep is not None:
            items.append(keep)
            i = keep.end
            continue
        # longest phrase in the lexicon
        for L in range(min(7, n - i), 0, -1):
            key = tuple(x.text for x in toks[i:i + L])
            if key in _LEX:
                kind, value, verb = _LEX[key]
                items.append(Item(kind, value, i, i + L, verb=verb))
                i += L
                break
        else:
            if t not in _FILLER:
                items.append(Item(It.UNKNOWN, t, i, i + 1))
            i += 1
    return items


def _avoid_cue_at(toks: list[Token], i: int) -> bool:
    """An avoid cue ("no-go", "off limits", "keep out") starts at token ``i``."""
    if i < len(toks) and _keep_away(toks, i)[0]:
        return True
    return any(_LEX.get(tuple(x.text for x in toks[i:i + L]), (None, None))[:2] == (It.CUE, Cat.AVOID)
               for L in range(1, min(7, len(toks) - i) + 1))


_TASK_CUES = {Cat.SEARCH, Cat.FOCUS, Cat.RAPID, Cat.MOVE, Cat.TRANSIT}
_KEEP_VERBS = {"keep", "stay", "steer", "remain", "hold"}
_KEEP_OBJECTS = {"the", "drone", "uav", "aircraft", "copter", "it", "well", "far", "right", "yourself", "safely",
                 "always", "completely", "entirely", "a", "good", "safe", "bit", "us", "everything", "clear", "your",
                 "our", "large", "wide", "big", "berth"}
_KEEP_PARTICLES = {"off", "away", "clear", "out", "distance"}  # "keep your distance from"
_MARGIN_UNITS = {"cell", "cells", "square", "squares"}


def _keep_away(toks: list[Token], i: int) -> tuple[int, int]:
    """End of a "keep / stay ... off / away / clear / out [of / from]" prohibition starting at
    ``i`` (with up to four words between, "keep the drone well clear of"), or 0; and the margin
    it names ("stay at least 2 cells away from": 2; else 0)."""
    if toks[i].text not in _KEEP_VERBS:
        return 0, 0
    if i + 1 < len(toks) and toks[i + 1].text == "of" and toks[i].text in ("stay", "keep"):
        return i + 2, 0  # "stay of row 1": "off" with a letter dropped ("stay out of" is read before)
    k, margin = i + 1, 0
    while k < len(toks) and k - i <= 7 and toks[k].text not in _KEEP_PARTICLES:
        n = _num(toks[k])
        if n is not None and k + 1 < len(toks) and toks[k + 1].text in _MARGIN_UNITS:
            margin, k = n, k + 2  # "at least one cell", "two squares"
        elif toks[k].text in _KEEP_OBJECTS or toks[k].text in ("at", "least", "minimum"):
            k += 1
        else:
            break
    if k >= len(toks) or toks[k].text not in _KEEP_PARTICLES:
        if k - 1 > i and toks[k - 1].text == "clear":  # "stay well clear" with "clear" read as an object
            k -= 1
        else:
            return 0, 0
    k += 1
    if k < len(toks) and toks[k].text in ("of", "from"):
        k += 1
    return k, margin


def _keep_cue(toks: list[Token], i: int, reader: _RegionReader) -> Item | None:
    """A stay-inside cue ("keep the drone inside rows 0 to 5", "stay south of y = 4") or a keep-away
    cue ("keep the drone off", "stay well clear of", "stay 2 cells away from") at ``i``, or None."""
    inside = _keep_inside(toks, i, reader)
    if inside:
        return Item(It.CUE, Cat.STAY, i, inside, verb=True)
    keep, margin = _keep_away(toks, i)
    return Item(It.CUE, Cat.AVOID, i, keep, verb=True, margin=margin) if keep else None


def _keep_inside(toks: list[Token], i: int, reader: _RegionReader) -> int:
    """End of "keep / stay / remain [the drone] inside / within / in" or of a "stay" that a
    region follows at once ("stay south of y = 4"), or 0."""
    if toks[i].text not in ("keep", "stay", "remain"):
        return 0
    k = i + 1
    while k < len(toks) and k - i <= 3 and toks[k].text in ("the", "drone", "uav", "aircraft", "it", "always", "strictly"):
        k += 1
    if k < len(toks) and toks[k].text in ("inside", "within", "in") and k > i + 1:
        return k + 1
    if k == i + 1 and toks[i].text in ("stay", "remain"):
        try:
            return k if reader.read(k) is not None and toks[k].text not in ("out", "off", "away", "clear") else 0
        except RegionError:
            return 0
    return 0


def _span(toks: list[Token], a: int, b: int) -> str:
    return " ".join(x.text for x in toks[a:b])


# --- 6. phrases ----------------------------------------------------------------------------------
@dataclass
class _Phrase:
    items: list[Item] = field(default_factory=list)
    regions: list[Region | Special] = field(default_factory=list)
    excepts: list[Region | Special] = field(default_factory=list)
    cues: list[tuple[Cat, bool, bool]] = field(default_factory=list)  # (cat, negated, verb-like)
    post_cue: bool = False  # a cue after the last region
    neg_pending: bool = False
    except_mode: bool = False
    only: bool = False
    intens: int = 0
    factor: int | None = None
    role: str = "task"  # or "start" / "end"
    marker: str | None = None  # first / then / finally
    swap_prev: bool = False  # "X after Y": Y is flown before X
    ordered: bool = False  # named in an ordering ("after Y, ...") even without a marker
    has_unknown: bool = False  # words we could not read: never widen such a phrase to the field
    unknown_verb: str = ""  # an unread word just before a fly-over verb ("quit flying over X"): maybe a negation
    unknown_after_region: bool = False
    keep_next: bool = False  # "inside / respecting" before a configured limit: a no-op
    pronoun: bool = False  # "it" / "them" / "there": may stand for the region said just before
    margin: int = 0  # an avoid's margin in cells ("stay 2 cells away from X")
    kept: list[Special] = field(default_factory=list)
    sentence: int = 0

    @property
    def empty(self) -> bool:
        return not self.regions and not self.cues and self.role == "task" and not self.neg_pending


def _mark_splits(items: list[Item]) -> None:
    """A connective (",", "and", "but") before regions that an avoid / skip predicate follows
    ends the phrase before it: "cover it all, but (2, 5) is a no-go" is two tasks, not one
    phrase that asks to cover and to avoid (2, 5). Marked as ``prefix`` on the connective."""
    inside = -1  # items before this index are a list already split off: "X - (1, 1) and (4, 2) is a hazard"
    for i, it in enumerate(items):
        if it.kind is not It.CONN or it.value not in (",", "and", "but") or i < inside:
            continue
        if not any(x.kind is It.CUE for x in items[:i] if x.start >= _clause_start(items, i)):
            continue
        lead = next((x for x in reversed(items[:i]) if x.kind is not It.REGION and not (
            x.kind is It.CONN and x.value in (",", "and"))), None)
        if it.value != "but" and lead is not None and (lead.kind is not It.CUE or lead.value in (Cat.MOVE, Cat.TRANSIT)):
            # "entering (1, 1) and (4, 2) is not allowed", "treat (1, 1) and (4, 2) as a no-fly zone":
            # one list that the predicate is about, not a task before a prohibition
            continue
        k, regions = i + 1, 0
        while k < len(items) and (items[k].kind in (It.REGION, It.ONLY, It.INTENS) or (
            items[k].kind is It.CONN and items[k].value in (",", "and", "but")
        )):  # "search everything but just the strip ... should never be entered"
            regions += items[k].kind is It.REGION
            k += 1
        cue = items[k] if k < len(items) else None
        if cue is not None and cue.kind is It.NEG and k + 1 < len(items) and items[k + 1].kind is It.CUE and (
            items[k + 1].value in (Cat.MOVE, Cat.TRANSIT) and not items[k + 1].prefix
        ):
            cue = Item(It.CUE, Cat.AVOID, cue.start, items[k + 1].end)  # "row 2 should never be entered"
        if regions and cue is not None and cue.kind is It.CUE and cue.value in (Cat.AVOID, Cat.SKIP) and (
            not cue.verb or not cue.prefix  # "(2, 5) is a no-go", "quadrant II: keep off"
        ):
            it.prefix = True
            inside = k


def _clause_start(items: list[Item], i: int) -> int:
    """Token index where the sentence holding item ``i`` starts."""
    for x in reversed(items[:i]):
        if x.kind is It.SEP:
            return x.end
    return 0


def _mark_prefix(items: list[Item]) -> None:
    """A cue is a prefix when a region follows it before any boundary ("avoid (3, 4)")."""
    stops = {It.SEP, It.CONN, It.ORDER, It.REL, It.START, It.END, It.HOME}
    for i, it in enumerate(items):
        if it.kind not in (It.CUE, It.NEG):
            continue
        unknown = 0  # "never enter the crane at (3, 4)": a noun or two we do not know may sit between
        for k, nxt in enumerate(items[i + 1:], i + 1):
            if nxt.kind is It.REGION:
                it.prefix = True
                break
            unknown += nxt.kind is It.UNKNOWN
            if nxt.kind is It.CONN and nxt.value == "," and it.verb and it.value is Cat.AVOID and all(
                x.kind is It.CONN and x.value == "," for x in items[i + 1:k]
            ):
                # "avoid, please, (1, 2)": commas alone before the region ("keep off, cover X" is not)
                after = next((x for x in items[k + 1:] if not (x.kind is It.CONN and x.value == ",")), None)
                if after is not None and after.kind is It.REGION:
                    continue
            if nxt.kind in stops or unknown > 2:
                break


@dataclass
class _Grouper:
    """Groups items into phrases, left to right: the phrase being built (``cur``) and the order
    words waiting for the next phrase."""

    phrases: list[_Phrase] = field(default_factory=list)
    unknown: list[Item] = field(default_factory=list)
    sentence: int = 0
    cur: _Phrase = field(default_factory=_Phrase)
    pending_marker: str | None = None
    rel_lead: str | None = None  # a sentence-initial "after" / "before"
    swap_next: bool = False
    then_next: bool = False
    prev: Item | None = None  # the last item that was read (a kept limit does not count)

    def close(self) -> None:
        """Finish the current phrase (if it says anything) and start a new one."""
        cur = self.cur
        if not cur.empty:
            if self.pending_marker and cur.marker is None:
                cur.marker = self.pending_marker
            self.pending_marker = None
            if self.swap_next:
                cur.swap_prev, self.swap_next = True, False
            elif self.then_next and cur.marker is None:
                cur.marker, self.then_next = "then", False
            if self.rel_lead is not None:
                cur.ordered = True  # a verbless Y here means "fly it"
            if self.rel_lead == "after":  # "after Y, X": the phrase after Y comes later
                self.then_next, self.rel_lead = True, None
            elif self.rel_lead == "before":  # "before Y, X": X is flown before Y
                self.swap_next, self.rel_lead = True, None
            cur.sentence = self.sentence
            self.phrases.append(cur)
        self.cur = _Phrase()

    def feed(self, it: Item, nxt: Item | None) -> bool:
        """Read one item (``nxt``: the one after it); False when it does not count as ``prev``."""
        kind = it.kind
        if kind is It.UNKNOWN:
            if self.prev is not None and self.prev.kind is It.NEG and self.cur.neg_pending:
                # "do not disturb (9, 9)": a negated verb we do not know, before its region, forbids;
                # otherwise the negation stays for what follows ("under no circumstances enter X")
                if nxt is not None and nxt.kind in (It.REGION, It.PRONOUN):
                    self.cur.neg_pending = False
                    self.cur.cues.append((Cat.AVOID, False, False))
            self.unknown.append(it)
            self.cur.has_unknown = True
            self.cur.unknown_after_region = bool(self.cur.regions)
        elif kind is It.CONN and it.value == "or":
            # "do not search I or II" lists; a positive "I or II" is a choice we do not make
            if not (self.cur.neg_pending or any(n for _, n, _ in self.cur.cues)):
                self.unknown.append(it)
                self.cur.has_unknown = True
        elif kind is It.SEP:
            self.close()
            self.sentence += 1
            self.pending_marker, self.swap_next, self.then_next, self.rel_lead = None, False, False, None
        elif kind is It.REGION:
            return self._region(it)
        elif kind is It.CUE:
            self._cue(it)
        elif kind is It.NEG:
            if self.cur.regions and (it.prefix or (self.cur.cues and nxt is not None and nxt.kind is It.CUE and nxt.verb)):
                self.close()  # "check the top row and don't search or enter column 6": a new phrase
            self.cur.neg_pending = True
            self.cur.items.append(it)
        elif kind is It.PRONOUN and (self.cur.excepts or self.cur.regions) and (it.value == "which" or (
            self.prev is not None and self.prev.kind is It.CONN and self.cur.cues
        )):
            # "except the block in the corner, which you should avoid", "skip column 0 but not
            # column 8 - it is restricted": the clause is about the region just named (the
            # exception if there is one)
            carried = [x for x in self.cur.excepts if isinstance(x, Region)] or self.cur.regions[-1:]
            self.close()
            self.cur.regions, self.cur.pronoun = list(carried), True
        elif kind is It.PRONOUN:
            self.cur.pronoun = True
        elif kind is It.CONN and it.prefix:
            self.close()  # see _mark_splits
        elif kind is It.CONN and it.value != "or" and self.cur.pronoun and self.cur.cues and not self.cur.regions:
            self.close()  # "never enter it but look carefully at (0, 0)": the pronoun was the object
        elif kind is It.CONN:
            cur = self.cur
            if it.value == "but" and cur.regions and not cur.post_cue and nxt is not None and nxt.kind is It.REGION:
                cur.except_mode = True  # "everything but quadrant I"
        elif kind in (It.START, It.END, It.HOME):
            self._role(it)
        elif kind is It.ORDER:
            self._order(it, nxt)
        elif kind is It.REL:
            self._relation(it)
        else:
            self._modifier(it)
        return True

    def _region(self, it: Item) -> bool:
        if self.cur.role != "task" and self.cur.regions:
            self.close()
        cur = self.cur
        if cur.regions and (cur.post_cue or cur.unknown_after_region) and not cur.except_mode:
            carried = cur.unknown_after_region
            self.close()  # "sweep the field but zigzag in quadrant 3": unread words split ...
            self.cur.has_unknown = carried  # ... and belong to what follows them
        cur = self.cur
        if cur.keep_next and isinstance(it.value, Special) and it.value is not Special.REST:
            cur.kept.append(it.value)  # "within the geofence": true anyway, adds nothing
            cur.keep_next = False
            cur.items.append(it)
            return False
        cur.keep_next = False
        if cur.except_mode:
            cur.excepts.append(it.value)  # type: ignore[arg-type]
        else:
            cur.regions.append(it.value)  # type: ignore[arg-type]
            cur.post_cue = False
        cur.items.append(it)
        return True

    def _cue(self, it: Item) -> None:
        prev = self.prev
        if self.cur.role == "start" and self.cur.regions and not it.prefix and it.value is not Cat.AVOID:
            # "start in quadrant III with a careful search": the first task, not only a take-off place
            self.cur.role, self.cur.marker = "task", "first"
        starts_new = (
            self.cur.regions
            and it.prefix
            and (it.verb or (prev is not None and prev.kind in (It.CONN, It.NEG)))
        ) or self.cur.role != "task" or (
            # "skip column 0, there is a hazard in (3, 4)": a task phrase is complete; a cue that
            # leads to its own region starts the next one
            self.cur.regions and self.cur.cues and it.prefix and it.value in (Cat.AVOID, Cat.SKIP)
            and any(c is not it.value for c, _, _ in self.cur.cues)
        ) or (
            # "keep away from it and cover the rest": the pronoun closed the first task
            self.cur.pronoun and self.cur.cues and not self.cur.regions and it.verb and it.prefix
            and prev is not None and prev.kind is It.CONN and prev.value != "or"
        ) or (
            # "... should never be entered today - do a careful search of the centre": a negated
            # verb that found no region does not take the next task's
            self.cur.cues and not self.cur.regions and it.verb and it.prefix and prev is not None
            and prev.kind is It.CONN and prev.value != "or" and any(n for _, n, _ in self.cur.cues)
        )
        if starts_new and not (prev is not None and prev.kind is It.NEG and self.cur.neg_pending):
            waiting = self.cur.neg_pending  # "cover the rest, do not, under any circumstances, enter X":
            self.close()  # a negation that has not met its verb belongs to the phrase it starts
            self.cur.neg_pending = waiting
        if self.cur.neg_pending and it.value in (Cat.MOVE, Cat.TRANSIT) and self.cur.regions and any(
            not n and c in _TASK_CUES for c, n, _ in self.cur.cues
        ):
            # "search quadrant IV and never enter ...": the prohibition is never folded into the task
            # before it; it waits for its own region (or the reading is refused)
            self.close()
            self.cur.neg_pending = True
        cur = self.cur
        neg = cur.neg_pending
        if it.value in (Cat.MOVE, Cat.TRANSIT) and prev is not None and prev.kind is It.UNKNOWN and prev.end == it.start:
            cur.unknown_verb = str(prev.value)
        if (not neg and prev is not None and prev.kind is It.CONN and prev.value == "or" and cur.cues
                and cur.cues[-1][1] and not cur.regions):
            neg = True  # "don't search or enter X", "never search nor fly over X": one negation, two verbs
        if neg and it.value is Cat.AVOID and not (prev is not None and prev.kind is It.NEG):
            # "does not want us over his barn, keep off": a negation of other words does not turn
            # a prohibition into its opposite ("do not avoid X", with nothing between, is refused)
            neg = False
        cur.neg_pending = False
        cur.cues.append((it.value, neg, it.verb))  # type: ignore[arg-type]
        cur.margin = max(cur.margin, it.margin)
        cur.except_mode = False
        if cur.regions:
            cur.post_cue = True
        cur.items.append(it)

    def _modifier(self, it: Item) -> None:
        """Words that change the current phrase: except, keep, only, intensity, a factor."""
        cur = self.cur
        if it.kind is It.EXCEPT:
            cur.except_mode = True
        elif it.kind is It.KEEP:
            cur.keep_next = bool(it.value)  # False: a reminder ("don't forget to") that says nothing
        elif it.kind is It.ONLY:
            cur.only = True
        elif it.kind is It.INTENS:
            cur.intens += 1
        elif it.kind is It.FACTOR:
            cur.factor = it.value  # type: ignore[assignment]
            cur.cues.append((Cat.FOCUS, False, False))  # a sub-cell factor only means focus

    def _role(self, it: Item) -> None:
        """'start at' / 'end at' open a phrase of that role; 'return home' is one on its own."""
        self.close()
        self.cur.role = "start" if it.kind is It.START else "end" if it.kind is It.END else "home"
        self.cur.items.append(it)
        if it.kind is It.HOME:
            self.close()

    def _order(self, it: Item, nxt: Item | None) -> None:
        at_end = nxt is None or nxt.kind in (It.SEP, It.CONN)
        if it.value in ("first", "finally") and self.cur.regions and at_end:
            self.cur.marker = it.value  # "cover quadrant IV first"
        else:
            self.close()
            self.pending_marker = it.value  # type: ignore[assignment]

    def _relation(self, it: Item) -> None:
        cur, phrases = self.cur, self.phrases
        if cur.empty and not phrases or (cur.empty and phrases and phrases[-1].sentence != self.sentence):
            self.rel_lead = it.value  # type: ignore[assignment]
        else:
            self.close()
            if it.value == "before":
                self.then_next = True
            else:
                self.swap_next = True


def _phrases(items: list[Item]) -> tuple[list[_Phrase], list[Item]]:
    """The items grouped into phrases (one task, start, end or home each), and the unread items."""
    _mark_prefix(items)
    _mark_splits(items)
    g = _Grouper()
    for idx, it in enumerate(items):
        nxt = items[idx + 1] if idx + 1 < len(items) else None
        if g.feed(it, nxt):
            g.prev = it
    g.close()
    return g.phrases, g.unknown


# --- kinds ---------------------------------------------------------------------------------------
def _phrase_kind(p: _Phrase, text: str) -> DirectiveKind | None:
    cats = p.cues
    pos = {c for c, neg, _ in cats if not neg}
    negs = {c for c, neg, _ in cats if neg}
    if Cat.AVOID in negs or Cat.FOCUS in negs or Cat.RAPID in negs:
        raise InstructionError(f"'{text}': cannot tell what a negated '{'avoid' if Cat.AVOID in negs else 'careful/quick'}' asks for; say it plainly")
    if Cat.AVOID in pos or Cat.STAY in pos:
        entering = pos - {Cat.AVOID, Cat.SKIP, Cat.STAY}
        # "it is forbidden to enter (3, 4)": a predicate forbids the movement; but a
        # no-fly noun next to "search" / "fly into" asks for both, and we do not pick one
        predicate_only = not any(v for c, n, v in cats if c is Cat.AVOID)
        if entering and not (entering <= {Cat.MOVE, Cat.TRANSIT} and predicate_only):
            raise ContradictionError(f"contradiction in '{text}': it asks both to avoid and to fly there")
        if Cat.STAY in pos and Cat.AVOID in pos:
            raise ContradictionError(f"'{text}': both 'stay inside' and 'avoid'; say one")
        return DirectiveKind.AVOID
    if negs & {Cat.MOVE, Cat.TRANSIT}:
        return DirectiveKind.AVOID
    if Cat.SKIP in negs:
        pos.add(Cat.SEARCH)
    if Cat.SKIP in pos or Cat.SEARCH in negs:
        if pos & {Cat.FOCUS, Cat.RAPID}:
            raise ContradictionError(f"contradiction in '{text}': it asks both to skip and to search")
        return DirectiveKind.SKIP
    if Cat.FOCUS in pos and Cat.RAPID in pos:
        raise ContradictionError(f"contradiction in '{text}': it asks both carefully and quickly")
    if Cat.FOCUS in pos:
        return DirectiveKind.FOCUS
    if Cat.RAPID in pos or Cat.TRANSIT in pos:
        return DirectiveKind.RAPID
    if Cat.SEARCH in pos or Cat.MOVE in pos:
        return DirectiveKind.COVER
    return None


def _base_cues(p: _Phrase) -> list[tuple[Cat, bool, bool]]:
    """What a following phrase without an action inherits: the verb, not the adverbs."""
    return [c for c in p.cues if c[2]]


def _correct_typos(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """Tokens with near-miss words replaced, and a note per replacement."""
    notes: list[str] = []
    fixed: list[Token] = []
    for t in toks:
        c = correct_word(t.text) if t.is_word and t.text not in VOCABULARY else None
        if c is None:
            fixed.append(t)
            continue
        notes.append(f"read '{clean[t.start:t.end]}' as '{c}'")
        fixed.extend(Token(p, t.start, t.end) for p in _WORD_SPLITS.get(c, (c,)))
    return fixed, notes


def _merge_cue_pairs(phrases: list[_Phrase]) -> list[_Phrase]:
    """"quadrant II, carefully": a region-only phrase takes the cue-only phrase after it."""
    merged: list[_Phrase] = []
    for p in phrases:
        last = merged[-1] if merged else None
        if (
            last is not None and last.role == "task" and p.role == "task" and last.regions
            and not last.cues and not last.neg_pending and p.cues and not p.regions
            # across a sentence only for "it" or a prohibition: "fire in quadrant I; keep out"
            and (last.sentence == p.sentence or p.pronoun or any(c is Cat.AVOID for c, _, _ in p.cues))
            and p.marker is None
        ):
            last.cues.extend(p.cues)
            last.items.extend(p.items)
            last.only |= p.only
            last.intens += p.intens
            last.factor = p.factor or last.factor
            last.margin = max(last.margin, p.margin)
            continue
        if last is not None and last.regions and not p.cues and not p.regions and p.pronoun and p.neg_pending and any(
            c in (Cat.MOVE, Cat.TRANSIT) for c, _, _ in last.cues
        ):
            last.cues.append((Cat.MOVE, True, True))  # "you keep flying over column 1? stop it": avoid it
            last.items.extend(p.items)
            continue
        if last is not None and _repeats(last, p):
            last.items.extend(p.items)  # "rows 0 to 2 were done; skip those", "danger at X; keep out"
            last.cues.extend(p.cues)
            continue
        merged.append(p)
    return merged


def _repeats(last: _Phrase, p: _Phrase) -> bool:
    """``p`` only says again, of the region just named, what ``last`` said of it: no region of
    its own, a pronoun or a prohibition, and the same kind as ``last``'s."""
    if not (last.role == p.role == "task" and last.regions and p.cues and not p.regions and not p.excepts):
        return False
    if not (p.pronoun or all(c is Cat.AVOID for c, _, _ in p.cues)) or p.marker is not None:
        return False
    try:
        kinds = _phrase_kind(last, ""), _phrase_kind(p, "")
    except InstructionError:
        return False
    if p.pronoun and kinds == (DirectiveKind.SKIP, DirectiveKind.AVOID):
        return True  # "do not search X and never enter it": the prohibition holds, X is avoided
    return kinds[0] is not None and kinds[0] == kinds[1]


def _apply_swaps(phrases: list[_Phrase]) -> list[_Phrase]:
    """"X after Y" was read X, Y: fly Y first, X next."""
    seq: list[_Phrase] = []
    for p in phrases:
        if p.swap_prev and seq:
            q = seq.pop()
            p.marker, q.marker = q.marker, "then"
            seq.extend([p, q])
        else:
            seq.append(p)
    return seq


def _unknown_spans(text: str, toks: list[Token], unknown: Iterable[Item]) -> list[str]:
    """Contiguous unknown tokens as fragments of the original text."""
    spans: list[list[int]] = []
    for it in unknown:
        if spans and it.start == spans[-1][1]:
            spans[-1][1] = it.end
        else:
            spans.append([it.start, it.end])
    return [text[toks[a].start:toks[b - 1].end] for a, b in spans]
