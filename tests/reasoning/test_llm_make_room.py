"""The LLM path on a crowded table: the prompt names the bystanders in the way, the
reply may move them aside, and the verifier checks those moves like any other."""

from __future__ import annotations

import json
import math

from tests.support import obj as _obj
from twin.pipeline import plan_instruction
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.llm_planner import LLMPlanner
from twin.reasoning.prompts import PLACEMENT_SCHEMA, PLACEMENT_WITH_ASIDE_SCHEMA
from twin.scene import Scene, Workspace
from twin.testing.fuzz import ScriptedLLM


def crowded() -> Scene:
    return Scene(
        "t",
        Workspace(0.70, 0.50),
        (
            _obj("saucer", "cylinder", (0.14, 0.14, 0.015), -0.15, 0.05, support=True),
            _obj("cup", "cylinder", (0.08, 0.08, 0.09), -0.15, 0.05, on="saucer"),
            _obj("pear", "ellipsoid", (0.07, 0.07, 0.09), 0.20, -0.12),
            _obj("bowl", "cylinder", (0.10, 0.10, 0.06), 0.0, 0.10),
        ),
    ).settled()


def _reply(aside):
    def answer(*, system, messages, schema):
        answer.prompts.append((messages[-1]["content"], schema))
        return json.dumps(
            {
                "placements": [{"id": "pear", "x": -0.15, "y": 0.05, "yaw_deg": 0, "on": "saucer"}],
                "relations": [["on", "pear", "saucer"]],
                "moved_aside": aside,
            }
        )

    answer.prompts = []
    return answer


def _plan(answer, *, make_room=True):
    return plan_instruction(
        crowded(),
        "put the pear on the saucer",
        planner=LLMPlanner(ScriptedLLM(answer)),
        parse=parse_instruction,
        max_rounds=1,
        make_room=make_room,
    )


def test_the_prompt_names_the_bystander_in_the_way_and_the_schema_has_room_for_it():
    answer = _reply([{"id": "cup", "x": -0.15, "y": -0.10, "yaw_deg": 0, "why": "on the saucer"}])
    result = _plan(answer)
    text, schema = answer.prompts[0]
    assert "- cup:" in text and "moved_aside" in text
    assert schema == PLACEMENT_WITH_ASIDE_SCHEMA
    assert result.status == "ok", result.reason
    step = result.steps[0]
    assert [a.id for a in step.moved_aside] == ["cup"]
    assert math.isclose(step.state.get("cup").pose.y, -0.10)
    assert step.state.get("pear").on == "saucer"


def test_without_making_room_the_prompt_offers_no_aside_moves():
    answer = _reply([])
    _plan(answer, make_room=False)
    text, schema = answer.prompts[0]
    assert "Bystanders in the way" not in text and schema == PLACEMENT_SCHEMA


def test_an_aside_move_is_verified_like_any_other():
    # The cup "aside" onto the bowl's footprint: validity rejects it.
    bad = _reply([{"id": "cup", "x": 0.0, "y": 0.10, "yaw_deg": 0, "why": "on the saucer"}])
    result = _plan(bad)
    assert result.status == "refused" and "cup" in result.reason
    # Moving the bowl, which is in no one's way, is refused too.
    idle = _reply(
        [
            {"id": "cup", "x": -0.15, "y": -0.10, "yaw_deg": 0, "why": "on the saucer"},
            {"id": "bowl", "x": 0.25, "y": 0.15, "yaw_deg": 0, "why": "tidy"},
        ]
    )
    result = _plan(idle)
    assert result.status == "refused" and "bowl" in result.reason
