"""Stage 6: the directive kind of each phrase, and the small passes the entry point chains
(typo correction, cue merges, "X after Y" swaps, unread spans); lexing is in ``phrase_lex``,
the grouper in ``phrase_group``."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable

from skypilot import regions as R
from skypilot.instruction.clause_ellipsis import (
    elliptic_action,
    phrases_per_sentence,
    read_bare_negation,
    region_first,
    split_dictation,
)
from skypilot.instruction.errors import ContradictionError, InstructionError
from skypilot.instruction.lexicon import VOCABULARY, Cat, It
from skypilot.instruction.phrase_group import _Phrase, _phrases
from skypilot.instruction.phrase_lex import _SEPARATORS, _lex
from skypilot.instruction.regions import Item
from skypilot.instruction.spelling import correct_word
from skypilot.instruction.tokens import _WORD_SPLITS, Token
from skypilot.mission import DirectiveKind
from skypilot.regions import Region

__all__ = ["_SEPARATORS", "_Phrase", "_lex", "_phrases"]


def _phrase_kind(p: _Phrase, text: str) -> DirectiveKind | None:
    cats = p.cues
    pos = {c for c, neg, _ in cats if not neg}
    negs = {c for c, neg, _ in cats if neg}
    if _rapid_not_search(pos, negs) or _rapid_after_done(cats, pos, negs):
        return DirectiveKind.RAPID  # "zip across X, don't sweep it", "a quick pass, no detailed sweep"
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


def _rapid_not_search(pos: set[Cat], negs: set[Cat]) -> bool:
    """A quick pass said beside "not a search" / "no detailed sweep": the negation only says
    what a rapid pass is ("no need to look at it in detail, fly over it quickly": the careful word is
    the negated look's). Never with an avoid, a skip, a negated movement or a negated "quick"."""
    return bool(pos & {Cat.RAPID, Cat.TRANSIT}) and bool(negs) and negs <= {Cat.SEARCH, Cat.FOCUS} and not (
        pos & {Cat.AVOID, Cat.STAY, Cat.SKIP}) and (Cat.FOCUS not in pos or Cat.SEARCH in negs)


def _rapid_after_done(cats: list[tuple[Cat, bool, bool]], pos: set[Cat], negs: set[Cat]) -> bool:
    """"the east half was searched yesterday, so just zip over it": a place said done (a skip word that
    is no verb) and a quick pass asked of it in the same phrase: done, so only the quick pass. Never
    beside an avoid, a careful word, a negation or a skip said as a verb ("skip row 3 quickly")."""
    skips = [v for c, n, v in cats if c is Cat.SKIP and not n]
    return bool(skips) and not any(skips) and bool(pos & {Cat.RAPID}) and not negs and not (
        pos & {Cat.AVOID, Cat.STAY, Cat.FOCUS})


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
    per_sentence = phrases_per_sentence(phrases)
    dictated = region_first(phrases)
    for p in phrases:
        last = merged[-1] if merged else None
        read_bare_negation(p, last)  # "column 9 no.", "... Absolutely not.": avoid
        if last is not None:
            split_dictation(last, p, dictated)  # "rows 0 to 4 search carefully rows 5 to 9 fly fast"
        if last is not None and _plural_after_own_place(last, p):
            # "Column 2 is sheep, column 3 is cows, avoid both.": "both" is the list, not column 3 alone
            listed = _listed_before(merged)
            del merged[len(merged) - len(listed):]
            p.regions = [r for q in listed for r in q.regions] + p.regions
            p.items = [x for q in listed for x in q.items] + p.items
        if (
            last is not None and last.role == "task" and p.role == "task" and last.regions
            and not last.cues and (not last.neg_pending or _bare_prohibition(p) and _not_after_place(last))
            and p.cues and not p.regions
            # across a sentence only for "it" or a prohibition: "fire in quadrant I; keep out", "... do not overfly"
            and (last.sentence == p.sentence or p.pronoun or _forbids(p) or elliptic_action(last, p, per_sentence))
            and p.marker is None
        ):
            if p.plural:  # "a mast at (1, 8) and a turbine at (8, 1). Avoid both.": the whole list
                listed = _listed_before(merged)
                del merged[len(merged) - len(listed):]
                last.regions = [r for q in listed for r in q.regions]
                last.items = [x for q in listed for x in q.items]
                merged.append(last)
            last.cues.extend(p.cues)
            last.items.extend(p.items)
            # "Column 3 is busy. Fly not there.": a not left over is never dropped (one beside a
            # prohibition already said adds nothing: "Off limits for the drone, full stop.")
            last.neg_pending |= p.neg_pending and not _forbids(p)
            if _bare_prohibition(p):
                # "Column 10 is the next county, not our warrant. Keep out.": a "not" that met no verb, then a
                # prohibition of no place of its own: the place is forbidden (neither can make it flown)
                last.neg_pending = False
            last.said_until = p.said_until
            last.count = last.count or p.count
            last.only |= p.only
            last.intens += p.intens
            last.factor = p.factor or last.factor
            last.margin = max(last.margin, p.margin)
            continue
        if last is not None and _manner_of(last, p, per_sentence):
            last.cues.extend(p.cues)  # "Go over it twice, slowly.": the manner of the task before
            last.items.extend(p.items)
            last.intens += p.intens
            continue
        if last is not None and last.regions and not p.cues and not p.regions and p.pronoun and p.neg_pending and any(
            c in (Cat.MOVE, Cat.TRANSIT) for c, _, _ in last.cues
        ):
            last.cues.append((Cat.MOVE, True, True))  # "you keep flying over column 1? stop it": avoid it
            last.items.extend(p.items)
            continue
        if last is not None and _heads(last, p):
            last.regions, last.items = p.regions, last.items + p.items  # "Hazard! Cells (1, 8), (2, 8): tanks."
            last.sentence = p.sentence
            continue
        if last is not None and _repeats(last, p):
            last.items.extend(p.items)  # "rows 0 to 2 were done; skip those", "danger at X; keep out"
            last.cues.extend(p.cues)
            last.count = last.count or p.count
            last.margin = max(last.margin, p.margin)  # "Avoid the mast at X. Stay 2 cells clear of it." (R2 s21)
            last.said_until = p.said_until
            continue
        if last is not None and _refers_back(last, p):
            p.regions = list(last.regions)  # "... the rectangle (5, 5)-(9, 9). Scan it meticulously."
            excepted = [x for x in last.excepts if isinstance(x, Region)]
            if excepted:  # "fly fast over all of it bar the bottom two rows; those you search": the exception
                p.regions = list(excepted)
            elif p.plural:  # "a mast at (1, 8) and a turbine at (8, 1). Avoid both.": the whole list
                p.regions = [r for q in _listed_before(merged) for r in q.regions]
                del merged[len(merged) - len(_listed_before(merged)):]
        merged.append(p)
    return merged


def check_counts(phrases: list[_Phrase], width: int, height: int) -> None:
    """A counted pronoun ("avoid those three rows") must count what it stands for: where the
    places said before are not that many rows / columns / cells / places, refuse (avoiding two
    rows for "those three rows" may fly over the third)."""
    for p in phrases:
        if p.count is None or not p.regions:
            continue  # no place to stand for: refused later as a pronoun with nothing before it
        n, unit = p.count
        regs = [r for r in p.regions if isinstance(r, Region)]
        cells = {c for r in regs for c in r.cells}
        if unit == "cell":
            found: int | None = len(cells)
        elif unit == "region":  # a list read as one region is named "A and B"
            found = sum(len(r.name.split(" and ")) for r in regs)
        else:
            axis = 1 if unit == "row" else 0
            lines = {c[axis] for c in cells}
            span = range(width if unit == "row" else height)
            whole = {((x, y) if unit == "row" else (y, x)) for y in lines for x in span}
            found = len(lines) if whole == cells else None
        if len(regs) < len(p.regions) or found != n:
            said = "not whole " + unit + "s" if found is None else f"{found} {unit}{'s' * (found != 1)}"
            raise InstructionError(f"'{n} {unit}s' does not match what was named before ({said}); "
                                   f"name the {unit}s again, e.g. 'avoid rows 2, 3 and 4'")


def _plural_after_own_place(last: _Phrase, p: _Phrase) -> bool:
    """``p`` names a place, then a plural pronoun after its cue ("column 3 is cows, avoid both"),
    and ``last`` is a place said with no action in the same sentence: the pronoun is the list."""
    regs = [x.start for x in p.items if x.kind is It.REGION]
    return (p.plural and bool(p.regions) and bool(p.cues) and bool(regs) and p.pronoun_at > max(regs)
            and last.role == p.role == "task" and bool(last.regions) and not last.cues and not last.neg_pending
            and last.sentence == p.sentence and last.marker is None and p.marker is None and not p.excepts)


def _manner_of(last: _Phrase, p: _Phrase, per_sentence: Counter[int]) -> bool:
    """``p`` is a manner alone (adverbs, no verb, no place, no negation) said after a task of flying
    in the same sentence, or as a sentence of its own right after it ("Search row 7. Carefully.", "Row 7.
    Slow. Careful."; read before as a careful search of the whole field): it is that task's manner, not a
    task over the whole field."""
    flying = bool(last.cues) and not any(c in (Cat.AVOID, Cat.SKIP, Cat.STAY) or n for c, n, _ in last.cues)
    alone = last.said_until == p.sentence - 1 and per_sentence[p.sentence] == 1 and not p.has_unknown
    return (last.role == p.role == "task" and flying and (bool(last.regions) or last.pronoun)
            and (last.said_until == p.sentence or alone) and bool(p.cues) and not p.regions and not p.pronoun
            and not p.neg_pending and p.marker is None and not p.only
            and all(c in (Cat.FOCUS, Cat.RAPID) and not n and not v for c, n, v in p.cues))


def _listed_before(merged: list[_Phrase]) -> list[_Phrase]:
    """The phrases of places with no action said one after another, in the sentence of the last or in
    the sentences just before it ("Electric fence: column 0. Horses: quadrant II. Avoid both.")."""
    out: list[_Phrase] = []
    for q in reversed(merged):
        said = out[0].sentence if out else merged[-1].sentence
        if q.cues or q.neg_pending or not q.regions or q.role != "task" or q.sentence not in (said, said - 1):
            break
        out.insert(0, q)
    return out or merged[-1:]


def _refers_back(last: _Phrase, p: _Phrase) -> bool:
    """``p`` asks something of "it" / "there" and names no region: the region ``last`` named."""
    return (last.role == p.role == "task" and bool(last.regions) and p.pronoun and bool(p.cues)
            and not p.regions and not p.excepts and p.marker is None)


def _bare_prohibition(p: _Phrase) -> bool:
    """``p`` is a prohibition alone: avoid cues and no place, pronoun, exception, order or negation of its own
    ("Keep out.", "Avoid.", "Remain well clear."): it can only forbid the place said before it."""
    return (bool(p.cues) and all(c is Cat.AVOID and not n for c, n, _ in p.cues) and not p.regions and not p.pronoun
            and not p.excepts and not p.neg_pending and p.marker is None)


def _not_after_place(p: _Phrase) -> bool:
    """``p``'s "not" comes after its one place, with no exception ("Row 9 is the orchard, not our land"): it is
    said of the place. Not "Not row 3 but row 5" (the place after "but" is the one meant) nor ", not row 5"."""
    regions = [x.start for x in p.items if x.kind is It.REGION]
    negs = [x.start for x in p.items if x.kind is It.NEG]
    return len(p.regions) == 1 and not p.excepts and bool(regions) and bool(negs) and min(negs) > max(regions)


def _forbids(p: _Phrase) -> bool:
    """``p`` says a prohibition: an avoid cue or a negated movement ("do not overfly")."""
    return any(c is Cat.AVOID and not n or n and c in (Cat.MOVE, Cat.TRANSIT) for c, n, _ in p.cues)


def _heads(last: _Phrase, p: _Phrase) -> bool:
    """``last`` is a sentence of a hazard word alone ("Hazard!", "Danger:") and ``p``, the next
    sentence, names the place with no action of its own: the warning is about it."""
    return (last.role == p.role == "task" and not last.regions and bool(last.cues) and all(
        c is Cat.AVOID and not n and not v for c, n, v in last.cues) and bool(p.regions) and not p.cues
        and not p.neg_pending and p.sentence == last.sentence + 1 and p.marker is None)


def _repeats(last: _Phrase, p: _Phrase) -> bool:
    """``p`` only says again, of the region just named, what ``last`` said of it: no region of
    its own, a pronoun or a prohibition, and the same kind as ``last``'s."""
    if not (last.role == p.role == "task" and last.regions and p.cues and not p.regions and not p.excepts):
        return False
    if not (p.pronoun or all(c is Cat.AVOID for c, _, _ in p.cues) or _forbids(p)) or p.marker is not None:
        return False
    try:
        kinds = _phrase_kind(last, ""), _phrase_kind(p, "")
    except InstructionError:
        return False
    if kinds == (DirectiveKind.SKIP, DirectiveKind.AVOID) and (p.pronoun or _bare_prohibition(p)):
        # "do not search X and never enter it", "(2, 8), our insurance doesn't cover it. Avoid.": the prohibition
        # holds, X is avoided (a bare "Avoid." has no place but the one said with no other task before it)
        return True
    if kinds == (DirectiveKind.RAPID, DirectiveKind.SKIP) and all(n and c in (Cat.SEARCH, Cat.FOCUS) for c, n, _ in p.cues):
        return True  # "zip across X, don't sweep it": the quick pass holds
    return kinds[0] is not None and kinds[0] == kinds[1]


_SCOPE_WORDS = {"in", "within", "inside", "for"}


def _apply_scopes(phrases: list[_Phrase], toks: list[Token]) -> list[_Phrase]:
    """"In the west half, focus on rows 0 to 2": a sentence that opens with "in REGION," scopes the
    task after it to that region (the rows within the west half); never a prohibition."""
    out: list[_Phrase] = []
    for p in phrases:
        last = out[-1] if out else None
        _all_of_it_except(p, toks)
        if last is not None and _scopes(last, p, toks):
            scope = R.union([x for x in last.regions if isinstance(x, Region)])
            if _forbids(p):
                if all(isinstance(x, Region) and x.cells <= scope.cells for x in p.regions):
                    p.items = last.items + p.items  # "in the north half, keep off row 7": row 7, whole
                    out[-1] = p
                else:
                    out.append(p)  # never narrowed: "in quadrant 3, avoid column 1" avoids it all
                continue
            inner = [Region(f"{x.name} in {scope.name}", x.cells & scope.cells) for x in p.regions if isinstance(x, Region)]
            if any(not x.cells for x in inner):
                raise InstructionError(f"'{_words(toks, p)}' names no cell inside {scope.name}")
            p.regions = list(inner)
            p.items = last.items + p.items
            out[-1] = p
            continue
        out.append(p)
    return out


def _all_of_it_except(p: _Phrase, toks: list[Token]) -> None:
    """"skip the north half, all of it except column 5": "all of it" is the region just named
    again, so the exception is that region's, not a second task over the whole field."""
    if len(p.regions) < 2 or not p.excepts:
        return
    for x in p.items:
        words = [t.text for t in toks[x.start:x.end]]
        if x.kind.value == "region" and words in (["all", "of", "it"], ["all", "of", "that"], ["it", "all"]):
            p.regions = [r for i, r in enumerate(p.regions) if i == 0 or r != x.value]
            return


def _scopes(last: _Phrase, p: _Phrase, toks: list[Token]) -> bool:
    if not (last.role == p.role == "task" and last.regions and not last.cues and not last.neg_pending
            and p.cues and p.regions and last.sentence == p.sentence and last.items and p.marker is None):
        return False
    if not all(isinstance(x, Region) for x in last.regions + p.regions):
        return False
    a = last.items[0].start
    lead = a - 1
    while lead >= 0 and toks[lead].text in ("the", "a"):
        lead -= 1
    return lead >= 0 and toks[lead].text in _SCOPE_WORDS and (lead == 0 or toks[lead - 1].text in _SEPARATORS_SCOPE)


_SEPARATORS_SCOPE = _SEPARATORS | {":"}


def _words(toks: list[Token], p: _Phrase) -> str:
    return " ".join(t.text for t in toks[p.items[0].start:p.items[-1].end]) if p.items else ""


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
