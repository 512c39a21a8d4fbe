"""Where an object the memory has not seen belongs: rules by category from remembered places.

A rule is learned from one remembered arrangement: the objects of a kind (the same label,
else the same category) all stood in or on one support ("markers and the highlighter in the
pen tray") -> an unseen object of that kind goes there too; objects of the same label all
stood on the table next to each other ("the dinosaurs together") -> it joins them. The kind
of a label: a few fine groups below (writing things), else the lexicon's taxonomy, else the
embedding model's nearest category (``twin.reasoning.language.fallback.category_of``, with its
threshold and margin). A kind whose remembered members stood in different places teaches no
rule, and an object with no rule stays where it is, named: never a guess.

With a language model the rules may also come from a summarisation prompt over the
remembered arrangements (TidyBot's step, ``twin.reasoning.prompts.preference_rules_prompt``);
they are checked the same way (the support must exist on the table) before use.
"""

from __future__ import annotations

from dataclasses import dataclass

from twin.llm.structured import complete_json
from twin.reasoning.language.fallback import category_of
from twin.reasoning.language.lexicon import TAXONOMY
from twin.reasoning.prompts import preference_rules_prompt
from twin.scene import ObjectState, Pose2

# Finer groups than the taxonomy's, where the taxonomy's would mix unlike things (a
# stapler is stationery, but it does not go with the pens).
FINE: dict[str, frozenset[str]] = {
    "writing thing": frozenset(
        "pen pencil marker highlighter crayon crayons felt_tip biro fountain_pen".split()
    ),
    "citrus": frozenset("lemon lime orange mandarin grapefruit clementine tangerine".split()),
    "lip colour": frozenset("lipstick lip_gloss lipgloss lip_balm lip_liner chapstick".split()),
}


@dataclass(frozen=True)
class Rule:
    """Where an object the memory has not seen goes, and why."""

    # The unseen object.
    object_id: str
    # "on" (in / on a support) or "together" (beside its kind, on the table).
    relation: str
    # The support (on) or the remembered objects it joins (together).
    target: tuple[str, ...]
    # The kind it was matched by ("marker", "writing thing", "fruit").
    kind: str
    # In words: "markers and highlighter went in the pen tray".
    because: str
    # "label", "category", "taxonomy+embedding" or "llm".
    source: str

    def to_json(self) -> dict:
        return {
            "object": self.object_id,
            "relation": self.relation,
            "target": list(self.target),
            "kind": self.kind,
            "because": self.because,
            "source": self.source,
        }


def _key(label: str) -> str:
    return label.lower().strip().replace(" ", "_")


def fine_kind(label: str) -> str | None:
    key = _key(label)
    last = key.split("_")[-1]
    for name, members in FINE.items():
        if key in members or last in members:
            return name
    return None


def coarse_kind(label: str) -> str | None:
    """The taxonomy category of a label: direct membership, else the embedding model's."""
    key = _key(label)
    for name, members in TAXONOMY.items():
        if name == "berry":
            continue
        if key in members:
            return name
    taxonomy = {k: v for k, v in TAXONOMY.items() if k != "berry"}
    category, sure = category_of(label.replace("_", " "), taxonomy)
    return category if sure else None


def _place(o: ObjectState) -> str | None:
    return o.on


def _say(objs: list[ObjectState]) -> str:
    labels = list(dict.fromkeys(o.label for o in objs))
    words = [f"{lab}s" if sum(o.label == lab for o in objs) > 1 else f"the {lab}" for lab in labels]
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def rule_for(
    unseen: ObjectState, remembered: tuple[ObjectState, ...], present: set[str]
) -> tuple[Rule | None, str]:
    """The rule for an unseen object from one arrangement's objects, or (None, why not).

    ``present`` holds the ids on the table now: a rule's support must be there.
    """
    by_id = {o.id: o for o in remembered}

    def support_label(sid: str) -> str:
        return by_id[sid].label if sid in by_id else sid

    def from_peers(peers: list[ObjectState], kind: str, source: str, table_ok: bool):
        places = {_place(p) for p in peers}
        if len(places) != 1:
            where = sorted(support_label(p) if p else "the table" for p in places)
            return None, f"{_say(peers)} stood in different places ({', '.join(where)})"
        (place,) = places
        if place is not None:
            if place not in present:
                return None, f"{_say(peers)} went on the {support_label(place)}, which is not here"
            verb = "in" if getattr(by_id.get(place), "container", False) else "on"
            return Rule(
                unseen.id, "on", (place,), kind,
                f"{_say(peers)} went {verb} the {support_label(place)}", source,
            ), ""  # fmt: skip
        if not table_ok:
            return None, f"{_say(peers)} stood on the table, each in its own place"
        here = [p.id for p in peers if p.id in present]
        if not here:
            return None, f"no {kind} it could join is on the table"
        return Rule(
            unseen.id, "together", tuple(here), kind,
            f"{_say(peers)} stood together on the table", source,
        ), ""  # fmt: skip

    same = [o for o in remembered if _key(o.label) == _key(unseen.label)]
    if same:
        return from_peers(same, unseen.label, "label", table_ok=True)
    fine = fine_kind(unseen.label)
    if fine is not None:
        peers = [o for o in remembered if fine_kind(o.label) == fine]
        if peers:
            return from_peers(peers, fine, "category", table_ok=False)
    coarse = coarse_kind(unseen.label)
    if coarse is not None:
        peers = [o for o in remembered if coarse_kind(o.label) == coarse]
        if peers:
            return from_peers(peers, coarse, "taxonomy+embedding", table_ok=False)
        return None, f"no {coarse} was ever put away here"
    return None, "nothing like it was ever put away here"


def llm_rule_source(model):
    """Rules for unseen objects from a language model (TidyBot's summarisation prompt).

    Returns a callable (scene, arrangements, unseen ids) -> {id: Rule}; a rule whose target
    is not a support or object on the table now, or that says unknown, is dropped (the
    object then stays where it is, named).
    """

    def rules(scene, arrangements, unseen) -> dict[str, Rule]:
        if not unseen or not arrangements:
            return {}
        newest = arrangements[-1]
        remembered = [(o.id, o.label, o.on) for o in newest.objects]
        supports = [(o.id, o.label) for o in scene.objects if o.support or o.container]
        prompt = preference_rules_prompt(
            remembered, [(i, scene.get(i).label) for i in unseen], supports
        )
        reply = complete_json(
            model, system=prompt.system, messages=list(prompt.messages), schema=prompt.schema
        )
        out: dict[str, Rule] = {}
        for item in reply.get("rules", []):
            oid, rel, target = item.get("object"), item.get("relation"), item.get("target") or []
            if oid not in unseen or rel not in ("on", "together") or not target:
                continue
            if not all(scene.has(t) for t in target):
                continue
            if rel == "on" and (len(target) != 1 or not scene.get(target[0]).support):
                continue
            out[oid] = Rule(
                oid, rel, tuple(target), str(item.get("kind") or ""),
                str(item.get("because") or ""), "llm",
            )  # fmt: skip
        return out

    return rules


def rules_from_listing(
    remembered: list[tuple[str, str, str | None]], unseen: list[tuple[str, str]], supports: set[str]
) -> list[dict]:
    """The offline rules over a prompt's listing (the prompt oracle's answer to prompt 5)."""

    def obj(oid: str, label: str, on: str | None) -> ObjectState:
        return ObjectState(
            id=oid, label=label, shape="box", size=(0.05, 0.05, 0.05), pose=Pose2(0, 0, 0), on=on
        )

    objs = tuple(obj(*r) for r in remembered)
    present = {r[0] for r in remembered} | supports
    out = []
    for oid, label in unseen:
        rule, why = rule_for(obj(oid, label, None), objs, present)
        if rule is None:
            out.append({"object": oid, "relation": "unknown", "target": [], "because": why})
        else:
            out.append(
                {"object": oid, "relation": rule.relation, "target": list(rule.target),
                 "kind": rule.kind, "because": rule.because}
            )  # fmt: skip
    return out
