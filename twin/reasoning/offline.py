"""The offline planner: the parsed relations, placed by copying a past experience.

No language model. For each relation of a clause it takes the reference experience's
arrangement (when its relation is the same), maps roles onto the new objects by argument
position and carries the arrangement over: the gap between the footprints and the
direction for left/right/front/behind/beside/near/far, the offset over the support
(as a fraction of its size) for on, the fraction along the segment for between, the
gap and row direction for together. Without a usable experience (the paper's
no-reference ablation) it uses the relation's canonical placement. The pose is then
checked with ``twin.relations`` and SPEC validity; when it collides or leaves the
workspace the nearest free pose that keeps the relation is searched
(``twin.reasoning.freespace``). Rejected proposals (one per ``request.findings`` round) are not
proposed again. When nothing fits, it refuses with the reason.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from twin.cell import load_cell_config
from twin.geometry import in_convex, wrap_angle
from twin.plan import Move, Refusal, StepProposal, StepRequest
from twin.reasoning import direct_ways, freespace, stacking
from twin.reasoning.make_room_step import RoomMaker, kept_on_supports, room_on_supports
from twin.relations import (
    BESIDE_MAX_GAP,
    BETWEEN_FRACTION,
    BETWEEN_MAX_OFFSET,
    DIRECTION_TOLERANCE_DEG,
    DIRECTIONAL_MAX_GAP,
    FAR_MIN_GAP,
    NEAR_MAX_GAP,
    RELATIONS,
    TOGETHER_MAX_GAP,
    Relation,
    direction_deg,
    gap,
    holds,
    validity_violations,
)
from twin.scene import ObjectState, Pose2, Scene
from twin.verification.margin import holds_with_margin

# A copied direction stays within this of the relation's axis (SPEC allows 45 deg).
MAX_DIRECTION_OFFSET = math.radians(25.0)
# Least clearance to other objects after one, two rejected proposals (the RG2's open
# fingers need about 2 cm on each side).
RETRY_CLEARANCES = (0.025, 0.04)
BETWEEN_FRACTION_BOUNDS = (0.3, 0.7)
BETWEEN_OFFSET_BOUND = 0.05
# A line's end moved to make room for the line: the free spots ranked, and how many tried
# (each at least EXCLUDE_RADIUS from the others; each try is the whole clause's search).
LINE_END_CANDIDATES = 400
LINE_END_TRIES = 12

# The axis angle of each directional relation (RELATIONS' directions).
_AXIS_ANGLE = {
    k.name: math.atan2(k.direction[1], k.direction[0]) for k in RELATIONS.values() if k.direction
}
# Cost weights per relation: where the relation names no side (near, beside, far), the
# least motion counts most, so a relation that already holds after a small move (or at
# the object's pose) is kept there.
_VAGUE = freespace.Ranking(ideal=0.2, motion=1.0)
RANKINGS = {"near": _VAGUE, "beside": _VAGUE, "far_from": _VAGUE}


def _clip(v: float, lo: float, hi: float) -> float:
    return min(max(v, lo), hi)


@dataclass(frozen=True)
class _Template:
    """What is copied from the experience for one relation."""

    # Direction of the target from the (first) reference, radians in T.
    angle: float | None = None
    # Gap between footprints, metres.
    gap: float | None = None
    # "on": offset over the support as fractions of its half length and half width.
    fraction: tuple[float, float] = (0.0, 0.0)
    # "between": fraction along the segment and signed offset from it.
    along: float = 0.5
    offset: float = 0.0
    # Where it came from, for the proposal's notes.
    source: str = "canonical"


def _template(relation: Relation, experience: object | None) -> _Template:
    """The arrangement of the experience's relation, or None-valued canonical fields."""
    exp_rel = getattr(experience, "relation", None)
    if experience is None or exp_rel is None or exp_rel.name != relation.name:
        return _Template()
    name = relation.name
    strategy = RELATIONS[name].strategy
    if len(exp_rel.args) != len(relation.args) and strategy != "together":
        return _Template()
    try:
        objs = experience.arguments()
    except (KeyError, AttributeError):
        return _Template()
    src = f"experience {experience.id}"
    if strategy == "on":
        t, s = objs
        dx, dy = t.pose.x - s.pose.x, t.pose.y - s.pose.y
        c, sn = math.cos(-s.pose.yaw), math.sin(-s.pose.yaw)
        lx, ly = c * dx - sn * dy, sn * dx + c * dy
        fx = _clip(lx / (s.length / 2), -0.5, 0.5)
        fy = _clip(ly / (s.width / 2), -0.5, 0.5)
        return _Template(fraction=(fx, fy), source=src)
    if strategy == "between":
        t, b, c_ = objs
        pb, pc, p = (np.array([o.pose.x, o.pose.y]) for o in (b, c_, t))
        seg = pc - pb
        length = float(np.linalg.norm(seg))
        if length < 1e-9:
            return _Template()
        u = seg / length
        along = float(np.dot(p - pb, u) / length)
        d = p - pb
        off = float(u[0] * d[1] - u[1] * d[0])
        return _Template(
            along=_clip(along, *BETWEEN_FRACTION_BOUNDS),
            offset=_clip(off, -BETWEEN_OFFSET_BOUND, BETWEEN_OFFSET_BOUND),
            source=src,
        )
    if strategy == "together":
        a, b = objs[0], objs[1]
        return _Template(
            angle=math.radians(direction_deg(b, a)),
            gap=_clip(gap(a, b), *RELATIONS["together"].gap_bounds),
            source=src,
        )
    t, r = objs
    angle = math.radians(direction_deg(t, r))
    if name in _AXIS_ANGLE:
        off = _clip(
            wrap_angle(angle - _AXIS_ANGLE[name]), -MAX_DIRECTION_OFFSET, MAX_DIRECTION_OFFSET
        )
        angle = _AXIS_ANGLE[name] + off
    return _Template(angle=angle, gap=_clip(gap(t, r), *RELATIONS[name].gap_bounds), source=src)


# Margins kept inside the SPEC thresholds, so that a few millimetres of execution or
# perception error do not break the relation.
ANGLE_MARGIN_DEG = 10.0
GAP_MARGIN = 0.02


def _with_margin(scene: Scene, relation: Relation) -> bool:
    """Whether a relation that holds also holds with the margins above."""
    name = relation.name
    if name in ("on", "together"):
        return True
    objs = [scene.get(a) for a in relation.args if scene.has(a)]
    if len(objs) != len(relation.args):
        return True  # label arguments: ``holds`` alone decides
    a = objs[0]
    if name == "between":
        b, c = objs[1], objs[2]
        pb, pc, p = (np.array([o.pose.x, o.pose.y]) for o in (b, c, a))
        seg = pc - pb
        length2 = float(np.dot(seg, seg))
        t = float(np.dot(p - pb, seg) / length2)
        off = float(np.linalg.norm(p - (pb + t * seg)))
        return 0.25 <= t <= 0.75 and off <= 0.08
    b = objs[1]
    g = gap(a, b)
    if name == "far_from":
        return g >= FAR_MIN_GAP + GAP_MARGIN
    if name == "beside":
        return g <= BESIDE_MAX_GAP - GAP_MARGIN
    if name == "near":
        return g <= NEAR_MAX_GAP - GAP_MARGIN
    angle = abs(wrap_angle(math.radians(direction_deg(a, b)) - _AXIS_ANGLE[name]))
    return g <= DIRECTIONAL_MAX_GAP - GAP_MARGIN and math.degrees(angle) <= (
        DIRECTION_TOLERANCE_DEG - ANGLE_MARGIN_DEG
    )


def _radius(o: ObjectState) -> float:
    return math.hypot(o.length, o.width) / 2


def _necessary_region(name: str, target: ObjectState, refs: list[ObjectState]):
    """A vectorised test of centres where the relation can hold at all (never too strict)."""
    ref = refs[0]
    reach = _radius(target) + _radius(ref)

    def dist(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.hypot(x - ref.pose.x, y - ref.pose.y)

    if name in _AXIS_ANGLE:
        axis = _AXIS_ANGLE[name]
        cos_tol = math.cos(math.radians(DIRECTION_TOLERANCE_DEG))

        def region(x, y):
            d = dist(x, y)
            along = (x - ref.pose.x) * math.cos(axis) + (y - ref.pose.y) * math.sin(axis)
            return (along >= cos_tol * d - 1e-9) & (d <= reach + DIRECTIONAL_MAX_GAP)

        return region
    if RELATIONS[name].strategy == "around":
        limit = reach + (BESIDE_MAX_GAP if name == "beside" else NEAR_MAX_GAP)
        return lambda x, y: dist(x, y) <= limit
    if RELATIONS[name].strategy == "between":
        b, c = refs
        sx, sy = c.pose.x - b.pose.x, c.pose.y - b.pose.y
        length2 = max(sx * sx + sy * sy, 1e-12)
        lo, hi = BETWEEN_FRACTION

        def between(x, y):
            t = ((x - b.pose.x) * sx + (y - b.pose.y) * sy) / length2
            off = np.abs((x - b.pose.x) * sy - (y - b.pose.y) * sx) / math.sqrt(length2)
            return (t >= lo) & (t <= hi) & (off <= BETWEEN_MAX_OFFSET)

        return between
    if name == "far_from":
        # The gap is at most the centre distance less each footprint's smaller half side.
        inner = min(target.length, target.width) / 2 + min(ref.length, ref.width) / 2
        return lambda x, y: dist(x, y) >= FAR_MIN_GAP + inner - 1e-9
    return None


# A directional goal costs this much per 45 deg off its relation's axis (beyond the angle
# an experience placed it at), so that where the straight spot is free it wins over one
# the relation only just allows (issue 23: "left of" held at 45 deg with straight left free).
OFF_AXIS_COST = 0.15


def _off_axis_cost(ref: ObjectState, axis: float, template_angle: float | None):
    """The vectorised cost of centres for how far off the relation's axis they lie, seen
    from the reference's centre (none within the experience's own offset)."""
    allowed = abs(wrap_angle(template_angle - axis)) if template_angle is not None else 0.0

    def cost(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        off = np.abs(np.angle(np.exp(1j * (np.arctan2(y - ref.pose.y, x - ref.pose.x) - axis))))
        return OFF_AXIS_COST * np.clip(off - allowed, 0.0, None) / (math.pi / 4)

    return cost


def _candidate_angles(preferred: float, *, count: int = 16) -> list[float]:
    steps = [preferred + k * 2 * math.pi / count for k in range(count)]
    return sorted(steps, key=lambda a: abs(wrap_angle(a - preferred)))


class OfflinePlanner:
    """StepPlanner that transfers a past experience's arrangement, with no language model."""

    name = "offline"

    def __init__(self, *, position_error_m: float | None = None) -> None:
        # Requests to a language model: none, ever.
        self.llm_calls = 0
        # Planar relations are placed to hold by the cell's measured position error, as
        # the twin verifier's margin check asks (None: models/cell.yaml's, on first use).
        self._position_error_m = position_error_m

    @property
    def position_error_m(self) -> float:
        if self._position_error_m is None:
            self._position_error_m = load_cell_config().verification.position_error_m
        return self._position_error_m

    def propose(self, request: StepRequest) -> StepProposal | Refusal:
        """Goal poses for the clause's objects, or a Refusal that says why there are none."""
        parsed = request.parsed
        if parsed.error:
            return Refusal(parsed.error)
        if not parsed.relations:
            return Refusal(f"no placement was understood in '{request.clause}'")
        for oid in parsed.moved:
            if not request.scene.has(oid):
                return Refusal(f"there is no object '{oid}' on the table")
        if stacking.handles(request):
            # Stacks, containers, taking off, or a loaded object to move: ordered there.
            planner = stacking.StackPlanner(fallback=self.propose)
            # The fingers' way to each object it picks is cleared first.
            maker = RoomMaker(request)
            scene = request.scene
            for oid in parsed.moved:
                scene = maker.clear_pick(scene, oid)
                if isinstance(scene, Refusal):
                    return scene
            cleared = replace(request, scene=scene)
            result = planner.propose(cleared)
            if isinstance(result, Refusal) and request.make_room:
                # A container or stack already holding something: make room in it first.
                result = room_on_supports(cleared, planner.propose) or result
            kept = kept_on_supports(cleared) if isinstance(result, Refusal) else None
            if kept is not None:
                # What an earlier step placed there is the user's request: say it stays.
                result = Refusal(f"{result.reason}; {kept}")
            if isinstance(result, StepProposal) and maker.moves:
                result = replace(result, moved_aside=(*maker.moves, *result.moved_aside))
            return result
        for oid in parsed.moved:
            carried = [
                o.id for o in request.scene.objects if o.on == oid and o.id not in parsed.moved
            ]
            if carried:
                return Refusal(
                    f"{oid} carries {', '.join(carried)}: take {'it' if len(carried) == 1 else 'them'} "
                    f"off first"
                )
        end = _line_end(request)
        if end is None:
            return self._rounds(request)
        # A line whose end may move: every direct way (the end where it stands, then the end
        # moved) before any bystander moves aside (SPEC "Making room").
        direct = replace(request, make_room=False)
        result = self._rounds(direct)
        if isinstance(result, StepProposal):
            return result
        moved_end = self._with_line_end_moved(direct, end)
        if moved_end is not None:
            return moved_end
        return self._rounds(request) if request.make_room else result

    def _with_line_end_moved(self, request: StepRequest, end: ObjectState) -> StepProposal | None:
        """The line's end (``_line_end``) moved first, to the nearest free spot with room for
        the line on its side, and the line built by it; None where no tried spot works."""
        parsed = request.parsed
        rels = parsed.relations
        d = RELATIONS[rels[0].name].direction
        targets = {r.args[0] for r in rels}
        scene = request.scene
        span = sum(
            2 * freespace.half_extent(scene.get(t), d) + RELATIONS[rels[0].name].canonical_gap
            for t in targets
        )
        # Room for the line on the side the others go: the end shifted away from it.
        ideal = Pose2(end.pose.x - d[0] * span, end.pose.y - d[1] * span, end.pose.yaw)
        # After a rejected round, keep more room around the end's spot (the rounds' count,
        # not their findings: a model's path hands back the words of a failure only).
        failed = len(request.feedback)
        found = freespace.rank(
            scene,
            end.id,
            ideals=[ideal],
            accept=lambda c: True,
            limit=LINE_END_CANDIDATES,
            min_clearance=(freespace.MIN_CLEARANCE, *RETRY_CLEARANCES)[
                min(failed, len(RETRY_CLEARANCES))
            ],
        )
        tried: list[Pose2] = []
        for cand in found:
            p = cand.obj.pose
            if len(tried) >= LINE_END_TRIES:
                break
            if any(math.hypot(p.x - q.x, p.y - q.y) < freespace.EXCLUDE_RADIUS for q in tried):
                continue
            tried.append(p)
            sub = replace(request, scene=scene.replaced(cand.obj))
            got = self._rounds(sub)
            if isinstance(got, StepProposal):
                return replace(
                    got,
                    placements=(Move(end.id, p, None), *got.placements),
                    notes=f"{end.id} moved first to make room for the line; {got.notes}",
                )
        return None

    def _rounds(self, request: StepRequest) -> StepProposal | Refusal:
        # Re-derive the proposals earlier rounds made, so that none is proposed again.
        excluded: dict[str, list[Pose2]] = {}
        result: StepProposal | Refusal | None = None
        for round_no in range(len(request.feedback) + 1):
            # After a rejection, keep room for the RG2's open fingers around every object.
            clearance = (freespace.MIN_CLEARANCE, *RETRY_CLEARANCES)[
                min(round_no, len(RETRY_CLEARANCES))
            ]
            # The open fingers hit a neighbour: close them along the other axis next time.
            fingers = sum(
                any(f.open_gripper_hit for f in found) for found in request.findings[:round_no]
            )
            turn = math.pi / 2 if fingers % 2 else 0.0
            wide = clearance > freespace.MIN_CLEARANCE
            result = self._propose_once(request, excluded, clearance, turn, allow_room=not wide)
            if isinstance(result, Refusal) and round_no > 0:
                # Too tight for the wider margins: any other free pose is still worth a try.
                result = self._propose_once(request, excluded, freespace.MIN_CLEARANCE)
            if isinstance(result, Refusal):
                return result
            for p in result.placements:
                excluded.setdefault(p.id, []).append(p.pose)
        return result

    def _propose_once(
        self,
        request: StepRequest,
        excluded: dict[str, list[Pose2]],
        clearance: float,
        turn: float = 0.0,
        *,
        allow_room: bool = True,
    ) -> StepProposal | Refusal:
        parsed = request.parsed
        scene = request.scene
        reference = request.reference
        working = scene
        # Making room only at the least clearance: wider margins are a preference, never a
        # reason to move a bystander.
        room = RoomMaker(request) if allow_room else None
        placed: dict[str, ObjectState] = {}
        notes = []
        for relation in placement_order(parsed.relations):
            template = _template(relation, reference)
            notes.append(f"{relation}: {template.source}")
            if RELATIONS[relation.name].strategy == "together":
                if len(parsed.relations) > 1 and holds(working, relation):
                    # Its members' other placements already gathered them ("put both nail
                    # polishes together beside the basket": each beside it, the second by
                    # the first).
                    continue
                outcome = self._together(
                    working, relation, template, parsed.moved, excluded, clearance
                )
                if isinstance(outcome, Refusal):
                    return outcome
                for o in outcome:
                    placed[o.id] = o
                    working = working.replaced(o)
                continue
            target_id = relation.args[0]
            others = [
                r for r in parsed.relations if _constrains(r, target_id, placed, parsed.moved)
            ]
            if target_id in placed and all(holds(working, r) for r in others):
                # An earlier relation of the clause placed it where this one holds too (its
                # search accepted only poses where all of them hold): "put the banana on the
                # plate next to the sandwich" is one placement, on the plate.
                continue
            if target_id not in placed and RELATIONS[relation.name].strategy != "on":
                # Its support first: only the "on" search looks on the support, and its
                # test is all of the object's relations ("next to the sandwich, on the plate").
                on_support = [r for r in others if RELATIONS[r.name].strategy == "on"]
                if on_support:
                    relation = on_support[0]
                    template = _template(relation, reference)
            if room is not None and target_id not in placed:
                # The pick is where the object stands now: once an earlier relation of the
                # clause has placed it, ``working`` holds its goal, not its pick (bar-08:
                # the knife's second far_from would clear "its pick" beside the shaker).
                made = room.clear_pick(working, target_id)
                if isinstance(made, Refusal):
                    return made
                working = made
            kw, fallback = self._search_kwargs(
                working,
                relation,
                others,
                template,
                excluded.get(target_id, []),
                clearance,
                turn,
            )
            found = freespace.rank(working, target_id, **kw)
            obj = found[0].obj if found else None
            if obj is None:
                # Direct ways before any bystander moves: on the tray the reference stands on,
                # then the reference moving (alone, else with the object).
                obj = direct_ways.on_reference_support(working, relation, kw)
            if obj is None and len(parsed.relations) == 1:
                fixed = {*parsed.moved, *request.placed_earlier, *placed}
                if room is not None:
                    fixed |= {m.id for m in room.moves}
                if relation.args[1] in parsed.movable_references and direct_ways.reference_may_move(
                    working, relation, fixed
                ):

                    def search(sc: Scene, rel: Relation, exc, own=relation, tpl0=template) -> dict:
                        tpl = tpl0 if rel == own else _template(rel, None)
                        return self._search_kwargs(sc, rel, [rel], tpl, exc, clearance, turn)[0]

                    got = direct_ways.move_reference(working, relation, search, excluded=excluded)
                    if isinstance(got, direct_ways.PairMove):
                        placed[got.reference.id] = got.reference
                        working = working.replaced(got.reference)
                        obj = got.target
                    elif got is not None and not (room is not None and room.moves):
                        # The object stays where it is; only the reference moves.
                        placed[got.id] = got
                        working = working.replaced(got)
                        continue
            no_room = None
            if obj is None and room is not None:
                made = room.clear_goal(
                    working,
                    target_id,
                    kw,
                    str(relation),
                    holds_there=lambda cand, sc=working, rels=others: all(
                        holds(sc.replaced(cand), r) for r in rels
                    ),
                )
                if isinstance(made, Refusal):
                    no_room = made
                else:
                    working, obj = made
            if obj is None and fallback is not None:
                found = freespace.rank(working, target_id, **{**kw, "accept": fallback})
                obj = found[0].obj if found else None
            if obj is None and no_room is not None:
                return no_room
            if obj is None:
                return Refusal(
                    f"no free place on the table where {relation} holds "
                    f"(the workspace is {scene.workspace.size_x:.2f} x "
                    f"{scene.workspace.size_y:.2f} m)"
                )
            placed[obj.id] = obj
            working = working.replaced(obj)
        for relation in parsed.relations:
            if not holds(working, relation):
                return Refusal(
                    f"{relation} cannot hold together with the clause's other placements"
                )
        aside = room.moves if room is not None else ()
        concerned = (*parsed.moved, *placed, *(a.id for a in aside))
        problems = validity_violations(scene, working, concerned=concerned)
        if problems:
            return Refusal(f"no valid arrangement: {problems[0]}")
        used = reference if any("experience" in n for n in notes) else None
        return StepProposal(
            clause=request.clause,
            placements=tuple(Move(o.id, o.pose, o.on) for o in placed.values()),
            relations=parsed.relations,
            reference=getattr(used, "id", None),
            notes="; ".join(notes),
            moved_aside=tuple(aside),
        )

    # --- one object, one relation -----------------------------------------------------------

    def _search_kwargs(
        self,
        scene: Scene,
        relation: Relation,
        all_relations: list[Relation],
        template: _Template,
        excluded: list[Pose2],
        clearance: float,
        turn: float = 0.0,
    ) -> tuple[dict, Callable | None]:
        """``freespace.rank`` keyword arguments of one object's relation (its ideal poses,
        the relation test, the region where it can hold, the cost's weights), and a
        looser test to fall back on (None: none)."""
        name = relation.name
        target = scene.get(relation.args[0])
        if turn:
            # Ideal poses with the object turned (its footprint then reads the new yaw).
            target = target.moved(
                Pose2(target.pose.x, target.pose.y, target.pose.yaw + turn), on=target.on
            )
        refs = [scene.get(a) for a in relation.args[1:]]

        error_m = self.position_error_m

        def accept(cand: ObjectState) -> bool:
            return holds_with_margin(scene, scene.replaced(cand), all_relations, error_m=error_m)

        def prefer(cand: ObjectState) -> bool:
            trial = scene.replaced(cand)
            return all(_with_margin(trial, r) for r in all_relations)

        strategy = RELATIONS[name].strategy
        on = refs[0].id if strategy == "on" else None
        fallback = None
        region = None
        ideals: list[Pose2] = []
        max_distance = None
        if strategy == "on":
            support = refs[0]
            fx, fy = template.fraction
            rx = max(support.length / 2 - freespace.half_extent(target, (1.0, 0.0)), 0.0)
            ry = max(support.width / 2 - freespace.half_extent(target, (0.0, 1.0)), 0.0)
            lx, ly = fx * rx, fy * ry
            c, s = math.cos(support.pose.yaw), math.sin(support.pose.yaw)
            ideals.append(
                Pose2(
                    support.pose.x + c * lx - s * ly,
                    support.pose.y + s * lx + c * ly,
                    target.pose.yaw,
                )
            )
            sup_fp = support.footprint()

            def region(x: np.ndarray, y: np.ndarray) -> np.ndarray:
                return in_convex(np.stack(np.broadcast_arrays(x, y), axis=-1), sup_fp, tol=1e-12)

            max_distance = math.hypot(support.length, support.width) / 2
            if freespace.fits_on(target, support):
                # Whole footprint on the support when it fits (no potato over the rim);
                # only where no such pose exists, even after making room, may it overhang.
                loose = accept

                def accept(cand: ObjectState) -> bool:
                    return freespace.wholly_on(cand, support) and loose(cand)

                def fallback(cand: ObjectState) -> bool:
                    # Overhanging, but with its centre over the support's real top.
                    return freespace.centre_on(cand, support) and loose(cand)
        elif strategy == "between":
            b, c_ = refs
            pb = np.array([b.pose.x, b.pose.y])
            seg = np.array([c_.pose.x, c_.pose.y]) - pb
            n = np.array([-seg[1], seg[0]]) / max(float(np.linalg.norm(seg)), 1e-9)
            p = pb + template.along * seg + template.offset * n
            ideals.append(Pose2(float(p[0]), float(p[1]), target.pose.yaw))
            max_distance = 0.5 * float(np.linalg.norm(seg)) + 0.1
        else:
            ref = refs[0]
            g = template.gap if template.gap is not None else RELATIONS[name].canonical_gap
            if template.angle is not None:
                preferred = template.angle
            elif name in _AXIS_ANGLE:
                preferred = _AXIS_ANGLE[name]
            else:
                # beside / near / far: keep to the side the object already is on.
                dx, dy = target.pose.x - ref.pose.x, target.pose.y - ref.pose.y
                preferred = math.atan2(dy, dx) if math.hypot(dx, dy) > 1e-6 else 0.0
            if RELATIONS[name].strategy == "side":
                angles = [preferred]
            else:
                angles = _candidate_angles(preferred)
            for a in angles:
                ideals.append(pose_for_gap(target, ref, angle=a, gap=g))
            if RELATIONS[name].strategy == "far" and template.angle is None:
                # No experience: the nearest spot far enough, i.e. the shortest move.
                ideals.insert(0, target.pose)
                ideals = ideals[:1]
        if region is None:
            region = _necessary_region(name, target, refs)
        bias = None
        if name in _AXIS_ANGLE:
            bias = _off_axis_cost(refs[0], _AXIS_ANGLE[name], template.angle)
        return dict(
            ideals=ideals,
            accept=accept,
            prefer=prefer,
            on=on,
            excluded=excluded,
            region=region,
            max_distance=max_distance,
            min_clearance=clearance,
            ranking=RANKINGS.get(name, freespace.DEFAULT_RANKING),
            align_yaw=refs[0].pose.yaw if refs else None,
            bias=bias,
        ), fallback

    # --- together ---------------------------------------------------------------------------

    def _together(
        self,
        scene: Scene,
        relation: Relation,
        template: _Template,
        moved: tuple[str, ...],
        excluded: dict[str, list[Pose2]],
        clearance: float,
    ) -> list[ObjectState] | Refusal:
        members = [scene.get(a) for a in relation.args]
        fixed = [o for o in members if o.id not in moved]
        # The anchor stays: an object the clause does not move, else the largest footprint.
        anchor = fixed[0] if fixed else max(members, key=lambda o: o.footprint_area)
        cluster = [anchor]
        out: list[ObjectState] = []
        working = scene
        g = template.gap if template.gap is not None else RELATIONS["together"].canonical_gap
        for m in members:
            if m.id == anchor.id or m.id not in moved:
                if m.id != anchor.id:
                    cluster.append(m)
                continue
            last = cluster[-1]
            if template.angle is not None:
                preferred = template.angle
            else:
                dx, dy = m.pose.x - last.pose.x, m.pose.y - last.pose.y
                preferred = math.atan2(dy, dx) if math.hypot(dx, dy) > 1e-6 else 0.0
            ideals = [pose_for_gap(m, last, angle=a, gap=g) for a in _candidate_angles(preferred)]
            group = list(cluster)
            # Beside its neighbour on what that neighbour stands on (pawns on a board stay
            # on the board), else on the table.
            base = working.get(last.on) if last.on and working.has(last.on) else None
            supports = [base.id] if base is not None and base.support and not base.container else []
            obj = None
            for on in [*supports, None]:
                sup = working.get(on) if on is not None else None

                def accept(
                    cand: ObjectState,
                    group: list[ObjectState] = group,
                    sup: ObjectState | None = sup,
                ) -> bool:
                    if sup is not None and not freespace.wholly_on(cand, sup):
                        return False
                    return any(gap(cand, o) <= TOGETHER_MAX_GAP - 0.01 for o in group)

                obj = freespace.search(
                    working,
                    m.id,
                    ideals=ideals,
                    accept=accept,
                    on=on,
                    excluded=excluded.get(m.id, []),
                    max_distance=0.35,
                    min_clearance=clearance,
                )
                if obj is not None:
                    break
            if obj is None:
                return Refusal(f"no free place next to {last.id} for {m.id} to be together")
            working = working.replaced(obj)
            cluster.append(obj)
            out.append(obj)
        if not out:
            return Refusal(f"{relation}: nothing to move")
        return out


def _line_end(request: StepRequest) -> ObjectState | None:
    """The end of a line the clause moves whole ("line up the lenses, shortest on the left":
    every lens left of the next), where that end is only a reference (the tallest) but among
    what the clause moves, stands on the table, carries nothing and can be picked: it may move
    to make room for the line (SPEC "Making room": a reference the words name among what the
    clause moves is no bystander). None for any other clause."""
    parsed = request.parsed
    rels = parsed.relations
    if len(rels) < 2 or len({r.name for r in rels}) != 1:
        return None
    if RELATIONS[rels[0].name].direction is None or any(len(r.args) != 2 for r in rels):
        return None
    targets = {r.args[0] for r in rels}
    ends = {r.args[1] for r in rels} - targets
    if len(ends) != 1:
        return None
    (end_id,) = ends
    scene = request.scene
    if end_id not in parsed.moved or not scene.has(end_id) or scene.resting_on(end_id):
        return None
    end = scene.get(end_id)
    if end.on is not None or not freespace.graspable(end):
        return None
    return end


def _constrains(
    relation: Relation, target_id: str, placed: dict[str, ObjectState], moved: Sequence[str]
) -> bool:
    """Whether ``relation`` must hold where ``target_id`` is placed now: its own relations,
    and a "together" it is a member of once every other member stands where it will stay
    (placed already, or not moved by the clause). A "together" whose other members are still
    to move does not pin the first one to where they stand now."""
    if RELATIONS[relation.name].strategy != "together":
        return relation.args[0] == target_id
    return target_id in relation.args and all(
        a == target_id or a in placed or a not in moved for a in relation.args
    )


def placement_order(relations: Sequence[Relation]) -> list[Relation]:
    """The clause's relations with each one's references placed before it: in a line ("the
    beakers from biggest to smallest": beaker_3 left of beaker_2, beaker_2 left of beaker_1)
    beaker_2 goes by beaker_1 first and beaker_3 then by beaker_2 where it now stands, so no
    placement undoes an earlier one. Otherwise (and within a cycle) the words' order."""
    left = list(relations)
    out: list[Relation] = []
    while left:

        def waits(r: Relation) -> bool:
            # A reference that another relation still to come moves is not yet in place.
            return any(
                q is not r and q.args[0] in r.args[1:] and q.args[0] != r.args[0]
                for q in left
                if RELATIONS[q.name].strategy != "together"
            )

        ready = [r for r in left if not waits(r)]
        if not ready:
            return [*out, *left]
        out.append(ready[0])
        left.remove(ready[0])
    return out


def pose_for_gap(target: ObjectState, reference: ObjectState, *, angle: float, gap: float) -> Pose2:
    """Target's pose at ``gap`` from reference's footprint, in direction ``angle`` (radians)."""
    return freespace.pose_at_gap(target, reference, angle=angle, gap=gap)
