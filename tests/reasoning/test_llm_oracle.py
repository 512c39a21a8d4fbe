"""The prompts carry what a correct answer needs: an oracle reading only their text solves tasks.

``PromptOracle`` rebuilds scene, step and reference from the placement prompt and answers
with the offline planner; the LLM path (prompt -> HTTP -> JSON -> Placements -> pipeline)
must then reach the same verified states as the offline planner given the true values.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from twin.bench.scoring import score_plan
from twin.bench.tasks import load_task
from twin.llm.cassette import CassetteLLM
from twin.llm.ollama_llm import OllamaLLM
from twin.pipeline import plan_instruction
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.llm_planner import LLMPlanner
from twin.reasoning.memory import load_experiences
from twin.reasoning.offline import OfflinePlanner
from twin.testing.llm_servers import FakeOllama
from twin.testing.prompt_oracle import PromptOracle

PAPER = Path(__file__).resolve().parents[2] / "benchmarks" / "paper"
TASKS = ["single-1", "single-3", "multiple-3", "sequential-1"]


class SameRelationRetriever:
    """A deterministic stand-in for retrieval: the first experience with the clause's relation."""

    llm_calls = 0

    def __init__(self, store, scene):
        self.store, self.scene = store, scene

    def retrieve(self, text):
        clause = parse_instruction(text, self.scene).clauses[0]
        names = {r.name for r in clause.relations}
        return next((e for e in self.store.experiences if e.relation.name in names), None)


@pytest.fixture(scope="module")
def store(shipped_experiences):
    s = load_experiences(shipped_experiences)
    assert s.experiences
    return s


@pytest.mark.parametrize("task_id", TASKS)
@pytest.mark.parametrize("with_reference", [True, False])
def test_oracle_through_the_llm_path_matches_the_offline_planner(task_id, with_reference, store):
    task = load_task(PAPER / f"{task_id}.yaml")
    retriever = SameRelationRetriever(store, task.scene) if with_reference else None
    offline = plan_instruction(
        task.scene,
        task.instruction,
        planner=OfflinePlanner(),
        parse=parse_instruction,
        retriever=retriever,
    )
    oracle = PromptOracle()
    with FakeOllama(reply=oracle) as srv:
        planner = LLMPlanner(OllamaLLM("oracle", host=srv.url, max_retries=0))
        llm = plan_instruction(
            task.scene,
            task.instruction,
            planner=planner,
            parse=parse_instruction,
            retriever=retriever,
        )
    assert not srv.errors
    assert llm.status == offline.status, llm.reason
    assert score_plan(task, llm).satisfied == score_plan(task, offline).satisfied
    for a, b in zip(llm.steps, offline.steps, strict=True):
        assert a.reference == b.reference
        assert [o.on for o in a.state.objects] == [o.on for o in b.state.objects]
    if llm.steps:
        # The first step starts from the same scene (shown to 0.1 mm and 0.01 deg), so the
        # goals agree; later steps start from rounded goals, and the offline free-space
        # search is discrete, so there only the outcome (scored above) must agree.
        for oa, ob in zip(llm.steps[0].state.objects, offline.steps[0].state.objects, strict=True):
            assert abs(oa.pose.x - ob.pose.x) < 0.003 and abs(oa.pose.y - ob.pose.y) < 0.003
    assert oracle.answered["placement"] == llm.llm_calls


def test_a_recorded_oracle_session_replays_offline_from_the_cassette(store, tmp_path):
    task = load_task(PAPER / "sequential-1.yaml")
    cassette = tmp_path / "seq.jsonl"
    with FakeOllama(reply=PromptOracle()) as srv:
        live = OllamaLLM("oracle", host=srv.url, max_retries=0)
        recorded = plan_instruction(
            task.scene,
            task.instruction,
            planner=LLMPlanner(CassetteLLM(cassette, live=live)),
            parse=parse_instruction,
        )
    replay_llm = CassetteLLM(cassette)
    replayed = plan_instruction(
        task.scene, task.instruction, planner=LLMPlanner(replay_llm), parse=parse_instruction
    )
    assert recorded.status == replayed.status == "ok"
    assert replay_llm.replayed == replayed.llm_calls == recorded.llm_calls == len(srv.requests)
    assert [s.state.to_state() for s in replayed.steps] == [
        s.state.to_state() for s in recorded.steps
    ]


def test_a_later_step_keeps_the_pronoun_of_an_earlier_one_that_no_longer_reads():
    # "take the highlighter out of the tray, then put the blue pen in it": re-read after the
    # first step, "take ... out of the tray" no longer reads (it is out); "it" is still the
    # tray, as the earlier step named it.
    blind = Path(__file__).resolve().parents[2] / "benchmarks" / "language" / "blind"
    task = load_task(blind / "office-17.yaml")
    with FakeOllama(reply=PromptOracle()) as srv:
        planner = LLMPlanner(OllamaLLM("oracle", host=srv.url, max_retries=0))
        llm = plan_instruction(
            task.scene, task.instruction, planner=planner, parse=parse_instruction
        )
    assert not srv.errors
    assert llm.status == "ok", llm.reason
    assert score_plan(task, llm).satisfied
