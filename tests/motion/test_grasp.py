"""Grasps from the bounding box: axis choice, height, refusal."""

import math

import numpy as np
import pytest

from twin.errors import PlanningError
from twin.motion.grasp import R_top_down, choose_grasp, flipped, grasp_height, gripper
from twin.scene import ObjectState, Pose2


def _obj(size, yaw_deg=0.0, shape="box"):
    return ObjectState("thing", "thing", shape, tuple(size), Pose2(0.0, 0.0, math.radians(yaw_deg)))


def _closing_axis_in_T(grasp, obj):
    # The TCP's +y (closing axis) in T, for the object at its pose.
    R_TO = np.array(
        [
            [math.cos(obj.pose.yaw), -math.sin(obj.pose.yaw), 0],
            [math.sin(obj.pose.yaw), math.cos(obj.pose.yaw), 0],
            [0, 0, 1],
        ]
    )
    return R_TO @ grasp.X_OG.rotation().matrix()[:, 1]


def test_closes_across_the_width_perpendicular_to_the_long_edge():
    obj = _obj((0.20, 0.07, 0.06), yaw_deg=30)
    g = choose_grasp(obj)
    assert g.axis == "y"
    assert g.closing_width_m == pytest.approx(0.07)
    assert g.open_width_m > g.closing_width_m
    y_T = _closing_axis_in_T(g, obj)
    long_edge = np.array([math.cos(math.radians(30)), math.sin(math.radians(30)), 0])
    assert abs(float(y_T @ long_edge)) < 1e-9
    # Top-down: the approach axis +z_G points down, centred on the centroid.
    assert g.X_OG.rotation().matrix()[:, 2] == pytest.approx([0, 0, -1])
    assert g.X_OG.translation()[:2] == pytest.approx([0, 0])


def test_long_edge_along_y_closes_along_x():
    g = choose_grasp(_obj((0.06, 0.18, 0.05)))
    assert g.axis == "x"
    assert g.closing_width_m == pytest.approx(0.06)


def test_alternative_axis_when_only_the_length_fits():
    # 0.12 wide does not fit the 110 mm stroke, 0.09 long does.
    g = choose_grasp(_obj((0.09, 0.12, 0.05)))
    assert g.axis == "x" and g.closing_width_m == pytest.approx(0.09)
    g = choose_grasp(_obj((0.12, 0.10, 0.05)))
    assert g.axis == "y" and g.closing_width_m == pytest.approx(0.10)
    assert g.open_width_m <= gripper().max_opening_m


def test_too_wide_both_ways_is_refused_with_the_sizes():
    plate = _obj((0.22, 0.22, 0.02), shape="cylinder")
    with pytest.raises(PlanningError, match=r"thing.*220 x 220 mm.*110 mm"):
        choose_grasp(plate)


def test_grasp_height_near_the_top_not_below_half():
    assert grasp_height(_obj((0.1, 0.1, 0.20))) == pytest.approx(0.17)
    assert grasp_height(_obj((0.1, 0.06, 0.06))) == pytest.approx(0.03)
    # A flat object: the fingertips (15 mm beyond the TCP) 5 mm above the table ...
    assert grasp_height(_obj((0.1, 0.06, 0.015))) == pytest.approx(0.020)
    assert grasp_height(_obj((0.1, 0.06, 0.03))) == pytest.approx(0.020)
    # ... lower for one under 9 mm, so that the pads grip 4 mm of its side (a 7 mm
    # wrench held by 1.8 mm was squeezed out of the simulated pads), down to 3 mm over
    # the table, where the pads still grip 2 mm.
    assert grasp_height(_obj((0.1, 0.06, 0.009))) == pytest.approx(0.020)
    assert grasp_height(_obj((0.1, 0.06, 0.008))) == pytest.approx(0.019)
    assert grasp_height(_obj((0.1, 0.06, 0.007))) == pytest.approx(0.018)
    assert grasp_height(_obj((0.1, 0.06, 0.006))) == pytest.approx(0.018)
    assert grasp_height(_obj((0.1, 0.06, 0.005))) == pytest.approx(0.018)


def test_flip_turns_the_grasp_about_the_approach_axis():
    g = choose_grasp(_obj((0.20, 0.07, 0.06)))
    f = flipped(g)
    assert f.X_OG.rotation().matrix()[:, 1] == pytest.approx(-g.X_OG.rotation().matrix()[:, 1])
    assert f.X_OG.rotation().matrix()[:, 2] == pytest.approx(g.X_OG.rotation().matrix()[:, 2])
    R = R_top_down(0.3).matrix()
    assert np.linalg.det(R) == pytest.approx(1.0)


def test_candidates_cover_both_axes_offsets_and_flips():
    from twin.motion.grasp import fit_problem, grasp_candidates

    # 100 x 60 mm: both axes fit the stroke; 100 mm along the pads gets off-centre grasps.
    cands = grasp_candidates(_obj((0.10, 0.06, 0.04)))
    assert [c.axis for c in cands[:2]] == ["y", "y"] and cands[0].closing_width_m == 0.06
    assert {c.axis for c in cands} == {"x", "y"}
    assert sum(not c.flipped for c in cands) == sum(c.flipped for c in cands)
    offsets = sorted({round(c.offset_m, 4) for c in cands if c.axis == "y"})
    assert offsets == [-0.025, 0.0, 0.025]  # at 40 % the pads would pass the end
    long = grasp_candidates(_obj((0.15, 0.06, 0.04)))
    assert sorted({round(c.offset_m, 4) for c in long}) == [-0.06, -0.0375, 0.0, 0.0375, 0.06]
    # The TCP moves along the object's x for a y-closing grasp, and stays at the same height.
    for c in cands:
        p = c.X_OG.translation()
        assert p[0 if c.axis == "y" else 1] == pytest.approx(c.offset_m)
        assert p[2] == pytest.approx(cands[0].X_OG.translation()[2])
    # A round section is narrower off the centre.
    egg = grasp_candidates(_obj((0.20, 0.07, 0.06), shape="ellipsoid"))
    off = next(c for c in egg if abs(c.offset_m - 0.05) < 1e-9)
    assert off.closing_width_m == pytest.approx(0.07 * math.sqrt(0.75))
    # Too thin, too wide: refused with the reason.
    assert "3 mm thin" in fit_problem(_obj((0.12, 0.08, 0.003)))
    assert fit_problem(_obj((0.12, 0.08, 0.005))) is None
    assert "opens only 110 mm" in fit_problem(_obj((0.15, 0.15, 0.05)))
