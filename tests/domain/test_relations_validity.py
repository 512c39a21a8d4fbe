"""SPEC state validity: overlap, support, workspace, unconcerned objects, object set."""

from __future__ import annotations

import math
from dataclasses import replace

from twin.relations import is_valid, validity_violations
from twin.scene import ObjectState, Pose2, Scene, Workspace


def obj(oid, x, y, l=0.10, w=0.10, yaw_deg=0.0, *, support=False, on=None, label=None):
    return ObjectState(
        oid, label or oid, "box", (l, w, 0.04), Pose2(x, y, math.radians(yaw_deg)), support, on
    )


WS = Workspace(0.70, 0.50)


def sc(*objs):
    return Scene("v", WS, objs)


PLATE = obj("plate", 0.10, 0.0, 0.22, 0.22, support=True)
EGG = obj("egg", -0.20, 0.0, 0.10, 0.05)
POT = obj("pot", -0.20, 0.15, 0.08, 0.06)
START = sc(EGG, POT, PLATE)


def test_unchanged_scene_is_valid():
    assert validity_violations(START, START) == []
    assert is_valid(START, START, concerned=[])


def test_overlap_is_invalid_unless_resting_on():
    on_table = START.replaced(EGG.moved(Pose2(0.10, 0.0)))
    problems = validity_violations(START, on_table, concerned=["egg"])
    assert problems and "egg" in problems[0] and "overlaps plate" in problems[0]
    stacked = START.replaced(EGG.moved(Pose2(0.10, 0.0), on="plate"))
    assert is_valid(START, stacked, concerned=["egg"])


def test_two_objects_on_one_plate_must_not_overlap_each_other():
    both = START.replaced(
        EGG.moved(Pose2(0.10, 0.05), on="plate"), POT.moved(Pose2(0.10, 0.02), on="plate")
    )
    problems = validity_violations(START, both, concerned=["egg", "pot"])
    assert any("overlaps" in p and "egg" in p and "pot" in p for p in problems)
    apart = START.replaced(
        EGG.moved(Pose2(0.10, 0.06), on="plate"), POT.moved(Pose2(0.10, -0.05), on="plate")
    )
    assert is_valid(START, apart, concerned=["egg", "pot"])


def test_workspace_tolerance_is_5mm():
    # Workspace half-width 0.35; the egg's half length is 0.05.
    inside = START.replaced(EGG.moved(Pose2(0.30 + 0.0049, 0.20)))
    assert is_valid(START, inside, concerned=["egg"])
    outside = START.replaced(EGG.moved(Pose2(0.30 + 0.0051, 0.20)))
    problems = validity_violations(START, outside, concerned=["egg"])
    assert problems == ["egg at (0.31, 0.20) leaves the workspace"]
    # Also on the -y edge (half depth 0.25, half width 0.025).
    front = START.replaced(EGG.moved(Pose2(-0.20, -0.225 - 0.006)))
    assert not is_valid(START, front, concerned=["egg"])


def test_workspace_uses_the_turned_footprint():
    # At yaw 90 the 0.10 length lies along y: 0.05 from the edge fits only when turned.
    turned = START.replaced(EGG.moved(Pose2(0.33, -0.10, math.radians(90))))
    assert is_valid(START, turned, concerned=["egg"])
    straight = START.replaced(EGG.moved(Pose2(0.33, -0.10)))
    assert not is_valid(START, straight, concerned=["egg"])


def test_unconcerned_objects_keep_pose_within_2mm_and_1deg():
    nudged = START.replaced(POT.moved(Pose2(POT.pose.x + 0.0019, POT.pose.y)))
    assert is_valid(START, nudged, concerned=["egg"])
    moved = START.replaced(POT.moved(Pose2(POT.pose.x + 0.0015, POT.pose.y + 0.0015)))
    problems = validity_violations(START, moved, concerned=["egg"])
    assert problems == ["pot moved but the instruction does not concern it"]
    twisted_ok = START.replaced(POT.moved(Pose2(POT.pose.x, POT.pose.y, math.radians(0.9))))
    assert is_valid(START, twisted_ok, concerned=["egg"])
    twisted = START.replaced(POT.moved(Pose2(POT.pose.x, POT.pose.y, math.radians(1.1))))
    assert not is_valid(START, twisted, concerned=["egg"])
    # A concerned object may move; concerned=None lets anything move.
    assert is_valid(START, moved, concerned=["pot"])
    assert is_valid(START, moved, concerned=None)


def test_yaw_change_wraps_around():
    # 179.5 deg -> -179.8 deg is a 0.7 deg turn, not 359.3.
    a = sc(obj("a", 0.0, 0.0, yaw_deg=179.5))
    b = sc(obj("a", 0.0, 0.0, yaw_deg=-179.8))
    assert is_valid(a, b, concerned=[])


def test_nothing_added_dropped_or_renamed():
    dropped = sc(EGG, PLATE)
    problems = validity_violations(START, dropped)
    assert problems == ["objects changed: dropped pot"]
    added = sc(EGG, POT, PLATE, obj("cup", 0.25, 0.15))
    assert validity_violations(START, added) == ["objects changed: added cup"]
    renamed = sc(replace(EGG, id="eggplant"), POT, PLATE)
    problems = validity_violations(START, renamed)
    assert "added eggplant" in problems[0] and "dropped egg" in problems[0]
    duplicated = sc(EGG, POT, PLATE, EGG)
    assert validity_violations(START, duplicated)


def test_changed_size_or_label_is_invalid():
    grown = START.replaced(replace(EGG, size=(0.12, 0.05, 0.04)))
    assert validity_violations(START, grown) == ["egg changed its label, shape or size"]
    relabelled = START.replaced(replace(EGG, label="aubergine"))
    assert not is_valid(START, relabelled)


def test_resting_on_a_missing_object_is_invalid():
    s = START.replaced(replace(EGG, on="bowl"))
    assert any("unknown object bowl" in p for p in validity_violations(START, s))
