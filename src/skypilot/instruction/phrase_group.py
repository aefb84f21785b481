"""Stage 5: items -> phrases: cues attach to regions, lists, splits before a prohibition,
ordering words (the grouper)."""

from __future__ import annotations

from dataclasses import dataclass, field

from skypilot.instruction.asides import NOTE_MARK
from skypilot.instruction.lexicon import Cat, It
from skypilot.instruction.phrase_lex import _TASK_CUES
from skypilot.instruction.regions import Item, Special
from skypilot.regions import Region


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
    only_at: tuple[int, int] = (-1, -1)  # the tokens of its last "only" (clause_only: of the place or the manner)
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
    plural: bool = False  # "both" / "them": for every place of the list said just before
    pronoun_at: int = -1  # the token where its (last) pronoun stands
    count: tuple[int, str] | None = None  # "those three rows": how many it says (phrases.check_counts)
    margin: int = 0  # an avoid's margin in cells ("stay 2 cells away from X")
    kept: list[Special] = field(default_factory=list)
    exclaimed: bool = False  # its sentence ends in "!" ("Careful!!")
    sentence: int = 0
    said_until: int = 0  # the last sentence its words come from (a later "skip it" merged in)
    also: bool = False  # "Also X." / "X as well.": a place with no action of its own takes the task before
    excepts_told: bool = False  # its exception was given a task of its own ("skip all except row 3 quickly")

    @property
    def empty(self) -> bool:
        return (not self.regions and not self.excepts and not self.cues and self.role == "task"
                and not self.neg_pending)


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
        if _placeless_task_before(items, i):
            it.prefix = True  # "Search carefully, avoid column 2": the task before is of the whole field
            continue
        lead = next((x for x in reversed(items[:i]) if x.kind not in (It.REGION, It.ONLY) and not (  # "X only, ..."
            x.kind is It.CONN and x.value in (",", "and"))), None)
        after_except = lead is not None and lead.kind is It.EXCEPT and it.value == ","  # "... except X, the top is a danger"
        k, regions = i + 1, 0
        while k < len(items) and (items[k].kind in (It.REGION, It.ONLY, It.INTENS) or (
            items[k].kind is It.CONN and items[k].value in (",", "and", "but")
        )):  # "search everything but just the strip ... should never be entered"
            regions += items[k].kind is It.REGION
            k += 1
        cue = items[k] if k < len(items) else None
        if _list_then_pronoun(items, i, k):
            continue  # "do not search row 5 and row 6 and never enter it": row 6 ends the list before
        rest = it.value in (",", "and") and regions > 0 and all(  # "no-go rows 0 to 2, rest standard", "skip X
            # and the rest normally": the rest's own task
            x.value is Special.REST for x in items[i + 1:k] if x.kind is It.REGION)
        if it.value != "but" and lead is not None and not after_except and not rest and (
            lead.kind is not It.CUE or lead.value in (Cat.MOVE, Cat.TRANSIT)
        ):
            # "entering (1, 1) and (4, 2) is not allowed", "treat (1, 1) and (4, 2) as a no-fly zone":
            # one list that the predicate is about, not a task before a prohibition
            continue
        if cue is not None and cue.kind is It.NEG and k + 1 < len(items) and items[k + 1].kind is It.CUE and (
            items[k + 1].value in (Cat.MOVE, Cat.TRANSIT) and not items[k + 1].prefix
        ):
            cue = Item(It.CUE, Cat.AVOID, cue.start, items[k + 1].end)  # "row 2 should never be entered"
        contrast = it.value in ("but", "and") and i > 0 and items[i - 1].value == "," and cue is not None and (
            cue.kind is It.CUE and cue.value in (Cat.FOCUS, Cat.RAPID) and (not cue.verb or it.value == "and")
        )  # "search the top half, but / and the north-west quadrant quickly", ", and give row 8 a careful
        # search": a second task, not an exception
        if regions and cue is not None and cue.kind is It.CUE and (cue.value in (Cat.AVOID, Cat.SKIP) or contrast
                                                                   or rest) and (
            not cue.verb or not cue.prefix  # "(2, 5) is a no-go", "quadrant II: keep off"
        ):
            it.prefix = True
            inside = k


def _list_then_pronoun(items: list[Item], i: int, k: int) -> bool:
    """The places after the connective ``i`` end in "and" / "," and the predicate at ``k`` has a
    pronoun for its object: the places close the list before it, and the pronoun stands for that
    whole list ("... row 5 and row 6 and never enter it"), so the connective splits nothing."""
    if k >= len(items) or not (i + 1 < k and items[k - 1].kind is It.CONN and items[k - 1].value in ("and", ",")):
        return False
    j = k + 1 if items[k].kind is It.NEG else k
    return (j + 1 < len(items) and items[j].kind is It.CUE and items[j].verb and items[j + 1].kind is It.PRONOUN
            and items[i].value in ("and", ","))


def _without_start(items: list[Item]) -> list[Item]:
    """``items`` less a take-off place and its places ("Start at the top row, search carefully, skip
    column 5": the search names no place of its own)."""
    s = next((n for n, x in enumerate(items) if x.kind is It.START), None)
    if s is None:
        return items
    e = s + 1
    while e < len(items) and items[e].kind is It.REGION:
        e += 1
    return items[:s] + items[e:]


def _placeless_task_before(items: list[Item], i: int) -> bool:
    """The connective ``i`` follows a task said with no place in its sentence ("Search carefully", "Work
    from north to south", "Fly quickly") and comes before an imperative avoid / skip verb and its own
    place ("avoid", "keep off", "do not fly over"): the two are two tasks, the first of the whole field,
    as when said in two sentences ("fly" alone is a cover). Not after a negation, a region, an exception
    or a word not read (then the first task has a place or is no task)."""
    before = _without_start([x for x in items[:i] if x.start >= _clause_start(items, i)])
    if not before or any(x.kind in (It.REGION, It.NEG, It.EXCEPT, It.UNKNOWN) for x in before) or not any(
            x.kind is It.CUE and x.value in (Cat.SEARCH, Cat.FOCUS, Cat.RAPID) for x in before):
        return False
    if any(x.kind is It.CUE and x.value in (Cat.AVOID, Cat.SKIP, Cat.TRANSIT) for x in before):
        return False
    k = i + 1
    while k < len(items) and items[k].kind is It.CONN and items[k].value in ("and", "but"):
        k += 1
    if k + 1 < len(items) and items[k].kind is It.NEG and items[k + 1].kind is It.CUE and items[k + 1].value in (
            Cat.MOVE, Cat.TRANSIT):
        k += 1  # "Search quickly and do not fly over row 3"
    elif k >= len(items) or items[k].kind is not It.CUE or items[k].value not in (Cat.AVOID, Cat.SKIP) or not (
            items[k].verb):
        return False
    for x in items[k + 1:]:
        if x.kind is It.SEP:
            return False
        if x.kind is It.REGION:
            return True
    return False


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
                if after is not None and after.kind is It.REGION and after.value is not Special.OBSTACLES:
                    continue  # (", trees" after a prohibition is its reason: see _Grouper._reason_after)
            if nxt.kind in stops or unknown > 2:
                break


_CONFLICTS = {frozenset({Cat.FOCUS, Cat.RAPID}), frozenset({Cat.SKIP, Cat.FOCUS}), frozenset({Cat.SKIP, Cat.RAPID}),
              *(frozenset({Cat.AVOID, c}) for c in (Cat.SEARCH, Cat.FOCUS, Cat.RAPID, Cat.MOVE, Cat.TRANSIT, Cat.SKIP))}


def _conflict(a: Cat, b: Cat) -> bool:
    """Two cues that cannot both be a phrase's task ("quickly" and "carefully", "avoid" and "search")."""
    return frozenset({a, b}) in _CONFLICTS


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
        if cur.empty and cur.only and not cur.has_unknown and self.phrases and self.phrases[-1].said_until == self.sentence - 1:
            self.phrases[-1].only = True  # "Search columns 0 to 19. Nothing else today.": only the task before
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
            cur.sentence = cur.said_until = self.sentence
            self.phrases.append(cur)
        self.cur = _Phrase()

    def feed(self, it: Item, nxt: Item | None) -> bool:
        """Read one item (``nxt``: the one after it); False when it does not count as ``prev``."""
        kind = it.kind
        if kind is It.ASIDE:
            if it.value == NOTE_MARK:  # "(the highway)": words not read, but the list goes on past them
                self.unknown.append(it)
                self.cur.has_unknown = True
            return False  # a measure, a time, a name, a count: nothing of a task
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
            if not (self.cur.neg_pending or any(n or c in (Cat.AVOID, Cat.SKIP) for c, n, _ in self.cur.cues)):
                # ("skip X or Y", "avoid X or Y": both, the safe reading)
                self.unknown.append(it)
                self.cur.has_unknown = True
        elif kind is It.SEP and self.prev is not None and self.prev.kind is It.SEP:
            pass  # "Danger!!! Row 7!!!": one sentence end, however many marks
        elif kind is It.SEP:
            self.cur.exclaimed = it.value == "!"
            self.close()
            self.sentence += 1
            self.pending_marker, self.swap_next, self.then_next, self.rel_lead = None, False, False, None
        elif kind is It.REGION:
            return self._region(it)
        elif kind is It.CUE:
            self._cue(it, nxt)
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
            self.cur.pronoun_at = it.start
            self.cur.plural |= it.value == "plural" or isinstance(it.value, tuple)
            if isinstance(it.value, tuple):
                self.cur.count = (it.value[1], it.value[2])
        elif kind is It.CONN and it.value == "," and self._reason_after(nxt):
            self.close()  # "Do not overfly, trees coming down": the trees are why, not where
        elif kind is It.CONN and it.prefix:
            self.close()  # see _mark_splits
        elif kind is It.CONN and it.value != "or" and self.cur.pronoun and self.cur.cues and not self.cur.regions:
            self.close()  # "never enter it but look carefully at (0, 0)": the pronoun was the object
        elif kind is It.CONN:
            cur = self.cur
            if it.value == "and" and (cur.empty and (self.prev is None or self.prev.kind is It.SEP) or (
                    cur.regions and not cur.cues and (nxt is None or nxt.kind is It.SEP))):
                cur.also = True  # "Also the bottom-left quadrant.", "Row 4 as well.": the task before, again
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

    def _reason_after(self, nxt: Item | None) -> bool:
        """A cue with no region of its own, then a comma and an obstacle word: the obstacles are
        the reason for the cue, which is about a place said before."""
        prev = self.prev
        return (nxt is not None and nxt.kind is It.REGION and nxt.value is Special.OBSTACLES and prev is not None
                and prev.kind is It.CUE and not prev.prefix and bool(self.cur.cues) and not self.cur.regions)

    def _region(self, it: Item) -> bool:
        if self.cur.role != "task" and self.cur.regions:
            self.close()
        cur = self.cur
        if cur.regions and (cur.post_cue or cur.unknown_after_region) and not cur.except_mode:
            carried = cur.unknown_after_region
            self.close()  # "sweep the field but zigzag in quadrant 3": unread words split ...
            self.cur.has_unknown = carried  # ... and belong to what follows them
        cur = self.cur
        if it.value is Special.REST and cur.regions and not cur.cues and not cur.except_mode and not cur.neg_pending:
            self.close()  # "rows 4 to 7 only, the rest was searched": the rest is not rows 4 to 7 too
        elif (it.value is Special.REST and cur.cues and not cur.regions and not cur.except_mode and self.prev is not None
              and self.prev.kind is It.UNKNOWN):
            self.close()  # "do not fly over the barn the rest search normally": the verb's object was the barn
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

    def _cue(self, it: Item, nxt: Item | None = None) -> None:
        prev = self.prev
        cur = self.cur
        if (cur.except_mode and cur.excepts and cur.regions and prev is not None and prev.kind is It.REGION
                and any(_conflict(c, it.value) for c, n, _ in cur.cues if not n)):  # type: ignore[arg-type]
            # "skip everything except row 3 quickly", "quick pass everything, except (2,2) no-go": the
            # exception's own task (the first task keeps its exception, and skips nothing for it)
            carried = [x for x in cur.excepts if isinstance(x, Region)]
            if carried:
                cur.excepts_told = True
                self.close()
                self.cur.regions = list(carried)
        if self.cur.role == "start" and self.cur.regions and not it.prefix and it.value is not Cat.AVOID and not (
                it.verb and prev is not None and prev.kind is It.CONN and (nxt is None or nxt.kind is not It.PRONOUN)):
            # ("Start at column 0, search carefully": a take-off place, then a task of its own; "... and search it")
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
            # "keep away from it and cover the rest", "keep off both search row 5" (dictation): the pronoun
            # closed the first task
            self.cur.pronoun and self.cur.cues and not self.cur.regions and it.verb and it.prefix
            and prev is not None and (prev.kind is It.CONN and prev.value != "or" or prev.kind is It.PRONOUN)
        ) or (
            # "fly rapid over the whole field, but slow down and look closely at row 5": after "but", a
            # verb whose manner the phrase's task cannot also have begins the next task
            self.cur.regions and self.cur.cues and it.verb and prev is not None and prev.kind is It.CONN
            and prev.value == "but" and any(_conflict(c, it.value) for c, _, _ in self.cur.cues)  # type: ignore[arg-type]
        ) or (
            # "... should never be entered today - do a careful search of the centre": a negated
            # verb that found no region does not take the next task's
            self.cur.cues and not self.cur.regions and it.verb and it.prefix and prev is not None
            and prev.kind is It.CONN and prev.value != "or" and any(n for _, n, _ in self.cur.cues)
        )
        if starts_new and not (prev is not None and prev.kind is It.NEG and self.cur.neg_pending):
            waiting = self.cur.neg_pending  # "cover the rest, do not, under any circumstances, enter X":
            self.cur.neg_pending = False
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
            cur.only, cur.only_at = True, (it.start, it.end)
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
        if self.cur.regions and at_end and (it.value in ("first", "finally") or not self.cur.cues):
            self.cur.marker = str(it.value)  # "cover quadrant IV first", "the rest afterwards, quickly"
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
    said = [x for x in items if x.kind is not It.ASIDE]  # asides stand between nothing ("the bottom row (power line) excluded")
    _mark_prefix(said)
    _mark_splits(said)
    g = _Grouper()
    for idx, it in enumerate(items):
        nxt = items[idx + 1] if idx + 1 < len(items) else None
        if g.feed(it, nxt):
            g.prev = it
    g.close()
    return g.phrases, g.unknown

