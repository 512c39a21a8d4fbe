"""The paper's two baselines as StepPlanners: Random and Geometric.

Neither reads the relation: they only use the parser's reading of *which* objects a clause
moves (and, for Geometric, which it mentions). Their proposals are meant to be scored raw
(``twin bench`` runs them unverified by default, as the paper did).
"""

from __future__ import annotations

import hashlib
import math
import random
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from twin.geometry import point_in_polygon
from twin.plan import Move, Refusal, StepProposal, StepRequest
from twin.relations import resolve
from twin.scene import ObjectState, Pose2, Scene

# Gap between neighbouring footprints in the Geometric baseline's line, metres.
GEOMETRIC_GAP = 0.05


def half_extents(obj: ObjectState, yaw: float) -> tuple[float, float]:
    """Half the x and y extent of obj's footprint turned by yaw."""
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    return (obj.length * c + obj.width * s) / 2, (obj.length * s + obj.width * c) / 2


def support_under(scene: Scene, obj_id: str, x: float, y: float) -> str | None:
    """The support whose footprint holds (x, y): where an object put there would rest."""
    p = np.array([x, y])
    for o in scene.objects:
        if o.id != obj_id and o.support and o.on != obj_id and point_in_polygon(p, o.footprint()):
            return o.id
    return None


def _moved_or_refusal(request: StepRequest) -> tuple[str, ...] | Refusal:
    parsed = request.parsed
    if parsed.error:
        return Refusal(parsed.error)
    moved = tuple(i for i in parsed.moved if request.scene.has(i))
    if not moved:
        return Refusal("the instruction names no object of the scene to move")
    return moved


def _stable_seed(*parts: object) -> int:
    text = "\x1f".join(str(p) for p in parts)
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "big")


@dataclass
class RandomPlanner:
    """The paper's Random baseline: each moved object to a uniformly random pose.

    The pose is random but keeps the footprint inside the workspace (free or not: it may
    overlap anything). An object whose centre lands on a support rests on it. The draw
    depends only on the seed, the scene, the clause and the round, not on task order.
    """

    # Seed of the draws.
    seed: int = 0
    name: str = "random"

    def propose(self, request: StepRequest) -> StepProposal | Refusal:
        moved = _moved_or_refusal(request)
        if isinstance(moved, Refusal):
            return moved
        rng = random.Random(
            _stable_seed(
                self.seed,
                request.scene.name,
                request.instruction,
                request.clause,
                len(request.feedback),
            )
        )
        ws = request.scene.workspace
        scene = request.scene
        placements = []
        for oid in moved:
            obj = scene.get(oid)
            yaw = rng.uniform(-math.pi, math.pi)
            hx, hy = half_extents(obj, yaw)
            x = rng.uniform(-1, 1) * max(0.0, ws.size_x / 2 - hx)
            y = rng.uniform(-1, 1) * max(0.0, ws.size_y / 2 - hy)
            on = support_under(scene, oid, x, y)
            placements.append(Move(oid, Pose2(x, y, yaw), on))
            scene = scene.replaced(obj.moved(Pose2(x, y, yaw), on=on))
        return StepProposal(
            clause=request.clause,
            placements=tuple(placements),
            relations=request.parsed.relations,
            notes=f"random poses (seed {self.seed})",
        )


def _mentioned(scene: Scene, request: StepRequest, moved: Sequence[str]) -> list[str]:
    out: list[str] = []
    for r in request.parsed.relations:
        for arg in r.args:
            for o in resolve(scene, arg):
                if o.id not in moved and o.id not in out:
                    out.append(o.id)
    return out


@dataclass
class GeometricPlanner:
    """The paper's Geometric baseline: the relevant objects in a horizontal line.

    The first object the clause mentions but does not move is the anchor and stays; the
    moved objects follow it along +x (or -x where the workspace ends) at yaw 0, with a
    fixed gap between footprints and every centre on the anchor's y. With no anchor the
    first moved object starts the line where it is.
    """

    # Gap between neighbouring footprints, metres.
    gap: float = GEOMETRIC_GAP
    name: str = "geometric"

    def propose(self, request: StepRequest) -> StepProposal | Refusal:
        moved = _moved_or_refusal(request)
        if isinstance(moved, Refusal):
            return moved
        scene = request.scene
        ws = scene.workspace
        refs = _mentioned(scene, request, moved)
        objs = [scene.get(i) for i in moved]
        if refs:
            anchor = scene.get(refs[0])
            line = objs
        else:
            anchor = objs[0]
            line = objs[1:]
        y_anchor = anchor.pose.y
        ax, _ = half_extents(anchor, anchor.pose.yaw)
        lengths = [o.length for o in line]
        span = sum(lengths) + self.gap * len(line)
        room_right = ws.size_x / 2 - (anchor.pose.x + ax)
        room_left = (anchor.pose.x - ax) + ws.size_x / 2
        side = 1.0 if span <= room_right or room_right >= room_left else -1.0
        placements = []
        if not refs:
            placements.append(Move(anchor.id, Pose2(anchor.pose.x, y_anchor, 0.0), None))
        edge = anchor.pose.x + side * ax
        for o in line:
            x = edge + side * (self.gap + o.length / 2)
            edge = x + side * o.length / 2
            hx, hy = o.length / 2, o.width / 2
            x = min(max(x, -ws.size_x / 2 + hx), ws.size_x / 2 - hx)
            y = min(max(y_anchor, -ws.size_y / 2 + hy), ws.size_y / 2 - hy)
            placements.append(Move(o.id, Pose2(x, y, 0.0), support_under(scene, o.id, x, y)))
        return StepProposal(
            clause=request.clause,
            placements=tuple(placements),
            relations=request.parsed.relations,
            notes=f"a line from {anchor.id}, gap {self.gap:.2f} m",
        )
