"""Colour words reach the prompts, and a model reading only the prompt tells blocks apart by them.

Objects that share a label ("block") and a size differ only by colour; the instruction
names them by it. The prompts show the reader's own colour word (``lexicon.color_name``),
so the word a person says and the word the prompt shows come from one vocabulary.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from twin.llm.ollama_llm import OllamaLLM
from twin.pipeline import plan_instruction
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.language.lexicon import color_name
from twin.reasoning.llm_planner import LLMPlanner
from twin.reasoning.prompts import object_representation, objects_involved_prompt, placement_prompt
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.testing.llm_servers import FakeOllama
from twin.testing.prompt_oracle import PromptOracle

CUBE = (0.05, 0.05, 0.05)


def cube(oid: str, x: float, color: tuple[float, float, float] | None, **kw) -> ObjectState:
    return ObjectState(oid, "block", "box", CUBE, Pose2(x, 0.0), color=color, **kw)


@pytest.fixture
def two_blocks() -> Scene:
    # Ids and sizes that say nothing: only the colour tells the two blocks apart.
    return Scene(
        "two blocks",
        Workspace(),
        (cube("block_1", -0.15, (0.85, 0.15, 0.15)), cube("block_2", 0.12, (0.15, 0.3, 0.85))),
    )


def lines(text: str) -> dict[str, dict]:
    rows = [json.loads(line) for line in text.splitlines() if line.startswith("{")]
    return {d["id"]: d for d in rows}


def test_the_placement_prompt_shows_each_objects_colour_word(two_blocks):
    clause = "put the blue block on the red block"
    p = placement_prompt(scene=two_blocks, instruction=clause, clause=clause, reference=None)
    shown = lines(p.messages[0].content)
    assert shown["block_1"]["color"] == "red" and shown["block_2"]["color"] == "blue"
    # The reader's word for any RGB, not a second palette.
    olive = cube("o", 0.0, (0.5, 0.45, 0.1))
    assert object_representation(olive)["color"] == color_name((0.5, 0.45, 0.1))
    assert "color" not in object_representation(cube("plain", 0.0, None))


def test_the_objects_involved_prompt_names_the_colour(two_blocks):
    text = objects_involved_prompt("put the blue block on the red block", two_blocks)
    content = text.messages[0].content
    assert "- block_1 (a red block)" in content and "- block_2 (a blue block)" in content


def test_a_flat_top_marked_not_stackable_reaches_the_prompt():
    lid = cube("lid", 0.0, None, stackable=False)
    assert object_representation(lid)["stackable"] is False
    assert "stackable" not in object_representation(cube("b", 0.0, None))
    scene = PromptOracle().scene_of(
        placement_prompt(
            scene=Scene("t", Workspace(), (lid,)), instruction="x", clause="x", reference=None
        )
        .messages[0]
        .content
    )
    assert scene.get("lid").is_stackable is False


def test_the_oracle_reads_the_colour_back_from_the_prompt(two_blocks):
    clause = "put the blue block on the red block"
    p = placement_prompt(scene=two_blocks, instruction=clause, clause=clause, reference=None)
    scene = PromptOracle().scene_of(p.messages[0].content)
    assert [color_name(o.color) for o in scene.objects] == ["red", "blue"]


@pytest.mark.parametrize(
    ("instruction", "top", "bottom"),
    [
        ("put the blue block on the red block", "block_2", "block_1"),
        ("put the red block on the blue block", "block_1", "block_2"),
    ],
)
def test_the_oracle_stacks_same_label_blocks_by_colour(two_blocks, instruction, top, bottom):
    oracle = PromptOracle()
    with FakeOllama(reply=oracle) as srv:
        planner = LLMPlanner(OllamaLLM("oracle", host=srv.url, max_retries=0))
        result = plan_instruction(two_blocks, instruction, planner=planner, parse=parse_instruction)
    assert not srv.errors
    assert result.status == "ok", result.reason
    assert oracle.answered["placement"] == 1
    end = result.steps[-1].state
    assert end.get(top).on == bottom and end.get(bottom).on is None
    assert abs(end.get(top).z - CUBE[2]) < 1e-6


def test_the_oracles_objects_involved_reading_follows_the_colour(two_blocks):
    oracle = PromptOracle()
    content = objects_involved_prompt("move the blue block to the left", two_blocks)
    reply = oracle.objects_involved(content.messages[0].content)
    assert reply["objects"] == ["block_2"] and reply["others"] == ["block_1"]
    # No colour named: every block is meant.
    content = objects_involved_prompt("move the block to the left", two_blocks)
    assert oracle.objects_involved(content.messages[0].content)["objects"] == [
        "block_1",
        "block_2",
    ]


def test_look_alikes_told_apart_by_position_follow_the_prompts_moved_ids():
    # "The left tomato" goes on the board; the other tomato is then the left one, so
    # re-reading the instruction after the first step would swap the two look-alikes.
    from twin.bench.scoring import score_plan
    from twin.bench.tasks import load_task

    root = Path(__file__).resolve().parents[2] / "benchmarks" / "language" / "test"
    task = load_task(root / "garden-left-tomato-board-then-other-beside-1.yaml")
    oracle = PromptOracle()
    with FakeOllama(reply=oracle) as srv:
        planner = LLMPlanner(OllamaLLM("oracle", host=srv.url, max_retries=0))
        result = plan_instruction(
            task.scene, task.instruction, planner=planner, parse=parse_instruction
        )
    assert not srv.errors
    assert result.status == "ok", result.reason
    assert score_plan(task, result).satisfied
    assert [[m.id for m in s.moves] for s in result.steps] == [["tomato_1"], ["tomato_2"]]
    assert oracle.answered["placement"] == 2
