"""The closed loop's logic on a scripted cell: compare with the plan, go on, re-plan or stop.

The arm and camera here are fakes that carry out each move exactly (plus a scripted
disturbance) and 'see' the true table; the Drake-simulated cell is tested in
test_sim_disturbances.py.
"""

import math
from dataclasses import dataclass

import numpy as np
import pytest

from tests.support import moves_plan
from twin.execution.base import Capture, ExecutionResult
from twin.execution.closed_loop import (
    LoopConfig,
    LoopSetup,
    compare,
    final_relations,
    run_closed_loop,
)
from twin.execution.disturb import nudged, removed
from twin.relations import Relation
from twin.result import refused
from twin.scene import Pose2, load_scene

SCENE = "examples/scenes/kitchen_five.yaml"


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENE)


def _plan(scene, moves, relations):
    """An ok plan of one step per (id, pose, on) move, with the given relations."""
    return moves_plan(
        scene, moves, step_per_move=True, relations=relations, instruction="rearrange"
    )


@dataclass
class _Obs:
    scene: object


class ScriptedCell:
    """Carries each move out exactly, then applies the scripted disturbance of that pick."""

    def __init__(self, truth, disturb=None):
        self.truth = truth
        self.disturb = disturb or {}
        self.executed = []
        self.captures = 0

    def q(self):
        return np.zeros(6) + len(self.executed)

    def execute(self, motion_plan, *, scene, replanned=False):
        (move,) = motion_plan.moves
        self.truth = self.truth.replaced(self.truth.get(move.id).moved(move.pose, on=move.on))
        self.executed.append((move.id, replanned, motion_plan.start_q))
        hit = self.disturb.pop(len(self.executed) - 1, None)
        if hit is not None:
            self.truth = hit(self.truth)
        return ExecutionResult(self.truth, True, 0.02, 0.1, 1.0, 0.1)

    def capture(self):
        self.captures += 1
        return Capture(rgb=None, depth=np.zeros((2, 2)), intrinsics=None, X_TC=np.eye(4))


@dataclass(frozen=True)
class _Motion:
    moves: tuple
    start_q: np.ndarray


def _setup(cell, replan, **kw):
    return LoopSetup(
        camera=cell,
        replan=replan,
        plan_motion=lambda scene, plan, *, start_q: _Motion(plan.steps[0].moves, start_q),
        observe=lambda capture, prior: _Obs(cell.truth),
        **kw,
    )


def test_compare_finds_what_is_off_and_only_that(scene):
    egg = scene.get(scene.ids[0])
    config = LoopConfig()
    assert compare(scene, scene, config) == []
    small = scene.replaced(egg.moved(Pose2(egg.pose.x + 0.01, egg.pose.y, egg.pose.yaw)))
    assert compare(scene, small, config) == []
    far = nudged(scene, _nudge(egg.id, 0.025, 0.0))
    (d,) = compare(scene, far, config)
    assert d.object_id == egg.id and d.distance_m == pytest.approx(0.025)
    assert "2.5 cm from where the plan put it" in d.describe()
    gone = removed(scene, egg.id)
    (v,) = compare(scene, gone, config)
    assert v.vanished and egg.id in v.describe()
    (n,) = compare(gone, scene, config)
    assert n.new and n.object_id == egg.id


def test_a_turn_counts_only_for_elongated_objects(scene):
    config = LoopConfig()
    for obj in scene.objects:
        turned = scene.replaced(obj.moved(Pose2(obj.pose.x, obj.pose.y, obj.pose.yaw + 0.8)))
        elongated = max(obj.size[:2]) > 1.3 * min(obj.size[:2])
        assert bool(compare(scene, turned, config)) == elongated, obj.id
        # Half a turn looks the same from above.
        flipped = scene.replaced(obj.moved(Pose2(obj.pose.x, obj.pose.y, obj.pose.yaw + math.pi)))
        assert compare(scene, flipped, config) == []


def _nudge(oid, dx, dy):
    from twin.execution.disturb import Disturbance

    return Disturbance("nudge", oid, dx, dy)


def _two_step(scene):
    a, b = [o for o in scene.objects if not o.support][:2]
    moves = [(a.id, Pose2(0.10, 0.18, 0.0), None), (b.id, Pose2(-0.10, 0.18, 0.0), None)]
    rels = [Relation("right_of", (a.id, b.id)), Relation("left_of", (b.id, a.id))]
    plan = _plan(scene, moves, rels)
    assert final_relations(plan) == rels
    return a, b, plan


def test_as_planned_goes_on_pick_by_pick_from_where_the_arm_is(scene):
    a, b, plan = _two_step(scene)
    cell = ScriptedCell(scene)
    out = run_closed_loop(plan, arm=cell, setup=_setup(cell, lambda s: pytest.fail("replan")))
    assert out.status == "done" and out.satisfied and out.replans == 0
    assert [e[0] for e in cell.executed] == [a.id, b.id] and cell.captures == 2
    # Each pick-and-place is planned from where the arm stands after the last one.
    assert [float(e[2][0]) for e in cell.executed] == [0.0, 1.0]
    assert [look.action for look in out.looks] == ["continue", "continue"]
    assert out.difference() == []


def test_a_nudge_beyond_tolerance_is_replanned_from_what_is_seen(scene):
    a, b, plan = _two_step(scene)
    cell = ScriptedCell(scene, {0: lambda s: nudged(s, _nudge(a.id, -0.05, 0.0))})
    seen_by_planner = []

    def replan(seen):
        seen_by_planner.append(seen)
        pose = seen.get(a.id).pose
        assert pose.x == pytest.approx(0.05)  # planned from the table as seen
        return _plan(
            seen,
            [(a.id, Pose2(0.10, 0.18, 0.0), None), (b.id, Pose2(-0.10, 0.18, 0.0), None)],
            [Relation("right_of", (a.id, b.id)), Relation("left_of", (b.id, a.id))],
        )

    out = run_closed_loop(plan, arm=cell, setup=_setup(cell, replan))
    assert out.status == "done" and out.satisfied and out.replans == 1
    assert out.looks[0].action == "replan" and out.looks[0].deviations[0].object_id == a.id
    # The re-planned moves are marked as such (the real cell asks again before them).
    assert [(e[0], e[1]) for e in cell.executed] == [(a.id, False), (a.id, True), (b.id, False)]


def test_a_vanished_object_stops_the_run_and_nothing_more_moves(scene):
    a, b, plan = _two_step(scene)
    cell = ScriptedCell(scene, {0: lambda s: removed(s, b.id)})
    out = run_closed_loop(plan, arm=cell, setup=_setup(cell, lambda s: pytest.fail("replan")))
    assert out.status == "stopped" and not out.satisfied
    assert out.reason.startswith(f"{b.id} vanished")
    assert [e[0] for e in cell.executed] == [a.id]


def test_a_refused_replan_stops_with_the_object_and_how_far_it_is_off(scene):
    a, b, plan = _two_step(scene)
    cell = ScriptedCell(scene, {0: lambda s: nudged(s, _nudge(a.id, 0.0, -0.04))})
    out = run_closed_loop(
        plan,
        arm=cell,
        setup=_setup(cell, lambda s: refused("rearrange", "no free place to the right")),
    )
    assert out.status == "stopped" and len(cell.executed) == 1
    assert f"{a.id} is 4.0 cm from where the plan put it" in out.reason
    assert "refused: no free place to the right" in out.reason


def test_replanning_is_bounded(scene):
    a, b, plan = _two_step(scene)
    # Every placement of a is knocked off again.
    knocks = {i: (lambda s: nudged(s, _nudge(a.id, -0.05, 0.0))) for i in range(10)}
    cell = ScriptedCell(scene, knocks)
    out = run_closed_loop(plan, arm=cell, setup=_setup(cell, lambda s: _replan_a(s, a, b)))
    assert out.status == "stopped" and out.replans == LoopConfig().max_replans
    assert f"after {out.replans} re-plan(s)" in out.reason and not out.satisfied


def _replan_a(seen, a, b):
    return _plan(
        seen,
        [(a.id, Pose2(0.10, 0.18, 0.0), None)],
        [Relation("right_of", (a.id, b.id))],
    )


def test_only_relations_that_hold_at_the_end_are_asked_of_the_table(scene):
    a, b, _ = _two_step(scene)
    first, second = Relation("right_of", (a.id, b.id)), Relation("left_of", (a.id, b.id))
    moves = [(a.id, Pose2(0.28, 0.18, 0.0), None), (a.id, Pose2(-0.05, 0.18, 0.0), None)]
    undone = _plan(scene, moves, [first, second])
    assert final_relations(undone) == [second]


def test_a_table_that_does_not_satisfy_the_instruction_at_the_end_is_replanned(scene):
    a, b, plan = _two_step(scene)
    # With a wide tolerance the last look lets a knock of a to the far left pass; the end
    # check finds the relations broken on the table as seen and re-plans.
    cell = ScriptedCell(scene, {1: lambda s: nudged(s, _nudge(a.id, -0.30, 0.0))})
    calls = []

    def replan(seen):
        calls.append(seen)
        return _replan_a(seen, a, b)

    out = run_closed_loop(
        plan, arm=cell, setup=_setup(cell, replan, config=LoopConfig(tolerance_m=0.5))
    )
    assert len(calls) == 1 and out.replans == 1
    assert out.status == "done" and out.satisfied
    assert [e[0] for e in cell.executed] == [a.id, b.id, a.id]


def test_meshcat_shows_the_observed_objects_and_the_plans_ghosts(scene):
    from twin.execution.loop_view import OBSERVED_PATH, PLANNED_PATH, draw_observed_and_planned
    from twin.viz import start_meshcat

    meshcat = start_meshcat()
    a = scene.objects[0]
    seen = removed(nudged(scene, _nudge(a.id, 0.05, 0.0)), scene.objects[1].id)
    draw_observed_and_planned(meshcat, observed=seen, planned=scene)
    for obj in scene.objects:
        assert meshcat.HasPath(f"{PLANNED_PATH}/{obj.id}")
        assert meshcat.HasPath(f"{OBSERVED_PATH}/{obj.id}") == seen.has(obj.id)
    # The next look replaces the layers: no stale object is left drawn.
    draw_observed_and_planned(meshcat, observed=removed(seen, a.id), planned=seen)
    assert not meshcat.HasPath(f"{OBSERVED_PATH}/{a.id}")
    assert not meshcat.HasPath(f"{PLANNED_PATH}/{scene.objects[1].id}")


def test_a_replan_meeting_the_instruction_another_way_is_judged_by_its_own_relations(scene):
    # "one potato left of the plate, the other right of it": a re-plan may swap them.
    a, b, plan = _two_step(scene)
    cell = ScriptedCell(scene, {0: lambda s: nudged(s, _nudge(a.id, -0.05, 0.0))})

    def replan(seen):
        return _plan(
            seen, [(a.id, Pose2(0.0, 0.18, 0.0), None)], [Relation("left_of", (a.id, b.id))]
        )

    out = run_closed_loop(plan, arm=cell, setup=_setup(cell, replan))
    assert out.status == "done" and out.satisfied and out.replans == 1
