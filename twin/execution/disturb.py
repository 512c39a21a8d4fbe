"""Disturbances for the simulated cell, so that the closed loop's recovery is tested.

A disturbance makes the simulated table disagree with the plan, once: an object nudged
after a pick-and-place (a person bumps it), a grasp that slips as the object is lifted
(it drops back near where it was taken), or an object taken away after a pick-and-place. Written on the
command line as ``nudge:ID:DX:DY`` (metres), ``slip:ID``, ``remove:ID`` or ``random:SEED``.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace

import numpy as np

from twin.errors import ConfigError
from twin.geometry import point_in_polygon, polygon_gap
from twin.scene import Pose2, Scene

KINDS = ("nudge", "slip", "remove")
# Random nudges are this long (metres): clearly beyond the loop's tolerance.
RANDOM_NUDGE_M = (0.03, 0.08)
# A nudged object keeps this gap to every other footprint and stays on the table.
NUDGE_CLEARANCE_M = 0.01


@dataclass(frozen=True)
class Disturbance:
    """One disagreement between the simulated table and the plan."""

    # "nudge", "slip" or "remove".
    kind: str
    # The object it happens to.
    object_id: str
    # The nudge in T, metres (nudge only).
    dx: float = 0.0
    dy: float = 0.0
    # After which pick-and-place (0-based) a nudge or removal happens; a slip happens at
    # the first grasp of its object.
    after_pick: int = 0
    # The seed it was drawn with (random:SEED), else None: a drawn nudge may turn to fit.
    seed: int | None = None

    @property
    def distance_m(self) -> float:
        """How far the object is moved (nudge); a slip or removal has no set distance."""
        return math.hypot(self.dx, self.dy)

    def describe(self) -> str:
        if self.kind == "nudge":
            return (
                f"{self.object_id} nudged by ({self.dx * 100:+.1f}, {self.dy * 100:+.1f}) cm "
                f"after pick-and-place {self.after_pick + 1}"
            )
        if self.kind == "slip":
            return f"the grasp of {self.object_id} slips as it is lifted"
        return f"{self.object_id} removed after pick-and-place {self.after_pick + 1}"

    def to_json(self) -> dict:
        return {
            "kind": self.kind,
            "id": self.object_id,
            "dx": round(self.dx, 4),
            "dy": round(self.dy, 4),
            "after_pick": self.after_pick,
            "seed": self.seed,
        }


def parse_disturbance(spec: str) -> Disturbance | int:
    """A ``--disturb`` value: a Disturbance, or the seed of ``random:SEED``.

    Raises:
        ConfigError: the spec is malformed (the message shows the accepted forms).
    """
    forms = "give nudge:ID:DX:DY (metres), slip:ID, remove:ID or random:SEED"
    parts = spec.strip().split(":")
    kind = parts[0]
    try:
        if kind == "random" and len(parts) == 2:
            return int(parts[1])
        if kind == "nudge" and len(parts) == 4 and parts[1]:
            dx, dy = float(parts[2]), float(parts[3])
            if not (math.isfinite(dx) and math.isfinite(dy)) or math.hypot(dx, dy) > 0.5:
                raise ConfigError(
                    f"--disturb {spec!r}: a nudge is in metres and at most 0.5 m; {forms}"
                )
            return Disturbance("nudge", parts[1], dx, dy)
        if kind in ("slip", "remove") and len(parts) == 2 and parts[1]:
            return Disturbance(kind, parts[1])
    except ValueError:
        pass
    raise ConfigError(f"--disturb {spec!r} is not a disturbance: {forms}")


def check_disturbance(d: Disturbance, scene: Scene, picked: list[str]) -> None:
    """Raise ConfigError unless d can happen in this run (its object exists, a slip's is picked)."""
    if not scene.has(d.object_id):
        raise ConfigError(
            f"--disturb: the scene has no object '{d.object_id}'; it has: {', '.join(scene.ids)}"
        )
    if d.kind == "slip" and d.object_id not in picked:
        raise ConfigError(
            f"--disturb slip:{d.object_id}: the plan never grasps {d.object_id}; "
            f"it picks: {', '.join(picked) or 'nothing'}"
        )


def random_disturbance(seed: int, scene: Scene, picked: list[str]) -> Disturbance:
    """A disturbance drawn with this seed for a run that picks ``picked`` (in order).

    A nudge (3-8 cm) or a removal hits the object just placed (7 times in 10) or another
    one; a slip drops one of the picked objects. A nudge's direction is turned, when it is
    applied, until the object stays on the table and clear of the others (see ``fitted``).
    """
    rng = random.Random(seed)
    kind = rng.choice(KINDS)
    if kind == "slip" and picked:
        victim = rng.choice(picked)
        return Disturbance("slip", victim, after_pick=picked.index(victim), seed=seed)
    after = rng.randrange(len(picked)) if picked else 0
    movable = [o.id for o in scene.objects if not _carries(scene, o.id)] or scene.ids
    target = picked[after] if picked and rng.random() < 0.7 else rng.choice(movable)
    if kind != "nudge":
        return Disturbance("remove", target, after_pick=after, seed=seed)
    r, a = rng.uniform(*RANDOM_NUDGE_M), rng.uniform(-math.pi, math.pi)
    return Disturbance("nudge", target, r * math.cos(a), r * math.sin(a), after, seed=seed)


def fitted(scene: Scene, d: Disturbance) -> Disturbance:
    """A drawn nudge turned (and resized within RANDOM_NUDGE_M) until it fits this scene.

    A nudge given explicitly, or one that fits already, is returned as it is.
    """
    if d.kind != "nudge" or d.seed is None or _nudge_fits(scene, d):
        return d
    rng = random.Random(d.seed + 1)
    for _ in range(200):
        r, a = rng.uniform(*RANDOM_NUDGE_M), rng.uniform(-math.pi, math.pi)
        turned = replace(d, dx=r * math.cos(a), dy=r * math.sin(a))
        if _nudge_fits(scene, turned):
            return turned
    return d


def _carries(scene: Scene, object_id: str) -> bool:
    return any(o.on == object_id for o in scene.objects)


def _nudge_fits(scene: Scene, d: Disturbance) -> bool:
    try:
        moved = nudged(scene, d)
    except ConfigError:
        return False
    obj = moved.get(d.object_id)
    half_x, half_y = scene.workspace.size_x / 2, scene.workspace.size_y / 2
    fp = obj.footprint()
    if (abs(fp[:, 0]) > half_x - NUDGE_CLEARANCE_M).any():
        return False
    if (abs(fp[:, 1]) > half_y - NUDGE_CLEARANCE_M).any():
        return False
    return all(
        polygon_gap(fp, o.footprint()) > NUDGE_CLEARANCE_M
        for o in moved.objects
        if o.id != obj.id and o.on != obj.id and obj.on != o.id
    )


def nudged(scene: Scene, d: Disturbance) -> Scene:
    """The scene with d's object (and what rests on it) shifted by (dx, dy).

    It stays on its support only while its centre is still over the support.

    Raises:
        ConfigError: the scene has no such object.
    """
    if not scene.has(d.object_id):
        raise ConfigError(f"--disturb: no object '{d.object_id}' to nudge")
    obj = scene.get(d.object_id)
    shifted = [obj] + [o for o in scene.objects if o.on == obj.id]
    moved = []
    for o in shifted:
        pose = Pose2(o.pose.x + d.dx, o.pose.y + d.dy, o.pose.yaw)
        on = o.on
        if o.id == obj.id and on is not None:
            sup = scene.get(on)
            if not point_in_polygon(np.array([pose.x, pose.y]), sup.footprint()):
                on = None
        moved.append(o.moved(pose, on=on))
    return scene.replaced(*moved)


def removed(scene: Scene, object_id: str) -> Scene:
    """The scene without the object (what rested on it now rests on the table)."""
    objects = tuple(
        o if o.on != object_id else o.moved(o.pose, on=None)
        for o in scene.objects
        if o.id != object_id
    )
    return replace(scene, objects=objects)
