"""Anthropic and Ollama backends against loopback servers, with the real SDK clients."""

from __future__ import annotations

import json
import logging
import time

import pytest

from twin.errors import LLMError
from twin.llm.anthropic_llm import AnthropicLLM
from twin.llm.base import Message
from twin.llm.ollama_llm import OllamaLLM
from twin.llm.retry import TransientLLMError, call_with_retries
from twin.testing.llm_servers import (
    FakeAnthropic,
    FakeOllama,
    anthropic_error,
    free_port,
    ollama_error,
)

SCHEMA = {
    "type": "object",
    "properties": {"score": {"type": "number"}},
    "required": ["score"],
}
SECRET = "sk-ant-test-DO-NOT-LEAK-0123456789"
HI = [Message("user", "hello")]


def anthropic(srv, **kw) -> AnthropicLLM:
    kw.setdefault("max_retries", 0)
    kw.setdefault("retry_base_s", 0.001)
    return AnthropicLLM("claude-test", api_key=SECRET, base_url=srv.url, timeout=10, **kw)


def ollama(url, **kw) -> OllamaLLM:
    kw.setdefault("max_retries", 0)
    kw.setdefault("retry_base_s", 0.001)
    return OllamaLLM("mistral", host=url, timeout=10, **kw)


def test_anthropic_forces_one_tool_with_the_schema_and_returns_its_input():
    with FakeAnthropic(reply=lambda r: '{"score": 42}') as srv:
        llm = anthropic(srv)
        text = llm.complete(system="be brief", messages=HI, schema=SCHEMA)
    assert json.loads(text) == {"score": 42}
    assert llm.calls == 1
    (req,) = srv.requests
    assert req["model"] == "claude-test"
    assert req["system"] == "be brief"
    assert req["messages"] == [{"role": "user", "content": "hello"}]
    assert req["tools"] == [
        {
            "name": "answer",
            "description": "Give your answer as this tool's input.",
            "input_schema": SCHEMA,
        }
    ]
    assert req["tool_choice"] == {"type": "tool", "name": "answer"}
    assert srv.paths == ["/v1/messages"]


def test_anthropic_without_schema_returns_text_and_sends_no_tools():
    with FakeAnthropic(reply=lambda r: "plain words") as srv:
        text = anthropic(srv).complete(system=None, messages=HI)
    assert text == "plain words"
    assert "tools" not in srv.requests[0] and "system" not in srv.requests[0]


def test_anthropic_wraps_a_non_object_schema_and_unwraps_the_reply():
    schema = {"type": "array", "items": {"type": "number"}}

    def reply(req):
        assert req["tools"][0]["input_schema"]["properties"]["value"] == schema
        return '{"value": [1, 2, 3]}'

    with FakeAnthropic(reply=reply) as srv:
        assert json.loads(anthropic(srv).complete(system=None, messages=HI, schema=schema)) == [
            1,
            2,
            3,
        ]


def test_anthropic_429_is_retried_with_backoff_then_succeeds():
    replies = iter(
        [anthropic_error(429, "slow down", retry_after=0.3), anthropic_error(529, "overloaded")]
    )

    def reply(req):
        return next(replies, '{"score": 7}')

    with FakeAnthropic(reply=reply) as srv:
        llm = anthropic(srv, max_retries=3)
        t0 = time.perf_counter()
        assert json.loads(llm.complete(system=None, messages=HI, schema=SCHEMA)) == {"score": 7}
        waited = time.perf_counter() - t0
    # The server's Retry-After (0.3 s) was honoured over the 1 ms base delay.
    assert waited >= 0.3
    # Our loop retried (the SDK's own retries are off: one request per attempt).
    assert len(srv.requests) == 3
    assert all(h["x-stainless-retry-count"] == "0" for h in srv.headers)
    assert llm.calls == 1


def test_anthropic_gives_up_after_the_retry_budget_with_a_clear_error():
    with FakeAnthropic(reply=lambda r: anthropic_error(500, "boom")) as srv:
        with pytest.raises(LLMError, match=r"failed after 3 attempt\(s\).*HTTP 500.*boom"):
            anthropic(srv, max_retries=2).complete(system=None, messages=HI)
    assert len(srv.requests) == 3


def test_anthropic_401_is_not_retried_and_names_the_variable():
    with FakeAnthropic(reply=lambda r: anthropic_error(401, "invalid x-api-key")) as srv:
        with pytest.raises(LLMError, match="ANTHROPIC_API_KEY") as err:
            anthropic(srv, max_retries=3).complete(system=None, messages=HI)
    assert len(srv.requests) == 1
    assert "401" in str(err.value)


def test_anthropic_missing_key_says_what_to_set(monkeypatch):
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    with pytest.raises(LLMError, match="set ANTHROPIC_API_KEY"):
        AnthropicLLM("claude-test")


def test_anthropic_key_and_base_url_come_from_the_environment(monkeypatch):
    with FakeAnthropic(reply=lambda r: "ok") as srv:
        monkeypatch.setenv("ANTHROPIC_API_KEY", SECRET)
        monkeypatch.setenv("ANTHROPIC_BASE_URL", srv.url)
        llm = AnthropicLLM("claude-test", max_retries=0)
        assert llm.complete(system=None, messages=HI) == "ok"
    headers = srv.headers[0]
    assert SECRET in (headers.get("x-api-key", "") + headers.get("authorization", ""))


def test_the_key_never_appears_in_errors_reprs_or_logs(caplog):
    caplog.set_level(logging.DEBUG)
    seen: list[str] = []
    with FakeAnthropic(reply=lambda r: anthropic_error(500, "server echo")) as srv:
        llm = anthropic(srv, max_retries=1)
        seen.append(repr(llm))
        with pytest.raises(LLMError) as err:
            llm.complete(system=None, messages=HI)
        seen += [str(err.value), repr(err.value)]
    with FakeAnthropic(reply=lambda r: anthropic_error(401, "bad key")) as srv:
        with pytest.raises(LLMError) as err:
            anthropic(srv).complete(system=None, messages=HI)
        seen += [str(err.value), repr(err.value)]
    with pytest.raises(LLMError) as err:
        AnthropicLLM(
            "claude-test",
            api_key=SECRET,
            base_url=f"http://127.0.0.1:{free_port()}",
            max_retries=0,
        ).complete(system=None, messages=HI)
    seen += [str(err.value), repr(err.value)]
    assert "cannot connect" in str(err.value)
    assert caplog.records, "debug logging was on: the SDK should have logged something"
    seen += [r.getMessage() for r in caplog.records]
    assert not [s for s in seen if SECRET in s]


def test_ollama_sends_system_first_schema_as_format_and_no_stream():
    with FakeOllama(reply=lambda r: '{"score": 3}') as srv:
        llm = ollama(srv.url)
        assert json.loads(llm.complete(system="sys", messages=HI, schema=SCHEMA)) == {"score": 3}
    (req,) = srv.requests
    assert req["model"] == "mistral"
    assert req["stream"] is False
    assert req["format"] == SCHEMA
    assert req["messages"] == [
        {"role": "system", "content": "sys"},
        {"role": "user", "content": "hello"},
    ]
    assert req["options"]["temperature"] == 0.0
    assert llm.calls == 1 and llm.name == "ollama:mistral"


def test_ollama_host_comes_from_the_environment(monkeypatch):
    with FakeOllama(reply=lambda r: "hi") as srv:
        monkeypatch.setenv("OLLAMA_HOST", srv.url)
        llm = OllamaLLM("mistral", max_retries=0)
        assert llm.host == srv.url
        assert llm.complete(system=None, messages=HI) == "hi"
    assert "format" not in srv.requests[0]


def test_ollama_connection_refused_names_the_host_and_ollama_serve():
    url = f"http://127.0.0.1:{free_port()}"
    with pytest.raises(LLMError) as err:
        ollama(url, max_retries=1).complete(system=None, messages=HI)
    assert url in str(err.value)
    assert "is `ollama serve` running?" in str(err.value)


def test_ollama_unknown_model_says_to_pull_it():
    with FakeOllama(reply=lambda r: ollama_error(404, "model 'mistral' not found")) as srv:
        with pytest.raises(LLMError, match="ollama pull mistral"):
            ollama(srv.url, max_retries=3).complete(system=None, messages=HI)
    assert len(srv.requests) == 1


def test_ollama_503_is_retried_then_succeeds():
    replies = iter([ollama_error(503, "loading model")])
    with FakeOllama(reply=lambda r: next(replies, "fine")) as srv:
        assert ollama(srv.url, max_retries=2).complete(system=None, messages=HI) == "fine"
    assert len(srv.requests) == 2


def test_ollama_body_that_is_not_a_chat_response_is_an_llm_error():
    with FakeOllama(reply=lambda r: (200, "<html>proxy</html>")) as srv:
        with pytest.raises(LLMError, match="did not answer like Ollama"):
            ollama(srv.url).complete(system=None, messages=HI)


def test_backoff_doubles_is_capped_and_honours_retry_after():
    delays: list[float] = []
    attempts = iter(
        [
            TransientLLMError("a"),
            TransientLLMError("b"),
            TransientLLMError("c", retry_after_s=0.5),
            TransientLLMError("d", retry_after_s=99),
        ]
    )

    def fn():
        e = next(attempts, None)
        if e is not None:
            raise e
        return "done"

    out = call_with_retries(
        fn, what="x", max_retries=4, base_delay_s=0.1, max_delay_s=1.0, sleep=delays.append
    )
    assert out == "done"
    assert delays == pytest.approx([0.1, 0.2, 0.5, 1.0])


def test_fake_servers_survive_bad_requests_and_failing_reply_functions():
    import httpx

    def broken(req):
        raise RuntimeError("scripted crash")

    with FakeOllama(reply=broken) as srv:
        bad = httpx.post(srv.url + "/api/chat", content=b"not json", timeout=5)
        assert bad.status_code == 400 and "error" in bad.json()
        crashed = httpx.post(srv.url + "/api/chat", json={"model": "m", "messages": []}, timeout=5)
        assert crashed.status_code == 500 and "scripted crash" in crashed.json()["error"]
        assert isinstance(srv.errors[0], RuntimeError)
        assert httpx.get(srv.url + "/api/version", timeout=5).json() == {"version": "0.6.5"}
        assert httpx.get(srv.url + "/api/tags", timeout=5).json()["models"]
        # The client's default is streaming: the fake answers NDJSON.
        srv.reply = lambda r: "streamed"
        import ollama as ollama_client

        parts = list(
            ollama_client.Client(host=srv.url).chat(
                model="m", messages=[{"role": "user", "content": "x"}], stream=True
            )
        )
        assert "".join(p.message.content for p in parts) == "streamed" and parts[-1].done
