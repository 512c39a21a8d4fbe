"""Time-optimal, jerk-bounded timing of a blended joint-space path (Drake's TOPP-RA).

A *stretch* is what the arm does between two stops (the gripper acts at each stop): the
checked polylines of its moves, one after another. Its interior corners are replaced by
blends: a quintic from a point on the incoming line to a point on the outgoing one, with
the lines' unit directions and zero curvature at both ends, so the path is C2 (the
acceleration never jumps when a corner is passed at speed) and stays inside the corner's
triangle (the blend's "corridor": within ``radius`` of the corner, on the corner's side
of the chord). The straight parts between blends are pieces of the checked lines; the
blends themselves are re-checked by the planner (``twin.motion.planner``) at the same
step and clearance as the lines.

The path, parameterised by joint-space arc length u, is timed by Drake's ``Toppra``
within the joint velocity and acceleration limits (the bang-bang optimum, the
*time-optimal bound*); then the path speed is averaged over a window (a box filter of
u'(t)), which bounds the jerk at the cost of exactly one window of time per stretch,
and the result is verified on a 1 ms grid against every limit (velocity, acceleration,
jerk) with the path's exact derivatives; a uniform time dilation makes it hold where the
filter overshot. So nothing sent ever exceeds a limit, by construction and by check.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from twin.motion.types import TrajectorySegment
from twin.station import make_parser

# Sample period of the timed segments handed to the executors, seconds (the CB3's
# 125 Hz; e-Series controllers stream at 500 Hz between these samples).
SEGMENT_DT = 0.008
# Grid on which the filtered timing is checked against the limits, seconds.
CHECK_DT = 0.001
# Largest blend radius (joint-space distance from the corner), radians.
MAX_BLEND_RAD = 0.25
# A blend takes at most this fraction of either line it joins.
BLEND_SHARE = 0.45
# Spacing of TOPP-RA's grid along the path (radians of joint-space arc length), and
# the bounds on its number of points.
GRID_STEP_RAD = 0.03
GRID_MIN, GRID_MAX = 20, 100
# TOPP-RA runs at this fraction of the velocity and acceleration limits, so that the jerk
# filter rarely needs a dilation; the check after it is what guarantees the limits.
TOPPRA_MARGIN = 0.97
# Passes that slow the profile down where the filtered one broke a limit.
REFINE_PASSES = 4


@dataclass(frozen=True)
class MotionLimits:
    """Per-joint limits of a timed trajectory (six values each)."""

    # Joint speed, rad/s.
    velocity: tuple[float, ...]
    # Joint acceleration, rad/s^2.
    acceleration: tuple[float, ...]
    # Joint jerk, rad/s^3.
    jerk: tuple[float, ...]

    @classmethod
    def from_cell(cls, cell, *, velocity_fraction: float = 1.0) -> MotionLimits:
        """The cell's planning limits, the speed scaled by ``velocity_fraction``."""
        return cls(
            velocity=tuple(float(v) * velocity_fraction for v in cell.velocity_limits),
            acceleration=tuple(float(a) for a in cell.acceleration_limits),
            jerk=tuple(float(j) for j in cell.jerk_limits),
        )

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return np.array(self.velocity), np.array(self.acceleration), np.array(self.jerk)


@dataclass(frozen=True)
class BlendedPath:
    """A C2 path through a polyline with its corners blended, by arc length u."""

    # The path q(u), 6 rows, u from 0 to `length`.
    path: PiecewisePolynomial
    # Its total parameter length.
    length: float
    # u of each interior corner's blend midpoint (where one move hands over to the next).
    corner_u: tuple[float, ...]
    # The blend radius of each interior corner (0: sharp or straight).
    radii: tuple[float, ...]
    # Whether the path does not move at all.
    static: bool = False

    def derivatives(self) -> tuple[PiecewisePolynomial, ...]:
        """q(u) and its first three derivatives (made once)."""
        cached = self.__dict__.get("_derivatives")
        if cached is None:
            cached = (self.path, *(self.path.MakeDerivative(k) for k in (1, 2, 3)))
            object.__setattr__(self, "_derivatives", cached)
        return cached


def _unit(v: np.ndarray) -> tuple[np.ndarray, float]:
    n = float(np.linalg.norm(v))
    return (v / n if n > 0 else v), n


def _quintic_hermite(p0, d0, p1, d1, h: float) -> PiecewisePolynomial:
    """q(0)=p0, q'(0)=d0, q''(0)=0, q(h)=p1, q'(h)=d1, q''(h)=0, as a degree-5 piece."""
    # Basis on x = t / h: position, slope (scaled by h) with zero second derivatives.
    x = np.linspace(0.0, 1.0, 6)
    h00 = 1 - 10 * x**3 + 15 * x**4 - 6 * x**5
    h01 = 10 * x**3 - 15 * x**4 + 6 * x**5
    h10 = x - 6 * x**3 + 8 * x**4 - 3 * x**5
    h11 = -4 * x**3 + 7 * x**4 - 3 * x**5
    samples = np.outer(p0, h00) + np.outer(p1, h01) + h * (np.outer(d0, h10) + np.outer(d1, h11))
    return PiecewisePolynomial.LagrangeInterpolatingPolynomial(list(h * x), samples)


def corner_radii(waypoints: Sequence[np.ndarray]) -> list[float]:
    """The largest blend radius each interior corner may use (0 where it is straight)."""
    wps = [np.asarray(w, float) for w in waypoints]
    lengths = [float(np.linalg.norm(b - a)) for a, b in zip(wps[:-1], wps[1:], strict=True)]
    out = []
    for i in range(1, len(wps) - 1):
        out.append(min(MAX_BLEND_RAD, BLEND_SHARE * lengths[i - 1], BLEND_SHARE * lengths[i]))
    return out


def blend_points(
    waypoints: Sequence[np.ndarray], corner: int, radius: float, *, step: float
) -> np.ndarray:
    """Configurations along one corner's blend, no joint moving more than `step` apart."""
    wps = [np.asarray(w, float) for w in waypoints]
    d_in, _ = _unit(wps[corner] - wps[corner - 1])
    d_out, _ = _unit(wps[corner + 1] - wps[corner])
    p0, p1 = wps[corner] - radius * d_in, wps[corner] + radius * d_out
    piece = _quintic_hermite(p0, d_in, p1, d_out, 2 * radius)
    # The blend is no longer than its two legs (2 r), and a joint moves at most that far.
    n = max(2, math.ceil(2 * radius / step) + 1)
    return piece.vector_values(list(np.linspace(0.0, 2 * radius, n))).T


def blended_path(waypoints: Sequence[np.ndarray], radii: Sequence[float]) -> BlendedPath:
    """The path through `waypoints` with interior corner i blended at radius radii[i-1].

    A radius of 0 keeps the corner sharp; the caller must then stop there (split the
    stretch), since no finite acceleration turns a sharp corner at speed.
    """
    wps = [np.asarray(w, float) for w in waypoints]
    if len(wps) < 2:
        raise ValueError("a path needs two waypoints")
    pieces: list[PiecewisePolynomial] = []
    corner_u: list[float] = []
    u = 0.0
    start = wps[0]

    def line(a: np.ndarray, b: np.ndarray) -> None:
        nonlocal u
        _, n = _unit(b - a)
        if n <= 1e-12:
            return
        pieces.append(PiecewisePolynomial.FirstOrderHold([u, u + n], np.column_stack([a, b])))
        u += n

    for i in range(1, len(wps) - 1):
        r = float(radii[i - 1])
        d_in, _ = _unit(wps[i] - wps[i - 1])
        d_out, _ = _unit(wps[i + 1] - wps[i])
        if r <= 0 or np.allclose(d_in, d_out, atol=1e-9):
            line(start, wps[i])
            corner_u.append(u)
            start = wps[i]
            continue
        p0, p1 = wps[i] - r * d_in, wps[i] + r * d_out
        line(start, p0)
        blend = _quintic_hermite(p0, d_in, p1, d_out, 2 * r)
        blend.shiftRight(u)
        pieces.append(blend)
        corner_u.append(u + r)
        u += 2 * r
        start = p1
    line(start, wps[-1])
    if not pieces:  # no motion: a constant path of unit length
        path = PiecewisePolynomial.FirstOrderHold([0.0, 1.0], np.column_stack([wps[0]] * 2))
        return BlendedPath(path, 1.0, tuple(0.0 for _ in corner_u), tuple(radii), static=True)
    path = pieces[0]
    for p in pieces[1:]:
        path.ConcatenateInTime(p)
    return BlendedPath(path=path, length=u, corner_u=tuple(corner_u), radii=tuple(radii))


def _toppra_plant():
    # Toppra needs a plant with the path's six positions (only its velocity and
    # acceleration constraints are used): the bare UR5e, built once per process.
    global _PLANT
    if _PLANT is None:
        from pydrake.multibody.plant import MultibodyPlant

        plant = MultibodyPlant(0.0)
        (arm,) = make_parser(plant).AddModelsFromUrl("package://twin_models/ur5e/ur5e.urdf")
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
        plant.Finalize()
        _PLANT = plant
    return _PLANT


_PLANT = None


def time_optimal(bp: BlendedPath, limits: MotionLimits, *, margin: float = 1.0):
    """Drake's TOPP-RA along the path: u(t) as a trajectory (rest to rest)."""
    from pydrake.multibody.optimization import Toppra

    v, a, _ = limits.arrays()
    grid = _grid(bp, GRID_STEP_RAD)
    toppra = Toppra(bp.path, _toppra_plant(), grid)
    toppra.AddJointVelocityLimit(-margin * v, margin * v)
    toppra.AddJointAccelerationLimit(-margin * a, margin * a)
    s = toppra.SolvePathParameterization()
    if s is None:
        raise ValueError("TOPP-RA found no parameterisation of the path")
    return s


@dataclass(frozen=True)
class TimedPath:
    """A blended path timed: samples on a fine grid and what the check measured."""

    times: np.ndarray
    u: np.ndarray
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    jerk: np.ndarray
    # Duration of the unfiltered fastest profile (margin included), s.
    optimal_s: float
    # Uniform time dilation applied after the jerk filter (1: none was needed).
    dilation: float

    @property
    def duration(self) -> float:
        return float(self.times[-1])


def _derivatives(bp: BlendedPath, u: np.ndarray):
    us = list(np.clip(u, 0.0, bp.length))
    return tuple(p.vector_values(us).T for p in bp.derivatives())


def _kinematics(bp: BlendedPath, ud: np.ndarray, dt: float):
    # Joint positions ... jerks of the path followed with path speed ud (on a dt grid).
    u = np.concatenate([[0.0], np.cumsum(0.5 * (ud[1:] + ud[:-1]) * dt)])
    u = u * (bp.length / u[-1]) if u[-1] > 0 else u
    udd = np.gradient(ud, dt)
    uddd = np.gradient(udd, dt)
    q, q1, q2, q3 = _derivatives(bp, u)
    v = q1 * ud[:, None]
    a = q2 * (ud**2)[:, None] + q1 * udd[:, None]
    j = q3 * (ud**3)[:, None] + 3 * q2 * (ud * udd)[:, None] + q1 * uddd[:, None]
    return u, q, v, a, j


def _grid(bp: BlendedPath, step: float) -> np.ndarray:
    n = int(min(GRID_MAX, max(GRID_MIN, math.ceil(bp.length / step))))
    grid = np.unique(np.concatenate([np.linspace(0.0, bp.length, n + 1), bp.corner_u]))
    return grid[(grid >= 0) & (grid <= bp.length)]


def path_speed_profile(
    bp: BlendedPath,
    limits: MotionLimits,
    *,
    margin: float = 1.0,
    cap: tuple[np.ndarray, np.ndarray] | None = None,
):
    """The fastest path speed du/dt on a grid of u under the joint limits, rest to rest.

    The reachability passes of TOPP-RA (Pham & Pham 2018) with its collocation
    discretisation, in closed form for box limits: a backward pass finds the largest
    squared path speed x_i from which the end can still be reached at rest, a forward
    pass the greedy fastest profile inside it. Besides velocity and acceleration, the
    path speed is capped where the path's third derivative is large, so that that part
    of the joint jerk (q3 * speed^3) stays within half the jerk limit (Drake's Toppra has
    no jerk constraint; ``time_optimal`` is its optimum without one).

    Args:
        cap: (u, speed): a further cap on the path speed, interpolated on the grid.

    Returns:
        (grid u_i, path speed at u_i), both 1-D arrays.
    """
    v_lim, a_lim, j_lim = (margin * x for x in limits.arrays())
    grid = _grid(bp, GRID_STEP_RAD / 2)
    _, q1, q2, q3 = _derivatives(bp, grid)
    eps = 1e-9
    moving = np.abs(q1) >= eps
    c1 = np.where(moving, np.abs(q1), 1.0)
    # Per joint, the feasible path acceleration at squared speed x is
    # [alpha + beta x, -alpha + beta x] (|q2 x + q1 acc| <= a); joints that do not move
    # along the path only need |q2| x <= a.
    alpha = np.where(moving, -a_lim / c1, -np.inf)
    beta = np.where(moving, -np.sign(q1) * q2 / c1, 0.0)
    x_max = np.min((v_lim / np.maximum(np.abs(q1), eps)) ** 2, axis=1)
    still = np.where(~moving, a_lim / np.maximum(np.abs(q2), eps), np.inf)
    x_max = np.minimum(x_max, np.min(still, axis=1))
    # lo <= hi for every pair of joints (j's lower bound under k's upper bound).
    db = beta[:, :, None] - beta[:, None, :]
    rhs = -alpha[:, None, :] - alpha[:, :, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        pair = np.where((db > eps) & np.isfinite(rhs), rhs / np.where(db > eps, db, 1.0), np.inf)
    x_max = np.minimum(x_max, pair.reshape(len(grid), -1).min(axis=1))
    jerk_cap = (0.5 * j_lim / np.maximum(np.abs(q3), eps)) ** (2.0 / 3.0)
    x_max = np.minimum(x_max, np.min(jerk_cap, axis=1))
    if cap is not None:
        x_max = np.minimum(x_max, np.interp(grid, cap[0], cap[1]) ** 2)
    x_max[0] = x_max[-1] = 0.0
    n = len(grid)
    d = np.diff(grid)
    # Backward: K_i, the largest x_i from which K_{i+1} is reachable at the hardest
    # deceleration: x (1 + 2 d beta_j) <= K_{i+1} - 2 d alpha_j for every moving joint,
    # i.e. x <= A_ij K_{i+1} + B_ij where 1 + 2 d beta_j > 0 (else no bound).
    fin = np.isfinite(alpha[:-1])
    coef = 1 + 2 * d[:, None] * beta[:-1]
    ok = fin & (coef > eps)
    A = np.where(ok, 1.0 / np.where(ok, coef, 1.0), 0.0)
    B = np.where(ok, -2 * d[:, None] * np.where(fin, alpha[:-1], 0.0) * A, np.inf)
    K = x_max.tolist()
    A_l, B_l = A.tolist(), B.tolist()
    for i in range(n - 2, -1, -1):
        k1 = K[i + 1]
        K[i] = min(K[i], min(ai * k1 + bi for ai, bi in zip(A_l[i], B_l[i], strict=True)))
    # Forward: as fast as allowed (x + 2 d hi, hi = min_j -alpha_j + beta_j x), inside K.
    fin_all = np.isfinite(alpha)
    P_l = np.where(fin_all, -np.where(fin_all, alpha, 0.0), np.inf).tolist()
    Q_l = np.where(fin_all, beta, 0.0).tolist()
    xs = [0.0] * n
    dl = d.tolist()
    for i in range(n - 1):
        x = xs[i]
        hi = min(p + q * x for p, q in zip(P_l[i], Q_l[i], strict=True))
        xs[i + 1] = max(0.0, min(K[i + 1], x + 2 * dl[i] * max(hi, 0.0)))
    xs[-1] = 0.0
    return grid, np.sqrt(np.maximum(np.array(xs), 0.0))


def _times_of(grid: np.ndarray, ud: np.ndarray) -> np.ndarray:
    # Constant path acceleration per step: dt = 2 du / (speed_i + speed_i+1).
    du = np.diff(grid)
    denom = np.maximum(ud[1:] + ud[:-1], 1e-9)
    return np.concatenate([[0.0], np.cumsum(2 * du / denom)])


def _filtered(bp: BlendedPath, grid: np.ndarray, ud_grid: np.ndarray, n_win: int):
    # The profile on the CHECK_DT clock with its path speed averaged over n_win samples.
    t_grid = _times_of(grid, ud_grid)
    dt = CHECK_DT
    t = np.arange(0.0, t_grid[-1] + dt, dt)
    ud = np.interp(t, t_grid, ud_grid)
    ud[0], ud[-1] = 0.0, 0.0
    ud_f = np.convolve(ud, np.ones(n_win) / n_win, mode="full")
    u, q, v, a, j = _kinematics(bp, ud_f, dt)
    return np.arange(len(ud_f)) * dt, u, q, v, a, j, ud_f


def time_blended(bp: BlendedPath, limits: MotionLimits) -> TimedPath:
    """Time a blended path: fastest path speed, a jerk-bounding filter, the check, and a
    uniform dilation where the check found that the filter overshot."""
    v_lim, a_lim, j_lim = limits.arrays()
    if bp.static:
        q0 = bp.path.value(0.0).ravel()
        z = np.zeros((1, len(q0)))
        return TimedPath(np.zeros(1), np.zeros(1), q0[None, :], z, z, z, 0.0, 1.0)
    window = float(np.max(2.0 * a_lim / (0.5 * j_lim)))
    n_win = max(1, int(round(window / CHECK_DT)))
    cap = None
    optimal = None
    for _ in range(REFINE_PASSES):
        grid, ud_grid = path_speed_profile(bp, limits, margin=TOPPRA_MARGIN, cap=cap)
        times, u, q, v, a, j, ud_f = _filtered(bp, grid, ud_grid, n_win)
        optimal = optimal if optimal is not None else float(_times_of(grid, ud_grid)[-1])
        r = np.maximum.reduce(
            [
                np.max(np.abs(v) / v_lim, axis=1),
                np.sqrt(np.max(np.abs(a) / a_lim, axis=1)),
                np.cbrt(np.max(np.abs(j) / j_lim, axis=1)),
            ]
        )
        if float(r.max()) <= 1.0:
            break
        # Slow down where the filtered profile broke a limit (and a window either side),
        # by the ratio it broke it by.
        bad = r > 1.0
        need = np.ones_like(r)
        idx = np.flatnonzero(bad)
        for i in idx:
            lo, hi = max(0, i - n_win), min(len(r), i + n_win + 1)
            need[lo:hi] = np.maximum(need[lo:hi], r[i] * 1.02)
        speed_now = np.interp(u, grid, ud_grid)
        cu, cs = u, speed_now / need
        if cap is not None:
            cs = np.minimum(cs, np.interp(cu, cap[0], cap[1]))
        order = np.argsort(cu)
        cap = (cu[order], cs[order])
    ratio = max(
        1.0,
        float(np.max(np.abs(v) / v_lim)),
        math.sqrt(float(np.max(np.abs(a) / a_lim))),
        float(np.max(np.abs(j) / j_lim)) ** (1.0 / 3.0),
    )
    k = ratio * (1.0 + 1e-9) if ratio > 1.0 else 1.0
    return TimedPath(
        times=times * k,
        u=u,
        q=q,
        v=v / k,
        a=a / k**2,
        jerk=j / k**3,
        optimal_s=optimal,
        dilation=k,
    )


@dataclass(frozen=True)
class Leg:
    """One named move of a stretch: its checked polyline and what it carries."""

    name: str
    waypoints: tuple[np.ndarray, ...]
    carrying: str | None = None
    sampled: bool = False


def stretch_polyline(legs: Sequence[Leg]) -> tuple[list[np.ndarray], list[int]]:
    """The stretch's waypoints (consecutive legs share their joining waypoint) and, for
    each interior corner, whether it joins two legs (its index in the list of legs' ends)."""
    wps: list[np.ndarray] = [np.asarray(legs[0].waypoints[0], float)]
    ends: list[int] = []
    for leg in legs:
        for w in leg.waypoints[1:]:
            wps.append(np.asarray(w, float))
        ends.append(len(wps) - 1)
    return wps, ends


def _turns(wps: Sequence[np.ndarray], c: int) -> bool:
    d_in, d_out = wps[c] - wps[c - 1], wps[c + 1] - wps[c]
    cos = float(d_in @ d_out) / max(np.linalg.norm(d_in) * np.linalg.norm(d_out), 1e-12)
    return cos <= 1 - 1e-12


def _split(legs: Sequence[Leg], cut: int) -> tuple[list[Leg], list[Leg]]:
    # The legs before and after polyline waypoint `cut`; a leg across it is cut in two.
    before, after, k = [], [], 0
    for leg in legs:
        n = len(leg.waypoints) - 1
        if k + n <= cut:
            before.append(leg)
        elif k >= cut:
            after.append(leg)
        else:
            i = cut - k
            before.append(Leg(leg.name, leg.waypoints[: i + 1], leg.carrying, leg.sampled))
            after.append(Leg(leg.name, leg.waypoints[i:], leg.carrying, leg.sampled))
        k += n
    return before, after


def _join(parts: Sequence[TrajectorySegment]) -> TrajectorySegment:
    # Consecutive segments of one move as one (each part's first sample is the last one's end).
    if len(parts) == 1:
        return parts[0]
    times, qs, vs = [parts[0].times], [parts[0].positions], [parts[0].velocities]
    t = parts[0].duration
    for p in parts[1:]:
        times.append(p.times[1:] + t)
        qs.append(p.positions[1:])
        vs.append(p.velocities[1:])
        t += p.duration
    f = parts[0]
    return TrajectorySegment(
        f.name,
        np.concatenate(times),
        np.concatenate(qs),
        np.concatenate(vs),
        f.carrying,
        f.sampled,
        f.profile,
    )


@dataclass(frozen=True)
class StretchTiming:
    """What timing a stretch measured."""

    # Duration of the timed stretch, seconds.
    duration_s: float
    # The unfiltered fastest profile's duration (the bound it approaches), seconds.
    optimal_s: float
    # Largest uniform dilation a part needed after the jerk filter (1: none).
    dilation: float
    # Full stops inside the stretch (sharp corners).
    stops: int
    # Peak |velocity|, |acceleration|, |jerk| over the fine check grid (per joint).
    peak_v: tuple[float, ...]
    peak_a: tuple[float, ...]
    peak_j: tuple[float, ...]


def time_stretch(
    legs: Sequence[Leg], radii: Sequence[float], limits: MotionLimits, *, dt: float = SEGMENT_DT
) -> tuple[list[TrajectorySegment], StretchTiming]:
    """Time the legs of one stretch; one segment per leg.

    Consecutive legs hand over at their joining corner's blend midpoint, moving; the
    first starts and the last ends at rest. ``radii`` has one radius per interior corner
    of the stretch polyline (``stretch_polyline``); where it is 0 and the path turns, the
    arm stops at that corner (the stretch is timed in parts).
    """
    wps, _ = stretch_polyline(legs)
    for c in range(1, len(wps) - 1):
        if radii[c - 1] <= 0 and _turns(wps, c):
            before, after = _split(legs, c)
            sa, ta = time_stretch(before, radii[: c - 1], limits, dt=dt)
            sb, tb = time_stretch(after, radii[c:], limits, dt=dt)
            # A leg cut at the stop is one segment again.
            if _split_leg(legs, c):
                segs = [*sa[:-1], _join([sa[-1], sb[0]]), *sb[1:]]
            else:
                segs = [*sa, *sb]
            return segs, StretchTiming(
                ta.duration_s + tb.duration_s,
                ta.optimal_s + tb.optimal_s,
                max(ta.dilation, tb.dilation),
                ta.stops + tb.stops + 1,
                tuple(np.maximum(ta.peak_v, tb.peak_v)),
                tuple(np.maximum(ta.peak_a, tb.peak_a)),
                tuple(np.maximum(ta.peak_j, tb.peak_j)),
            )
    return _time_one(legs, radii, limits, dt=dt)


def _split_leg(legs: Sequence[Leg], cut: int) -> bool:
    # Whether waypoint `cut` lies inside a leg (not at a leg boundary).
    k = 0
    for leg in legs:
        n = len(leg.waypoints) - 1
        if k < cut < k + n:
            return True
        k += n
    return False


def _time_one(
    legs: Sequence[Leg], radii: Sequence[float], limits: MotionLimits, *, dt: float
) -> tuple[list[TrajectorySegment], StretchTiming]:
    wps, ends = stretch_polyline(legs)
    bp = blended_path(wps, radii)
    timed = time_blended(bp, limits)
    # Resample at dt (keeping the last sample).
    T = timed.duration
    n = max(1, math.ceil(T / dt))
    ts = np.linspace(0.0, T, n + 1) if T > 0 else np.zeros(1)
    # The check grid is uniform: resampling is an index lookup and a linear blend.
    pos = np.clip(ts / (timed.times[-1] if timed.times[-1] > 0 else 1.0), 0, 1) * (
        len(timed.times) - 1
    )
    i0 = np.minimum(pos.astype(int), max(len(timed.times) - 2, 0))
    w = (pos - i0)[:, None]
    i1 = np.minimum(i0 + 1, len(timed.times) - 1)
    q = timed.q[i0] * (1 - w) + timed.q[i1] * w
    v = timed.v[i0] * (1 - w) + timed.v[i1] * w
    u = timed.u[i0] * (1 - w[:, 0]) + timed.u[i1] * w[:, 0]
    q[0], q[-1] = wps[0], wps[-1]
    v[0], v[-1] = 0.0, 0.0
    # Leg boundaries: leg k ends at the corner wps[ends[k]] (interior corners: index-1 in
    # corner_u), handing over at the first sample past that corner's blend midpoint.
    cuts = [0]
    for k in range(len(legs) - 1):
        cu = bp.corner_u[ends[k] - 1]
        idx = int(np.searchsorted(u, cu))
        cuts.append(min(max(idx, cuts[-1]), len(ts) - 1))
    cuts.append(len(ts) - 1)
    segments = []
    for k, leg in enumerate(legs):
        i0, i1 = cuts[k], cuts[k + 1]
        if i1 <= i0:  # a leg shorter than one sample: a single sample at the handover
            i1 = i0
        sl = slice(i0, i1 + 1)
        segments.append(
            TrajectorySegment(
                name=leg.name,
                times=ts[sl] - ts[i0],
                positions=q[sl].copy(),
                velocities=v[sl].copy(),
                carrying=leg.carrying,
                sampled=leg.sampled,
                profile="smooth",
            )
        )
    timing = StretchTiming(
        duration_s=timed.duration,
        optimal_s=timed.optimal_s,
        dilation=timed.dilation,
        stops=0,
        peak_v=tuple(np.max(np.abs(timed.v), axis=0)),
        peak_a=tuple(np.max(np.abs(timed.a), axis=0)),
        peak_j=tuple(np.max(np.abs(timed.jerk), axis=0)),
    )
    return segments, timing
