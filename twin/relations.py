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

# Unit vectors of the directional relations, from the person's point of view.
DIRECTIONS = {
    "left_of": np.array([-1.0, 0.0]),
    "right_of": np.array([1.0, 0.0]),
    "in_front_of": np.array([0.0, -1.0]),
    "behind": np.array([0.0, 1.0]),
}
# Number of object arguments of each relation (None: two or more).
ARITY = {
    "left_of": 2,
    "right_of": 2,
    "in_front_of": 2,
    "behind": 2,
    "on": 2,
    "beside": 2,
    "near": 2,
    "far_from": 2,
    "between": 3,
    "together": None,
    "off": 2,
}
RELATION_WORDS = {
    "left_of": "to the left of",
    "right_of": "to the right of",
    "in_front_of": "in front of",
    "behind": "behind",
    "on": "on",
    "beside": "beside",
    "near": "near",
    "far_from": "far from",
    "between": "between",
    "together": "together with",
    "off": "off",
}


@dataclass(frozen=True)
class Relation:
    """A relation between objects, named as in docs/spec.md: ``Relation("on", ("eggplant", "plate"))``."""

    # SPEC relation name (left_of, right_of, in_front_of, behind, on, beside, near, far_from,
    # between, together).
    name: str
    # Object ids or labels; the first is the object placed, the rest the references.
    args: tuple[str, ...]

    def __post_init__(self) -> None:
        if self.name not in ARITY:
            raise ValueError(f"unknown relation '{self.name}'; known: {', '.join(ARITY)}")
        n = ARITY[self.name]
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
        return f"{self.args[0]} {RELATION_WORDS[self.name]} {self.args[1]}"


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
        return False, f"{a.id} cannot be {RELATION_WORDS[name]} itself"
    if name in DIRECTIONS:
        angle = _angle_to(a, b, DIRECTIONS[name])
        g = gap(a, b)
        if overlaps(a, b):
            return False, f"{a.id} at {_where(a)} overlaps {b.id}"
        if angle > DIRECTION_TOLERANCE_DEG:
            return False, (
                f"{a.id} at {_where(a)} is not {RELATION_WORDS[name]} {b.id} at {_where(b)}: "
                f"its direction from {b.id} is {angle:.0f} deg off (at most 45)"
            )
        if g > DIRECTIONAL_MAX_GAP:
            return False, f"{a.id} is {g:.2f} m from {b.id} (at most {DIRECTIONAL_MAX_GAP:.2f})"
        return True, f"{a.id} {RELATION_WORDS[name]} {b.id} (gap {g:.3f} m, {angle:.0f} deg off)"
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
    """SPEC 3D `on`: b carries things, a's centre over b, a rests on b at b's top, and for a
    container a's whole footprint inside b's."""
    if not b.is_stackable:
        return False, (
            f"{b.id} is not a support and has no flat top to stack on: nothing can be put on it"
        )
    if not point_in_polygon(np.array([a.pose.x, a.pose.y]), b.footprint()):
        return False, f"{a.id}'s centre {_where(a)} is not over {b.id} at {_where(b)}"
    if a.on != b.id:
        return False, f"{a.id} does not rest on {b.id}"
    if abs(a.z - b.top) > Z_TOLERANCE:
        return False, (
            f"{a.id}'s bottom is at {a.z:.3f} m, not on {b.id}'s top at {b.top:.3f} m "
            f"(within {Z_TOLERANCE * 1000:.0f} mm)"
        )
    if b.container and not footprint_inside(a, b):
        return False, f"{a.id} does not fit inside {b.id}'s rim: part of it is over the wall"
    return True, f"{a.id} {'in' if b.container else 'on'} {b.id}"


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
        if not state.workspace.contains(o):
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
            before = initial.get(o.id)
            moved = math.hypot(o.pose.x - before.pose.x, o.pose.y - before.pose.y)
            turned = abs(math.degrees(wrap_angle(o.pose.yaw - before.pose.yaw)))
            if moved > KEEP_POSITION_TOL or turned > KEEP_YAW_TOL_DEG:
                problems.append(f"{o.id} moved but the instruction does not concern it")
    return problems


def is_valid(initial: Scene, state: Scene, *, concerned: Iterable[str] | None = None) -> bool:
    """Whether a state is SPEC-valid (see ``validity_violations``)."""
    return not validity_violations(initial, state, concerned=concerned)
