"""Words that grant a move aside (SPEC "Making room"): "you may move the knife", "feel free to
shift the jar", "move whatever is in the way". They are no step; they let making room move
that bystander (or any, for the general phrase) where only the RG2's margins stand in the way,
said in the reading; without them nothing changes. On the round-3 picnic table, where moving
the taller bottle next to the basket needs the knife aside only for the RG2's margins."""

from pathlib import Path

import pytest

from tests.support import offline_plan
from twin.explain import format_checks
from twin.reasoning.instruction import parse_instruction
from twin.scene import load_scene

PICNIC = Path(__file__).resolve().parents[2] / "benchmarks" / "language3" / "scenes" / "picnic.yaml"
ASK = "move the taller bottle next to the basket"


@pytest.fixture(scope="module")
def picnic():
    return load_scene(PICNIC)


def _clauses(text, scene):
    return [
        ([str(r) for r in c.relations], c.error, c.may_move_aside, c.may_move_any)
        for c in parse_instruction(text, scene).clauses
    ]


@pytest.mark.parametrize(
    ("text", "ids", "any_"),
    [
        (f"{ASK}, you may move the knife", ("knife",), False),
        (f"you can move the knife, {ASK}", ("knife",), False),
        (f"feel free to shift the knife. {ASK}", ("knife",), False),
        (f"it is fine to move the knife, {ASK}", ("knife",), False),
        (f"{ASK} and you may move the knife if you need to", ("knife",), False),
        (f"{ASK}, the knife can be moved", ("knife",), False),
        (
            f"feel free to move the knife and the sunscreen, then {ASK}",
            ("knife", "sunscreen"),
            False,
        ),
        (f"move whatever is in the way and {ASK}", (), True),
        (f"{ASK}; whatever's in the way can be moved", (), True),
        (f"you can move anything that is in the way, {ASK}", (), True),
        # physical4 hardware-09: the grant said as a participle after the request.
        (f"{ASK}, moving whatever is in the way", (), True),
    ],
)
def test_grant_words_are_no_step_and_name_what_may_move(picnic, text, ids, any_):
    (clause,) = _clauses(text, picnic)
    assert clause == (["bottle_1 beside basket"], None, ids, any_)


def test_without_grant_words_nothing_is_granted(picnic):
    assert _clauses(ASK, picnic) == [(["bottle_1 beside basket"], None, (), False)]
    # A move with a place is a step, not a grant.
    (clause,) = _clauses("you can move the knife next to the plate", picnic)
    assert clause == (["knife beside plate"], None, (), False)


@pytest.mark.parametrize(
    "text",
    [
        f"{ASK}, you may move the cup",  # two cups: which may move is not guessed
        f"{ASK}, you may move the teapot",  # none on the table
        f"{ASK}, you may move it",
        f"{ASK}, do not move the knife",
    ],
)
def test_an_unclear_or_negated_grant_is_refused(picnic, text):
    clauses = _clauses(text, picnic)
    assert clauses[0][1] is not None
    assert all(not c[2] and not c[3] for c in clauses)


def test_without_a_grant_the_margins_refuse_naming_the_knife(picnic):
    result = offline_plan(picnic, ASK)
    assert result.status == "refused"
    assert "knife" in result.reason


@pytest.mark.parametrize(
    "text", [f"{ASK}, you may move the knife", f"move whatever is in the way and {ASK}"]
)
def test_a_granted_bystander_is_moved_aside(picnic, text):
    result = offline_plan(picnic, text)
    assert result.status == "ok", result.reason
    (step,) = result.steps
    assert [a.id for a in step.moved_aside] == ["knife"]
    assert [m.id for m in step.moves] == ["bottle_1"]
    said = format_checks(result)
    assert "you may move" in said


def test_a_grant_of_another_object_moves_nothing(picnic):
    result = offline_plan(picnic, f"{ASK}, you may move the sunscreen")
    assert result.status == "refused"
    assert "knife" in result.reason


def test_a_grant_does_not_override_no_make_room(picnic):
    result = offline_plan(picnic, f"{ASK}, you may move the knife", make_room=False)
    assert result.status == "refused"


def test_the_llm_prompt_says_the_grant(picnic):
    from twin.reasoning.prompts import PLACEMENT_WITH_ASIDE_SCHEMA, placement_prompt

    prompt = placement_prompt(
        scene=picnic,
        instruction=f"{ASK}, you may move the knife",
        clause=ASK,
        reference=None,
        granted=("knife",),
    )
    assert "allows moving aside, to make room for this step: knife" in prompt.messages[-1].content
    assert prompt.schema == PLACEMENT_WITH_ASIDE_SCHEMA
    plain = placement_prompt(scene=picnic, instruction=ASK, clause=ASK, reference=None)
    assert "allows moving aside" not in plain.messages[-1].content


def test_the_prompt_gives_a_containers_wall_and_the_oracle_reads_it_back(picnic):
    # language3 picnic-12 through the LLM path: the basket's 10 mm wall was not in the
    # prompt, so a model (and the prompt oracle) took the SPEC's default 5 mm and put an
    # apple over the wall.
    import json

    from twin.reasoning.prompts import objects_block
    from twin.testing.prompt_oracle import _objects

    lines = objects_block(picnic.objects).splitlines()
    basket = next(json.loads(x) for x in lines if json.loads(x)["id"] == "basket")
    assert basket["wall"] == pytest.approx(0.01)
    plate = next(json.loads(x) for x in lines if json.loads(x)["id"] == "plate")
    assert "wall" not in plate
    back = {o.id: o for o in _objects(lines)}
    assert back["basket"].wall == pytest.approx(0.01)
