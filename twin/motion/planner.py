"""A verified PlanResult -> MotionPlan: grasps, keyframes, collision-free timed moves.

Each move of each step becomes a pick-and-place: open, go to pre-grasp (straight line
or RRT-Connect), descend, close, lift, transfer (straight or RRT-Connect) carrying the
object, lower, release, retreat; the last one returns to the look pose. Every segment is
checked at 1 deg joint steps with the carried object attached before the plan counts,
and the least clearance along all of them is recorded.
"""

from __future__ import annotations

import math
import time

import numpy as np

from twin.errors import PlanningError
from twin.motion.choice import MIN_FINGER_GAP_M, MIN_RELEASE_GAP_M, grasp_options
from twin.motion.ik import tcp_pose
from twin.motion.model import CollisionModel
from twin.motion.paths import interpolate, plan_path
from twin.motion.timing import DEFAULT_VELOCITY_FRACTION, time_path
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


class _Timer:
    def __init__(self):
        self.seconds: dict[str, float] = {}

    def add(self, name: str, t0: float) -> None:
        self.seconds[name] = self.seconds.get(name, 0.0) + time.perf_counter() - t0


def _segment(
    model: CollisionModel,
    name: str,
    qa: np.ndarray,
    qb: np.ndarray,
    *,
    straight: bool,
    timer: _Timer,
    carrying: str | None,
    velocity_fraction: float,
) -> tuple[TrajectorySegment, float]:
    t0 = time.perf_counter()
    if straight:
        free = all(model.is_free(q) for q in interpolate(qa, qb))
        path_wps, sampled = ([qa, qb], False) if free else (None, False)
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
    seg = time_path(
        path_wps,
        name=name,
        carrying=carrying,
        sampled=sampled,
        velocity_fraction=velocity_fraction,
        acceleration=model.acceleration,
    )
    timer.add("timing", t0)
    t0 = time.perf_counter()
    clearance = model.min_clearance(path_wps)
    timer.add("clearance", t0)
    return seg, clearance


def _opening(
    model: CollisionModel, scene: Scene, object_id: str, grasp, q_above, q_at, *, release=False
) -> float:
    # The widest opening (up to the grasp's approach opening) at which the open fingers
    # pass between the neighbours on the vertical move between q_above and q_at; a close
    # neighbour gets a narrower opening instead of a refused plan (at a release, down to
    # MIN_RELEASE_GAP_M: between a container's walls, as choice checks it).
    lo = min(grasp.closing_width_m + MIN_FINGER_GAP_M, grasp.open_width_m)
    widths = list(np.linspace(grasp.open_width_m, lo, 5))
    if release:
        widths.append(min(grasp.closing_width_m + MIN_RELEASE_GAP_M, grasp.open_width_m))
    for width in widths:
        model.configure(scene, opening=float(width), ignore=object_id)
        if all(model.is_free(q) for q in interpolate(q_above, q_at)):
            return float(width)
    return float(grasp.open_width_m)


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

    def move(name, a: Keyframe | np.ndarray, b: Keyframe | np.ndarray, *, straight, carrying):
        qa = a.q if isinstance(a, Keyframe) else a
        qb = b.q if isinstance(b, Keyframe) else b
        seg, c = _segment(
            model,
            name,
            qa,
            qb,
            straight=straight,
            timer=timer,
            carrying=carrying,
            velocity_fraction=velocity_fraction,
        )
        commands.append(MoveCommand(seg))
        clearances.append(c)

    # Free moves see the object where it stands; while descending and retreating the
    # gripper straddles it (excluded); while carrying it is part of the gripper.
    pick_width = _opening(model, scene, obj.id, grasp, k["pre_grasp"].q, k["grasp"].q)
    model.configure(scene, opening=pick_width)
    commands.append(
        GripCommand(GripperCommand(pick_width, grasp.force_n, "open"), obj.id, holds=False)
    )
    move("approach", q_start, k["pre_grasp"], straight=False, carrying=None)
    model.configure(scene, opening=pick_width, ignore=obj.id)
    move("descend", k["pre_grasp"], k["grasp"], straight=True, carrying=None)
    commands.append(
        GripCommand(
            GripperCommand(grasp.closing_width_m, grasp.force_n, "close"), obj.id, holds=True
        )
    )
    carry = (obj, X_GO)
    model.configure(scene, opening=grasp.closing_width_m, carry=carry, resting_on=obj.on or "table")
    move("lift", k["grasp"], k["lift"], straight=True, carrying=obj.id)
    model.configure(scene, opening=grasp.closing_width_m, carry=carry)
    move("transfer", k["lift"], k["pre_place"], straight=False, carrying=obj.id)
    model.configure(scene, opening=grasp.closing_width_m, carry=carry, resting_on=on or "table")
    move("lower", k["pre_place"], k["place"], straight=True, carrying=obj.id)
    place_width = _opening(
        model, after, obj.id, grasp, k["retreat"].q, k["release"].q, release=True
    )
    commands.append(
        GripCommand(GripperCommand(place_width, grasp.force_n, "release"), obj.id, holds=False)
    )
    model.configure(after, opening=place_width, ignore=obj.id)
    move("retreat", k["release"], k["retreat"], straight=True, carrying=None)
    if return_to is not None:
        model.configure(after, opening=place_width)
        move("return", k["retreat"], np.asarray(return_to, float), straight=False, carrying=None)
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
            m.to,
            on=m.on,
            q_start=q,
            step=step_index,
            return_to=look if last else None,
            velocity_fraction=velocity_fraction,
        )
        picks.append(pick)
        clearances.append(clearance)
        stats.append(st)
        scene = scene.replaced(obj.moved(m.to, on=m.on))
        q = pick.segments[-1].end_q
    return MotionPlan(
        start_q=look if start_q is None else np.asarray(start_q, float),
        picks=tuple(picks),
        plan_result=plan_result,
        planning_s=time.perf_counter() - t_start,
        min_clearance_m=min(clearances) if clearances else math.inf,
        stats=tuple(stats),
    )
