"""Every SPEC relation at its boundaries (docs/spec.md, "Spatial relations")."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from twin.relations import Relation, check, direction_deg, gap, holds
from twin.scene import ObjectState, Pose2, Scene, Workspace, overlaps

WS = Workspace(2.0, 2.0)


def box(oid, x, y, l=0.10, w=0.10, yaw_deg=0.0, *, label=None, support=False, on=None):
    return ObjectState(
        id=oid,
        label=label or oid,
        shape="box",
        size=(l, w, 0.05),
        pose=Pose2(x, y, math.radians(yaw_deg)),
        support=support,
        on=on,
    )


def scene(*objs):
    return Scene(name="t", workspace=WS, objects=objs)


def rel(name, *args):
    return Relation(name, tuple(args))


# --- geometry underneath -----------------------------------------------------------------


def test_gap_between_axis_aligned_boxes():
    a, b = box("a", 0.0, 0.0), box("b", 0.25, 0.0)
    assert gap(a, b) == pytest.approx(0.15)
    assert gap(a, box("b", 0.05, 0.0)) == 0.0  # overlapping
    assert gap(a, box("b", 0.10, 0.0)) == 0.0  # touching


def test_gap_of_rotated_footprint_uses_the_corner():
    a = box("a", 0.0, 0.0)
    b = box("b", 0.30, 0.0, yaw_deg=45)  # corner pointing at a, half diagonal 0.0707
    assert gap(a, b) == pytest.approx(0.30 - 0.05 - 0.05 * math.sqrt(2), abs=1e-9)


def test_gap_diagonal_corner_to_corner():
    a, b = box("a", 0.0, 0.0), box("b", 0.13, 0.14)
    assert gap(a, b) == pytest.approx(math.hypot(0.03, 0.04))


@pytest.mark.parametrize(
    ("dx", "expected"),
    [(0.097, True), (0.0979, True), (0.0981, False), (0.099, False), (0.0, True)],
)
def test_overlap_is_more_than_two_percent_of_the_smaller(dx, expected):
    # Two 0.1 x 0.1 squares: intersection (0.1 - dx) * 0.1; 2% of 0.01 is at dx = 0.098.
    assert overlaps(box("a", 0.0, 0.0), box("b", dx, 0.0)) is expected


def test_overlap_fraction_is_of_the_smaller_footprint():
    big = box("big", 0.0, 0.0, l=1.0, w=1.0)
    # A 0.1 square whose 5% lies inside the big one: 5% of the small one, 0.05% of the big.
    small = box("small", 0.5 + 0.05 - 0.005, 0.0)
    assert overlaps(big, small)
    assert overlaps(small, big)
    small_out = box("small", 0.5 + 0.05 - 0.0015, 0.0)  # 1.5% of the small one
    assert not overlaps(big, small_out)


def test_direction_deg_convention():
    b = box("b", 0.0, 0.0)
    assert direction_deg(box("a", 1.0, 0.0), b) == pytest.approx(0.0)
    assert direction_deg(box("a", 0.0, 1.0), b) == pytest.approx(90.0)
    assert direction_deg(box("a", -1.0, 0.0), b) == pytest.approx(180.0)
    assert direction_deg(box("a", 0.0, -1.0), b) == pytest.approx(-90.0)


# --- directional relations ---------------------------------------------------------------

DIRECTION_AXES = {
    "right_of": 0.0,
    "behind": 90.0,
    "left_of": 180.0,
    "in_front_of": -90.0,
}


def _small(oid, x, y):
    return box(oid, x, y, l=0.02, w=0.02)


@pytest.mark.parametrize("name", sorted(DIRECTION_AXES))
@pytest.mark.parametrize(("off_deg", "expected"), [(0.0, True), (44.5, True), (45.5, False)])
def test_directional_45_degree_limit(name, off_deg, expected):
    b = _small("b", 0.0, 0.0)
    for sign in (1, -1):
        ang = math.radians(DIRECTION_AXES[name] + sign * off_deg)
        a = _small("a", 0.12 * math.cos(ang), 0.12 * math.sin(ang))
        assert holds(scene(a, b), rel(name, "a", "b")) is expected, (name, off_deg, sign)


@pytest.mark.parametrize("name", sorted(DIRECTION_AXES))
def test_directional_opposite_side_fails(name):
    b = _small("b", 0.0, 0.0)
    ang = math.radians(DIRECTION_AXES[name] + 180.0)
    a = _small("a", 0.1 * math.cos(ang), 0.1 * math.sin(ang))
    result = check(scene(a, b), rel(name, "a", "b"))
    assert not result.ok
    assert "deg off" in result.detail


@pytest.mark.parametrize("name", sorted(DIRECTION_AXES))
@pytest.mark.parametrize(("g", "expected"), [(0.0, True), (0.149, True), (0.151, False)])
def test_directional_gap_at_most_015(name, g, expected):
    b = box("b", 0.0, 0.0)
    ang = math.radians(DIRECTION_AXES[name])
    d = 0.10 + g  # centre distance of two 0.1 squares with this gap along an axis
    a = box("a", d * math.cos(ang), d * math.sin(ang))
    assert gap(a, b) == pytest.approx(g, abs=1e-9)
    assert holds(scene(a, b), rel(name, "a", "b")) is expected


@pytest.mark.parametrize("name", sorted(DIRECTION_AXES))
def test_directional_requires_no_overlap(name):
    b = box("b", 0.0, 0.0)
    ang = math.radians(DIRECTION_AXES[name])
    a = box("a", 0.05 * math.cos(ang), 0.05 * math.sin(ang))  # half overlapping
    result = check(scene(a, b), rel(name, "a", "b"))
    assert not result.ok and "overlaps" in result.detail
    # Touching at the edge is no overlap.
    a = box("a", 0.10 * math.cos(ang), 0.10 * math.sin(ang))
    assert holds(scene(a, b), rel(name, "a", "b"))


def test_left_is_minus_x_from_the_person():
    plate, egg = box("plate", 0.0, 0.0), box("egg", -0.15, 0.0)
    s = scene(egg, plate)
    assert holds(s, rel("left_of", "egg", "plate"))
    assert not holds(s, rel("right_of", "egg", "plate"))
    assert holds(s, rel("right_of", "plate", "egg"))
    front = scene(box("egg", 0.0, -0.15), plate)
    assert holds(front, rel("in_front_of", "egg", "plate"))
    assert not holds(front, rel("behind", "egg", "plate"))


def test_direction_of_coincident_centres_is_no_direction():
    a = ObjectState("a", "a", "box", (0.02, 0.02, 0.02), Pose2(0.0, 0.0), on="b")
    b = box("b", 0.0, 0.0, l=0.3, w=0.3, support=True)
    assert not holds(scene(a, b), rel("right_of", "a", "b"))


# --- beside, near, far -------------------------------------------------------------------


@pytest.mark.parametrize(("g", "expected"), [(0.0, True), (0.099, True), (0.101, False)])
def test_beside_gap_at_most_010(g, expected):
    a, b = box("a", 0.0, 0.0), box("b", 0.10 + g, 0.0)
    assert holds(scene(a, b), rel("beside", "a", "b")) is expected


def test_beside_in_any_direction():
    b = box("b", 0.0, 0.0)
    for ang in range(0, 360, 30):
        r = math.radians(ang)
        a = _small("a", 0.1 * math.cos(r), 0.1 * math.sin(r))
        assert holds(scene(a, b), rel("beside", "a", "b")), ang


def test_beside_fails_on_overlap_and_when_stacked():
    b = box("b", 0.0, 0.0, l=0.3, w=0.3, support=True)
    over = box("a", 0.18, 0.0)  # overlaps b's edge, resting on the table
    assert not holds(scene(over, b), rel("beside", "a", "b"))
    stacked = box("a", 0.0, 0.0, on="b")
    result = check(scene(stacked, b), rel("beside", "a", "b"))
    assert not result.ok and "rests on" in result.detail
    # Either way round.
    assert not holds(scene(stacked, b), rel("beside", "b", "a"))


@pytest.mark.parametrize(("g", "expected"), [(0.0, True), (0.149, True), (0.151, False)])
def test_near_gap_at_most_015(g, expected):
    a, b = box("a", 0.0, 0.0), box("b", 0.0, 0.10 + g)
    assert holds(scene(a, b), rel("near", "a", "b")) is expected


def test_near_holds_when_overlapping():
    # SPEC near is only gap <= 0.15: an object on another is near it.
    b = box("b", 0.0, 0.0, l=0.3, w=0.3, support=True)
    assert holds(scene(box("a", 0.0, 0.0, on="b"), b), rel("near", "a", "b"))


@pytest.mark.parametrize(("g", "expected"), [(0.199, False), (0.201, True), (0.5, True)])
def test_far_from_gap_at_least_020(g, expected):
    a, b = box("a", 0.0, 0.0), box("b", -(0.10 + g), 0.0)
    assert holds(scene(a, b), rel("far_from", "a", "b")) is expected


def test_far_from_measures_the_footprint_gap_not_the_centres():
    # Centres 0.35 apart but the long object reaches to within 0.15.
    a = box("a", 0.0, 0.0, l=0.40, w=0.05)
    b = box("b", 0.35, 0.0)
    assert gap(a, b) == pytest.approx(0.10)
    assert not holds(scene(a, b), rel("far_from", "a", "b"))


# --- on ----------------------------------------------------------------------------------


def plate(x=0.0, y=0.0, support=True):
    return ObjectState(
        "plate", "plate", "cylinder", (0.22, 0.22, 0.02), Pose2(x, y), support=support
    )


def test_on_holds_with_support_centre_inside_and_on_set():
    egg = box("egg", 0.05, 0.05, l=0.2, w=0.07, on="plate")
    assert holds(scene(egg, plate()), rel("on", "egg", "plate"))


def test_on_needs_the_on_field():
    egg = box("egg", 0.0, 0.0, l=0.05, w=0.05)
    result = check(scene(egg, plate()), rel("on", "egg", "plate"))
    assert not result.ok and "does not rest on" in result.detail


def test_on_needs_a_support_or_a_stackable_object():
    egg = box("egg", 0.0, 0.0, l=0.05, w=0.05, on="plate")
    flat = plate(support=False)
    # SPEC 3D: a cylinder has a flat top, so it is stackable unless marked otherwise.
    assert check(scene(egg, flat), rel("on", "egg", "plate")).ok
    result = check(scene(egg, replace(flat, stackable=False)), rel("on", "egg", "plate"))
    assert not result.ok and "not a support" in result.detail


@pytest.mark.parametrize(("x", "expected"), [(0.109, True), (0.111, False)])
def test_on_needs_the_centre_inside_the_footprint(x, expected):
    # The footprint is the 0.22 square; an object hanging over still counts while its
    # centre is inside.
    egg = box("egg", x, 0.0, l=0.2, w=0.07, on="plate")
    assert holds(scene(egg, plate()), rel("on", "egg", "plate")) is expected


def test_on_inside_a_rotated_support():
    tray = ObjectState(
        "tray", "tray", "box", (0.30, 0.10, 0.03), Pose2(0.0, 0.0, math.radians(90)), support=True
    )
    on_long_axis = box("a", 0.0, 0.12, l=0.04, w=0.04, on="tray")  # along T's y after the turn
    off = box("a", 0.12, 0.0, l=0.04, w=0.04, on="tray")
    assert holds(scene(on_long_axis, tray), rel("on", "a", "tray"))
    assert not holds(scene(off, tray), rel("on", "a", "tray"))


# --- between -----------------------------------------------------------------------------


def _between_scene(t, offset):
    b, c = _small("b", 0.0, 0.0), _small("c", 0.5, 0.0)
    a = _small("a", 0.5 * t, offset)
    return scene(a, b, c)


@pytest.mark.parametrize(
    ("t", "expected"), [(0.19, False), (0.21, True), (0.5, True), (0.79, True), (0.81, False)]
)
def test_between_fraction_02_to_08(t, expected):
    assert holds(_between_scene(t, 0.0), rel("between", "a", "b", "c")) is expected


@pytest.mark.parametrize(
    ("offset", "expected"), [(0.099, True), (-0.099, True), (0.101, False), (-0.101, False)]
)
def test_between_offset_at_most_010(offset, expected):
    assert holds(_between_scene(0.5, offset), rel("between", "a", "b", "c")) is expected


def test_between_is_symmetric_in_the_references():
    s = _between_scene(0.25, 0.05)
    assert holds(s, rel("between", "a", "b", "c"))
    assert holds(s, rel("between", "a", "c", "b"))


def test_between_fails_when_overlapping_a_reference():
    b, c = box("b", 0.0, 0.0, l=0.2, w=0.2), box("c", 0.4, 0.0)
    a = box("a", 0.12, 0.0)  # fraction 0.3, but overlapping b
    result = check(scene(a, b, c), rel("between", "a", "b", "c"))
    assert not result.ok and "overlaps" in result.detail


# --- together ----------------------------------------------------------------------------


def test_together_gap_at_most_006():
    a = box("a", 0.0, 0.0)
    assert holds(scene(a, box("b", 0.159, 0.0)), rel("together", "a", "b"))
    assert not holds(scene(a, box("b", 0.161, 0.0)), rel("together", "a", "b"))


def test_together_is_connectivity_not_all_pairs():
    # A chain a - b - c: a and c are 0.3 apart, but every object links to the group.
    a, b, c = box("a", 0.0, 0.0), box("b", 0.15, 0.0), box("c", 0.30, 0.0)
    assert gap(a, c) > 0.06
    assert holds(scene(a, b, c), rel("together", "a", "b", "c"))
    # Break the chain: c drifts away.
    c_far = box("c", 0.32, 0.0)
    result = check(scene(a, b, c_far), rel("together", "a", "b", "c"))
    assert not result.ok and "2 separate groups" in result.detail


def test_together_two_pairs_are_not_one_group():
    objs = (box("a", 0, 0), box("b", 0.12, 0), box("c", 0.6, 0), box("d", 0.72, 0))
    assert not holds(scene(*objs), rel("together", "a", "b", "c", "d"))
    assert holds(scene(*objs), rel("together", "a", "b"))
    assert holds(scene(*objs), rel("together", "c", "d"))


def test_together_forbids_overlap():
    assert not holds(scene(box("a", 0, 0), box("b", 0.05, 0)), rel("together", "a", "b"))


def test_together_of_a_label_means_all_of_them():
    p1 = box("potato_1", 0.0, 0.0, label="potato")
    p2 = box("potato_2", 0.12, 0.0, label="potato")
    assert holds(scene(p1, p2), rel("together", "potato"))
    far = box("potato_2", 0.4, 0.0, label="potato")
    assert not holds(scene(p1, far), rel("together", "potato"))
    # One object alone is not "together".
    assert not holds(scene(p1), rel("together", "potato"))


# --- arguments -------------------------------------------------------------------------


def test_label_argument_means_each_object():
    pl = plate()
    left = box("potato_1", -0.2, 0.0, l=0.08, w=0.06, label="potato")
    right = box("potato_2", 0.2, 0.0, l=0.08, w=0.06, label="potato")
    s = scene(left, right, pl)
    # Not both to the right: the label relation fails, the id one holds.
    assert not holds(s, rel("right_of", "potato", "plate"))
    assert holds(s, rel("right_of", "potato_2", "plate"))
    assert holds(s, rel("left_of", "potato_1", "plate"))
    assert holds(s, rel("beside", "potato", "plate"))
    assert holds(s, rel("near", "plate", "potato"))


def test_id_and_label_resolve_to_the_same_object():
    egg = box("eggplant_1", 0.25, 0.0, label="eggplant")
    s = scene(egg, plate())
    assert holds(s, rel("right_of", "eggplant", "plate"))
    assert holds(s, rel("right_of", "eggplant_1", "plate"))


def test_unknown_argument_fails_with_its_name():
    result = check(scene(plate()), rel("on", "banana", "plate"))
    assert not result.ok and "banana" in result.detail


def test_object_is_never_related_to_itself():
    assert not holds(scene(box("a", 0, 0)), rel("beside", "a", "a"))


def test_relation_arity_and_names_are_checked():
    with pytest.raises(ValueError, match="unknown relation"):
        Relation("above", ("a", "b"))
    with pytest.raises(ValueError, match="takes 3"):
        Relation("between", ("a", "b"))
    assert Relation.from_list(["left_of", "a", "b"]).to_list() == ["left_of", "a", "b"]
    assert str(Relation("between", ("a", "b", "c"))) == "a between b and c"


def test_a_shared_label_never_pairs_an_object_with_itself():
    orange = _small("orange", 0.25, 0.0)
    b1 = box("bowl_1", 0.0, 0.0, label="bowl")
    b2 = box("bowl_2", 0.5, 0.0, label="bowl")
    s = scene(orange, b1, b2)
    assert holds(s, rel("between", "orange", "bowl", "bowl"))
    assert not holds(
        scene(_small("orange", 0.25, 0.2), b1, b2), rel("between", "orange", "bowl", "bowl")
    )
    # Potatoes beside each other: each beside the other one.
    p1 = box("potato_1", 0.0, 0.0, label="potato")
    p2 = box("potato_2", 0.15, 0.0, label="potato")
    assert holds(scene(p1, p2), rel("beside", "potato", "potato"))
    assert not holds(
        scene(p1, box("potato_2", 0.4, 0.0, label="potato")), rel("beside", "potato", "potato")
    )
    result = check(scene(p1), rel("beside", "potato", "potato"))
    assert not result.ok and "more than once" in result.detail


def test_an_object_left_at_the_edge_does_not_leave_the_workspace_by_settling():
    # A menu card given 5 mm over the edge (the SPEC's tolerance) that the simulator settles
    # by 40 um is where the table had it, not a placement that leaves the workspace.
    from twin.relations import validity_violations

    ws = Workspace(0.70, 0.50)
    card = ObjectState("card", "menu", "box", (0.10, 0.15, 0.002), Pose2(-0.025, -0.18, 0.0))
    initial = Scene("edge", ws, (card,))
    settled = Scene("edge", ws, (replace(card, pose=Pose2(-0.025, -0.18004, 0.0)),))
    assert not [p for p in validity_violations(initial, settled) if "workspace" in p]
    # Moved there by a plan (it started elsewhere), the same pose does leave it.
    elsewhere = Scene("edge", ws, (replace(card, pose=Pose2(0.0, 0.0, 0.0)),))
    assert [p for p in validity_violations(elsewhere, settled) if "workspace" in p]
