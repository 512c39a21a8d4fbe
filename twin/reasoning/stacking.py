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
from twin.relations import Relation, fits_inside, holds, inside_inner, validity_violations
from twin.scene import ObjectState, Pose2, Scene
from twin.verification.stability import above, stack_bottom, stack_problems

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
            # Whatever the clause moves off the top of this object goes first, unless it
            # goes back onto this object (it is moved aside, then put on it up there).
            for o in above(scene, a[0]):
                after[i] |= {
                    j
                    for j in target_of.get(o.id, [])
                    if j != i and not (relations[j].name == "on" and ids[j][1] == a[0])
                }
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


# Least clearance of a spot on the table after one, two rejected rounds (the RG2's open
# fingers and the carried object need about 2 cm beside a neighbour; offline.py's retries).
TABLE_RETRY_CLEARANCES = (0.025, 0.04)


def _to_table(
    scene: Scene, obj: ObjectState, accept=lambda c: True, rejected: int = 0
) -> ObjectState | None:
    """obj moved to the nearest free table spot beside the stack it stands in; after
    ``rejected`` rounds the verifier turned down, farther from its neighbours (at the
    least clearance where no spot keeps the wider one)."""
    base = stack_bottom(scene, obj)
    clearances = (freespace.MIN_CLEARANCE, *TABLE_RETRY_CLEARANCES)
    for clearance in dict.fromkeys(
        (clearances[min(rejected, len(clearances) - 1)], freespace.MIN_CLEARANCE)
    ):
        spot = freespace.search(
            scene,
            obj.id,
            ideals=_beside_ideals(obj, base),
            accept=accept,
            on=None,
            excluded=[obj.pose],
            max_distance=0.35,
            min_clearance=clearance,
        )
        if spot is not None:
            return spot
    return None


def _square_yaws(target: ObjectState, base: ObjectState, turn: int = 0) -> list[float]:
    """Yaws square with base's, the one nearest target's own first; after a rejected
    proposal (``turn`` of them) a quarter turn more each time, so the fingers close along
    the other axis."""
    yaws = [wrap_angle(base.pose.yaw + k * math.pi / 2) for k in range(4)]
    yaws = sorted(yaws, key=lambda y: abs(wrap_angle(y - target.pose.yaw)))
    k = turn % len(yaws)
    return yaws[k:] + yaws[:k]


def _inner_half(container: ObjectState) -> tuple[float, float]:
    """Half extents of the container's inside: its footprint less its walls (SPEC `wall`)."""
    return (
        max(container.length / 2 - container.wall, 1e-4),
        max(container.width / 2 - container.wall, 1e-4),
    )


def inside_rim(points: np.ndarray, container: ObjectState) -> bool:
    """Whether points (N x 2, in T) lie inside the container's walls: an ellipse for a
    cylinder (a bowl, a mug), a rectangle for a box (a basket)."""
    return inside_inner(points, container)


def fingers_inside(obj: ObjectState, container: ObjectState) -> bool:
    """Whether the RG2's fingers around obj (at its pose), opened to let it go, stay
    inside the walls along one of the closing axes motion may grasp it by."""
    return any(
        inside_rim(
            freespace.finger_rects(
                obj,
                along_y=along_y,
                offset=freespace.RELEASE_OFFSET,
                margin=freespace.FINGER_MARGIN,  # the collision checker's padding
            ),
            container,
        )
        for along_y in freespace.grasp_axes(obj)
    )


def _drops_in(obj: ObjectState, container: ObjectState) -> bool:
    """Whether obj may be let go above the rim: a short drop onto the floor."""
    return freespace.release_drop(obj, container) <= freespace.MAX_RELEASE_DROP_M


def _finger_span(obj: ObjectState) -> float:
    pads = freespace.finger_rects(obj)
    pts = pads.reshape(-1, 2)
    axis = obj.pose.yaw + (math.pi / 2 if freespace.closing_along_y(obj) else 0.0)
    u = np.array([math.cos(axis), math.sin(axis)])
    proj = pts @ u
    return float(proj.max() - proj.min())


def _pack_offsets(box: ObjectState, objs: Sequence[ObjectState]) -> list[list[tuple[float, float]]]:
    """Layouts to try for several objects going into one container, each a list of
    offsets (in T) of their ideal spots from its centre: in a row along each of its axes
    (each turned narrow side along the row, spread over the slack), then on a ring, each
    as far out as its own size lets it."""
    a, b = _inner_half(box)
    n = len(objs)
    c, s = math.cos(box.pose.yaw), math.sin(box.pose.yaw)
    out = []
    for along_x in (True, False) if a >= b else (False, True):
        half = a if along_x else b
        sizes = [min(o.length, o.width) for o in objs]
        total = sum(sizes)
        # The row's spots: packed from one wall to the other, spread over the slack.
        slack = max(0.0, 2 * half - total) / (n + 1)
        pos, spots = -half, []
        for size in sizes:
            pos += slack
            spots.append(pos + size / 2)
            pos += size
        layout = []
        for d in spots:
            lx, ly = (d, 0.0) if along_x else (0.0, d)
            layout.append((c * lx - s * ly, s * lx + c * ly))
        out.append(layout)
    if n >= 3:
        # A grid over the floor, its spots at the cells' centres: none against a wall, where
        # the RG2's housing and the wrist camera above it have the least room.
        cols = math.ceil(math.sqrt(n)) if a >= b else math.ceil(n / math.ceil(math.sqrt(n)))
        rows = math.ceil(n / cols)
        layout = []
        for k in range(n):
            i, j = k % cols, k // cols
            lx = -a + (2 * i + 1) * a / cols
            ly = b - (2 * j + 1) * b / rows
            layout.append((c * lx - s * ly, s * lx + c * ly))
        out.append(layout)
    for phase in (math.pi / 2, 0.0):
        layout = []
        for k, o in enumerate(objs):
            th = phase + 2 * math.pi * k / n
            r = max(0.0, min(a, b) - max(o.length, o.width) / 2 - 0.003)
            lx, ly = r * math.cos(th) * a / min(a, b), r * math.sin(th) * b / min(a, b)
            layout.append((c * lx - s * ly, s * lx + c * ly))
        out.append(layout)
    return out


def _pack(
    scene: Scene,
    objs: Sequence[ObjectState],
    box: ObjectState,
    turn: int = 0,
    *,
    clearance: float = freespace.MIN_CLEARANCE,
) -> list[ObjectState] | Refusal:
    """Several objects placed into one container together: the first layout of
    ``_pack_offsets`` in which every one of them finds its place (one by one, as
    ``_into_container`` places it), else the refusal of the best try."""
    best: Refusal | None = None
    layouts = _pack_offsets(box, objs)
    # After a rejected round the next layout comes first (the rejected one last): a layout
    # whose placement the robot could not make is not proposed again first.
    k = turn % len(layouts) if layouts else 0
    for layout in layouts[k:] + layouts[:k]:
        working, placed = scene, []
        for obj, offset in zip(objs, layout, strict=True):
            got = _into_container(
                working, working.get(obj.id), box, turn, offset=offset, clearance=clearance
            )
            if isinstance(got, Refusal):
                best = best or got
                break
            working = working.replaced(got)
            placed.append(working.get(obj.id))
        else:
            return placed
    return best if best is not None else Refusal(f"no room in {box.id}")


def _into_container(
    scene: Scene,
    target: ObjectState,
    box: ObjectState,
    turn: int = 0,
    *,
    offset: tuple[float, float] = (0.0, 0.0),
    clearance: float = freespace.MIN_CLEARANCE,
    grid_step: float = freespace.GRID_STEP,
) -> ObjectState | Refusal:
    """target into the container, its ideal spot the centre (or ``offset`` from it), kept
    ``clearance`` from what the container already holds."""
    a, b = _inner_half(box)
    fits_any = False
    fingers_any = False

    def fits(cand: ObjectState) -> bool:
        # SPEC: its real outline inside the inner outline (round in round).
        return fits_inside(cand, box)

    def ok(cand: ObjectState) -> bool:
        # The open fingers fit inside the walls at the floor, or it is let go from just
        # above the rim (motion does the same) and settles on the floor.
        return fits(cand) and (fingers_inside(cand, box) or _drops_in(cand, box))

    ideals = []
    for yaw in _square_yaws(target, box, turn):
        cand = target.moved(Pose2(box.pose.x, box.pose.y, yaw), on=box.id)
        fits_any |= fits(cand)
        fingers_any |= ok(cand)
        ideals.append(Pose2(box.pose.x + offset[0], box.pose.y + offset[1], yaw))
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

    # A centre that fits lies inside the inner outline, for a box at least the object's
    # narrower half from its walls (a necessary test: it only spares the search's tests).
    inset = min(target.length, target.width) / 2 if box.shape == "box" else 0.0
    ca, sa = math.cos(-box.pose.yaw), math.sin(-box.pose.yaw)

    def region(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        dx, dy = x - box.pose.x, y - box.pose.y
        lx, ly = ca * dx - sa * dy, sa * dx + ca * dy
        if box.shape == "box":
            return (np.abs(lx) <= a - inset + 1e-9) & (np.abs(ly) <= b - inset + 1e-9)
        return (lx / a) ** 2 + (ly / b) ** 2 <= 1.0 + 1e-9

    found = freespace.search(
        scene,
        target.id,
        ideals=ideals,
        accept=lambda c: ok(c),
        on=box.id,
        region=region,
        max_distance=math.hypot(box.length, box.width) / 2,
        min_clearance=clearance,
        grid_step=grid_step,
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


# Contents of a container that fit in beside what it holds only closer than the twin's
# clearance would fit there touching: within this gap, on a grid this fine.
TOUCHING_M = 0.001
TOUCHING_GRID_M = 0.002


def fit_only_touching(scene: Scene, targets: Sequence[str], box_id: str) -> bool:
    """Whether the clause's objects would go into the container beside what it already
    holds were they allowed to touch it and each other (let go above the rim they settle
    against one another), though not at the twin's clearance: the need to take the
    contents out is then the twin's margins, not the container's room (SPEC "Making room":
    refuse rather than move a bystander that need not move).

    Each object in turn goes to the free spot nearest one side or corner of the inside
    (packed against it), in the clause's order and reversed; True as soon as one packing
    takes them all. A packing this misses only keeps the making-room step's answer.
    """
    box = scene.get(box_id)
    objs = [scene.get(t) for t in dict.fromkeys(targets) if scene.has(t)]
    if not box.container or not objs or not scene.resting_on(box_id):
        return False
    a, b = _inner_half(box)
    c, s = math.cos(box.pose.yaw), math.sin(box.pose.yaw)

    def anchor(obj: ObjectState, i: int, j: int) -> tuple[float, float]:
        # Where obj, square with the box in the yaw nearest its own, touches that side.
        rel = _square_yaws(obj, box)[0] - box.pose.yaw
        ex = abs(math.cos(rel)) * obj.length / 2 + abs(math.sin(rel)) * obj.width / 2
        ey = abs(math.sin(rel)) * obj.length / 2 + abs(math.cos(rel)) * obj.width / 2
        lx, ly = i * max(a - ex, 0.0), j * max(b - ey, 0.0)
        return (c * lx - s * ly, s * lx + c * ly)

    sides = [(i, j) for i in (-1, 0, 1) for j in (-1, 0, 1)]
    for order in (objs, objs[::-1]) if len(objs) > 1 else (objs,):
        for i, j in sides:
            working = scene
            for obj in order:
                got = _into_container(
                    working,
                    working.get(obj.id),
                    box,
                    offset=anchor(obj, i, j),
                    clearance=TOUCHING_M,
                    grid_step=TOUCHING_GRID_M,
                )
                if isinstance(got, Refusal):
                    break
                working = working.replaced(got)
            else:
                return True
    return False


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
        # A pair whose base the clause still moves is not standing: it is built again there.
        standing = [r for r in stack if r.name == "on" and holds(scene, r)]
        while True:
            moving = {_rel_ids(scene, r)[0] for r in stack if r not in standing}
            kept = [r for r in standing if _rel_ids(scene, r)[1] not in moving]
            if kept == standing:
                break
            standing = kept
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
            holder = working.get(oid)
            if holder.container and riders and oid in moved and why_word.endswith("picked up"):
                # Taking a container's contents out, unasked, and leaving them behind is
                # not what "move the bowl" means; carrying them along is not planned yet.
                held = ", ".join(o.id for o in riders)
                return Refusal(
                    f"{oid} holds {held}: the twin does not yet carry a container's contents "
                    f"with it; take {held} out first, then move {oid}"
                )
            for o in riders:
                spot = _to_table(working, working.get(o.id), rejected=len(request.feedback))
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
        packed: dict[str, ObjectState] = {}
        for r in [r for r in order if r in stack]:
            t, b = _rel_ids(working, r)
            target, base = working.get(t), working.get(b)
            if r.name == "off":
                if holds(scene, r):
                    return Refusal(f"{t} is not on {b}: there is nothing to take off")
                if holds(working, r):
                    # The clause's other relations already took it off (office-08: "take
                    # the highlighter out of the tray and put it beside the notes").
                    continue
                if any(
                    q in stack
                    and q.name == "on"
                    and _rel_ids(working, q)[0] == t
                    and _rel_ids(working, q)[1] != b
                    for q in order
                ):
                    # The clause puts it on another support later ("take the sandwich off
                    # the plate and put it in the basket"): that placement takes it off, and
                    # an object is placed once per step. The end check below confirms it.
                    continue
                placed = _to_table(
                    working,
                    target,
                    accept=lambda c, r=r, w=working: holds(w.replaced(c), r),
                    rejected=len(request.feedback),
                )
                if placed is None:
                    return Refusal(f"no free spot on the table to take {t} off {b}")
                notes.append(f"{t} taken off {b} to the table")
            elif t == b:
                return Refusal(f"{t} cannot be put on itself")
            elif base.container:
                if t not in packed:
                    # Every object of the clause going into this container, packed together.
                    group = [
                        working.get(_rel_ids(working, q)[0])
                        for q in order
                        if q in stack and q.name == "on" and _rel_ids(working, q)[1] == b
                    ]
                    if len(group) > 1:
                        got = _pack(working, group, base, len(request.feedback))
                        if isinstance(got, Refusal):
                            return got
                        packed.update({o.id: o for o in got})
                placed = (
                    packed[t]
                    if t in packed
                    else _into_container(working, target, base, len(request.feedback))
                )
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
