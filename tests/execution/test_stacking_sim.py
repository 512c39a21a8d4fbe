"""A three-block tower planned, then built in the Drake simulation with real contact."""

from __future__ import annotations

import math

import pytest

from tests.support import box
from twin.bench.runner import SimExecution
from twin.geometry import wrap_angle
from twin.pipeline import plan_instruction
from twin.plan import ParsedClause, ParsedInstruction
from twin.reasoning.offline import OfflinePlanner
from twin.relations import Relation, check
from twin.scene import Scene, Workspace
from twin.verification.factory import make_verifier


@pytest.mark.slow
def test_a_simulated_tower_stands_where_it_was_planned():
    scene = Scene(
        "tower",
        Workspace(0.7, 0.5),
        (
            box("red", -0.15, -0.05, (0.05, 0.05, 0.05)),
            box("green", 0.0, -0.10, (0.045, 0.045, 0.045), 20.0),
            box("blue", 0.15, 0.0, (0.04, 0.04, 0.04), -15.0),
        ),
    )
    tower = (Relation("on", ("green", "red")), Relation("on", ("blue", "green")))
    parsed = ParsedClause("build a tower", tower, ("green", "blue"))
    result = plan_instruction(
        scene,
        "build a tower",
        planner=OfflinePlanner(),
        parse=lambda text, s: ParsedInstruction(text, (parsed,)),
        verifier=make_verifier("twin"),
    )
    assert result.status == "ok", result.reason
    final, executed = SimExecution()(scene, result)
    assert executed["collision_free"], executed["contacts"]
    # Left standing under real contact after the last release.
    assert any("left standing" in e["event"] for e in executed["log"])
    for r in tower:
        assert check(final, r).ok, check(final, r).detail
    planned = result.steps[-1].state
    for oid in ("green", "blue"):
        a, b = final.get(oid), planned.get(oid)
        assert math.hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y) <= 0.005
        assert abs(a.z - b.z) <= 0.005
        turn = math.degrees(wrap_angle(a.pose.yaw - b.pose.yaw))
        assert abs(turn) <= 2.0
