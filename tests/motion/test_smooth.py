"""Blended, time-optimal, jerk-bounded stretches (twin.motion.smooth)."""

import numpy as np
import pytest

from twin.motion.smooth import (
    Leg,
    MotionLimits,
    blend_points,
    blended_path,
    corner_radii,
    stretch_polyline,
    time_blended,
    time_optimal,
    time_stretch,
)
from twin.motion.timing import time_path

LIMITS = MotionLimits(velocity=(1.5708,) * 6, acceleration=(3.0,) * 6, jerk=(100.0,) * 6)
A = np.array([0.1, -1.2, 1.0, -1.4, -1.57, 0.3])
B = A + np.array([0.9, 0.3, -0.4, 0.2, 0.0, -0.8])
C = B + np.array([0.0, 0.12, -0.15, 0.05, 0.0, 0.0])


def test_every_limit_holds_on_the_fine_grid():
    wps = [A, B, C]
    timed = time_blended(blended_path(wps, corner_radii(wps)), LIMITS)
    v, a, j = LIMITS.velocity[0], LIMITS.acceleration[0], LIMITS.jerk[0]
    assert np.max(np.abs(timed.v)) <= v * (1 + 1e-6)
    assert np.max(np.abs(timed.a)) <= a * (1 + 1e-6)
    assert np.max(np.abs(timed.jerk)) <= j * (1 + 1e-6)
    # Independent of the kinematics used inside: finite differences of the positions.
    dq = np.diff(timed.q, axis=0) / np.diff(timed.times)[:, None]
    assert np.max(np.abs(dq)) <= v * 1.01


def test_close_to_drakes_time_optimal_bound_and_faster_than_stopping():
    wps = [A, B, C]
    bp = blended_path(wps, corner_radii(wps))
    bound = time_optimal(bp, LIMITS).end_time()
    timed = time_blended(bp, LIMITS)
    assert bound <= timed.duration <= 1.15 * bound
    old = sum(time_path([p, q], name="x").duration for p, q in zip(wps[:-1], wps[1:], strict=True))
    assert timed.duration < old


def test_blend_stays_in_its_corner_and_lines_are_the_checked_ones():
    wps = [A, B, C]
    r = corner_radii(wps)[0]
    pts = blend_points(wps, 1, r, step=np.radians(1.0))
    # Every blend point lies within r of the corner (the stated corridor) ...
    assert np.max(np.linalg.norm(pts - B, axis=1)) <= r + 1e-9
    # ... and it starts and ends on the two lines, r from the corner.
    d_in = (B - A) / np.linalg.norm(B - A)
    d_out = (C - B) / np.linalg.norm(C - B)
    assert pts[0] == pytest.approx(B - r * d_in)
    assert pts[-1] == pytest.approx(B + r * d_out)
    # Away from the blend the path is the straight line A-B.
    bp = blended_path(wps, [r])
    mid = bp.path.value(0.3 * np.linalg.norm(B - A)).ravel()
    s = (mid - A) @ d_in
    assert np.linalg.norm(mid - (A + s * d_in)) < 1e-9


def test_legs_hand_over_moving_and_the_stretch_stops_at_its_ends():
    legs = [Leg("approach", (A, B)), Leg("descend", (B, C))]
    wps, _ = stretch_polyline(legs)
    segs, timed = time_stretch(legs, corner_radii(wps), LIMITS)
    assert [s.name for s in segs] == ["approach", "descend"]
    assert segs[0].end_q == pytest.approx(segs[1].start_q)
    assert segs[0].velocities[-1] == pytest.approx(segs[1].velocities[0])
    assert np.max(np.abs(segs[0].velocities[-1])) > 0.05  # no stop at the corner
    assert segs[0].start_q == pytest.approx(A) and segs[1].end_q == pytest.approx(C)
    assert np.all(segs[0].velocities[0] == 0) and np.all(segs[1].velocities[-1] == 0)
    assert sum(s.duration for s in segs) == pytest.approx(timed.duration_s, abs=0.02)


def test_a_sharp_corner_is_a_full_stop_and_a_still_path_takes_no_time():
    legs = [Leg("a", (A, B)), Leg("b", (B, C))]
    segs, _ = time_stretch(legs, [0.0], LIMITS)
    assert np.max(np.abs(segs[0].velocities[-1])) < 1e-9
    assert segs[0].end_q == pytest.approx(B)
    still, _ = time_stretch([Leg("x", (A, A))], [], LIMITS)
    assert still[0].duration == 0.0


def test_limits_come_from_the_cell():
    from twin.cell import load_cell_config

    cell = load_cell_config()
    lim = MotionLimits.from_cell(cell, velocity_fraction=0.5)
    assert lim.velocity == pytest.approx(tuple(0.5 * v for v in cell.velocity_limits))
    assert lim.acceleration == cell.acceleration_limits
    assert lim.jerk == cell.jerk_limits
