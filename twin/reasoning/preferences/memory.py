"""Restore / put-away through the pipeline: the reading, the chosen arrangement, the goal.

``PreferenceMemory`` holds the remembered arrangements (and "today"); ``with_memory`` wraps a
parser so that an instruction with no relation ("tidy up the desk") becomes one clause whose
relations are the goal's, and ``MemoryPlanner`` wraps a planner so that such a clause is
proposed from the goal; every other clause goes to the wrapped ones unchanged. The proposal is
then verified like any other (the twin's verifier: relations, validity, geometry, reach).
"""

from __future__ import annotations

import datetime as _dt
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

from twin.plan import (
    Finding,
    ParsedClause,
    ParsedInstruction,
    Refusal,
    StepProposal,
    StepRequest,
)
from twin.reasoning import freespace
from twin.reasoning.preferences.arrangement import Arrangement, scene_file_arrangement
from twin.reasoning.preferences.goal import Repair, RestoreGoal, build_goal
from twin.reasoning.preferences.reading import (
    LATEST,
    NAME,
    RestoreAsk,
    named_groups,
    read_restore,
)
from twin.reasoning.preferences.rules import Rule
from twin.relations import Relation
from twin.scene import Pose2, Scene

# An arrangement is of this table when it holds at least this share of today's objects.
MIN_SHARED = 0.4
# Least clearance of a placed pose to other objects on the first proposal (over the twin
# verifier's 5 mm), and the wider ones an object gets after its place was hit (by the open
# fingers, the carried object or the arm), per such rejection.
ROUND_CLEARANCES = (freespace.MIN_CLEARANCE, 0.015, 0.025)
# Proposal rounds a restore clause gets beyond the pipeline's: the verifier's reach check
# stops at the first move it cannot do, so a goal of several objects may need one round
# for each of them (at most this many more).
RESTORE_EXTRA_ROUNDS = 3
# After the arm hit something at a place (or could not reach it), poses this far around it
# are excluded too, metres.
ARM_RING = 0.03


@dataclass(frozen=True)
class RestoreClause(ParsedClause):
    """A clause read as a restore / put-away goal."""

    ask: RestoreAsk | None = None
    goal: RestoreGoal | None = None


@dataclass
class PreferenceMemory:
    """The remembered arrangements a restore instruction draws on."""

    # Oldest first.
    arrangements: list[Arrangement] = field(default_factory=list)
    # The day "yesterday" counts from (None: the real today).
    today: _dt.date | None = None
    # Rules for unseen objects from a language model, by scene id (None: none asked).
    rule_source: Callable[[Scene, Sequence[Arrangement], Sequence[str]], dict[str, Rule]] | None = (
        None
    )
    # The restore clause of the last instruction read (for the result's memory section).
    last_clause: ParsedClause | None = None

    def day(self) -> _dt.date:
        return self.today or _dt.date.today()

    def of_table(self, scene: Scene) -> list[Arrangement]:
        """The arrangements of this table (sharing most of its objects), oldest first."""
        ids = set(scene.ids)
        out = []
        for a in self.arrangements:
            shared = len(ids & set(a.ids))
            if shared >= 2 and shared >= MIN_SHARED * min(len(ids), len(a.ids)):
                out.append(a)
        return sorted(out, key=lambda a: (a.recorded or "", a.created or ""))


def _days(arrs: Sequence[Arrangement]) -> str:
    return ", ".join(dict.fromkeys(a.recorded or "an unknown day" for a in arrs))


def choose(ask: RestoreAsk, table: Sequence[Arrangement]) -> Arrangement | Refusal:
    """The arrangement the words pick among this table's (oldest first)."""
    if ask.select == LATEST:
        return table[-1]
    if ask.select == NAME:
        hits = [a for a in table if a.name == ask.value]
        if hits:
            return hits[-1]
        return Refusal(f"no remembered arrangement of this table is called '{ask.value}'")
    hits = [a for a in table if a.recorded == ask.value]
    if hits:
        return hits[-1]
    return Refusal(
        f"nothing was remembered of this table on {ask.value} ({ask.said}); it was "
        f"remembered on {_days(table)}"
    )


def out_of_place(scene: Scene, table: Sequence[Arrangement]) -> list[str]:
    """Ids not where the newest arrangement had them (rough: another support or > 3 cm)."""
    if not table:
        return list(scene.ids)
    last = table[-1]
    out = []
    for o in scene.objects:
        if not last.has(o.id):
            out.append(o.id)
            continue
        r = last.get(o.id)
        if r.on != o.on or (
            o.on is None and abs(r.pose.x - o.pose.x) + abs(r.pose.y - o.pose.y) > 0.03
        ):
            out.append(o.id)
    return out


def homes_of(table: Sequence[Arrangement]) -> dict[str, str | None]:
    """What each remembered object of this table stood on (None: the table), newest record."""
    out: dict[str, str | None] = {}
    for a in reversed(table):
        for o in a.objects:
            out.setdefault(o.id, o.on)
    return out


def absent_objects(scene: Scene, table: Sequence[Arrangement]) -> list:
    """Remembered objects of this table that are not on it now (newest record of each)."""
    out: dict[str, object] = {}
    for a in reversed(table):
        for o in a.objects:
            if not scene.has(o.id) and o.id not in out:
                out[o.id] = o
    return list(out.values())


def reading_words(goal: RestoreGoal, scene: Scene, ask: RestoreAsk) -> str:
    """The reading in words: "restoring 'work mode' of 2026-12-14: mug right of laptop, ..."."""
    verb = "restoring" if ask.kind == "restore" else "putting back as in"
    parts = []
    shown = 0
    for r in goal.relations:
        if shown >= 8:
            parts.append("...")
            break
        a = r.args
        word = {"on": "in" if getattr(scene.get(a[1]), "container", False) else "on"}.get(
            r.name, r.name.replace("_", " ")
        )
        if r.name == "together":
            parts.append(f"{' and '.join(a)} together")
        else:
            parts.append(f"{a[0]} {word} {a[1]}")
        shown += 1
    text = f"{verb} {goal.arrangement.title()}"
    if parts:
        text += ": " + ", ".join(parts)
    for r in ask.asked:
        text += f"; and, as asked, {r}"
    for rule in goal.rules:
        text += f"; {rule.object_id} goes with its kind ({rule.because})"
    for u in goal.unknown:
        text += f"; {u.sentence()}, so it stays where it is"
    if not goal.placements:
        text += "; everything is already where it belongs"
    return text


def memory_json(goal: RestoreGoal, ask: RestoreAsk, reading: str) -> dict:
    """The JSON result's ``memory`` section: which arrangement, the reading, rules, unknowns."""
    return {
        "kind": ask.kind,
        "select": ask.select,
        "said": ask.said,
        "arrangement": goal.arrangement.id,
        "name": goal.arrangement.name,
        "recorded": goal.arrangement.recorded,
        "origin": goal.arrangement.origin,
        "used": [a.id for a in goal.used],
        "anchor": goal.anchor,
        "shift": [round(goal.shift[0], 4), round(goal.shift[1], 4)],
        "reading": reading,
        "rules": [r.to_json() for r in goal.rules],
        "unknown": [
            {"id": u.object_id, "label": u.label, "why": u.why, "said": u.sentence()}
            for u in goal.unknown
        ],
        "kept": list(goal.kept),
        "ghosts": [{"id": g.id, "pose": g.pose.to_list(), "on": g.on} for g in goal.ghosts],
    }


def read_request(text: str, scene: Scene, memory: PreferenceMemory) -> RestoreAsk | None:
    """The restore / put-away reading of an instruction against this table's memory."""
    table = memory.of_table(scene)
    return read_restore(
        text,
        scene,
        names=[a.name for a in table if a.name],
        today=memory.day(),
        out_of_place=out_of_place(scene, table),
        absent=absent_objects(scene, table),
        homes=homes_of(table),
    )


def restore_clause(
    text: str,
    scene: Scene,
    memory: PreferenceMemory,
    *,
    clearance: float | None = None,
    repair: Repair | None = None,
    ask: RestoreAsk | None = None,
) -> RestoreClause | ParsedClause | None:
    """The restore clause of an instruction (a refusal's clause carries ``error``), or None
    when the instruction is no restore request (``ask``: its reading, when already read)."""
    table = memory.of_table(scene)
    if ask is None:
        ask = read_request(text, scene, memory)
    if ask is None:
        return None
    if ask.error:
        return RestoreClause(text=text, error=ask.error, ask=ask)
    if not table:
        return RestoreClause(
            text=text,
            error="nothing about this table is remembered, so there is no place things "
            "belong yet (record one: twin experiences add --arrangement SCENE_FILE)",
            ask=ask,
        )
    chosen = choose(ask, table)
    if isinstance(chosen, Refusal):
        return RestoreClause(text=text, error=chosen.reason, ask=ask)
    older = tuple(reversed(table)) if ask.select == LATEST else (chosen,)
    extra = None
    if memory.rule_source is not None:
        unseen = [o.id for o in scene.objects if not any(a.has(o.id) for a in table)]
        if ask.objects is not None:
            unseen = [i for i in unseen if i in ask.objects]
        if unseen:
            extra = memory.rule_source(scene, [chosen], unseen)
    goal = build_goal(
        scene,
        chosen,
        ask.objects,
        older=older,
        clearance=clearance if clearance is not None else ROUND_CLEARANCES[0],
        extra_rules=extra,
        repair=repair,
        leave=ask.leave,
        asked=ask.asked,
    )
    if isinstance(goal, Refusal):
        return RestoreClause(text=text, error=goal.reason, ask=ask)
    wrong_place = _not_onto(goal, scene, ask)
    if wrong_place:
        return RestoreClause(text=text, error=wrong_place, ask=ask, goal=goal)
    if ask.kind == "put-away":
        unknown = [u for u in goal.unknown if u.object_id in (ask.objects or ())]
        if unknown:
            return RestoreClause(
                text=text, error="; ".join(u.sentence() for u in unknown), ask=ask, goal=goal
            )
    if not goal.placements:
        return RestoreClause(
            text=text,
            error=f"nothing to do: {reading_words(goal, scene, ask)}",
            ask=ask,
            goal=goal,
        )
    return RestoreClause(text=text, relations=goal.relations, moved=goal.moved, ask=ask, goal=goal)


def _not_onto(goal: RestoreGoal, scene: Scene, ask: RestoreAsk) -> str | None:
    """Why the goal does not put the objects where the words said they go back ("the
    markers back in their box"), or None."""
    ends = {m.id: m.on for m in goal.placements}
    for riders, support in ask.onto:
        for oid in riders:
            if oid in (u.object_id for u in goal.unknown):
                continue  # named apart: "I don't know where ... belongs"
            on = ends.get(oid, scene.get(oid).on if scene.has(oid) else None)
            if on != support:
                where = f"on {on}" if on else "on the table"
                return (
                    f"you said {oid} goes back on {support}, but the memory puts it {where}: "
                    f"say 'put {oid} on {support}' to put it there"
                )
    return None


# "put everything back, and put my mug in front of the water pot", "put it all back like
# last time, but the nail clippers go in the tray", "..., then put the remote ...".
_AND_MORE = re.compile(
    r"^(?P<head>.*?\b(?:everything|it all|all|things|stuff)\b.*?)(?:\s*,\s*|\s+)"
    r"(?P<join>and then|then|and|but)\s+(?P<tail>.+)$",
    re.IGNORECASE,
)
# "the toy car goes with the playdough": a placement said as where it goes.
_GOES = re.compile(
    r"^(?:(?:the|my|your|our)\s+)?(?P<what>.+?)\s+(?:goes|go|belongs?|should go)\s+"
    r"(?P<where>.+)$",
    re.IGNORECASE,
)


def _restore_and_more(
    text: str, scene: Scene, memory: PreferenceMemory, parse
) -> ParsedInstruction | None:
    """A restore of the table with a placement of its own besides ("put everything back,
    and put the marker pen behind the pruners"), or None where the text is not one.

    The placement is read by the ordinary reader; what it moves is out of the restore.
    "and" / "but": one step whose goal holds both; "then": the restore, then the placement.
    """
    m = _AND_MORE.match(text.strip())
    if m is None:
        return None
    head, join, tail = m.group("head"), m.group("join").lower(), m.group("tail")
    ask = read_request(head, scene, memory)
    if ask is None or ask.error or ask.objects is not None:
        return None
    goes = _GOES.match(tail)
    more = None
    if goes is not None and not re.match(r"^(put|place|move|set|stand|lay)\b", tail, re.I):
        where = goes.group("where").strip()
        what = named_groups(goes.group("what"), scene)
        with_ = named_groups(where[5:], scene) if where.lower().startswith("with ") else []
        if len(what) == 1 and len(what[0][0]) == 1 and len(with_) == 1:
            # "the toy car goes with the playdough": near them (each of them where the
            # playdough is several).
            oid = what[0][0][0].id
            rels = tuple(Relation("near", (oid, o.id)) for o in with_[0][0] if o.id != oid)
            more = ParsedInstruction(
                text=tail, clauses=(ParsedClause(text=tail, relations=rels, moved=(oid,)),)
            )
        else:
            where = re.sub(r"^with\b", "next to", where, flags=re.I)
            tail = f"put the {goes.group('what')} {where}"
    if more is None:
        more = parse(tail, scene)
    if not more.clauses or not all(c.relations and not c.error for c in more.clauses):
        return None
    moved = tuple(dict.fromkeys(i for c in more.clauses for i in c.moved))
    if not moved:
        return None
    ask = replace(ask, leave=tuple(dict.fromkeys((*ask.leave, *moved))))
    if join.endswith("then"):
        first = restore_clause(head, scene, memory, ask=ask)
        if first is None:
            return None
        return ParsedInstruction(text=text, clauses=(first, *more.clauses))
    relations = tuple(r for c in more.clauses for r in c.relations)
    ask = replace(ask, text=text, asked=relations)
    clause = restore_clause(text, scene, memory, ask=ask)
    if clause is None:
        return None
    return ParsedInstruction(text=text, clauses=(clause,))


def with_memory(
    parse: Callable[[str, Scene], ParsedInstruction], memory: PreferenceMemory
) -> Callable[[str, Scene], ParsedInstruction]:
    """A parser that reads an instruction with no relation as a restore / put-away goal."""

    def parse_with_memory(text: str, scene: Scene) -> ParsedInstruction:
        parsed = parse(text, scene)
        if parsed.clauses and all(c.relations and not c.error for c in parsed.clauses):
            return parsed
        mixed = _restore_and_more(text, scene, memory, parse)
        if mixed is not None:
            memory.last_clause = mixed.clauses[0]
            return mixed
        clause = restore_clause(text, scene, memory)
        memory.last_clause = clause
        if clause is None:
            return parsed
        return ParsedInstruction(text=text, clauses=(clause,))

    parse_with_memory.memory = memory  # type: ignore[attr-defined]
    return parse_with_memory


class MemoryPlanner:
    """A planner that proposes a restore clause from its goal; the wrapped one otherwise."""

    def __init__(self, inner, memory: PreferenceMemory) -> None:
        self.inner = inner
        self.memory = memory
        self.name = inner.name
        # Goals re-built for a repair, by (clause, repair), with the scene they were built on:
        # each round re-derives the earlier rounds' goals, which are then not searched again.
        self._rebuilt: dict[tuple[str, Repair], tuple[Scene, object]] = {}

    def _rebuild(self, request: StepRequest, repair: Repair):
        key = (request.clause, repair)
        hit = self._rebuilt.get(key)
        if hit is not None and hit[0] is request.scene:
            return hit[1]
        ask = getattr(request.parsed, "ask", None)
        again = restore_clause(request.clause, request.scene, self.memory, repair=repair, ask=ask)
        if len(self._rebuilt) > 64:
            self._rebuilt.clear()
        self._rebuilt[key] = (request.scene, again)
        return again

    @property
    def llm_calls(self) -> int:
        return int(getattr(self.inner, "llm_calls", 0) or 0)

    def __getattr__(self, item):
        return getattr(self.inner, item)

    def propose(self, request: StepRequest) -> StepProposal | Refusal:
        parsed = request.parsed
        if not isinstance(parsed, RestoreClause):
            return self.inner.propose(request)
        if parsed.error or parsed.goal is None:
            return Refusal(parsed.error or f"no placement was understood in '{request.clause}'")
        goal = parsed.goal
        # Re-derive each rejected round's goal and what its findings teach (the planner
        # keeps no state: the same findings give the same repairs).
        repair = Repair(clearance=ROUND_CLEARANCES[0])
        for round_no, found in enumerate(request.findings):
            learnt = learn(repair, goal, found, round_no=round_no)
            if isinstance(learnt, Refusal):
                return learnt  # the pipeline adds the last check's words
            repair = learnt
            # Too tight for all it learnt: the wider margins and the turns let go (the
            # exclusions and the order stay).
            for variant in (
                repair,
                replace(repair, clearance=ROUND_CLEARANCES[0], wide=(), turned=frozenset()),
            ):
                again = self._rebuild(request, variant)
                if _usable(again, parsed):
                    repair = variant
                    break
            if not _usable(again, parsed):
                why = getattr(again, "error", None) or "no other placement"
                return Refusal(f"no other placement restores the arrangement ({why})")
            goal = again.goal
        if goal.moved_aside and not request.make_room:
            ids = ", ".join(m.id for m in goal.moved_aside)
            return Refusal(
                f"{ids} stands where the arrangement puts something; making room is off "
                "(--no-make-room): move it aside first, or allow making room",
                needs_aside=tuple(m.id for m in goal.moved_aside),
            )
        return StepProposal(
            clause=request.clause,
            placements=goal.placements,
            relations=parsed.relations,
            reference=goal.arrangement.id,
            notes=reading_words(goal, request.scene, parsed.ask),
            moved_aside=goal.moved_aside,
        )


def _usable(clause, parsed: RestoreClause) -> bool:
    """Whether a re-built restore clause has a goal within the first one's objects."""
    return (
        isinstance(clause, RestoreClause)
        and clause.goal is not None
        and not clause.error
        and set(clause.goal.moved) <= set(parsed.moved)
    )


def restore_rounds(clause: ParsedClause, max_rounds: int) -> int:
    """Proposal rounds for a clause: a restore goal of several objects gets one more round
    per object beyond the first (at most RESTORE_EXTRA_ROUNDS more)."""
    if not isinstance(clause, RestoreClause) or clause.goal is None or max_rounds < 1:
        return max_rounds
    return max_rounds + min(max(len(clause.goal.placements) - 1, 0), RESTORE_EXTRA_ROUNDS)


def learn(
    repair: Repair, goal: RestoreGoal, findings: Sequence[Finding], *, round_no: int
) -> Repair | Refusal:
    """The repair after a rejected proposal of ``goal``, from its typed findings.

    - a place the fingers, the carried object or the arm hit, or out of reach: that pose is
      excluded, the object gets more room around it, and after an open-gripper hit its
      fingers close along the other axis;
    - a pick blocked by an object the goal restores: that one moves first (or after it,
      where it was already placed in the way);
    - a pick blocked by anything else (a bystander, the arm's reach): no placement of the
      goal changes it, so it is a Refusal;
    - no finding at all (geometry, margin): more room around every placed pose.
    """
    order = [m.id for m in goal.placements]
    poses = {m.id: m.pose for m in goal.placements}
    excluded = list(repair.excluded)
    turned = set(repair.turned)
    wide = dict(repair.wide)
    before = list(repair.before)
    clearance = repair.clearance
    if not findings:
        clearance = ROUND_CLEARANCES[min(round_no + 1, len(ROUND_CLEARANCES) - 1)]
    for f in findings:
        oid = f.object_id
        if oid is None or oid not in poses:
            continue
        if f.phase == "pick":
            blockers = [b for b in f.blocking if b in poses and b != oid]
            if not blockers:
                return Refusal(f"{oid} cannot be picked where it stands, whatever goes where")
            for b in blockers:
                pair = (oid, b) if order.index(b) < order.index(oid) else (b, oid)
                if pair[::-1] in before:
                    return Refusal(f"{oid} and {b} are each in the way of the other's pick")
                if pair not in before:
                    before.append(pair)
            continue
        if f.phase != "place":
            continue  # a grasp that fits nowhere, a grip that slips: no pose changes it
        excluded.append((oid, poses[oid]))
        if (f.robot_part or "").startswith("arm:") or f.reason == "reach":
            # The arm's reach or links: the neighbourhood of that pose is no better.
            x, y, yaw = poses[oid].x, poses[oid].y, poses[oid].yaw
            excluded += [
                (oid, Pose2(x + dx, y + dy, yaw))
                for dx, dy in ((ARM_RING, 0.0), (-ARM_RING, 0.0), (0.0, ARM_RING), (0.0, -ARM_RING))
            ]
        steps = sum(1 for i, _ in repair.excluded if i == oid) + 1
        wide[oid] = ROUND_CLEARANCES[min(steps, len(ROUND_CLEARANCES) - 1)]
        if f.open_gripper_hit or (f.hits and f.keyframe == "release"):
            turned ^= {oid}
    return replace(
        repair,
        clearance=clearance,
        wide=tuple(wide.items()),
        excluded=tuple(excluded),
        turned=frozenset(turned),
        before=tuple(before),
    )


def memory_from_scene_files(paths: Sequence, *, today: str | None = None) -> PreferenceMemory:
    """A temporary memory of scene files recorded oldest first (a benchmark task's
    ``memory``): held in this process only, the user's memory is never read or written."""
    arrangements = [
        scene_file_arrangement(p, arrangement_id=f"memory_{i + 1}_{_stem(p)}")
        for i, p in enumerate(paths)
    ]
    day = _dt.date.fromisoformat(today) if today else None
    return PreferenceMemory(arrangements=arrangements, today=day)


def _stem(path) -> str:
    return re.sub(r"[^a-z0-9]+", "_", Path(path).stem.lower()).strip("_")[:40] or "scene"
