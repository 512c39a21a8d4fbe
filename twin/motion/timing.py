"""Timing joint-space paths within the UR5e's velocity and acceleration limits.

A path is a polyline of joint configurations (after shortcutting, a handful of
waypoints). Each piece is timed with a rest-to-rest trapezoidal profile on the path
parameter, scaled so that the joint that moves most hits its limit. This is exact (no
joint ever exceeds its limits, the arm follows the checked straight pieces exactly) and
costs microseconds; TOPP-RA would be smoother through the waypoints but it needs the full
plant and takes tens of milliseconds per segment, for paths that have few waypoints.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from twin.cell import cell_config
from twin.motion.types import TrajectorySegment

# Fraction of the speed limit planned by default (the real executor scales further).
DEFAULT_VELOCITY_FRACTION = 0.5
# Sample period of timed segments, seconds.
SAMPLE_DT = 0.01


def _trapezoid(
    distance: float, v_max: float, a_max: float
) -> tuple[float, float, float]:  # (accel time, cruise time, peak velocity) on the parameter
    # Rest-to-rest along a parameter of length `distance`.
    if distance <= 0:
        return 0.0, 0.0, 0.0
    t_acc = v_max / a_max
    if a_max * t_acc**2 >= distance:  # triangle: never reaches v_max
        t_acc = math.sqrt(distance / a_max)
        return t_acc, 0.0, a_max * t_acc
    cruise = (distance - a_max * t_acc**2) / v_max
    return t_acc, cruise, v_max


def _piece_profile(
    qa: np.ndarray, qb: np.ndarray, v_max: np.ndarray, a_max: np.ndarray
) -> tuple[float, float, float, float]:
    d = np.abs(qb - qa)
    if float(d.max()) < 1e-12:
        return 0.0, 0.0, 0.0, 0.0
    # Limits on s in [0, 1]: joint j moves d_j * s.
    moving = d > 1e-12
    vs = float(np.min(v_max[moving] / d[moving]))
    as_ = float(np.min(a_max[moving] / d[moving]))
    t_acc, t_cruise, v_peak = _trapezoid(1.0, vs, as_)
    return t_acc, t_cruise, v_peak, as_


def time_path(
    waypoints: Sequence[np.ndarray],
    *,
    name: str,
    carrying: str | None = None,
    sampled: bool = False,
    velocity_fraction: float = DEFAULT_VELOCITY_FRACTION,
    acceleration: float | None = None,
    dt: float = SAMPLE_DT,
) -> TrajectorySegment:
    """Time a joint-space polyline, stopping at each waypoint.

    Args:
        waypoints: Joint configurations (at least one), radians.
        name: The segment's name.
        carrying: Id of the object held during the move, or None.
        sampled: Whether the path came from a sampling planner.
        velocity_fraction: Fraction of each joint's speed limit used (the cell's
            ``velocity_limits``).
        acceleration: Joint acceleration limit, rad/s^2 (default: the cell's
            ``acceleration_limits``).
        dt: Sample period, seconds.

    Returns:
        A TrajectorySegment whose samples include every waypoint exactly.
    """
    wps = [np.asarray(w, float) for w in waypoints]
    n = len(wps[0])
    cell = cell_config()
    v_max = np.asarray(cell.velocity_limits, float)[:n] * velocity_fraction
    a_max = (
        np.asarray(cell.acceleration_limits, float)[:n]
        if acceleration is None
        else np.full(n, acceleration)
    )
    times, qs, vs = [0.0], [wps[0]], [np.zeros(n)]
    t0 = 0.0
    for qa, qb in zip(wps[:-1], wps[1:], strict=True):
        t_acc, t_cruise, v_peak, a = _piece_profile(qa, qb, v_max, a_max)
        total = 2 * t_acc + t_cruise
        if total <= 0:
            continue
        steps = max(2, math.ceil(total / dt))
        for t in np.linspace(0.0, total, steps + 1)[1:]:
            if t <= t_acc:
                s, sd = 0.5 * a * t * t, a * t
            elif t <= t_acc + t_cruise:
                s, sd = 0.5 * a * t_acc**2 + v_peak * (t - t_acc), v_peak
            else:
                tr = max(total - t, 0.0)
                s, sd = 1.0 - 0.5 * a * tr * tr, a * tr
            s = min(max(s, 0.0), 1.0)
            times.append(t0 + float(t))
            qs.append(qa + s * (qb - qa))
            vs.append(sd * (qb - qa))
        qs[-1] = qb.copy()
        vs[-1] = np.zeros(n)
        t0 += total
    return TrajectorySegment(
        name=name,
        times=np.array(times),
        positions=np.array(qs),
        velocities=np.array(vs),
        carrying=carrying,
        sampled=sampled,
    )
