"""One clause's words -> SPEC relations: mentions and placement phrases, wherever they are.

The clause is cut into units: placement phrases of the bank (longest first), noun
phrases, conjunctions, "except", "too", verbs and filler. Roles follow from the order of
mentions and phrases, not from a verb template: the mentions before a phrase are what
is placed, the first mention after it is the reference, and mentions left over before the
next phrase are the next placement's objects ("put the carrot next to the eggplant and
the potato next to the pineapple"). So "the cup should end up behind the plate", "would
you mind putting the cup behind the plate" and "cup behind plate" read alike. Pronouns
bind to the previous clause ("it", "them", "there"), "the other one" to the rest of a
group, "too" repeats the last placement. Anything not understood is an error naming the
words, never a guess.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from twin.reasoning.language import fallback, lexicon, phrases, tokens
from twin.reasoning.language.mentions import (
    SIZE_RATIO,
    ClauseError,
    Mention,
    Nouns,
    ground,
    label_text,
)
from twin.reasoning.language.units import SUPPORTED, Unit, cut, drop_from, except_first
from twin.relations import RELATIONS, Relation, direction_of, gap, holds
from twin.scene import ObjectState, Scene

# Relations that can pick an object ("the cup next to the teapot").
_PICKING = frozenset("on beside near far_from left_of right_of in_front_of behind between".split())
# Relations that may hold to each of several references ("away from the glasses").
_EACH = frozenset({"far_from", "near", "beside"})
# "closest to": the nearest must be nearer than the next by this much (m), else ambiguous.
PICK_MARGIN = 0.02


@dataclass
class Context:
    """What earlier clauses said, for pronouns and ellipsis."""

    # Ids the previous clause placed, and its references.
    targets: tuple[str, ...] = ()
    references: tuple[str, ...] = ()
    # The previous clause's relations.
    relations: tuple[Relation, ...] = ()
    # Every id named so far.
    mentioned: tuple[str, ...] = ()
    # Groups an indefinite mention picked from ("one of the blocks").
    groups: list[tuple[str, ...]] = field(default_factory=list)
    # What each object earlier clauses moved rests on after them (None: the table), so
    # that "..., then take it off" knows what it is on by then.
    resting: tuple[tuple[str, str | None], ...] = ()
    # What a remark before named ("careful with the eggs!"): "them" may mean it alone.
    remarked: tuple[str, ...] = ()


@dataclass
class Reading:
    """A clause read: its relations and the objects it moves."""

    relations: tuple[Relation, ...]
    moved: tuple[str, ...]
    references: tuple[str, ...]
    # Groups that "one of the ..." picked from, for "the other one" in a later clause.
    groups: tuple[tuple[str, ...], ...] = ()
    # Words read past (unknown modifiers where one object was left).
    ignored: tuple[str, ...] = ()
    # References that the words before the relation also named ("arrange the mugs so the
    # white one is left of the black one": the black mug is one of the mugs).
    movable_references: tuple[str, ...] = ()


class _Reader:
    def __init__(self, scene: Scene, context: Context, nouns: Nouns) -> None:
        self.scene = scene
        self.ctx = context
        self.nouns = nouns
        self.mentioned = list(context.mentioned)
        last = context.targets[-1] if context.targets else None
        self.last_label = label_text(scene.get(last)) if last and scene.has(last) else None
        self.verbs: list[str] = []
        self.indefinite: list[Mention] = []
        self.others: list[Mention] = []
        self._last_refs: list[ObjectState] = []
        self._everything = False
        self.ignored: list[str] = []
        self.modified: dict[str, str] = {}
        # "take the beaker that's in the tray and put it ...": (object, what it rests on),
        # picked out by what it rests on; leaving it there is not what was asked.
        self.taken_from: list[tuple[str, str]] = []

    # --- mentions ---------------------------------------------------------------------

    def _ground(self, unit: Unit) -> Mention:
        # "the right one" after "the left coaster", "the red one" after "the blue ball of
        # yarn": the label last said with a word of the same kind, else the last one shared.
        kinds = _modifier_kinds([*unit.words, *unit.positions])
        antecedent = next((self.modified[k] for k in kinds if k in self.modified), self.last_label)
        m = ground(
            unit.words,
            self.nouns,
            antecedent=antecedent,
            mentioned=tuple(self.mentioned),
            extra_positions=tuple(unit.positions),
            groups=tuple(g.group for g in self.indefinite) + tuple(self.ctx.groups),
            resting=self.ctx.resting,
        )
        if m.objects:
            # "the red one": one of the last label named that several objects share.
            lab = label_text(m.objects[-1])
            if self.last_label is None or sum(label_text(o) == lab for o in self.scene.objects) > 1:
                self.last_label = lab
            if unit.words[-1] not in lexicon.GENERIC:
                for k in kinds:
                    self.modified[k] = lab
            self.mentioned += [o.id for o in m.objects]
        self.ignored += list(m.ignored)
        if m.group:
            self.indefinite.append(m)
        if m.other:
            self.others.append(m)
        return m

    def _bind_target(self, m: Mention, before: list[ObjectState]) -> list[ObjectState]:
        """A pronoun in the placed role: this clause's earlier object, else the last clause's."""
        if before:
            return []  # "pick up the pear and set it ...": the pear, already counted
        ids = self.ctx.targets
        if not ids:
            raise ClauseError(f"'{m.pronoun}' refers to nothing: name the object to move")
        if m.pronoun in lexicon.PRONOUNS_SINGULAR and len(ids) > 1:
            raise ClauseError(f"'{m.pronoun}' could mean {_or(ids)}: say which")
        return [self.scene.get(i) for i in ids]

    def _bind_reference(
        self,
        m: Mention,
        targets: list[ObjectState],
        earlier: list[tuple[list, list]],
        phrase: phrases.Phrase,
    ) -> list[ObjectState]:
        """A pronoun as the reference: what was placed just before (this clause's last
        placement, else the last clause's), unless it is placed now or cannot serve ("on it"
        needs a support); then that placement's reference. Two candidates in that role
        ("put the cup near the bowl and the pen near the tray, then ... next to it"): a
        refusal that lists them."""
        placed = {o.id for o in targets}
        # In this clause a parallel placement's reference comes first ("one play-doh in
        # front of the plate and the other behind it", "the juice box left of the plate and
        # the sippy cup on its right": the plate); after an earlier clause, what it placed.
        layers = [([o.id for o in r], [o.id for o in t]) for t, r in reversed(earlier)]
        layers.append((list(self.ctx.targets), list(self.ctx.references)))
        singular = m.pronoun in lexicon.PRONOUNS_SINGULAR
        for t_ids, r_ids in layers:
            for ids in (t_ids, r_ids):
                rest = [i for i in ids if i not in placed]
                if not rest or len(rest) != len(ids):
                    continue
                if phrase.kind == "on" and not all(_holds(self.scene.get(i), phrase) for i in rest):
                    continue
                if singular and len(rest) > 1:
                    raise ClauseError(f"'{m.pronoun}' could mean {_or(rest)}: say which")
                if (
                    not singular
                    and len(rest) < 2
                    and tuple(rest) != self.ctx.remarked
                    and not label_text(self.scene.get(rest[0])).endswith("s")  # the scissors
                ):
                    continue
                return [self.scene.get(i) for i in rest]
        raise ClauseError(f"'{m.pronoun}' refers to nothing here: name the reference object")

    # --- the clause -------------------------------------------------------------------

    def _restrict(self, units: list[Unit]) -> list[Unit]:
        """Relations that pick an object rather than place it: "the can that's next to the
        bottle", "the block closest to the duck", "the pen that's between the other two", and
        "the play-doh next to the car (on the plate)" where the noun alone fits several and a
        placement follows. Evaluated on the scene by the SPEC's definitions; refused when
        none or several fit."""
        out: list[Unit] = []
        k = 0
        while k < len(units):
            u = units[k]
            if u.kind == "that":
                k += 1
                continue
            j = k + 1
            marked = j < len(units) and units[j].kind == "that"
            j += marked
            rel = units[j] if j < len(units) else None
            if (
                u.kind != "np"
                or rel is None
                or rel.kind != "rel"
                or rel.phrase.kind not in _PICKING
                or u.words[0] in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL
            ):
                out.append(u)
                k += 1
                continue
            want = 2 if rel.phrase.kind == "between" else 1
            r, ref_units = j + 1, []
            while r < len(units) and len(ref_units) < want:
                if units[r].kind == "np":
                    ref_units.append(units[r])
                    # (Not "between the scissors and ...": one object whose label is plural.)
                    if want == 2 and (
                        "two" in units[r].words
                        or units[r].words[-1].endswith("s")
                        and len(self._any_of(units[r])) != 1
                    ):
                        r += 1
                        break  # "between the two mugs", "between the other two"
                elif units[r].kind != "conj":
                    break
                r += 1
            later = any(
                v.kind == "rel" and v.phrase.kind not in ("position", "to", "table")
                for v in units[r:]
            )
            if set(rel.phrase.text.split()) & {"closer", "nearer", "closest", "nearest"}:
                rel.phrase = phrases.Phrase(rel.phrase.kind, rel.phrase.text, "most")
            cands = self._candidates(u)
            restrictive = marked or rel.phrase.detail == "most" or (later and len(cands) > 1)
            if not restrictive or not ref_units:
                out.append(u)
                k += 1
                continue
            chosen = self._pick_by(u, cands, rel.phrase, ref_units)
            u.mention = Mention(" ".join(u.words), (chosen,))
            under = self._rests_on(chosen)
            if rel.phrase.kind == "on" and under is not None:
                self.taken_from.append((chosen.id, under))
            self.mentioned.append(chosen.id)
            self.last_label = label_text(chosen)
            out.append(u)
            k = r
        return out

    def _candidates(self, u: Unit) -> list[ObjectState]:
        try:
            m = ground(
                u.words,
                self.nouns,
                antecedent=self.last_label,
                mentioned=tuple(self.mentioned),
                extra_positions=tuple(u.positions),
                candidates=True,
            )
        except ClauseError:
            return []
        return list(m.objects)

    def _any_of(self, u: Unit) -> set[str]:
        """The ids a noun phrase could mean (empty when it names nothing here)."""
        return {o.id for o in self._candidates(u)}

    def _pick_by(
        self, u: Unit, cands: list[ObjectState], phrase: phrases.Phrase, ref_units: list[Unit]
    ) -> ObjectState:
        text = " ".join(u.words)
        if not cands:
            self._ground(u)  # says what is wrong with the words
            raise ClauseError(f"there is no {text} on the table")
        others = any("other" in v.words for v in ref_units)
        fixed: list[ObjectState] = []
        if not others:
            for v in ref_units:
                try:
                    m = self._ground(v)
                except ClauseError:
                    # "the cup that's on the saucer" of two saucers: the one cup resting on
                    # either (refused below when none or several do).
                    if phrase.kind != "on" or len(ref_units) != 1:
                        raise
                    on_any = [c for c in cands if self._rests_on(c) in self._any_of(v)]
                    if len(on_any) != 1:
                        raise
                    return on_any[0]
                if m.pronoun:
                    raise ClauseError(f"'{m.text}' in '{text} {phrase.text}': name the object")
                fixed += [o for o in m.objects if o not in fixed]

        def refs_for(c: ObjectState) -> list[ObjectState]:
            # Never itself: "the pawn closest to the green pawn" is another pawn.
            return [o for o in (cands if others else fixed) if o.id != c.id]

        if not others and fixed:
            cands = [c for c in cands if c not in fixed]

        kind = phrase.kind
        if phrase.detail == "most":
            scored = sorted(
                (min(gap(c, o) for o in refs_for(c)), c.id) for c in cands if refs_for(c)
            )
            if kind == "far_from":
                scored.reverse()
            if not scored:
                raise ClauseError(f"'{text} {phrase.text}' what? name the reference object")
            if len(scored) > 1 and abs(scored[0][0] - scored[1][0]) < PICK_MARGIN:
                raise ClauseError(
                    f"'{text} {phrase.text}' could mean {_or([scored[0][1], scored[1][1]])}: "
                    "they are about as close; say which"
                )
            return self.scene.get(scored[0][1])

        def fits(c: ObjectState) -> bool:
            refs = refs_for(c)
            if c in refs or not refs:
                return False
            if kind == "on":
                return len(refs) == 1 and self._rests_on(c) == refs[0].id
            if kind == "between":
                return len(refs) == 2 and holds(
                    self.scene, Relation("between", (c.id, refs[0].id, refs[1].id))
                )
            return all(holds(self.scene, Relation(kind, (c.id, o.id))) for o in refs)

        found = [c for c in cands if fits(c)]
        said = f"{text} {phrase.text} {' and '.join(' '.join(v.words) for v in ref_units)}"
        if len(found) == 1:
            return found[0]
        if not found:
            raise ClauseError(
                f"no {label_text(cands[0])} here is {said.split(' ', 2)[-1]}: say which"
            )
        raise ClauseError(f"'{said}' could mean {_or([o.id for o in found])}: say which")

    def _line(self, ws: list[str]) -> Reading:
        """A row by size (``tokens.LINE_UP``): the objects ranked by the size word, the first
        at the side said, each left of the next; neighbours must differ clearly (SIZE_RATIO),
        else a refusal naming the two."""
        word, side, attr, np = ws[1], ws[2], ws[3], ws[4:]
        # "the bottles and the toothpaste": each noun phrase grounded, all in one line.
        groups, part = [], []
        for w in [*np, "and"]:
            if w in ("and", ","):
                if part:
                    groups.append(part)
                part = []
            else:
                part.append(w)
        objs, plural = [], len(groups) > 1
        for g in groups:
            m = self._ground(Unit("np", g))
            plural |= m.plural
            objs += [o for o in m.objects if o not in objs]
        if not plural or len(objs) < 2:
            raise ClauseError(f"'{' '.join(np)}': a line needs at least two objects")
        sign = lexicon.SIZES[word][1]
        if attr == "length" and all(o.height > o.length for o in objs):
            attr = "height"  # "shortest": upright things are short in height

        def value(o: ObjectState) -> float:
            return {"area": o.footprint_area, "length": o.length, "height": o.height}[attr]

        ranked = sorted(objs, key=lambda o: -sign * value(o))
        for a, b in itertools.pairwise(ranked):
            if max(value(a), value(b)) < SIZE_RATIO * min(value(a), value(b)):
                raise ClauseError(
                    f"the {self._name(a)} and the {self._name(b)} are about the same "
                    f"{ {'area': 'size'}.get(attr, attr) }: say which goes where in the line"
                )
        if side == "right":
            ranked.reverse()
        rels = tuple(Relation("left_of", (a.id, b.id)) for a, b in itertools.pairwise(ranked))
        return Reading(rels, tuple(o.id for o in ranked), ())

    def read(self, ws: list[str]) -> Reading:
        if ws[:1] == [tokens.LINE_UP]:
            return self._line(ws)
        units = self._restrict(self._fallback_relation(cut(ws, self.nouns), ws))
        kinds = {u.phrase.kind for u in units if u.kind == "rel"}
        if kinds - {"to", "from", "table"}:
            # A real placement is said: "to" was a plain preposition, "on the table" and
            # "from" only say where things are now.
            units = [u for u in units if not (u.kind == "rel" and u.phrase.kind in ("to", "table"))]
            if "from" in kinds and not set(ws) & lexicon.TAKE_VERBS:
                units = drop_from(units)
        elif "to" in kinds:
            units = drop_from(units)
        self.verbs = [u.words[0] for u in units if u.kind == "verb"]
        units = except_first(self._attach_positions(units))
        rels = [k for k, u in enumerate(units) if u.kind == "rel"]
        if not rels:
            return self._without_phrase(units, ws)
        out: list[Relation] = []
        moved: list[str] = []
        refs_all: list[str] = []
        also: list[str] = []
        earlier: list[tuple[list, list]] = []
        start = 0
        prev_targets: list[ObjectState] = []
        for n, k in enumerate(rels):
            phrase = units[k].phrase
            assert phrase is not None
            end = rels[n + 1] if n + 1 < len(rels) else len(units)
            after = units[k + 1 : end]
            if phrase.kind == "tower_of":
                targets, refs, used, too = self._objects(after), [], len(after), False
                self._one_group = _one_group(after)
            else:
                targets = self._targets(units[start:k], prev_targets)
                self._one_group = _one_group(units[start:k])
                refs, used, too = self._references(after, phrase, targets, earlier)
            if not targets:
                raise ClauseError(
                    f"I did not understand what to put {phrase.text} in '{_text(ws)}'"
                )
            relations, refs, placed = self._relations(phrase, targets, refs, ws)
            also += [r.id for r in refs if r in targets and r not in placed and r.id not in also]
            if phrase.kind == "there" and (too or phrase.text.endswith("too")):
                relations += self._kept(targets)  # "there too": the earlier ones stay
            out += relations
            moved += [t.id for t in placed if t.id not in moved]
            refs_all += [r.id for r in refs]
            earlier.append((targets, refs))
            prev_targets = placed  # "take everything off the mat and put it ...": what came off
            rest = [u for u in after[used:] if u.kind == "np"]
            if too and rest:
                extra = self._objects(rest)
                more, _, placed = self._relations(phrase, extra, refs, ws)
                out += more
                moved += [t.id for t in placed if t.id not in moved]
                earlier.append((extra, refs))
                start = end
            elif rest and n + 1 == len(rels):
                names = " and ".join(" ".join(u.words) for u in rest)
                raise ClauseError(
                    f"'{phrase.text}' is followed by more than one object ({names}): say one "
                    f"placement per object, e.g. '{phrase.text} the first and "
                    f"{phrase.text} the second'"
                )
            else:
                start = k + 1 + used
        if set(ws) & lexicon.TAKE_VERBS:
            # "take the beaker that's in the tray and put it in front of the burner": off the
            # tray too, unless the clause already puts it on something or takes it off.
            for obj, under in self.taken_from:
                if obj in moved and not any(
                    r.name in ("on", "off") and r.args[0] == obj for r in out
                ):
                    out.append(Relation("off", (obj, under)))
        out = self._other_assignment(out)
        return Reading(
            tuple(dict.fromkeys(out)),
            tuple(moved),
            tuple(dict.fromkeys(refs_all)),
            tuple(m.group for m in self.indefinite),
            tuple(dict.fromkeys(self.ignored)),
            tuple(i for i in also if i not in moved),
        )

    def _attach_positions(self, units: list[Unit]) -> list[Unit]:
        """Bare sides ("the tomato on the left"): a modifier of the noun before, when a
        placement follows; else a side of the last reference ("and the other to the right")."""
        out: list[Unit] = []
        for k, u in enumerate(units):
            if u.kind == "rel" and u.phrase.kind == "position":
                later = any(v.kind == "rel" and v.phrase.kind != "position" for v in units[k + 1 :])
                earlier_rel = any(v.kind == "rel" for v in out)
                following_np = any(v.kind == "np" for v in units[k + 1 :])
                last_rel = max((j for j, v in enumerate(out) if v.kind == "rel"), default=-1)
                nps_since = sum(1 for v in out[last_rel + 1 :] if v.kind == "np")
                # Right after the one noun since the last phrase: it says which one that is
                # ("the tomato on the left goes ...", "left of the plate on the right").
                if out and out[-1].kind == "np" and nps_since == 1 and (later or earlier_rel):
                    out[-1].positions.append(u.phrase.detail)
                    continue
                if earlier_rel and not following_np:
                    side = u.phrase.detail
                    kind = {"left": "left_of", "right": "right_of", "front": "in_front_of"}.get(
                        side, "behind"
                    )
                    out.append(
                        Unit("rel", u.words, phrase=phrases.Phrase(kind, u.phrase.text, "same"))
                    )
                    continue
                raise ClauseError(
                    f"'{u.phrase.text}' of what? say which object it should be "
                    f"{RELATIONS[_side_kind(u.phrase.detail)].said}"
                )
            out.append(u)
        return out

    def _fallback_relation(self, units: list[Unit], ws: list[str]) -> list[Unit]:
        """Unknown words between two mentions: the whole span between them ("in proximity
        to") is matched by the embedding against the phrase bank, accepted above a margin."""
        unknown = [k for k, u in enumerate(units) if u.kind == "unknown"]
        if not unknown:
            return units
        k = unknown[0]
        words = " ".join(units[k].words)
        left = max((j for j in range(k) if units[j].kind == "np"), default=None)
        right = next((j for j in range(k + 1, len(units)) if units[j].kind == "np"), None)
        span = units[left + 1 : right] if left is not None and right is not None else []
        outside = [u for u in units if u.kind == "rel" and not any(u is v for v in span)]
        if (
            len(unknown) > 1
            or outside
            or not span
            or any(u.kind != "rel" and u.kind != "unknown" for u in span)
        ):
            if len(unknown) > 1 or outside:
                raise ClauseError(f"I did not understand '{words}' in '{_text(ws)}'")
            span = [units[k]]
        said = [w for u in span for w in u.words]
        ref = units[right].words if right is not None else []
        if ref[:1] == ["of"]:
            said.append("of")
        text = " ".join(said)
        kind, near = fallback.nearest_relation(text)
        if kind is not None and left is not None and right is not None:
            if ref[:1] == ["of"]:
                units[right] = Unit("np", ref[1:])
            phrase = phrases.Phrase(kind, text, "embedding")
            start, end = left + 1, left + 1 + len(span)
            return [*units[:start], Unit("rel", said, phrase=phrase), *units[end:]]
        kind = _kind_of(near)
        suggestion = RELATIONS[kind].said if kind in RELATIONS else near
        raise ClauseError(
            f"I did not understand '{text}' in '{_text(ws)}': did you mean '{suggestion}'?"
        )

    def _objects(self, units: list[Unit]) -> list[ObjectState]:
        objs: list[ObjectState] = []
        for u in units:
            if u.kind == "np":
                m = u.mention or self._ground(u)
                u.mention = m
                if m.pronoun:
                    objs += [o for o in self._bind_target(m, objs) if o not in objs]
                else:
                    objs += [o for o in m.objects if o not in objs]
        return objs

    def _targets(self, units: list[Unit], prev_targets: list[ObjectState]) -> list[ObjectState]:
        objs: list[ObjectState] = []
        excluded: list[ObjectState] = []
        mode = "add"
        everything = False
        for u in units:
            if u.kind == "except":
                if not objs:
                    raise ClauseError(f"'{' '.join(u.words)}' what? nothing was named before it")
                mode = "except"
                continue
            if u.kind != "np":
                continue
            if mode == "except" and u.mention is None and u.words[0] not in lexicon.PRONOUNS_PLURAL:
                # "but leave the play-doh out": every object the words fit stays.
                cands = self._candidates(u)
                if cands:
                    u.mention = Mention(" ".join(u.words), tuple(cands), plural=True)
            m = u.mention or self._ground(u)
            u.mention = m
            # A group ("all the vegetables", "everything") never includes its own reference.
            everything = everything or m.everything or (m.plural and mode == "add")
            if m.pronoun and not objs and prev_targets:
                found = list(prev_targets)  # "take X out of Y and put it beside Z"
            elif m.pronoun:
                found = self._bind_target(m, objs)
            else:
                found = list(m.objects)
            if mode == "except":
                excluded += found
            else:
                objs += [o for o in found if o not in objs]
        if excluded:
            objs = [o for o in objs if o not in excluded]
            if not objs:
                raise ClauseError("nothing is left to move once the exceptions are taken out")
        if not objs and not units:
            objs = list(prev_targets) or [self.scene.get(i) for i in self.ctx.targets]
        self._everything = everything
        return objs

    def _references(
        self, after: list[Unit], phrase: phrases.Phrase, targets: list, earlier: list
    ) -> tuple[list[ObjectState], int, bool]:
        """(references, how many units they take, whether a 'too' follows)."""
        nps = [k for k, u in enumerate(after) if u.kind == "np"]
        too = any(u.kind == "too" for u in after)
        if phrase.kind in (
            "together", "each_beside", "each_near", "each_far", "stack", "there", "table",
        ):  # fmt: skip
            return [], 0, too
        if phrase.detail == "same":
            return [], 0, too
        if phrase.detail == "its":
            return (
                self._bind_reference(Mention("its", pronoun="it"), targets, earlier, phrase),
                0,
                too,
            )
        want = 2 if phrase.kind == "between" else 1
        refs: list[ObjectState] = []
        used = 0
        for k in nps:
            if len(refs) >= want:
                break
            u = after[k]
            try:
                m = u.mention or self._ground(u)
            except ClauseError:
                # "take the chalk off the fabric" of two fabrics: the one it lies on.
                under = {self._rests_on(t) for t in targets}
                if phrase.kind not in ("off", "from") or not targets or len(under) != 1:
                    raise
                (below,) = under
                if below is None or below not in self._any_of(u):
                    raise
                m = Mention(" ".join(u.words), (self.scene.get(below),))
            u.mention = m
            if m.pronoun:
                found = self._bind_reference(m, targets, earlier, phrase)
            else:
                found = list(m.objects)
                if m.everything:
                    raise ClauseError(f"'{m.text}' cannot be the reference of '{phrase.text}'")
            several = m.plural or m.pronoun in lexicon.PRONOUNS_PLURAL
            if several and len(found) > 1 and phrase.kind in _EACH:
                pass  # "well away from the glasses", "next to them": from each of them
            elif want == 1 and len(found) > 1 and phrase.kind not in ("off",):
                raise ClauseError(
                    f"'{m.text}' names {len(found)} objects "
                    f"({', '.join(o.id for o in found)}); name one reference"
                )
            refs += found
            used = k + 1
        return refs, used, too

    def _relations(
        self, phrase: phrases.Phrase, targets: list[ObjectState], refs: list[ObjectState], ws
    ) -> tuple[list[Relation], list[ObjectState], list[ObjectState]]:
        """(relations, references, the objects placed)."""
        kind = phrase.kind
        if kind == "there":
            if not self.ctx.relations:
                raise ClauseError("'there' refers to no earlier placement: name where")
            last = self.ctx.relations[-1]
            refs = [self.scene.get(a) for a in last.args[1:] if self.scene.has(a)]
            kind = "on" if phrase.text.split()[0] in ("in", "on", "into") else last.name
            if kind == "together":
                ids = tuple(dict.fromkeys((*last.args, *(t.id for t in targets))))
                return [Relation("together", ids)], refs, targets
        if phrase.detail == "same":
            refs = list(self._last_refs)
        if kind == "to":
            if refs and not refs[0].support:
                raise ClauseError(
                    f"'to the {label_text(refs[0])}': say where relative to it (on, next to, "
                    "left of, ...)"
                )
            kind = "on"
        if kind == "table":
            out = [
                Relation("off", (t.id, self._rests_on(t)))
                for t in targets
                if self._rests_on(t) is not None
            ]
            if len(out) != len(targets):
                raise ClauseError(
                    "already on the table: say where on the table, relative to an object"
                )
            return out, [self.scene.get(r.args[1]) for r in out], targets
        if kind == "from":
            if not set(self.verbs) & lexicon.TAKE_VERBS:
                raise ClauseError(
                    f"I did not understand 'from' in '{_text(ws)}': did you mean 'off'?"
                )
            kind = "off"
        if self._everything and kind == "off" and len(refs) == 1:
            # "clear everything off the mat": what rests on it.
            targets = [t for t in targets if self._rests_on(t) == refs[0].id]
        if self._everything:
            targets = [t for t in targets if t not in refs]
            if not targets:
                raise ClauseError(f"nothing is left to put {phrase.text} the reference")
        if kind in ("stack", "tower_of"):
            ordered = not self._one_group
            rels = self._group("stack", targets, refs, ws, ordered=ordered)
            return rels, refs, [self.scene.get(r.args[0]) for r in rels]
        if kind in ("together", "each_beside", "each_near", "each_far"):
            return self._group(kind, targets, refs, ws), refs, targets
        if kind == "together_with":
            members = list(dict.fromkeys([*targets, *refs]))
            if len(members) < 2:
                raise ClauseError("'together' needs at least two objects")
            return [Relation("together", tuple(o.id for o in members))], refs, targets
        if not refs and kind == "off":
            # "take it off": off what it rests on by then.
            under = [self._rests_on(t) for t in targets]
            for t, u in zip(targets, under, strict=True):
                if u is None:
                    raise ClauseError(
                        f"the {self._name(t)} is not on anything to take it off: it is on the table"
                    )
            self._last_refs = [self.scene.get(u) for u in under]
            return (
                [Relation("off", (t.id, u)) for t, u in zip(targets, under, strict=True)],
                list(self._last_refs),
                targets,
            )
        if not refs:
            raise ClauseError(f"'{phrase.text}' what? name the reference object in '{_text(ws)}'")
        out = []
        if kind == "between":
            if len(refs) != 2:
                raise ClauseError(f"'between' needs two objects; got {len(refs)}")
            for t in targets:
                if t in refs:
                    raise ClauseError(f"the {label_text(t)} cannot be between itself and another")
                out.append(Relation("between", (t.id, refs[0].id, refs[1].id)))
            self._last_refs = refs
            return out, refs, targets
        if len(refs) > 1 and kind in _EACH:
            out = [Relation(kind, (t.id, r.id)) for t in targets for r in refs if t.id != r.id]
            self._last_refs = refs
            return out, refs, targets
        ref = refs[0]
        if kind == "on" and not _holds(ref, phrase):
            supports = ", ".join(o.id for o in self.scene.objects if o.support) or "none"
            raise ClauseError(
                f"the {label_text(ref)} is not a support: nothing can be put on or in it "
                f"(supports here: {supports})"
            )
        stacked = [t for t in targets if t.id != ref.id]
        if (
            kind == "on"
            and len(stacked) >= 2
            and set(self.verbs) & {"stack", "stacks", "stacking", "pile", "piles"}
            and not ref.container
        ):
            # "stack all the diapers on top of the left one": a tower on it, each on the
            # one before (two cannot both lie on one without overlapping; no order said:
            # the scene's order).
            rels = self._group("stack", [ref, *stacked], [], ws, ordered=True)
            self._last_refs = refs
            return rels, refs, stacked
        for t in targets:
            if t.id == ref.id:
                raise ClauseError(f"the {label_text(t)} cannot be placed relative to itself")
            if kind == "off" and self._rests_on(t) != ref.id:
                raise ClauseError(f"the {self._name(t)} is not on the {self._name(ref)}")
            out.append(Relation(kind, (t.id, ref.id)))
        self._last_refs = refs
        return out, refs, targets

    def _rests_on(self, obj: ObjectState) -> str | None:
        # What obj rests on once the earlier clauses are done (the scene's `on` otherwise).
        after = dict(self.ctx.resting)
        return after[obj.id] if obj.id in after else obj.on

    def _name(self, obj: ObjectState) -> str:
        # The object's label; where another object shares it, with the colour that tells
        # them apart ("red box"), else its id.
        same = [o for o in self.scene.objects if o.label == obj.label]
        if len(same) == 1:
            return label_text(obj)
        if obj.color is not None:
            colour = lexicon.color_name(obj.color)
            if (
                sum(o.color is not None and lexicon.color_name(o.color) == colour for o in same)
                == 1
            ):
                return f"{colour} {label_text(obj)}"
        return obj.id.replace("_", " ")

    # Whether the objects of the last tower phrase were named as one group (no order).
    _one_group = False

    def _group(
        self, kind: str, targets: list[ObjectState], refs, ws, *, ordered: bool = True
    ) -> list[Relation]:
        if len(targets) < 2:
            raise ClauseError(f"'{_text(ws)}' needs at least two objects")
        ids = [t.id for t in targets]
        if kind == "together" or (kind in ("each_beside", "each_near") and len(ids) > 2):
            return [Relation("together", tuple(ids))]
        if kind == "each_beside":
            return [Relation("beside", (ids[0], ids[1]))]
        if kind == "each_near":
            return [Relation("near", (ids[0], ids[1]))]
        if kind == "each_far":
            return [Relation("far_from", (a, b)) for a, b in itertools.combinations(ids, 2)]
        # A tower: the first named is the base, each next one on the one before; with no
        # order stated ("stack the blocks": one group named at once) the biggest footprint
        # goes at the bottom (equal ones in the scene's order).
        if not ordered:
            targets = sorted(targets, key=lambda o: -o.footprint_area)
        out = []
        for below, above in itertools.pairwise(targets):
            if not _can_hold(below):
                raise ClauseError(f"nothing can be stacked on the {label_text(below)}")
            out.append(Relation("on", (above.id, below.id)))
        return out

    def _without_phrase(self, units: list[Unit], ws: list[str]) -> Reading:
        """A clause with no placement phrase: a tower, an unstack, or a repeated placement."""
        objs = self._objects(units)
        verbs = set(self.verbs)
        if verbs & {"unstack", "unstacks", "unstacking"}:
            # "unstack the blocks": each one that rests on another comes off it (the bottom
            # one stays); a single object named must rest on something.
            resting = [o for o in objs if o.on is not None]
            if not resting:
                raise ClauseError(f"the {label_text(objs[0])} does not rest on anything")
            out = [Relation("off", (o.id, o.on)) for o in resting]
            return Reading(tuple(out), tuple(o.id for o in resting), tuple(o.on for o in resting))
        if verbs & {"stack", "stacks", "stacking", "pile", "piles"} and len(objs) >= 2:
            ordered = True
            if any(u.kind == "order" for u in units):
                # "biggest at the bottom": by footprint, clearly larger each step down.
                objs = sorted(objs, key=lambda o: -o.footprint_area)
                for a, b in itertools.pairwise(objs):
                    if a.footprint_area < SIZE_RATIO * b.footprint_area:
                        raise ClauseError(
                            f"the {self._name(a)} and the {self._name(b)} are about the same "
                            "size: say which goes lower"
                        )
            else:
                # No order said and one group named ("stack the blocks"): biggest at the
                # bottom too (``_group``), equal ones in the scene's order.
                ordered = not _one_group(units)
            rels = self._group("stack", objs, [], ws, ordered=ordered)
            base = rels[0].args[1]
            return Reading(tuple(rels), tuple(r.args[0] for r in rels), (base,))
        # "then the potato (too)": the last placement again, for the objects named now.
        repeat = any(u.kind == "too" for u in units) or not self.verbs
        if repeat and objs and self.ctx.relations:
            last = self.ctx.relations[-1]
            if last.name == "together":
                rel = Relation(
                    "together", tuple(dict.fromkeys((*last.args, *(o.id for o in objs))))
                )
                return Reading((rel,), tuple(o.id for o in objs), ())
            refs = last.args[1:]
            rels = tuple(Relation(last.name, (o.id, *refs)) for o in objs if o.id not in refs)
            if any(u.kind == "too" for u in units):
                rels += self._kept(objs)
            return Reading(rels, tuple(o.id for o in objs), tuple(refs))
        raise ClauseError(
            f"I did not understand where to put things in '{_text(ws)}': say where, with "
            f"one of: {SUPPORTED}"
        )

    def _kept(self, placed_now: list[ObjectState]) -> tuple[Relation, ...]:
        """ "... then the ball there too": the last clause's placements must still hold."""
        now = {o.id for o in placed_now}
        return tuple(r for r in self.ctx.relations if r.args[0] not in now)

    def _other_assignment(self, relations: list[Relation]) -> list[Relation]:
        """'one block ... and the other ...': the object already nearer the first side goes
        there (the shorter motion)."""
        if len(self.indefinite) != 1 or len(self.others) != 1:
            return relations
        a = self.indefinite[0].objects[0].id
        b = self.others[0].objects[0].id
        if set(self.indefinite[0].group) != {a, b}:
            return relations
        first = next((r for r in relations if r.args[0] == a), None)
        if first is None or direction_of(first.name) is None:
            return relations
        ref = self.scene.get(first.args[1])
        d = direction_of(first.name)

        def score(i: str) -> float:
            o = self.scene.get(i)
            return (o.pose.x - ref.pose.x) * d[0] + (o.pose.y - ref.pose.y) * d[1]

        if score(b) <= score(a):
            return relations
        swap = {a: b, b: a}
        return [Relation(r.name, tuple(swap.get(x, x) for x in r.args)) for r in relations]


def _modifier_kinds(words: list[str]) -> list[str]:
    """Which kinds of modifier words (colour, size, position) a noun phrase has."""
    out = []
    if any(lexicon.is_colour(w) for w in words):
        out.append("colour")
    if any(w in lexicon.SIZES for w in words):
        out.append("size")
    if any(w in lexicon.POSITIONS for w in words):
        out.append("position")
    return out


def _holds(o: ObjectState, phrase: phrases.Phrase) -> bool:
    """Whether an 'on'/'in' phrase can put something on or in o ("in" needs a support)."""
    inside = {"in", "into", "inside", "within"} & set(phrase.text.split())
    return o.support if inside else _can_hold(o)


def _can_hold(o: ObjectState) -> bool:
    """Whether others may rest on it: a support, or (with 3D stacking) a stackable object."""
    return bool(o.support or getattr(o, "is_stackable", False))


def _side_kind(side: str) -> str:
    return {"left": "left_of", "right": "right_of", "front": "in_front_of"}.get(side, "behind")


def _kind_of(text: str) -> str:
    for kind in RELATIONS:
        if text in phrases.phrases_of(kind):
            return kind
    return ""


def _or(ids) -> str:
    ids = list(ids)
    return ", ".join(ids[:-1]) + f" or {ids[-1]}" if len(ids) > 1 else "".join(ids)


def _text(ws: list[str]) -> str:
    return " ".join(w for w in ws if w not in (",",))


def read_clause(ws: list[str], scene: Scene, context: Context, nouns: Nouns) -> Reading:
    """Read one clause's words against a scene (ClauseError when it cannot be read)."""
    if not ws:
        raise ClauseError("I did not understand the clause: say what to put where")
    return _Reader(scene, context, nouns).read(ws)


def _one_group(units: list[Unit]) -> bool:
    """Whether these units name their objects in one plural noun phrase ("the blocks",
    "the three boxes"), which states no order."""
    nps = [u for u in units if u.kind == "np"]
    return len(nps) == 1 and nps[0].mention is not None and len(nps[0].mention.objects) > 1
