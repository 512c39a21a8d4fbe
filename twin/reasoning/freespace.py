"""Free-pose search on the tabletop: where an object can go without breaking SPEC validity.

The offline planner computes ideal poses for a relation (copied from an experience, or the
relation's canonical one) and asks ``search`` for the best pose that is free (inside the
workspace, clear of what it does not rest on) and passes the caller's test (the relation
holds). Candidates are the ideal poses, the object's own pose and a grid over the
workspace in a few yaws; every one gets a cost, computed for all of them at once on the
footprint rectangles (the same rectangles the SPEC and the verifier's clearance judge):

- the distance from the ideal pose and the motion from where the object stands;
- clearance under ``PREFERRED_CLEARANCE`` to the nearest neighbour, and room for the
  RG2's open fingers on both sides of the closing axis (``finger_rects``);
- naturalness: turning it, a yaw not aligned with the reference, hugging a workspace edge,
  a footprint that hangs over the rim of its support;
- the relation only without its safety margins (``prefer``).

The cheapest candidate that ``accept`` takes wins (branch and bound on the vectorised
costs, so a 15-object table costs a few milliseconds). ``rank`` also lets some objects be
in the way, each counted as a blocker: the making-room step uses it to find the fewest
bystanders to move aside.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from twin.footprints import (  # noqa: F401  (the search's public names)
    FINGER_MARGIN,
    FINGER_OFFSET,
    MAX_RELEASE_DROP_M,
    PREFERRED_CLEARANCE,
    RELEASE_OFFSET,
    _turn,
    centre_on,
    closing_along_y,
    finger_rects,
    fits_on,
    grasp_axes,
    graspable,
    gripper,
    housing_rect,
    release_drop,
    rim_depth,
    rim_grasp_rects,
    rim_graspable,
    wholly_on,
    yaw_options,
)
from twin.geometry import (  # noqa: F401  (rect_gaps: the search's public names)
    box_gaps,
    in_convex,
    polygon_gap,
    rect_gaps,
    rectangles,
)
from twin.scene import ObjectState, Pose2, Scene, overlaps

# Grid pitch of the candidate search, metres.
GRID_STEP = 0.01
# Least clearance ever proposed (the twin verifier's geometry check wants 5 mm).
MIN_CLEARANCE = 0.006
# A candidate this close to a rejected pose of the same object is not proposed again.
EXCLUDE_RADIUS = 0.03
# Exact accept() tests per search at most (the costs bound the search long before).
MAX_TESTS = 3000


@dataclass(frozen=True)
class Ranking:
    """Weights of the placement cost, in metres of motion per unit."""

    # Per metre from the ideal pose.
    ideal: float = 1.0
    # Per metre from the object's current pose (least motion).
    motion: float = 0.3
    # Per metre of clearance short of PREFERRED_CLEARANCE.
    clearance: float = 4.0
    # When a neighbour stands where the open fingers go at the goal.
    fingers: float = 0.3
    # Per metre closer than WALL_MARGIN to a workspace edge.
    wall: float = 1.5
    # Per quarter turn of yaw from the ideal one (the current yaw, unless turned on purpose).
    turn: float = 0.03
    # Per 45 deg of misalignment with the reference's axes.
    align: float = 0.01
    # When the relation holds only without its safety margins.
    margin: float = 0.05
    # On a support, when the footprint is not wholly on it.
    overhang: float = 0.15
    # Per bystander in the way (``rank`` with movable objects).
    blocker: float = 1.0


# How far from a workspace edge a spot stops being "against the wall", metres.
WALL_MARGIN = 0.03
DEFAULT_RANKING = Ranking()


def half_extent(obj: ObjectState, unit: Sequence[float], *, yaw: float | None = None) -> float:
    """Half the footprint's extent along a unit direction of the table."""
    yaw = obj.pose.yaw if yaw is None else yaw
    c, s = math.cos(yaw), math.sin(yaw)
    ux, uy = unit
    return abs(ux * c + uy * s) * obj.length / 2 + abs(-ux * s + uy * c) * obj.width / 2


def at(obj: ObjectState, x: float, y: float, yaw: float | None = None) -> ObjectState:
    """The object moved to (x, y), yaw kept unless given; it then stands on the table."""
    return obj.moved(Pose2(x, y, obj.pose.yaw if yaw is None else yaw), on=None)


def pose_at_gap(
    target: ObjectState,
    reference: ObjectState,
    *,
    angle: float,
    gap: float,
    yaw: float | None = None,
) -> Pose2:
    """The pose on the ray from reference's centre at ``angle`` (rad) leaving ``gap`` between
    the two footprints (bisection on the exact polygon gap)."""
    yaw = target.pose.yaw if yaw is None else yaw
    u = (math.cos(angle), math.sin(angle))
    cx, cy = reference.pose.x, reference.pose.y
    lo = 0.0
    hi = half_extent(target, u, yaw=yaw) + math.hypot(reference.length, reference.width) + gap
    ref_fp = reference.footprint()
    for _ in range(40):
        mid = (lo + hi) / 2
        fp = at(target, cx + u[0] * mid, cy + u[1] * mid, yaw).footprint()
        if polygon_gap(fp, ref_fp) < gap:
            lo = mid
        else:
            hi = mid
    return Pose2(cx + u[0] * hi, cy + u[1] * hi, yaw)


# --- the free-space test of one pose (kept for callers that test a single pose) -------------


@dataclass(frozen=True)
class _Obstacle:
    obj: ObjectState
    radius: float


class FreeSpace:
    """Fast free-pose tests of one object against a fixed rest of the scene."""

    def __init__(self, scene: Scene, moving_id: str) -> None:
        self.scene = scene
        self.moving = scene.get(moving_id)
        self.others = [
            _Obstacle(o, math.hypot(o.length, o.width) / 2)
            for o in scene.objects
            if o.id != moving_id
        ]
        self.half_x = scene.workspace.size_x / 2
        self.half_y = scene.workspace.size_y / 2

    def inside(self, obj: ObjectState) -> bool:
        """Footprint inside the workspace (no tolerance: the SPEC's 5 mm stays a margin)."""
        fp = obj.footprint()
        return bool(
            (np.abs(fp[:, 0]) <= self.half_x).all() and (np.abs(fp[:, 1]) <= self.half_y).all()
        )

    def free(self, obj: ObjectState, *, margin: float = MIN_CLEARANCE) -> bool:
        """Inside, and no overlap (nor a gap under ``margin``) with what it does not rest on."""
        if not self.inside(obj):
            return False
        r = math.hypot(obj.length, obj.width) / 2
        for ob in self.others:
            o = ob.obj
            if o.id == obj.on or o.on == obj.id:
                continue
            d = math.hypot(o.pose.x - obj.pose.x, o.pose.y - obj.pose.y)
            if d > r + ob.radius + margin:
                continue
            if margin > 0.0:
                if polygon_gap(obj.footprint(), o.footprint()) < margin:
                    return False
            elif overlaps(obj, o):
                return False
        return True


# --- the ranked search ------------------------------------------------------------------------


@dataclass(frozen=True)
class Candidate:
    """A ranked free pose of the moving object."""

    # The object at the pose (with its support).
    obj: ObjectState
    # Its cost (metres of motion equivalent; lower is better).
    cost: float
    # Movable objects in the way of its footprint or of the open fingers there.
    blockers: tuple[str, ...] = ()
    # Least clearance to a neighbour, metres (inf when none is near).
    clearance: float = math.inf


@dataclass
class _Batch:
    """Candidate centres of one yaw with their vectorised costs."""

    yaw: float
    x: np.ndarray
    y: np.ndarray
    cost: np.ndarray
    clear: np.ndarray
    blockers: list[tuple[str, ...]] = field(default_factory=list)


def _obstacles(
    scene: Scene, moving: ObjectState, on: str | None, extra: Sequence[ObjectState]
) -> list[tuple[str, np.ndarray, float, np.ndarray]]:
    """(id, footprint, bounding radius, centre) of everything the moving object must clear."""
    below = {on} if on else set()
    if on and scene.has(on):
        below |= {o.id for o in scene.chain_below(scene.get(on))}
    riders = {o.id for o in scene.objects if o.on == moving.id}
    out = []
    for o in [*scene.objects, *extra]:
        if o.id == moving.id or o.id in below or o.id in riders:
            continue
        out.append(
            (o.id, o.footprint(), math.hypot(o.length, o.width) / 2, np.array([o.pose.x, o.pose.y]))
        )
    return out


def rank(scene: Scene, moving_id: str, **kw) -> list[Candidate]:
    """The cheapest free poses of an object that ``accept`` takes, best first.

    The object's own yaw, a quarter turn and the table's axes are searched first; the
    diagonals only when nothing fits that way (see ``_rank`` for the arguments).
    """
    ideals = kw.get("ideals") or ()
    if not ideals:
        return []
    every = yaw_options(ideals[0].yaw)
    square = [a for a in every if min(_turn(a, ideals[0].yaw), _turn(a, 0.0)) < 1e-6]
    square += [a for a in every if a not in square and _turn(a, ideals[0].yaw) > 1.5]
    found = _rank(scene, moving_id, yaws=square, **kw)
    rest = [a for a in every if a not in square]
    if found or not rest:
        return found
    return _rank(scene, moving_id, yaws=every, **kw)


def _rank(
    scene: Scene,
    moving_id: str,
    *,
    yaws: Sequence[float],
    ideals: Sequence[Pose2],
    accept: Callable[[ObjectState], bool],
    prefer: Callable[[ObjectState], bool] | None = None,
    on: str | None = None,
    excluded: Iterable[Pose2] = (),
    region: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None,
    max_distance: float | None = None,
    min_clearance: float = MIN_CLEARANCE,
    ranking: Ranking = DEFAULT_RANKING,
    movable: Iterable[str] = (),
    extra_obstacles: Sequence[ObjectState] = (),
    keep_out: Sequence[np.ndarray] = (),
    align_yaw: float | None = None,
    limit: int = 1,
    grid_step: float = GRID_STEP,
    bias: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None,
) -> list[Candidate]:
    """The cheapest free poses of an object that ``accept`` takes, best first.

    Args:
        scene: The scene; every object but ``moving_id`` stays where it is.
        yaws: The yaws searched.
        moving_id: The object to place.
        ideals: Poses the relation wants, best first; the cost counts the distance from the
            first. They are candidates themselves, as is the object's current pose.
        accept: The caller's test of the object at a candidate pose (e.g. a relation holds).
        prefer: A stricter test (e.g. the relation with a margin); failing it costs
            ``ranking.margin``.
        on: The support it is put on (None: the table).
        excluded: Poses rejected before; candidates within EXCLUDE_RADIUS are skipped.
        region: A vectorised filter of candidate centres: arrays x, y -> bool array; it
            must keep every centre where ``accept`` could hold (a necessary condition).
        max_distance: Grid candidates farther than this from the first ideal are not tried.
        min_clearance: The least gap kept to objects it does not rest on.
        ranking: The cost's weights.
        movable: Ids that may be in the way; each one in the way costs ``ranking.blocker``
            and is listed in the candidate's ``blockers``.
        extra_obstacles: More footprints to keep clear of (e.g. where another object will
            stand); their ids may repeat scene ids.
        keep_out: Polygons (k x 2) the footprint must not touch (e.g. the fingers' sweep of
            another pick).
        align_yaw: A yaw whose axes are natural (the reference's); None: the table's.
        limit: How many candidates to return.
        grid_step: The grid's pitch, metres (finer for a tight fit in a small container).
        bias: A vectorised extra cost of candidate centres: arrays x, y -> costs (e.g. how
            far off a relation's axis a spot lies).

    Returns:
        Up to ``limit`` candidates, cheapest first (empty when nothing fits).
    """
    if not ideals:
        return []
    obj = scene.get(moving_id)
    first = ideals[0]
    movable = set(movable) - {moving_id}
    hx, hy = scene.workspace.size_x / 2, scene.workspace.size_y / 2
    obstacles = _obstacles(scene, obj, on, extra_obstacles)
    support_fp = scene.get(on).footprint() if on and scene.has(on) else None
    excluded = np.array([(p.x, p.y) for p in excluded], float).reshape(-1, 2)
    align = first.yaw if align_yaw is None else align_yaw
    xs = np.arange(-hx, hx + 1e-9, grid_step)
    ys = np.arange(-hy, hy + 1e-9, grid_step)
    if max_distance is not None:
        # Grid points farther than max_distance from the first ideal are never tried.
        xs = xs[np.abs(xs - first.x) <= max_distance + 1e-9]
        ys = ys[np.abs(ys - first.y) <= max_distance + 1e-9]
    gx, gy = (a.ravel() for a in np.meshgrid(xs, ys))
    batches: list[_Batch] = []
    specials = [(p.x, p.y, p.yaw) for p in ideals] + [(obj.pose.x, obj.pose.y, obj.pose.yaw)]
    for yaw in yaws:
        sx = np.array([p[0] for p in specials if abs(math.sin(p[2] - yaw)) < 1e-6], float)
        sy = np.array([p[1] for p in specials if abs(math.sin(p[2] - yaw)) < 1e-6], float)
        x, y = np.concatenate([sx, gx]), np.concatenate([sy, gy])
        grid_part = np.arange(len(x)) >= len(sx)
        c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
        ex = c * obj.length / 2 + s * obj.width / 2
        ey = s * obj.length / 2 + c * obj.width / 2
        keep = (np.abs(x) + ex <= hx) & (np.abs(y) + ey <= hy)
        d_first = np.hypot(x - first.x, y - first.y)
        if max_distance is not None:
            keep &= ~grid_part | (d_first <= max_distance)
        if region is not None:
            keep &= region(x, y)
        if len(excluded):
            d_ex = np.hypot(x[:, None] - excluded[:, 0], y[:, None] - excluded[:, 1])
            keep &= (d_ex >= EXCLUDE_RADIUS).all(axis=1)
        x, y, d_first = x[keep], y[keep], d_first[keep]
        if len(x) == 0:
            continue
        axis, d = _finger_axis(obj, yaw)
        # The two pads' centres; each pad a rectangle turned to the closing axis.
        pads = [(x + sgn * d * math.cos(axis), y + sgn * d * math.sin(axis)) for sgn in (1.0, -1.0)]
        pad_size = (
            gripper().finger_thickness_m + 2 * FINGER_MARGIN,
            gripper().finger_width_m + 2 * FINGER_MARGIN,
        )
        ok = np.ones(len(x), bool)
        clear = np.full(len(x), np.inf)
        finger_hit = np.zeros(len(x), bool)
        blocked_by: list[list[str]] = [[] for _ in range(len(x))]
        r_obj = math.hypot(obj.length, obj.width) / 2
        reach = (
            r_obj
            + FINGER_OFFSET
            + gripper().finger_thickness_m
            + gripper().finger_width_m
            + PREFERRED_CLEARANCE
        )
        for oid, fp, radius, centre in obstacles:
            near = np.hypot(x - centre[0], y - centre[1]) <= radius + reach
            if not near.any():
                continue
            idx = np.nonzero(near)[0]
            g = box_gaps(x[idx], y[idx], obj.length, obj.width, yaw, fp)
            hit_f = np.zeros(len(idx), bool)
            for px, py in pads:
                hit_f |= box_gaps(px[idx], py[idx], *pad_size, axis, fp) <= 0.0
            if oid in movable:
                in_way = (g < min_clearance) | hit_f
                for j in idx[in_way]:
                    blocked_by[j].append(oid)
                g = np.where(in_way, np.inf, g)
                hit_f = np.zeros(len(idx), bool)
            else:
                ok[idx] &= g >= min_clearance
            clear[idx] = np.minimum(clear[idx], g)
            finger_hit[idx] |= hit_f
        for poly in keep_out:
            centre = poly.mean(axis=0)
            radius = float(np.max(np.hypot(*(poly - centre).T)))
            near = np.hypot(x - centre[0], y - centre[1]) <= radius + r_obj + min_clearance
            if near.any():
                idx = np.nonzero(near)[0]
                ok[idx] &= (
                    box_gaps(x[idx], y[idx], obj.length, obj.width, yaw, poly) >= min_clearance
                )
        edge = np.minimum(hx - (np.abs(x) + ex), hy - (np.abs(y) + ey))
        cost = ranking.ideal * d_first
        cost = cost + ranking.motion * np.hypot(x - obj.pose.x, y - obj.pose.y)
        cost = cost + ranking.clearance * np.clip(PREFERRED_CLEARANCE - clear, 0.0, None)
        cost = cost + ranking.fingers * finger_hit
        cost = cost + ranking.wall * np.clip(WALL_MARGIN - edge, 0.0, None)
        cost = cost + ranking.turn * _turn(yaw, first.yaw) / (math.pi / 2)
        misalign = min(_turn(yaw, align), _turn(yaw, align + math.pi / 2))
        cost = cost + ranking.align * misalign / (math.pi / 4)
        if bias is not None:
            cost = cost + bias(x, y)
        n_block = np.array([len(b) for b in blocked_by])
        cost = cost + ranking.blocker * n_block
        if support_fp is not None:
            whole = in_convex(rectangles(x, y, obj.length, obj.width, yaw), support_fp).all(axis=1)
            cost = cost + ranking.overhang * ~whole
        sel = np.nonzero(ok)[0]
        batches.append(
            _Batch(
                yaw,
                x[sel],
                y[sel],
                cost[sel],
                clear[sel],
                [tuple(blocked_by[i]) for i in sel],
            )
        )
    if not batches:
        return []
    cost = np.concatenate([b.cost for b in batches])
    which = np.concatenate([np.full(len(b.cost), i) for i, b in enumerate(batches)])
    local = np.concatenate([np.arange(len(b.cost)) for b in batches])
    order = np.argsort(cost, kind="stable")
    found: list[Candidate] = []
    seen: set[tuple[int, int, int]] = set()
    tests = 0
    for k in order:
        base = float(cost[k])
        if len(found) >= limit and base >= found[limit - 1].cost:
            break
        if tests >= MAX_TESTS:
            break
        b = batches[int(which[k])]
        i = int(local[k])
        cell = (round(float(b.x[i]) / 1e-4), round(float(b.y[i]) / 1e-4), int(which[k]))
        if cell in seen:
            continue
        seen.add(cell)
        cand = obj.moved(Pose2(float(b.x[i]), float(b.y[i]), b.yaw), on=on)
        tests += 1
        if not accept(cand):
            continue
        total = base + (0.0 if prefer is None or prefer(cand) else ranking.margin)
        found.append(Candidate(cand, total, b.blockers[i], float(b.clear[i])))
        found.sort(key=lambda c: c.cost)
    return found[:limit]


def _finger_axis(obj: ObjectState, yaw: float) -> tuple[float, float]:
    """The closing axis's angle in T at this yaw and the pads' centre distance from the object."""
    along_y = closing_along_y(obj)
    half = (obj.width if along_y else obj.length) / 2
    return yaw + (
        math.pi / 2 if along_y else 0.0
    ), half + FINGER_OFFSET + gripper().finger_thickness_m / 2


def search(
    scene: Scene,
    moving_id: str,
    *,
    ideals: Sequence[Pose2],
    accept: Callable[[ObjectState], bool],
    prefer: Callable[[ObjectState], bool] | None = None,
    on: str | None = None,
    excluded: Iterable[Pose2] = (),
    region: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None,
    max_distance: float | None = None,
    min_clearance: float = MIN_CLEARANCE,
    ranking: Ranking = DEFAULT_RANKING,
    extra_obstacles: Sequence[ObjectState] = (),
    keep_out: Sequence[np.ndarray] = (),
    align_yaw: float | None = None,
    grid_step: float = GRID_STEP,
    bias: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None,
) -> ObjectState | None:
    """The best free pose of an object that ``accept`` takes (see ``rank``), or None."""
    found = rank(
        scene,
        moving_id,
        ideals=ideals,
        accept=accept,
        prefer=prefer,
        on=on,
        excluded=excluded,
        region=region,
        max_distance=max_distance,
        min_clearance=min_clearance,
        ranking=ranking,
        extra_obstacles=extra_obstacles,
        keep_out=keep_out,
        align_yaw=align_yaw,
        grid_step=grid_step,
        bias=bias,
    )
    return found[0].obj if found else None
