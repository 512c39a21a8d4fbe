"""The spatial relations and state validity of docs/spec.md, exactly.

The planner uses them to choose placements, verification to check them, and the
benchmark to score. Each check returns a ``RelationCheck`` whose ``detail`` says, in
words a person (or an LLM asked to repair its answer) can act on, why it fails.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from twin.geometry import point_in_polygon, polygon_gap, wrap_angle
from twin.scene import Z_TOLERANCE, ObjectState, Scene, overlaps, rests_on

# SPEC thresholds, metres and degrees.
DIRECTION_TOLERANCE_DEG = 45.0
DIRECTIONAL_MAX_GAP = 0.15
BESIDE_MAX_GAP = 0.10
NEAR_MAX_GAP = 0.15
FAR_MIN_GAP = 0.20
BETWEEN_FRACTION = (0.2, 0.8)
BETWEEN_MAX_OFFSET = 0.10
TOGETHER_MAX_GAP = 0.06
KEEP_POSITION_TOL = 0.002
KEEP_YAW_TOL_DEG = 1.0


@dataclass(frozen=True)
class RelationKind:
    """One SPEC relation: its arguments, its words, and how a planner places it."""

    # SPEC name ("left_of").
    name: str
    # Number of object arguments (None: two or more).
    arity: int | None
    # The words between an object and its reference in messages ("to the left of").
    words: str
    # How a person usually says it: the phrasing a refusal suggests ("next to").
    said: str
    # How the offline planner searches a goal: "side" (on the relation's own side of the
    # reference, at a gap), "around" (any side, at a gap), "far" (the shortest move far
    # enough), "on" (over the support), "between" (along the segment), "together" (a
    # cluster round an anchor) or "off" (off what it rests on).
    strategy: str
    # The footprint gap of a placement without an experience, metres (None: no gap).
    canonical_gap: float | None = None
    # A gap copied from an experience is kept inside these bounds, metres.
    gap_bounds: tuple[float, float] | None = None
    # The unit vector of a directional relation, from the person's point of view.
    direction: tuple[float, float] | None = None


_SIDE_BOUNDS = (0.01, 0.10)
# The one relation table: every module reads a relation's arity, words, gaps and search
# strategy here.
RELATIONS: dict[str, RelationKind] = {
    k.name: k
    for k in (
        RelationKind("left_of", 2, "to the left of", "to the left of", "side", 0.04, _SIDE_BOUNDS, (-1.0, 0.0)),
        RelationKind("right_of", 2, "to the right of", "to the right of", "side", 0.04, _SIDE_BOUNDS, (1.0, 0.0)),
        RelationKind("in_front_of", 2, "in front of", "in front of", "side", 0.04, _SIDE_BOUNDS, (0.0, -1.0)),
        RelationKind("behind", 2, "behind", "behind", "side", 0.04, _SIDE_BOUNDS, (0.0, 1.0)),
        RelationKind("on", 2, "on", "on", "on"),
        RelationKind("beside", 2, "beside", "next to", "around", 0.03, (0.01, 0.07)),
        RelationKind("near", 2, "near", "near", "around", 0.04, _SIDE_BOUNDS),
        RelationKind("far_from", 2, "far from", "far from", "far", 0.25, (FAR_MIN_GAP + 0.03, 0.45)),
        RelationKind("between", 3, "between", "between", "between"),
        RelationKind("together", None, "together with", "together", "together", 0.02, (0.01, 0.04)),
        RelationKind("off", 2, "off", "off", "off"),
    )
}  # fmt: skip


# A two-object relation read with its objects swapped: left_of(a, b) is right_of(b, a); the
# relations that name no side read the same both ways. Its reference may move instead of
# its object (SPEC "Making room": both are named by the relation, neither is a bystander).
INVERSE: dict[str, str] = {
    "left_of": "right_of",
    "right_of": "left_of",
    "in_front_of": "behind",
    "behind": "in_front_of",
    "beside": "beside",
    "near": "near",
    "far_from": "far_from",
}


def direction_of(name: str) -> np.ndarray | None:
    """The unit vector of a directional relation (None for the others)."""
    d = RELATIONS[name].direction if name in RELATIONS else None
    return None if d is None else np.array(d)


@dataclass(frozen=True)
class Relation:
    """A relation between objects, named as in docs/spec.md: ``Relation("on", ("eggplant", "plate"))``."""

    # SPEC relation name (left_of, right_of, in_front_of, behind, on, beside, near, far_from,
    # between, together).
    name: str
    # Object ids or labels; the first is the object placed, the rest the references.
    args: tuple[str, ...]

    def __post_init__(self) -> None:
        if self.name not in RELATIONS:
            raise ValueError(f"unknown relation '{self.name}'; known: {', '.join(RELATIONS)}")
        n = RELATIONS[self.name].arity
        if (n is not None and len(self.args) != n) or (n is None and len(self.args) < 1):
            raise ValueError(f"relation '{self.name}' takes {n or 'one or more'} objects")
        object.__setattr__(self, "args", tuple(self.args))

    @staticmethod
    def from_list(item: Sequence[str]) -> Relation:
        """From the task-file form [name, a, b, ...]."""
        return Relation(str(item[0]), tuple(str(a) for a in item[1:]))

    def to_list(self) -> list[str]:
        return [self.name, *self.args]

    def __str__(self) -> str:
        if self.name == "between":
            return f"{self.args[0]} between {self.args[1]} and {self.args[2]}"
        if self.name == "together":
            return f"{' and '.join(self.args)} together"
        return f"{self.args[0]} {RELATIONS[self.name].words} {self.args[1]}"


@dataclass(frozen=True)
class RelationCheck:
    """The outcome of one relation on one state."""

    relation: Relation
    ok: bool
    # Why it fails (or what holds), in words.
    detail: str


def gap(a: ObjectState, b: ObjectState) -> float:
    """Shortest distance between two footprints, 0 where they touch or overlap."""
    return polygon_gap(a.footprint(), b.footprint())


def direction_deg(a: ObjectState, b: ObjectState) -> float:
    """Angle (deg, -180..180, from +x counter-clockwise) of the vector from b's centre to a's."""
    return math.degrees(math.atan2(a.pose.y - b.pose.y, a.pose.x - b.pose.x))


def _angle_to(a: ObjectState, b: ObjectState, unit: np.ndarray) -> float:
    v = np.array([a.pose.x - b.pose.x, a.pose.y - b.pose.y])
    n = float(np.linalg.norm(v))
    if n < 1e-9:
        return 180.0
    return math.degrees(math.acos(float(np.clip(np.dot(v / n, unit), -1.0, 1.0))))


def resolve(scene: Scene, name: str) -> list[ObjectState]:
    """The objects an argument means: the id, or every object with that label."""
    if scene.has(name):
        return [scene.get(name)]
    return [o for o in scene.objects if o.label == name]


def _where(o: ObjectState) -> str:
    return f"({o.pose.x:.2f}, {o.pose.y:.2f})"


def _check_pair(name: str, a: ObjectState, b: ObjectState) -> tuple[bool, str]:
    if a.id == b.id:
        return False, f"{a.id} cannot be {RELATIONS[name].words} itself"
    if direction_of(name) is not None:
        angle = _angle_to(a, b, direction_of(name))
        g = gap(a, b)
        if overlaps(a, b):
            return False, f"{a.id} at {_where(a)} overlaps {b.id}"
        if angle > DIRECTION_TOLERANCE_DEG:
            return False, (
                f"{a.id} at {_where(a)} is not {RELATIONS[name].words} {b.id} at {_where(b)}: "
                f"its direction from {b.id} is {angle:.0f} deg off (at most 45)"
            )
        if g > DIRECTIONAL_MAX_GAP:
            return False, f"{a.id} is {g:.2f} m from {b.id} (at most {DIRECTIONAL_MAX_GAP:.2f})"
        return True, f"{a.id} {RELATIONS[name].words} {b.id} (gap {g:.3f} m, {angle:.0f} deg off)"
    if name == "on":
        return _check_on(a, b)
    if name == "off":
        # "take a off b": a no longer rests on b, nor stands over its footprint.
        if a.on == b.id:
            return False, f"{a.id} still rests on {b.id}"
        if overlaps(a, b):
            return False, f"{a.id} at {_where(a)} is still over {b.id}"
        return True, f"{a.id} off {b.id}"
    if name in ("beside", "near", "far_from"):
        g = gap(a, b)
        if name == "far_from":
            ok = g >= FAR_MIN_GAP
            return ok, f"{a.id} is {g:.2f} m from {b.id} (needs at least {FAR_MIN_GAP:.2f})"
        if name == "near":
            ok = g <= NEAR_MAX_GAP
            return ok, f"{a.id} is {g:.2f} m from {b.id} (needs at most {NEAR_MAX_GAP:.2f})"
        if a.on == b.id or b.on == a.id:
            return False, f"{a.id} rests on {b.id}: beside means next to it, not on it"
        if overlaps(a, b):
            return False, f"{a.id} at {_where(a)} overlaps {b.id}"
        ok = g <= BESIDE_MAX_GAP
        return ok, f"{a.id} is {g:.2f} m from {b.id} (beside needs at most {BESIDE_MAX_GAP:.2f})"
    raise ValueError(name)


def _check_on(a: ObjectState, b: ObjectState) -> tuple[bool, str]:
    """SPEC 3D `on`: b carries things, a's centre over b, a rests on b at b's top; for a
    container, a's whole outline (its real shape) inside b's inner outline and a's bottom
    between b's floor and its rim."""
    if not b.is_stackable:
        return False, (
            f"{b.id} is not a support and has no flat top to stack on: nothing can be put on it"
        )
    if not point_in_polygon(np.array([a.pose.x, a.pose.y]), b.footprint()):
        return False, f"{a.id}'s centre {_where(a)} is not over {b.id} at {_where(b)}"
    if a.on != b.id:
        return False, f"{a.id} does not rest on {b.id}"
    if b.container:
        if not b.z + b.wall - Z_TOLERANCE <= a.z <= b.top + Z_TOLERANCE:
            return False, (
                f"{a.id}'s bottom is at {a.z:.3f} m, not inside {b.id} (its floor at "
                f"{b.floor:.3f} m, its rim at {b.top:.3f} m)"
            )
        if not fits_inside(a, b):
            return False, f"{a.id} does not fit inside {b.id}'s rim: part of it is over the wall"
        return True, f"{a.id} in {b.id}"
    if abs(a.z - b.top) > Z_TOLERANCE:
        return False, (
            f"{a.id}'s bottom is at {a.z:.3f} m, not on {b.id}'s top at {b.top:.3f} m "
            f"(within {Z_TOLERANCE * 1000:.0f} mm)"
        )
    return True, f"{a.id} on {b.id}"


# Points on a round outline (a circumscribed polygon, so that inside it means inside the
# curve too).
OUTLINE_POINTS = 64


def outline(obj: ObjectState, pose=None, *, shrink: float = 0.0) -> np.ndarray:
    """The object's outline in T (N x 2): its rectangle for a box, its ellipse (a
    circumscribed polygon) for a cylinder or ellipsoid; ``shrink`` metres in on every side."""
    pose = pose or obj.pose
    a, b = max(obj.length / 2 - shrink, 1e-6), max(obj.width / 2 - shrink, 1e-6)
    if obj.shape == "box":
        local = np.array([[a, b], [-a, b], [-a, -b], [a, -b]])
    else:
        t = np.linspace(0.0, 2 * math.pi, OUTLINE_POINTS, endpoint=False)
        grow = 1.0 / math.cos(math.pi / OUTLINE_POINTS)
        local = np.stack([grow * a * np.cos(t), grow * b * np.sin(t)], axis=1)
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return local @ np.array([[c, s], [-s, c]]) + [pose.x, pose.y]


def inside_inner(points: np.ndarray, container: ObjectState, *, tolerance: float = 1e-6) -> bool:
    """Whether points (N x 2, in T) lie inside a container's inner outline: its footprint
    shrunk by its `wall`, an ellipse for a cylinder (a bowl, a mug), a rectangle for a box."""
    c, s = math.cos(-container.pose.yaw), math.sin(-container.pose.yaw)
    d = np.asarray(points, float).reshape(-1, 2) - np.array([container.pose.x, container.pose.y])
    lx = c * d[:, 0] - s * d[:, 1]
    ly = s * d[:, 0] + c * d[:, 1]
    a = max(container.length / 2 - container.wall, 1e-6)
    b = max(container.width / 2 - container.wall, 1e-6)
    if container.shape == "box":
        return bool((np.abs(lx) <= a + tolerance).all() and (np.abs(ly) <= b + tolerance).all())
    return bool(((lx / (a + tolerance)) ** 2 + (ly / (b + tolerance)) ** 2 <= 1.0).all())


def fits_inside(a: ObjectState, container: ObjectState) -> bool:
    """SPEC: a's whole outline, by its real shape (circle in circle, ellipse in ellipse),
    inside the container's inner outline."""
    return inside_inner(outline(a), container)


def footprint_inside(a: ObjectState, b: ObjectState, *, tolerance: float = 1e-6) -> bool:
    """Whether a's whole footprint lies inside b's footprint rectangle."""
    c, s = math.cos(-b.pose.yaw), math.sin(-b.pose.yaw)
    d = a.footprint() - np.array([b.pose.x, b.pose.y])
    lx = c * d[:, 0] - s * d[:, 1]
    ly = s * d[:, 0] + c * d[:, 1]
    return bool(
        (np.abs(lx) <= b.length / 2 + tolerance).all()
        and (np.abs(ly) <= b.width / 2 + tolerance).all()
    )


def _check_between(a: ObjectState, b: ObjectState, c: ObjectState) -> tuple[bool, str]:
    p = np.array([a.pose.x, a.pose.y])
    pb, pc = np.array([b.pose.x, b.pose.y]), np.array([c.pose.x, c.pose.y])
    seg = pc - pb
    L2 = float(np.dot(seg, seg))
    if L2 < 1e-12:
        return False, f"{b.id} and {c.id} are at the same place"
    t = float(np.dot(p - pb, seg) / L2)
    off = float(np.linalg.norm(p - (pb + t * seg)))
    if overlaps(a, b) or overlaps(a, c):
        return False, f"{a.id} at {_where(a)} overlaps {b.id if overlaps(a, b) else c.id}"
    lo, hi = BETWEEN_FRACTION
    if not lo <= t <= hi:
        return False, f"{a.id} lies at fraction {t:.2f} along {b.id}-{c.id} (needs {lo}..{hi})"
    if off > BETWEEN_MAX_OFFSET:
        return False, f"{a.id} is {off:.2f} m off the line {b.id}-{c.id} (at most 0.10)"
    return True, f"{a.id} between {b.id} and {c.id} (fraction {t:.2f}, offset {off:.3f} m)"


def _check_together(objs: list[ObjectState]) -> tuple[bool, str]:
    if len(objs) < 2:
        return False, "together needs at least two objects"
    for a, b in itertools.combinations(objs, 2):
        if overlaps(a, b):
            return False, f"{a.id} overlaps {b.id}"
    # Union-find over pairs closer than the together gap.
    parent = {o.id: o.id for o in objs}

    def find(x: str) -> str:
        while parent[x] != x:
            x = parent[x]
        return x

    for a, b in itertools.combinations(objs, 2):
        if gap(a, b) <= TOGETHER_MAX_GAP:
            parent[find(a.id)] = find(b.id)
    groups = {find(o.id) for o in objs}
    if len(groups) > 1:
        return False, (
            f"{', '.join(o.id for o in objs)} are not all within {TOGETHER_MAX_GAP:.2f} m "
            f"of one another ({len(groups)} separate groups)"
        )
    return True, f"{', '.join(o.id for o in objs)} together"


def check(scene: Scene, relation: Relation) -> RelationCheck:
    """Whether a relation holds in a scene, with the reason.

    An argument that is a label shared by several objects means each of them: every
    combination must hold.
    """
    groups = [resolve(scene, a) for a in relation.args]
    for arg, g in zip(relation.args, groups, strict=True):
        if not g:
            return RelationCheck(relation, False, f"no object is called '{arg}'")
    if relation.name == "together":
        objs = list({o.id: o for g in groups for o in g}.values())
        ok, detail = _check_together(objs)
        return RelationCheck(relation, ok, detail)
    details = []
    # A label shared by several objects means each of them, but never one object in two
    # places: "the orange between the bowls" pairs bowl_1 with bowl_2, not with itself.
    combos = [c for c in itertools.product(*groups) if len({o.id for o in c}) == len(c)]
    if not combos:
        return RelationCheck(relation, False, f"{relation} names one object more than once")
    for combo in combos:
        if relation.name == "between":
            ok, detail = _check_between(*combo)
        else:
            ok, detail = _check_pair(relation.name, combo[0], combo[1])
        if not ok:
            return RelationCheck(relation, False, detail)
        details.append(detail)
    return RelationCheck(relation, True, "; ".join(details))


def holds(scene: Scene, relation: Relation) -> bool:
    """Whether a relation holds (see ``check``)."""
    return check(scene, relation).ok


def _kept_pose(o: ObjectState, before: ObjectState) -> bool:
    """Whether o stands where it stood (within the keep tolerances)."""
    moved = math.hypot(o.pose.x - before.pose.x, o.pose.y - before.pose.y)
    turned = abs(math.degrees(wrap_angle(o.pose.yaw - before.pose.yaw)))
    return moved <= KEEP_POSITION_TOL and turned <= KEEP_YAW_TOL_DEG


def validity_violations(
    initial: Scene, state: Scene, *, concerned: Iterable[str] | None = None
) -> list[str]:
    """SPEC validity of a state reached from ``initial``; an empty list when valid.

    Args:
        initial: The scene before the step.
        state: The scene after it.
        concerned: Ids the instruction concerns (they may move); None: any may move.
    """
    problems: list[str] = []
    if sorted(initial.ids) != sorted(state.ids) or len(set(state.ids)) != len(state.ids):
        added = set(state.ids) - set(initial.ids)
        dropped = set(initial.ids) - set(state.ids)
        problems.append(
            "objects changed: "
            + ", ".join(
                [f"added {i}" for i in sorted(added)] + [f"dropped {i}" for i in sorted(dropped)]
            )
        )
        return problems
    for o in state.objects:
        before = initial.get(o.id)
        if (o.label, o.shape, tuple(o.size)) != (before.label, before.shape, tuple(before.size)):
            problems.append(f"{o.id} changed its label, shape or size")
        # An object where it stood (within the keep tolerances: a thin card settling by
        # 40 um in the simulator) is judged as the table gave it, not for leaving.
        stayed = _kept_pose(o, before) and initial.workspace.contains(before)
        if not stayed and not state.workspace.contains(o):
            problems.append(f"{o.id} at {_where(o)} leaves the workspace")
        if o.on is not None and not state.has(o.on):
            problems.append(f"{o.id} rests on unknown object {o.on}")
        elif o.on is not None and not state.get(o.on).is_stackable:
            problems.append(f"{o.id} rests on {o.on}, which is not stackable")
    objs = state.objects
    for i, a in enumerate(objs):
        for b in objs[i + 1 :]:
            # 3D: footprints may overlap only along an `on` chain (a stack, a plate's load).
            if rests_on(state, a, b):
                continue
            if overlaps(a, b):
                problems.append(f"{a.id} at {_where(a)} overlaps {b.id} at {_where(b)}")
    if concerned is not None:
        concerned = set(concerned)
        for o in state.objects:
            if o.id in concerned:
                continue
            if not _kept_pose(o, initial.get(o.id)):
                problems.append(f"{o.id} moved but the instruction does not concern it")
    return problems


def is_valid(initial: Scene, state: Scene, *, concerned: Iterable[str] | None = None) -> bool:
    """Whether a state is SPEC-valid (see ``validity_violations``)."""
    return not validity_violations(initial, state, concerned=concerned)
