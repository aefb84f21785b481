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
        if t in _SEPARATORS:
            items.append(Item(It.SEP, t, i, i + 1))
            i += 1
            continue
        if t == ",":
            items.append(Item(It.CONN, ",", i, i + 1))
            i += 1
            continue
        if t in (":", '"', "'", "(", ")", "-", "[", "]") and not reader.cell(i):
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
    unknown_after_region: bool = False
    keep_next: bool = False  # "inside / respecting" before a configured limit: a no-op
    kept: list[Special] = field(default_factory=list)
    sentence: int = 0

    @property
    def empty(self) -> bool:
        return not self.regions and not self.cues and self.role == "task" and not self.neg_pending


def _mark_prefix(items: list[Item]) -> None:
    """A cue is a prefix when a region follows it before any boundary ("avoid (3, 4)")."""
    stops = {It.SEP, It.CONN, It.ORDER, It.REL, It.START, It.END, It.HOME}
    for i, it in enumerate(items):
        if it.kind not in (It.CUE, It.NEG):
            continue
        for nxt in items[i + 1:]:
            if nxt.kind is It.REGION:
                it.prefix = True
                break
            if nxt.kind in stops or nxt.kind is It.UNKNOWN:
                break


def _phrases(items: list[Item]) -> tuple[list[_Phrase], list[Item]]:
    _mark_prefix(items)
    phrases: list[_Phrase] = []
    unknown: list[Item] = []
    sentence = 0
    cur = _Phrase()
    pending_marker: str | None = None
    rel_lead: str | None = None  # a sentence-initial "after" / "before"
    swap_next = False
    then_next = False

    def close() -> None:
        nonlocal cur, pending_marker, swap_next, then_next, rel_lead
        if not cur.empty:
            if pending_marker and cur.marker is None:
                cur.marker = pending_marker
            pending_marker = None
            if swap_next:
                cur.swap_prev, swap_next = True, False
            elif then_next and cur.marker is None:
                cur.marker, then_next = "then", False
            if rel_lead is not None:
                cur.ordered = True  # a verbless Y here means "fly it"
            if rel_lead == "after":  # "after Y, X": the phrase after Y comes later
                then_next, rel_lead = True, None
            elif rel_lead == "before":  # "before Y, X": X is flown before Y
                swap_next, rel_lead = True, None
            cur.sentence = sentence
            phrases.append(cur)
        cur = _Phrase()

    prev: Item | None = None
    for idx, it in enumerate(items):
        nxt = items[idx + 1] if idx + 1 < len(items) else None
        if it.kind is It.UNKNOWN:
            unknown.append(it)
            cur.has_unknown = True
            cur.unknown_after_region = bool(cur.regions)
        elif it.kind is It.CONN and it.value == "or":
            # "do not search I or II" lists; a positive "I or II" is a choice we do not make
            if not (cur.neg_pending or any(n for _, n, _ in cur.cues)):
                unknown.append(it)
                cur.has_unknown = True
        elif it.kind is It.SEP:
            close()
            sentence += 1
            pending_marker, swap_next, then_next, rel_lead = None, False, False, None
        elif it.kind is It.REGION:
            if cur.role != "task" and cur.regions:
                close()
            if cur.regions and (cur.post_cue or cur.unknown_after_region) and not cur.except_mode:
                carried = cur.unknown_after_region
                close()  # "sweep the field but zigzag in quadrant 3": unread words split ...
                cur.has_unknown = carried  # ... and belong to what follows them
            if cur.keep_next and isinstance(it.value, Special) and it.value is not Special.REST:
                cur.kept.append(it.value)  # "within the geofence": true anyway, adds nothing
                cur.keep_next = False
                cur.items.append(it)
                continue
            cur.keep_next = False
            if cur.except_mode:
                cur.excepts.append(it.value)  # type: ignore[arg-type]
            else:
                cur.regions.append(it.value)  # type: ignore[arg-type]
                cur.post_cue = False
            cur.items.append(it)
        elif it.kind is It.CUE:
            starts_new = (
                cur.regions
                and it.prefix
                and (it.verb or (prev is not None and prev.kind in (It.CONN, It.NEG)))
            ) or cur.role != "task"
            if starts_new and not (prev is not None and prev.kind is It.NEG and cur.neg_pending):
                close()
            neg = cur.neg_pending
            cur.neg_pending = False
            cur.cues.append((it.value, neg, it.verb))  # type: ignore[arg-type]
            cur.except_mode = False
            if cur.regions:
                cur.post_cue = True
            cur.items.append(it)
        elif it.kind is It.NEG:
            if cur.regions and it.prefix:
                close()
            cur.neg_pending = True
            cur.items.append(it)
        elif it.kind is It.CONN:
            if it.value == "but" and cur.regions and not cur.post_cue and nxt is not None and nxt.kind is It.REGION:
                cur.except_mode = True  # "everything but quadrant I"
        elif it.kind is It.EXCEPT:
            cur.except_mode = True
        elif it.kind is It.KEEP:
            cur.keep_next = True
        elif it.kind is It.ONLY:
            cur.only = True
        elif it.kind is It.INTENS:
            cur.intens += 1
        elif it.kind is It.FACTOR:
            cur.factor = it.value  # type: ignore[assignment]
            cur.cues.append((Cat.FOCUS, False, False))  # a sub-cell factor only means focus
        elif it.kind in (It.START, It.END):
            close()
            cur.role = "start" if it.kind is It.START else "end"
            cur.items.append(it)
        elif it.kind is It.HOME:
            close()
            cur.role = "home"
            cur.items.append(it)
            close()
        elif it.kind is It.ORDER:
            at_end = nxt is None or nxt.kind in (It.SEP, It.CONN)
            if it.value in ("first", "finally") and cur.regions and at_end:
                cur.marker = it.value  # "cover quadrant IV first"
            else:
                close()
                pending_marker = it.value  # type: ignore[assignment]
        elif it.kind is It.REL:
            if cur.empty and not phrases or (cur.empty and phrases and phrases[-1].sentence != sentence):
                rel_lead = it.value  # type: ignore[assignment]
            else:
                close()
                if it.value == "before":
                    then_next = True
                else:
                    swap_next = True
        prev = it
    close()
    return phrases, unknown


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
            and last.sentence == p.sentence and p.marker is None
        ):
            last.cues.extend(p.cues)
            last.items.extend(p.items)
            last.only |= p.only
            last.intens += p.intens
            last.factor = p.factor or last.factor
            continue
        merged.append(p)
    return merged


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
