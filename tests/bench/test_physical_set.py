"""The blind physical-skills set (benchmarks/physical, issue 23) as a regression test: a fast
subset planned with the reference method and the twin's verifier (Drake geometry, reach,
IK and collision checks of the grasps). The whole set, executed in simulation, is
`twin bench benchmarks/physical --execute sim` (see its README)."""

from __future__ import annotations

from pathlib import Path

import pytest

from twin.bench.methods import build_methods
from twin.bench.runner import run_task
from twin.bench.tasks import load_tasks

SET = Path(__file__).resolve().parents[2] / "benchmarks" / "physical"
# One of each skill the set measures: round in round, a tall bottle held by a basket's
# walls, a bowl picked by its rim into another, cutlery 2 cm apart, and refusals for the
# real reason (too big for the cup, nothing rests on a ball).
FAST = {
    "phys-container-01": None,
    "phys-container-08": None,
    "phys-container-05": None,
    "phys-container-13": "does not fit inside",
    "phys-stack-07": "ball",
}


@pytest.fixture(scope="module")
def method():
    (m,) = build_methods(["reference"])
    return m


@pytest.fixture(scope="module")
def tasks():
    return {t.id: t for t in load_tasks([SET])}


def test_the_set_loads_and_names_its_scenes(tasks):
    assert len(tasks) == 52
    assert {t.scene_path.parent.name for t in tasks.values()} == {"scenes"}


@pytest.mark.parametrize("task_id", sorted(FAST))
def test_a_fast_subset_is_planned_or_refused_for_the_real_reason(method, tasks, task_id):
    run = run_task(tasks[task_id], method)
    assert run.score.outcome == "satisfied", run.score.reason or run.result.reason
    words = FAST[task_id]
    if words is not None:
        assert words in run.result.reason


def test_cutlery_2_cm_apart_is_refused_naming_the_neighbour_the_fingers_need_moved(method, tasks):
    # The fork lies 2.0 cm from the knife: with the cell's 6 mm position error kept from
    # every neighbour at the grasp the fingers do not fit there, and the words do not say the
    # knife may move (the task's may_move is the scorer's, not the user's): refused naming it.
    task = tasks["phys-tight-06"]
    run = run_task(task, method)
    assert run.score.outcome == "refused"
    assert "moving knife aside would make room" in run.result.reason
