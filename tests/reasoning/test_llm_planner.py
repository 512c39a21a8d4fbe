"""The paper's prompts, the LLM planner, and the pipeline driven by it over loopback servers."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import pytest

from twin.llm.anthropic_llm import AnthropicLLM
from twin.llm.cassette import CassetteLLM
from twin.llm.ollama_llm import OllamaLLM
from twin.pipeline import plan_instruction
from twin.plan import ParsedClause, Refusal, StepProposal, StepRequest
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.llm_planner import LLMPlanner, with_involved_objects
from twin.reasoning.prompts import (
    FRAME_CONVENTIONS,
    batched_similarity_prompt,
    objects_involved_prompt,
    placement_prompt,
    similarity_prompt,
)
from twin.relations import Relation, holds
from twin.scene import ObjectState, Pose2, load_scene
from twin.testing.llm_servers import FakeAnthropic, FakeOllama
from twin.verification import make_verifier

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENES / "eggplant_and_plate.yaml")


@dataclass(frozen=True)
class Ref:
    """What the prompts read of an experience."""

    id: str
    instruction: str
    objects: tuple[ObjectState, ...]
    relation: Relation | None = None


def reference() -> Ref:
    objs = (
        ObjectState("banana", "banana", "ellipsoid", (0.18, 0.05, 0.04), Pose2(0.21, 0.0, 0.0)),
        ObjectState(
            "bowl", "bowl", "cylinder", (0.16, 0.16, 0.06), Pose2(0.05, 0.0, 0.0), support=True
        ),
    )
    return Ref(
        "banana_right",
        "put the banana to the right of the bowl",
        objs,
        Relation("right_of", ("banana", "bowl")),
    )


def user_text(request: dict) -> str:
    return "\n".join(m["content"] for m in request["messages"] if m["role"] == "user")


def placement(id_, x, y, yaw, on=None, relations=()):
    return json.dumps(
        {
            "placements": [{"id": id_, "x": x, "y": y, "yaw_deg": yaw, "on": on}],
            "relations": [list(r) for r in relations],
            "reasoning": "scripted",
        }
    )


# --- prompts ---------------------------------------------------------------------------------


def test_placement_prompt_carries_objects_frame_instruction_and_reference(scene):
    p = placement_prompt(
        scene=scene,
        instruction="put the eggplant on the plate, then beside the plate",
        clause="beside the plate",
        reference=reference(),
        done=("put the eggplant on the plate",),
        moved=("eggplant",),
    )
    text = p.messages[0].content
    for o in scene.objects:
        assert f'"id": "{o.id}"' in text and f'"label": "{o.label}"' in text
        assert f'"centroid": [{round(o.pose.x, 3)}, {round(o.pose.y, 3)}]' in text
    assert '"box": [-0.18, -0.08, 0.2, 0.07, 30.0]' in text  # x, y, w, h, theta
    assert '"support": true' in text
    assert "x in [-0.350, 0.350] and y in [-0.250, 0.250]" in text
    assert "put the eggplant on the plate, then beside the plate" in text
    assert "Do only this step now: beside the plate" in text
    assert "Steps already carried out" in text
    assert "put the banana to the right of the bowl" in text and '"id": "banana"' in text
    assert '["right_of", "banana", "bowl"]' in text
    assert FRAME_CONVENTIONS in p.system and "'left' is -x" in p.system
    assert p.schema["required"] == ["placements"]
    assert {"refuse", "relations"} <= set(p.schema["properties"])


def test_no_reference_drops_the_reference_block(scene):
    p = placement_prompt(
        scene=scene,
        instruction="put the eggplant on the plate",
        clause="put the eggplant on the plate",
        reference=None,
    )
    text = p.messages[0].content
    assert "past arrangement" not in text and "banana" not in text
    assert "Do only this step" not in text  # one clause: the whole instruction is the step


def test_objects_and_similarity_prompts_use_the_papers_questions(scene):
    p1 = objects_involved_prompt("put the eggplant on the plate", scene)
    assert (
        "List the objects that are directly involved in the interaction" in p1.messages[0].content
    )
    # What it is: the reader's colour word, then the label.
    assert "- eggplant (a purple eggplant)" in p1.messages[0].content
    assert "others" in p1.schema["required"]
    p2 = similarity_prompt("put the cup left of the plate", "place the spoon left of the bowl")
    assert (
        "Give a similarity score between two instructions on a scale from 0 to 100"
        in p2.messages[0].content
    )
    assert "place the spoon left of the bowl" in p2.messages[0].content
    p3 = batched_similarity_prompt("x", ["a one", "b two", "c three"])
    assert "2. b two" in p3.messages[0].content
    assert (
        p3.schema["properties"]["scores"]["minItems"]
        == 3
        == p3.schema["properties"]["scores"]["maxItems"]
    )


# --- planner ---------------------------------------------------------------------------------


def request_for(scene, text, *, reference=None, feedback=()):
    clause = parse_instruction(text, scene).clauses[0]
    return StepRequest(
        scene=scene,
        clause=clause.text,
        instruction=text,
        parsed=clause,
        reference=reference,
        feedback=feedback,
    )


def test_reply_becomes_typed_placements_degrees_to_radians_and_support_inferred(scene):
    reply = placement(
        "eggplant",
        0.05,
        0.02,
        90,
        on=None,
        relations=[("on", "eggplant", "plate"), ("stacked", "eggplant")],
    )
    with FakeOllama(reply=lambda r: reply) as srv:
        planner = LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0))
        out = planner.propose(
            request_for(scene, "put the eggplant on the plate", reference=reference())
        )
    assert isinstance(out, StepProposal)
    (p,) = out.placements
    assert p.id == "eggplant" and p.pose.x == 0.05 and p.pose.yaw == pytest.approx(math.pi / 2)
    assert p.on == "plate"  # the relation is "on" and the centre is over the plate
    assert out.relations == (Relation("on", ("eggplant", "plate")),)  # unknown name dropped
    assert out.reference == "banana_right" and out.notes == "scripted"
    assert planner.name == "ollama:m" and planner.llm_calls == 1


def test_no_support_when_the_centre_is_off_it_and_table_means_none(scene):
    reply = placement(
        "eggplant", 0.30, 0.15, 30, on="table", relations=[("on", "eggplant", "plate")]
    )
    with FakeOllama(reply=lambda r: reply) as srv:
        out = LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0)).propose(
            request_for(scene, "put the eggplant on the plate")
        )
    assert out.placements[0].on is None


def test_a_refusal_reply_is_a_refusal(scene):
    reply = json.dumps({"placements": [], "refuse": "the plate is too small"})
    with FakeOllama(reply=lambda r: reply) as srv:
        out = LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0)).propose(
            request_for(scene, "put the eggplant on the plate")
        )
    assert isinstance(out, Refusal) and "the plate is too small" in out.reason


def test_feedback_comes_back_as_turns_after_its_own_answer(scene):
    first = placement("eggplant", -0.2, 0.0, 30)
    second = placement("eggplant", 0.3, 0.02, 30)
    replies = iter([first, second])
    with FakeOllama(reply=lambda r: next(replies)) as srv:
        planner = LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0))
        text = "put the eggplant to the right of the plate"
        planner.propose(request_for(scene, text))
        planner.propose(request_for(scene, text, feedback=("instruction check failed: not right",)))
    msgs = srv.requests[1]["messages"]
    assert [m["role"] for m in msgs] == ["system", "user", "assistant", "user"]
    assert json.loads(msgs[2]["content"]) == json.loads(first)
    assert "Your previous answer failed: instruction check failed: not right" in msgs[3]["content"]
    # The first round's request had no such turns.
    assert len(srv.requests[0]["messages"]) == 2


def test_objects_involved_fills_moved_for_a_clause_the_parser_missed(scene):
    reply = json.dumps({"objects": ["eggplant", "plate"], "moved": ["eggplant"], "others": []})
    with FakeOllama(reply=lambda r: reply) as srv:
        planner = LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0))
        parsed = with_involved_objects(parse_instruction, planner)("wiggle the eggplant", scene)
    assert parsed.clauses[0].moved == ("eggplant",)
    assert "wiggle the eggplant" in user_text(srv.requests[0])


# --- the pipeline ----------------------------------------------------------------------------


def test_pipeline_ok_with_a_correct_reply_through_anthropic_tool_use(scene):
    def reply(req):
        assert req["tool_choice"] == {"type": "tool", "name": "answer"}
        return placement(
            "eggplant", 0.05, 0.02, 30, on="plate", relations=[("on", "eggplant", "plate")]
        )

    with FakeAnthropic(reply=reply) as srv:
        llm = AnthropicLLM("claude-test", api_key="k", base_url=srv.url, max_retries=0)
        result = plan_instruction(
            scene,
            "put the eggplant on the plate",
            planner=LLMPlanner(llm),
            parse=parse_instruction,
            verifier=make_verifier("relations"),
        )
    assert result.status == "ok", result.reason
    assert result.method == "anthropic:claude-test" and result.llm_calls == 1
    state = result.steps[0].state
    assert state.get("eggplant").on == "plate" and holds(
        state, Relation("on", ("eggplant", "plate"))
    )


def test_pipeline_repairs_a_wrong_answer_from_the_verifier_feedback(scene):
    replies = iter([placement("eggplant", -0.25, 0.02, 30), placement("eggplant", 0.22, 0.02, 90)])
    with FakeOllama(reply=lambda r: next(replies)) as srv:
        result = plan_instruction(
            scene,
            "put the eggplant to the right of the plate",
            planner=LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0)),
            parse=parse_instruction,
        )
    assert result.status == "ok", result.reason
    assert result.steps[0].rounds == 2 and result.llm_calls == 2
    assert "not to the right of plate" in srv.requests[1]["messages"][-1]["content"]


def test_pipeline_fails_naming_the_cassette_on_a_miss_then_replays_a_recording(scene, tmp_path):
    cassette = tmp_path / "eggplant.jsonl"
    text = "put the eggplant on the plate"
    miss = plan_instruction(
        scene, text, planner=LLMPlanner(CassetteLLM(cassette)), parse=parse_instruction
    )
    assert miss.status == "failed" and str(cassette) in miss.reason
    assert (tmp_path / "eggplant.jsonl.pending.jsonl").exists()

    with FakeOllama(reply=lambda r: placement("eggplant", 0.05, 0.02, 30, on="plate")) as srv:
        live = OllamaLLM("m", host=srv.url, max_retries=0)
        recorded = plan_instruction(
            scene,
            text,
            planner=LLMPlanner(CassetteLLM(cassette, live=live)),
            parse=parse_instruction,
        )
    assert recorded.status == "ok" and len(srv.requests) == 1
    replayed = plan_instruction(
        scene, text, planner=LLMPlanner(CassetteLLM(cassette)), parse=parse_instruction
    )
    assert replayed.status == "ok"
    assert replayed.steps[0].state.to_state() == recorded.steps[0].state.to_state()


def test_a_placement_for_an_object_the_clause_does_not_move_is_sent_back(scene):
    clause = ParsedClause(
        "put the eggplant on the plate", (Relation("on", ("eggplant", "plate")),), ("eggplant",)
    )
    replies = iter(
        [placement("plate", 0.0, 0.0, 0), placement("eggplant", 0.05, 0.02, 30, on="plate")]
    )
    with FakeOllama(reply=lambda r: next(replies)) as srv:
        result = plan_instruction(
            scene,
            clause.text,
            planner=LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0)),
            parse=parse_instruction,
        )
    assert result.status == "ok" and result.steps[0].rounds == 2
    assert "plate must not move" in srv.requests[1]["messages"][-1]["content"]


def test_a_later_step_is_asked_alone_with_the_earlier_steps_named(scene):
    text = "put the eggplant on the plate, then beside the plate"
    replies = iter(
        [
            placement("eggplant", 0.05, 0.02, 30, on="plate"),
            placement("eggplant", -0.15, 0.02, 90),
        ]
    )
    with FakeOllama(reply=lambda r: next(replies)) as srv:
        result = plan_instruction(
            scene,
            text,
            planner=LLMPlanner(OllamaLLM("m", host=srv.url, max_retries=0)),
            parse=parse_instruction,
        )
    assert result.status == "ok", result.reason
    second = user_text(srv.requests[1])
    assert "Do only this step now: beside the plate" in second
    assert (
        "Steps already carried out (the objects above are after them): put the eggplant on the plate"
        in second
    )
    # The scene it is shown is the state after step 1: the eggplant on the plate.
    assert '"id": "eggplant", "label": "eggplant", "on": "plate"' in second
    assert "Steps already carried out" not in user_text(srv.requests[0])
