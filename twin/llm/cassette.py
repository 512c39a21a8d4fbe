"""The LLM cassette of docs/spec.md: replay recorded replies, record new ones.

A cassette is a JSON-lines file; each line is ``{"key", "system", "messages", "schema",
"response"}``. The key is the SHA-256 hex digest of the canonical JSON of
``{"system", "messages", "schema"}``: keys sorted, separators ``,`` and ``:``, no
whitespace, non-ASCII characters written as themselves (``ensure_ascii=False``), encoded
as UTF-8.

Replaying never needs a key or a network. A request the cassette lacks is, without a
live backend, appended once to the pending file (``run.jsonl`` -> ``run.jsonl.pending.jsonl``)
and raises ``CassetteMiss``; answering it means appending that line, with ``response``,
to the cassette (``answer_pending`` does it, by key or key prefix). With a live backend (record mode) a miss is sent to it and the answer
appended to the cassette.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
from pathlib import Path
from typing import Any

from twin.errors import LLMError
from twin.input_limits import MAX_LOG_BYTES, read_text_file
from twin.llm.base import LLM, Message


class CassetteMiss(LLMError):
    """The cassette has no reply for a request and no live backend may answer it."""

    def __init__(self, message: str, *, key: str, pending: Path) -> None:
        super().__init__(message)
        # The request's SPEC key.
        self.key = key
        # The file the request was written to.
        self.pending = pending


def canonical_json(value: Any) -> str:
    """SPEC canonical JSON: sorted keys, no whitespace, UTF-8 characters as themselves."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def request_record(
    *, system: str | None, messages: list[Message] | list[dict], schema: dict | None
) -> dict[str, Any]:
    """The ``{"system", "messages", "schema"}`` object of a request."""
    msgs = [m.to_dict() if isinstance(m, Message) else dict(m) for m in messages]
    return {"system": system, "messages": msgs, "schema": schema}


def request_key(*, system: str | None, messages: list[Message] | list[dict], schema: dict | None):
    """The SPEC cassette key of a request: SHA-256 hex of its canonical JSON."""
    record = request_record(system=system, messages=messages, schema=schema)
    return hashlib.sha256(canonical_json(record).encode("utf-8")).hexdigest()


def pending_path(cassette: str | os.PathLike) -> Path:
    """Where unanswered requests of a cassette go: SPEC's ``<cassette>.pending.jsonl``,
    the cassette's whole file name followed by ``.pending.jsonl``."""
    path = Path(cassette)
    return path.with_name(path.name + ".pending.jsonl")


def read_lines(path: Path) -> list[dict[str, Any]]:
    """The JSON objects of a JSON-lines file (none when it does not exist)."""
    if not path.exists():
        return []
    out = []
    text = read_text_file(
        path, what="LLM cassette (JSON lines)", error=LLMError, limit=MAX_LOG_BYTES
    )
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            item = json.loads(line)
        except json.JSONDecodeError as e:
            raise LLMError(
                f"{path} line {number} is not JSON ({e.msg}); fix or delete it"
            ) from None
        except RecursionError:
            raise LLMError(
                f"{path} line {number} is nested too deeply to be a cassette entry; fix or delete it"
            ) from None
        if not isinstance(item, dict) or "messages" not in item:
            raise LLMError(
                f"{path} line {number} is not a cassette entry "
                '({"key", "system", "messages", "schema", "response"}); fix or delete it'
            )
        out.append(item)
    return out


@contextlib.contextmanager
def locked(path: Path):
    """An exclusive lock on ``path`` across processes (``twin bench --jobs``), held on a
    ``<name>.lock`` file beside it (the file itself may be replaced while locked)."""
    import fcntl

    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path.with_name(path.name + ".lock"), "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def _append_line(path: Path, item: dict[str, Any], *, unless_key: bool = False) -> bool:
    """Append one JSON line under the file's lock; with ``unless_key``, not when a line
    with the same key is already there (another process wrote it first). Returns whether
    it was written."""
    with locked(path):
        if unless_key and path.exists():
            if any(i.get("key") == item.get("key") for i in read_lines(path)):
                return False
        with path.open("a", encoding="utf-8") as f:
            f.write(json.dumps(item, ensure_ascii=False) + "\n")
            f.flush()
    return True


def answer_pending(cassette: str | os.PathLike, key: str, response: str) -> None:
    """Answer one pending request: append it, with ``response``, to the cassette.

    The request leaves the pending file. ``key`` may be a unique prefix of the SPEC key
    (the miss message shows the first 12 characters).

    Raises:
        LLMError: no pending request has that key (or the prefix is ambiguous).
    """
    # Imported here for start-up time: it loads shapely, yaml.
    from twin.scene import write_atomically

    path = Path(cassette)
    pending = pending_path(path)
    with locked(pending):
        items = read_lines(pending)
        matches = [i for i in items if str(i.get("key", "")).startswith(key)]
        if len(matches) != 1:
            known = ", ".join(str(i.get("key", ""))[:12] for i in items) or "none"
            raise LLMError(
                f"{pending}: {'no' if not matches else 'more than one'} pending request has "
                f"key {key!r} (pending: {known})"
            )
        (item,) = matches
        _append_line(path, {**item, "response": response})
        rest = [i for i in items if i is not item]
        write_atomically(pending, "".join(json.dumps(i, ensure_ascii=False) + "\n" for i in rest))


class CassetteLLM:
    """Replays (and with ``live``, records) model replies from a SPEC cassette file.

    Args:
        path: The cassette (JSON lines); a missing file is an empty cassette.
        live: A backend that answers misses (record mode), or None (replay only).
        live_hint: A backend spec to suggest in the miss message ("anthropic:MODEL").
        name: The name for reports; default ``cassette:PATH``.
    """

    def __init__(
        self,
        path: str | os.PathLike,
        *,
        live: LLM | None = None,
        live_hint: str | None = None,
        name: str | None = None,
    ) -> None:
        self.path = Path(path)
        self.pending = pending_path(self.path)
        self.live = live
        self.live_hint = live_hint
        self.name = name or f"cassette:{self.path}"
        self.calls = 0
        # Replies seen in this session that came from the cassette (not the live backend).
        self.replayed = 0
        self._index: dict[str, str] | None = None

    def __repr__(self) -> str:
        return f"CassetteLLM(path={str(self.path)!r}, live={self.live!r})"

    def _load(self) -> dict[str, str]:
        if self._index is None:
            index: dict[str, str] = {}
            for number, item in enumerate(read_lines(self.path), start=1):
                if "response" not in item or not isinstance(item["response"], str):
                    raise LLMError(
                        f'{self.path}: entry {number} has no string "response"; answer it '
                        "or move it to the pending file"
                    )
                # The key is recomputed, so a hand-written entry needs no digest; a later
                # entry for the same request wins (a hand correction appended at the end).
                key = request_key(
                    system=item.get("system"),
                    messages=item.get("messages") or [],
                    schema=item.get("schema"),
                )
                index[key] = item["response"]
            self._index = index
        return self._index

    def lookup(
        self, *, system: str | None, messages: list[Message], schema: dict | None = None
    ) -> str | None:
        """The recorded reply of a request, or None."""
        key = request_key(system=system, messages=messages, schema=schema)
        return self._load().get(key)

    def complete(
        self,
        *,
        system: str | None,
        messages: list[Message],
        schema: dict[str, Any] | None = None,
    ) -> str:
        """The recorded reply; on a miss, the live reply (recorded) or CassetteMiss."""
        record = request_record(system=system, messages=messages, schema=schema)
        key = request_key(system=system, messages=messages, schema=schema)
        index = self._load()
        if key in index:
            self.calls += 1
            self.replayed += 1
            return index[key]
        if self.live is not None:
            response = self.live.complete(system=system, messages=messages, schema=schema)
            entry = {"key": key, **record, "response": response, "model": self.live.name}
            if not _append_line(self.path, entry, unless_key=True):
                # Another process recorded it first: its reply is the cassette's.
                response = next(i["response"] for i in read_lines(self.path) if i.get("key") == key)
            index[key] = response
            self.calls += 1
            return response
        self._add_pending(key, record)
        how = (
            f"or record it live with --llm cassette:{self.path}={self.live_hint} --record"
            if self.live_hint
            else "or record it live with --llm cassette:FILE=anthropic:MODEL --record"
        )
        raise CassetteMiss(
            f"the LLM cassette {self.path} has no reply for this request (key {key[:12]}); "
            f"it was written to {self.pending}: answer it by appending that line with a "
            f'"response" field to {self.path}, {how}',
            key=key,
            pending=self.pending,
        )

    def _add_pending(self, key: str, record: dict[str, Any]) -> None:
        _append_line(self.pending, {"key": key, **record}, unless_key=True)
