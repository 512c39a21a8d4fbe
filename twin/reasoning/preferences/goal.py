"""A restore / put-away goal: the remembered arrangement carried over to the table as it is.

The chosen arrangement (``choose``) says, for each object it holds, where it stood: on or in
which support, and beside which others. The table today differs: the laptop was pushed right,
the blue marker is gone, a pen is new. The goal keeps the relations, not the coordinates:

- the *anchor* is the largest remembered object that the gripper cannot move (a laptop, a
  kettle): the remembered table is shifted by how far it moved;
- an object on the table goes to its remembered pose, shifted; an object in a container goes
  to its remembered place in the container, wherever the container now stands;
- the relations it stood in (left / right / in front / behind of its remembered neighbours
  within reach of the SPEC's thresholds, with margin; on / in its support; together with its
  kind for a rule) are the goal's relations, which the verifier checks;
- where that pose is taken (a new object, another position), the nearest free pose where
  its relations hold is searched (``twin.reasoning.freespace``);
- an object the memory has not seen follows a rule by its kind (``rules``), or stays where it
  is and is named ("I don't know where the stapler belongs"); a remembered object that is
  gone simply drops out of the goal.

The moves are ordered so that none lands where an object still stands.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from twin.footprints import finger_blockers
from twin.geometry import in_convex, polygon_gap, wrap_angle
from twin.plan import Move, MovedAside, Refusal
from twin.reasoning import freespace
from twin.reasoning import make_room as room_making
from twin.reasoning.make_room_step import spec_free_goal
from twin.reasoning.preferences.arrangement import Arrangement
from twin.reasoning.preferences.rules import Rule, rule_for
from twin.reasoning.stacking import fingers_inside
from twin.relations import RELATIONS, Relation, direction_deg, gap, holds
from twin.scene import ObjectState, Pose2, Scene, overlaps, rests_on
from twin.verification.margin import holds_with_margin

# An object within these of its remembered place (shifted) is left where it is.
KEEP_DISTANCE = 0.015
KEEP_TURN_DEG = 20.0
# A remembered neighbour relation is part of the goal only with this margin to the SPEC's
# thresholds (45 deg, 0.15 m), so that the relation the memory shows is the one meant.
NEIGHBOUR_MAX_GAP = 0.11
NEIGHBOUR_MAX_ANGLE_DEG = 32.0
# Remembered objects this close stood together (SPEC together: 0.06).
TOGETHER_GAP = 0.055
# Remembered neighbours whose relations an object keeps: the nearest few (and the anchor).
NEIGHBOURS = 2
# How far from its remembered place a taken spot may send an object.
SEARCH_DISTANCE = 0.25
# Tries of the placement with an object that found no place moved to the front.
MAX_REORDERS = 2
# Exact candidate tests per search (near the remembered spot, the table, a support's top).
ACCEPT_BUDGET = 400
_AXIS = {
    k.name: math.degrees(math.atan2(k.direction[1], k.direction[0]))
    for k in RELATIONS.values()
    if k.direction is not None
}


@dataclass(frozen=True)
class Unknown:
    """An object with no place in the memory: left where it is."""

    object_id: str
    label: str
    why: str

    def sentence(self) -> str:
        plural = self.label.endswith("s") and not self.label.endswith("ss")
        verb = "belong" if plural else "belongs"
        return f"I don't know where the {self.label} {verb} ({self.why})"


@dataclass(frozen=True)
class Repair:
    """What earlier rejected proposals of the same goal teach the next one (all typed, from
    the verifier's findings): the default is the first proposal's."""

    # Least gap to other objects of every placed pose (the verifier's geometry check wants
    # 5 mm; freespace.MIN_CLEARANCE keeps a millimetre over it).
    clearance: float = freespace.MIN_CLEARANCE
    # Wider least gaps for single objects whose place the fingers or the arm hit.
    wide: tuple[tuple[str, float], ...] = ()
    # The cell's position error the planar relations must hold by (verification's margin
    # check; None: models/cell.yaml's).
    position_error_m: float | None = None
    # Poses rejected before, per object: none within freespace.EXCLUDE_RADIUS is proposed.
    excluded: tuple[tuple[str, Pose2], ...] = ()
    # Objects whose ideal yaw is turned a quarter (the fingers then close along the other
    # axis, after an open-gripper hit at the place).
    turned: frozenset[str] = frozenset()
    # (first, then): first moves before then (a pick blocked by an object being restored).
    before: tuple[tuple[str, str], ...] = ()

    def clearance_of(self, oid: str) -> float:
        return max([self.clearance, *(c for i, c in self.wide if i == oid)])

    def excluded_of(self, oid: str) -> list[Pose2]:
        return [p for i, p in self.excluded if i == oid]


@dataclass(frozen=True)
class RestoreGoal:
    """The goal of a restore / put-away instruction, ready to verify."""

    # The arrangement restored (for a put-away, the newest one that holds the object).
    arrangement: Arrangement
    # Every arrangement used, newest first.
    used: tuple[Arrangement, ...]
    # Goal poses, in execution order.
    placements: tuple[Move, ...]
    # The relations that must hold after the step (verified).
    relations: tuple[Relation, ...]
    # Objects left where they are because the memory gives them no place.
    unknown: tuple[Unknown, ...] = ()
    # Rules that placed unseen objects.
    rules: tuple[Rule, ...] = ()
    # Remembered places carried over (the ghosts shown in Meshcat), one per object placed.
    ghosts: tuple[ObjectState, ...] = ()
    # The anchor and its shift (dx, dy) from the remembered table.
    anchor: str | None = None
    shift: tuple[float, float] = (0.0, 0.0)
    # Objects already where they belong (not moved).
    kept: tuple[str, ...] = field(default_factory=tuple)
    # Bystanders moved aside first, where a place was taken (SPEC "Making room").
    moved_aside: tuple[MovedAside, ...] = ()

    @property
    def moved(self) -> tuple[str, ...]:
        return tuple(p.id for p in self.placements)


def graspable(o: ObjectState) -> bool:
    # start-up: the grasp model loads Drake; a restore goal is the only user here.
    from twin.motion.grasp import fit_problem

    return fit_problem(o) is None


def _rotate(dx: float, dy: float, angle: float) -> tuple[float, float]:
    c, s = math.cos(angle), math.sin(angle)
    return c * dx - s * dy, s * dx + c * dy


def choose_anchor(scene: Scene, memory: Arrangement) -> str | None:
    """The largest remembered object on the table that the gripper cannot move."""
    cands = [
        o
        for o in scene.objects
        if memory.has(o.id) and o.on is None and memory.get(o.id).on is None and not graspable(o)
    ]
    if not cands:
        return None
    return max(cands, key=lambda o: o.footprint_area).id


def _directional(a: ObjectState, b: ObjectState) -> str | None:
    """The direction relation a stands in to b with margin, or None."""
    if gap(a, b) > NEIGHBOUR_MAX_GAP:
        return None
    ang = direction_deg(a, b)
    for name, axis in _AXIS.items():
        if abs(wrap_angle(math.radians(ang - axis))) <= math.radians(NEIGHBOUR_MAX_ANGLE_DEG):
            return name
    return None


def _depth(memory: Arrangement, oid: str) -> int:
    d, seen = 0, set()
    o = memory.get(oid)
    while o.on is not None and memory.has(o.on) and o.on not in seen:
        seen.add(o.on)
        o = memory.get(o.on)
        d += 1
    return d


@dataclass
class _Plan:
    scene: Scene
    final: dict[str, ObjectState] = field(default_factory=dict)
    moving: list[str] = field(default_factory=list)


def build_goal(
    scene: Scene,
    memory: Arrangement,
    scope: tuple[str, ...] | None,
    *,
    older: tuple[Arrangement, ...] = (),
    clearance: float = freespace.MIN_CLEARANCE,
    extra_rules: dict[str, Rule] | None = None,
    repair: Repair | None = None,
    make_room: bool = True,
    leave: tuple[str, ...] = (),
    asked: tuple[Relation, ...] = (),
) -> RestoreGoal | Refusal:
    """The goal that restores ``memory`` on ``scene`` for the objects in ``scope``.

    Args:
        scene: The table now.
        memory: The arrangement restored.
        scope: Ids to put back (None: every object on the table).
        older: Older arrangements of the table, newest first: an object ``memory`` lacks is
            put where the newest of them had it.
        clearance: Least gap to other objects of a searched pose.
        extra_rules: Rules for unseen objects from elsewhere (an LLM's summary), by id;
            used where the memory's own placements teach none.
        repair: What rejected proposals taught (exclusions, turns, order, wider gaps);
            its clearance replaces ``clearance`` when given.
        make_room: Whether a bystander may be moved aside where an object's place is
            taken for certain by the SPEC's geometry (``_room_for``).
        leave: Ids the words said to leave where they are (never moved, never named).
        asked: Relations the instruction asks besides the restore: each one's first object
            is placed so that it holds (in ``leave`` for the restore itself).
    """
    repair = repair if repair is not None else Repair(clearance=clearance)
    error_m = repair.position_error_m
    if error_m is None:
        # start-up: the cell model is read once, on the first goal.
        from twin.cell import load_cell_config

        error_m = load_cell_config().verification.position_error_m
    ids = [i for i in (scene.ids if scope is None else scope) if i not in leave]
    present = set(scene.ids)
    source: dict[str, Arrangement] = {}
    rules: dict[str, Rule] = {}
    unknown: list[Unknown] = []
    for oid in ids:
        if memory.has(oid):
            source[oid] = memory
            continue
        if scope is not None:
            # Put away: the newest arrangement that holds it.
            for a in older:
                if a.has(oid):
                    source[oid] = a
                    break
            if oid in source:
                continue
        obj = scene.get(oid)
        rule, why = rule_for(obj, memory.objects, present)
        if rule is None and extra_rules and oid in extra_rules:
            rule = extra_rules[oid]
        if rule is not None and graspable(obj):
            rules[oid] = rule
        elif scope is not None or graspable(obj):
            unknown.append(Unknown(oid, obj.label, why or "it cannot be picked up"))
    anchor = choose_anchor(scene, memory)
    shift = (0.0, 0.0)
    if anchor is not None:
        now, then = scene.get(anchor).pose, memory.get(anchor).pose
        shift = (now.x - then.x, now.y - then.y)

    def remembered(oid: str) -> ObjectState:
        return source[oid].get(oid)

    # What stays put: unknown objects, what is out of scope, what cannot be picked.
    concerned = [i for i in ids if i in source or i in rules]
    carried_blocked: set[str] = set()
    for oid in list(concerned):
        o = scene.get(oid)
        if not graspable(o):
            concerned.remove(oid)
    # A support that carries something staying on it stays (nothing is carried along).
    for oid in list(concerned):
        if any(r.on == oid for r in scene.objects):
            # Nothing is carried along, and what rests on it has nowhere to wait.
            carried_blocked.add(oid)
    final: dict[str, ObjectState] = {}
    ghosts: list[ObjectState] = []
    kept: list[str] = []
    moving: list[str] = []
    order = sorted(
        (i for i in concerned if i in source),
        key=lambda i: (_depth(source[i], i), -scene.get(i).footprint_area),
    )

    def final_pose(oid: str) -> ObjectState:
        return final.get(oid, scene.get(oid))

    def desired(oid: str) -> tuple[Pose2, str | None] | None:
        rec = remembered(oid)
        mem = source[oid]
        if rec.on is None:
            return Pose2(rec.pose.x + shift[0], rec.pose.y + shift[1], rec.pose.yaw), None
        if rec.on not in present:
            return None
        sup_then = mem.get(rec.on) if mem.has(rec.on) else None
        sup_now = final_pose(rec.on)
        if sup_then is None:
            return None
        turn = sup_now.pose.yaw - sup_then.pose.yaw
        dx, dy = _rotate(rec.pose.x - sup_then.pose.x, rec.pose.y - sup_then.pose.y, turn)
        return Pose2(sup_now.pose.x + dx, sup_now.pose.y + dy, rec.pose.yaw + turn), rec.on

    # The goal's relations, per object: its support, and its remembered neighbours.
    relations: list[Relation] = []

    def neighbour_relations(oid: str) -> list[Relation]:
        rec = remembered(oid)
        mem = source[oid]
        out = []
        if rec.on is not None:
            if rec.on not in present:
                return out
            out.append(Relation("on", (oid, rec.on)))
            # What stood on the same support with it: beside which, together with which.
            container = bool(getattr(scene.get(rec.on), "container", False))
            mates = sorted(
                (
                    o
                    for o in mem.objects
                    if o.on == rec.on and o.id != oid and o.id in concerned
                    and source.get(o.id) is mem
                ),
                key=lambda o: gap(rec, o),
            )  # fmt: skip
            for other in mates[:NEIGHBOURS]:
                name = None if container else _directional(rec, other)
                if name is not None:
                    out.append(Relation(name, (oid, other.id)))
                if gap(rec, other) <= TOGETHER_GAP and oid < other.id:
                    out.append(Relation("together", (oid, other.id)))
            return out
        others = sorted(
            (o for o in mem.objects if o.id != oid and o.id in present and o.on is None),
            key=lambda o: gap(rec, o),
        )
        keep = {o.id for o in others[:NEIGHBOURS]} | {anchor}
        for other in others:
            if other.id not in keep and not (gap(rec, other) <= TOGETHER_GAP and graspable(other)):
                continue
            if other.id not in concerned and other.id != anchor:
                # A bystander that stays: only if it stands where the memory had it, with
                # the anchor's shift or without it (it stayed put while the anchor moved).
                now = scene.get(other.id)
                if all(
                    math.hypot(now.pose.x - other.pose.x - dx, now.pose.y - other.pose.y - dy)
                    > KEEP_DISTANCE
                    for dx, dy in {shift, (0.0, 0.0)}
                ):
                    continue
            if other.id in concerned and source.get(other.id) is not mem:
                continue
            name = _directional(rec, other)
            if name is not None:
                out.append(Relation(name, (oid, other.id)))
            if gap(rec, other) <= TOGETHER_GAP and graspable(other) and oid < other.id:
                out.append(Relation("together", (oid, other.id)))
        return out

    for oid in order:
        want = desired(oid)
        if want is None:
            concerned.remove(oid)
            continue
        pose, on = want
        cur = scene.get(oid)
        ghost = cur.moved(pose, on=on)
        ghosts.append(ghost)
        rels = neighbour_relations(oid)
        relations += rels
        near = math.hypot(cur.pose.x - pose.x, cur.pose.y - pose.y) <= KEEP_DISTANCE
        turn = abs(math.degrees(wrap_angle(cur.pose.yaw - pose.yaw))) % 180.0
        turn = min(turn, 180.0 - turn)
        same_support = cur.on == on
        support_kept = on is None or on not in final
        if oid in carried_blocked and scope is not None and not (same_support and near):
            # Named, out of its place, and carrying what stays: it cannot be put back, and a
            # plan that leaves it would not be what was asked.
            riders = ", ".join(r.id for r in scene.objects if r.on == oid)
            return Refusal(
                f"{oid} is not where it belongs and cannot be put back while {riders} "
                "rests on it (nothing is carried along)"
            )
        if oid in carried_blocked or (
            same_support and support_kept and on is not None and all(holds(scene, r) for r in rels)
        ):
            kept.append(oid)
            continue
        if same_support and near and turn <= KEEP_TURN_DEG:
            kept.append(oid)
            continue
        if same_support and on is None and rels and all(holds(scene, r) for r in rels):
            # Already standing in every remembered relation: no need to move it.
            kept.append(oid)
            continue
        moving.append(oid)
        final[oid] = ghost
    # Rules: unseen objects on their kind's support or with their kind.
    for oid, rule in rules.items():
        if oid not in concerned:
            continue
        cur = scene.get(oid)
        if rule.relation == "on":
            sup = final_pose(rule.target[0])
            relations.append(Relation("on", (oid, sup.id)))
            if cur.on == sup.id and sup.id not in final:
                kept.append(oid)
                continue
            final[oid] = cur.moved(Pose2(sup.pose.x, sup.pose.y, sup.pose.yaw), on=sup.id)
        else:
            # "together" is learned from its kind standing together on the table: it joins
            # them there (a pot standing on a seed packet beside them is not with them).
            peer = final_pose(rule.target[0])
            relations.append(Relation("together", (oid, *rule.target)))
            if cur.on is not None:
                relations.append(Relation("off", (oid, cur.on)))
            trial_scene = scene.replaced(*(final.values()))
            if cur.on is None and holds(trial_scene, Relation("together", (oid, *rule.target))):
                kept.append(oid)
                continue
            ideal, end = _row_end(cur, [final_pose(t) for t in rule.target], scene, final)
            if end is not None:
                # Its kind stood in a row: it continues the row at a free end.
                relations.append(Relation("near", (oid, end)))
            final[oid] = cur.moved(ideal or peer.pose, on=None)
        moving.append(oid)
        ghosts.append(final[oid])

    # Placements the words asked besides: the first object of each relation, near (on) its
    # reference, searched like the others with its relations to hold.
    asked_ids: set[str] = set()
    for rel in asked:
        oid, ref = rel.args[0], rel.args[-1]
        if not (scene.has(oid) and scene.has(ref)) or (oid in final and oid not in asked_ids):
            return Refusal(f"'{rel}' names an object that is not on the table or moves twice")
        relations.append(rel)
        if oid in final:
            continue  # placed for an earlier relation of it: this one holds too
        asked_ids.add(oid)
        target = final_pose(ref)
        on = ref if rel.name == "on" else None
        cur = scene.get(oid)
        final[oid] = cur.moved(Pose2(target.pose.x, target.pose.y, cur.pose.yaw), on=on)
        moving.append(oid)
        ghosts.append(final[oid])

    # Place each moving object: its goal pose, else the nearest free one where its relations
    # hold (by the cell's position error, as the verifier's margin check asks), clear of the
    # objects that stay and those placed before it by the verifier's clearance, with room for
    # the RG2's open fingers (inside a container's walls where it goes into one).
    failed: list[str] = []
    # Bystanders moved aside to make room (SPEC "Making room"), in order, for the last
    # placement tried; never an object the goal places or keeps, one the words said to
    # leave, the anchor, a support of the goal or an object its relations name.
    aside: list[MovedAside] = []
    no_aside = (
        set(concerned)
        | set(leave)
        | set(moving)
        | {anchor}
        | {o.on for o in final.values() if o.on}
        | {a for r in relations for a in r.args}
    )

    def place_all(order: list[str], modes: tuple[bool, ...]) -> dict[str, ObjectState] | Refusal:
        placed: dict[str, ObjectState] = {}
        aside.clear()
        staying = [o for o in scene.objects if o.id not in moving]
        for oid in order:
            goal = final[oid]
            if oid in repair.turned:
                goal = goal.moved(
                    Pose2(goal.pose.x, goal.pose.y, goal.pose.yaw + math.pi / 2), on=goal.on
                )
            settled = [*staying, *placed.values()]
            work = Scene(scene.name, scene.workspace, (*settled, scene.get(oid)))
            settled_ids = {o.id for o in settled} | {oid}
            mine = [r for r in relations if oid in r.args and all(a in settled_ids for a in r.args)]
            gap_min = repair.clearance_of(oid)
            excluded = repair.excluded_of(oid)
            box = work.get(goal.on) if goal.on is not None and work.has(goal.on) else None
            container = box is not None and bool(box.container)

            def accept(
                cand: ObjectState,
                mine=mine,
                work=work,
                gap_min=gap_min,
                fingers=True,
                box=box,
                excluded=excluded,
                container=container,
            ) -> bool:
                if any(
                    math.hypot(cand.pose.x - p.x, cand.pose.y - p.y) < freespace.EXCLUDE_RADIUS
                    for p in excluded
                ):
                    return False
                trial = work.replaced(cand)
                r_cand = math.hypot(cand.length, cand.width) / 2
                for o in trial.objects:
                    if o.id == cand.id:
                        continue
                    reach = r_cand + math.hypot(o.length, o.width) / 2 + gap_min
                    if math.hypot(cand.pose.x - o.pose.x, cand.pose.y - o.pose.y) > reach:
                        continue
                    if rests_on(trial, cand, o) or rests_on(trial, o, cand):
                        continue
                    if overlaps(cand, o):
                        return False
                    if polygon_gap(cand.footprint(), o.footprint()) < gap_min:
                        return False
                if box is not None and not container and freespace.fits_on(cand, box):
                    # Wholly on a flat support where it fits (the stability check refuses an
                    # overhang a remembered spot at its edge may have had).
                    if not freespace.wholly_on(cand, box):
                        return False
                if not holds_with_margin(work, trial, mine, error_m=error_m):
                    return False
                if not fingers:
                    return True
                if container and not (
                    fingers_inside(cand, box)
                    or freespace.release_drop(cand, box) <= freespace.MAX_RELEASE_DROP_M
                ):
                    return False
                return not finger_blockers(trial, cand, on=cand.on)

            found_obj = None
            # With room for the fingers first; only where none is left, without (the verifier
            # then judges the grasp itself).
            for fingers in modes:
                budget = [ACCEPT_BUDGET]

                def test(c: ObjectState, accept=accept, f=fingers, budget=budget) -> bool:
                    # A bounded number of exact tests per object and mode: where the
                    # nearest thousand candidates all fail, a farther one is no restore.
                    budget[0] -= 1
                    return budget[0] >= 0 and accept(c, fingers=f)

                if goal.on is not None:
                    # Into or onto a support: the free spot nearest the remembered one, on a fine
                    # grid (contents stand close together).
                    found_obj = _search_on_support(
                        work, oid, work.get(goal.on), test, ideal=goal.pose
                    )
                    if found_obj is not None:
                        break
                budget[0] = ACCEPT_BUDGET  # each search its own tests
                found = freespace.rank(
                    work,
                    oid,
                    ideals=[goal.pose],
                    accept=test,
                    on=goal.on,
                    excluded=excluded,
                    max_distance=SEARCH_DISTANCE,
                    min_clearance=gap_min,
                )
                if found:
                    found_obj = found[0].obj
                    break
                if goal.on is not None:
                    budget[0] = ACCEPT_BUDGET
                    found_obj = _search_on_support(work, oid, work.get(goal.on), test)
                    if found_obj is not None:
                        break
            what = " and ".join(str(r) for r in mine) or "its remembered place"
            if found_obj is None and make_room:
                room = _room_for(work, oid, goal, mine, accept, error_m, gap_min, no_aside, what)
                if isinstance(room, Refusal):
                    failed.append(oid)
                    return room
                if room is not None:
                    moves, found_obj = room
                    aside.extend(moves)
                    shifted = {m.id: m for m in moves}
                    staying = [
                        o.moved(shifted[o.id].pose, on=None) if o.id in shifted else o
                        for o in staying
                    ]
            if found_obj is None:
                failed.append(oid)
                return Refusal(
                    f"no free place for {oid} where {what} holds on the table as it is now"
                )
            placed[oid] = found_obj
        return placed

    # Every object with room for its fingers where it can have it; where that leaves a later
    # one no place (a crowded container), none is given that room (the verifier judges).
    # An object that finds no place among those placed before it (a gap between two
    # neighbours narrower than it with the clearance) is placed first on the next try, right
    # after its support, and the others then keep their relations to it.
    placed: dict[str, ObjectState] | Refusal = Refusal("nothing placed")
    order = list(moving)
    for modes, tries in (((True, False), min(len(moving), MAX_REORDERS) + 1), ((False,), 1)):
        for _ in range(tries):
            placed = place_all(order, modes)
            if not isinstance(placed, Refusal):
                break
            late = failed[-1]
            if order.index(late) == 0:
                break
            order.remove(late)
            on = final[late].on
            at = order.index(on) + 1 if on in order else 0
            if at >= len(order) or order[at] == late:
                break
            order.insert(at, late)
        if not isinstance(placed, Refusal):
            break
    if isinstance(placed, Refusal):
        return placed
    moved_aside = tuple(aside)
    cleared = scene.replaced(*(scene.get(m.id).moved(m.pose, on=None) for m in moved_aside))
    # Relations the goal keeps: those over objects on the table now.
    goal_relations = tuple(dict.fromkeys(r for r in relations if all(a in present for a in r.args)))
    final_scene = cleared.replaced(*placed.values())
    broken = [r for r in goal_relations if not holds(final_scene, r)]
    # Relations between objects that both stay (neither moved) and do not hold are not the
    # plan's to make: the goal drops them only where nothing it moves takes part.
    goal_relations = tuple(
        r for r in goal_relations if r not in broken or any(a in placed for a in r.args)
    )
    for r in goal_relations:
        if r in broken:
            continue
    # Every object the reading says a rule places ends where the rule says, or the goal is
    # refused naming it: a plan is never reported done leaving one out.
    for oid, rule in rules.items():
        if oid not in concerned:
            continue
        now = final_scene.get(oid)
        ok = (
            now.on == rule.target[0]
            if rule.relation == "on"
            else now.on is None and holds(final_scene, Relation("together", (oid, *rule.target)))
        )
        if not ok:
            return Refusal(
                f"{oid} goes with its kind ({rule.because}), but no place for it was found "
                "there on the table as it is now"
            )
    for rel in asked:
        if not holds(final_scene, rel):
            return Refusal(f"no place was found where {rel} holds with the rest restored")
    # No placed object may contradict a remembered relation (with margin) to a neighbour
    # that ends where the memory had it: a place searched away from a taken spot that
    # lands beside another remembered neighbour is no restore.
    for oid, obj in placed.items():
        mem = source.get(oid)
        if mem is None or obj.on is not None:
            continue
        rec = mem.get(oid)
        for other in mem.objects:
            if other.id == oid or other.on is not None or not final_scene.has(other.id):
                continue
            name = _directional(rec, other)
            if name is None:
                continue
            now = final_scene.get(other.id)
            if now.on is not None or (
                other.id not in placed
                and math.hypot(
                    now.pose.x - other.pose.x - shift[0], now.pose.y - other.pose.y - shift[1]
                )
                > KEEP_DISTANCE
            ):
                continue  # that neighbour is not where the memory had it
            if other.id in placed and source.get(other.id) is not mem:
                continue
            if not holds(final_scene, Relation(name, (oid, other.id))):
                return Refusal(
                    f"the only free place for {oid} is not {name.replace('_', ' ')} "
                    f"{other.id}, as remembered: it would contradict the arrangement"
                )
    stuck = _stuck(scene, final_scene, source, present, anchor, placed)
    if stuck is not None:
        return Refusal(stuck)
    execution = _execution_order(cleared, placed, repair.before)
    return RestoreGoal(
        moved_aside=moved_aside,
        arrangement=memory,
        used=tuple(dict.fromkeys([memory, *source.values()])),
        placements=tuple(Move(o.id, o.pose, o.on) for o in execution),
        relations=goal_relations,
        unknown=tuple(unknown),
        rules=tuple(rules[i] for i in rules if i in concerned),
        ghosts=tuple(ghosts),
        anchor=anchor,
        shift=shift,
        kept=tuple(kept),
    )


# Peers stand in a row when their centres lie within this of one line, metres.
ROW_TOLERANCE = 0.02


def _row_end(
    obj: ObjectState, peers: list[ObjectState], scene: Scene, final: dict[str, ObjectState]
) -> tuple[Pose2 | None, str | None]:
    """The next place of a row that ``peers`` stand in (at least two, evenly on one line),
    at the end whose next place is free and nearest ``obj``, and the peer at that end; or
    (None, None) where they stand in no row or neither end is free."""
    if len(peers) < 2 or any(p.on is not None for p in peers):
        return None, None
    pts = np.array([(p.pose.x, p.pose.y) for p in peers])
    centre = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - centre)
    axis = vt[0]
    along = (pts - centre) @ axis
    across = (pts - centre) @ vt[1]
    if np.max(np.abs(across)) > ROW_TOLERANCE:
        return None, None
    order = np.argsort(along)
    steps = np.diff(along[order])
    if np.min(steps) <= 0:
        return None, None
    step = float(np.mean(steps))
    others = [o for o in scene.replaced(*final.values()).objects if o.id != obj.id]
    ends = []
    for idx, sign in ((order[0], -1.0), (order[-1], 1.0)):
        x, y = pts[idx] + sign * step * axis
        cand = obj.moved(Pose2(float(x), float(y), obj.pose.yaw), on=None)
        if not scene.workspace.contains(cand):
            continue
        if any(
            overlaps(cand, o)
            or polygon_gap(cand.footprint(), o.footprint()) < freespace.MIN_CLEARANCE
            for o in others
            if o.on is None
        ):
            continue
        ends.append((math.hypot(x - obj.pose.x, y - obj.pose.y), cand.pose, peers[idx].id))
    if not ends:
        return None, None
    _, pose, end = min(ends, key=lambda e: e[0])
    return pose, end


def _execution_order(
    scene: Scene, placed: dict[str, ObjectState], before: tuple[tuple[str, str], ...] = ()
) -> list[ObjectState]:
    """Moves in an order where none lands on a spot another still occupies, supports first,
    and each ``before`` pair in its order; among the moves that may go next, the one whose
    pick and place leave the open fingers the most room among the objects as they stand
    then (an object whose pick a neighbour being restored blocks goes after it)."""
    left = dict(placed)
    current = {o.id: o for o in scene.objects}
    out: list[ObjectState] = []
    while left:
        now = Scene(scene.name, scene.workspace, tuple(current.values()))
        best, best_cost = None, None
        for oid, goal in left.items():
            if goal.on is not None and goal.on in left:
                continue  # its support moves first
            if any(r.on == oid for r in current.values() if r.id in left):
                continue  # what rests on it leaves first
            if any(first in left and then == oid for first, then in before):
                continue  # the verifier found its pick blocked by one still to move
            lands = sum(
                1
                for other in left
                if other != oid
                and current[other].id != goal.on
                and (
                    overlaps(goal, current[other])
                    or polygon_gap(goal.footprint(), current[other].footprint())
                    < freespace.MIN_CLEARANCE
                )
            )
            fingers = len(finger_blockers(now, current[oid])) + len(
                finger_blockers(now, current[oid], goal.pose, on=goal.on)
            )
            cost = (lands, fingers)
            if best_cost is None or cost < best_cost:
                best, best_cost = oid, cost
        if best is None:
            best = next(iter(left))
        out.append(left.pop(best))
        current[best] = out[-1]
    return out


def _stuck(scene, final_scene, source, present, anchor, placed) -> str | None:
    """Why the goal cannot be reached because an object out of its remembered relations
    cannot be picked up (None: nothing of the kind)."""
    # start-up: the grasp model loads Drake; a restore goal is the only user here.
    from twin.motion.grasp import fit_problem

    for oid, mem in source.items():
        if oid == anchor or oid in placed:
            continue
        obj = scene.get(oid)
        problem = fit_problem(obj)
        if problem is None:
            continue
        rec = mem.get(oid)
        if rec.on != obj.on and (rec.on is None or rec.on in present):
            where = f"on {rec.on}" if rec.on else "on the table"
            return f"{oid} is not where it belongs ({where}) and cannot be moved: {problem}"
        for other in mem.objects:
            if other.id == oid or other.id not in present or other.on is not None or rec.on:
                continue
            if other.id not in placed and other.id != anchor:
                continue
            name = _directional(rec, other)
            if name is None:
                continue
            if not holds(final_scene, Relation(name, (oid, other.id))):
                return (
                    f"{oid} is not where it belongs ({name.replace('_', ' ')} {other.id}) "
                    f"and cannot be moved: {problem}"
                )
    return None


# The grid of the fallback search over a support's top, metres.
SUPPORT_GRID = 0.005


# How far from its remembered spot on a support the first, fine search looks, metres.
NEAR_SPOT = 0.04


def _search_on_support(
    work: Scene, oid: str, support: ObjectState, accept, *, ideal: Pose2 | None = None
) -> ObjectState | None:
    """A pose on (in) a support where ``accept`` holds, by a fine grid: within NEAR_SPOT of
    ``ideal`` (nearest first, its yaw then a quarter turn), else over the whole top nearest
    its centre (a crowded container where the general search's coarser grid finds no gap)."""
    obj = work.get(oid)
    if ideal is not None:
        cx, cy, radius = ideal.x, ideal.y, NEAR_SPOT
        yaws = (ideal.yaw, ideal.yaw + math.pi / 2)
    else:
        cx, cy = support.pose.x, support.pose.y
        radius = max(support.length, support.width) / 2
        yaws = (support.pose.yaw, support.pose.yaw + math.pi / 2)
    steps = int(radius / SUPPORT_GRID)
    offsets = sorted(
        ((i * SUPPORT_GRID, j * SUPPORT_GRID) for i in range(-steps, steps + 1)
         for j in range(-steps, steps + 1)),
        key=lambda d: math.hypot(*d),
    )  # fmt: skip
    fp = support.footprint()
    pts = np.array([(cx + dx, cy + dy) for dx, dy in offsets]).reshape(-1, 2)
    over = in_convex(pts, fp, tol=1e-9)
    tests = 0
    for yaw in yaws:
        for (x, y), inside in zip(pts, over, strict=True):
            if not inside:
                continue
            cand = obj.moved(Pose2(float(x), float(y), yaw), on=support.id)
            if not work.workspace.contains(cand):
                continue
            tests += 1
            if tests > ACCEPT_BUDGET:
                return None
            if accept(cand):
                return cand
    return None


def _room_for(
    work: Scene,
    oid: str,
    goal: ObjectState,
    mine: list[Relation],
    accept,
    error_m: float,
    gap_min: float,
    fixed: set[str],
    what: str,
) -> tuple[tuple[MovedAside, ...], ObjectState] | Refusal | None:
    """Bystanders to move aside so that ``oid`` has a place where its relations hold, and
    that place; None where none helps. Only where the place is taken for certain by the
    SPEC's geometry: no pose where the relations hold is valid with every bystander where
    it stands, even at zero clearance (``spec_free_goal``); where one is, nothing moves and
    the Refusal names who would (``needs_aside``)."""
    search = {"ideals": [goal.pose], "on": goal.on, "max_distance": SEARCH_DISTANCE}

    def holds_there(cand: ObjectState) -> bool:
        trial = work.replaced(cand)
        return all(holds(trial, r) for r in mine)

    def relations_hold(cand: ObjectState) -> bool:
        return holds_with_margin(work, work.replaced(cand), mine, error_m=error_m)

    fixed = set(fixed) | {oid}
    room = room_making.room_for_goal(
        work,
        oid,
        search={**search, "accept": relations_hold, "min_clearance": gap_min},
        fixed=fixed,
        what=what,
    )
    if isinstance(room, room_making.NoRoom):
        return None
    made, cand = room
    if not made.moves:
        return None
    if not (
        accept(cand, work=made.scene, fingers=True) or accept(cand, work=made.scene, fingers=False)
    ):
        return None
    if spec_free_goal(work, oid, search, holds_there) is not None:
        ids = [m.id for m in made.moves]
        return Refusal(
            f"{oid} has a place where {what} holds only inside the RG2's margins (its "
            f"clearance to {', '.join(ids)}, its fingers' room, its placing tolerance); "
            f"moving {', '.join(ids)} aside would make room: say so if that is fine",
            needs_aside=tuple(ids),
        )
    return made.moves, cand
