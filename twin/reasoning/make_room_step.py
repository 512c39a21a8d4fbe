"""Making room within one planned step: which bystanders move aside, or why none can.

``RoomMaker`` is the offline planner's helper for one proposal: before an object is
picked it clears the fingers' way (the footprint model of ``finger_blockers``,
plus any neighbour the verifier reported hit by the fingers), and when no goal pose is
free it clears the cheapest goal with the fewest bystanders. With making room off
(``StepRequest.make_room`` False) it refuses instead, naming the object in the way.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import replace

from twin.footprints import centre_on, finger_blockers, fits_on, wholly_on
from twin.plan import Finding, MovedAside, Refusal, StepProposal, StepRequest
from twin.reasoning import freespace, make_room, stacking
from twin.scene import ObjectState, Scene, overlaps, rests_on

# "At zero clearance": the least gap the placement search can tell from an overlap, metres.
TOUCHING = 1e-6

NO_ROOM_HINT = "making room is off (--no-make-room): move it aside first, or allow making room"


def feedback_blockers(findings: Iterable[Iterable[Finding]]) -> dict[str, set[str]]:
    """Per object, the neighbours the verifier found in the robot's way at its pick (the
    earlier rounds' findings, read as data)."""
    out: dict[str, set[str]] = {}
    for found in findings:
        for f in found:
            if f.hits and f.phase == "pick" and f.object_id is not None:
                out.setdefault(f.object_id, set()).update(f.blocking)
    return out


class RoomMaker:
    """The bystanders one proposal moves aside, in order (see ``make_room``)."""

    def __init__(self, request: StepRequest) -> None:
        scene = request.scene
        parsed = request.parsed
        self.allowed = request.make_room
        # The instruction's objects and references, and what its earlier steps placed,
        # never move aside.
        self.fixed = make_room.fixed_ids(request)
        self.earlier = tuple(i for i in request.placed_earlier if i in self.fixed)
        # Where the clause's objects stand now: a moved-aside object keeps clear of them
        # (the aside moves happen before any of the clause's own moves).
        self.protect: list[ObjectState] = [scene.get(m) for m in parsed.moved if scene.has(m)]
        # The clause's own objects (a bystander is none of these).
        self.clause_ids: tuple[str, ...] = tuple(m for m in parsed.moved if scene.has(m))
        self.forced = feedback_blockers(request.findings)
        # Each rejected round keeps the moved-aside objects farther from the fingers.
        margins = make_room.KEEP_OUT_MARGINS
        self.keep_out_margin = margins[min(len(request.feedback), len(margins) - 1)]
        self.moves: list[MovedAside] = []
        # What the words allowed to move aside ("you may move the knife", "move whatever is
        # in the way"): moved even where only the RG2's margins are in the way (SPEC).
        self.granted = frozenset(parsed.may_move_aside) - self.fixed
        self.grant_any = parsed.may_move_any

    def _moved(self) -> set[str]:
        return {m.id for m in self.moves}

    def bystanders_only(self, scene: Scene, target_id: str) -> Scene:
        """``scene`` without the clause's other objects (wherever this proposal has put
        them so far): what is left in the way of ``target_id`` is the bystanders."""
        own = set(self.clause_ids) - {target_id}
        kept = tuple(o for o in scene.objects if o.id not in own or scene.resting_on(o.id))
        return replace(scene, objects=kept)

    def granted_all(self, ids: Iterable[str]) -> bool:
        """Whether the words allowed every one of these bystanders to move aside."""
        ids = set(ids)
        return bool(ids) and (self.grant_any or ids <= self.granted)

    def clear_pick(self, scene: Scene, target_id: str) -> Scene | Refusal:
        """The scene with the fingers' way to ``target_id`` cleared (or a Refusal)."""
        target = scene.get(target_id)
        blockers = list(finger_blockers(scene, target))
        blockers += sorted(self.forced.get(target_id, set()) - set(blockers))
        # What it rests on (the tin the wool lies in) is no bystander: moving it moves the
        # object too; a finger on it is the pick's own trouble, said by the check.
        below = {o.id for o in scene.chain_below(target)}
        blockers = [
            b for b in blockers if scene.has(b) and b not in self._moved() and b not in below
        ]
        if not blockers:
            return scene
        # A bystander moves only where the need is certain by the SPEC's geometry: every
        # grasp (either axis, slid ones too) has a finger pad on a neighbour even at no
        # padding. Where one clears them all, only the RG2's margins are in the way: refuse,
        # naming whom moving aside would free (the user may allow it).
        certain = set(finger_blockers(scene, target, exact=True, any_axis=True))
        uncertain = not finger_blockers(scene, target, exact=True) or not certain & set(blockers)
        if uncertain and self.allowed and self.granted_all(blockers):
            # The words allowed these to move: they move although a grasp inside the RG2's
            # margins exists.
            certain = set(blockers)
        elif uncertain:
            return Refusal(
                f"{target_id} can be picked only closer to {', '.join(blockers)} than the "
                f"RG2's fingers keep; moving {', '.join(blockers)} aside would make room: "
                "say so if that is fine",
                needs_aside=tuple(blockers),
            )
        blockers = [b for b in blockers if b in certain]
        if not self.allowed:
            return Refusal(
                f"{target_id} is boxed in: {', '.join(blockers)} "
                f"{'stands' if len(blockers) == 1 else 'stand'} where the RG2's fingers go "
                f"down beside it; {NO_ROOM_HINT}"
            )
        room = make_room.clear_pick(
            scene,
            target_id,
            blockers,
            fixed=self.fixed,
            protect=self.protect,
            keep_out_margin=self.keep_out_margin,
            earlier=self.earlier,
        )
        if isinstance(room, make_room.NoRoom):
            return Refusal(room.reason)
        self.moves += room.moves
        return room.scene

    def clear_goal(
        self,
        scene: Scene,
        target_id: str,
        search: dict,
        what: str,
        holds_there: Callable[[ObjectState], bool] | None = None,
    ) -> tuple[Scene, ObjectState] | Refusal:
        """The scene with room made for ``target_id``'s goal, and the goal (or a Refusal).

        holds_there: the SPEC's test of a goal pose (the clause's relations hold there).
        Where a pose passing it is free of every bystander as they stand, at no clearance,
        the goal is not taken by the SPEC's geometry, only by the RG2's margins: no bystander
        moves and the Refusal names those that would (``Refusal.needs_aside``).
        """
        fixed = self.fixed | self._moved()
        room = make_room.room_for_goal(
            scene,
            target_id,
            search=search,
            fixed=fixed,
            what=what,
            protect=self.protect,
            keep_out_margin=self.keep_out_margin,
            earlier=self.earlier,
        )
        if isinstance(room, make_room.NoRoom):
            return Refusal(room.reason)
        made, goal = room
        granted = self.allowed and self.granted_all(m.id for m in made.moves)
        if made.moves and holds_there is not None and not granted:
            ids = [m.id for m in made.moves]
            # Taken by the bystanders, not by where this clause has just put its other
            # objects: those are tested away (baking-10: the spatula laid across the board's
            # one free band left the whisk no place, yet the whisk had one and egg_3 moved).
            if (
                spec_free_goal(
                    self.bystanders_only(scene, target_id), target_id, search, holds_there
                )
                is not None
            ):
                return Refusal(
                    f"{target_id} has a place where {what} holds only inside the RG2's "
                    f"margins (its clearance to {', '.join(ids)}, its fingers' room, its "
                    f"placing tolerance); moving {', '.join(ids)} aside would make room: "
                    "say so if that is fine",
                    needs_aside=tuple(ids),
                )
        if made.moves and not self.allowed:
            ids = [m.id for m in made.moves]
            return Refusal(
                f"no free place where {what} holds: {', '.join(ids)} "
                f"{'is' if len(ids) == 1 else 'are'} in the way; {NO_ROOM_HINT}"
            )
        self.moves += made.moves
        return made.scene, goal


def spec_free_goal(
    scene: Scene, target_id: str, search: dict, holds_there: Callable[[ObjectState], bool]
) -> ObjectState | None:
    """A pose of ``target_id`` that the SPEC's validity takes with every bystander where it
    stands: ``holds_there`` passes, inside the workspace, on the real top of the search's
    support (wholly where it fits there, else its centre), no footprint overlap (no clearance, no room for the fingers).
    None when the goal is taken for certain.
    """
    keep = ("ideals", "on", "region", "max_distance", "ranking", "align_yaw", "bias")
    kw = {k: v for k, v in search.items() if k in keep}

    def valid(cand: ObjectState) -> bool:
        # The SPEC's own test: no footprint overlap outside an `on` chain, in the workspace.
        trial = scene.replaced(cand)
        if not trial.workspace.contains(cand):
            return False
        others = (o for o in trial.objects if o.id != cand.id)
        if any(overlaps(cand, o) and not rests_on(trial, cand, o) for o in others):
            return False
        if cand.on is not None:
            # On its support as the twin stands things: wholly on its real top (a saucer's
            # disc) where it fits there, else its centre over it.
            support = trial.get(cand.on)
            whole = fits_on(cand, support)
            if not (wholly_on(cand, support) if whole else centre_on(cand, support)):
                return False
        return holds_there(cand)

    # The search's box model keeps a hair's gap (its gaps read 0 for touching and overlap
    # alike); ``valid`` then applies the SPEC's footprints.
    found = freespace.rank(scene, target_id, accept=valid, min_clearance=TOUCHING, **kw)
    return found[0].obj if found else None


def room_on_supports(
    request: StepRequest, propose: Callable[[StepRequest], StepProposal | Refusal]
) -> StepProposal | Refusal | None:
    """A proposal after moving aside what already rests where the clause puts something.

    For a support (a bowl, a box) the clause puts an object on or in, the movable objects
    resting there are moved aside, one at a time nearest its centre first, then all of
    them, until ``propose`` (the stacking planner) finds a place. None when none helps; a
    Refusal where the clause's objects would fit into a container beside its contents
    touching them (``stacking.fit_only_touching``): taking those out is then not needed
    for certain, and a bystander never moves on a doubt.
    """
    scene, parsed = request.scene, request.parsed
    maker = RoomMaker(request)
    for r in parsed.relations:
        if r.name != "on" or not scene.has(r.args[0]) or not scene.has(r.args[1]):
            continue
        target, support = scene.get(r.args[0]), scene.get(r.args[1])
        can = make_room.movable(scene, fixed=maker.fixed)
        held = sorted(
            (o for o in scene.resting_on(support.id) if o.id in can),
            key=lambda o: (o.pose.x - support.pose.x) ** 2 + (o.pose.y - support.pose.y) ** 2,
        )
        group = [
            q.args[0]
            for q in parsed.relations
            if q.name == "on" and len(q.args) == 2 and q.args[1] == support.id
        ]
        if held and stacking.fit_only_touching(scene, group, support.id):
            ids = ", ".join(o.id for o in held)
            one = len(held) == 1
            return Refusal(
                f"{', '.join(group)} would fit in {support.id} beside {ids} only touching "
                f"{'it' if one else 'them'} (the twin keeps "
                f"{freespace.MIN_CLEARANCE * 1000:.0f} mm between objects): taking {ids} "
                f"out is not what was asked; take {'it' if one else 'them'} out first, or "
                "ask for fewer"
            )
        subsets = [[o.id] for o in held] + ([[o.id for o in held]] if len(held) > 1 else [])
        why = f"it already took {support.id}, where {target.id} goes ({r})"
        for ids in subsets:
            room = make_room.clear_pick(
                scene,
                target.id,
                ids,
                fixed=maker.fixed,
                protect=maker.protect,
                earlier=maker.earlier,
            )
            if isinstance(room, make_room.NoRoom):
                continue
            moves = tuple(replace(m, why=why) for m in room.moves)
            result = propose(replace(request, scene=room.scene))
            if isinstance(result, StepProposal):
                return replace(result, moved_aside=moves + result.moved_aside)
    return None


def kept_on_supports(request: StepRequest) -> str | None:
    """Why what rests where the clause puts something stays, when earlier steps put it there.

    Names, per support of the clause's ``on`` relations, the objects an earlier step of the
    same instruction placed on it (those are never moved aside); None when there are none.
    """
    scene, earlier = request.scene, set(request.placed_earlier)
    supports = dict.fromkeys(
        r.args[1]
        for r in request.parsed.relations
        if r.name == "on" and len(r.args) > 1 and scene.has(r.args[1])
    )
    parts = []
    for support in supports:
        kept = [o.id for o in scene.resting_on(support) if o.id in earlier]
        if kept:
            verb = "was" if len(kept) == 1 else "were"
            parts.append(
                f"{', '.join(kept)} {verb} placed on {support} by an earlier step of this "
                "instruction and stays"
            )
    return "; ".join(parts) or None
