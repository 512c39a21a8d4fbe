"""The LLM path of the paper: the placement prompt -> goal poses, with verification feedback.

``LLMPlanner`` asks the model (prompt 3) for each clause, turns the JSON reply into typed
``Move``s and ``Relation``s, and returns them unverified: the pipeline's verifier
decides. A failed verification comes back as ``request.feedback``; the planner replays
its own earlier answers and the failures as conversation turns, so the model repairs its
answer instead of starting over.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from twin.footprints import finger_blockers
from twin.geometry import point_in_polygon
from twin.llm.base import LLM, Message
from twin.llm.structured import complete_json
from twin.plan import (
    Move,
    MovedAside,
    ParsedInstruction,
    Refusal,
    StepProposal,
    StepRequest,
)
from twin.reasoning import make_room
from twin.reasoning.instruction import split_clauses
from twin.reasoning.make_room_step import feedback_blockers
from twin.reasoning.prompts import feedback_message, objects_involved_prompt, placement_prompt
from twin.relations import Relation
from twin.scene import Pose2, Scene


@dataclass(frozen=True)
class InvolvedObjects:
    """Prompt 1's answer, restricted to ids the scene has."""

    # Objects directly involved (moved ones and references).
    objects: tuple[str, ...]
    # Those the instruction moves.
    moved: tuple[str, ...]
    # Everything else.
    others: tuple[str, ...]


def _resolve_id(scene: Scene, name: Any) -> str | None:
    """An object id for what the model wrote: the id itself, or a label only one object has."""
    if not isinstance(name, str):
        return None
    if scene.has(name):
        return name
    matches = [o.id for o in scene.objects if o.label == name]
    return matches[0] if len(matches) == 1 else None


def _over_support(scene: Scene, x: float, y: float, support_id: str) -> bool:
    support = scene.get(support_id)
    # A support, or (a stack) a flat-topped object; a reply's own "z" is not trusted: the
    # height follows from the `on` chain.
    return support.is_stackable and point_in_polygon(np.array([x, y]), support.footprint())


def earlier_steps(instruction: str, clause: str) -> tuple[str, ...]:
    """The clauses of ``instruction`` before ``clause`` (none when it is not found)."""

    clauses = split_clauses(instruction)
    wanted = clause.strip(" ,.").lower()
    for i, text in enumerate(clauses):
        if text.strip(" ,.").lower() == wanted:
            return tuple(clauses[:i])
    return ()


class LLMPlanner:
    """A StepPlanner backed by a language model (the paper's placement prompt).

    Args:
        llm: The backend (anthropic, ollama, cassette).
        max_json_attempts: Requests per round until the reply is valid JSON of the schema.
    """

    def __init__(self, llm: LLM, *, max_json_attempts: int = 3) -> None:
        self.llm = llm
        self.name = llm.name
        self.max_json_attempts = max_json_attempts
        self._own_calls = 0
        # (scene, instruction, clause) -> this planner's replies so far, oldest first.
        self._history: dict[tuple[Scene, str, str], list[str]] = {}

    @property
    def llm_calls(self) -> int:
        """Requests this planner made (a backend shared with a retriever is not counted twice)."""
        return self._own_calls

    def _ask(self, *, system: str, messages: list[Message], schema: dict) -> dict:
        before = self.llm.calls
        try:
            return complete_json(
                self.llm,
                system=system,
                messages=messages,
                schema=schema,
                max_attempts=self.max_json_attempts,
            )
        finally:
            self._own_calls += self.llm.calls - before

    def involved_objects(self, instruction: str, scene: Scene) -> InvolvedObjects:
        """Prompt 1: the objects the instruction involves, as scene ids."""
        prompt = objects_involved_prompt(instruction, scene)
        value = self._ask(
            system=prompt.system, messages=list(prompt.messages), schema=prompt.schema
        )

        def ids(key: str) -> tuple[str, ...]:
            out = []
            for name in value.get(key, []):
                oid = _resolve_id(scene, name)
                if oid is not None and oid not in out:
                    out.append(oid)
            return tuple(out)

        objects, moved = ids("objects"), ids("moved")
        objects = objects + tuple(m for m in moved if m not in objects)
        others = tuple(o for o in scene.ids if o not in objects)
        return InvolvedObjects(objects=objects, moved=moved, others=others)

    def propose(self, request: StepRequest) -> StepProposal | Refusal:
        """Goal poses for one clause (unverified); Refusal when the model declines."""
        scene = request.scene
        prompt = placement_prompt(
            scene=scene,
            instruction=request.instruction,
            clause=request.clause,
            reference=request.reference,
            done=earlier_steps(request.instruction, request.clause),
            moved=request.parsed.moved,
            blockers=in_the_way(request) if request.make_room else (),
            granted=request.parsed.may_move_aside if request.make_room else (),
            granted_any=request.parsed.may_move_any and request.make_room,
        )
        key = (scene, request.instruction, request.clause)
        history = self._history.setdefault(key, [])
        if not request.feedback:
            history.clear()
        messages = list(prompt.messages)
        feedback = list(request.feedback)
        if feedback and len(history) >= len(feedback):
            # Our own last answers, each followed by why it failed.
            for answer, failure in zip(history[-len(feedback) :], feedback, strict=True):
                messages += [Message("assistant", answer), feedback_message(failure)]
        elif feedback:
            # Another planner's rounds (or a fresh planner): the failures as one turn.
            last = messages[-1]
            messages[-1] = Message(
                "user",
                last.content
                + "\n\nEarlier answers failed verification: "
                + " | ".join(feedback)
                + ". Avoid those mistakes.",
            )
        value = self._ask(system=prompt.system, messages=messages, schema=prompt.schema)
        history.append(json.dumps(value, sort_keys=True, ensure_ascii=False))
        return self._proposal(request, value)

    def _proposal(self, request: StepRequest, value: dict) -> StepProposal | Refusal:
        scene = request.scene
        refusal = value.get("refuse")
        if isinstance(refusal, str) and refusal.strip():
            return Refusal(f"the model declined: {refusal.strip()}")
        relations = []
        for item in value.get("relations", []) or []:
            resolved = [_resolve_id(scene, a) or a for a in item[1:]]
            try:
                relations.append(Relation(str(item[0]), tuple(resolved)))
            except ValueError:
                continue  # a name or arity the SPEC does not know: not a checkable claim
        on_targets = {
            r.args[0]: r.args[1]
            for r in (request.parsed.relations or tuple(relations))
            if r.name == "on"
        }
        placements = []
        for item in value.get("placements", []):
            oid = _resolve_id(scene, item["id"]) or item["id"]
            x, y = float(item["x"]), float(item["y"])
            pose = Pose2(x, y, math.radians(float(item["yaw_deg"])))
            said_on = item.get("on")
            if isinstance(said_on, str) and said_on.strip().lower() in ("", "table", "none"):
                said_on = None
            on = _resolve_id(scene, said_on) or said_on or None
            if on is None and oid in on_targets:
                support = _resolve_id(scene, on_targets[oid])
                if support is not None and _over_support(scene, x, y, support):
                    on = support
            placements.append(Move(id=oid, pose=pose, on=on))
        reasoning = value.get("reasoning")
        aside = []
        for item in value.get("moved_aside", []) or []:
            oid = _resolve_id(scene, item["id"]) or item["id"]
            pose = Pose2(float(item["x"]), float(item["y"]), math.radians(float(item["yaw_deg"])))
            aside.append(MovedAside(id=oid, pose=pose, on=None, why=str(item.get("why", ""))))
        return StepProposal(
            clause=request.clause,
            placements=tuple(placements),
            relations=tuple(relations),
            reference=getattr(request.reference, "id", None),
            notes=reasoning if isinstance(reasoning, str) else "",
            moved_aside=tuple(aside),
        )


def in_the_way(request: StepRequest) -> tuple[tuple[str, str], ...]:
    """Bystanders that block the step and may be moved aside: (id, what they block).

    Neighbours in the RG2's way at a moved object's pick (the fingers' and housing's
    footprints), what already rests on a support the step puts something on, and any
    neighbour the verifier reported hit at a pick. Never the step's own objects or
    references, what earlier steps of the instruction placed, nor what the RG2 cannot hold.
    """

    scene = request.scene
    parsed = request.parsed
    can = make_room.movable(scene, fixed=make_room.fixed_ids(request))
    out: dict[str, str] = {}
    forced = feedback_blockers(request.findings)
    for oid in parsed.moved:
        if not scene.has(oid):
            continue
        hits = set(finger_blockers(scene, scene.get(oid))) | forced.get(oid, set())
        for b in sorted(hits & can):
            out.setdefault(b, f"it stands where the RG2's fingers go down to pick {oid}")
    for r in parsed.relations:
        if r.name != "on" or not scene.has(r.args[1]):
            continue
        for o in scene.resting_on(r.args[1]):
            if o.id in can:
                out.setdefault(o.id, f"it already takes {r.args[1]}, where {r.args[0]} goes")
    return tuple(out.items())


def with_involved_objects(
    parse: Callable[[str, Scene], ParsedInstruction], planner: LLMPlanner
) -> Callable[[str, Scene], ParsedInstruction]:
    """A parse function that asks prompt 1 for a clause's moved objects when the parser found none.

    The pipeline lets only ``parsed.moved`` objects move; when the offline parser did not
    understand a clause, the LLM's reading keeps that guarantee on the LLM path.
    """

    def parse_with_llm(text: str, scene: Scene) -> ParsedInstruction:
        parsed = parse(text, scene)
        clauses = []
        for clause in parsed.clauses:
            if not clause.moved:
                involved = planner.involved_objects(clause.text, scene)
                if involved.moved:
                    clause = replace(clause, moved=involved.moved)
            clauses.append(clause)
        return replace(parsed, clauses=tuple(clauses))

    return parse_with_llm
