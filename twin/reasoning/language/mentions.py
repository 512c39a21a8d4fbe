"""Noun phrases -> the scene objects they name.

A mention is grounded by its head noun (an object id, a label, a label's last word such
as "board" for "cutting board", a synonym, a category of the tabletop taxonomy, a generic
"one"/"thing", a pronoun), narrowed by colour, size and position words, and counted by
its determiner ("the", "both", "all", "one of the", "the other"). It never guesses: a
singular mention that fits several objects, or a modifier that does not pick one out
clearly, is a ``ClauseError`` that lists the candidates. Unknown nouns fall back to the
sentence-embedding model, above a threshold and a margin only.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from twin.reasoning.language import fallback, lexicon, spelling
from twin.reasoning.language.tokens import edits
from twin.relations import gap
from twin.scene import ObjectState, Scene

# Two objects' sizes must differ by this ratio for "big"/"small" to choose between them.
SIZE_RATIO = 1.2
# Two objects' positions must differ by this much (m) for "left"/"front" to choose.
POSITION_GAP = 0.03


class ClauseError(Exception):
    """A clause that cannot be read; its message becomes ParsedClause.error."""


@dataclass(frozen=True)
class Mention:
    """One grounded noun phrase."""

    # Its words, for messages.
    text: str
    # The objects it names (empty for a pronoun, bound later).
    objects: tuple[ObjectState, ...] = ()
    # Whether it names several on purpose (a plural, "both", "all", a category).
    plural: bool = False
    # "it" / "them" when it is a pronoun.
    pronoun: str | None = None
    # "one of the blocks", "a block": the group it picked one object from.
    group: tuple[str, ...] = ()
    # "the other (one)".
    other: bool = False
    # "everything", "all the things": every object but supports and the references.
    everything: bool = False
    # Unknown words before the noun, ignored because the rest picks one object.
    ignored: tuple[str, ...] = ()


@dataclass
class _Words:
    det: str | None = None
    universal: bool = False
    both: bool = False
    quantity: int | None = None
    indefinite: bool = False
    other: bool = False
    # "the empty saucer": one nothing rests on.
    empty: bool = False
    # "the crayon lying by itself": the one apart from every other object.
    alone: bool = False
    colors: list[str] = field(default_factory=list)
    sizes: list[str] = field(default_factory=list)
    positions: list[str] = field(default_factory=list)
    noun: list[str] = field(default_factory=list)


def label_text(o: ObjectState) -> str:
    """The label as words ("play-doh" -> "play doh", as the instruction's words are)."""
    return " ".join(o.label.replace("_", " ").replace("-", " ").lower().split())


def _key(o: ObjectState) -> str:
    # The label as a taxonomy key ("sticky notes" -> sticky_notes).
    return label_text(o).replace(" ", "_")


def _plural(word: str) -> str:
    if word.endswith(("s", "x", "ch", "sh")):
        return word + "es"
    if word.endswith("y") and word[-2:-1] not in tuple("aeiou"):
        return word[:-1] + "ies"
    return word + "s"


def seen(scene: Scene) -> str:
    return ", ".join(sorted({label_text(o) for o in scene.objects})) or "nothing"


# Plurals not made with -s: plural -> singular.
IRREGULAR_PLURALS = {"dice": "die", "mice": "mouse", "geese": "goose", "teeth": "tooth"}


def singular_forms(word: str) -> list[str]:
    """Candidate singulars of a plural noun ("tomatoes" -> tomato, "knives" -> knife,
    "dice" -> die)."""
    out = [IRREGULAR_PLURALS[word]] if word in IRREGULAR_PLURALS else []
    if word.endswith("ies"):
        out.append(word[:-3] + "y")
    if word.endswith("ves"):
        out += [word[:-3] + "f", word[:-3] + "fe"]
    if word.endswith("es"):
        out.append(word[:-2])
    if word.endswith("s") and not word.endswith("ss"):
        out.append(word[:-1])
    return out


class Nouns:
    """The nouns of one scene: word sequences -> ("id" | "label" | "category", value)."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.labels = sorted({label_text(o) for o in scene.objects})
        table: dict[str, tuple[str, str]] = {}
        heads: dict[str, set[str]] = {}
        for lab in self.labels:
            table[lab] = ("label", lab)
            if " " in lab:
                heads.setdefault(lab.split()[-1], set()).add(lab)
        # "teaspoon", "saucepan": a one-word label ending in a tabletop noun has that head.
        for lab in self.labels:
            for n in range(3, len(lab) - 3):
                tail = lab[n:]
                if " " not in lab and tail in lexicon.KNOWN_NOUNS and tail not in table:
                    heads.setdefault(tail, set()).add(lab)
                    break
        for head, labs in heads.items():
            if head not in table and len(labs) == 1:
                table[head] = ("label", next(iter(labs)))
            elif head not in table and head not in lexicon.CATEGORY_WORDS:
                # (A category word covers more: "glass" is a tumbler too.)
                # "the bottle" of a reagent bottle and a wash bottle: every label of that
                # head (one of them picked by its modifiers, else asked).
                table[head] = ("heads", head)
        # "scissor" for scissors, "goggle" for goggles: a label that is a plural noun.
        for lab in self.labels:
            if lab.endswith("s") and not lab.endswith("ss"):
                for one in singular_forms(lab)[-1:]:
                    table.setdefault(one, ("label", lab))
        # "the card deck", "the deck of cards", "the pack of cards": a label that is a
        # plural noun ("cards"), said as a set of them.
        for lab in self.labels:
            if lab.endswith("s") and not lab.endswith("ss") and " " not in lab:
                one = singular_forms(lab)[-1]
                for said in (f"{one} deck", f"{one} pack", f"deck of {lab}", f"pack of {lab}"):
                    table.setdefault(said, ("label", lab))
        # British spellings of a label ("sanitiser" for sanitizer, "analyser").
        for lab in self.labels:
            if "iz" in lab or "yz" in lab:
                table.setdefault(lab.replace("iz", "is").replace("yz", "ys"), ("label", lab))
        # "ball of yarn": "balls of yarn" is its plural, "yarn" names it.
        self.plurals: set[str] = set()
        for lab in self.labels:
            if " of " in lab:
                first, rest = lab.split(" of ", 1)
                many = f"{_plural(first)} of {rest}"
                if many not in table:
                    table[many] = ("label", lab)
                    self.plurals.add(many)
        for word, canonical in lexicon.SYNONYMS.items():
            c = canonical.replace("_", " ")
            if word not in table and c in table:
                table[word] = table[c]
        # And back: "the spoon" for the one teaspoon (where no other label is a spoon).
        back: dict[str, set[str]] = {}
        for word, canonical in lexicon.SYNONYMS.items():
            if word in self.labels:
                back.setdefault(canonical.replace("_", " "), set()).add(word)
        for c, labs in back.items():
            if c not in table and c not in lexicon.CATEGORY_WORDS and len(labs) == 1:
                table[c] = ("label", next(iter(labs)))
        for word, key in lexicon.CATEGORY_WORDS.items():
            table.setdefault(word, ("category", key))
        # "the smaller container": the objects the scene marks as containers.
        if any(o.container for o in scene.objects):
            for word in ("container", "containers"):
                table.setdefault(word, ("containers", "container"))
        for o in scene.objects:
            for t in (o.id, o.id.replace("_", " ")):
                if t not in table or t != label_text(o):
                    table.setdefault(t, ("id", o.id))
        # A word that only one object's label or id has, before its noun ("the beer" for
        # beer_bottle, "the eggs" for the egg box, "the teddy"): that object.
        owners: dict[str, set[str]] = {}
        for o in scene.objects:
            lab = label_text(o).split()
            # Not the container word of "box of crayons", "jar of jam".
            before = [] if "of" in lab else lab[:-1]
            words = set(before) | set(o.id.split("_")) - set(lab)
            for x in words:
                if not x.isdigit() and x not in ("of", "the", "a"):
                    owners.setdefault(x, set()).add(o.id)
        for x, ids in owners.items():
            if (
                len(ids) == 1
                and x not in table
                and x not in heads
                and x not in lexicon.MEASURES
                and x not in lexicon.COMPOUND
                and x not in lexicon.SIZES
                and x not in lexicon.POSITIONS
                and not lexicon.is_colour(x)
                and x not in lexicon.FILLER
                and x not in lexicon.PLACE_VERBS
                and x not in lexicon.TAKE_VERBS
            ):
                (oid,) = ids
                table[x] = ("id", oid)
                if _plural(x) not in table:
                    table[_plural(x)] = ("id", oid)
                    self.plurals.add(_plural(x))
        self.table = table
        self.longest = max((len(k.split()) for k in table), default=1)
        # Words of multi-word names ("cutting" of "cutting board").
        # "ball of yarn": the words either side of an "of" inside a name.
        self.of_joins = {
            (k.split()[n - 1], k.split()[n + 1])
            for k in table
            for n in range(1, len(k.split()) - 1)
            if k.split()[n] == "of"
        }
        self.parts = {
            w
            for k in table
            if " " in k
            for w in k.split()
            if w not in lexicon.FILLER and w not in ("to", "with")
        }

    def misspelt(self, word: str) -> str | None:
        """The one scene noun (a one-word label or head) that ``word`` misspells: 1 edit off
        for a word of 4-5 letters, up to 2 for a longer one; None when none or several fit
        (or the word is short or a known tabletop noun)."""
        if len(word) < 4 or not word.isalpha() or spelling.is_english(word):
            # (A real word is no slip: "the stock" is not the glue stick.)
            return None
        most = 1 if len(word) <= 5 else 2
        names = {k for k, v in self.table.items() if " " not in k and v[0] in ("label", "heads")}
        near = sorted(n for n in names if len(n) >= 4 and edits(word, n) <= most)
        return near[0] if len(near) == 1 else None

    def knows(self, word: str) -> bool:
        return (
            word in self.table
            or word in self.parts
            or any(s in self.table for s in singular_forms(word))
            or word in lexicon.GENERIC
        )

    def lookup(self, words: list[str]) -> tuple[int, str, str, bool] | None:
        """The longest known noun at the end of ``words``: (start, kind, value, plural)."""
        for n in range(min(self.longest, len(words)), 0, -1):
            tail = words[len(words) - n :]
            text = " ".join(tail)
            if text in self.table:
                kind, value = self.table[text]
                plural = (
                    kind in ("category", "heads", "containers")
                    and (text in lexicon.MASS_CATEGORIES or text.endswith("s"))
                    or (text in self.plurals and kind == "label")
                )
                return len(words) - n, kind, value, plural
            for s in singular_forms(tail[-1]):
                text = " ".join([*tail[:-1], s])
                if text in self.table:
                    kind, value = self.table[text]
                    return len(words) - n, kind, value, True
        if words and words[-1] in lexicon.GENERIC:
            return len(words) - 1, "generic", words[-1], words[-1].endswith("s")
        return None

    def members(self, key: str) -> list[ObjectState]:
        """The scene objects of a taxonomy category (the embedding classifies unknown labels)."""
        names = lexicon.TAXONOMY[key]
        out = []
        unsure = []
        for o in self.scene.objects:
            lab = _key(o)
            canonical = lexicon.SYNONYMS.get(label_text(o), lab)
            if lab in names or canonical in names or lab.split("_")[-1] in names:
                out.append(o)
            elif (
                not o.support
                and lab not in lexicon.KNOWN_NOUNS
                and lab.split("_")[-1] not in lexicon.KNOWN_NOUNS
                and canonical not in lexicon.KNOWN_NOUNS
            ):
                found, sure = fallback.category_of(label_text(o), lexicon.TAXONOMY)
                if found == key and sure:
                    out.append(o)
                elif found == key or fallback.maybe_in_category(
                    label_text(o), key, lexicon.TAXONOMY
                ):
                    unsure.append(o)
        if unsure:
            # Never narrower than a person means: an object the model half places in the
            # category makes the reading ask rather than leave it out.
            raise ClauseError(
                f"does '{key}' include the {', the '.join(label_text(o) for o in unsure)}? "
                "name the objects"
            )
        return out


# "By itself": at least this gap to every other object, and this much more than the next
# candidate's (else the reading asks).
ALONE_MIN_GAP = 0.05
ALONE_MARGIN = 0.03


def _alone(scene: Scene, objs: list[ObjectState], text: str) -> ObjectState:
    """The one of ``objs`` that lies by itself: the largest least gap to every other object
    of the scene (what it rests on and what rests on it included), clear of the next."""

    def apart(o: ObjectState) -> float:
        return min((gap(o, b) for b in scene.objects if b.id != o.id), default=1.0)

    said = f"'{text.replace(lexicon.ALONE + ' ', '')}' lying by itself"
    ranked = sorted(objs, key=apart, reverse=True)
    if not ranked or apart(ranked[0]) < ALONE_MIN_GAP:
        raise ClauseError(f"{said}: none of them lies apart from the rest; say which")
    if len(ranked) > 1 and apart(ranked[0]) - apart(ranked[1]) < ALONE_MARGIN:
        raise ClauseError(f"{said} could mean {_names(ranked[:2])}: both lie apart; say which")
    return ranked[0]


def _split_words(words: list[str]) -> _Words:
    w = _Words()
    i = 0
    while i < len(words):
        x = words[i]
        nxt = words[i + 1] if i + 1 < len(words) else None
        if x in lexicon.DETERMINERS:
            w.det = w.det or x
            w.indefinite = w.indefinite or x in ("a", "an")
        elif x in ("all", "every", "each"):
            w.universal = True
        elif x == "both":
            w.both = True
        elif x == "one" and nxt == "of":
            w.indefinite = True
            i += 1
        elif x == "of" and i > 0:
            pass
        elif x == "one" and nxt is not None and not w.other:
            w.indefinite = True
        elif x in lexicon.NUMBERS and x != "one" and nxt is not None:
            w.quantity = lexicon.NUMBERS[x]
        elif x.isdigit() and nxt is not None:
            w.quantity = int(x)
        elif x == "other":
            w.other = True
        elif x == "empty" and nxt is not None:
            w.empty = True
        elif x == lexicon.ALONE and nxt is not None:
            w.alone = True
        elif lexicon.is_colour(x) and nxt is not None:
            w.colors.append(lexicon.colour_word(x))
        elif x in lexicon.SIZES and nxt is not None:
            w.sizes.append(x)
        elif x in lexicon.POSITIONS and nxt is not None:
            w.positions.append(x)
        elif x in lexicon.MEASURES and nxt == "of":
            i += 1
        else:
            w.noun = words[i:]
            break
        i += 1
    return w


def _pick(objs: list[ObjectState], word: str, noun: str, n: int = 1) -> list[ObjectState]:
    """The one (or n) of several objects a size or position word picks out clearly, else an
    error ("the two smaller blocks": the two smallest, clearly smaller than the rest)."""
    if len(objs) <= n:
        return objs
    if word in lexicon.SIZES:
        attr, sign = lexicon.SIZES[word]
        if attr == "length" and all(o.height > o.length for o in objs):
            attr = "height"  # "the shorter tin": upright things are short or long in height

        def value(o: ObjectState) -> float:
            return {"area": o.footprint_area, "length": o.length, "height": o.height}[attr]

        if sign == 0:
            # "the medium beaker": the middle of an odd count, clearly apart in size from
            # the ones either side.
            ranked = sorted(objs, key=value)
            mid = len(ranked) // 2
            lo, at, hi = (value(ranked[k]) for k in (mid - 1, mid, mid + 1))
            if n != 1 or len(ranked) % 2 == 0 or at < SIZE_RATIO * lo or hi < SIZE_RATIO * at:
                raise ClauseError(f"no {noun} is clearly the {word} one: say which")
            return [ranked[mid]]
        ranked = sorted(objs, key=lambda o: -sign * value(o))
        a, b = value(ranked[n - 1]), value(ranked[n])
        if max(a, b) < SIZE_RATIO * min(a, b):
            raise ClauseError(f"no {noun} is clearly the {word} one: say which")
        return ranked[:n]
    if n != 1:
        raise ClauseError(f"'{word}' picks one {noun}, not {n}: say which")
    axis, sign = lexicon.POSITIONS[word]

    def coord(o: ObjectState) -> float:
        return o.pose.x if axis == 0 else o.pose.y

    if sign == 0:
        # "the middle block": the median one along the row (x, or y where they spread
        # more front to back), clearly apart from its neighbours; an odd count of 3 or more.
        xs = [o.pose.x for o in objs]
        ys = [o.pose.y for o in objs]
        if max(ys) - min(ys) > max(xs) - min(xs):
            axis = 1
        ranked = sorted(objs, key=coord)
        mid = len(ranked) // 2
        if (
            len(ranked) < 3
            or len(ranked) % 2 == 0
            or min(
                coord(ranked[mid]) - coord(ranked[mid - 1]),
                coord(ranked[mid + 1]) - coord(ranked[mid]),
            )
            < POSITION_GAP
        ):
            raise ClauseError(f"no {noun} is clearly the {word} one: say which")
        return [ranked[mid]]

    ranked = sorted(objs, key=lambda o: -sign * coord(o))
    if abs(coord(ranked[0]) - coord(ranked[1])) < POSITION_GAP:
        raise ClauseError(f"no {noun} is clearly the {word} one: say which")
    return [ranked[0]]


def _head(label: str) -> str:
    """The head noun of a label: its last word, or the tabletop noun a one-word label ends
    in ("teaspoon" -> spoon)."""
    last = label.split()[-1]
    if " " not in label:
        for n in range(3, len(label) - 3):
            if label[n:] in lexicon.KNOWN_NOUNS:
                return label[n:]
    return last


def _names(objs) -> str:
    ids = [o.id for o in objs]
    return ", ".join(ids[:-1]) + f" or {ids[-1]}" if len(ids) > 1 else "".join(ids)


def ground(
    words: list[str],
    nouns: Nouns,
    *,
    antecedent: str | None = None,
    mentioned: tuple[str, ...] = (),
    extra_positions: tuple[str, ...] = (),
    groups: tuple[tuple[str, ...], ...] = (),
    candidates: bool = False,
    resting: tuple[tuple[str, str | None], ...] = (),
) -> Mention:
    """The objects a noun phrase names.

    Args:
        words: The phrase's words ("the", "little", "green", "fruit").
        nouns: The scene's nouns.
        antecedent: The label of the last object named before, for "the big one".
        mentioned: Ids named so far in the instruction, for "the other one".
        extra_positions: Side words said after the noun ("the tomato on the left").
        groups: Groups that "one of ..." picked from, latest first, for a bare "the other".
        resting: What objects earlier clauses moved rest on after them, for "the empty
            saucer" (the scene's `on` otherwise).
    """
    text = " ".join(words)
    scene = nouns.scene
    if len(words) == 1 and words[0] in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL:
        return Mention(text, pronoun=words[0])
    w = _split_words(words)
    w.positions += list(extra_positions)
    noun_words = w.noun
    everything = bool(noun_words) and noun_words[-1] in lexicon.EVERYTHING
    if everything:
        noun_words = []
    found = nouns.lookup(noun_words) if noun_words else None
    misread: tuple[str, ...] = ()
    if noun_words and found is None:
        # A tabletop noun the lexicon knows is not matched by meaning: "cup" is not "mug".
        last = noun_words[-1]
        known = last in lexicon.KNOWN_NOUNS or any(
            y in lexicon.KNOWN_NOUNS for y in singular_forms(last)
        )
        if last in ("table", "tabletop", "workspace", "surface"):
            raise ClauseError(
                f"'{text}': the table is not an object of the scene; say where relative to "
                f"an object (I see: {seen(scene)})"
            )
        typo = None if known else nouns.misspelt(last)
        if typo is not None:
            # "the bananna": the one label a letter or two away (said back as read).
            noun_words = [*noun_words[:-1], typo]
            found = nouns.lookup(noun_words)
            misread = (f"{last} (read as {typo})",)
        label = (
            None
            if known or found is not None
            else fallback.similar_label(" ".join(noun_words), nouns.labels)
        )
        if label is None and found is None:
            raise ClauseError(
                f"there is no {' '.join(noun_words)} on the table (I see: {seen(scene)})"
            )
        if found is None:
            found = (0, "label", label, False)
    # Words before the noun that the lexicon lacks ("the ikea mug"): ignored only where the
    # rest picks exactly one object, else not understood.
    unknown: list[str] = []
    if found is not None:
        start, kind, value, plural = found
        for x in noun_words[:start]:
            if (
                x not in lexicon.COMPOUND
                and not nouns.knows(x)
                and not lexicon.is_colour(x)
                and x not in lexicon.SIZES
                and x not in lexicon.POSITIONS
            ):
                unknown.append(x)
                continue
            if lexicon.is_colour(x):
                w.colors.append(lexicon.colour_word(x))
            elif x in lexicon.SIZES:
                w.sizes.append(x)
            elif x in lexicon.POSITIONS:
                w.positions.append(x)
    else:
        kind, value, plural = "generic", "one", False
    noun = value if kind != "generic" else "object"
    if kind == "id":
        objs = [scene.get(value)]
    elif kind == "label":
        objs = [o for o in scene.objects if label_text(o) == value]
    elif kind == "containers":
        objs = [o for o in scene.objects if o.container]
    elif kind == "heads":
        objs = [o for o in scene.objects if _head(label_text(o)) == value]
    elif kind == "category":
        objs = nouns.members(value)
        if not objs:
            raise ClauseError(f"there is no {noun_words[-1]} on the table (I see: {seen(scene)})")
        # A mass noun narrowed by a modifier means one of it ("the little green fruit").
        if (
            plural
            and noun_words[-1] in lexicon.MASS_CATEGORIES
            and (w.colors or w.sizes or w.positions)
        ):
            plural = False
    else:
        everything = everything or (w.universal and not w.colors and not w.sizes)
        objs = [o for o in scene.objects if not (everything and o.support)]
        plural = plural or everything or w.universal
        if antecedent is not None and not everything and (w.sizes or w.positions or w.colors):
            same = [o for o in objs if label_text(o) == antecedent]
            if len(same) > 1:
                objs = same
    if w.other:
        group = [o for o in objs if o.id not in mentioned]
        if kind == "generic" and groups:
            group = [o for o in group if o.id in groups[0]]
        elif kind == "generic" and antecedent is not None:
            group = [o for o in group if label_text(o) == antecedent]
        for c in w.colors:
            # "the other brown one": of the others, the brown ones.
            group = [o for o in group if o.color is not None and lexicon.colour_fits(o.color, c)]
        if len(group) != 1:
            if not group:
                raise ClauseError(f"'{text}': there is no other {noun} on the table")
            raise ClauseError(f"'{text}' could mean {_names(group)}: say which")
        return Mention(text, (group[0],), other=True)
    for c in w.colors:
        if kind == "generic" or len(objs) > 1:
            objs = [o for o in objs if o.color is not None and lexicon.colour_fits(o.color, c)]
        elif objs[0].color is not None and not lexicon.colour_fits(objs[0].color, c):
            raise ClauseError(
                f"the {noun} on the table is {lexicon.color_name(objs[0].color)}, not {c}"
            )
        if not objs:
            raise ClauseError(f"there is no {c} {noun} on the table")
    if w.empty:
        on = {o.id: o.on for o in scene.objects} | dict(resting)
        objs = [o for o in objs if o.id not in set(on.values())]
        if not objs:
            raise ClauseError(f"there is no empty {noun} on the table")
    if w.alone:
        objs = [_alone(scene, objs, text)]
    for word in [*w.sizes, *w.positions]:
        objs = _pick(objs, word, noun, w.quantity or 1)
    if not objs:
        raise ClauseError(f"there is no {text} on the table (I see: {seen(scene)})")
    many = (plural or w.universal or w.both or (w.quantity or 0) > 1) and not w.indefinite
    if unknown and (many or len(objs) != 1 or w.indefinite or w.other):
        raise ClauseError(f"I did not understand '{unknown[0]}' in '{text}'")
    if candidates and not many and not w.indefinite:
        # Every object the words fit, for a relation that picks one ("the can next to ...").
        return Mention(text, tuple(objs))
    if w.quantity is not None and 0 < w.quantity < len(objs):
        # "two of the apples" of three: which two is not said (the SPEC picks none).
        raise ClauseError(
            f"'{text}': which {w.quantity}? {_names(objs)} all fit; say which {w.quantity}"
        )
    if w.quantity is not None and w.quantity != len(objs):
        raise ClauseError(f"there are {len(objs)} of {noun} on the table, not {w.quantity}")
    if w.both and len(objs) == 1 and not plural:
        w.both = False  # "both the apple and the pear": the list says two
    if w.both and len(objs) != 2:
        raise ClauseError(f"'both' needs two {noun}s; the table has {len(objs)}")
    if many:
        return Mention(text, tuple(objs), plural=True, everything=everything)
    if len(objs) > 1:
        if w.indefinite:
            return Mention(text, (objs[0],), group=tuple(o.id for o in objs))
        if kind == "generic":
            raise ClauseError(f"'{text}' could mean {_names(objs)}: say which")
        raise ClauseError(
            f"there are {len(objs)} objects called {noun} ({', '.join(o.id for o in objs)}): "
            "say which one"
        )
    return Mention(text, (objs[0],), ignored=(*unknown, *misread))
