"""Misspelled prohibition words, for the guard: "pls avoiid the shed" forbids the shed as "avoid"
does. The guard reads with its own rules, but a typo the rule reader corrects into a prohibition
must be a prohibition to the guard too, or a model's reading that does not avoid the place would
pass it. So each unknown word is put through the rule reader's own correction
(:func:`skypilot.instruction.spelling.correct_word`) and replaced where, and only where, it becomes a
word that can forbid a place; every other word stays as written (the guard may only refuse more).
"""

from __future__ import annotations

import re

from skypilot.instruction.spelling import correct_word

# Words the guard's cues and PROHIBITION are made of (one typo of any forbids as the word does).
_FORBIDDING_WORDS = re.compile(
    r"(?:avoid\w*|keep|stay|steer|off|away|out|clear|never|no|not|nothing|danger\w*|hazard\w*|prohibit\w*"
    r"|forbid\w*|restrict\w*|ban|banned|barred|limits?|enter|overfly|exclude\w*|untouched)")
_WORD = re.compile(r"[A-Za-z]{3,}")


def _respelled(m: re.Match[str]) -> str:
    word = m.group(0)
    fixed = correct_word(word.lower())
    return fixed if fixed is not None and _FORBIDDING_WORDS.fullmatch(fixed) else word


def prohibitions_respelled(text: str) -> str:
    """``text`` with each misspelled prohibition word ("avoiid", "nevr", "kepp ... of") spelled right."""
    return _WORD.sub(_respelled, text)


__all__ = ["prohibitions_respelled"]
