"""LLM similarity retrieval (the paper's prompt 2), one request per experience or batched."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

import pytest

from twin.errors import LLMError
from twin.llm.ollama_llm import OllamaLLM
from twin.reasoning.llm_planner import LLMPlanner
from twin.reasoning.llm_retrieval import LLMScoreRetriever
from twin.reasoning.memory import load_experiences
from twin.testing.llm_servers import FakeOllama


@dataclass(frozen=True)
class Exp:
    id: str
    instruction: str


@dataclass
class Store:
    experiences: list


STORE = Store(
    [
        Exp("a", "put the apple in the bowl"),
        Exp("b", "put the spoon to the left of the bowl"),
        Exp("c", "put the knife beside the cutting board"),
    ]
)


def word_overlap(a: str, b: str) -> float:
    """A scripted 'model': 100 x the Jaccard overlap of the words."""
    wa, wb = set(a.split()), set(b.split())
    return round(100 * len(wa & wb) / len(wa | wb), 1)


def pairwise(req: dict) -> str:
    text = req["messages"][-1]["content"]
    one = re.search(r"Instruction 1: (.*)", text).group(1)
    two = re.search(r"Instruction 2: (.*)", text).group(1)
    return json.dumps({"score": word_overlap(one, two)})


def batched(req: dict) -> str:
    text = req["messages"][-1]["content"]
    query = re.search(r"^Instruction: (.*)$", text, re.M).group(1)
    others = re.findall(r"^\d+\. (.*)$", text, re.M)
    return json.dumps({"scores": [word_overlap(query, o) for o in others]})


def test_one_request_per_experience_and_the_best_is_retrieved():
    with FakeOllama(reply=pairwise) as srv:
        r = LLMScoreRetriever(STORE, OllamaLLM("m", host=srv.url, max_retries=0))
        ranked = r.scores("put the fork to the left of the plate")
        best = r.retrieve("put the fork to the left of the plate")
    assert [e.id for e, _ in ranked][0] == "b" and best.id == "b"
    assert [s for _, s in ranked] == sorted((s for _, s in ranked), reverse=True)
    assert len(srv.requests) == 6 and r.llm_calls == 6


def test_batched_asks_once_and_agrees_with_pairwise():
    with FakeOllama(reply=batched) as srv:
        r = LLMScoreRetriever(STORE, OllamaLLM("m", host=srv.url, max_retries=0), batched=True)
        ranked = r.scores("put the fork to the left of the plate")
    assert len(srv.requests) == 1 and r.llm_calls == 1
    assert [e.id for e, _ in ranked] == ["b", "a", "c"]
    schema = srv.requests[0]["format"]
    assert schema["properties"]["scores"]["minItems"] == 3


def test_a_score_list_of_the_wrong_length_is_asked_again():
    replies = iter([json.dumps({"scores": [1, 2]}), json.dumps({"scores": [1, 90, 2]})])
    with FakeOllama(reply=lambda r: next(replies)) as srv:
        r = LLMScoreRetriever(STORE, OllamaLLM("m", host=srv.url, max_retries=0), batched=True)
        assert r.retrieve("anything").id == "b"
    assert "too short" in srv.requests[1]["messages"][-1]["content"]


def test_empty_store_and_min_score_give_no_reference():
    with FakeOllama(reply=pairwise) as srv:
        llm = OllamaLLM("m", host=srv.url, max_retries=0)
        assert LLMScoreRetriever(Store([]), llm).retrieve("x") is None
        assert LLMScoreRetriever(STORE, llm, min_score=99).retrieve("stack the cups") is None
    assert len(srv.requests) == 3


def test_calls_are_counted_per_component_when_they_share_a_backend():
    def reply(req):
        if "similarity" in req["messages"][-1]["content"]:
            return json.dumps({"score": 10})
        return json.dumps({"objects": [], "moved": [], "others": []})

    with FakeOllama(reply=reply) as srv:
        llm = OllamaLLM("m", host=srv.url, max_retries=0)
        retriever = LLMScoreRetriever(STORE, llm)
        planner = LLMPlanner(llm)
        retriever.retrieve("x")
        planner.involved_objects("x", _scene())
    # The pipeline sums both: a shared backend must not be counted twice.
    assert retriever.llm_calls == 3 and planner.llm_calls == 1 and llm.calls == 4


def _scene():
    from pathlib import Path

    from twin.scene import load_scene

    return load_scene(
        Path(__file__).resolve().parents[2] / "examples/scenes/eggplant_and_plate.yaml"
    )


def test_works_on_the_shipped_experience_store(shipped_experiences):
    store = load_experiences(shipped_experiences)
    assert store.experiences
    with FakeOllama(reply=batched) as srv:
        r = LLMScoreRetriever(store, OllamaLLM("m", host=srv.url, max_retries=0), batched=True)
        query = store.experiences[0].instruction
        assert r.retrieve(query) is store.experiences[0]


def test_an_unreachable_backend_is_an_llm_error():
    from twin.testing.llm_servers import free_port

    llm = OllamaLLM("m", host=f"http://127.0.0.1:{free_port()}", max_retries=0)
    with pytest.raises(LLMError, match="ollama serve"):
        LLMScoreRetriever(STORE, llm).retrieve("x")
