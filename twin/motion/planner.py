"""A verified PlanResult -> MotionPlan: grasps, keyframes, collision-free timed moves.

Each move of each step becomes a pick-and-place: open, go to pre-grasp (straight line
or RRT-Connect), descend, close, lift, transfer (straight or RRT-Connect) carrying the
object, lower, release, retreat; the last one returns to the look pose. Every move's
polyline is checked at 1 deg joint steps with the carried object attached before the
plan counts, and the least clearance along all of them is recorded.

The arm stops only where the gripper acts (after the descend, the lower and the
retreat): the moves between two stops form a *stretch*, timed as one path with its
corners blended (``twin.motion.smooth``: time-optimal within the cell's joint velocity,
acceleration and jerk limits). Every blend is re-checked at the same 1 deg step under the
collision setup of both moves it joins, and must keep at least BLEND_MIN_CLEARANCE_M (or
the clearance its two moves already had, if less); a blend that does not is halved, and
after BLEND_TRIES a full stop is made at that corner instead.
"""

from __future__ import annotations

import functools
import math
import time

import numpy as np

from twin.errors import PlanningError
from twin.motion.choice import MIN_FINGER_GAP_M, grasp_options, neighbour_margin_m
from twin.motion.grasp import MIN_RELEASE_GAP_M
from twin.motion.ik import tcp_pose
from twin.motion.model import CollisionModel, exempt_from_margin
from twin.motion.paths import CHECK_STEP_RAD, interpolate_through, plan_path
from twin.motion.smooth import (
    Leg,
    MotionLimits,
    blend_points,
    corner_radii,
    stretch_polyline,
    time_stretch,
)
from twin.motion.timing import DEFAULT_VELOCITY_FRACTION
from twin.motion.types import (
    GripCommand,
    GripperCommand,
    Keyframe,
    MotionPlan,
    MoveCommand,
    PickPlace,
    TrajectorySegment,
)
from twin.objects import object_pose
from twin.result import PlanResult
from twin.scene import ObjectState, Pose2, Scene

# A blend must keep the robot this far from the scene (or as far as its moves already
# were, where they come closer: the descend straddles the object), metres.
BLEND_MIN_CLEARANCE_M = 0.005
# Radii tried per corner (each half the one before) before stopping there instead.
BLEND_TRIES = 3


class _Timer:
    """Wall seconds per part (``name``), and this process's CPU seconds (``name_cpu``)."""

    def __init__(self):
        self.seconds: dict[str, float] = {}
        self._cpu0: dict[float, float] = {}

    def start(self) -> float:
        t0 = time.perf_counter()
        self._cpu0[t0] = time.process_time()
        return t0

    def add(self, name: str, t0: float) -> None:
        self.seconds[name] = self.seconds.get(name, 0.0) + time.perf_counter() - t0
        cpu0 = self._cpu0.pop(t0, None)
        if cpu0 is not None:
            key = f"{name}_cpu"
            self.seconds[key] = self.seconds.get(key, 0.0) + time.process_time() - cpu0


def _path(
    model: CollisionModel,
    name: str,
    qa: np.ndarray,
    qb: np.ndarray,
    *,
    straight: bool,
    timer: _Timer,
    carrying: str | None,
    via: tuple[np.ndarray, ...] = (),
) -> tuple[Leg, float]:
    """The checked polyline of one move (as the model is configured) and its clearance;
    a straight one goes through ``via`` (the TCP's straight line, ``ik.straight_via``)."""
    t0 = time.perf_counter()
    if straight:
        line = [qa, *via, qb]
        free = all(model.is_free(q) for q in interpolate_through(line))
        path_wps, sampled = (line, False) if free else (None, False)
    else:
        lower, upper = model.joint_limits()
        path = plan_path(qa, qb, is_free=model.is_free, lower=lower, upper=upper)
        path_wps, sampled = (list(path.waypoints), path.sampled) if path else (None, False)
    timer.add("path", t0)
    if path_wps is None:
        raise PlanningError(
            f"no collision-free path for the '{name}' move"
            + (f" carrying '{carrying}'" if carrying else "")
            + ": the scene blocks the arm; choose a placement with more room"
        )
    t0 = time.perf_counter()
    clearance = model.min_clearance(path_wps)
    timer.add("clearance", t0)
    leg = Leg(name, tuple(np.asarray(w, float) for w in path_wps), carrying, sampled)
    return leg, clearance


class _Planned:
    """A move planned for a stretch: its leg, how to configure the model for it, its
    clearance."""

    def __init__(self, leg: Leg, configure, clearance: float) -> None:
        self.leg, self.configure, self.clearance = leg, configure, clearance


def _blend_clearance(model: CollisionModel, pts: np.ndarray, need_m: float) -> float | None:
    # The least clearance along a blend as the model is set up, or None when some point
    # collides or comes closer than need_m.
    if not all(model.is_free(q) for q in pts):
        return None
    least = min(model.clearance(q) for q in pts)
    return None if least < need_m else float(least)


def _dedup(leg: Leg) -> Leg:
    # Consecutive equal waypoints (a move that does not move) make no corner.
    keep = [leg.waypoints[0]]
    for w in leg.waypoints[1:]:
        if np.max(np.abs(w - keep[-1])) > 1e-12:
            keep.append(w)
    if len(keep) == 1:
        keep.append(keep[0])
    return Leg(leg.name, tuple(keep), leg.carrying, leg.sampled)


def _time_stretch(
    model: CollisionModel, planned: list[_Planned], limits: MotionLimits, timer: _Timer
) -> tuple[list[TrajectorySegment], float, dict]:
    """Blend, re-check and time the moves between two stops; segments, least blend
    clearance and figures."""
    legs = [_dedup(p.leg) for p in planned]
    # Moves that do not move at all are single-sample segments at their place.
    moving = [
        i
        for i, leg in enumerate(legs)
        if len(leg.waypoints) > 2 or np.any(leg.waypoints[0] != leg.waypoints[-1])
    ]
    t0 = timer.start()
    wps, ends = stretch_polyline([legs[i] for i in moving]) if moving else ([], [])
    # Which planned move each polyline piece belongs to.
    owner: list[int] = []
    for i in moving:
        owner += [i] * (len(legs[i].waypoints) - 1)
    radii = corner_radii(wps) if wps else []
    least = np.inf
    # Corners to blend: [corner, radius, setups, needed clearance, tries left].
    pending = []
    for c in range(1, len(wps) - 1):
        d_in, d_out = wps[c] - wps[c - 1], wps[c + 1] - wps[c]
        cos = float(d_in @ d_out) / max(np.linalg.norm(d_in) * np.linalg.norm(d_out), 1e-12)
        if cos > 1 - 1e-12:
            continue  # straight on: nothing to blend
        a, b = planned[owner[c - 1]], planned[owner[c]]
        need = min(BLEND_MIN_CLEARANCE_M, a.clearance, b.clearance)
        setups = [owner[c - 1]] if a is b else [owner[c - 1], owner[c]]
        pending.append([c, radii[c - 1], setups, need, BLEND_TRIES])
    blends = stops = 0
    while pending:
        # One setup at a time (reconfiguring the checker costs more than a check):
        # every pending blend is checked under each of its moves' setups.
        verdict: dict[int, float | None] = {}
        for setup in sorted({s_ for p_ in pending for s_ in p_[2]}):
            planned[setup].configure()
            for c, r, setups, need, _ in pending:
                if setup not in setups or verdict.get(c, 0.0) is None:
                    continue
                got = _blend_clearance(model, blend_points(wps, c, r, step=CHECK_STEP_RAD), need)
                verdict[c] = None if got is None else min(got, verdict.get(c, np.inf))
        still = []
        for item in pending:
            c, r = item[0], item[1]
            got = verdict.get(c)
            if got is not None:
                radii[c - 1] = r
                least = min(least, got)
                blends += 1
            elif item[4] > 1:
                still.append([c, r * 0.5, item[2], item[3], item[4] - 1])
            else:
                radii[c - 1] = 0.0
                stops += 1
        pending = still
    timer.add("blend", t0)
    t0 = timer.start()
    parts: dict[int, TrajectorySegment] = {}
    timing = None
    if moving:
        segs, timing = time_stretch([legs[i] for i in moving], radii, limits)
        parts = dict(zip(moving, segs, strict=True))
    segments: list[TrajectorySegment] = []
    for i, leg in enumerate(legs):
        if i in parts:
            segments.append(parts[i])
            continue
        q = leg.waypoints[0]
        segments.append(
            TrajectorySegment(
                leg.name,
                np.zeros(1),
                q[None, :].copy(),
                np.zeros((1, len(q))),
                leg.carrying,
                leg.sampled,
                "smooth",
            )
        )
    timer.add("timing", t0)
    figures = dict(
        blends=blends,
        corner_stops=stops,
        optimal_s=timing.optimal_s if timing else 0.0,
        duration_s=timing.duration_s if timing else 0.0,
        dilation=timing.dilation if timing else 1.0,
        stretches=[
            {
                "waypoints": [np.asarray(w, float) for w in wps],
                "radii": list(radii),
                "peak_v": timing.peak_v,
                "peak_a": timing.peak_a,
                "peak_j": timing.peak_j,
                "blend_clearance": least,
            }
        ]
        if timing
        else [],
    )
    return segments, least, figures


def _opening(
    model: CollisionModel,
    scene: Scene,
    object_id: str,
    grasp,
    q_above,
    q_at,
    *,
    release=False,
    via: tuple[np.ndarray, ...] = (),
) -> float:
    # The widest opening (up to the grasp's approach opening) at which the open fingers
    # pass between the neighbours on the vertical move between q_above and q_at and keep
    # the cell's neighbour margin at q_at (choice.neighbour_margin_m, as verification
    # checked the narrowest); a close neighbour gets a narrower opening instead of a
    # refused plan (at a release, down to MIN_RELEASE_GAP_M: between a container's
    # walls, as choice checks it).
    lo = min(grasp.closing_width_m + MIN_FINGER_GAP_M, grasp.open_width_m)
    widths = list(np.linspace(grasp.open_width_m, lo, 5))
    if release:
        widths.append(min(grasp.closing_width_m + MIN_RELEASE_GAP_M, grasp.open_width_m))
    margin = neighbour_margin_m(model.cell)
    exempt = exempt_from_margin(scene, object_id)
    free = []
    for width in widths:
        model.configure(scene, opening=float(width), ignore=object_id)
        if all(model.is_free(q) for q in interpolate_through([q_above, *via, q_at])):
            if margin <= 0.0 or model.neighbour_gap(q_at, exempt).distance_m >= margin - 1e-9:
                return float(width)
            free.append(float(width))
    return free[0] if free else float(grasp.open_width_m)


def plan_pick_place(
    station,
    model: CollisionModel,
    scene: Scene,
    obj: ObjectState,
    goal: Pose2,
    *,
    on: str | None,
    q_start: np.ndarray,
    step: int = 0,
    return_to: np.ndarray | None = None,
    velocity_fraction: float = DEFAULT_VELOCITY_FRACTION,
) -> tuple[PickPlace, float, dict]:
    """One pick-and-place, planned and checked; returns it, its min clearance and timings.

    The grasps are chosen among the candidates (``twin.motion.choice.grasp_options``:
    reachable, collision-free keyframes, best first); when a move of the best one is
    blocked, the next is tried before giving up.

    Raises:
        PlanningError: no grasp, an unreachable keyframe, or a blocked move (named).
    """
    timer = _Timer()
    t0 = time.perf_counter()
    options = grasp_options(station, scene, obj, goal, on=on, q_start=q_start, collisions=model)
    timer.add("ik", t0)
    look = Keyframe(name="look", X_TG=tcp_pose(station, q_start), q=np.asarray(q_start, float))
    kw = dict(
        on=on, q_start=q_start, step=step, return_to=return_to, velocity_fraction=velocity_fraction
    )
    first: PlanningError | None = None
    for option in options:
        keyframes = [look, *option.keyframes]
        try:
            return _plan_with(
                station, model, scene, obj, goal, keyframes, option.grasp, timer, **kw
            )
        except PlanningError as e:
            first = first or e
    raise first


def _plan_with(
    station,
    model: CollisionModel,
    scene: Scene,
    obj: ObjectState,
    goal: Pose2,
    keyframes: list[Keyframe],
    grasp,
    timer: _Timer,
    *,
    on: str | None,
    q_start: np.ndarray,
    step: int,
    return_to: np.ndarray | None,
    velocity_fraction: float,
) -> tuple[PickPlace, float, dict]:
    k = {kf.name: kf for kf in keyframes}
    after = scene.replaced(obj.moved(goal, on=on))
    X_TO_goal = object_pose(after, after.get(obj.id))
    X_GO = grasp.X_OG.inverse()

    commands: list = []
    clearances: list[float] = []
    stretch: list[_Planned] = []
    limits = MotionLimits.from_cell(model.cell, velocity_fraction=velocity_fraction)
    figures = {
        "blends": 0,
        "corner_stops": 0,
        "optimal_s": 0.0,
        "duration_s": 0.0,
        "dilation": 1.0,
        "stretches": [],
    }
    paths: list[tuple[str, tuple[np.ndarray, ...], float]] = []

    def move(
        name, a: Keyframe | np.ndarray, b: Keyframe | np.ndarray, *, straight, carrying, setup
    ):
        qa = a.q if isinstance(a, Keyframe) else a
        qb = b.q if isinstance(b, Keyframe) else b
        via = b.via if straight and isinstance(b, Keyframe) else ()
        setup()
        leg, c = _path(
            model, name, qa, qb, straight=straight, timer=timer, carrying=carrying, via=via
        )
        stretch.append(_Planned(leg, setup, c))
        paths.append((name, leg.waypoints, c))
        clearances.append(c)

    def stop() -> None:
        # The gripper acts next: the moves since the last stop are timed as one stretch.
        if not stretch:
            return
        segs, least, fig = _time_stretch(model, stretch, limits, timer)
        commands.extend(MoveCommand(seg) for seg in segs)
        clearances.append(least)
        for key, value in fig.items():
            figures[key] = max(figures[key], value) if key == "dilation" else figures[key] + value
        stretch.clear()

    def grip(command: GripCommand) -> None:
        stop()
        commands.append(command)

    # Free moves see the object where it stands; while descending and retreating the
    # gripper straddles it (excluded); while carrying it is part of the gripper.
    pick_width = _opening(
        model, scene, obj.id, grasp, k["pre_grasp"].q, k["grasp"].q, via=k["grasp"].via
    )
    grip(GripCommand(GripperCommand(pick_width, grasp.force_n, "open"), obj.id, holds=False))
    setup = functools.partial
    free_setup = setup(model.configure, scene, opening=pick_width)
    move("approach", q_start, k["pre_grasp"], straight=False, carrying=None, setup=free_setup)
    straddle = setup(model.configure, scene, opening=pick_width, ignore=obj.id)
    move("descend", k["pre_grasp"], k["grasp"], straight=True, carrying=None, setup=straddle)
    grip(
        GripCommand(
            GripperCommand(grasp.closing_width_m, grasp.force_n, "close"), obj.id, holds=True
        )
    )
    carry = (obj, X_GO)
    width = grasp.closing_width_m
    leaving = setup(
        model.configure, scene, opening=width, carry=carry, resting_on=obj.on or "table"
    )
    move("lift", k["grasp"], k["lift"], straight=True, carrying=obj.id, setup=leaving)
    carrying = setup(model.configure, scene, opening=width, carry=carry)
    move("transfer", k["lift"], k["pre_place"], straight=False, carrying=obj.id, setup=carrying)
    arriving = setup(model.configure, scene, opening=width, carry=carry, resting_on=on or "table")
    move("lower", k["pre_place"], k["place"], straight=True, carrying=obj.id, setup=arriving)
    place_width = _opening(
        model,
        after,
        obj.id,
        grasp,
        k["retreat"].q,
        k["release"].q,
        release=True,
        via=tuple(reversed(k["retreat"].via)),
    )
    grip(GripCommand(GripperCommand(place_width, grasp.force_n, "release"), obj.id, holds=False))
    let_go = setup(model.configure, after, opening=place_width, ignore=obj.id)
    move("retreat", k["release"], k["retreat"], straight=True, carrying=None, setup=let_go)
    if return_to is not None:
        done = setup(model.configure, after, opening=place_width)
        move(
            "return",
            k["retreat"],
            np.asarray(return_to, float),
            straight=False,
            carrying=None,
            setup=done,
        )
    stop()
    pick = PickPlace(
        object_id=obj.id,
        grasp=grasp,
        keyframes=tuple(keyframes),
        commands=tuple(commands),
        X_TO_goal=X_TO_goal,
        step=step,
    )
    stats = dict(timer.seconds)
    stats["sampled"] = sum(1 for s in pick.segments if s.sampled)
    stats.update(figures)
    # The checked polylines (name, waypoints, clearance), for benchmarks.
    stats["paths"] = tuple(paths)
    return pick, min(clearances), stats


def plan_motion(
    station,
    plan_result: PlanResult,
    *,
    start_q: np.ndarray | None = None,
    model: CollisionModel | None = None,
    velocity_fraction: float = DEFAULT_VELOCITY_FRACTION,
) -> MotionPlan:
    """The motion plan of every move of a verified plan, in order.

    Args:
        station: The Drake station of the plan's initial scene.
        plan_result: An ``ok`` PlanResult (its ``initial`` scene and steps).
        start_q: Arm configuration to start from (default: the cell's look pose); the
            plan ends back at the look pose.
        model: A collision model to reuse (default: one built for the station).
        velocity_fraction: Fraction of the UR5e's joint speed limit planned.

    Raises:
        PlanningError: the plan is not ok, or a move cannot be planned (named).
    """
    if not plan_result.ok:
        raise PlanningError(
            f"the plan is {plan_result.status} ({plan_result.reason}): nothing to move"
        )
    if plan_result.initial is None:
        raise PlanningError("the plan result has no initial scene: plan it with plan_instruction")
    t_start = time.perf_counter()
    model = model or CollisionModel(station)
    look = np.asarray(station.cell.look_q, float)
    q = look if start_q is None else np.asarray(start_q, float)
    scene = plan_result.initial
    # A step's moved-aside bystanders are picked and placed first (SPEC "Making room").
    moves = [(i, m) for i, s in enumerate(plan_result.steps) for m in s.executed_moves]
    picks, clearances, stats = [], [], []
    for n, (step_index, m) in enumerate(moves):
        obj = scene.get(m.id)
        last = n == len(moves) - 1
        pick, clearance, st = plan_pick_place(
            station,
            model,
            scene,
            obj,
            m.pose,
            on=m.on,
            q_start=q,
            step=step_index,
            return_to=look if last else None,
            velocity_fraction=velocity_fraction,
        )
        picks.append(pick)
        clearances.append(clearance)
        stats.append(st)
        scene = scene.replaced(obj.moved(m.pose, on=m.on))
        q = pick.segments[-1].end_q
    return MotionPlan(
        start_q=look if start_q is None else np.asarray(start_q, float),
        picks=tuple(picks),
        plan_result=plan_result,
        planning_s=time.perf_counter() - t_start,
        min_clearance_m=min(clearances) if clearances else math.inf,
        stats=tuple(stats),
    )
