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

from twin.reasoning import freespace
from twin.reasoning.types import AsideMove, StepProposal, StepRequest
from twin.relations import resolve
from twin.scene import ObjectState, Pose2, Scene

# The TCP sits this far above the fingertips (the RG2 pads' lower ends).
TCP_ABOVE_TIPS = 0.015
# Grasp this far below an object's top, not below half its height, the TCP at least
# MIN_TCP_HEIGHT above what it rests on (motion's grasp rule).
TOP_OFFSET = 0.03
MIN_TCP_HEIGHT = 0.02
# Clearance a moved-aside object keeps to its neighbours when the table allows it.
ASIDE_CLEARANCE = 0.02
# A neighbour this close under the housing's bottom counts as in its way.
HOUSING_SLACK = 0.01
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

    moves: tuple[AsideMove, ...]
    scene: Scene


@dataclass(frozen=True)
class NoRoom:
    """Making room is impossible (or forbidden): the reason, naming what is in the way."""

    reason: str
    # The objects in the way.
    blockers: tuple[str, ...] = ()


def fingertip_height(scene: Scene, obj: ObjectState) -> float:
    """Height above the table of the RG2's fingertips when it grasps ``obj`` where it is."""
    h = obj.height
    tcp = min(max(max(h - TOP_OFFSET, h / 2), MIN_TCP_HEIGHT), h)
    return scene.base_height(obj) + tcp - TCP_ABOVE_TIPS


def _exempt(scene: Scene, obj: ObjectState) -> set[str]:
    """Objects the fingers never collide with: obj itself, what it rests on, what rests on it."""
    out = {obj.id} | {o.id for o in scene.chain_below(obj)}
    return out | {o.id for o in scene.objects if o.on == obj.id}


def finger_blockers(
    scene: Scene,
    obj: ObjectState,
    pose: Pose2 | None = None,
    *,
    on: str | None = None,
    any_axis: bool = False,
) -> tuple[str, ...]:
    """Objects standing where the open fingers go down beside ``obj`` (at ``pose``).

    Each closing axis that fits the stroke is tried (an object about as wide as long is
    taken either way, as motion's grasp candidates do); the fewest in the way are named,
    none when one axis is free. any_axis: every object in the way of any of them instead
    (what may be moved aside when the twin finds the free axis's grasp blocked too).
    """
    placed = obj if pose is None else obj.moved(pose, on=on)
    probe = scene.replaced(placed) if scene.has(obj.id) else scene
    tips = fingertip_height(probe, probe.get(obj.id))
    housing_z = tips + TCP_ABOVE_TIPS + freespace.HOUSING_ABOVE_TCP - HOUSING_SLACK
    exempt = _exempt(probe, probe.get(obj.id))
    tops = {o.id: probe.base_height(o) + o.height for o in probe.objects}
    # What stands above the fingertips, with its footprint.
    near = [
        (o.id, tops[o.id], o.footprint())
        for o in probe.objects
        if o.id not in exempt and tops[o.id] > tips
    ]
    per_axis = []
    for along_y in freespace.grasp_axes(placed):
        rects = freespace.finger_rects(placed, margin=freespace.FINGER_MARGIN, along_y=along_y)
        housing = freespace.housing_rect(placed, margin=freespace.FINGER_MARGIN, along_y=along_y)
        per_axis.append(
            tuple(
                oid
                for oid, top, fp in near
                if (freespace.rect_gaps(rects, fp) <= 0.0).any()
                or (top > housing_z and (freespace.rect_gaps(housing[None], fp) <= 0.0).any())
            )
        )
    # A container may be held by its rim instead: its pads and housing higher up, one
    # finger inside its wall (what it holds is for the collision checker).
    rim_tips = probe.base_height(probe.get(obj.id)) + placed.height - freespace.rim_depth(placed)
    rim_housing_z = rim_tips + TCP_ABOVE_TIPS + freespace.HOUSING_ABOVE_TCP - HOUSING_SLACK
    for rects, housing in freespace.rim_grasp_rects(placed, margin=freespace.FINGER_MARGIN):
        per_axis.append(
            tuple(
                oid
                for oid, top, fp in near
                if top > rim_tips
                and (
                    (freespace.rect_gaps(rects, fp) <= 0.0).any()
                    or (
                        top > rim_housing_z
                        and (freespace.rect_gaps(housing[None], fp) <= 0.0).any()
                    )
                )
            )
        )
    if any_axis:
        return tuple(dict.fromkeys(oid for ids in per_axis for oid in ids))
    # The fewest; on a tie the axis motion tries first.
    return min(per_axis, key=len)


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
) -> AsideMove | None:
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
            return AsideMove(id=oid, pose=spot[0].obj.pose, on=None, why=why)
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


def comes_off_first(before: Scene, proposal: StepProposal, oid: str) -> bool:
    """Whether oid must come off its stack before the step's placements: it rests (through
    its `on` chain) on an object another placement picks, or on a stackable top (not a
    plate) another placement goes on. A bystander then moves aside; one of the clause's own
    objects (a tower's top block sitting on its base) moves aside first and to its goal later.
    """
    below = {o.id for o in before.chain_below(before.get(oid))}
    for p in proposal.placements:
        if p.id == oid:
            continue
        if p.id in below:
            return True
        if p.on in below and before.has(p.on) and not before.get(p.on).support:
            return True
    return False


def not_in_the_way(before: Scene, proposal: StepProposal) -> list[str]:
    """Moved-aside objects that were in nobody's way (they must not move), with the reason.

    A bystander may move aside only when, where it stood, it overlapped (or stood within
    the clearance of) a placed object's goal footprint, or stood where the open fingers go
    at that object's pick or goal.
    """
    out = []
    if not proposal.moved_aside:
        return out
    placed = [
        (before.get(p.id), p) for p in proposal.placements if before.has(p.id) and p.id is not None
    ]
    for a in proposal.moved_aside:
        if not before.has(a.id):
            continue
        b = before.get(a.id)
        needed = False
        for obj, p in placed:
            goal = obj.moved(p.pose, on=p.on)
            if goal.on != b.id and b.on != obj.id:
                gap = float(freespace.rect_gaps(goal.footprint()[None], b.footprint())[0])
                if gap < freespace.PREFERRED_CLEARANCE:
                    needed = True
            if a.id in finger_blockers(before, obj, any_axis=True) or a.id in _goal_fingers(
                before, obj, p
            ):
                needed = True
        if comes_off_first(before, proposal, a.id):
            needed = True
        if not needed:
            out.append(
                f"{a.id} is moved aside but it is in no one's way (neither at the goal of "
                f"{', '.join(o.id for o, _ in placed) or 'the step'} nor where the fingers go)"
            )
    return out


def _goal_fingers(before: Scene, obj: ObjectState, p) -> tuple[str, ...]:
    try:
        return finger_blockers(before, obj, p.pose, on=p.on, any_axis=True)
    except Exception:  # an unknown support: the sanity check names it
        return ()


def describe(moves: Sequence[AsideMove]) -> str:
    """The moves in words: 'cup to (0.10, -0.05) (it stood where ...)'."""
    return "; ".join(
        f"{m.id} aside to ({m.pose.x:.2f}, {m.pose.y:.2f}, {math.degrees(m.pose.yaw):.0f} deg) "
        f"({m.why})"
        for m in moves
    )
