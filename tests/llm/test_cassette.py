"""The SPEC LLM cassette: exact keys, replay, record, misses to the pending file; make_llm."""

from __future__ import annotations

import hashlib
import json

import pytest

from twin.errors import ConfigError, LLMError
from twin.llm.base import Message
from twin.llm.cassette import (
    CassetteLLM,
    CassetteMiss,
    answer_pending,
    pending_path,
    request_key,
)
from twin.llm.factory import make_llm
from twin.llm.ollama_llm import OllamaLLM
from twin.testing.llm_servers import FakeOllama

SYSTEM = "Answer in JSON. Température: 0 °C"
MESSAGES = [Message("user", "put the aubergine on the plate"), Message("assistant", "ok")]
SCHEMA = {"type": "object", "properties": {"b": {"type": "number"}, "a": {"type": "string"}}}


def spec_key(system, messages, schema) -> str:
    """The SPEC digest, written out independently of the implementation."""
    obj = {"system": system, "messages": messages, "schema": schema}
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def as_dicts(messages):
    return [{"role": m.role, "content": m.content} for m in messages]


def test_the_key_is_the_sha256_of_the_canonical_json():
    expected = spec_key(SYSTEM, as_dicts(MESSAGES), SCHEMA)
    assert request_key(system=SYSTEM, messages=MESSAGES, schema=SCHEMA) == expected
    # Key order of the schema does not matter; content does.
    reordered = {"properties": {"a": {"type": "string"}, "b": {"type": "number"}}, "type": "object"}
    assert request_key(system=SYSTEM, messages=MESSAGES, schema=reordered) == expected
    assert request_key(system=None, messages=MESSAGES, schema=SCHEMA) != expected


def test_a_miss_writes_the_request_to_the_pending_file_once_and_names_both_files(tmp_path):
    cassette = tmp_path / "run.jsonl"
    llm = CassetteLLM(cassette, live_hint="anthropic:claude-x")
    for _ in range(2):
        with pytest.raises(CassetteMiss) as err:
            llm.complete(system=SYSTEM, messages=MESSAGES, schema=SCHEMA)
    pending = tmp_path / "run.jsonl.pending.jsonl"
    assert err.value.pending == pending == pending_path(cassette)
    assert str(cassette) in str(err.value) and str(pending) in str(err.value)
    assert '"response"' in str(err.value) and "--record" in str(err.value)
    lines = pending.read_text(encoding="utf-8").splitlines()
    assert len(lines) == 1
    item = json.loads(lines[0])
    assert item == {
        "key": spec_key(SYSTEM, as_dicts(MESSAGES), SCHEMA),
        "system": SYSTEM,
        "messages": as_dicts(MESSAGES),
        "schema": SCHEMA,
    }
    assert "Température" in lines[0]  # UTF-8 as itself, not \u escapes
    assert not cassette.exists() and llm.calls == 0


def test_answering_the_pending_line_by_hand_makes_it_replay(tmp_path):
    cassette = tmp_path / "run.jsonl"
    with pytest.raises(CassetteMiss):
        CassetteLLM(cassette).complete(system=SYSTEM, messages=MESSAGES, schema=SCHEMA)
    item = json.loads(pending_path(cassette).read_text(encoding="utf-8"))
    item["response"] = '{"a": "x", "b": 1}'
    cassette.write_text(json.dumps(item) + "\n", encoding="utf-8")
    llm = CassetteLLM(cassette)
    assert llm.complete(system=SYSTEM, messages=MESSAGES, schema=SCHEMA) == '{"a": "x", "b": 1}'
    assert llm.calls == 1 and llm.replayed == 1


def test_answer_pending_moves_the_request_into_the_cassette(tmp_path):
    cassette = tmp_path / "run.jsonl"
    other = [Message("user", "another request")]
    for msgs in (MESSAGES, other):
        with pytest.raises(CassetteMiss):
            CassetteLLM(cassette).complete(system=SYSTEM, messages=msgs, schema=SCHEMA)
    key = request_key(system=SYSTEM, messages=MESSAGES, schema=SCHEMA)
    with pytest.raises(LLMError, match="no pending request has key 'ffff'"):
        answer_pending(cassette, "ffff", "{}")
    answer_pending(cassette, key[:12], '{"b": 3}')
    assert CassetteLLM(cassette).complete(system=SYSTEM, messages=MESSAGES, schema=SCHEMA) == (
        '{"b": 3}'
    )
    left = [json.loads(x) for x in pending_path(cassette).read_text().splitlines()]
    assert [i["messages"] for i in left] == [as_dicts(other)]


def test_record_mode_calls_live_on_a_miss_then_replays_without_it(tmp_path):
    cassette = tmp_path / "rec.jsonl"
    with FakeOllama(reply=lambda r: '{"b": 2}') as srv:
        live = OllamaLLM("m", host=srv.url, max_retries=0)
        rec = CassetteLLM(cassette, live=live)
        assert rec.complete(system=SYSTEM, messages=MESSAGES, schema=SCHEMA) == '{"b": 2}'
        assert rec.complete(system=SYSTEM, messages=MESSAGES, schema=SCHEMA) == '{"b": 2}'
    assert len(srv.requests) == 1  # the second was replayed
    (line,) = cassette.read_text(encoding="utf-8").splitlines()
    entry = json.loads(line)
    assert entry["key"] == spec_key(SYSTEM, as_dicts(MESSAGES), SCHEMA)
    assert entry["response"] == '{"b": 2}' and entry["schema"] == SCHEMA
    assert entry["system"] == SYSTEM and entry["messages"] == as_dicts(MESSAGES)
    # The server is gone: replay needs nothing live.
    again = CassetteLLM(cassette)
    assert again.complete(system=SYSTEM, messages=MESSAGES, schema=SCHEMA) == '{"b": 2}'


def test_a_malformed_cassette_line_names_file_and_line(tmp_path):
    cassette = tmp_path / "bad.jsonl"
    cassette.write_text(
        '{"key": "k", "system": null, "messages": [], "schema": null, "response": "x"}\n{oops\n'
    )
    with pytest.raises(LLMError, match=r"bad.jsonl line 2 is not JSON"):
        CassetteLLM(cassette).complete(system=None, messages=[])


def test_make_llm_forms(tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", "k")
    assert make_llm("anthropic:claude-x").name == "anthropic:claude-x"
    assert make_llm("ollama:llama3.1:8b").name == "ollama:llama3.1:8b"
    replay = make_llm(f"cassette:{tmp_path / 'c.jsonl'}")
    assert isinstance(replay, CassetteLLM) and replay.live is None
    # Naming a live backend without record only replays (no key is needed then).
    monkeypatch.delenv("ANTHROPIC_API_KEY")
    quiet = make_llm(f"cassette:{tmp_path / 'c.jsonl'}=anthropic:claude-x")
    assert quiet.live is None and quiet.live_hint == "anthropic:claude-x"
    with pytest.raises(LLMError, match="ANTHROPIC_API_KEY"):
        make_llm(f"cassette:{tmp_path / 'c.jsonl'}=anthropic:claude-x", record=True)
    recording = make_llm(f"cassette:{tmp_path / 'c.jsonl'}=ollama:mistral", record=True)
    assert recording.live is not None and recording.live.name == "ollama:mistral"


@pytest.mark.parametrize(
    "spec, record",
    [
        ("gpt4", False),
        ("openai:gpt-4", False),
        ("anthropic:", False),
        ("cassette:", False),
        ("cassette:x.jsonl", True),
        ("cassette:x.jsonl=openai:gpt", False),
        ("ollama:mistral", True),
    ],
)
def test_bad_specs_are_config_errors_listing_the_valid_forms(spec, record):
    with pytest.raises(ConfigError, match="valid forms: anthropic:MODEL"):
        make_llm(spec, record=record)


def _append_many(args):
    from pathlib import Path

    from twin.llm.cassette import _append_line

    path, worker, n = args
    for k in range(n):
        _append_line(Path(path), {"key": f"{worker}-{k}", "messages": [], "response": "x" * 5000})
        _append_line(Path(path + ".pending"), {"key": "same", "messages": []}, unless_key=True)


def test_concurrent_appends_from_processes_keep_every_line_whole(tmp_path):
    import json
    import multiprocessing as mp

    from twin.llm.cassette import read_lines

    path = str(tmp_path / "c.jsonl")
    with mp.get_context("spawn").Pool(4) as pool:
        pool.map(_append_many, [(path, w, 50) for w in range(4)])
    lines = (tmp_path / "c.jsonl").read_text().splitlines()
    assert len(lines) == 200
    keys = {json.loads(line)["key"] for line in lines}  # every line parses: none torn
    assert keys == {f"{w}-{k}" for w in range(4) for k in range(50)}
    # The pending request that every writer added is there once.
    assert [i["key"] for i in read_lines(tmp_path / "c.jsonl.pending")] == ["same"]
