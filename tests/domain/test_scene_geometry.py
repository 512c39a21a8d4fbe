"""The planar footprint geometry under the SPEC relations (twin/geometry.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from twin.geometry import (
    box_gaps,
    in_convex,
    intersection_area,
    point_in_polygon,
    polygon_area,
    polygon_gap,
    rect_gaps,
    rectangle,
    rectangles,
    wrap_angle,
)


def test_rectangle_corners_are_counter_clockwise_and_turned():
    r = rectangle(1.0, 2.0, 0.4, 0.2, 0.0)
    assert np.allclose(r, [[1.2, 2.1], [0.8, 2.1], [0.8, 1.9], [1.2, 1.9]])
    turned = rectangle(0.0, 0.0, 0.4, 0.2, math.pi / 2)
    assert np.allclose(
        sorted(map(tuple, np.round(turned, 9))),
        [(-0.1, -0.2), (-0.1, 0.2), (0.1, -0.2), (0.1, 0.2)],
    )
    # Counter-clockwise: positive signed area.
    x, y = r[:, 0], r[:, 1]
    assert 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) > 0


@pytest.mark.parametrize("yaw", [0.0, 0.3, 1.2, -2.0])
def test_area_does_not_depend_on_yaw(yaw):
    assert polygon_area(rectangle(0.1, -0.2, 0.3, 0.07, yaw)) == pytest.approx(0.021)


def test_intersection_area_of_shifted_and_turned_squares():
    a = rectangle(0, 0, 1, 1, 0)
    assert intersection_area(a, rectangle(0.5, 0.5, 1, 1, 0)) == pytest.approx(0.25)
    assert intersection_area(a, rectangle(2, 0, 1, 1, 0)) == 0.0
    assert intersection_area(a, a) == pytest.approx(1.0)
    # A unit square turned 45 deg about the same centre: the octagon of area 2(sqrt2 - 1).
    d = rectangle(0, 0, 1, 1, math.pi / 4)
    assert intersection_area(a, d) == pytest.approx(2 * (math.sqrt(2) - 1))
    # Containment.
    assert intersection_area(a, rectangle(0.1, 0.1, 0.2, 0.2, 0.7)) == pytest.approx(0.04)


def test_polygon_gap_edges_corners_and_overlap():
    a = rectangle(0, 0, 1, 1, 0)
    assert polygon_gap(a, rectangle(1.5, 0, 1, 1, 0)) == pytest.approx(0.5)
    assert polygon_gap(a, rectangle(1.3, 1.4, 1, 1, 0)) == pytest.approx(0.5)  # 0.3, 0.4
    assert polygon_gap(a, rectangle(0.9, 0, 1, 1, 0)) == 0.0
    assert polygon_gap(a, rectangle(1.0, 0, 1, 1, 0)) == 0.0
    assert polygon_gap(a, a) == 0.0
    diamond = rectangle(1.0 + 0.5 * math.sqrt(2), 0, 1, 1, math.pi / 4)
    assert polygon_gap(a, diamond) == pytest.approx(0.5)
    assert polygon_gap(diamond, a) == pytest.approx(0.5)


def test_point_in_polygon_with_margin():
    sq = rectangle(0, 0, 1, 1, 0)
    assert point_in_polygon(np.array([0.49, 0.0]), sq)
    assert point_in_polygon(np.array([0.5, 0.5]), sq)  # on the corner
    assert not point_in_polygon(np.array([0.51, 0.0]), sq)
    assert point_in_polygon(np.array([0.51, 0.0]), sq, margin=0.02)
    assert not point_in_polygon(np.array([0.53, 0.0]), sq, margin=0.02)


def test_wrap_angle():
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-3 * math.pi / 2) == pytest.approx(math.pi / 2)
    assert wrap_angle(0.25) == pytest.approx(0.25)
    assert abs(wrap_angle(math.pi)) == pytest.approx(math.pi)


def test_a_footprint_with_a_non_finite_corner_is_empty():
    # A reply's NaN must not raise inside GEOS: such a footprint covers and touches nothing.
    nan = rectangle(float("nan"), 0.0, 0.1, 0.1, 0.0)
    sq = rectangle(0, 0, 1, 1, 0)
    assert polygon_area(nan) == 0.0 and intersection_area(nan, sq) == 0.0
    assert polygon_gap(nan, sq) == math.inf
    assert not point_in_polygon(np.array([0.0, 0.0]), nan)
    assert not point_in_polygon(np.array([float("nan"), 0.0]), sq, margin=0.01)
    # Finite footprints are unaffected by the cache of polygons.
    assert polygon_gap(sq, rectangle(1.5, 0, 1, 1, 0)) == pytest.approx(0.5)


def test_vectorised_gaps_agree_with_each_other_and_never_exceed_the_exact_gap():
    rng = np.random.default_rng(3)
    cx, cy = rng.uniform(-0.4, 0.4, 500), rng.uniform(-0.3, 0.3, 500)
    obstacle = rectangle(0.05, -0.02, 0.2, 0.1, 0.7)
    cands = rectangles(cx, cy, 0.12, 0.07, 0.4)
    assert np.allclose(cands[7], rectangle(cx[7], cy[7], 0.12, 0.07, 0.4))
    from_centres = box_gaps(cx, cy, 0.12, 0.07, 0.4, obstacle)
    assert np.allclose(from_centres, rect_gaps(cands, obstacle), atol=1e-12)
    exact = np.array([polygon_gap(c, obstacle) for c in cands])
    assert (from_centres <= exact + 1e-12).all()
    assert ((from_centres == 0.0) == (exact == 0.0)).all()
    # Edges facing each other: the exact gap.
    a = rectangle(0.0, 0.0, 1.0, 1.0, 0.0)
    assert rect_gaps(rectangle(1.5, 0.2, 1.0, 1.0, 0.0)[None], a)[0] == pytest.approx(0.5)
    assert len(rect_gaps(np.zeros((0, 4, 2)), a)) == 0


def test_in_convex_tests_points_of_any_batch_shape():
    square = rectangle(0.0, 0.0, 1.0, 1.0, 0.0)
    pts = np.array([[[0.0, 0.0], [0.5, 0.5], [0.6, 0.0]], [[0.0, -0.49], [2.0, 2.0], [-0.5, 0.1]]])
    assert in_convex(pts, square).tolist() == [[True, True, False], [True, False, True]]
