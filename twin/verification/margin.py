"""The clause's relations must survive the cell's measured position error.

``benchmarks/robustness.py`` measures how far moved objects end from where the twin
planned them when the twin's picture of the cell is off by the issue's error budget
(perception 3 mm / 3 deg and 3 mm in size, hand-eye 2 mm / 0.3 deg): the 95th
percentile is ``verification.position_error_m`` in models/cell.yaml. A planar relation
(left of, beside, far from, between, ...) that holds in the twin only by less than that
may not hold on the cell: the check shifts each object the step moved (with what rests
on it) by the error in eight directions and asks every such relation again. Relations
of support (on, in, off) are left to the stability check's own margin (the centre of
mass well inside what carries it) and the geometry check.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from twin.relations import Relation, holds
from twin.result import CheckOutcome
from twin.scene import Pose2, Scene

# Relations the check asks again (support relations are judged elsewhere).
PLANAR = frozenset(
    {
        "left_of",
        "right_of",
        "in_front_of",
        "behind",
        "beside",
        "near",
        "far_from",
        "between",
        "together",
    }
)
# Directions of the shift.
DIRECTIONS = 8


def _shifted(scene: Scene, object_id: str, dx: float, dy: float) -> Scene:
    ids, todo = [], [object_id]
    while todo:
        cur = todo.pop()
        ids.append(cur)
        todo.extend(o.id for o in scene.resting_on(cur) if o.id not in ids)
    moved = []
    for oid in ids:
        o = scene.get(oid)
        moved.append(o.moved(Pose2(o.pose.x + dx, o.pose.y + dy, o.pose.yaw), on=o.on, z=o.z))
    return scene.replaced(*moved)


def margin_check(
    before: Scene, after: Scene, relations: Sequence[Relation], *, error_m: float
) -> CheckOutcome | None:
    """The planar relations of a step under a shift of error_m of each moved object;
    None when there is nothing to check (no margin, no planar relation, nothing moved)."""
    planar = [r for r in relations if r.name in PLANAR]
    if error_m <= 0 or not planar:
        return None
    moved = []
    for o in after.objects:
        if not before.has(o.id):
            continue
        b = before.get(o.id).pose
        if math.hypot(o.pose.x - b.x, o.pose.y - b.y) > 1e-6 or abs(o.pose.yaw - b.yaw) > 1e-6:
            moved.append(o.id)
    if not moved:
        return None
    for oid in moved:
        for k in range(DIRECTIONS):
            a = 2 * math.pi * k / DIRECTIONS
            shifted = _shifted(after, oid, error_m * math.cos(a), error_m * math.sin(a))
            for r in planar:
                if not holds(shifted, r):
                    return CheckOutcome(
                        "margin",
                        False,
                        f"{r} holds by less than the cell's position error "
                        f"({error_m * 1000:.0f} mm): {oid} {error_m * 1000:.0f} mm "
                        f"{_direction(a)} breaks it; place it farther inside the relation",
                    )
    return CheckOutcome(
        "margin",
        True,
        f"the relations hold with each moved object {error_m * 1000:.0f} mm off in any direction",
    )


def holds_with_margin(
    before: Scene, after: Scene, relations: Sequence[Relation], *, error_m: float
) -> bool:
    """Whether every relation holds in ``after`` and still does with each moved object
    ``error_m`` off (what a planner's candidate must meet to pass the margin check)."""
    if not all(holds(after, r) for r in relations):
        return False
    margin = margin_check(before, after, relations, error_m=error_m)
    return margin is None or margin.ok


def _direction(a: float) -> str:
    names = (
        "right",
        "back-right",
        "back",
        "back-left",
        "left",
        "front-left",
        "front",
        "front-right",
    )
    return "to the " + names[round(a / (2 * math.pi / DIRECTIONS)) % DIRECTIONS]
