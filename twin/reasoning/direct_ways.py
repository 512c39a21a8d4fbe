"""Direct ways to a goal before any bystander moves aside (SPEC "Making room").

When no free pose on the table keeps a planar relation (left of, beside, near, far
from...), the offline planner tries, in order, before making room:

- the support its reference stands on: a cup goes beside the sugar bowl on the tray that
  carries it (``on_reference_support``);
- the reference moving instead, the relation read the other way round (the white mug left
  of the black one is the black one right of the white one), then both moving: the
  reference to the nearest spot where the object then has a free goal by it
  (``move_reference``). Both are named by the relation: neither is a bystander.

Only where all of them fail may the making-room step move an object the instruction does
not concern.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from twin.footprints import finger_blockers
from twin.reasoning import freespace, stacking
from twin.relations import INVERSE, RELATIONS, Relation, fits_inside
from twin.scene import ObjectState, Pose2, Scene

# Spots of the reference tried when both move (each a whole search of the object's goal),
# and how far apart two tried spots stand at least.
PAIR_TRIES = 80
PAIR_SPACING = 0.03
# The reference moves to the nearest such spot: its cost is mostly its motion.
PAIR_RANKING = freespace.Ranking(ideal=1.0, motion=0.0, wall=0.5, turn=0.05)
# Spots of the reference farther than this from where it stands are not tried.
PAIR_MAX_DISTANCE = 0.45

# (scene, relation, excluded poses of its first object) -> rank keyword arguments.
SearchKwargs = Callable[[Scene, Relation, Sequence[Pose2]], dict]


@dataclass(frozen=True)
class PairMove:
    """The reference's new place (it moves first) and the object's goal by it."""

    reference: ObjectState
    target: ObjectState


def _support_region(sup: ObjectState):
    c, s = math.cos(-sup.pose.yaw), math.sin(-sup.pose.yaw)

    def region(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        dx, dy = x - sup.pose.x, y - sup.pose.y
        lx, ly = c * dx - s * dy, s * dx + c * dy
        return (np.abs(lx) <= sup.length / 2) & (np.abs(ly) <= sup.width / 2)

    return region


def on_reference_support(scene: Scene, relation: Relation, kw: dict) -> ObjectState | None:
    """The object's goal on the plate or tray its reference stands on, wholly on it, or in the
    container that holds its reference (its outline inside the inner outline, the fingers
    free of the walls or let go just above the rim: what stacking's containers take), or None.

    Only for the planar relations of one object to one reference resting on a support ("put
    the red die next to it", the white one in the box: the red one beside it in the box).
    """
    strategy = RELATIONS[relation.name].strategy
    if strategy not in ("side", "around", "far") or len(relation.args) != 2:
        return None
    target_id, ref_id = relation.args
    if not (scene.has(target_id) and scene.has(ref_id)):
        return None
    ref = scene.get(ref_id)
    if ref.on is None or not scene.has(ref.on):
        return None
    sup = scene.get(ref.on)
    target = scene.get(target_id)
    if (
        not sup.support
        or sup.id == target_id
        or (not sup.container and not freespace.fits_on(target, sup))
    ):
        return None
    loose = kw["accept"]
    outer = kw.get("region")
    inside = _support_region(sup)

    def accept(cand: ObjectState) -> bool:
        if sup.container:
            within = fits_inside(cand, sup) and (
                stacking.fingers_inside(cand, sup)
                or freespace.release_drop(cand, sup) <= freespace.MAX_RELEASE_DROP_M
            )
        else:
            within = freespace.wholly_on(cand, sup)
        return within and loose(cand)

    def region(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        keep = inside(x, y)
        return keep if outer is None else keep & outer(x, y)

    found = freespace.rank(
        scene, target_id, **{**kw, "on": sup.id, "accept": accept, "region": region}
    )
    return found[0].obj if found else None


def reference_may_move(scene: Scene, relation: Relation, fixed: set[str]) -> bool:
    """Whether a relation's reference may move for it: a planar relation of one object to one
    other object that stands on the table, carries nothing, fits the RG2 and has its
    fingers' way free, and is not ``fixed`` (placed by an earlier step, or moved by the
    clause itself)."""
    if relation.name not in INVERSE or len(relation.args) != 2:
        return False
    target_id, ref_id = relation.args
    if not (scene.has(target_id) and scene.has(ref_id)) or ref_id in fixed:
        return False
    ref = scene.get(ref_id)
    if ref.on is not None or scene.resting_on(ref_id) or not freespace.graspable(ref):
        return False
    return not finger_blockers(scene, ref)


def move_reference(
    scene: Scene,
    relation: Relation,
    search_kwargs: SearchKwargs,
    *,
    excluded: dict[str, list[Pose2]],
) -> PairMove | ObjectState | None:
    """The reference moved so that the relation holds: alone (the object stays; returned as
    the reference's new state), else both (a ``PairMove``), else None.

    The caller has checked ``reference_may_move``.
    """
    target_id, ref_id = relation.args
    inverse = Relation(INVERSE[relation.name], (ref_id, target_id))
    kw = search_kwargs(scene, inverse, excluded.get(ref_id, []))
    found = freespace.rank(scene, ref_id, **kw)
    if found:
        return found[0].obj
    # Both move: the reference first, to the nearest spot where the object then has a free
    # goal by it (the object still stands where it was while the reference moves).
    ref = scene.get(ref_id)
    tried: list[tuple[float, float]] = []
    goals: dict[tuple[float, float], ObjectState] = {}

    def object_fits(cand: ObjectState) -> bool:
        here = (cand.pose.x, cand.pose.y)
        if len(tried) >= PAIR_TRIES or any(
            math.hypot(here[0] - x, here[1] - y) < PAIR_SPACING for x, y in tried
        ):
            return False
        tried.append(here)
        moved = scene.replaced(cand)
        kw_t = search_kwargs(moved, relation, excluded.get(target_id, []))
        goal = freespace.rank(moved, target_id, **kw_t)
        if not goal:
            return False
        goals[here] = goal[0].obj
        return True

    spot = freespace.rank(
        scene,
        ref_id,
        ideals=[ref.pose],
        accept=object_fits,
        ranking=PAIR_RANKING,
        excluded=[ref.pose, *excluded.get(ref_id, [])],
        max_distance=PAIR_MAX_DISTANCE,
    )
    if not spot:
        return None
    new_ref = spot[0].obj
    return PairMove(new_ref, goals[(new_ref.pose.x, new_ref.pose.y)])
