"""Making room on a crowded table: the fewest bystanders to move aside, and where to.

Two things block a step on a crowded table (SPEC "Making room"):

- the goal is taken: every pose where the relation holds overlaps a bystander (a cup
  stands on the saucer the pear should go on);
- the object is boxed in: a neighbour stands where the RG2's open fingers go down beside
  it (``freespace.finger_rects`` at its pose, for neighbours taller than the fingertips).

``room_for_goal`` ranks the goal poses again letting the movable bystanders be in the way
(``freespace.rank`` counts each as a blocker, so the fewest come first) and
``clear_pick`` takes the objects in the fingers' way. Each blocker then goes to the
nearest free spot that keeps the state valid and stays out of the way: clear of the
object's pick and goal footprints and of the fingers' room at both, and with its own pick
free. The objects an instruction concerns, its references, the objects its earlier steps
placed, objects that carry others and objects the RG2 cannot hold are never moved aside. Where no blocker set can be cleared the
result says what is in the way.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from twin.footprints import (
    finger_blockers,
)
from twin.plan import MovedAside, StepRequest
from twin.reasoning import freespace
from twin.relations import resolve
from twin.scene import ObjectState, Scene

# Clearance a moved-aside object keeps to its neighbours when the table allows it.
ASIDE_CLEARANCE = 0.02
# How far a moved-aside object keeps from the fingers' pads at the step's pick and goal,
# per earlier rejected round (the gripper's housing and a tall neighbour need more).
KEEP_OUT_MARGINS = (0.015, 0.035, 0.06)
# Goal candidates tried, cheapest first, before making room is given up.
GOAL_CANDIDATES = 8
# Spots farther than this from where a moved-aside object stood are not considered.
ASIDE_MAX_DISTANCE = 0.50
# A moved-aside object goes to the nearest spot: the cost is mostly its motion.
ASIDE_RANKING = freespace.Ranking(ideal=1.0, motion=0.0, wall=0.5, turn=0.05)


@dataclass(frozen=True)
class RoomMade:
    """Bystanders moved aside, in order, and the scene after their moves."""

    moves: tuple[MovedAside, ...]
    scene: Scene


@dataclass(frozen=True)
class NoRoom:
    """Making room is impossible (or forbidden): the reason, naming what is in the way."""

    reason: str
    # The objects in the way.
    blockers: tuple[str, ...] = ()


def fixed_ids(request: StepRequest) -> set[str]:
    """Objects a step must never move aside: the user's request names or placed them.

    The clause's own objects, its references, and what earlier steps of the same
    instruction placed (moving those would undo what the user asked a moment ago).
    """
    scene = request.scene
    fixed = set(request.parsed.moved) | {i for i in request.placed_earlier if scene.has(i)}
    for r in request.parsed.relations:
        for a in r.args:
            fixed |= {o.id for o in resolve(scene, a)}
    return fixed


def movable(scene: Scene, *, fixed: Iterable[str]) -> set[str]:
    """Bystanders that may be moved aside: not fixed, graspable, carrying nothing."""
    fixed = set(fixed)
    carriers = {o.on for o in scene.objects if o.on}
    return {
        o.id
        for o in scene.objects
        if o.id not in fixed and o.id not in carriers and freespace.graspable(o)
    }


def _why_not(scene: Scene, oid: str, fixed: set[str], earlier: Iterable[str] = ()) -> str:
    o = scene.get(oid)
    if oid in set(earlier):
        return f"{oid} was placed by an earlier step of this instruction and stays"
    if oid in fixed:
        return f"{oid} is part of the instruction"
    riders = [r.id for r in scene.objects if r.on == oid]
    if riders:
        return f"{oid} carries {', '.join(riders)}"
    if not freespace.graspable(o):
        return f"{oid} is too wide for the RG2"
    return f"no free spot out of the way for {oid}"


def relocate(
    scene: Scene,
    oid: str,
    *,
    why: str,
    avoid: Sequence[ObjectState] = (),
    keep_out: Sequence[np.ndarray] = (),
) -> MovedAside | None:
    """The nearest valid spot for a bystander, out of the way, or None.

    Args:
        scene: The scene as it is when the bystander moves.
        oid: The bystander.
        why: The reason reported with the move.
        avoid: Footprints it must also clear (where the step's objects will stand).
        keep_out: Polygons it must not touch (the fingers' room of the step's picks).
    """
    obj = scene.get(oid)
    if finger_blockers(scene, obj):
        return None  # boxed in itself: moving it would need yet another move
    # Out of the way means clear of the fingers' room too: a spot is accepted only where
    # its own footprint stays off the keep-out polygons (``rank`` enforces it).
    for clearance in (ASIDE_CLEARANCE, freespace.MIN_CLEARANCE):
        spot = freespace.rank(
            scene,
            oid,
            ideals=[obj.pose],
            accept=lambda cand: not _finger_room_taken(scene, cand),
            min_clearance=clearance,
            ranking=ASIDE_RANKING,
            extra_obstacles=avoid,
            keep_out=keep_out,
            excluded=[obj.pose],
            max_distance=ASIDE_MAX_DISTANCE,
        )
        if spot:
            return MovedAside(id=oid, pose=spot[0].obj.pose, on=None, why=why)
    return None


def _finger_room_taken(scene: Scene, cand: ObjectState) -> bool:
    # The spot must leave the fingers room to set it down (and pick it up again).
    return bool(finger_blockers(scene, scene.get(cand.id), cand.pose, on=cand.on))


def _ghost(obj: ObjectState, tag: str) -> ObjectState:
    # A stand-in footprint for the search's obstacles (a scene id must stay unique).
    return replace(obj, id=f"{obj.id}__{tag}", on=None, z=0.0)


def _clear(
    scene: Scene,
    blockers: Sequence[str],
    *,
    target: ObjectState,
    goal: ObjectState | None,
    why: dict[str, str],
    protect: Sequence[ObjectState] = (),
    keep_out_margin: float = KEEP_OUT_MARGINS[0],
) -> RoomMade | None:
    """Move each blocker aside in turn; None when one of them has no spot."""
    avoid = [_ghost(o, "stays") for o in protect]
    keep_out = [*freespace.finger_rects(target, margin=keep_out_margin)]
    keep_out.append(freespace.housing_rect(target, margin=keep_out_margin))
    if goal is not None:
        avoid.append(_ghost(goal, "goal"))
        keep_out += [*freespace.finger_rects(goal, margin=keep_out_margin)]
        keep_out.append(freespace.housing_rect(goal, margin=keep_out_margin))
    moves = []
    current = scene
    for oid in blockers:
        move = relocate(current, oid, why=why[oid], avoid=avoid, keep_out=keep_out)
        if move is None:
            return None
        moves.append(move)
        current = current.replaced(current.get(oid).moved(move.pose, on=None))
    return RoomMade(tuple(moves), current)


def clear_pick(
    scene: Scene,
    target_id: str,
    blockers: Sequence[str],
    *,
    fixed: Iterable[str],
    protect: Sequence[ObjectState] = (),
    keep_out_margin: float = KEEP_OUT_MARGINS[0],
    earlier: Iterable[str] = (),
) -> RoomMade | NoRoom:
    """Move aside the objects in the fingers' way of picking ``target_id``."""
    fixed = set(fixed) | {target_id}
    target = scene.get(target_id)
    can = movable(scene, fixed=fixed)
    stuck = [b for b in blockers if b not in can]
    if stuck:
        return NoRoom(
            f"{target_id} is boxed in: "
            + "; ".join(_why_not(scene, b, fixed, earlier) for b in stuck)
            + f", so the RG2's fingers cannot reach down beside {target_id}",
            tuple(blockers),
        )
    why = {b: f"it stood where the RG2's fingers go down to pick {target_id}" for b in blockers}
    room = _clear(
        scene,
        blockers,
        target=target,
        goal=None,
        why=why,
        protect=protect,
        keep_out_margin=keep_out_margin,
    )
    if room is None:
        return NoRoom(
            f"{target_id} is boxed in by {', '.join(blockers)} and there is no free spot "
            "to move them aside",
            tuple(blockers),
        )
    return room


def room_for_goal(
    scene: Scene,
    target_id: str,
    *,
    search: dict,
    fixed: Iterable[str],
    what: str,
    protect: Sequence[ObjectState] = (),
    keep_out_margin: float = KEEP_OUT_MARGINS[0],
    earlier: Iterable[str] = (),
) -> tuple[RoomMade, ObjectState] | NoRoom:
    """The fewest bystanders to move aside so that ``target_id`` has a goal pose.

    Args:
        scene: The scene before the step.
        target_id: The object to place.
        search: ``freespace.rank`` keyword arguments of the relation's search.
        fixed: Ids that must not move aside (the instruction's objects, see ``fixed_ids``).
        what: The relation in words, for the reasons.
        protect: Footprints the moved-aside objects must also clear.
        keep_out_margin: How far they keep from the fingers' pads at the pick and the goal.
        earlier: Of ``fixed``, the ids earlier steps placed (named so in the reasons).

    Returns:
        The moves and the goal pose, or NoRoom naming what is in the way.
    """
    fixed = set(fixed) | {target_id}
    can = movable(scene, fixed=fixed)
    kw = {k: v for k, v in search.items() if k not in ("movable", "limit")}
    cands = freespace.rank(scene, target_id, movable=can, limit=GOAL_CANDIDATES, **kw)
    if not cands:
        everyone = {o.id for o in scene.objects} - {target_id}
        taken = freespace.rank(scene, target_id, movable=everyone, limit=1, **kw)
        stuck = taken[0].blockers if taken else ()
        if not stuck:
            ws = scene.workspace
            return NoRoom(
                f"no free place on the table where {what} holds, even with the bystanders "
                f"moved aside (the workspace is {ws.size_x:.2f} x {ws.size_y:.2f} m)"
            )
        return NoRoom(
            f"no free place where {what} holds, and making room is impossible: "
            + "; ".join(_why_not(scene, b, fixed, earlier) for b in stuck),
            tuple(stuck),
        )
    target = scene.get(target_id)
    tried: list[str] = []
    for cand in cands:
        if not cand.blockers:
            return RoomMade((), scene), cand.obj
        if any(b in tried for b in cand.blockers):
            continue  # a bystander found no spot for a cheaper goal: it will not now
        why = {b: f"it stood where {target_id} goes ({what})" for b in cand.blockers}
        room = _clear(
            scene,
            cand.blockers,
            target=target,
            goal=cand.obj,
            why=why,
            protect=protect,
            keep_out_margin=keep_out_margin,
        )
        if room is None:
            tried += [b for b in cand.blockers if b not in tried]
            continue
        space = freespace.FreeSpace(room.scene, target_id)
        if not space.free(cand.obj, margin=kw.get("min_clearance", freespace.MIN_CLEARANCE)):
            continue
        return _only_needed(scene, room, cand.obj, target_id, kw), cand.obj
    return NoRoom(
        f"no free place where {what} holds: {', '.join(tried) or 'the bystanders'} "
        "would have to move aside and there is no free spot out of the way for them",
        tuple(tried),
    )


def _only_needed(
    scene: Scene, room: RoomMade, goal: ObjectState, target_id: str, kw: dict
) -> RoomMade:
    # Never move a bystander that did not need to move: drop a move whose object, left
    # where it was, would not be in the goal's way.
    margin = kw.get("min_clearance", freespace.MIN_CLEARANCE)
    kept = []
    current = scene
    for move in room.moves:
        trial = room.scene.replaced(scene.get(move.id))
        if freespace.FreeSpace(trial, target_id).free(goal, margin=margin):
            continue
        kept.append(move)
        current = current.replaced(current.get(move.id).moved(move.pose, on=None))
    return RoomMade(tuple(kept), current) if len(kept) < len(room.moves) else room


# --- checking a proposal's moved-aside objects ------------------------------------------------


def describe(moves: Sequence[MovedAside]) -> str:
    """The moves in words: 'cup to (0.10, -0.05) (it stood where ...)'."""
    return "; ".join(
        f"{m.id} aside to ({m.pose.x:.2f}, {m.pose.y:.2f}, {math.degrees(m.pose.yaw):.0f} deg) "
        f"({m.why})"
        for m in moves
    )
