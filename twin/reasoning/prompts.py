"""The paper's three prompts (Cao et al., "Learn from the Past"), each as a ``Prompt``.

1. ``objects_involved_prompt``: which objects the instruction directly involves.
2. ``similarity_prompt`` / ``batched_similarity_prompt``: how similar two instructions are,
   0..100 (one request per stored experience, as in the paper, or all in one request).
3. ``placement_prompt``: the observed objects, the workspace, the frame conventions, the
   instruction and step, and the reference experience -> a goal pose per moved object.

Every prompt asks for JSON that follows a schema; objects are shown as SPEC values (metres,
yaw in degrees, table frame T). A prompt is a pure function of its inputs, so the same
request gives the same cassette key.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

from twin.llm.base import Message
from twin.reasoning.language.lexicon import color_name
from twin.relations import RELATIONS
from twin.scene import ObjectState, Scene, Workspace


@dataclass(frozen=True)
class Prompt:
    """One structured request: system prompt, conversation, and the reply's schema."""

    system: str
    messages: tuple[Message, ...]
    schema: dict[str, Any]

    def with_turns(self, *turns: Message) -> Prompt:
        """The same request with more conversation turns after it."""
        return Prompt(self.system, self.messages + tuple(turns), self.schema)


FRAME_CONVENTIONS = (
    "Coordinates are in the table frame, in metres: the origin is the centre of the usable "
    "tabletop, +x points to the RIGHT of the person standing at the front of the table, +y "
    "points AWAY from that person (towards the robot), so 'left' is -x, 'right' is +x, "
    "'in front of' is -y and 'behind' is +y. Yaw is in degrees, counter-clockwise about "
    "the vertical axis, 0 along +x. A box is [x, y, w, h, theta]: centre x, y, length w "
    "along the object's own x axis, width h along its y axis, turned by theta degrees."
)

RELATION_NAMES = tuple(RELATIONS)


def _r(v: float) -> float:
    # The scene files' precision (0.1 mm): a prompt shows what the twin knows.
    return round(float(v), 4)


def object_representation(obj: ObjectState) -> dict[str, Any]:
    """The paper's object representation, and what words may pick an object out by.

    The paper's fields are label, centroid, box (x, y, w, h, theta) and rotation; an
    instruction may also name an object by its colour, height, shape or what it rests on.
    """
    d: dict[str, Any] = {
        "id": obj.id,
        "label": obj.label,
        "centroid": [_r(obj.pose.x), _r(obj.pose.y)],
        "box": [
            _r(obj.pose.x),
            _r(obj.pose.y),
            _r(obj.size[0]),
            _r(obj.size[1]),
            round(obj.pose.yaw_deg, 2),
        ],
        "rotation_deg": round(obj.pose.yaw_deg, 2),
        "height": _r(obj.size[2]),
        "shape": obj.shape,
    }
    if obj.color is not None:
        # The reader's own colour word, so "the blue block" names the object it names offline.
        d["color"] = color_name(obj.color)
    if obj.support:
        d["support"] = True
    if obj.container:
        d["container"] = True
        # Its wall and floor thickness (SPEC): what goes in must lie inside the footprint
        # shrunk by it, and rests on the floor this high.
        d["wall"] = _r(obj.wall)
    if obj.stackable is False:
        # Marked in the scene: nothing may rest on it, although its top is flat.
        d["stackable"] = False
    if obj.on is not None:
        d["on"] = obj.on
        # A stack is a chain: the height of its bottom above the table, metres.
        d["z"] = _r(obj.z)
    return d


def _described(obj: ObjectState) -> str:
    """An object as words: its colour word (where it has a colour and the label does not say
    it already: "black bowl", not "black black bowl"), then its label."""
    if obj.color is None:
        return obj.label
    colour = color_name(obj.color)
    words = obj.label.lower().replace("_", " ").replace("-", " ").split()
    return obj.label if colour in words else f"{colour} {obj.label}"


def _where(obj: ObjectState, objects: Sequence[ObjectState]) -> str:
    """Where an object is and how big, in words a model can compare ("the left plate")."""
    out = (
        f"centre x {obj.pose.x:+.3f}, y {obj.pose.y:+.3f} m; "
        f"{obj.size[0] * 100:.1f} x {obj.size[1] * 100:.1f} cm, {obj.size[2] * 100:.1f} cm tall"
    )
    return out + (f"; on {obj.on}" if obj.on is not None else "")


def _chain_z(objects: Sequence[ObjectState]) -> list[ObjectState]:
    """Objects with each resting one's z at the top of what it rests on where it has none
    (a remembered arrangement without z), as the rule in the prompt says."""
    by_id = {o.id: o for o in objects}

    def bottom(o: ObjectState, seen: frozenset[str]) -> float:
        under = by_id.get(o.on or "")
        if under is None or under.id in seen:
            return o.z
        if o.z != 0.0:
            return o.z
        return bottom(under, seen | {under.id}) + under.size[2]

    return [
        replace(o, z=bottom(o, frozenset({o.id}))) if o.on is not None and o.z == 0.0 else o
        for o in objects
    ]


def objects_block(objects: Sequence[ObjectState]) -> str:
    """Objects as JSON lines, one per object (compact, stable)."""
    return "\n".join(
        json.dumps(object_representation(o), sort_keys=True) for o in _chain_z(objects)
    )


def workspace_block(ws: Workspace) -> str:
    return (
        f"The usable workspace is x in [{-ws.size_x / 2:.3f}, {ws.size_x / 2:.3f}] and "
        f"y in [{-ws.size_y / 2:.3f}, {ws.size_y / 2:.3f}] m; every object's box must stay inside."
    )


# --- 1. objects involved ---------------------------------------------------------------------

OBJECTS_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {
        "objects": {"type": "array", "items": {"type": "string"}},
        "moved": {"type": "array", "items": {"type": "string"}},
        "others": {"type": "array", "items": {"type": "string"}},
    },
    "required": ["objects", "moved", "others"],
    "additionalProperties": False,
}


def objects_involved_prompt(instruction: str, scene: Scene) -> Prompt:
    """Prompt 1: the objects the instruction directly involves (and which of them move)."""
    listing = "\n".join(
        f"- {o.id} (a {_described(o)}): {_where(o, scene.objects)}" for o in scene.objects
    )
    user = (
        "List the objects that are directly involved in the interaction described in the "
        'instruction, and list every other object under "others". Words of place ("the left '
        'plate", "the cup next to the teapot", "the glass at the front") pick objects by '
        "where they are: " + FRAME_CONVENTIONS + "\n"
        f"Instruction: {instruction}\n"
        f"Objects on the table (id, then what it is, where and how big):\n{listing}\n"
        'Answer with JSON: {"objects": [ids involved], "moved": [the ids among them that '
        'the instruction moves], "others": [ids not involved]}. Use only the ids above.'
    )
    system = "You read tabletop rearrangement instructions for a robot. Answer only with JSON."
    return Prompt(system, (Message("user", user),), OBJECTS_SCHEMA)


# --- 2. similarity ---------------------------------------------------------------------------

SIMILARITY_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {"score": {"type": "number", "minimum": 0, "maximum": 100}},
    "required": ["score"],
    "additionalProperties": False,
}

_SIMILARITY_SYSTEM = (
    "You compare instructions for a tabletop rearrangement robot. Two instructions are "
    "similar when they ask for the same kind of spatial arrangement (the same relation "
    "between a moved object and a reference, the same pattern such as a line or a group), "
    "whatever the objects are called. Answer only with JSON."
)


def similarity_prompt(instruction: str, other: str) -> Prompt:
    """Prompt 2 (the paper's form): one similarity score, 0..100, for one pair."""
    user = (
        "Give a similarity score between two instructions on a scale from 0 to 100, where "
        "100 means they ask for the same arrangement.\n"
        f"Instruction 1: {instruction}\n"
        f"Instruction 2: {other}\n"
        'Answer with JSON: {"score": number}.'
    )
    return Prompt(_SIMILARITY_SYSTEM, (Message("user", user),), SIMILARITY_SCHEMA)


def batched_similarity_schema(count: int) -> dict[str, Any]:
    score = {"type": "number", "minimum": 0, "maximum": 100}
    return {
        "type": "object",
        "properties": {
            "scores": {"type": "array", "items": score, "minItems": count, "maxItems": count}
        },
        "required": ["scores"],
        "additionalProperties": False,
    }


def batched_similarity_prompt(instruction: str, others: Sequence[str]) -> Prompt:
    """Prompt 2, batched: one request scoring the instruction against every stored one."""
    listing = "\n".join(f"{i}. {text}" for i, text in enumerate(others, start=1))
    user = (
        "Give a similarity score between the instruction and each of the numbered "
        "instructions below, on a scale from 0 to 100, where 100 means they ask for the "
        "same arrangement.\n"
        f"Instruction: {instruction}\n"
        f"Numbered instructions:\n{listing}\n"
        f'Answer with JSON: {{"scores": [{len(others)} numbers, in the order above]}}.'
    )
    return Prompt(
        _SIMILARITY_SYSTEM, (Message("user", user),), batched_similarity_schema(len(others))
    )


# --- 3. placement ----------------------------------------------------------------------------

# An object's pose in a reply (a placement, a move aside). The schemas are hashed into
# cassette keys: their JSON must not change, key order included.
_POSE_PROPERTIES: dict[str, Any] = {
    "id": {"type": "string"},
    "x": {"type": "number"},
    "y": {"type": "number"},
    "yaw_deg": {"type": "number"},
}

PLACEMENT_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {
        "placements": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {**_POSE_PROPERTIES, "on": {"type": ["string", "null"]}},
                "required": ["id", "x", "y", "yaw_deg"],
                "additionalProperties": False,
            },
        },
        "relations": {
            "type": "array",
            "items": {"type": "array", "items": {"type": "string"}, "minItems": 2},
        },
        "refuse": {"type": "string"},
        "reasoning": {"type": "string"},
    },
    "required": ["placements"],
    "additionalProperties": False,
}

# The placement reply when bystanders block the step: it may also move them aside first.
PLACEMENT_WITH_ASIDE_SCHEMA: dict[str, Any] = {
    **PLACEMENT_SCHEMA,
    "properties": {
        **PLACEMENT_SCHEMA["properties"],
        "moved_aside": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {**_POSE_PROPERTIES, "why": {"type": "string"}},
                "required": ["id", "x", "y", "yaw_deg", "why"],
                "additionalProperties": False,
            },
        },
    },
}

# The placement reply of a step that stacks: each placement may state its bottom's height.
PLACEMENT_STACK_SCHEMA: dict[str, Any] = {
    **PLACEMENT_WITH_ASIDE_SCHEMA,
    "properties": {
        **PLACEMENT_WITH_ASIDE_SCHEMA["properties"],
        "placements": {
            "type": "array",
            "items": {
                **PLACEMENT_SCHEMA["properties"]["placements"]["items"],
                "properties": {
                    **PLACEMENT_SCHEMA["properties"]["placements"]["items"]["properties"],
                    "z": {"type": "number"},
                },
            },
        },
    },
}
# Words of a step that stacks, unstacks or fills a container.
_STACK_WORDS = ("stack", "tower", "on top", " off ", "pile", " into ", " inside ")

_STACKING = (
    "Boxes and upright cylinders have a flat top: another object may be put on one (a "
    "stack), unless it is a support, which carries things anyway; nothing goes on an "
    'ellipsoid. An object on another has "on" set to it and "z", the height of its bottom '
    "above the table, equal to the top of the one under it (that one's z plus its height). "
    "Put a stacked object's centre over the centre of the one under it, turned square with "
    "it, never a wider object on a narrower one; build a tower from the bottom up, and take "
    "off what rests on an object before moving that object (list such moves under "
    '"moved_aside", with why). An object put in a container (container: true) must fit '
    "inside its rim (its box shrunk by its wall, metres), with room for the gripper's open "
    "fingers."
)


def stacking_step(scene: Scene, clause: str) -> bool:
    """Whether a step stacks, unstacks or fills a container (its prompt then says how)."""
    text = f" {clause.lower()} "
    if any(w in text for w in _STACK_WORDS):
        return True
    if any(
        o.on is not None and not scene.get(o.on).support
        for o in scene.objects
        if scene.has(o.on or "")
    ):
        return True
    names = {
        o.label.lower() for o in scene.objects if o.container or (o.is_stackable and not o.support)
    }
    return any(f" on the {n}" in text or f" in the {n}" in text for n in names)


_PLACEMENT_SYSTEM = (
    "You are the spatial reasoning of a robot arm that rearranges objects on a table. You "
    "are given the objects the camera sees, an instruction, and a similar past arrangement "
    "that succeeded. You decide where each object the instruction moves must go. "
    + FRAME_CONVENTIONS
    + " Objects must not overlap one another (except an object put on a support such as a "
    "plate, bowl or tray), must stay inside the workspace, and objects the instruction does "
    "not concern must not move. Answer only with JSON."
)


def _reference_block(reference: object) -> str:
    lines = ["A similar past arrangement that succeeded (use it as the reference):"]
    lines.append(f"Its instruction: {getattr(reference, 'instruction', '')}")
    roles = getattr(reference, "roles", None)
    if roles:
        lines.append(
            "Roles: " + ", ".join(f"{role} = {oid}" for role, oid in sorted(dict(roles).items()))
        )
    relation = getattr(reference, "relation", None)
    if relation is not None and hasattr(relation, "to_list"):
        lines.append(f"Relation it satisfied: {json.dumps(relation.to_list())}")
    before = getattr(reference, "before", None)
    if before:
        lines.append("Its objects before:\n" + objects_block(before))
    objects = getattr(reference, "objects", None) or ()
    if objects:
        lines.append(
            ("Its objects after:\n" if before else "Its objects:\n") + objects_block(objects)
        )
    return "\n".join(lines)


def placement_prompt(
    *,
    scene: Scene,
    instruction: str,
    clause: str,
    reference: object | None,
    done: Sequence[str] = (),
    moved: Sequence[str] = (),
    blockers: Sequence[tuple[str, str]] = (),
    granted: Sequence[str] = (),
    granted_any: bool = False,
) -> Prompt:
    """Prompt 3: goal poses for the objects one step of the instruction moves.

    Args:
        scene: The objects now (after the earlier steps).
        instruction: The whole instruction.
        clause: The step asked for now.
        reference: The retrieved experience (``instruction``, ``objects``, optionally
            ``before``, ``roles``, ``relation``), or None for the no-reference ablation.
        done: The earlier steps' texts, already carried out.
        moved: Ids the parser found the step moves (a hint; empty when unknown).
        blockers: Bystanders in the way of the step that may be moved aside first, as
            (id, what they block); the reply may then list "moved_aside" moves.
        granted, granted_any: Bystanders the instruction's words allow to move aside ("you
            may move the knife"), or whether they allow any ("move whatever is in the way").
    """
    parts = [
        f"Objects on the table now:\n{objects_block(scene.objects)}",
        workspace_block(scene.workspace),
    ]
    parts.append(f"The whole instruction: {instruction}")
    if done:
        parts.append(
            "Steps already carried out (the objects above are after them): " + "; ".join(done)
        )
    if clause.strip() != instruction.strip():
        parts.append(f"Do only this step now: {clause}")
    if moved:
        parts.append(f"The objects this step moves: {', '.join(moved)}")
    if reference is not None:
        parts.append(_reference_block(reference))
    stacking = stacking_step(scene, clause)
    if stacking:
        parts.append(_STACKING)
    if blockers:
        parts.append(
            "Bystanders in the way, which you may move aside first if there is no other way "
            "(move only those that must move, each to the nearest free spot that leaves the "
            "goal and the gripper's fingers room, and give why):\n"
            + "\n".join(f"- {oid}: {why}" for oid, why in blockers)
            + '\nList such moves under "moved_aside": [{"id": ..., "x": ..., "y": ..., '
            '"yaw_deg": ..., "why": ...}] (they happen before the placements).'
        )
    if granted or granted_any:
        which = "whatever is in the way" if granted_any else ", ".join(granted)
        parts.append(
            f"The instruction allows moving aside, to make room for this step: {which}. "
            'List such moves under "moved_aside" (they happen before the placements).'
        )
    parts.append(
        "For each object this step moves, give its goal centre x, y (metres) and yaw_deg. "
        "Keep its current rotation unless turning it avoids an overlap. If it goes on or "
        'into a support, set "on" to the support\'s id and put its centre over the support. '
        'Also list under "relations" the relations your answer satisfies, each as '
        f"[name, object id, reference id, ...] with name one of {', '.join(RELATION_NAMES)}. "
        'If the step is impossible or unsafe, answer {"placements": [], "refuse": "why"}; '
        'also where it names one object ("the cup") that fits several here and nothing in '
        "the instruction or on the table tells which: refuse, naming the candidates.\n"
        'Answer with JSON: {"placements": [{"id": ..., "x": ..., "y": ..., "yaw_deg": ..., '
        '"on": null}], "relations": [[...]], "reasoning": "one sentence"}.'
    )
    schema = PLACEMENT_WITH_ASIDE_SCHEMA if blockers or granted or granted_any else PLACEMENT_SCHEMA
    if stacking:
        schema = PLACEMENT_STACK_SCHEMA
    return Prompt(_PLACEMENT_SYSTEM, (Message("user", "\n\n".join(parts)),), schema)


def feedback_message(failure: str) -> Message:
    """The user turn that hands a verification failure back to the model."""
    return Message(
        "user",
        f"Your previous answer failed: {failure}. Answer again with corrected placements, "
        "as the same JSON.",
    )


# --- 5. where things belong (TidyBot's summarisation) ------------------------------------------

PREFERENCE_RULES_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {
        "rules": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "object": {"type": "string"},
                    "relation": {"type": "string", "enum": ["on", "together", "unknown"]},
                    "target": {"type": "array", "items": {"type": "string"}},
                    "kind": {"type": "string"},
                    "because": {"type": "string"},
                },
                "required": ["object", "relation", "target", "because"],
                "additionalProperties": False,
            },
        }
    },
    "required": ["rules"],
    "additionalProperties": False,
}

_PREFERENCE_SYSTEM = (
    "You summarise where a person keeps things on a table, from arrangements they left, into "
    'general rules by kind of object ("writing things go in the pen tray"), and apply them '
    "to objects never seen before. Say unknown when no remembered kind fits; never guess. "
    "Answer only with JSON."
)


def preference_rules_prompt(
    remembered: Sequence[tuple[str, str, str | None]],
    unseen: Sequence[tuple[str, str]],
    supports: Sequence[tuple[str, str]],
) -> Prompt:
    """Prompt 5 (TidyBot's summarisation): rules by kind from remembered placements.

    Args:
        remembered: (id, label, support id or None for the table) per remembered object.
        unseen: (id, label) per object the memory has not seen.
        supports: (id, label) of the supports and containers on the table now.
    """
    placed = "\n".join(
        f"- {oid} ({label}): {'on/in ' + on if on else 'on the table'}"
        for oid, label, on in remembered
    )
    new = "\n".join(f"- {oid} ({label})" for oid, label in unseen)
    sups = "\n".join(f"- {sid} ({label})" for sid, label in supports) or "- none"
    user = (
        "Where the objects stood when the table was last left tidy:\n"
        f"Remembered placements:\n{placed}\n"
        f"Supports and containers on the table now:\n{sups}\n"
        f"Objects never seen before:\n{new}\n"
        "First summarise the remembered placements into rules by kind of object, then give "
        'one rule per unseen object: {"object": id, "relation": "on" (into/onto the support '
        'in "target") | "together" (beside the remembered objects of its kind in "target") | '
        '"unknown" (no rule fits: it stays where it is), "target": [ids], "kind": the kind '
        'it was matched by, "because": the rule in words}. Answer with JSON: {"rules": [...]}.'
    )
    return Prompt(_PREFERENCE_SYSTEM, (Message("user", user),), PREFERENCE_RULES_SCHEMA)
