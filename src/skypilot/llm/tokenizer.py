"""Tokenizers for the models Skypilot runs: a small domain tokenizer for models trained here,
the real Qwen vocabulary for checks, and the move-token lookup both share.

The domain tokenizer is character level over a fixed character set (printable ASCII, newline,
tab) plus one merged token per move after a space (`` N`` `` E`` `` S`` `` W``), so every move
of a plan ``N E E S`` is one token whatever the tokenizer, as with Qwen's BPE. Its chat
template renders exactly as Qwen3's does in non-thinking mode: ChatML, the last assistant turn
(and the generation prompt with ``enable_thinking=False``) opens with the empty think block
``<think>\\n\\n</think>\\n\\n``. Built from constants only: the same ids on every machine.

:func:`qwen_tokenizer` builds Qwen's byte-level BPE offline from the ranks that the ``dashscope``
package ships (``dashscope/resources/qwen.tiktoken``), with Qwen3's special-token ids. The built
core (its JSON, about 7 MB, ten seconds of CPU) is kept in a disk cache keyed by the ranks file's
hash and the ``tokenizers`` version: ``$XDG_CACHE_HOME/skypilot``, else the virtual environment's
``cache/skypilot``, else ``~/.cache/skypilot``. It is written to a temp file and renamed (two
processes at once each leave a whole file), carries its own checksum (a damaged one is rebuilt,
with one warning), and is only an optimisation: where it cannot be written the core is built.
"""

from __future__ import annotations

import contextlib
import fcntl
import functools
import hashlib
import logging
import os
import sys
import tempfile
import time
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

from skypilot.errors import RefusedInputError
from skypilot.llm import prompts
from skypilot.llm.prompts import MOVE_LETTERS

IM_START, IM_END, ENDOFTEXT, THINK, END_THINK = "<|im_start|>", "<|im_end|>", "<|endoftext|>", "<think>", "</think>"
UNK = "<unk>"
SPECIAL_TOKENS: tuple[str, ...] = (ENDOFTEXT, IM_START, IM_END, THINK, END_THINK, UNK)
# Every character prompts.py can emit (the map, the legend, numbers, instructions) and then
# some: printable ASCII. Anything else (an operator's "é") becomes <unk> after NFKC.
CHARSET: tuple[str, ...] = ("\n", "\t", *(chr(c) for c in range(32, 127)))
MOVE_TOKENS: tuple[str, ...] = tuple(" " + m for m in MOVE_LETTERS)
EMPTY_THINK = "<think>\n\n</think>\n\n"

# Qwen3's chat template (tokenizer_config.json of Qwen/Qwen3-*) for system / user / assistant
# turns, tool calls left out. Kept verbatim in its branches so that the text our models train
# on is the text a Qwen3 tokenizer renders: an assistant turn after the last user turn gets the
# (possibly empty) think block, earlier ones do not; the generation prompt gets the empty block
# only when ``enable_thinking`` is false.
CHAT_TEMPLATE = (
    "{%- if messages[0].role == 'system' %}"
    "{{- '<|im_start|>system\\n' + messages[0].content + '<|im_end|>\\n' }}"
    "{%- endif %}"
    "{%- set ns2 = namespace(found=false, last_query_index=messages|length - 1) %}"
    "{%- for message in messages[::-1] %}"
    "{%- set index = (messages|length - 1) - loop.index0 %}"
    "{%- if not ns2.found and message.role == 'user' %}"
    "{%- set ns2.found = true %}{%- set ns2.last_query_index = index %}"
    "{%- endif %}"
    "{%- endfor %}"
    "{%- for message in messages %}"
    "{%- if message.content is string %}{%- set content = message.content %}{%- else %}{%- set content = '' %}{%- endif %}"
    "{%- if (message.role == 'user') or (message.role == 'system' and not loop.first) %}"
    "{{- '<|im_start|>' + message.role + '\\n' + content + '<|im_end|>' + '\\n' }}"
    "{%- elif message.role == 'assistant' %}"
    "{%- set reasoning_content = '' %}"
    "{%- if message.reasoning_content is string %}{%- set reasoning_content = message.reasoning_content %}"
    "{%- elif '</think>' in content %}"
    "{%- set reasoning_content = content.split('</think>')[0].rstrip('\\n').split('<think>')[-1].lstrip('\\n') %}"
    "{%- set content = content.split('</think>')[-1].lstrip('\\n') %}"
    "{%- endif %}"
    "{%- if loop.index0 > ns2.last_query_index %}"
    "{%- if loop.last or (not loop.last and reasoning_content) %}"
    "{{- '<|im_start|>' + message.role + '\\n<think>\\n' + reasoning_content.strip('\\n') + '\\n</think>\\n\\n' + content.lstrip('\\n') }}"
    "{%- else %}{{- '<|im_start|>' + message.role + '\\n' + content }}{%- endif %}"
    "{%- else %}{{- '<|im_start|>' + message.role + '\\n' + content }}{%- endif %}"
    "{{- '<|im_end|>\\n' }}"
    "{%- endif %}"
    "{%- endfor %}"
    "{%- if add_generation_prompt %}"
    "{{- '<|im_start|>assistant\\n' }}"
    "{%- if enable_thinking is defined and enable_thinking is false %}{{- '<think>\\n\\n</think>\\n\\n' }}{%- endif %}"
    "{%- endif %}"
)


class TokenizerError(RefusedInputError):
    """A tokenizer that cannot serve Skypilot (a move is not one token, no chat template)."""


def domain_vocab() -> dict[str, int]:
    """Token -> id: special tokens first (0..5), then the characters, then the four moves."""
    tokens = [*SPECIAL_TOKENS, *CHARSET, *MOVE_TOKENS]
    assert len(set(tokens)) == len(tokens)
    return {t: i for i, t in enumerate(tokens)}


def build_domain_tokenizer(model_max_length: int = 4096) -> Any:
    """The domain tokenizer as a ``transformers`` fast tokenizer (about 105 tokens)."""
    from tokenizers import AddedToken, Tokenizer, decoders, normalizers
    from tokenizers.models import BPE
    from transformers import PreTrainedTokenizerFast

    vocab = domain_vocab()
    # BPE with one merge per move: " " + "N" -> " N". No pre-tokenizer, so the merge applies
    # wherever a space precedes a move letter; every other character stays one token.
    merges = [(" ", m) for m in MOVE_LETTERS]
    core = Tokenizer(BPE(vocab=vocab, merges=merges, unk_token=UNK, fuse_unk=False))
    core.normalizer = normalizers.Sequence([normalizers.NFKD(), normalizers.StripAccents()])  # "é" -> "e"
    core.decoder = decoders.Fuse()
    core.add_special_tokens([AddedToken(t, special=True, normalized=False) for t in SPECIAL_TOKENS])
    tok = PreTrainedTokenizerFast(
        tokenizer_object=core,
        bos_token=None,
        eos_token=IM_END,
        pad_token=ENDOFTEXT,
        unk_token=UNK,
        additional_special_tokens=[IM_START, THINK, END_THINK],
        model_max_length=model_max_length,
        padding_side="left",  # batched generation appends on the right
        clean_up_tokenization_spaces=False,
    )
    tok.chat_template = CHAT_TEMPLATE
    return tok


def save_tokenizer(tok: Any, out_dir: str | Path) -> Path:
    """``save_pretrained`` plus portability: the class is recorded as ``PreTrainedTokenizerFast``
    (transformers 5 writes its internal ``TokenizersBackend``, which 4.x and vLLM builds on it
    cannot resolve) and the chat template is also stored inside tokenizer_config.json (older
    readers do not look for chat_template.jinja)."""
    import json

    out = Path(out_dir)
    tok.save_pretrained(str(out))
    cfg_path = out / "tokenizer_config.json"
    cfg = json.loads(cfg_path.read_text(encoding="utf-8"))
    cfg["tokenizer_class"] = "PreTrainedTokenizerFast"
    if tok.chat_template:
        cfg["chat_template"] = tok.chat_template
    cfg_path.write_text(json.dumps(cfg, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
    return out


def save_domain_tokenizer(out_dir: str | Path) -> Any:
    tok = build_domain_tokenizer()
    save_tokenizer(tok, out_dir)
    return tok


# --- the moves as token ids --------------------------------------------------------------------
def _single_id(tokenizer: Any, text: str) -> int | None:
    ids = tokenizer.encode(text, add_special_tokens=False)
    if len(ids) != 1 or ids[0] == getattr(tokenizer, "unk_token_id", None):
        return None
    # The one token must say the letter (an <unk> or a byte fallback does not).
    return int(ids[0]) if tokenizer.decode(ids).strip() == text.strip() else None


def move_token_ids(tokenizer: Any, *, strict: bool = True) -> dict[str, tuple[int, ...]]:
    """For each move letter, the token ids that mean exactly that move: first the id of
    ``" N"`` (a move after a move), then of ``"N"`` (the first move of an answer), then any
    other vocabulary entry that decodes to the letter with only whitespace around it (a BPE
    vocabulary has ``"\\nN"``, ``"  N"``, ...). Works for the domain tokenizer and for Qwen's.
    ``strict``: raise :class:`TokenizerError` when ``" N"`` or ``"N"`` is not a single token
    (a constrained decoder cannot mask such a tokenizer move by move)."""
    out: dict[str, tuple[int, ...]] = {}
    problems = []
    vocab = tokenizer.get_vocab()
    special = set(getattr(tokenizer, "all_special_ids", []) or [])
    for m in MOVE_LETTERS:
        spaced, bare = _single_id(tokenizer, " " + m), _single_id(tokenizer, m)
        if spaced is None:
            problems.append(f"' {m}' is not one token meaning {m}")
        if bare is None:
            problems.append(f"'{m}' is not one token meaning {m}")
        ids = [i for i in (spaced, bare) if i is not None]
        # Other spellings: short raw tokens ending in the letter (byte-level "ĠN", "ĊN").
        for raw, i in vocab.items():
            if i in special or i in ids or len(raw) > 4 or not raw.endswith(m):
                continue
            text = tokenizer.decode([i])
            if text.strip() == m and text != m:
                ids.append(int(i))
        out[m] = tuple(ids[:2]) + tuple(sorted(ids[2:]))
    if strict and problems:
        raise TokenizerError("tokenizer cannot encode the move alphabet one token per move: " + "; ".join(problems))
    return out


def check_chat_template(tokenizer: Any) -> str:
    """The generation prompt of a two-message chat rendered with ``enable_thinking=False``;
    raises :class:`TokenizerError` when the tokenizer has no chat template."""
    if not getattr(tokenizer, "chat_template", None):
        raise TokenizerError("tokenizer has no chat template (chat_template in tokenizer_config.json)")
    return tokenizer.apply_chat_template(
        [{"role": "system", "content": "s"}, {"role": "user", "content": "u"}],
        tokenize=False, add_generation_prompt=True, enable_thinking=False,
    )


# --- Qwen's vocabulary, offline ------------------------------------------------------------------
# Qwen2/Qwen3's pre-tokenizer: digits one by one, letter runs with one leading non-letter.
QWEN_PATTERN = (r"(?i:'s|'t|'re|'ve|'m|'ll|'d)|[^\r\n\p{L}\p{N}]?\p{L}+|\p{N}| ?[^\s\p{L}\p{N}]+[\r\n]*"
                r"|\s*[\r\n]+|\s+(?!\S)|\s+")
# Qwen3's added tokens, in id order from 151643 (<|endoftext|>) to 151668 (</think>).
QWEN_SPECIAL_TOKENS: tuple[str, ...] = (
    "<|endoftext|>", "<|im_start|>", "<|im_end|>", "<|object_ref_start|>", "<|object_ref_end|>",
    "<|box_start|>", "<|box_end|>", "<|quad_start|>", "<|quad_end|>", "<|vision_start|>",
    "<|vision_end|>", "<|vision_pad|>", "<|image_pad|>", "<|video_pad|>", "<tool_call>",
    "</tool_call>", "<|fim_prefix|>", "<|fim_middle|>", "<|fim_suffix|>", "<|fim_pad|>",
    "<|repo_name|>", "<|file_sep|>", "<tool_response>", "</tool_response>", "<think>", "</think>",
)
QWEN_FIRST_SPECIAL_ID = 151643


def qwen_tiktoken_path() -> Path:
    """dashscope's copy of Qwen's BPE ranks; TokenizerError when the package is missing."""
    try:
        import dashscope
    except ImportError:
        raise TokenizerError("the Qwen vocabulary comes from the 'dashscope' package (pip install dashscope)") from None
    path = Path(os.path.dirname(dashscope.__file__)) / "resources" / "qwen.tiktoken"
    if not path.is_file():
        raise TokenizerError(f"{path} is missing from the dashscope package")
    return path


def _build_qwen_core(path: str) -> str:
    from tokenizers import AddedToken
    from transformers.convert_slow_tokenizer import TikTokenConverter

    core = TikTokenConverter(vocab_file=path, pattern=QWEN_PATTERN).converted()
    n = core.get_vocab_size(with_added_tokens=False)
    if n != QWEN_FIRST_SPECIAL_ID:
        raise TokenizerError(f"{path} holds {n} BPE ranks, Qwen's vocabulary has {QWEN_FIRST_SPECIAL_ID}")
    from tokenizers import normalizers
    core.normalizer = normalizers.NFC()
    core.add_special_tokens([AddedToken(t, special=True, normalized=False) for t in QWEN_SPECIAL_TOKENS])
    return str(core.to_str())


def cache_dir() -> Path:
    """Where built artefacts are kept between processes (never the repository's tracked files)."""
    if os.environ.get("XDG_CACHE_HOME"):
        return Path(os.environ["XDG_CACHE_HOME"]) / "skypilot"
    if sys.prefix != sys.base_prefix:  # a virtual environment: beside the packages it built from
        return Path(sys.prefix) / "cache" / "skypilot"
    return Path.home() / ".cache" / "skypilot"


def _core_cache_file(path: str) -> Path:
    """The cache file of the core built from the ranks at ``path``: named by the ranks' hash and
    what else shapes the JSON (the pattern, the special tokens, the tokenizers version)."""
    import tokenizers

    key = hashlib.sha256(Path(path).read_bytes())
    key.update(repr((QWEN_PATTERN, QWEN_SPECIAL_TOKENS, tokenizers.__version__)).encode())
    return cache_dir() / f"qwen3-core-{key.hexdigest()[:24]}.json"


def _read_core_cache(file: Path, say_damage: bool = True) -> str | None:
    """The cached JSON, None when absent; a file whose checksum line does not match its body is
    said (one warning unless not ``say_damage``) and treated as absent."""
    try:
        raw = file.read_bytes()
    except OSError:
        return None
    digest, _, body = raw.partition(b"\n")
    if hashlib.sha256(body).hexdigest().encode() == digest:
        with contextlib.suppress(UnicodeDecodeError):
            return body.decode("utf-8")
    if say_damage:
        logging.getLogger(__name__).warning("%s: damaged tokenizer cache, rebuilt", file)
    return None


def _write_core_cache(file: Path, text: str) -> None:
    """Write ``file`` whole or not at all (temp file, then rename); failures are ignored."""
    body = text.encode("utf-8")
    try:
        file.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=file.parent, prefix=file.name + ".", suffix=".tmp")
    except OSError:
        return
    try:
        with os.fdopen(fd, "wb") as out:
            os.fchmod(out.fileno(), 0o644)  # mkstemp's 0o600: other users of a shared venv may read it
            out.write(hashlib.sha256(body).hexdigest().encode() + b"\n" + body)
        os.replace(tmp, file)
    except OSError:
        with contextlib.suppress(OSError):
            os.unlink(tmp)


BUILD_WAIT_S = 300.0  # past this a process builds beside a slow (or hung) one instead of waiting


@contextlib.contextmanager
def _build_lock(file: Path) -> Iterator[None]:
    """Held while this process builds ``file``'s core, so that a second process (another pytest
    worker) waits and reads the cache instead of building beside it; not held where the lock
    file cannot be made, or after BUILD_WAIT_S of waiting. The kernel frees it with its process."""
    try:
        file.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(file.with_name(file.name + ".lock"), os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    except OSError:
        yield
        return
    try:
        deadline = time.monotonic() + BUILD_WAIT_S
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    break
                time.sleep(0.2)
            except OSError:
                break
        yield
    finally:
        os.close(fd)


@functools.lru_cache(maxsize=2)
def _qwen_core(path: str) -> str:
    """The core's JSON for the ranks at ``path``: from the disk cache, else built and cached."""
    try:
        file: Path | None = _core_cache_file(path)
    except (OSError, RuntimeError, KeyError):  # ranks unreadable (the build says so), or no home dir
        file = None
    if file is None:
        return _build_qwen_core(path)
    text = _read_core_cache(file)
    if text is None:
        with _build_lock(file):
            text = _read_core_cache(file, say_damage=False)  # another process may have built it meanwhile
            if text is None:
                text = _build_qwen_core(path)
                _write_core_cache(file, text)
    return text


def qwen_tokenizer(path: str | Path | None = None) -> Any:
    """Qwen3's tokenizer (151,669 tokens, <|im_end|> = 151645, </think> = 151668) with the chat
    template above, built offline from the BPE ranks. A few seconds the first time per process."""
    from tokenizers import Tokenizer
    from transformers import PreTrainedTokenizerFast

    core = Tokenizer.from_str(_qwen_core(str(path or qwen_tiktoken_path())))
    tok = PreTrainedTokenizerFast(
        tokenizer_object=core, eos_token=IM_END, pad_token=ENDOFTEXT, bos_token=None,
        additional_special_tokens=[t for t in QWEN_SPECIAL_TOKENS if t not in (IM_END, ENDOFTEXT)],
        model_max_length=131072, clean_up_tokenization_spaces=False,
    )
    tok.chat_template = CHAT_TEMPLATE
    return tok


def encode_chat(tokenizer: Any, messages: Iterable[dict[str, str]], *, add_generation_prompt: bool) -> str:
    """``messages`` rendered by the tokenizer's template in non-thinking mode (a template that
    does not know ``enable_thinking`` simply ignores it)."""
    return tokenizer.apply_chat_template(list(messages), tokenize=False, add_generation_prompt=add_generation_prompt,
                                         enable_thinking=False)


# Fixed pieces of every A1 prompt (prompts.py), one added token each in the
# from-scratch tokenizer of `skypilot train --config tiny`. A test checks that each one occurs in a prompt.
PROMPT_PHRASES: tuple[str, ...] = (
    prompts.SYSTEM_PROMPT,
    prompts.LEGEND,
    prompts.ANSWER_RULE,
    "Plan the path.",
    "Map: ",
    " cells, top row (y = ",
    ") first, x = 0 at the left; each row starts with its y.",
    "Drone at (",
    " free cells visited.",
    "Instruction: ",
    "cover the whole field",
    "system\n",
    "user\n",
    "assistant\n",
    "<think>\n\n</think>\n\n",
)


def tiny_tokenizer(model_max_length: int = 2048) -> Any:
    """The domain tokenizer with the prompt's fixed phrases as single tokens."""
    from tokenizers import AddedToken  # noqa: PLC0415

    tok = build_domain_tokenizer(model_max_length=model_max_length)
    # Longest first: an added token wins over any shorter one starting at the same place.
    phrases = sorted((p for p in PROMPT_PHRASES if p not in tok.get_vocab()), key=len, reverse=True)
    tok.add_tokens([AddedToken(p, normalized=False, special=False) for p in phrases])
    return tok


__all__ = ["PROMPT_PHRASES", "tiny_tokenizer", "CHARSET", "CHAT_TEMPLATE", "EMPTY_THINK", "MOVE_TOKENS", "SPECIAL_TOKENS", "TokenizerError",
           "build_domain_tokenizer", "check_chat_template", "domain_vocab", "encode_chat", "move_token_ids",
           "qwen_tokenizer", "save_domain_tokenizer", "save_tokenizer"]
