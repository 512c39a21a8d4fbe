"""Stacks and containers: the order of a clause's moves and where each object goes.

The offline planner hands a clause here when it stacks, unstacks or fills a container
(``handles``): an `on` whose reference is a stackable object that is not a plain support,
or a container, an `off`, or a moved object that carries others.

- Order: a tower is built bottom-up (an object goes on another only once that one is in
  its final place), and an object under another is never picked first: whatever rests on
  it is moved first, by the clause's own moves when the clause moves it too, else moved
  out of the way (``moved_aside``, the reason given).
- Where: on a stackable object, centred on its top and turned square with it; in a
  container, inside its rim with room for the walls, where the RG2's open fingers fit
  inside the rim too when it lets go; on a plate or tray, anywhere free over it; off an
  object, the nearest free spot on the table beside its stack.
- Before proposing, the static stability rules (``twin.verification.stability``) judge the
  stacks the clause builds: a tower that would topple is refused with the reason.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from twin.geometry import wrap_angle
from twin.plan import Move, MovedAside, Refusal, StepProposal, StepRequest
from twin.reasoning import freespace
from twin.relations import Relation, footprint_inside, holds, validity_violations
from twin.scene import ObjectState, Pose2, Scene
from twin.verification.stability import above, stack_bottom, stack_problems

# A container's walls take this much of its footprint on every side, metres.
CONTAINER_WALL_M = 0.005
# Gap between an object taken off (or moved aside) and the stack it came from, metres.
OFF_GAP_M = 0.04


def _rel_ids(scene: Scene, r: Relation) -> tuple[str, ...]:
    """The relation's arguments as ids (a label naming one object becomes its id)."""
    out = []
    for a in r.args:
        if scene.has(a):
            out.append(a)
        else:
            found = [o.id for o in scene.objects if o.label == a]
            out.append(found[0] if len(found) == 1 else a)
    return tuple(out)


def _is_stack_relation(scene: Scene, r: Relation) -> bool:
    if r.name == "off":
        return True
    if r.name != "on":
        return False
    ref = _rel_ids(scene, r)[1]
    if not scene.has(ref):
        return False
    b = scene.get(ref)
    return b.container or not b.support or bool(scene.chain_below(b))


def handles(request: StepRequest) -> bool:
    """Whether a clause stacks, unstacks, fills a container or moves a loaded object."""
    scene, parsed = request.scene, request.parsed
    if parsed.error or not parsed.relations:
        return False
    if any(_is_stack_relation(scene, r) for r in parsed.relations):
        return True
    return any(scene.has(m) and scene.resting_on(m) for m in parsed.moved)


def _order(scene: Scene, relations: Sequence[Relation]) -> list[Relation] | Refusal:
    """The stack relations in an order that can be carried out (see the module doc)."""
    ids = [_rel_ids(scene, r) for r in relations]
    n = len(relations)
    after: dict[int, set[int]] = {i: set() for i in range(n)}  # i must come after these
    target_of = {}
    for i, a in enumerate(ids):
        target_of.setdefault(a[0], []).append(i)
    for i, (r, a) in enumerate(zip(relations, ids, strict=True)):
        if r.name == "on":
            # The base must be in its place before anything goes on it.
            after[i] |= set(target_of.get(a[1], [])) - {i}
        if scene.has(a[0]):
            # Whatever the clause moves off the top of this object goes first.
            for o in above(scene, a[0]):
                after[i] |= set(target_of.get(o.id, [])) - {i}
    order: list[int] = []
    done: set[int] = set()
    while len(order) < n:
        ready = [i for i in range(n) if i not in done and after[i] <= done]
        if not ready:
            return Refusal(
                "the stacking order is circular: "
                + ", ".join(str(relations[i]) for i in range(n) if i not in done)
            )
        # Keep the instruction's own order among the ready ones.
        order.append(ready[0])
        done.add(ready[0])
    return [relations[i] for i in order]


def _beside_ideals(obj: ObjectState, base: ObjectState) -> list[Pose2]:
    """Table poses at OFF_GAP_M from base's footprint, the sides nearest the person first."""
    angles = [math.pi, 0.0, -math.pi / 2, -3 * math.pi / 4, -math.pi / 4, math.pi / 2]
    return [
        freespace.pose_at_gap(obj, base, angle=a, gap=OFF_GAP_M, yaw=obj.pose.yaw) for a in angles
    ]


def _to_table(scene: Scene, obj: ObjectState, accept=lambda c: True) -> ObjectState | None:
    """obj moved to the nearest free table spot beside the stack it stands in."""
    base = stack_bottom(scene, obj)
    return freespace.search(
        scene,
        obj.id,
        ideals=_beside_ideals(obj, base),
        accept=accept,
        on=None,
        excluded=[obj.pose],
        max_distance=0.35,
    )


def _square_yaws(target: ObjectState, base: ObjectState, turn: int = 0) -> list[float]:
    """Yaws square with base's, the one nearest target's own first; after a rejected
    proposal (``turn`` of them) a quarter turn more each time, so the fingers close along
    the other axis."""
    yaws = [wrap_angle(base.pose.yaw + k * math.pi / 2) for k in range(4)]
    yaws = sorted(yaws, key=lambda y: abs(wrap_angle(y - target.pose.yaw)))
    k = turn % len(yaws)
    return yaws[k:] + yaws[:k]


def _inner_half(container: ObjectState) -> tuple[float, float]:
    """Half extents of the container's inside: its footprint less the walls."""
    return (
        max(container.length / 2 - CONTAINER_WALL_M, 1e-4),
        max(container.width / 2 - CONTAINER_WALL_M, 1e-4),
    )


def inside_rim(points: np.ndarray, container: ObjectState) -> bool:
    """Whether points (N x 2, in T) lie inside the container's walls: an ellipse for a
    cylinder (a bowl, a mug), a rectangle for a box (a basket)."""
    c, s = math.cos(-container.pose.yaw), math.sin(-container.pose.yaw)
    d = np.asarray(points, float).reshape(-1, 2) - np.array([container.pose.x, container.pose.y])
    lx = c * d[:, 0] - s * d[:, 1]
    ly = s * d[:, 0] + c * d[:, 1]
    a, b = _inner_half(container)
    if container.shape == "cylinder":
        return bool(((lx / a) ** 2 + (ly / b) ** 2 <= 1.0 + 1e-9).all())
    return bool((np.abs(lx) <= a + 1e-9).all() and (np.abs(ly) <= b + 1e-9).all())


def fingers_inside(obj: ObjectState, container: ObjectState) -> bool:
    """Whether the RG2's open fingers around obj (at its pose) stay inside the walls."""
    return inside_rim(freespace.finger_rects(obj), container)


def _finger_span(obj: ObjectState) -> float:
    pads = freespace.finger_rects(obj)
    pts = pads.reshape(-1, 2)
    axis = obj.pose.yaw + (math.pi / 2 if freespace.closing_along_y(obj) else 0.0)
    u = np.array([math.cos(axis), math.sin(axis)])
    proj = pts @ u
    return float(proj.max() - proj.min())


def _into_container(
    scene: Scene, target: ObjectState, box: ObjectState, turn: int = 0
) -> ObjectState | Refusal:
    a, b = _inner_half(box)
    fits_any = False
    fingers_any = False

    def fits(cand: ObjectState) -> bool:
        # The SPEC's rim (the footprint inside the container's) and the real walls.
        return footprint_inside(cand, box) and inside_rim(cand.footprint(), box)

    def ok(cand: ObjectState) -> bool:
        return fits(cand) and fingers_inside(cand, box)

    ideals = []
    for yaw in _square_yaws(target, box, turn):
        cand = target.moved(Pose2(box.pose.x, box.pose.y, yaw), on=box.id)
        fits_any |= fits(cand)
        fingers_any |= ok(cand)
        ideals.append(cand.pose)
    inside = f"{2 * a * 100:.1f} x {2 * b * 100:.1f} cm inside its walls"
    if not fits_any:
        return Refusal(
            f"{target.id} ({target.length * 100:.1f} x {target.width * 100:.1f} cm) does not fit "
            f"inside {box.id}'s rim ({inside}); put it beside it, or in a larger container"
        )
    if not fingers_any:
        return Refusal(
            f"{target.id} fits in {box.id}, but the RG2's open fingers "
            f"({_finger_span(target) * 100:.1f} cm across) would hit {box.id}'s walls "
            f"({inside}) when letting go"
        )

    def region(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.hypot(x - box.pose.x, y - box.pose.y) <= math.hypot(box.length, box.width) / 2

    found = freespace.search(
        scene,
        target.id,
        ideals=ideals,
        accept=lambda c: ok(c),
        on=box.id,
        region=region,
        max_distance=math.hypot(box.length, box.width) / 2,
    )
    if found is None:
        held = [o.id for o in scene.resting_on(box.id) if o.id != target.id]
        return Refusal(
            f"no room left in {box.id} for {target.id}"
            + (
                f": {', '.join(held)} already take{'s' if len(held) == 1 else ''} it"
                if held
                else ""
            )
        )
    return found


def _on_top(
    scene: Scene, target: ObjectState, base: ObjectState, turn: int = 0
) -> ObjectState | Refusal:
    """target centred on base's top, square with it, if it stands there."""
    problems: list[str] = []
    for yaw in _square_yaws(target, base, turn):
        cand = target.moved(Pose2(base.pose.x, base.pose.y, yaw), on=base.id)
        trial = scene.replaced(cand)
        why = stack_problems(trial, ids=[cand.id])
        if why:
            problems.extend(p for p in why if p not in problems)
            continue
        return trial.get(cand.id)
    return Refusal(problems[0] if problems else f"{target.id} cannot stand on {base.id}")


def _on_support(scene: Scene, target: ObjectState, sup: ObjectState) -> ObjectState | Refusal:
    """target anywhere free over a plate or tray (one that may itself stand on a stack)."""
    rel = Relation("on", (target.id, sup.id))

    c, s = math.cos(-sup.pose.yaw), math.sin(-sup.pose.yaw)

    def region(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        dx, dy = x - sup.pose.x, y - sup.pose.y
        lx, ly = c * dx - s * dy, s * dx + c * dy
        return (np.abs(lx) <= sup.length / 2) & (np.abs(ly) <= sup.width / 2)

    found = freespace.search(
        scene,
        target.id,
        ideals=[Pose2(sup.pose.x, sup.pose.y, target.pose.yaw)],
        accept=lambda c: holds(scene.replaced(c), rel),
        on=sup.id,
        region=region,
        max_distance=math.hypot(sup.length, sup.width) / 2,
    )
    if found is None:
        return Refusal(f"no free place on {sup.id} for {target.id}")
    return scene.replaced(found).get(target.id)


class StackPlanner:
    """Proposes a stacking clause's moves in an order that can be carried out.

    Args:
        fallback: Plans the clause's other relations (left of, beside, on a plate...), on
            the scene once the objects in the way are moved aside; None: such a clause is
            refused.
    """

    name = "stacking"

    def __init__(
        self, fallback: Callable[[StepRequest], StepProposal | Refusal] | None = None
    ) -> None:
        self.fallback = fallback
        self.llm_calls = 0

    def propose(self, request: StepRequest) -> StepProposal | Refusal:
        """The clause's placements (bottom-up) and the objects moved out of their way."""
        scene = request.scene
        parsed = request.parsed
        relations = list(parsed.relations)
        for r in relations:
            for a in _rel_ids(scene, r):
                if not scene.has(a):
                    return Refusal(f"there is no object '{a}' on the table")
        stack = [r for r in relations if _is_stack_relation(scene, r)]
        plain = [r for r in relations if not _is_stack_relation(scene, r)]
        if plain and self.fallback is None:
            return Refusal(
                f"{plain[0]} cannot be planned together with stacking in one clause; "
                "say it as a separate clause ('..., then ...')"
            )
        # A stacking that already holds (a tower built part way, seen again after a
        # re-plan) costs nothing: its object stays where it is, while the rest is built.
        standing = [r for r in stack if r.name == "on" and holds(scene, r)]
        if standing and (plain or len(standing) < len(stack)):
            stack = [r for r in stack if r not in standing]
        order = _order(scene, [*plain, *stack])
        if isinstance(order, Refusal):
            return order
        moved = {_rel_ids(scene, r)[0] for r in [*plain, *stack]}
        working = scene
        aside: list[MovedAside] = []
        placements: list[Move] = []
        notes: list[str] = []

        # Where each of the clause's stacked objects comes in the order (plain ones first).
        turn = {_rel_ids(scene, r)[0]: i for i, r in enumerate(order) if r in stack}

        def clear_top(oid: str, why_word: str, now: int) -> Refusal | None:
            nonlocal working
            # What rests on oid must come off first: a bystander, or one of the clause's own
            # objects whose own placement comes later (a tower's top block sitting on its
            # base), which then goes to its goal from the table. Top-down, the highest first.
            riders = [
                o
                for o in above(working, oid)
                if o.id not in moved or turn.get(o.id, -1) > now
                if o.id not in {a.id for a in aside}
            ]
            riders.sort(key=lambda o: -o.z)
            for o in riders:
                spot = _to_table(working, working.get(o.id))
                if spot is None:
                    return Refusal(f"no free spot on the table to put {o.id} while {why_word}")
                under = working.get(o.id).on
                why = f"{o.id} was on {under}: it is moved out of the way so that {why_word}"
                if o.id in moved:
                    why += "; it goes to its own place after"
                aside.append(MovedAside(id=o.id, pose=spot.pose, on=None, why=why))
                working = working.replaced(spot)
            return None

        # Everything that must move out of the way, from the scene as it stands (the
        # aside moves happen before any of the clause's own).
        for i, r in enumerate(order):
            t, b = _rel_ids(scene, r)
            refused = clear_top(t, f"{t} can be picked up", i)
            if refused:
                return refused
            if r in stack and r.name == "on" and not working.get(b).support:
                refused = clear_top(b, f"{t} can go on {b}", i)
                if refused:
                    return refused
        if plain:
            # The other relations, planned on the cleared scene, move first: what they move
            # stands on the table, under anything this clause stacks.
            targets = tuple(dict.fromkeys(_rel_ids(scene, r)[0] for r in plain))
            sub = replace(
                request,
                scene=working,
                parsed=replace(parsed, relations=tuple(plain), moved=targets),
            )
            done = self.fallback(sub)
            if isinstance(done, Refusal):
                return done
            aside.extend(done.moved_aside)
            for a in done.moved_aside:
                working = working.replaced(working.get(a.id).moved(a.pose, on=a.on))
            for p in done.placements:
                working = working.replaced(working.get(p.id).moved(p.pose, on=p.on))
                placements.append(Move(p.id, p.pose, p.on))
            if done.notes:
                notes.append(done.notes)
        for r in [r for r in order if r in stack]:
            t, b = _rel_ids(working, r)
            target, base = working.get(t), working.get(b)
            if r.name == "off":
                if holds(working, r):
                    return Refusal(f"{t} is not on {b}: there is nothing to take off")
                placed = _to_table(
                    working, target, accept=lambda c, r=r, w=working: holds(w.replaced(c), r)
                )
                if placed is None:
                    return Refusal(f"no free spot on the table to take {t} off {b}")
                notes.append(f"{t} taken off {b} to the table")
            elif t == b:
                return Refusal(f"{t} cannot be put on itself")
            elif base.container:
                placed = _into_container(working, target, base, len(request.feedback))
                notes.append(f"{t} into {b}")
            elif base.support:
                placed = _on_support(working, target, base)
                notes.append(f"{t} on {b}")
            elif not base.is_stackable:
                return Refusal(
                    f"nothing can be put on {b}: a {base.shape} has no flat top to stack on"
                )
            else:
                placed = _on_top(working, target, base, len(request.feedback))
                notes.append(f"{t} on top of {b}")
            if isinstance(placed, Refusal):
                return placed
            working = working.replaced(placed)
            placements.append(Move(placed.id, placed.pose, placed.on))
        for r in relations:
            if not holds(working, r):
                return Refusal(f"{r} cannot hold together with the clause's other placements")
        problems = stack_problems(working, ids=[p.id for p in placements])
        if problems:
            return Refusal(problems[0])
        concerned = [*moved, *(a.id for a in aside)]
        invalid = validity_violations(scene, working, concerned=concerned)
        if invalid:
            return Refusal(f"no valid arrangement: {invalid[0]}")
        if len(placements) > 1 and any(r.name == "on" for r in stack):
            notes.insert(0, "in order: " + ", then ".join(p.id for p in placements))
        for a in aside:
            notes.append(a.why)
        return StepProposal(
            clause=request.clause,
            placements=tuple(placements),
            relations=parsed.relations,
            reference=None,
            notes="; ".join(notes),
            moved_aside=tuple(aside),
        )
