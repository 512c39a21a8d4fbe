"""Will a stack stand? Static rules first, then the stack itself in a Drake simulation.

A tower that would topple is refused before anything moves. ``stack_problems`` judges a
state with rules that need no physics, each worded so a planner can act on it:

- wide on narrow: an object resting on a non-support must not stick out of the top it
  stands on by more than ``MAX_OVERHANG_FRACTION`` of its own extent, along either axis
  of that top (a book on a can topples at the first nudge, even when centred);
- centre of mass: for every object that carries others, the combined centre of mass of
  everything above it lies inside its top, ``COM_MARGIN_FRACTION`` of the half-extent in
  from the edge;
- slenderness: a stack is at most ``MAX_ASPECT`` times as tall as its base is narrow.

``StabilityVerifier`` (the pipeline's ``Verifier`` protocol) adds the physics: the proposed
state's stacks (only the objects in them, on the table) are simulated in Drake with point
contact for ``SETTLE_S`` seconds, and every object must stay within ``SETTLE_TOLERANCE_M``
and ``SETTLE_TOLERANCE_DEG`` of its planned pose.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np

from twin.plan import Finding
from twin.result import CheckOutcome
from twin.scene import ObjectState, Scene
from twin.verification.stability_sim import (
    SETTLE_S,
    SETTLE_TOLERANCE_DEG,
    SETTLE_TOLERANCE_M,
    settle_stacks,
)

# An object on a non-support may overhang the top it stands on by this fraction of its own
# extent along that top's axes (0.2: a 10 cm block overhangs a 6 cm one by 2 cm a side).
MAX_OVERHANG_FRACTION = 0.2
# The centre of mass of what an object carries stays this fraction of its top's half
# extent inside the edge.
COM_MARGIN_FRACTION = 0.3
# A stack's height over the narrowest side of its base, at most.
MAX_ASPECT = 5.0
# An object this many times as tall as its narrower side is checked by the physics even
# on a plate or in a container.
TOP_HEAVY_ASPECT = 2.0


def _local_extents(obj: ObjectState, base: ObjectState) -> tuple[float, float, float, float]:
    """obj's footprint extent along base's x and y axes: (min_x, max_x, min_y, max_y)."""
    c, s = math.cos(-base.pose.yaw), math.sin(-base.pose.yaw)
    d = obj.footprint() - np.array([base.pose.x, base.pose.y])
    lx = c * d[:, 0] - s * d[:, 1]
    ly = s * d[:, 0] + c * d[:, 1]
    return float(lx.min()), float(lx.max()), float(ly.min()), float(ly.max())


def above(scene: Scene, obj_id: str) -> list[ObjectState]:
    """Everything resting on obj_id, directly or through others (cycle-safe)."""
    out: list[ObjectState] = []
    frontier, seen = [obj_id], {obj_id}
    while frontier:
        cur = frontier.pop()
        for o in scene.resting_on(cur):
            if o.id not in seen:
                seen.add(o.id)
                out.append(o)
                frontier.append(o.id)
    return out


def overhang_problem(obj: ObjectState, base: ObjectState) -> str | None:
    """Why obj cannot stand on base's top (wide on narrow), or None."""
    if base.support:
        return None  # plates, trays, bowls: the geometry check judges their size
    x0, x1, y0, y1 = _local_extents(obj, base)
    hx, hy = base.length / 2, base.width / 2
    over_x = max(x1 - hx, -hx - x0, 0.0)
    over_y = max(y1 - hy, -hy - y0, 0.0)
    if over_x > MAX_OVERHANG_FRACTION * (x1 - x0) or over_y > MAX_OVERHANG_FRACTION * (y1 - y0):
        return (
            f"{obj.id} ({obj.length * 100:.1f} x {obj.width * 100:.1f} cm) is too wide to stand "
            f"on {base.id} ({base.length * 100:.1f} x {base.width * 100:.1f} cm): it would "
            f"overhang by {max(over_x, over_y) * 100:.1f} cm and topple; put the wider one "
            "underneath"
        )
    return None


def centre_of_mass(objs: Sequence[ObjectState]) -> tuple[float, float]:
    """The combined centre of mass (x, y) of objects, each at its footprint centre."""
    masses = [o.estimated_mass() for o in objs]
    total = sum(masses)
    x = sum(m * o.pose.x for m, o in zip(masses, objs, strict=True)) / total
    y = sum(m * o.pose.y for m, o in zip(masses, objs, strict=True)) / total
    return x, y


def com_problem(scene: Scene, base: ObjectState) -> str | None:
    """Why the load on base's top would tip it (centre of mass near or past its edge)."""
    load = above(scene, base.id)
    if not load or base.support:
        return None
    x, y = centre_of_mass(load)
    c, s = math.cos(-base.pose.yaw), math.sin(-base.pose.yaw)
    dx, dy = x - base.pose.x, y - base.pose.y
    lx, ly = c * dx - s * dy, s * dx + c * dy
    keep = 1.0 - COM_MARGIN_FRACTION
    if abs(lx) > keep * base.length / 2 or abs(ly) > keep * base.width / 2:
        return (
            f"the centre of mass of {', '.join(o.id for o in load)} is "
            f"{math.hypot(lx, ly) * 100:.1f} cm off {base.id}'s centre, too near its edge: "
            f"the stack would topple; centre it over {base.id}"
        )
    return None


def stack_bottom(scene: Scene, obj: ObjectState) -> ObjectState:
    """The lowest object of obj's chain (obj itself when it stands on the table)."""
    chain = scene.chain_below(obj)
    return chain[-1] if chain else obj


def aspect_problem(scene: Scene, obj: ObjectState) -> str | None:
    """Why the stack under and including obj is too slender to stand, or None."""
    chain = scene.chain_below(obj)
    if not chain:
        return None
    # SPEC: an object standing in a container is held by its walls, as long as its centre
    # of mass is below the rim plus half its height; slenderness is for free stacks.
    for below in chain:
        if below.container and obj.z + obj.height / 2 <= below.top + obj.height / 2 + 1e-9:
            return None
    bottom = chain[-1]
    height = obj.z + obj.height - bottom.z
    # The narrowest part that is not a support (a plate under a tower is wide); a stack of
    # supports only ("stack the coasters") is judged on all of its parts.
    parts = [o for o in [obj, *chain] if not o.support] or [obj, *chain]
    narrow = min(min(o.length, o.width) for o in parts)
    if height > MAX_ASPECT * narrow:
        return (
            f"the stack from {bottom.id} up to {obj.id} would be {height * 100:.0f} cm tall on "
            f"a {narrow * 100:.0f} cm side (at most {MAX_ASPECT:.0f} times): too slender to "
            "stand; build a lower stack"
        )
    return None


def stack_problems(scene: Scene, *, ids: Iterable[str] | None = None) -> list[str]:
    """Static stability problems of the stacks that hold the given objects (all: None)."""
    wanted = set(scene.ids if ids is None else ids)
    # Judge every stack that a wanted object is part of (above it or below it).
    involved: set[str] = set()
    for oid in wanted:
        if not scene.has(oid):
            continue
        o = scene.get(oid)
        involved.add(oid)
        involved.update(b.id for b in scene.chain_below(o))
        involved.update(a.id for a in above(scene, oid))
    problems: list[str] = []
    for o in scene.objects:
        if o.id not in involved or o.on is None or not scene.has(o.on):
            continue
        base = scene.get(o.on)
        for why in (overhang_problem(o, base), com_problem(scene, base), aspect_problem(scene, o)):
            if why and why not in problems:
                problems.append(why)
    return problems


def in_stack(scene: Scene, obj: ObjectState) -> bool:
    """Whether obj rests on an object that is not a plain support (a plate, a tray, a
    container), directly or further down its chain."""
    cur = obj
    for below in scene.chain_below(obj):
        if not below.support and cur.on == below.id:
            return True
        cur = below
    return False


def top_heavy(obj: ObjectState) -> bool:
    """Whether an object stands on a small base for its height: an ellipsoid taller than
    its narrower side (it stands on its tip), or anything TOP_HEAVY_ASPECT times as tall."""
    narrow = min(obj.length, obj.width)
    if obj.shape == "ellipsoid":
        return obj.height > narrow
    return obj.height > TOP_HEAVY_ASPECT * narrow


def stacked_ids(scene: Scene, ids: Iterable[str] | None = None) -> list[str]:
    """The objects of every stack (see ``in_stack``; with what is under and on it) that
    holds one of ids (any: None). A pear in a bowl is no stack: it stands as on the table."""
    out: dict[str, None] = {}
    for oid in scene.ids if ids is None else ids:
        if not scene.has(oid):
            continue
        o = scene.get(oid)
        members = [o, *scene.chain_below(o), *above(scene, oid)]
        if any(in_stack(scene, m) for m in members):
            for m in members:
                out[m.id] = None
    return list(out)


class StabilityVerifier:
    """A ``Verifier``: the stacks a step builds stand, by rule and in a Drake simulation.

    Args:
        simulate: Whether to run the physics check after the static rules pass.
        settle_s: Seconds of simulated settling.
    """

    name = "stability"

    def __init__(self, *, simulate: bool = True, settle_s: float = SETTLE_S):
        self.simulate = simulate
        self.settle_s = settle_s

    def verify(self, *, before: Scene, after: Scene, proposal, parsed) -> tuple[CheckOutcome, ...]:
        del before, parsed
        moved = [p.id for p in proposal.placements if after.has(p.id)]
        members = stacked_ids(after, moved)
        # A tall object put on a plate or into a container (a pear on its tip) is judged by
        # the physics too: nothing but its own shape holds it up there.
        for oid in moved:
            o = after.get(oid)
            if o.on is not None and oid not in members and top_heavy(o):
                members += [oid, *(b.id for b in after.chain_below(o))]
        if not members:
            return ()
        problems = stack_problems(after, ids=moved)
        if problems:
            return (CheckOutcome("stability", False, "; ".join(problems[:2])),)
        if not self.simulate:
            return (CheckOutcome("stability", True, "the stacks stand (static rules)"),)
        settled = settle_stacks(after, members, seconds=self.settle_s)
        worst = settled.worst()
        if worst is not None:
            oid, d, turn = worst
            if d > SETTLE_TOLERANCE_M or turn > SETTLE_TOLERANCE_DEG:
                return (
                    CheckOutcome(
                        "stability",
                        False,
                        f"in simulation {oid} slides {d * 1000:.1f} mm and turns {turn:.1f} deg "
                        f"within {self.settle_s:.1f} s (at most "
                        f"{SETTLE_TOLERANCE_M * 1000:.0f} mm and {SETTLE_TOLERANCE_DEG:.0f} deg): "
                        "it would not stand there",
                        finding=Finding(
                            object_id=oid,
                            reason="slides",
                            numbers=(("slide_m", d), ("turn_deg", turn)),
                        ),
                    ),
                )
        d, turn = (worst[1], worst[2]) if worst else (0.0, 0.0)
        return (
            CheckOutcome(
                "stability",
                True,
                f"{len(members)} stacked object(s) stand in simulation (at most {d * 1000:.1f} "
                f"mm, {turn:.1f} deg in {self.settle_s:.1f} s)",
            ),
        )
