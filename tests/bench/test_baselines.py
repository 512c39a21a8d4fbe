"""The Random and Geometric baselines produce valid proposals behind the StepPlanner API."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from twin.baselines import GeometricPlanner, RandomPlanner, half_extents
from twin.bench.tasks import load_task, load_tasks
from twin.pipeline import plan_instruction
from twin.plan import ParsedClause, Refusal, StepRequest
from twin.reasoning.instruction import parse_instruction
from twin.verification import AcceptFirstVerifier

PAPER = Path(__file__).resolve().parents[2] / "benchmarks" / "paper"


def request_for(task, clause_index=0, feedback=()):
    parsed = parse_instruction(task.instruction, task.scene)
    clause = parsed.clauses[clause_index]
    return StepRequest(task.scene, clause.text, task.instruction, clause, None, feedback)


@pytest.mark.parametrize(
    "planner", [RandomPlanner(seed=3), GeometricPlanner()], ids=lambda p: p.name
)
def test_proposals_move_only_the_parsed_objects_inside_the_workspace(planner):
    for task in load_tasks([PAPER]):
        req = request_for(task)
        prop = planner.propose(req)
        assert not isinstance(prop, Refusal), task.id
        ids = [p.id for p in prop.placements]
        assert set(req.parsed.moved) <= set(ids) <= set(req.parsed.moved) | set(task.scene.ids)
        ws = task.scene.workspace
        for p in prop.placements:
            obj = task.scene.get(p.id)
            hx, hy = half_extents(obj, p.pose.yaw)
            assert abs(p.pose.x) + hx <= ws.size_x / 2 + 1e-9, (task.id, p)
            assert abs(p.pose.y) + hy <= ws.size_y / 2 + 1e-9, (task.id, p)
            assert p.on is None or task.scene.get(p.on).support


def test_random_is_seeded_and_independent_of_order():
    task = load_task(PAPER / "single-1.yaml")
    a = RandomPlanner(seed=1).propose(request_for(task))
    b = RandomPlanner(seed=1).propose(request_for(task))
    c = RandomPlanner(seed=2).propose(request_for(task))
    assert a.placements == b.placements
    assert a.placements != c.placements
    # A repair round draws anew.
    d = RandomPlanner(seed=1).propose(request_for(task, feedback=("instruction check failed",)))
    assert d.placements != a.placements


def test_random_spreads_over_the_workspace():
    task = load_task(PAPER / "single-1.yaml")
    xs, ys = [], []
    for seed in range(60):
        p = RandomPlanner(seed=seed).propose(request_for(task)).placements[0]
        xs.append(p.pose.x)
        ys.append(p.pose.y)
    assert min(xs) < -0.15 and max(xs) > 0.15
    assert min(ys) < -0.1 and max(ys) > 0.1


def test_random_landing_on_a_support_rests_on_it():
    task = load_task(PAPER / "multiple-1.yaml")
    plate = task.scene.get("plate")
    hits = 0
    for seed in range(80):
        for p in RandomPlanner(seed=seed).propose(request_for(task)).placements:
            inside = abs(p.pose.x - plate.pose.x) < 0.11 and abs(p.pose.y - plate.pose.y) < 0.11
            assert (p.on == "plate") == inside
            hits += inside
    assert hits > 0


def test_geometric_puts_the_objects_in_a_line_with_a_fixed_gap():
    task = load_task(PAPER / "multiple-2.yaml")  # two potatoes beside the plate
    prop = GeometricPlanner(gap=0.05).propose(request_for(task))
    plate = task.scene.get("plate")
    xs = [plate.pose.x] + [p.pose.x for p in prop.placements]
    assert all(p.pose.y == pytest.approx(plate.pose.y) for p in prop.placements)
    assert all(p.pose.yaw == 0.0 for p in prop.placements)
    objs = [plate] + [task.scene.get(p.id) for p in prop.placements]
    order = sorted(range(3), key=lambda i: xs[i])
    for i, j in zip(order, order[1:], strict=False):
        gap = (xs[j] - objs[j].length / 2) - (xs[i] + objs[i].length / 2)
        assert gap == pytest.approx(0.05)


def test_geometric_without_a_reference_lines_up_from_the_first_object():
    task = load_task(PAPER / "multiple-5.yaml")  # potatoes together
    prop = GeometricPlanner().propose(request_for(task))
    first = task.scene.get("potato_1")
    assert prop.placements[0].id == "potato_1"
    assert (prop.placements[0].pose.x, prop.placements[0].pose.y) == (first.pose.x, first.pose.y)
    assert prop.placements[1].pose.y == pytest.approx(first.pose.y)


def test_geometric_turns_back_at_the_workspace_edge():
    task = load_task(PAPER / "sequential-5.yaml")  # right of the potato at x = 0.24
    prop = GeometricPlanner().propose(request_for(task))
    assert prop.placements[0].pose.x < task.scene.get("potato").pose.x


def test_unparsed_clause_is_refused_with_the_parser_reason():
    task = load_task(PAPER / "single-1.yaml")
    clause = ParsedClause("dance", error="no relation in 'dance'")
    req = StepRequest(task.scene, "dance", "dance", clause)
    for planner in (RandomPlanner(), GeometricPlanner()):
        out = planner.propose(req)
        assert isinstance(out, Refusal) and "dance" in out.reason


def test_baselines_through_the_pipeline_give_spec_plan_results():
    task = load_task(PAPER / "sequential-2.yaml")
    for planner in (RandomPlanner(seed=0), GeometricPlanner()):
        result = plan_instruction(
            task.scene,
            task.instruction,
            planner=planner,
            parse=parse_instruction,
            verifier=AcceptFirstVerifier(),
        )
        assert result.status == "ok" and result.method == planner.name
        j = result.to_json()
        assert len(j["steps"]) == 2
        assert all(len(s["state"]) == len(task.scene.objects) for s in j["steps"])
        assert j["steps"][0]["moves"][0]["id"] == "eggplant"
        assert math.isfinite(j["steps"][1]["moves"][0]["to"][0])
