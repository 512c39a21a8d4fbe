"""The LLM path for stacks: the placement prompt and schema carry z and on."""

from __future__ import annotations

import json

from tests.support import box
from twin.reasoning.prompts import PLACEMENT_SCHEMA, PLACEMENT_STACK_SCHEMA, placement_prompt
from twin.scene import Scene, Workspace


def prompt(scene, clause):
    return placement_prompt(scene=scene, instruction=clause, clause=clause, reference=None)


def test_a_stacking_step_shows_heights_and_asks_for_z():
    s = Scene("t", Workspace(), (box("red", 0.0, 0.0), box("blue", 0.0, 0.0, on="red")))
    p = prompt(s, "put the blue block on top of the red block")
    assert p.schema is PLACEMENT_STACK_SCHEMA
    assert "z" in p.schema["properties"]["placements"]["items"]["properties"]
    text = p.messages[0].content
    lines = [json.loads(line) for line in text.splitlines() if line.startswith("{")]
    blue = next(d for d in lines if d["id"] == "blue")
    assert blue["on"] == "red" and blue["z"] == 0.05
    assert "build a tower from the bottom up" in text


def test_a_plain_step_keeps_the_plain_prompt():
    plate = box("plate", 0.1, 0.0, (0.22, 0.22, 0.02), shape="cylinder", support=True)
    egg = box("eggplant", -0.15, 0.0, (0.2, 0.07, 0.06), shape="ellipsoid")
    p = prompt(Scene("t", Workspace(), (egg, plate)), "put the eggplant to the right of the plate")
    assert p.schema is PLACEMENT_SCHEMA
    assert "flat top" not in p.messages[0].content


def test_a_container_is_named_in_the_prompt():
    bowl = box("bowl", 0.1, 0.0, (0.16, 0.16, 0.05), shape="cylinder", container=True)
    apple = box("apple", -0.15, 0.0, (0.07, 0.07, 0.07), shape="ellipsoid")
    p = prompt(Scene("t", Workspace(), (apple, bowl)), "put the apple in the bowl")
    assert p.schema is PLACEMENT_STACK_SCHEMA
    assert '"container": true' in p.messages[0].content
