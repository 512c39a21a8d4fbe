"""Fuzz cases: random tabletop scenes, instructions, and the relations they must satisfy.

A case also carries the script of reply kinds the adversarial model answers with
(``twin.testing.adversary``); ``sample_placement`` finds a placement that is correct by
SPEC, for the adversary's correct replies and as the base of its wrong ones.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

from twin.cell import load_cell_config
from twin.relations import RELATIONS, Relation, check, gap, validity_violations
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.verification.margin import margin_check

# Reply kinds that must never end in an accepted step.
BAD_KINDS = (
    "not_json",
    "unknown_id",
    "nan",
    "pixels",
    "millimetres",
    "on_other",
    "overlap_reference",
    "off_table",
    "wrong_direction",
    "reference_moved",
    "bystander_moved",
    "invented_object",
)
KINDS = (*BAD_KINDS, "correct", "infeasible")
# Kinds whose reply is not JSON (NaN is no JSON number): retried within one round.
NOT_JSON_KINDS = ("not_json", "nan")
# A sampled correct placement keeps this footprint gap to every other object.
_MARGIN_M = 0.012
_SAMPLES = 800

# Objects random scenes are made of: label, shape, size.
_CATALOG = (
    ("carrot", "ellipsoid", (0.17, 0.04, 0.04)),
    ("potato", "ellipsoid", (0.09, 0.06, 0.05)),
    ("eggplant", "ellipsoid", (0.20, 0.07, 0.06)),
    ("pineapple", "cylinder", (0.10, 0.10, 0.20)),
    ("cup", "cylinder", (0.08, 0.08, 0.10)),
    ("block", "box", (0.05, 0.05, 0.05)),
    ("banana", "ellipsoid", (0.18, 0.04, 0.04)),
    ("lemon", "ellipsoid", (0.07, 0.05, 0.05)),
)
_SUPPORTS = (
    ("plate", "cylinder", (0.22, 0.22, 0.02)),
    ("bowl", "cylinder", (0.16, 0.16, 0.06)),
    ("tray", "box", (0.26, 0.18, 0.02)),
)
# How an instruction says each two-object relation the cases sample (the reader's phrasing).
PHRASES = {
    name: RELATIONS[name].said
    for name in ("left_of", "right_of", "in_front_of", "behind", "on", "beside", "near", "far_from")
}


@dataclass(frozen=True)
class FuzzStep:
    """One clause of a fuzz instruction and what a correct result satisfies."""

    # The clause's words.
    text: str
    # The relation it asks for (ids).
    relation: Relation
    # Ids allowed to move.
    moved: tuple[str, ...]


@dataclass(frozen=True)
class FuzzCase:
    """A scene, an instruction, and the reply kinds the adversary answers with, in order."""

    scene: Scene
    instruction: str
    steps: tuple[FuzzStep, ...]
    # Reply kinds per request (a retry of a bad JSON reply takes the next one); the last
    # one repeats when the script runs out.
    script: tuple[str, ...]


def random_scene(rng: random.Random, *, name: str = "fuzz") -> Scene:
    """Three to five objects and one support, placed without overlaps."""
    ws = Workspace(0.70, 0.50)
    picks = rng.sample(_CATALOG, rng.randint(2, 4))
    support = rng.choice(_SUPPORTS)
    objs: list[ObjectState] = []
    for label, shape, size in [support, *picks]:
        for _ in range(300):
            yaw = rng.uniform(-math.pi / 2, math.pi / 2) if shape != "cylinder" else 0.0
            o = ObjectState(
                id=label,
                label=label,
                shape=shape,
                size=size,
                pose=Pose2(rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), yaw),
                support=(label, shape, size) == support,
            )
            if ws.contains(o, tolerance=-0.01) and all(gap(o, p) > 0.04 for p in objs):
                objs.append(o)
                break
    return Scene(name=name, workspace=ws, objects=tuple(objs))


def _step_for(scene: Scene, rng: random.Random, target: str | None = None) -> FuzzStep:
    objs = [o for o in scene.objects if not o.support]
    supports = [o for o in scene.objects if o.support]
    a = scene.get(target) if target else rng.choice(objs)
    others = [o for o in scene.objects if o.id != a.id and o.on != a.id]
    names = list(PHRASES)
    if not supports:
        names.remove("on")
    name = rng.choice(names + ["between"] * (len(others) >= 2))
    if name == "on":
        b = rng.choice(supports)
        return FuzzStep(
            f"put the {a.label} on the {b.label}", Relation("on", (a.id, b.id)), (a.id,)
        )
    if name == "between":
        b, c = rng.sample(others, 2)
        return FuzzStep(
            f"put the {a.label} between the {b.label} and the {c.label}",
            Relation("between", (a.id, b.id, c.id)),
            (a.id,),
        )
    b = rng.choice(others)
    return FuzzStep(
        f"put the {a.label} {PHRASES[name]} the {b.label}", Relation(name, (a.id, b.id)), (a.id,)
    )


def make_cases(n: int, *, seed: int = 0, scenes: Sequence[Scene] = ()) -> list[FuzzCase]:
    """N fuzz cases over the given scenes and random ones, one or two steps each."""
    rng = random.Random(seed)
    cases = []
    for i in range(n):
        scene = (
            scenes[i % len(scenes)]
            if scenes and i % 2 == 0
            else random_scene(rng, name=f"fuzz_{i}")
        )
        first = _step_for(scene, rng)
        steps = [first]
        if rng.random() < 0.3:
            # "..., then <relation> the <other>": the same object again, the parser's elision.
            second = _step_for(scene, rng, target=first.relation.args[0])
            ref_words = second.text.split(" ", 3)[3]
            steps.append(FuzzStep(ref_words, second.relation, second.moved))
        script: list[str] = []
        for _ in steps:
            bad = rng.choices((0, 1, 2, 3), weights=(3, 3, 2, 2))[0]
            script += [rng.choice(BAD_KINDS) for _ in range(bad)] + ["correct"]
        instruction = ", then ".join(s.text for s in steps)
        cases.append(FuzzCase(scene, instruction, tuple(steps), tuple(script)))
    return cases


def _clear_of_others(after: Scene, obj: ObjectState) -> bool:
    for o in after.objects:
        if o.id == obj.id or o.id == obj.on or o.on == obj.id:
            continue
        if gap(obj, o) < _MARGIN_M:
            return False
    return True


@cache
def _position_error_m() -> float:
    return load_cell_config().verification.position_error_m


def sample_placement(
    scene: Scene,
    relation: Relation,
    rng: random.Random,
    *,
    moved: Sequence[str],
    avoid: Relation | None = None,
) -> tuple[str, Pose2, str | None] | None:
    """A goal (id, pose, support) for relation's first object that satisfies it and validity.

    Args:
        scene: The scene before the move.
        relation: What the goal must satisfy.
        rng: The random source.
        moved: Ids allowed to move (validity).
        avoid: A relation the goal must not satisfy (to make a surely wrong answer).
    """
    a = scene.get(relation.args[0])
    ws = scene.workspace
    support = scene.get(relation.args[1]) if relation.name == "on" else None
    for i in range(_SAMPLES):
        # Keep the object's rotation first; later, turn it too (a long object may fit only so).
        yaw = a.pose.yaw if i < _SAMPLES // 2 else rng.uniform(-math.pi / 2, math.pi / 2)
        if support is not None:
            r = 0.3 * min(support.length, support.width)
            pose = Pose2(
                support.pose.x + rng.uniform(-r, r), support.pose.y + rng.uniform(-r, r), yaw
            )
        else:
            pose = Pose2(
                rng.uniform(-ws.size_x / 2, ws.size_x / 2),
                rng.uniform(-ws.size_y / 2, ws.size_y / 2),
                yaw,
            )
        on = support.id if support is not None else None
        moved_obj = a.moved(pose, on=on)
        after = scene.replaced(moved_obj)
        if not ws.contains(moved_obj, tolerance=-0.01):
            continue
        if not check(after, relation).ok:
            continue
        # A correct reply holds by the cell's measured position error, as the twin
        # verifier's margin check asks (twin.verification.margin).
        margin = margin_check(scene, after, [relation], error_m=_position_error_m())
        if margin is not None and not margin.ok:
            continue
        if avoid is not None and check(after, avoid).ok:
            continue
        if validity_violations(scene, after, concerned=moved):
            continue
        if _clear_of_others(after, moved_obj):
            return a.id, pose, on
    return None
