"""The LLM prompts give a model what the offline reader uses (issue 22): where each object is
in the objects-involved prompt ("the left plate"), a colour once ("a black bowl", not "a black
black bowl"), a resting object's z at the top of what it rests on, and the rule that an
ambiguous singular reference is refused."""

from __future__ import annotations

import json

from twin.reasoning.prompts import objects_block, objects_involved_prompt, placement_prompt
from twin.scene import ObjectState, Pose2, Scene, Workspace


def _scene() -> Scene:
    plate = dict(shape="cylinder", size=(0.2, 0.2, 0.02), support=True, color=(0.9, 0.9, 0.9))
    return Scene(
        name="two_plates",
        workspace=Workspace(0.7, 0.5),
        objects=(
            ObjectState("plate_1", "plate", pose=Pose2(-0.2, 0.0, 0.0), **plate),
            ObjectState("plate_2", "plate", pose=Pose2(0.2, 0.0, 0.0), **plate),
            ObjectState(
                "bowl", "black bowl", "cylinder", (0.12, 0.12, 0.06), Pose2(0.0, 0.15, 0.0),
                color=(0.05, 0.05, 0.05),
            ),
        ),
    )  # fmt: skip


def test_the_objects_involved_prompt_says_where_each_object_is():
    text = objects_involved_prompt("put the bowl on the left plate", _scene()).messages[0].content
    assert "- plate_1 (a white plate): centre x -0.200, y +0.000 m" in text
    assert "- plate_2 (a white plate): centre x +0.200" in text
    assert "'left' is -x" in text


def test_a_colour_the_label_already_says_is_not_said_twice():
    text = objects_involved_prompt("move the bowl", _scene()).messages[0].content
    assert "(a black bowl)" in text and "black black" not in text


def test_a_resting_object_without_z_is_shown_at_the_top_of_its_support():
    s = _scene()
    cup = ObjectState(
        "cup", "cup", "cylinder", (0.08, 0.08, 0.1), Pose2(-0.2, 0.0, 0.0), on="plate_1"
    )
    lines = [json.loads(x) for x in objects_block((*s.objects, cup)).splitlines()]
    assert next(d for d in lines if d["id"] == "cup")["z"] == 0.02


def test_the_placement_prompt_says_an_ambiguous_reference_is_refused():
    s = _scene()
    text = placement_prompt(
        scene=s, instruction="put the bowl on the plate", clause="put the bowl on the plate",
        reference=None,
    ).messages[0].content  # fmt: skip
    assert "fits several here" in text and "refuse, naming the candidates" in text
