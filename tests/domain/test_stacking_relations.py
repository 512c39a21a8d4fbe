"""SPEC 3D: stackable objects, `on` through a chain, z at the top, container rims, validity."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from tests.support import box
from twin.relations import Relation, check, validity_violations
from twin.scene import Pose2, Scene, Workspace


def scene(*objs):
    return Scene("t", Workspace(0.7, 0.5), objs)


def rel(name, *args):
    return Relation(name, tuple(args))


def test_stackable_follows_the_spec_default():
    assert box("a").is_stackable
    assert box("c", shape="cylinder").is_stackable
    assert not box("e", shape="ellipsoid").is_stackable
    assert not box("a", stackable=False).is_stackable
    # A support always carries things, whatever its shape.
    assert box("p", shape="ellipsoid", support=True).is_stackable


def test_on_holds_through_a_chain_with_z_at_the_top():
    s = scene(box("a"), box("b", on="a"), box("c", size=(0.04, 0.04, 0.04), on="b"))
    assert [o.z for o in s.objects] == pytest.approx([0.0, 0.05, 0.10])
    assert check(s, rel("on", "b", "a")).ok
    assert check(s, rel("on", "c", "b")).ok
    # c rests on b, not on a: `on` is the direct support only.
    assert not check(s, rel("on", "c", "a")).ok
    assert validity_violations(s, s) == []


@pytest.mark.parametrize(("dz", "ok"), [(0.004, True), (0.006, False)])
def test_on_needs_z_within_5_mm_of_the_top(dz, ok):
    s = scene(box("a"), box("b", on="a"))
    lifted = replace(s, objects=(s.get("a"), replace(s.get("b"), z=0.05 + dz)))
    result = check(lifted, rel("on", "b", "a"))
    assert result.ok is ok
    if not ok:
        assert "not on a's top" in result.detail


def test_nothing_rests_on_an_ellipsoid():
    s = scene(box("egg", shape="ellipsoid"), box("b", on="egg"))
    assert not check(s, rel("on", "b", "egg")).ok
    assert any("not stackable" in p for p in validity_violations(s, s))


def test_a_container_needs_the_whole_footprint_inside():
    bowl = box("bowl", size=(0.16, 0.16, 0.05), shape="cylinder", support=True, container=True)
    # SPEC: inside the inner outline (the footprint less the 5 mm wall), round for a bowl.
    inside = box("apple", 0.02, 0.0, size=(0.07, 0.07, 0.07), on="bowl")
    over_rim = box("apple", 0.04, 0.0, size=(0.07, 0.07, 0.07), on="bowl")
    assert check(scene(bowl, inside), rel("on", "apple", "bowl")).ok
    result = check(scene(bowl, over_rim), rel("on", "apple", "bowl"))
    assert not result.ok and "rim" in result.detail
    # The same footprint on a plate (no walls) is on it: only the centre must be over it.
    plate = replace(bowl, id="plate", label="plate", container=False)
    assert check(scene(plate, replace(over_rim, on="plate")), rel("on", "apple", "plate")).ok


def test_overlap_is_allowed_only_along_an_on_chain():
    a, b = box("a"), box("b", on="a")
    c = box("c", 0.02, 0.0, size=(0.04, 0.04, 0.04), on="b")
    assert validity_violations(scene(a, b, c), scene(a, b, c)) == []
    # Two objects resting on the same plate may not overlap each other.
    plate = box("plate", size=(0.22, 0.22, 0.02), shape="cylinder", support=True)
    x = box("x", 0.0, 0.0, on="plate")
    y = box("y", 0.02, 0.0, on="plate")
    problems = validity_violations(scene(plate, x, y), scene(plate, x, y))
    assert problems and "overlaps" in problems[0]
    # Standing beside a stack's base on the table, overlapping it, is not allowed.
    d = box("d", 0.02, 0.0)
    assert validity_violations(scene(a, d), scene(a, d))


def test_off_means_no_longer_on_it():
    s = scene(box("a"), box("b", on="a"))
    assert not check(s, rel("off", "b", "a")).ok
    moved = s.replaced(s.get("b").moved(Pose2(0.15, 0.0)))
    assert moved.get("b").z == 0.0
    assert check(moved, rel("off", "b", "a")).ok


def test_state_entries_carry_z_and_on():
    s = scene(box("a"), box("b", on="a"))
    entries = {e["id"]: e for e in s.to_state()}
    assert entries["b"]["z"] == pytest.approx(0.05) and entries["b"]["on"] == "a"
    assert entries["a"]["z"] == 0.0 and entries["a"]["on"] is None


def test_round_in_round_and_contents_on_the_floor():
    # issue 23: an 8 cm apple in a 12 cm bowl (4 mm wall): its square footprint's diagonal
    # (11.3 cm) is wider than the inner circle (11.2 cm), the apple itself is not.
    bowl = replace(
        box("bowl", size=(0.12, 0.12, 0.06), shape="cylinder", support=True, container=True),
        wall=0.004,
    )
    apple = box("apple", size=(0.08, 0.08, 0.075), shape="ellipsoid", on="bowl")
    s = scene(bowl, apple)
    # Contents rest on the floor: the container's z plus its wall.
    assert s.get("apple").z == pytest.approx(0.004)
    assert check(s, rel("on", "apple", "bowl")).ok
    square = replace(apple, shape="box")
    assert not check(scene(bowl, square), rel("on", "apple", "bowl")).ok
    # Between the floor and the rim is in it; above the rim is not.
    high = replace(apple, z=0.07)
    assert not check(Scene("t", Workspace(), (bowl, high)), rel("on", "apple", "bowl")).ok
    # An ellipse in an ellipse: a lemon along an oval dish fits, across it does not.
    dish = replace(bowl, id="dish", label="dish", size=(0.24, 0.15, 0.05), wall=0.005)
    lemon = box("lemon", size=(0.2, 0.06, 0.05), shape="ellipsoid", on="dish")
    assert check(scene(dish, lemon), rel("on", "lemon", "dish")).ok
    turned = replace(lemon, pose=Pose2(0.0, 0.0, math.pi / 2))
    assert not check(scene(dish, turned), rel("on", "lemon", "dish")).ok
