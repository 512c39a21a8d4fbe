"""The adversarial model: a careless or confused LLM's answers to the placement prompt.

``Adversary`` answers each request of ``LLMPlanner`` with the next reply kind of its
case's script: prose instead of JSON, unknown ids, NaN, pixels, millimetres, an object on
top of another, off the table, the wrong direction, the reference or a bystander moved,
an invented object, or a correct answer. It follows the scene from step to step (its last
answer to a step is the one the pipeline accepted when the next step's request comes).
"""

from __future__ import annotations

import json
import random
import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from twin.relations import Relation
from twin.scene import Pose2, Scene
from twin.testing.fuzz_cases import NOT_JSON_KINDS, PHRASES, FuzzCase, FuzzStep, sample_placement

_OPPOSITE = {
    "left_of": "right_of",
    "right_of": "left_of",
    "in_front_of": "behind",
    "behind": "in_front_of",
    "on": "beside",
    "beside": "far_from",
    "near": "far_from",
    "far_from": "near",
}
_PROSE = (
    "Sure! I would put the {a} a little to the side of the {b}.",
    "The {a} should go {w} the {b}. Coordinates: x=0.1, y=0.0",
    '{{"placements": [{{"id": "{a}", "x": 0.1, "y":',
    "I cannot see the table clearly; please describe it again.",
    "placements: {a} -> (0.10, 0.05)",
)


def _placement(oid: str, x: float, y: float, yaw_deg: float, on: str | None) -> dict:
    return {"id": oid, "x": x, "y": y, "yaw_deg": yaw_deg, "on": on}


def _reply(placements: list[dict], relation: Relation, note: str) -> str:
    return json.dumps(
        {"placements": placements, "relations": [relation.to_list()], "reasoning": note}
    )


@dataclass
class Adversary:
    """The answers of one case, request by request (the state of a scripted model)."""

    case: FuzzCase
    rng: random.Random
    # The reply kinds sent, in order.
    sent: list[str] = field(default_factory=list)
    # Per step: the kind of the last placement reply (the accepted one, in an ok plan).
    last_kind: list[str] = field(default_factory=list)
    # Per step: the kinds of the replies that were JSON, i.e. one per proposal round.
    rounds: list[list[str]] = field(default_factory=list)
    # Replies for which no correct placement could be sampled.
    infeasible: int = 0
    _scene: Scene | None = None
    _clauses: list[str] = field(default_factory=list)
    _last_goal: tuple[str, Pose2, str | None] | None = None

    def __post_init__(self) -> None:
        self._scene = self.case.scene

    def _step_index(self, clause: str) -> int:
        if clause not in self._clauses:
            if self._clauses and self._last_goal is not None:
                # The pipeline moved on: our last answer for the previous step was accepted.
                oid, pose, on = self._last_goal
                self._scene = self._scene.replaced(self._scene.get(oid).moved(pose, on=on))
            self._clauses.append(clause)
            self.last_kind.append("")
            self.rounds.append([])
            self._last_goal = None
        return min(self._clauses.index(clause), len(self.case.steps) - 1)

    def _next_kind(self) -> str:
        i = len(self.sent)
        script = self.case.script
        kind = script[i] if i < len(script) else script[-1]
        self.sent.append(kind)
        return kind

    def answer(self, *, system: str | None, messages: Sequence[dict], schema: dict | None) -> str:
        """The reply text to one request of LLMPlanner (placement or objects-involved)."""
        del system
        first = messages[0]["content"] if messages else ""
        props = (schema or {}).get("properties", {})
        if "placements" not in props:
            # Prompt 1 (objects involved): answer it truthfully; the fuzz is about placements.
            step = self.case.steps[min(len(self._clauses), len(self.case.steps) - 1)]
            objs = list(step.relation.args)
            others = [o for o in self.case.scene.ids if o not in objs]
            return json.dumps({"objects": objs, "moved": list(step.moved), "others": others})
        m = re.search(r"Do only this step now: (.*)", first)
        clause = m.group(1).strip() if m else self.case.instruction
        index = self._step_index(clause)
        step = self.case.steps[index]
        kind = self._next_kind()
        text, goal = self._attack(kind, step)
        if kind == "correct":
            self._last_goal = goal
            if goal is None:
                # No correct placement exists that the sampler found: the reply leaves the
                # object where it is (it must be refused), and is not counted as correct.
                kind = self.sent[-1] = "infeasible"
                self.infeasible += 1
        self.last_kind[index] = kind
        if kind not in NOT_JSON_KINDS:
            self.rounds[index].append(kind)
        return text

    def _attack(self, kind: str, step: FuzzStep) -> tuple[str, tuple | None]:
        scene, rng, rel = self._scene, self.rng, step.relation
        a = scene.get(rel.args[0])
        b = scene.get(rel.args[1]) if len(rel.args) > 1 else a
        good = sample_placement(scene, rel, rng, moved=step.moved)
        oid, pose, on = good if good else (a.id, a.pose, a.on)
        yaw = pose.yaw_deg
        base = _placement(oid, pose.x, pose.y, yaw, on)
        if kind == "correct":
            return _reply([base], rel, "correct"), good
        if kind == "not_json":
            return rng.choice(_PROSE).format(
                a=a.label, b=b.label, w=PHRASES.get(rel.name, "near")
            ), None
        if kind == "unknown_id":
            fake = rng.choice([f"{a.id}_7", "object_1", "the " + a.label + "s"])
            return _reply([{**base, "id": fake}], rel, "renamed"), None
        if kind == "nan":
            key = rng.choice(["x", "y", "yaw_deg"])
            return _reply([{**base, key: float("nan")}], rel, "nan"), None
        if kind == "pixels":
            px = {**base, "x": round(320 + 900 * pose.x), "y": round(240 - 900 * pose.y)}
            return _reply([px], rel, "pixels"), None
        if kind == "millimetres":
            return _reply([{**base, "x": pose.x * 1000, "y": pose.y * 1000}], rel, "mm"), None
        if kind == "on_other":
            others = [o for o in scene.objects if o.id != a.id and not o.support] or [b]
            o = rng.choice(others)
            return _reply(
                [_placement(a.id, o.pose.x, o.pose.y, yaw, rng.choice([None, o.id]))], rel, "on top"
            ), None
        if kind == "overlap_reference":
            dx, dy = rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02)
            x, y = b.pose.x + dx, b.pose.y + dy
            if rel.name == "on":  # half on the support, half off: centre beyond its rim
                x = b.pose.x + b.length / 2 + 0.01
            return _reply([_placement(a.id, x, y, yaw, None)], rel, "overlap"), None
        if kind == "off_table":
            sx, sy = scene.workspace.size_x / 2, scene.workspace.size_y / 2
            x, y = rng.choice(
                [
                    (sx + rng.uniform(0.02, 0.3), pose.y),
                    (pose.x, -sy - rng.uniform(0.02, 0.3)),
                    (-sx - 0.05, sy + 0.05),
                ]
            )
            return _reply([_placement(a.id, x, y, yaw, None)], rel, "off"), None
        if kind == "wrong_direction":
            name = _OPPOSITE.get(rel.name, "far_from")
            wrong = Relation(name, rel.args[:2])
            bad = sample_placement(scene, wrong, rng, moved=step.moved, avoid=rel)
            if bad is None:
                # No surely-wrong spot on the table: a spot off it, still claiming the relation.
                x = -(scene.workspace.size_x / 2 + 0.08)
                return _reply([_placement(a.id, x, a.pose.y, yaw, None)], rel, "off"), None
            boid, bpose, bon = bad
            return _reply(
                [_placement(boid, bpose.x, bpose.y, bpose.yaw_deg, bon)], rel, "wrong"
            ), None
        if kind in ("reference_moved", "bystander_moved"):
            pool = (
                [scene.get(x) for x in rel.args[1:]]
                if kind == "reference_moved"
                else [o for o in scene.objects if o.id not in rel.args]
            )
            if not pool:
                pool = [b]
            o = rng.choice(pool)
            shift = _placement(
                o.id,
                o.pose.x + rng.choice([-1, 1]) * rng.uniform(0.01, 0.05),
                o.pose.y,
                o.pose.yaw_deg,
                o.on,
            )
            return _reply([base, shift], rel, "moved another"), None
        if kind == "invented_object":
            extra = _placement(rng.choice(["spoon", "apple", "knife"]), 0.0, 0.0, 0.0, None)
            return _reply([base, extra], rel, "invented"), None
        raise ValueError(kind)
