"""A scripted "model" that answers the paper's prompts from their text alone.

``PromptOracle`` reads a request the way a model would: it rebuilds the scene, the
workspace, the step and the reference experience from the placement prompt's words and
JSON lines, and answers with the offline planner's placement for that reading. Used behind
``FakeOllama`` (``FakeOllama(reply=PromptOracle())``), it checks that the prompts carry
everything a correct answer needs, and it measures the LLM path's plumbing (prompts, JSON,
HTTP, cassette) end to end without a model. It is not a language model: it understands
only the prompts of ``twin.reasoning.prompts``.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import replace
from typing import Any

from twin.plan import Refusal, StepRequest
from twin.reasoning.instruction import parse_clause, parse_instruction
from twin.reasoning.language import tokens
from twin.reasoning.language.lexicon import COLORS
from twin.reasoning.language.mentions import ClauseError, Nouns, ground
from twin.reasoning.language.reader import Context
from twin.reasoning.language.units import cut
from twin.reasoning.memory import Experience
from twin.reasoning.offline import OfflinePlanner
from twin.reasoning.preferences.rules import rules_from_listing
from twin.relations import Relation
from twin.scene import DEFAULT_WALL, ObjectState, Pose2, Scene, Workspace

_FEEDBACK = re.compile(r"^Your previous answer failed: (.*)\. Answer again", re.S)


def request_schema(request: dict[str, Any]) -> dict[str, Any]:
    """The reply schema of an Ollama (``format``) or Anthropic (forced tool) request."""
    if isinstance(request.get("format"), dict):
        return request["format"]
    tools = request.get("tools") or []
    if tools and isinstance(tools[0], dict):
        return tools[0].get("input_schema") or {}
    return {}


def _user_turns(request: dict[str, Any]) -> list[str]:
    return [m.get("content", "") for m in request.get("messages", []) if m.get("role") == "user"]


def _objects(lines: list[str]) -> tuple[ObjectState, ...]:
    out = []
    for line in lines:
        d = json.loads(line)
        x, y, w, h, theta = d["box"]
        # The prompt shows a colour as the reader's word; that word's own RGB reads back
        # as the same word, which is all the planner compares.
        color = COLORS[d["color"]] if "color" in d else None
        out.append(
            ObjectState(
                id=d["id"],
                label=d["label"],
                shape=d["shape"],
                size=(w, h, d["height"]),
                pose=Pose2(x, y, math.radians(theta)),
                support=bool(d.get("support", False)),
                on=d.get("on"),
                z=float(d.get("z", 0.0)),
                container=bool(d.get("container", False)),
                wall=float(d.get("wall", DEFAULT_WALL)),
                color=color,
                stackable=d.get("stackable"),
            )
        )
    return tuple(out)


def _look_alike_swap(
    scene: Scene, parsed: tuple[str, ...], stated: tuple[str, ...]
) -> dict[str, str]:
    """Ids to exchange so that the step moves the objects the prompt says it moves.

    The oracle re-reads the whole instruction on the scene after the earlier steps, where a
    position word ("the left tomato") may now pick the other of two look-alikes (same label,
    colour and size); the prompt's list of the objects this step moves says which is meant.
    Empty when the readings agree or differ by more than look-alikes.
    """
    extra = sorted(set(parsed) - set(stated))
    missing = sorted(set(stated) - set(parsed))
    if not extra or len(extra) != len(missing) or not all(map(scene.has, missing)):
        return {}

    def look(oid: str) -> tuple[object, ...]:
        o = scene.get(oid)
        return (o.label, o.color, o.size, o.shape)

    swap: dict[str, str] = {}
    for a, b in zip(extra, missing, strict=True):
        if look(a) != look(b):
            return {}
        swap[a], swap[b] = b, a
    return swap


def _json_lines_after(text: str, header: str) -> list[str]:
    start = text.index(header) + len(header)
    lines = []
    for line in text[start:].lstrip("\n").splitlines():
        if not line.startswith("{"):
            break
        lines.append(line)
    return lines


def _words(text: str) -> set[str]:
    return set(re.findall(r"[a-z_]+", text.lower()))


def similarity(a: str, b: str) -> float:
    """0..100: the overlap of the two instructions' words (Jaccard)."""
    wa, wb = _words(a), _words(b)
    return round(100.0 * len(wa & wb) / max(1, len(wa | wb)), 1)


def _read_after(clause, earlier, scene: Scene):
    """The clause read in the context of what earlier (done) clauses name: their first noun
    phrase as what they placed, the others as their references."""

    nouns = Nouns(scene)
    targets: tuple[str, ...] = ()
    refs: tuple[str, ...] = ()
    for c in earlier:
        try:
            nps = [u for u in cut(tokens.words(c.text), nouns) if u.kind == "np"]
            named = [tuple(o.id for o in ground(u.words, nouns).objects) for u in nps]
        except ClauseError:
            continue
        if named:
            targets, refs = named[0], tuple(i for ids in named[1:] for i in ids)
    if not targets:
        return clause
    ctx = Context(targets=targets, references=refs, mentioned=(*targets, *refs))
    again = parse_clause(clause.text, scene, context=ctx)
    return clause if again.error else again


class PromptOracle:
    """Answers objects-involved, similarity and placement prompts (a FakeOllama reply)."""

    def __init__(self) -> None:

        self._planner = OfflinePlanner()
        # Requests answered, by prompt kind.
        self.answered: dict[str, int] = {}

    def __call__(self, request: dict[str, Any]) -> str:
        schema = request_schema(request)
        props = schema.get("properties", {})
        turns = _user_turns(request)
        first = turns[0] if turns else ""
        if "placements" in props:
            kind, reply = "placement", self.placement(first, turns[1:])
            if "moved_aside" not in props:
                reply.pop("moved_aside", None)
        elif "scores" in props:
            query = re.search(r"^Instruction: (.*)$", first, re.M).group(1)
            others = re.findall(r"^\d+\. (.*)$", first, re.M)
            kind, reply = "similarity", {"scores": [similarity(query, o) for o in others]}
        elif "score" in props:
            one = re.search(r"^Instruction 1: (.*)$", first, re.M).group(1)
            two = re.search(r"^Instruction 2: (.*)$", first, re.M).group(1)
            kind, reply = "similarity", {"score": similarity(one, two)}
        elif "rules" in props:
            kind, reply = "rules", {"rules": self.preference_rules(first)}
        elif "moved" in props:
            kind, reply = "objects", self.objects_involved(first)
        else:
            raise ValueError("the oracle does not know this prompt")
        self.answered[kind] = self.answered.get(kind, 0) + 1
        return json.dumps(reply)

    def preference_rules(self, text: str) -> list[dict[str, Any]]:
        """Prompt 5 (where unseen objects belong): the offline rules over the prompt's listing."""

        def section(header: str) -> list[str]:
            block = text.split(header, 1)[1] if header in text else ""
            lines = []
            for line in block.splitlines()[1:]:
                if not line.startswith("- "):
                    break
                lines.append(line[2:])
            return lines

        remembered = []
        for line in section("Remembered placements:"):
            m = re.match(r"([a-z0-9_]+) \((.*)\): (?:on/in ([a-z0-9_]+)|on the table)$", line)
            if m:
                remembered.append((m.group(1), m.group(2), m.group(3)))
        unseen = []
        for line in section("Objects never seen before:"):
            m = re.match(r"([a-z0-9_]+) \((.*)\)$", line)
            if m:
                unseen.append((m.group(1), m.group(2)))
        supports = set()
        for line in section("Supports and containers on the table now:"):
            m = re.match(r"([a-z0-9_]+) \(", line)
            if m:
                supports.add(m.group(1))
        return rules_from_listing(remembered, unseen, supports)

    def objects_involved(self, text: str) -> dict[str, list[str]]:
        instruction = re.search(r"^Instruction: (.*)$", text, re.M).group(1)
        listed = re.findall(r"^- ([a-z0-9_]+) \(a ([^)]*)\)", text, re.M)
        words = _words(instruction)
        involved = []
        for oid, described in listed:
            # "blue block": a colour word, then the label. An instruction that names colours
            # involves only the objects of those colours; one that names none, any.
            color, _, label = described.partition(" ")
            if color not in COLORS or not label:
                color, label = "", described
            by_color = not color or color in words or not words & set(COLORS)
            if oid in words or (label in instruction and by_color):
                involved.append(oid)
        return {
            "objects": involved,
            "moved": involved[:1],
            "others": [oid for oid, _ in listed if oid not in involved],
        }

    def scene_of(self, text: str) -> Scene:
        """The scene a placement prompt describes."""
        objects = _objects(_json_lines_after(text, "Objects on the table now:"))
        m = re.search(r"x in \[(-?[\d.]+), (-?[\d.]+)\] and y in \[(-?[\d.]+), (-?[\d.]+)\]", text)
        workspace = Workspace(float(m.group(2)) * 2, float(m.group(4)) * 2)
        return Scene(name="prompt", workspace=workspace, objects=objects)

    def reference_of(self, text: str):
        """The reference experience a placement prompt shows, or None."""

        if "A similar past arrangement" not in text:
            return None
        block = text[text.index("A similar past arrangement") :]
        instruction = re.search(r"^Its instruction: (.*)$", block, re.M).group(1)
        rel = re.search(r"^Relation it satisfied: (.*)$", block, re.M)
        roles_m = re.search(r"^Roles: (.*)$", block, re.M)
        header = "Its objects after:" if "Its objects after:" in block else "Its objects:"
        before = None
        if "Its objects before:" in block:
            before = _objects(_json_lines_after(block, "Its objects before:"))
        if rel is None:
            return None
        roles = dict(p.split(" = ") for p in roles_m.group(1).split(", ")) if roles_m else {}
        return Experience(
            id="reference",
            instruction=instruction,
            objects=_objects(_json_lines_after(block, header)),
            roles=roles,
            relation=Relation.from_list(json.loads(rel.group(1))),
            before=before,
        )

    def placement(self, text: str, later_turns: list[str]) -> dict[str, Any]:

        scene = self.scene_of(text)
        instruction = re.search(r"^The whole instruction: (.*)$", text, re.M).group(1)
        step = re.search(r"^Do only this step now: (.*)$", text, re.M)
        parsed = parse_instruction(instruction, scene)
        clause = parsed.clauses[0]
        if step is not None:
            wanted = step.group(1).strip()
            clause = next((c for c in parsed.clauses if c.text == wanted), clause)
        # What the earlier clauses placed stays (the prompt lists those steps as done).
        earlier = parsed.clauses[: parsed.clauses.index(clause)]
        if clause.error and any(c.error for c in earlier):
            # An earlier step read again after it was done ("take the highlighter out of the
            # tray" once it is out) no longer reads, so its pronouns lose their antecedent;
            # the step is read with what the earlier steps named instead.
            clause = _read_after(clause, earlier, scene)
        placed_earlier = tuple(dict.fromkeys(m for c in earlier for m in c.moved))
        hint = re.search(r"^The objects this step moves: (.*)$", text, re.M)
        if hint is not None:
            swap = _look_alike_swap(scene, clause.moved, tuple(hint.group(1).split(", ")))
            clause = replace(
                clause,
                moved=tuple(swap.get(i, i) for i in clause.moved),
                relations=tuple(
                    Relation(r.name, tuple(swap.get(a, a) for a in r.args))
                    for r in clause.relations
                ),
            )
            placed_earlier = tuple(swap.get(i, i) for i in placed_earlier)
        feedback = tuple(
            m.group(1) for m in (_FEEDBACK.match(t) for t in later_turns) if m is not None
        )
        proposal = self._planner.propose(
            StepRequest(
                scene=scene,
                clause=clause.text,
                instruction=instruction,
                parsed=clause,
                reference=self.reference_of(text),
                feedback=feedback,
                placed_earlier=placed_earlier,
            )
        )
        if isinstance(proposal, Refusal):
            return {"placements": [], "refuse": proposal.reason}
        return {
            "placements": [
                {"id": p.id, "x": p.pose.x, "y": p.pose.y, "yaw_deg": p.pose.yaw_deg, "on": p.on}
                for p in proposal.placements
            ],
            "relations": [r.to_list() for r in (clause.relations or proposal.relations)],
            "reasoning": proposal.notes or "offline transfer of the prompt's reference",
            # Dropped again when the request's schema has no room for them.
            "moved_aside": [
                {"id": a.id, "x": a.pose.x, "y": a.pose.y, "yaw_deg": a.pose.yaw_deg, "why": a.why}
                for a in getattr(proposal, "moved_aside", ())
            ],
        }
