"""The round-3 blind set's tasks that were read as their `expect` says and then refused by the
planner for no reason of the SPEC's geometry (benchmarks/language3/README.md): an "off" said
with the support it goes to, "on the plate next to the sandwich", pawns gathered on their
board, "next to it" where it stands in a box, and a line whose second placement undid the
first. Small scenes, planned offline with the relation verifier (no Drake); then the set's own
tasks the same way."""

from pathlib import Path

import pytest

from tests.support import obj, offline_plan
from twin.bench.scoring import score_plan
from twin.bench.tasks import load_task
from twin.plan import Refusal
from twin.relations import Relation, holds
from twin.scene import Scene, Workspace

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"


def _scene(*objs, size=(0.80, 0.55)):
    return Scene("t", Workspace(*size), tuple(objs)).settled()


def _aside(result):
    return [a.id for s in result.steps for a in s.moved_aside]


def _moves(result):
    return [m.id for s in result.steps for m in s.moves]


def _picnic_basket():
    # language3's picnic basket: 34 x 24 cm, 18 cm deep, 1 cm walls.
    return obj(
        "basket",
        "box",
        (0.34, 0.24, 0.18),
        -0.21,
        0.135,
        support=True,
        container=True,
        wall=0.01,
    )


def picnic():
    return _scene(
        _picnic_basket(),
        obj("plate", "cylinder", (0.24, 0.24, 0.02), 0.12, 0.13, support=True),
        obj("sandwich", "box", (0.12, 0.10, 0.04), 0.12, 0.13, z=0.02, on="plate"),
        obj("banana", "ellipsoid", (0.19, 0.04, 0.04), 0.35, -0.12, 90),
    )


def test_off_said_with_the_support_it_goes_to_is_one_placement():
    # "off the plate" and "in the basket" of one object: the basket placement takes it off;
    # it was proposed twice (off to the table, then into the basket) and refused.
    result = offline_plan(picnic(), "take the sandwich off the plate and put it in the basket")
    assert result.status == "ok", result.reason
    assert _moves(result) == ["sandwich"]
    after = result.steps[-1].state
    assert after.get("sandwich").on == "basket"
    assert holds(after, Relation("off", ("sandwich", "plate")))


def test_on_a_support_next_to_what_stands_on_it():
    # "on the plate next to the sandwich": the search on the plate tests both; the "beside"
    # search that came second looked on the table, where "on the plate" cannot hold.
    result = offline_plan(picnic(), "put the banana on the plate next to the sandwich")
    assert result.status == "ok", result.reason
    after = result.steps[-1].state
    assert after.get("banana").on == "plate"
    assert holds(after, Relation("beside", ("banana", "sandwich")))


def test_on_a_support_said_after_the_side_is_searched_on_the_support():
    result = offline_plan(picnic(), "put the banana next to the sandwich on the plate")
    if result.status == "ok":
        after = result.steps[-1].state
        assert after.get("banana").on == "plate"
        assert holds(after, Relation("beside", ("banana", "sandwich")))
    else:
        # Read another way ("the sandwich on the plate"), it must still not be wrong.
        assert result.status == "refused"


def test_pawns_gather_together_on_their_board():
    pawns = [
        obj(f"pawn_{c}", "cylinder", (0.025, 0.025, 0.045), x, y, label="pawn", z=0.01, on="board")
        for c, x, y in (("red", -0.25, -0.12), ("blue", -0.10, 0.05), ("green", 0.0, 0.12))
    ]
    scene = _scene(obj("board", "box", (0.40, 0.40, 0.01), -0.12, 0.0, support=True), *pawns)
    result = offline_plan(scene, "gather the pawns together")
    assert result.status == "ok", result.reason
    after = result.steps[-1].state
    assert holds(after, Relation("together", ("pawn_red", "pawn_blue", "pawn_green")))
    assert {after.get(p.id).on for p in pawns} == {"board"}


def test_next_to_what_stands_in_a_box_goes_into_the_box():
    # The white die in the middle of a 30 x 20 cm box: no spot on the table is within 10 cm of
    # it with the placing tolerance; the box it stands in has room beside it.
    scene = _scene(
        obj("box", "box", (0.30, 0.20, 0.06), 0.25, 0.16, support=True, container=True),
        obj(
            "die_1",
            "box",
            (0.016, 0.016, 0.016),
            0.25,
            0.16,
            label="die",
            on="box",
            color=(0.95, 0.95, 0.95),
        ),
        obj(
            "die_2", "box", (0.016, 0.016, 0.016), 0.35, -0.15, label="die", color=(0.85, 0.1, 0.1)
        ),
    )
    result = offline_plan(scene, "put the red die next to the white die")
    assert result.status == "ok", result.reason
    after = result.steps[-1].state
    assert holds(after, Relation("beside", ("die_2", "die_1")))
    assert after.get("die_2").on == "box"
    assert _aside(result) == []


def test_placement_order_puts_a_reference_before_what_goes_by_it():
    from twin.reasoning.offline import placement_order

    a = Relation("left_of", ("b3", "b2"))
    b = Relation("left_of", ("b2", "b1"))
    assert placement_order([a, b]) == [b, a]
    assert placement_order([b, a]) == [b, a]
    # A cycle keeps the words' order.
    c = Relation("left_of", ("b1", "b3"))
    assert placement_order([a, b, c]) == [a, b, c]
    # Independent relations keep their order.
    d, e = Relation("near", ("x", "y")), Relation("near", ("z", "y"))
    assert placement_order([d, e]) == [d, e]


def beakers():
    # Smallest on the left now; "biggest on the left" turns the line round, and the right end
    # (the smallest) has no room for the line on its left.
    return _scene(
        obj("beaker_1", "cylinder", (0.05, 0.05, 0.07), -0.28, 0.0, label="beaker"),
        obj("beaker_2", "cylinder", (0.07, 0.07, 0.09), -0.15, 0.0, label="beaker"),
        obj("beaker_3", "cylinder", (0.09, 0.09, 0.12), 0.0, 0.0, label="beaker"),
        size=(0.70, 0.50),
    )


def test_a_line_reversed_is_built_from_its_end():
    result = offline_plan(beakers(), "line the beakers up from biggest to smallest, left to right")
    assert result.status == "ok", result.reason
    after = result.steps[-1].state
    assert holds(after, Relation("left_of", ("beaker_3", "beaker_2")))
    assert holds(after, Relation("left_of", ("beaker_2", "beaker_1")))
    assert _aside(result) == []


def test_a_line_end_moves_rather_than_a_bystander():
    # The line's end stands against the left edge: built by it the line has no room; the end
    # (a lens the words name) moves, the bystander block does not.
    scene = _scene(
        obj("lens_1", "cylinder", (0.08, 0.08, 0.15), -0.30, 0.15, label="lens"),
        obj("lens_2", "cylinder", (0.07, 0.07, 0.06), 0.15, 0.15, label="lens"),
        obj("lens_3", "cylinder", (0.065, 0.065, 0.025), 0.25, 0.15, label="lens"),
        obj("block", "box", (0.05, 0.05, 0.05), 0.0, -0.15),
        size=(0.70, 0.50),
    )
    result = offline_plan(
        scene, "line up the lenses from shortest on the left to tallest on the right"
    )
    assert result.status == "ok", result.reason
    after = result.steps[-1].state
    assert holds(after, Relation("left_of", ("lens_3", "lens_2")))
    assert holds(after, Relation("left_of", ("lens_2", "lens_1")))
    assert "lens_1" in _moves(result)
    assert _aside(result) == []
    assert after.get("block").pose == scene.get("block").pose


@pytest.mark.parametrize(
    "task_file",
    [
        "language3/lang3-picnic-03.yaml",
        "language3/lang3-picnic-09.yaml",
        "language3/lang3-boardgame-09.yaml",
        "language3/lang3-boardgame-10.yaml",
        "language3/lang3-labbench-05.yaml",
        "language3/lang3-photoset-06.yaml",
    ],
)
def test_blind3_tasks_are_satisfied(task_file):
    task = load_task(BENCH / task_file)
    result = offline_plan(task.scene, task.instruction)
    assert score_plan(task, result).outcome == "satisfied", result.reason


# --- several objects into one deep container ---------------------------------------------------


def _deep_basket_with_fruit():
    return _scene(
        _picnic_basket(),
        *[
            obj(f"apple_{k}", "ellipsoid", (0.08, 0.08, 0.075), x, -0.19, label="apple")
            for k, x in ((1, 0.04), (2, 0.14), (3, 0.24))
        ],
        obj("banana", "ellipsoid", (0.19, 0.04, 0.04), 0.35, -0.12, 90),
    )


def test_four_into_a_container_have_a_layout_off_its_walls():
    from twin.reasoning.stacking import _inner_half, _pack_offsets

    scene = _deep_basket_with_fruit()
    basket = scene.get("basket")
    objs = [scene.get(i) for i in ("apple_1", "apple_2", "apple_3", "banana")]
    a, b = _inner_half(basket)
    off_walls = [
        layout
        for layout in _pack_offsets(basket, objs)
        if all(abs(dx) <= a / 2 + 1e-9 and abs(dy) <= b / 2 + 1e-9 for dx, dy in layout)
    ]
    assert off_walls


def test_a_rejected_rounds_layout_is_not_proposed_first_again():
    from twin.reasoning.stacking import _pack

    scene = _deep_basket_with_fruit()
    basket = scene.get("basket")
    objs = [scene.get(i) for i in ("apple_1", "apple_2", "apple_3", "banana")]
    first, second = _pack(scene, objs, basket, 0), _pack(scene, objs, basket, 1)
    assert not isinstance(first, Refusal) and not isinstance(second, Refusal)
    # Not only turned: the spots themselves differ.
    spots = [[(round(o.pose.x, 3), round(o.pose.y, 3)) for o in got] for got in (first, second)]
    assert spots[0] != spots[1]


def test_fruit_into_the_deep_basket_with_the_twin_verifier():
    # language3 picnic-12: the row layout put the banana by the basket's back wall, where the
    # wrist camera hits the wall; the next round's layout is another one.
    from twin.pipeline import plan_instruction
    from twin.reasoning.instruction import parse_instruction
    from twin.reasoning.offline import OfflinePlanner
    from twin.verification import make_verifier

    task = load_task(BENCH / "language3/lang3-picnic-12.yaml")
    result = plan_instruction(
        task.scene,
        task.instruction,
        planner=OfflinePlanner(),
        parse=parse_instruction,
        verifier=make_verifier("twin"),
    )
    assert score_plan(task, result).outcome == "satisfied", result.reason
