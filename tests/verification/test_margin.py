"""The margin check: planar relations must hold by the cell's measured position error."""

import math

import pytest

from twin.cell import load_cell_config
from twin.relations import Relation
from twin.scene import Pose2, load_scene
from twin.verification.margin import margin_check

SCENE = "benchmarks/paper/scenes/eggplant_and_plate.yaml"
FAR = Relation("far_from", ("eggplant", "plate"))


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENE)


def _at(scene, x, y, yaw_deg=90.0):
    e = scene.get("eggplant")
    return scene.replaced(e.moved(Pose2(x, y, math.radians(yaw_deg))))


def test_a_relation_that_holds_by_less_than_the_error_is_refused(scene):
    from twin.relations import holds

    # The plate's footprint reaches x = -0.06; 0.20 m away and the eggplant's half width
    # (35 mm, turned across x): x = -0.297 holds by 2 mm.
    after = _at(scene, -0.297, -0.10)
    assert holds(after, FAR)
    out = margin_check(scene, after, [FAR], error_m=0.006)
    assert out is not None and not out.ok and out.name == "margin"
    assert "6 mm" in out.detail and "eggplant" in out.detail
    assert margin_check(scene, after, [FAR], error_m=0.001).ok


def test_one_that_holds_by_more_passes(scene):
    after = _at(scene, -0.32, -0.10)  # 23 mm more than needed
    assert margin_check(scene, after, [FAR], error_m=0.006).ok


def test_nothing_to_check_without_a_margin_a_planar_relation_or_a_move(scene):
    after = _at(scene, -0.297, -0.10)
    assert margin_check(scene, after, [FAR], error_m=0.0) is None
    assert (
        margin_check(scene, after, [Relation("on", ("eggplant", "plate"))], error_m=0.006) is None
    )
    assert margin_check(scene, scene, [FAR], error_m=0.006) is None


def test_the_cell_carries_the_measured_error_and_the_twin_verifier_uses_it():
    from twin.verification.twin_verifier import TwinVerifier

    cell = load_cell_config()
    assert 0.003 <= cell.verification.position_error_m <= 0.02
    assert TwinVerifier().position_error_m == cell.verification.position_error_m


def test_the_offline_planner_places_far_away_with_the_margin(scene):
    from twin.bench.tasks import load_task
    from twin.pipeline import plan_instruction
    from twin.reasoning.setup import build_reasoning
    from twin.verification import make_verifier

    task = load_task("benchmarks/paper/single-5.yaml")
    reasoning = build_reasoning("offline", learned=False)
    result = plan_instruction(
        task.scene,
        task.instruction,
        planner=reasoning.planner,
        parse=reasoning.parse,
        retriever=reasoning.retriever,
        verifier=make_verifier("twin"),
    )
    assert result.ok, result.reason
    final = result.steps[-1].state
    check = margin_check(
        task.scene, final, [FAR], error_m=load_cell_config().verification.position_error_m
    )
    assert check is not None and check.ok
