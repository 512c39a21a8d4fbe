"""Choosing the grasp of one pick-and-place among the RG2's candidates.

Every candidate of ``grasp_candidates`` is ranked by how far its finger pads stay from
the neighbours at the pick and at the place (footprints, cheap), then tried in that
order: IK of the keyframes, then Drake's collision checker on each keyframe and on the
straight moves between them (descend, lift, lower, retreat) the way the planner will run
them. The first collision-free candidates are scored by clearance and joint travel and
the best is taken; pick and place use the same grasp. When none passes, the refusal
names what Drake found in collision (the table, the support, a neighbour, an arm link,
the camera), at the pick or at the place, and what would help.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from twin.cell import cell_config
from twin.errors import PlanningError
from twin.geometry import polygon_gap, rectangle
from twin.motion.grasp import (
    MAX_RELEASE_DROP_M,
    MIN_RELEASE_GAP_M,
    describe,
    fit_problem,
    grasp_candidates,
)
from twin.motion.hold import hold_check
from twin.motion.ik import (
    infer_support,
    keyframe_poses,
    release_drop_of,
    solve_chain,
    straight_via,
    tcp_pose,
)
from twin.motion.model import exempt_from_margin
from twin.motion.paths import interpolate, interpolate_through
from twin.motion.types import Grasp, Keyframe
from twin.objects import object_pose
from twin.scene import ObjectState, Pose2, Scene

# The fingers open at least this much wider than the object at the grasp and release ...
MIN_FINGER_GAP_M = 0.01
# The D435's footprint is ranked this much larger on each side than its body, metres.
_CAMERA_MARGIN_M = 0.0025
# Pad clearances beyond this count the same when ranking, metres.
CLEARANCE_CAP_M = 0.02
# Collision-free candidates compared before the best is taken (a grasp and its flip).
OPTIONS_COMPARED = 2
_PICK = ("pre_grasp", "grasp", "lift")
_ORDER = ("pre_grasp", "grasp", "lift", "pre_place", "place", "release", "retreat")


@dataclass(frozen=True)
class GraspOption:
    """A grasp whose keyframes are reachable and collision-free."""

    grasp: Grasp
    # pre_grasp ... retreat (without "look").
    keyframes: tuple[Keyframe, ...]
    # Joint travel from the start through every keyframe, radians.
    travel_rad: float
    # Least footprint distance of the open finger pads to a neighbour, pick or place.
    pad_clearance_m: float


@dataclass(frozen=True, eq=False)
class GraspFailure:
    """Why one grasp candidate (or the object itself) cannot be used."""

    object_id: str
    # "fit" (no candidate can hold it), "hold" (friction cannot carry it: see ``hold``),
    # "reach" (IK), "collision", or "margin" (collision-free, but the robot comes nearer
    # a neighbour at the grasp, place or release than the cell's measured position error).
    reason: str
    # "pick" or "place" (None for "fit").
    phase: str | None
    # The keyframe (or the move's end keyframe) that failed.
    keyframe: str | None
    # What is hit: an object id, "table", "arm:<link>", "gripper:<link>" or "camera".
    obstacle: str | None
    # What of the robot hits it: "gripper:<link>", "arm:<link>", "camera", "carried:<id>".
    robot_part: str | None
    # The message a user (or a planner) can act on.
    message: str
    grasp: Grasp | None = None
    # Arm configuration in collision, finger opening, and whether the object was carried.
    q: np.ndarray | None = None
    opening_m: float | None = None
    carried: bool = False
    # For "hold": the friction-against-weight figures (twin.motion.hold.HoldCheck).
    hold: object | None = None
    # For "margin": the robot's least distance to the neighbour and the margin it needed.
    clearance_m: float | None = None
    margin_m: float | None = None

    @property
    def progress(self) -> int:
        # How far the candidate got: a failure at the place is nearer success.
        if self.keyframe is None:
            return -1
        if self.reason == "margin":  # every keyframe and move was collision-free
            return 2 * len(_ORDER) + _ORDER.index(self.keyframe)
        return 2 * _ORDER.index(self.keyframe) + (1 if self.reason == "collision" else 0)


class GraspRefusal(PlanningError):
    """No grasp candidate can do the pick-and-place; ``failure`` says why (the nearest
    miss), ``failures`` holds every candidate's."""

    def __init__(self, failure: GraspFailure, failures: tuple[GraspFailure, ...] = ()):
        super().__init__(failure.message)
        self.failure = failure
        self.failures = failures or (failure,)


def _footprints(X_TG, opening: float) -> list[tuple[np.ndarray, float]]:
    # Footprints in T of the open finger pads, the RG2 housing and the D435, each with
    # the height of its lowest point above the table.
    p = X_TG.translation()
    R = X_TG.rotation().matrix()
    x, y = R[:2, 0], R[:2, 1]
    yaw = math.atan2(x[1], x[0])

    def at(dx: float, dy: float, size_x: float, size_y: float) -> np.ndarray:
        c = p[:2] + dx * x + dy * y
        return rectangle(float(c[0]), float(c[1]), size_x, size_y, yaw)

    # The pads, housing and camera as the cell places them (x_G across the closing axis
    # y_G; the D435's long side along y_G, mounted on tool0's -x).
    cell = cell_config()
    g, cam = cell.gripper, cell.camera
    d = opening / 2.0 + g.finger_thickness_m / 2.0
    tips = p[2] - g.tips_below_tcp_m
    pad = (g.finger_width_m, g.finger_thickness_m)
    out = [(at(0.0, s * d, *pad), tips) for s in (1.0, -1.0)]
    out.append((at(0.0, 0.0, g.housing_across_m, g.housing_along_m), p[2] + g.housing_above_tcp_m))
    m = 2 * _CAMERA_MARGIN_M
    size = (cam.body_size_m[1] + m, cam.body_size_m[0] + m)
    above = g.tcp_offset_m - cam.mount_xyz[2] - cam.body_size_m[2] / 2 - _CAMERA_MARGIN_M
    out.append((at(cam.mount_xyz[0], 0.0, *size), p[2] + above))
    return out


def _pad_gap(scene: Scene, obj: ObjectState, X_TO, grasp: Grasp, support: str | None) -> float:
    # Least footprint distance from the gripper's parts to a neighbour tall enough to
    # reach them (a cheap ranking; Drake's checker decides).
    opening = min(grasp.closing_width_m + MIN_FINGER_GAP_M, grasp.open_width_m)
    parts = _footprints(X_TO @ grasp.X_OG, opening)
    best = math.inf
    for o in scene.objects:
        if o.id in (obj.id, support) or o.on == obj.id:
            continue
        top = scene.base_height(o) + o.height
        for fp, low in parts:
            if top > low:
                best = min(best, polygon_gap(fp, o.footprint()))
    return best


def _words(name: str, obj: ObjectState, support: str | None) -> str:
    if name == "table":
        return "the table"
    if name == "camera":
        return "the wrist camera"
    if name.startswith("arm:"):
        return f"the arm's {name[4:]}"
    if name.startswith("gripper:"):
        link = name.split(":", 1)[1]
        return {"rg2_left_finger": "a finger", "rg2_right_finger": "a finger"}.get(
            link, "the RG2's housing"
        )
    if name.startswith("carried:"):
        return f"'{obj.id}' in its fingers"
    if name == support:
        return f"'{name}' (the support it {'rests' if support == obj.on else 'goes'} on)"
    return f"'{name}'"


def _help(phase: str, obstacle: str, obj: ObjectState, grasp: Grasp, support: str | None) -> str:
    side = "width" if grasp.axis == "y" else "length"
    if obstacle.startswith(("arm:", "camera", "gripper:")) or obstacle == "table":
        if phase == "pick":
            return f"no placement changes this pick; move what crowds '{obj.id}' first"
        return "choose a placement nearer the robot or with more room around it"
    if phase == "pick":
        if obstacle == support:
            return f"'{obj.id}' sits too low on '{obstacle}' for the fingers"
        return (
            f"no placement of '{obj.id}' changes this; move '{obstacle}' about 2 cm farther "
            f"from '{obj.id}' first (the fingers need that room along its {side})"
        )
    if obstacle == support:
        return f"put '{obj.id}' elsewhere on '{obstacle}' or on another support"
    return f"choose a placement at least 2 cm farther from '{obstacle}'"


def _collision_failure(model, obj, grasp, name, q, opening, carried, support, where):
    contacts = model.contacts(q)
    phase = "pick" if name in _PICK else "place"
    if contacts:
        c = contacts[0]
        part, obstacle = c.robot_part, c.obstacle
    else:  # the checker saw a collision along the move that its clearance query missed
        part, obstacle = "gripper:rg2_base_link", "table"
    doing = "picking" if phase == "pick" else "placing"
    msg = (
        f"cannot move '{obj.id}': {doing} it at ({where.x:.3f}, {where.y:.3f}), "
        f"{_words(part, obj, support)} would hit {_words(obstacle, obj, support)} at the "
        f"{name.replace('_', '-')} (grasp {describe(grasp)}, best of every grasp tried); "
        f"{_help(phase, obstacle, obj, grasp, support)}"
    )
    return GraspFailure(
        object_id=obj.id,
        reason="collision",
        phase=phase,
        keyframe=name,
        obstacle=obstacle,
        robot_part=part,
        message=msg,
        grasp=grasp,
        q=np.asarray(q, float).copy(),
        opening_m=opening,
        carried=carried,
    )


def _first_collision(
    model, scene, obj, goal, chain, grasp, on, station=None, context=None
) -> GraspFailure | None:
    # Each keyframe and each straight move between them, checked as the planner runs it.
    # A vertical move whose joint line hits something is tried again with the TCP on its
    # straight line (``straight_via``, given a station); where that is free, its keyframe
    # in ``chain`` carries the via configurations the planner then follows.

    after = scene.replaced(obj.moved(goal, on=on))
    narrow = min(grasp.closing_width_m + MIN_FINGER_GAP_M, grasp.open_width_m)
    carry = (obj, grasp.X_OG.inverse())
    held = grasp.closing_width_m
    k = {kf.name: kf.q for kf in chain}
    checks = (
        ("pre_grasp", None, scene, dict(opening=narrow), obj.on),
        ("grasp", "pre_grasp", scene, dict(opening=narrow, ignore=obj.id), obj.on),
        (
            "lift",
            "grasp",
            scene,
            dict(opening=held, carry=carry, resting_on=obj.on or "table"),
            None,
        ),
        ("pre_place", None, scene, dict(opening=held, carry=carry), on),
        (
            "place",
            "pre_place",
            scene,
            dict(opening=held, carry=carry, resting_on=on or "table"),
            on,
        ),
        ("retreat", "release", after, dict(opening=narrow, ignore=obj.id), on),
    )
    release = min(grasp.closing_width_m + MIN_RELEASE_GAP_M, grasp.open_width_m)
    index = {kf.name: i for i, kf in enumerate(chain)}
    for name, start, sc, kw, support in checks:
        qs = [k[name]] if start is None else list(interpolate(k[start], k[name]))
        # Letting go between a container's walls: the narrowest release opening if the
        # usual one does not pass (the motion planner's ``_opening`` does the same).
        openings = [kw["opening"]] + ([release] if name == "retreat" else [])
        hit = None
        for opening in openings:
            model.configure(sc, **{**kw, "opening": opening})
            hit = next((q for q in qs if not model.is_free(q)), None)
            if hit is None:
                break
        if hit is not None and start is not None and station is not None:
            a, b = chain[index[start]], chain[index[name]]
            via = straight_via(station, a.X_TG, b.X_TG, a.q, context=context)
            if via:
                line = list(interpolate_through([a.q, *via, b.q]))
                for opening in openings:
                    model.configure(sc, **{**kw, "opening": opening})
                    if all(model.is_free(q) for q in line):
                        chain[index[name]] = replace(b, via=via)
                        hit = None
                        break
        if hit is not None:
            where = obj.pose if name in _PICK else goal
            carried = "carry" in kw
            model.configure(sc, **kw)
            return _collision_failure(
                model, obj, grasp, name, hit, kw["opening"], carried, support, where
            )
    return None


def neighbour_margin_m(cell) -> float:
    """How far the robot keeps from a neighbour at a grasp, place and release: the cell's
    measured position error (models/cell.yaml ``verification.position_error_m``, the 95th
    percentile of how far things ended from the twin's plan under the error budget): a
    finger planned nearer than that touched the neighbour in the robustness runs."""
    return float(cell.verification.position_error_m)


def _margin_failure(model, scene, obj, goal, chain, grasp, on, margin_m) -> GraspFailure | None:
    # The robot's least distance to a neighbour (not the object, what it rests on or what
    # rests on it; not the table) at the grasp, the place and the release, each at the
    # narrowest opening motion may use there (see planner._opening).
    if margin_m <= 0.0:
        return None
    after = scene.replaced(obj.moved(goal, on=on))
    k = {kf.name: kf.q for kf in chain}
    narrow = min(grasp.closing_width_m + MIN_FINGER_GAP_M, grasp.open_width_m)
    release = min(grasp.closing_width_m + MIN_RELEASE_GAP_M, grasp.open_width_m)
    checks = (
        ("grasp", scene, (narrow,)),
        ("place", after, (grasp.closing_width_m,)),
        ("release", after, (narrow, release)),
    )
    for name, sc, openings in checks:
        exempt = exempt_from_margin(sc, obj.id)
        gaps = []
        for opening in openings:
            model.configure(sc, opening=opening, ignore=obj.id)
            gaps.append((model.neighbour_gap(k[name], exempt), opening))
        gap, opening = max(gaps, key=lambda g: g[0].distance_m)
        if gap.distance_m >= margin_m - 1e-9:
            continue
        phase = "pick" if name in _PICK else "place"
        where = obj.pose if phase == "pick" else goal
        doing = "picking" if phase == "pick" else "placing"
        msg = (
            f"cannot move '{obj.id}': {doing} it at ({where.x:.3f}, {where.y:.3f}), "
            f"{_words(gap.robot_part, obj, on)} would come within {gap.distance_m * 1000:.1f} mm "
            f"of {_words(gap.obstacle, obj, on)} at the {name} (grasp {describe(grasp)}, best of "
            f"every grasp tried), under the {margin_m * 1000:.0f} mm the cell's measured "
            f"position error needs; {_help(phase, gap.obstacle, obj, grasp, on)}"
        )
        return GraspFailure(
            object_id=obj.id,
            reason="margin",
            phase=phase,
            keyframe=name,
            obstacle=gap.obstacle,
            robot_part=gap.robot_part,
            message=msg,
            grasp=grasp,
            q=np.asarray(k[name], float).copy(),
            opening_m=opening,
            clearance_m=gap.distance_m,
            margin_m=margin_m,
        )
    return None


def _release_failure(obj, grasp, goal, on, drop) -> GraspFailure:
    return GraspFailure(
        object_id=obj.id,
        reason="collision",
        phase="place",
        keyframe="release",
        obstacle=on,
        robot_part="gripper:rg2_left_finger",
        message=(
            f"cannot put '{obj.id}' into '{on}' at ({goal.x:.3f}, {goal.y:.3f}): the RG2's "
            f"open fingers (grasp {describe(grasp)}) do not fit inside its walls, and letting "
            f"go above its rim would drop it {drop * 100:.0f} cm (at most "
            f"{MAX_RELEASE_DROP_M * 100:.0f}); put it in a wider container"
        ),
        grasp=grasp,
    )


def _reach_failure(obj, grasp, name, goal) -> GraspFailure:
    phase = "pick" if name in _PICK else "place"
    where = obj.pose if phase == "pick" else goal
    return GraspFailure(
        object_id=obj.id,
        reason="reach",
        phase=phase,
        keyframe=name,
        obstacle=None,
        robot_part=None,
        message=(
            f"cannot reach the {name.replace('_', '-')} pose of '{obj.id}' at "
            f"({where.x:.3f}, {where.y:.3f}) with any grasp: out of the arm's reach or joint "
            "limits; choose a placement nearer the robot"
        ),
        grasp=grasp,
    )


def fit_failure(obj: ObjectState) -> GraspFailure | None:
    """The refusal of an object no candidate can hold (too thin, too wide), or None."""
    problem = fit_problem(obj)
    if problem is None:
        return None
    return GraspFailure(obj.id, "fit", None, None, None, None, problem)


def _holding(obj: ObjectState, candidates: list[Grasp], cell) -> list[Grasp]:
    """The candidates whose grip friction carries obj (centred and turned: twin.motion.hold).

    Raises:
        GraspRefusal: none does; its failure ("hold") carries the figures.
    """
    checks = [hold_check(obj, cell, offset_m=g.offset_m) for g in candidates]
    kept = [g for g, c in zip(candidates, checks, strict=True) if c.ok]
    if kept or not candidates:
        return kept
    worst = min(checks, key=lambda c: abs(c.offset_m))
    raise GraspRefusal(
        GraspFailure(obj.id, "hold", None, None, None, None, worst.describe(), hold=worst)
    )


def grasp_options(
    station,
    scene: Scene,
    obj: ObjectState,
    goal: Pose2,
    *,
    on: str | None,
    q_start: np.ndarray,
    collisions=None,
    context=None,
    grasps: list[Grasp] | None = None,
    enough: int = OPTIONS_COMPARED,
    margin_m: float | None = None,
) -> list[GraspOption]:
    """Reachable, collision-free grasps of a pick-and-place, best first.

    Args:
        station: The Drake station (IK).
        scene: The scene before the move.
        obj: The object moved.
        goal: Where its centre goes.
        on: The support it goes on (None: the table).
        q_start: The arm configuration before the move.
        collisions: A ``CollisionModel``; None checks IK only.
        context: A station context for IK (see ``solve_tcp_pose``).
        grasps: The candidates (default: every ``grasp_candidates``).
        enough: Stop after this many collision-free candidates.
        margin_m: With ``collisions``, the least distance the robot keeps from a
            neighbour at the grasp, place and release (None: ``neighbour_margin_m``, the
            cell's measured position error; 0: none).

    Raises:
        GraspRefusal: none passes; its failure names the nearest miss.
    """
    fit = fit_failure(obj) if grasps is None else None
    if fit is not None:
        raise GraspRefusal(fit)
    candidates = grasp_candidates(obj) if grasps is None else list(grasps)
    candidates = _holding(obj, candidates, station.cell)
    margin = neighbour_margin_m(station.cell) if margin_m is None else margin_m
    after = scene.replaced(obj.moved(goal, on=on))
    X_pick, X_place = object_pose(scene, obj), object_pose(after, after.get(obj.id))

    def clearance(g: Grasp) -> float:
        return min(_pad_gap(scene, obj, X_pick, g, obj.on), _pad_gap(after, obj, X_place, g, on))

    gaps = {id(g): clearance(g) for g in candidates}
    ranked = sorted(candidates, key=lambda g: -min(gaps[id(g)], CLEARANCE_CAP_M))
    options: list[GraspOption] = []
    failures: list[GraspFailure] = []
    for g in ranked:
        poses, _ = keyframe_poses(scene, obj, goal, grasp=g, on=on)
        drop = release_drop_of(scene, obj, goal, grasp=g, on=on)
        if drop > MAX_RELEASE_DROP_M:
            failures.append(_release_failure(obj, g, goal, on, drop))
            continue
        chain = solve_chain(station, poses, q_start, context)
        if isinstance(chain, str):
            failures.append(_reach_failure(obj, g, chain, goal))
            continue
        if collisions is not None:
            hit = _first_collision(
                collisions, scene, obj, goal, chain, g, on, station=station, context=context
            )
            if hit is None:
                hit = _margin_failure(collisions, scene, obj, goal, chain, g, on, margin)
            if hit is not None:
                failures.append(hit)
                continue
        qs = [np.asarray(q_start, float)] + [kf.q for kf in chain]
        travel = sum(float(np.sum(np.abs(b - a))) for a, b in zip(qs[:-1], qs[1:], strict=True))
        options.append(GraspOption(g, tuple(chain), travel, gaps[id(g)]))
        if len(options) >= enough:
            break
    if not options:
        best = max(failures, key=lambda f: f.progress)  # the first of the nearest misses
        raise GraspRefusal(best, tuple(failures))
    return sorted(options, key=lambda o: (-min(o.pad_clearance_m, CLEARANCE_CAP_M), o.travel_rad))


_INFER = object()


def keyframes_for(
    station,
    scene: Scene,
    obj: ObjectState | str,
    goal_pose: Pose2,
    *,
    on=_INFER,
    q_start: np.ndarray | None = None,
    grasp: Grasp | None = None,
    context=None,
    collisions=None,
) -> list[Keyframe]:
    """The keyframes look, pre_grasp, grasp, lift, pre_place, place, release, retreat.

    Args:
        station: The Drake station.
        scene: The scene before the move.
        obj: The object moved (or its id).
        goal_pose: Where its centre goes, in T.
        on: The support it is put on (None: the table); by default the support under
            goal_pose's centre.
        q_start: The arm configuration before the move (default: the cell's look pose).
        grasp: Only this grasp (default: the best of ``grasp_candidates``, see
            ``twin.motion.choice``).
        context: A station context (see ``solve_tcp_pose``).
        collisions: A ``twin.motion.model.CollisionModel`` of the scene's twin: when
            given, each keyframe and the straight moves between them must also be
            collision-free as the plan will use them.

    Returns:
        Eight keyframes; "look" is q_start with its TCP pose.

    Raises:
        PlanningError: no grasp fits the RG2, or every candidate has a keyframe out of
            reach or (with ``collisions``) in collision (a ``GraspRefusal`` naming it).
    """
    if isinstance(obj, str):
        obj = scene.get(obj)
    if on is _INFER:
        on = infer_support(scene, obj, goal_pose)
    q_look = np.asarray(station.cell.look_q if q_start is None else q_start, float)
    look = Keyframe(name="look", X_TG=tcp_pose(station, q_look, context=context), q=q_look)
    best = grasp_options(
        station,
        scene,
        obj,
        goal_pose,
        on=on,
        q_start=q_look,
        collisions=collisions,
        context=context,
        grasps=None if grasp is None else [grasp],
    )[0]
    return [look, *best.keyframes]
