"""Blind-set tasks that once moved a bystander needlessly or refused (SPEC "Making room",
"Stacking and containers"): planned offline with the relation verifier (no Drake)."""

from pathlib import Path

import pytest

from tests.support import offline_plan
from twin.bench.scoring import score_plan
from twin.bench.tasks import load_task

BLIND = Path(__file__).resolve().parents[2] / "benchmarks" / "language" / "blind"


def _run(task_id):
    task = load_task(BLIND / f"{task_id}.yaml")
    result = offline_plan(task.scene, task.instruction)
    return task, result, score_plan(task, result)


def test_a_second_relation_of_the_same_object_does_not_clear_a_pick_at_its_goal():
    # bar-08: four far_from relations of the knife; the second was planned with the knife
    # already at its first goal, beside the shaker, and "cleared its pick" there.
    _, result, score = _run("bar-08")
    assert result.status == "ok", result.reason
    assert [a.id for s in result.steps for a in s.moved_aside] == []
    assert score.outcome == "satisfied", score.reason


@pytest.mark.parametrize("task_id", ["office-06", "office-13"])
def test_a_pen_goes_in_the_tray_beside_the_highlighter(task_id):
    _, result, score = _run(task_id)
    assert result.status == "ok", result.reason
    assert [a.id for s in result.steps for a in s.moved_aside] == []
    assert score.outcome == "satisfied", score.reason


def test_taking_out_of_a_tray_and_placing_beside_in_one_clause():
    # office-08: the beside relation moves the highlighter out of the tray first; the 'off'
    # then already holds, which is done, not "nothing to take off".
    task, result, score = _run("office-08")
    assert result.status == "ok", result.reason
    assert score.outcome == "satisfied", score.reason
    assert task.scene.get("highlighter").on == "pen_tray"


def test_nothing_to_take_off_is_still_refused():
    task = load_task(BLIND / "office-08.yaml")
    result = offline_plan(task.scene, "take the stapler out of the tray")
    assert result.status == "refused"
    assert "not on" in result.reason
