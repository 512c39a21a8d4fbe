"""Timed segments respect the UR5e's velocity and acceleration limits."""

import math

import numpy as np
import pytest

from twin.cell import cell_config
from twin.motion.timing import time_path


def test_velocity_and_acceleration_limits_hold_and_waypoints_are_hit():
    wps = [
        np.zeros(6),
        np.array([1.5, -0.5, 0.2, 0, 0, -2.0]),
        np.array([1.5, 0.3, 0.2, 0.1, 0, -1.0]),
    ]
    seg = time_path(wps, name="t", velocity_fraction=0.5, acceleration=3.0)
    v_lim = 0.5 * min(cell_config().velocity_limits)
    assert np.max(np.abs(seg.velocities)) <= v_lim + 1e-9
    # Finite differences of the samples agree with the limits too.
    dq = np.diff(seg.positions, axis=0) / np.diff(seg.times)[:, None]
    assert np.max(np.abs(dq)) <= v_lim + 1e-6
    acc = np.diff(seg.velocities, axis=0) / np.diff(seg.times)[:, None]
    assert np.max(np.abs(acc)) <= 3.0 + 1e-6
    for w in wps:
        assert np.min(np.linalg.norm(seg.positions - w, axis=1)) < 1e-12
    assert seg.velocities[0] == pytest.approx(np.zeros(6))
    assert seg.velocities[-1] == pytest.approx(np.zeros(6))
    # The slowest joint of the first piece (2 rad) needs at least 2 / v_lim seconds.
    assert seg.duration > 2.0 / v_lim
    traj = seg.trajectory()
    assert traj.value(seg.duration).ravel() == pytest.approx(wps[-1])


def test_short_move_is_a_triangle_profile():
    seg = time_path([np.zeros(6), np.full(6, math.radians(1))], name="t", acceleration=3.0)
    # Rest to rest over 1 deg at 3 rad/s^2: 2 * sqrt(d / a).
    assert seg.duration == pytest.approx(2 * math.sqrt(math.radians(1) / 3.0), rel=1e-6)


def test_zero_move_has_zero_duration():
    seg = time_path([np.ones(6), np.ones(6)], name="t")
    assert seg.duration == 0.0
