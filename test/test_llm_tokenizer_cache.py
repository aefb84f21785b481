"""The disk cache of the built Qwen3 tokenizer core: reused across processes, keyed by the ranks
file's hash, whole under concurrent writers, rebuilt (one warning) when damaged."""

from __future__ import annotations

import threading

import pytest
from log_capture import logged

from skypilot.llm import tokenizer as T


@pytest.fixture
def cache(monkeypatch, tmp_path):
    """An empty cache directory (XDG_CACHE_HOME), the in-process cache cleared around the test."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    T._qwen_core.cache_clear()
    yield tmp_path / "xdg" / "skypilot"
    T._qwen_core.cache_clear()


@pytest.fixture(scope="module")
def real_core() -> tuple[str, str]:
    """(ranks path, its built core JSON): from the default cache once it is warm."""
    path = str(T.qwen_tiktoken_path())
    return path, T._qwen_core(path)


def _no_build(path):
    raise AssertionError(f"built again from {path}: the cache was not used")


def test_a_built_core_is_cached_and_a_new_process_reads_it_back(cache, real_core, monkeypatch):
    path, text = real_core
    monkeypatch.setattr(T, "_build_qwen_core", lambda _p: text)  # the real core, without 10 s of build
    assert T._qwen_core(path) == text
    (file,) = cache.glob("qwen3-core-*.json")
    T._qwen_core.cache_clear()  # as a new process
    monkeypatch.setattr(T, "_build_qwen_core", _no_build)
    assert T._qwen_core(path) == text
    from tokenizers import Tokenizer

    core = Tokenizer.from_str(T._qwen_core(path))  # what qwen_tokenizer wraps
    assert [core.token_to_id(t) for t in ("<|im_end|>", "</think>")] == [151645, 151668]
    assert sorted(p.name for p in cache.iterdir()) == [file.name, file.name + ".lock"]  # no temp file left


def test_the_key_is_the_ranks_files_content(cache, tmp_path):
    a, b, a2 = tmp_path / "a.tiktoken", tmp_path / "b.tiktoken", tmp_path / "a2.tiktoken"
    a.write_text("IQ== 0\n")
    b.write_text("Ig== 0\n")
    a2.write_text("IQ== 0\n")
    assert T._core_cache_file(str(a)) == T._core_cache_file(str(a2)) != T._core_cache_file(str(b))
    assert T._core_cache_file(str(a)).parent == cache


@pytest.mark.parametrize("damage", [b"", b"garbage", "truncated"])
def test_a_damaged_cache_is_rebuilt_with_one_warning(cache, real_core, monkeypatch, damage):
    path, text = real_core
    file = T._core_cache_file(path)
    file.parent.mkdir(parents=True)
    T._write_core_cache(file, text)
    whole = file.read_bytes()
    file.write_bytes(whole[: len(whole) // 2] if damage == "truncated" else damage)
    built = []
    monkeypatch.setattr(T, "_build_qwen_core", lambda p: built.append(p) or text)
    with logged("skypilot.llm.tokenizer") as messages:
        assert T._qwen_core(path) == text
    assert built == [path]
    (line,) = messages
    assert str(file) in line and "damaged" in line
    assert file.read_bytes() == whole  # rewritten whole


def test_writers_at_once_leave_a_whole_file_readers_never_see_a_partial_one(cache, tmp_path):
    file = cache / "qwen3-core-test.json"
    file.parent.mkdir(parents=True)
    texts = ["a" * 3_000_000, "b" * 3_000_000]
    stop, seen, bad = threading.Event(), [], []

    def write(text: str) -> None:
        for _ in range(15):
            T._write_core_cache(file, text)

    def read() -> None:
        while not stop.is_set():
            got = T._read_core_cache(file)
            (seen if got in texts else bad).append(None if got in texts else (got or "")[:20])

    writers = [threading.Thread(target=write, args=(t,)) for t in texts]
    reader = threading.Thread(target=read)
    T._write_core_cache(file, texts[0])
    reader.start()
    for w in writers:
        w.start()
    for w in writers:
        w.join()
    stop.set()
    reader.join()
    assert not bad and seen
    assert T._read_core_cache(file) in texts
    assert [p.name for p in cache.iterdir()] == [file.name]


def test_an_unwritable_cache_only_costs_the_build(monkeypatch, tmp_path, real_core):
    path, text = real_core
    blocked = tmp_path / "a-file"
    blocked.write_text("not a directory")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocked))
    T._qwen_core.cache_clear()
    monkeypatch.setattr(T, "_build_qwen_core", lambda _p: text)
    try:
        assert T._qwen_core(path) == text
    finally:
        T._qwen_core.cache_clear()


def test_a_second_process_waits_for_the_first_ones_build_and_reads_its_cache(cache, real_core, monkeypatch):
    """The first builder is stood in for by this test holding the build lock (flock locks are per
    open file, so they exclude a thread of the same process too)."""
    import fcntl
    import os

    path, text = real_core
    file = T._core_cache_file(path)
    file.parent.mkdir(parents=True)
    held = os.open(file.with_name(file.name + ".lock"), os.O_RDWR | os.O_CREAT)
    fcntl.flock(held, fcntl.LOCK_EX)
    built, got = [], []
    monkeypatch.setattr(T, "_build_qwen_core", lambda p: built.append(p) or text)
    real_read, looked = T._read_core_cache, threading.Event()

    def read(f, *args, **kwargs):
        found = real_read(f, *args, **kwargs)
        looked.set()  # the second process found no cache: next it would build (or wait)
        return found

    monkeypatch.setattr(T, "_read_core_cache", read)
    second = threading.Thread(target=lambda: got.append(T._qwen_core(path)))
    second.start()
    assert looked.wait(timeout=60)
    T._write_core_cache(file, text)  # the first builder's result, then its lock freed
    fcntl.flock(held, fcntl.LOCK_UN)
    os.close(held)
    second.join(timeout=60)
    assert got == [text] and built == []
