"""Strict JSON replies: parsing, schema validation, asking again, giving up."""

from __future__ import annotations

import json

import pytest

from twin.errors import LLMError
from twin.llm.base import Message
from twin.llm.ollama_llm import OllamaLLM
from twin.llm.structured import ReplyError, complete_json, parse_json_reply, validate_reply
from twin.testing.llm_servers import FakeOllama

SCHEMA = {
    "type": "object",
    "properties": {"score": {"type": "number", "minimum": 0, "maximum": 100}},
    "required": ["score"],
    "additionalProperties": False,
}


@pytest.mark.parametrize(
    "text, value",
    [
        ('{"score": 5}', {"score": 5}),
        ('  \n{"score": 5}\n ', {"score": 5}),
        ('```json\n{"score": 5}\n```', {"score": 5}),
        ('```\n{"score": 5}\n```', {"score": 5}),
        ("[1, 2]", [1, 2]),
    ],
)
def test_a_whole_json_value_parses(text, value):
    assert parse_json_reply(text) == value


@pytest.mark.parametrize(
    "text, why",
    [
        ("", "empty"),
        ("   ", "empty"),
        ('Sure! {"score": 5}', "not JSON"),
        ('{"score": 5} I hope that helps', "text after the JSON"),
        ('{"score": 5}\n{"score": 6}', "text after the JSON"),
        ('{"score": NaN}', "not a JSON number"),
        ('{"score": 1, "score": 2}', "appears twice"),
        ("{'score': 5}", "not JSON"),
        ('Here:\n```json\n{"score": 5}\n```', "not JSON"),
    ],
)
def test_anything_else_is_rejected_with_the_reason(text, why):
    with pytest.raises(ReplyError, match=why):
        parse_json_reply(text)


def test_schema_violations_name_the_place():
    with pytest.raises(ReplyError, match="at score: 150"):
        validate_reply({"score": 150}, SCHEMA)
    with pytest.raises(ReplyError, match="'score' is a required property"):
        validate_reply({}, SCHEMA)
    validate_reply({"score": 50}, SCHEMA)


def test_a_malformed_reply_is_retried_with_the_error_in_the_conversation():
    replies = iter(["I think about 80", '{"score": 180}', '{"score": 80}'])
    with FakeOllama(reply=lambda r: next(replies)) as srv:
        llm = OllamaLLM("m", host=srv.url, max_retries=0)
        value = complete_json(llm, system="s", messages=[Message("user", "rate it")], schema=SCHEMA)
    assert value == {"score": 80}
    assert llm.calls == 3
    second, third = srv.requests[1]["messages"], srv.requests[2]["messages"]
    # system, user, then the bad reply and the error.
    assert second[2] == {"role": "assistant", "content": "I think about 80"}
    assert second[3]["role"] == "user" and "not JSON" in second[3]["content"]
    assert third[4] == {"role": "assistant", "content": '{"score": 180}'}
    assert "180 is greater than the maximum of 100" in third[5]["content"]


def test_after_max_attempts_an_llm_error_says_so():
    with FakeOllama(reply=lambda r: "no json here") as srv:
        llm = OllamaLLM("m", host=srv.url, max_retries=0)
        with pytest.raises(
            LLMError, match="not valid JSON after 2 attempts: the reply is not JSON"
        ):
            complete_json(
                llm, system=None, messages=[Message("user", "x")], schema=SCHEMA, max_attempts=2
            )
    assert len(srv.requests) == 2


def test_an_empty_reply_is_sent_back_as_a_non_empty_turn():
    replies = iter(["", json.dumps({"score": 1})])
    with FakeOllama(reply=lambda r: next(replies)) as srv:
        llm = OllamaLLM("m", host=srv.url, max_retries=0)
        complete_json(llm, system=None, messages=[Message("user", "x")], schema=SCHEMA)
    assert srv.requests[1]["messages"][1] == {"role": "assistant", "content": "(empty reply)"}
