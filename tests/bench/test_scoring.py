"""Scoring crafted plan results: satisfied, wrong executions, refused, failed."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from twin.bench.scoring import score_plan
from twin.bench.tasks import load_task
from twin.plan import Move
from twin.result import PlanResult, StepResult, failed, refused
from twin.scene import Pose2, Scene

PAPER = Path(__file__).resolve().parents[2] / "benchmarks" / "paper"


def moved(scene: Scene, oid: str, x: float, y: float, yaw: float = 0.0, on=None):
    obj = scene.get(oid).moved(Pose2(x, y, yaw), on=on)
    return scene.replaced(obj), Move(oid, Pose2(x, y, yaw), on)


def plan(task, *steps) -> PlanResult:
    """steps: (clause, state, moves)."""
    return PlanResult(
        instruction=task.instruction,
        status="ok",
        reason=None,
        steps=tuple(StepResult(c, tuple(m), s) for c, s, m in steps),
        initial=task.scene,
    )


def test_right_of_plate_is_satisfied():
    task = load_task(PAPER / "single-1.yaml")  # plate at (0.05, 0.02), 0.22 wide
    state, move = moved(task.scene, "eggplant", 0.22, 0.02, math.pi / 2)
    score = score_plan(task, plan(task, ("put the eggplant right", state, [move])))
    assert score.outcome == "satisfied" and score.satisfied and score.reason is None
    assert score.steps[0].met and score.steps[0].violations == ()


def test_wrong_side_is_a_wrong_execution():
    task = load_task(PAPER / "single-1.yaml")
    state, move = moved(task.scene, "eggplant", -0.20, 0.02)
    score = score_plan(task, plan(task, ("c", state, [move])))
    assert score.outcome == "wrong" and not score.satisfied
    assert "step 1" in score.reason and "not to the right of" in score.reason


def test_relation_met_but_state_invalid_is_wrong():
    task = load_task(PAPER / "single-5.yaml")
    # Far from the plate but sticking out of the workspace.
    state, move = moved(task.scene, "eggplant", -0.34, -0.24)
    score = score_plan(task, plan(task, ("c", state, [move])))
    assert score.steps[0].met
    assert score.outcome == "wrong" and "leaves the workspace" in score.reason


def test_an_unmoved_object_that_changed_is_wrong():
    task = load_task(PAPER / "single-1.yaml")
    state, move = moved(task.scene, "eggplant", 0.22, 0.02, math.pi / 2)
    state, _ = moved(state, "plate", 0.0, 0.02)  # the plate moved, but no move says so
    state, _ = moved(state, "eggplant", 0.21, 0.02)
    score = score_plan(task, plan(task, ("c", state, [move])))
    assert score.outcome == "wrong" and "plate moved" in score.reason


def test_on_needs_the_support_field():
    task = load_task(PAPER / "multiple-1.yaml")
    plate = task.scene.get("plate").pose
    s1, m1 = moved(task.scene, "potato_1", plate.x - 0.05, plate.y, on="plate")
    s2, m2 = moved(s1, "potato_2", plate.x + 0.05, plate.y, on="plate")
    assert score_plan(task, plan(task, ("c", s2, [m1, m2]))).satisfied
    # The same poses without `on`: overlapping the plate, not on it.
    s1, m1 = moved(task.scene, "potato_1", plate.x - 0.05, plate.y)
    s2, m2 = moved(s1, "potato_2", plate.x + 0.05, plate.y)
    score = score_plan(task, plan(task, ("c", s2, [m1, m2])))
    assert score.outcome == "wrong"
    # Both on it but on top of each other.
    s1, m1 = moved(task.scene, "potato_1", plate.x, plate.y, on="plate")
    s2, m2 = moved(s1, "potato_2", plate.x + 0.01, plate.y, on="plate")
    score = score_plan(task, plan(task, ("c", s2, [m1, m2])))
    assert score.steps[0].met and score.outcome == "wrong" and "overlaps" in score.reason


def test_label_argument_needs_every_potato():
    task = load_task(PAPER / "multiple-1.yaml")
    plate = task.scene.get("plate").pose
    s1, m1 = moved(task.scene, "potato_1", plate.x, plate.y, on="plate")
    score = score_plan(task, plan(task, ("c", s1, [m1])))
    assert score.outcome == "wrong" and "potato_2" in score.reason


@pytest.mark.parametrize("swap", [False, True])
def test_any_accepts_either_assignment(swap):
    task = load_task(PAPER / "multiple-3.yaml")  # plate at (0.10, 0.00)
    left, right = ("potato_2", "potato_1") if swap else ("potato_1", "potato_2")
    s1, m1 = moved(task.scene, left, -0.10, 0.0)
    s2, m2 = moved(s1, right, 0.30, 0.0)
    score = score_plan(task, plan(task, ("c", s2, [m1, m2])))
    assert score.satisfied
    assert score.steps[0].alternative == (1 if swap else 0)


def test_any_fails_when_no_alternative_holds():
    task = load_task(PAPER / "multiple-3.yaml")
    s1, m1 = moved(task.scene, "potato_1", 0.30, 0.0)
    s2, m2 = moved(s1, "potato_2", 0.30, 0.15)  # both to the right
    score = score_plan(task, plan(task, ("c", s2, [m1, m2])))
    assert score.outcome == "wrong"
    assert "alternative 0" in score.reason and "alternative 1" in score.reason


def test_sequential_validity_is_relative_to_the_previous_step():
    task = load_task(PAPER / "sequential-1.yaml")  # on the plate, then beside it
    plate = task.scene.get("plate").pose
    s1, m1 = moved(task.scene, "eggplant", plate.x, plate.y, on="plate")
    s2, m2 = moved(s1, "eggplant", plate.x - 0.20, plate.y - 0.15)
    score = score_plan(task, plan(task, ("on", s1, [m1]), ("beside", s2, [m2])))
    assert score.satisfied, score.reason
    # Second step fails its expectation.
    s2, m2 = moved(s1, "eggplant", 0.30, 0.02, math.pi / 2)
    score = score_plan(task, plan(task, ("on", s1, [m1]), ("beside", s2, [m2])))
    assert score.outcome == "wrong" and score.reason.startswith("step 2")
    assert score.steps[0].ok and not score.steps[1].ok


def test_missing_or_extra_steps_are_wrong():
    task = load_task(PAPER / "sequential-1.yaml")
    plate = task.scene.get("plate").pose
    s1, m1 = moved(task.scene, "eggplant", plate.x, plate.y, on="plate")
    score = score_plan(task, plan(task, ("on", s1, [m1])))
    assert score.outcome == "wrong" and "expects 2" in score.reason
    single = load_task(PAPER / "single-1.yaml")
    state, move = moved(single.scene, "eggplant", 0.22, 0.02, math.pi / 2)
    score = score_plan(single, plan(single, ("a", state, [move]), ("b", state, [])))
    assert score.outcome == "wrong" and "2 steps" in score.reason


def test_refused_and_failed_are_counted_apart():
    task = load_task(PAPER / "single-1.yaml")
    r = score_plan(task, refused(task.instruction, "no room to the right"))
    assert r.outcome == "refused" and r.reason == "no room to the right" and not r.satisfied
    f = score_plan(task, failed(task.instruction, "backend down"))
    assert f.outcome == "failed" and f.reason == "backend down"


def test_executed_final_state_replaces_the_planned_one():
    task = load_task(PAPER / "single-1.yaml")
    state, move = moved(task.scene, "eggplant", 0.22, 0.02, math.pi / 2)
    result = plan(task, ("c", state, [move]))
    # The simulated eggplant rolled back to the left of the plate.
    rolled, _ = moved(task.scene, "eggplant", -0.15, 0.02)
    score = score_plan(task, result, final_state=rolled)
    assert score.outcome == "wrong" and "executed" in score.steps[0].detail
    # And an execution that pushed the plate is invalid even if the relation holds.
    pushed, _ = moved(state, "plate", 0.03, 0.02)
    score = score_plan(task, result, final_state=pushed)
    assert score.outcome == "wrong" and "plate moved" in score.reason
    assert score_plan(task, result, final_state=state).satisfied


def test_score_json_shape():
    task = load_task(PAPER / "single-1.yaml")
    state, move = moved(task.scene, "eggplant", 0.22, 0.02, math.pi / 2)
    j = score_plan(task, plan(task, ("c", state, [move]))).to_json()
    assert j["outcome"] == "satisfied" and j["satisfied"] is True
    assert j["steps"][0]["valid"] is True and j["steps"][0]["alternative"] == 0
