"""The experience schema: one past success, its YAML form and when two say the same.

An experience is what the paper calls a past success: the instruction, the objects as they
stood AFTER it was carried out, which object played which role, and the SPEC relation that
held. The offline planner copies its gaps and offsets onto new objects; an LLM planner is
shown it as the in-context example.

File format (``<id>.yaml``)::

    id: apple_in_bowl                  # unique, [a-z0-9_]+, also the file name
    instruction: put the apple in the bowl
    source: human                      # human (demonstrated) | robot (recorded after a run)
    created: "2026-12-14T02:00:00Z"    # ISO 8601, UTC
    relation: [on, apple, bowl]        # SPEC relation over the object ids below
    roles: {target: apple, reference: bowl}
    objects:                           # SPEC scene objects, the arrangement after success
      - {id: apple, label: apple, shape: ellipsoid, size: [0.08, 0.08, 0.07], pose: [0.1, 0.0, 0], on: bowl}
      - {id: bowl, label: bowl, shape: cylinder, size: [0.16, 0.16, 0.06], pose: [0.1, 0.0, 0], support: true}
    before: [...]                      # optional: the same objects before the step

Roles name the relation's arguments: ``target`` and ``reference`` for the two-object
relations, ``target``, ``reference_1``, ``reference_2`` for between, ``member_1`` ...
for together.
"""

from __future__ import annotations

import datetime as _dt
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from twin.errors import ConfigError
from twin.relations import RELATIONS, Relation
from twin.scene import ObjectState, object_from_dict

SOURCES = ("human", "robot")
_ID_RE = re.compile(r"^[a-z0-9_]+$")
# Layout tolerance of deduplication: poses relative to the reference within these.
DEDUP_POSITION_TOL = 0.01
DEDUP_YAW_TOL_DEG = 5.0


def roles_for(relation: Relation) -> dict[str, str]:
    """The role names of a relation's arguments (see the module docstring)."""
    a = relation.args
    if relation.name == "together":
        return {f"member_{i + 1}": x for i, x in enumerate(a)}
    if relation.name == "between":
        return {"target": a[0], "reference_1": a[1], "reference_2": a[2]}
    return {"target": a[0], "reference": a[1]}


@dataclass(frozen=True, eq=False)
class Experience:
    """One past success: instruction, arrangement after it, roles and the relation that held."""

    # Unique id, also the file name stem.
    id: str
    # The instruction (one clause) that was carried out.
    instruction: str
    # The objects as they stood after success (SPEC objects).
    objects: tuple[ObjectState, ...]
    # Role -> object id ("target" -> "apple", "reference" -> "bowl").
    roles: Mapping[str, str]
    # The SPEC relation over object ids that held after success.
    relation: Relation
    # "human" (demonstrated) or "robot" (recorded after a verified run).
    source: str = "human"
    # ISO 8601 creation time, UTC.
    created: str = ""
    # The same objects before the step, when known.
    before: tuple[ObjectState, ...] | None = None

    def object(self, object_id: str) -> ObjectState:
        """The experience's object with this id."""
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def arguments(self) -> tuple[ObjectState, ...]:
        """The relation's arguments as objects of the experience."""
        return tuple(self.object(a) for a in self.relation.args)

    def to_yaml(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "id": self.id,
            "instruction": self.instruction,
            "source": self.source,
            "created": self.created,
            "relation": self.relation.to_list(),
            "roles": dict(self.roles),
            "objects": [o.to_yaml() for o in self.objects],
        }
        if self.before is not None:
            d["before"] = [o.to_yaml() for o in self.before]
        return d


def experience_from_dict(data: Any, *, source: str = "experience") -> Experience:
    """An Experience from its YAML structure; ConfigError naming the field otherwise."""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{source}: must be a mapping with id, instruction, relation, objects")
    missing = [k for k in ("id", "instruction", "relation", "objects") if k not in data]
    if missing:
        raise ConfigError(f"{source}: missing field(s) {', '.join(missing)}")
    eid = data["id"]
    if not isinstance(eid, str) or not _ID_RE.match(eid):
        raise ConfigError(f"{source}: id must be [a-z0-9_]+, got {eid!r}")
    instruction = data["instruction"]
    if not isinstance(instruction, str) or not instruction.strip():
        raise ConfigError(f"{source}: instruction must be non-empty text")
    raw_objects = data["objects"]
    if not isinstance(raw_objects, list) or not raw_objects:
        raise ConfigError(
            f"{source}: objects must be a non-empty list of objects (as in a scene file, docs/spec.md)"
        )
    try:
        objects = tuple(
            object_from_dict(d, source=source, index=i) for i, d in enumerate(raw_objects)
        )
        before = data.get("before")
        if before is not None:
            if not isinstance(before, list):
                raise ConfigError(
                    f"{source}: before must be a list of objects (as in a scene file, docs/spec.md)"
                )
            before = tuple(
                object_from_dict(d, source=source, index=i) for i, d in enumerate(before)
            )
    except ConfigError:
        raise
    except Exception as e:  # SceneError: re-raised as the experience's error
        raise ConfigError(str(e)) from None
    rel = data["relation"]
    if not isinstance(rel, list) or len(rel) < 2 or not all(isinstance(x, str) for x in rel):
        raise ConfigError(f"{source}: relation must be [name, id, id, ...], got {rel!r}")
    try:
        relation = Relation.from_list(rel)
    except ValueError as e:
        raise ConfigError(f"{source}: relation: {e}") from None
    ids = {o.id for o in objects}
    unknown = [a for a in relation.args if a not in ids]
    if unknown:
        raise ConfigError(f"{source}: relation names unknown object(s) {', '.join(unknown)}")
    roles = data.get("roles") or roles_for(relation)
    if not isinstance(roles, Mapping) or not all(
        isinstance(k, str) and isinstance(v, str) for k, v in roles.items()
    ):
        raise ConfigError(f"{source}: roles must map role names to object ids")
    bad = [v for v in roles.values() if v not in ids]
    if bad:
        raise ConfigError(f"{source}: roles name unknown object(s) {', '.join(bad)}")
    src = data.get("source", "human")
    if src not in SOURCES:
        raise ConfigError(f"{source}: source must be one of {', '.join(SOURCES)}, got {src!r}")
    created = data.get("created", "")
    if isinstance(created, _dt.datetime | _dt.date):
        created = created.isoformat()
    return Experience(
        id=eid,
        instruction=instruction.strip(),
        objects=objects,
        roles=dict(roles),
        relation=relation,
        source=src,
        created=str(created),
        before=before,
    )


def _normalised_instruction(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", " ", text.lower()).strip()


def _relative_layout(exp: Experience) -> dict[str, tuple[float, float, float]]:
    # Poses relative to the last relation argument (the reference), by role.
    anchor = exp.object(exp.relation.args[-1])
    out = {}
    for role, oid in exp.roles.items():
        o = exp.object(oid)
        out[role] = (o.pose.x - anchor.pose.x, o.pose.y - anchor.pose.y, o.pose.yaw_deg)
    return out


def same_experience(a: Experience, b: Experience) -> bool:
    """Whether two experiences say the same: instruction, relation, role labels and layout."""
    if _normalised_instruction(a.instruction) != _normalised_instruction(b.instruction):
        return False
    if a.relation.name != b.relation.name or set(a.roles) != set(b.roles):
        return False
    for role in a.roles:
        if a.object(a.roles[role]).label != b.object(b.roles[role]).label:
            return False
    la, lb = _relative_layout(a), _relative_layout(b)
    for role in la:
        (xa, ya, ta), (xb, yb, tb) = la[role], lb[role]
        turn = abs((ta - tb + 180.0) % 360.0 - 180.0)
        if math.hypot(xa - xb, ya - yb) > DEDUP_POSITION_TOL or turn > DEDUP_YAW_TOL_DEG:
            return False
    return True


def sentence_for(relation: Relation, scene: Any) -> str:
    """A plain instruction that states a relation over a scene's objects by label."""

    def name(i: str) -> str:
        o = scene.get(i)
        same = [x for x in scene.objects if x.label == o.label]
        return f"the {o.label.replace('_', ' ')}" if len(same) == 1 else i

    a = relation.args
    if relation.name == "together":
        names = [name(i) for i in a]
        return f"put {', '.join(names[:-1])} and {names[-1]} together"
    if relation.name == "between":
        return f"put {name(a[0])} between {name(a[1])} and {name(a[2])}"
    return f"put {name(a[0])} {RELATIONS[relation.name].words} {name(a[1])}"
