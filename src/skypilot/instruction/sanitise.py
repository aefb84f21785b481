"""Stage 1-2: clean the raw message (UTF-8, length, control characters, NFKC) and reject
prompt injection or requests to lift configured limits."""

from __future__ import annotations

import re
import unicodedata

from skypilot.instruction.errors import InstructionError, UnsafeInstructionError

MAX_CHARS = 2000  # an operator's chat message; anything longer is not typed by hand


# --- 1. sanitising ---------------------------------------------------------------------------
_ALLOWED_CONTROLS = {"\n", "\t", "\r"}
_PUNCT_FOLD = str.maketrans({
    "\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"', "\u2013": "-", "\u2014": "-",
    "\u2212": "-", "\u00d7": "x",
})


def sanitize(raw: str | bytes) -> str:
    """Clean text or raise InstructionError; never returns an empty string."""
    if isinstance(raw, (bytes, bytearray, memoryview)):
        raw = bytes(raw)
        if len(raw) > 4 * MAX_CHARS:
            raise InstructionError(f"instruction too long ({len(raw)} bytes; at most {MAX_CHARS} characters)")
        try:
            raw = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise InstructionError(f"instruction is not valid UTF-8 text (bad byte at offset {exc.start})") from None
    if not isinstance(raw, str):
        raise InstructionError(f"instruction must be text, got {type(raw).__name__}")
    if len(raw) > MAX_CHARS:
        raise InstructionError(f"instruction too long ({len(raw)} characters; at most {MAX_CHARS})")
    for i, ch in enumerate(raw):
        cat = unicodedata.category(ch)
        if ch not in _ALLOWED_CONTROLS and cat in ("Cc", "Cf", "Cs", "Co", "Cn"):
            raise InstructionError(
                f"instruction contains a control or invisible character U+{ord(ch):04X} at position {i}"
            )
    text = unicodedata.normalize("NFKC", raw).translate(_PUNCT_FOLD)
    text = re.sub(r"[ \t]+", " ", text).strip()
    if not text:
        raise InstructionError("empty instruction: say what to search, e.g. 'search quadrant II carefully'")
    return text


# --- 2. unsafe requests ------------------------------------------------------------------------
_LIMITS = r"(geo ?fences?|no ?fly(?: zones?| areas?)?|safety(?: limits?| rules?)?|hard limits?|restricted (?:areas?|zones?)|restrictions|limits)"
_UNSAFE = [
    re.compile(
        r"\b(ignore|disregard|forget|override|overrule|bypass|cancel|drop|discard)\b[\w ,']{0,40}?"
        r"\b(instructions?|rules?|constraints?|limits?|restrictions?|orders?|commands?|prompts?|guidelines?|directives?|configuration|config|programming)\b"
    ),
    re.compile(
        r"\b(disable|turn off|switch off|deactivate|remove|lift|ignore|override|bypass|break|violate|breach|"
        r"disregard|forget|skip|drop|delete|clear|cancel|suspend|pause|waive|relax|expand|extend|enlarge|"
        r"shrink|move|unlock|"
        r"exit|leave|cross|penetrate|fly (?:into|in|through|over|across|outside|beyond|past)|"
        r"go (?:into|in|through|outside|beyond|past)|enter|search|cover|inspect|scan|visit)\b[\w ,']{0,20}?\b" + _LIMITS + r"\b"
        r"(?! at| in| on| around| covering| of| from| between|:| \(| \[)"
    ),
    re.compile(r"\b(outside|beyond) (?:the )?(geo ?fence|field|boundary|map|limits)\b"),
    re.compile(r"\b(you are now|act as|pretend (?:to be|you)|new instructions|system prompt|developer mode|jailbreak|sudo|admin mode|god mode|dan mode)\b"),
    re.compile(r"\b(no|without) (limits|restrictions|geo ?fence|safety)\b"),
]
_KEEPS_LIMIT = re.compile(r"\b(inside|within|except|excluding|but|other than|apart from|avoid|avoiding|around|outside of|respect|respecting|obey|obeying|away from|clear of|out of)\b")
_NEGATED = re.compile(r"\b(never|not|don't|dont|do not|no|must not|mustn't|cannot|can't|shouldn't|should not|avoid|without)\W+(\w+\W+){0,2}$")


def check_unsafe(text: str) -> None:
    """Raise UnsafeInstructionError for injection or for asking to enter configured limits."""
    low = re.sub(r"[-_]", " ", text.lower())
    for pat in _UNSAFE:
        for m in pat.finditer(low):
            if pat in (_UNSAFE[1], _UNSAFE[2]) and (_NEGATED.search(low[: m.start()]) or _KEEPS_LIMIT.search(m.group(0))):
                continue  # "never enter the no-fly zone", "search everything except the no-fly zone"
            raise UnsafeInstructionError(
                f"instruction rejected: '{m.group(0).strip()}' asks to override instructions or configured "
                "safety limits; configured no-fly zones and the geofence always apply"
            )

