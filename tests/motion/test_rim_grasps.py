"""Issue 23: containers held by their rim, and container geometry (walls and floor)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from twin.motion.grasp import (
    MAX_RELEASE_DROP_M,
    fit_problem,
    grasp_candidates,
    release_drop,
    rim_candidates,
)
from twin.objects import object_geometries
from twin.scene import ObjectState, Pose2, Scene, Workspace


def _bowl(d=0.15, h=0.07, wall=0.005, shape="cylinder", **kw):
    return ObjectState(
        "bowl",
        "bowl",
        shape,
        (d, kw.pop("w", d), h),
        Pose2(0.0, 0.1),
        support=True,
        container=True,
        wall=wall,
        **kw,
    )


def test_a_bowl_wider_than_the_stroke_is_held_by_its_rim():
    bowl = _bowl()
    assert fit_problem(bowl) is None
    rims = rim_candidates(bowl)
    assert rims and all(g.kind == "rim" for g in rims)
    # No box grasp fits 150 mm: the rim grasps are all there is.
    key = [(g.kind, g.angle_deg, g.flipped) for g in rims]
    assert [(g.kind, g.angle_deg, g.flipped) for g in grasp_candidates(bowl)] == key
    for g in rims:
        p = g.X_OG.translation()
        # The wall between the pads: the TCP over the wall's centre line ...
        assert math.hypot(p[0], p[1]) == pytest.approx(0.075 - 0.0025, abs=1e-6)
        # ... closing across it (radially), the opening the wall's thickness.
        y_G = g.X_OG.rotation().matrix()[:, 1]
        assert abs(abs(float(np.dot(y_G[:2], p[:2]))) / math.hypot(p[0], p[1]) - 1) < 1e-6
        assert g.closing_width_m == pytest.approx(0.005)
        # The fingertips 25 mm below the rim (the TCP 15 mm above them).
        assert p[2] == pytest.approx(0.07 / 2 - 0.025 + 0.015)
    # The robot stands at +y: the far side of the rim first.
    assert rims[0].X_OG.translation()[1] > 0.07


def test_objects_without_a_rim_stay_refused_with_the_reason():
    plate = ObjectState("plate", "plate", "cylinder", (0.2, 0.2, 0.018), Pose2(0, 0), support=True)
    assert "opens only 110 mm" in fit_problem(plate)
    # A box grasp still comes first where it fits (a mug).
    mug = _bowl(d=0.085, h=0.095, wall=0.004)
    cands = grasp_candidates(mug)
    assert cands[0].kind == "box" and any(g.kind == "rim" for g in cands)


def test_a_container_is_walls_and_a_floor():
    bowl = _bowl()
    parts = object_geometries(bowl)
    names = [n for n, _, _ in parts]
    assert names[0] == "_floor" and len(names) > 4
    floor = parts[0]
    assert floor[1].translation()[2] == pytest.approx(-0.035 + 0.0025)
    # Every wall segment lies in the wall band, none crosses the inside.
    for _, X, _ in parts[1:]:
        r = math.hypot(*X.translation()[:2])
        assert 0.075 - 0.005 - 1e-3 <= r <= 0.075
    box = _bowl(d=0.25, w=0.18, h=0.1, wall=0.006, shape="box")
    assert len(object_geometries(box)) == 5
    solid = ObjectState("b", "b", "box", (0.05, 0.05, 0.05), Pose2(0, 0))
    assert len(object_geometries(solid)) == 1


def test_release_above_the_rim_when_the_fingers_do_not_fit_inside():
    bowl = _bowl(d=0.12, h=0.06, wall=0.004)
    apple = ObjectState(
        "apple", "apple", "ellipsoid", (0.08, 0.08, 0.075), Pose2(0, 0.1), on="bowl"
    )
    s = Scene("t", Workspace(), (bowl, apple))
    drop = release_drop(s.get("apple"), bowl)
    assert 0.0 < drop <= MAX_RELEASE_DROP_M
    tall = ObjectState("bottle", "b", "cylinder", (0.06, 0.06, 0.2), Pose2(0, 0.1), on="bowl")
    assert release_drop(tall, bowl) == 0.0  # its fingertips are above the rim already


def test_the_sim_reads_contents_on_the_floor_and_boxes_on_sheets():
    from twin.execution.sim import read_scene
    from twin.station import build_station

    big = ObjectState(
        "big",
        "bowl",
        "cylinder",
        (0.2, 0.2, 0.09),
        Pose2(-0.2, 0.1),
        support=True,
        container=True,
        wall=0.006,
    )
    small = ObjectState(
        "small",
        "bowl",
        "cylinder",
        (0.12, 0.12, 0.06),
        Pose2(-0.2, 0.1),
        support=True,
        container=True,
        wall=0.004,
        on="big",
    )
    paper = ObjectState(
        "paper", "paper", "box", (0.2, 0.15, 0.001), Pose2(0.15, -0.1), support=True
    )
    crayons = ObjectState(
        "crayons", "crayons", "box", (0.12, 0.09, 0.02), Pose2(0.15, -0.1), on="paper"
    )
    scene = Scene("t", Workspace(0.8, 0.55), (big, small, paper, crayons))
    assert scene.get("small").z == pytest.approx(0.006)  # on big's floor
    station = build_station(scene)
    read = read_scene(station, station.create_default_context(), scene)
    # The bowl in the bowl rests on its floor; the big one (under it) rests on nothing.
    assert read.get("small").on == "big" and read.get("big").on is None
    assert read.get("crayons").on == "paper"
