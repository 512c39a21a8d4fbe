"""Collision-free joint-space paths: the straight line first, else OMPL's RRT-Connect.

The planners here see the world only through two functions, ``is_free(q)`` and the fine
edge check built on it, so they work with any validity function; ``twin.motion.model``
supplies Drake's ``SceneGraphCollisionChecker`` (with the carried object attached).
Paths are shortcut (random pairs of waypoints joined when the line between them is free)
before timing.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

# Edges are checked at this joint-space step (the largest joint move between checks).
CHECK_STEP_RAD = math.radians(1.0)
# Time RRT-Connect may use per segment, seconds.
RRT_TIMEOUT_S = 2.0
# Shortcut attempts after RRT-Connect.
SHORTCUT_TRIES = 40

IsFree = Callable[[np.ndarray], bool]
_SEEDED = False


@dataclass(frozen=True)
class Path:
    """A joint-space polyline between two configurations."""

    # Waypoints (first = start, last = goal).
    waypoints: tuple[np.ndarray, ...]
    # Whether RRT-Connect was needed (the straight line collided).
    sampled: bool


def interpolate(qa: np.ndarray, qb: np.ndarray, *, step: float = CHECK_STEP_RAD) -> np.ndarray:
    """Configurations from qa to qb (both included), no joint moving more than `step` apart."""
    n = max(1, math.ceil(float(np.max(np.abs(qb - qa))) / step))
    s = np.linspace(0.0, 1.0, n + 1)[:, None]
    return qa[None, :] + s * (qb - qa)[None, :]


def interpolate_through(waypoints, *, step: float = CHECK_STEP_RAD) -> np.ndarray:
    """Configurations along the polyline through ``waypoints`` (each included), no joint
    moving more than `step` apart."""
    wps = [np.asarray(w, float) for w in waypoints]
    if len(wps) == 1:
        return wps[0][None, :]
    parts = [
        interpolate(a, b, step=step)[(1 if i else 0) :]
        for i, (a, b) in enumerate(zip(wps[:-1], wps[1:], strict=True))
    ]
    return np.concatenate(parts, axis=0)


def edge_free(
    qa: np.ndarray, qb: np.ndarray, is_free: IsFree, *, step: float = CHECK_STEP_RAD
) -> bool:
    """Whether every configuration on the line qa-qb (at `step`) is free."""
    return all(is_free(q) for q in interpolate(qa, qb, step=step))


def polyline_free(waypoints: Sequence[np.ndarray], is_free: IsFree) -> bool:
    """Whether a whole polyline is free at the fine check step."""
    return all(edge_free(a, b, is_free) for a, b in zip(waypoints[:-1], waypoints[1:], strict=True))


def shortcut(
    waypoints: Sequence[np.ndarray], is_free: IsFree, *, tries: int = SHORTCUT_TRIES, seed: int = 0
) -> list[np.ndarray]:
    """Join random pairs of waypoints whose straight line is free; keeps start and goal."""
    path = [np.asarray(w, float) for w in waypoints]
    rng = np.random.default_rng(seed)
    # Greedy pass from the start: the farthest waypoint visible from each one.
    out = [path[0]]
    i = 0
    while i < len(path) - 1:
        j = len(path) - 1
        while j > i + 1 and not edge_free(path[i], path[j], is_free):
            j -= 1
        out.append(path[j])
        i = j
    path = out
    for _ in range(tries):
        if len(path) <= 2:
            break
        i, j = sorted(rng.choice(len(path), size=2, replace=False))
        if j - i < 2:
            continue
        if edge_free(path[i], path[j], is_free):
            path = path[: i + 1] + path[j:]
    return path


def rrt_connect(
    q_start: np.ndarray,
    q_goal: np.ndarray,
    *,
    is_free: IsFree,
    lower: np.ndarray,
    upper: np.ndarray,
    timeout_s: float = RRT_TIMEOUT_S,
    seed: int = 1,
) -> list[np.ndarray] | None:
    """OMPL RRT-Connect between two free configurations; None when it finds no path.

    Args:
        q_start: Start configuration.
        q_goal: Goal configuration.
        is_free: Validity of one configuration.
        lower: Lower joint bounds of the search.
        upper: Upper joint bounds of the search.
        timeout_s: Planning time limit.
        seed: OMPL's random seed, set at the process's first call (a process that plans
            the same things in the same order gets the same paths).
    """
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_WARN)
    global _SEEDED
    if not _SEEDED:
        # OMPL takes one seed per process, before its first random number.
        ou.RNG.setSeed(seed)
        _SEEDED = True
    n = len(q_start)
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for j in range(n):
        bounds.setLow(j, float(lower[j]))
        bounds.setHigh(j, float(upper[j]))
    space.setBounds(bounds)
    # OMPL's own edge check at about CHECK_STEP_RAD along the longest joint move.
    space.setLongestValidSegmentFraction(CHECK_STEP_RAD / space.getMaximumExtent())
    ss = og.SimpleSetup(space)

    def valid(state) -> bool:
        return bool(is_free(np.array([state[j] for j in range(n)])))

    ss.setStateValidityChecker(valid)
    start, goal = space.allocState(), space.allocState()
    for j in range(n):
        start[j] = float(q_start[j])
        goal[j] = float(q_goal[j])
    ss.setStartAndGoalStates(start, goal)
    ss.setPlanner(og.RRTConnect(ss.getSpaceInformation()))
    solved = ss.solve(timeout_s)
    if not solved or not ss.haveExactSolutionPath():
        return None
    path = ss.getSolutionPath()
    return [np.array([path.getState(i)[j] for j in range(n)]) for i in range(path.getStateCount())]


def plan_path(
    q_start: np.ndarray,
    q_goal: np.ndarray,
    *,
    is_free: IsFree,
    lower: np.ndarray,
    upper: np.ndarray,
    timeout_s: float = RRT_TIMEOUT_S,
) -> Path | None:
    """A free path: the straight line when it is free, else RRT-Connect then shortcut.

    Returns None when no path was found in time (or an end is not free). The returned
    polyline is free at CHECK_STEP_RAD.
    """
    q_start, q_goal = np.asarray(q_start, float), np.asarray(q_goal, float)
    if edge_free(q_start, q_goal, is_free):
        return Path((q_start, q_goal), sampled=False)
    if not (is_free(q_start) and is_free(q_goal)):
        return None
    # Search near the two ends (a full turn of slack): keeps RRT from wandering through
    # wrist flips that the limits allow but no one wants.
    lo = np.maximum(lower, np.minimum(q_start, q_goal) - math.pi)
    hi = np.minimum(upper, np.maximum(q_start, q_goal) + math.pi)
    raw = rrt_connect(q_start, q_goal, is_free=is_free, lower=lo, upper=hi, timeout_s=timeout_s)
    if raw is None:
        return None
    raw[0], raw[-1] = q_start, q_goal
    short = shortcut(raw, is_free)
    if not polyline_free(short, is_free):
        return None
    return Path(tuple(short), sampled=True)
