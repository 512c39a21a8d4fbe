"""Words that grant a move aside: "you may move the knife", "feel free to shift the jar",
"move whatever is in the way", "the mug can be moved" (SPEC "Making room").

Such words are no step of their own: they name the bystanders (or, for the general phrase,
any bystander) that a plan may move aside to make room even where only the RG2's margins
stand in the way, as a task's ``may_move`` does. ``grants_apart`` finds them at the start
of a piece of the instruction, after its last comma or "and", or before its first comma,
and takes them out of it; without such words nothing changes.
"""

from __future__ import annotations

from dataclasses import dataclass

from twin.reasoning.language import lexicon
from twin.reasoning.language.mentions import ClauseError, Nouns, ground, label_text
from twin.reasoning.language.units import cut

# Verbs of moving something out of the way.
MOVE_VERBS = frozenset(
    "move shift push slide nudge budge reposition".split()
    + "moved shifted pushed slid nudged budged repositioned".split()
    + "moving shifting pushing sliding nudging".split()
)
# Words of a general grant ("whatever is in the way", "anything else", "other things").
_GENERAL = frozenset({"whatever", "anything", "things", "stuff", "everything", "something"})
# Words said after what may move that add nothing ("out of the way", "if you need to").
_TRAILERS = frozenset(
    "out of the way aside if you need to have necessary needed must neccessary be it that "
    "is in my your else other others around a bit little".split()
)
# Openers of a grant, after any filler: "you may / can / could (go ahead and)", "feel free
# to", "it is fine / ok to", "go ahead and".
_OPENERS = (
    ("you", "may"),
    ("you", "can"),
    ("you", "could"),
    ("you", "are", "allowed", "to"),
    ("feel", "free", "to"),
    ("it", "is", "fine", "to"),
    ("it", "is", "ok", "to"),
    ("it", "is", "okay", "to"),
    ("it", "is", "alright", "to"),
    ("its", "fine", "to"),
    ("its", "ok", "to"),
    ("go", "ahead", "and"),
)
_SKIP = frozenset({"also", "go", "ahead", "and", "just", "please", "always", "freely"})


@dataclass(frozen=True)
class Grant:
    """What words allow to move aside: the ids named, or any bystander."""

    ids: tuple[str, ...] = ()
    any: bool = False
    # The words of the grant, for the reading said back.
    text: str = ""


def _after_opener(ws: list[str]) -> int | None:
    """Where the verb comes after a grant's opener, or None where there is none."""
    k = 0
    while k < len(ws) and ws[k] in ("so", "oh", "and", "but", "also", "btw", "ok", "okay", ","):
        k += 1
    for op in _OPENERS:
        if tuple(ws[k : k + len(op)]) == op:
            j = k + len(op)
            while j < len(ws) and ws[j] in _SKIP:
                j += 1
            return j
    return None


def _object_words(ws: list[str]) -> tuple[list[str], bool]:
    """The noun phrase of what may move (trailers cut off) and whether it is general."""
    if ws and ws[0] in _GENERAL:
        rest = ws[1:]
        return ([], True) if all(w in _TRAILERS or w == "the" for w in rest) else (list(ws), False)
    np = list(ws)
    while np and np[-1] in _TRAILERS:
        np.pop()
    # "the knife out of the way": the first trailer run ends the noun phrase.
    for i, w in enumerate(np):
        if w in ("out", "if", "aside", "around"):
            np = np[:i]
            break
    return np, False


def _phrases(np: list[str], nouns: Nouns) -> list[list[str]] | None:
    """The noun phrases of what may move ("the knife", "the knife and the red cup"), or None
    where the words are more than noun phrases joined by "and" (a verb, a placement)."""
    try:
        units = cut(np, nouns)
    except ClauseError:
        return None
    out = []
    for k, u in enumerate(units):
        if k % 2 == 0 and u.kind == "np":
            out.append(list(u.words))
        elif k % 2 == 1 and u.kind == "conj" and u.words == ["and"]:
            continue
        else:
            return None
    return out if out and len(units) % 2 == 1 else None


def _grounded(nps: list[list[str]], nouns: Nouns, text: str) -> tuple[str, ...]:
    """The ids a grant's noun phrases name; one of several unnamed is refused (it never
    guesses which bystander may move)."""
    ids: list[str] = []
    for np in nps:
        if np[0] in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL:
            raise ClauseError(f"'{text}': say which object may be moved")
        m = ground(np, nouns)
        objs = list(m.objects)
        if not objs:
            raise ClauseError(f"'{text}': there is no {' '.join(np)} on the table")
        if len(objs) > 1 and not m.plural:
            names = ", ".join(o.id for o in objs)
            raise ClauseError(
                f"'{text}': which {label_text(objs[0])} may be moved: {names}? say which"
            )
        ids += [o.id for o in objs if o.id not in ids]
    return tuple(ids)


def read_grant(ws: list[str], nouns: Nouns) -> Grant | None:
    """The grant these words say, None where they are no grant. Raises ClauseError for a
    grant whose object is unclear."""
    if not ws or set(ws) & (lexicon.NEGATIONS | {"dont", "don't", "never", "without"}):
        return None
    text = " ".join(ws)
    j = _after_opener(ws)
    if j is not None:
        if j >= len(ws) or ws[j] not in MOVE_VERBS:
            return None
        np, general = _object_words(ws[j + 1 :])
    elif ws[0] in MOVE_VERBS:
        # A bare command grants only in general ("move whatever is in the way").
        np, general = _object_words(ws[1:])
        if not general or "way" not in ws:
            return None
    else:
        # "the knife can be moved", "whatever is in the way can be moved".
        k = next((i for i, w in enumerate(ws) if w in ("can", "may")), None)
        if k is None or ws[k + 1 : k + 2] != ["be"] or ws[k + 2 : k + 3] == []:
            return None
        if ws[k + 2] not in MOVE_VERBS or any(w not in _TRAILERS for w in ws[k + 3 :]):
            return None
        np, general = _object_words(ws[:k])
    if general:
        return Grant(any=True, text=text)
    nps = _phrases(np, nouns) if np else None
    if nps is None:
        return None
    return Grant(ids=_grounded(nps, nouns, text), text=text)


# Verbs of taking something out of the way ("take the brown one out if it is in the way").
_TAKE_OUT = frozenset("take takes lift lifts pull pulls get move shift".split())
# The conditions that make "take X out" a grant, not a step: it comes out only if needed.
_CONDITIONS = (
    ("if", "it", "is", "in", "the", "way"), ("if", "they", "are", "in", "the", "way"),
    ("if", "you", "need", "to"), ("if", "you", "have", "to"), ("if", "need", "be"),
    ("if", "necessary"), ("if", "needed"), ("if", "it", "is", "needed"),
)  # fmt: skip
_PRONOUNS = frozenset({"it", "that", "them", "this", "those"})


def _antecedent(before: list[str], np: list[str], nouns: Nouns) -> str | None:
    """For "the brown one" of a grant, the label said before it: the last one said with a
    word of the same kind (a colour, a size), else the last label."""
    kinds = {lexicon.is_colour(w) and "colour" or w in lexicon.SIZES and "size" for w in np}
    kinds.discard(False)
    last, same = None, None
    for i in range(1, len(before) + 1):
        found = nouns.lookup(before[:i])
        if found is None or found[1] != "label":
            continue
        start, _, value, _ = found
        if start == i - 1 or " " in value:
            last = value
            mods = before[max(0, start - 2) : start]
            if any(
                (lexicon.is_colour(w) and "colour" or w in lexicon.SIZES and "size") in kinds
                for w in mods
            ):
                same = value
    return same or last


def _named_ids(np: list[str], before: list[str], nouns: Nouns) -> tuple[str, ...] | None:
    """Every object a conditional grant's noun phrase may mean (None: no object named)."""
    if not np or np[0] in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL | _PRONOUNS:
        return None
    try:
        m = ground(np, nouns, antecedent=_antecedent(before, np, nouns), candidates=True)
    except ClauseError:
        return None
    return tuple(o.id for o in m.objects) or None


def _condition_at(ws: list[str], k: int) -> int | None:
    for c in _CONDITIONS:
        if tuple(ws[k : k + len(c)]) == c:
            return k + len(c)
    return None


def conditional_grant(ws: list[str], before: list[str], nouns: Nouns) -> Grant | None:
    """ "take the brown one out if it is in the way", "if the big one is in the way just
    take it out", "there is a ball of wool in it, just take that out if you need to": what
    may come out of the way, only where it is in the way (each object the words may mean:
    only those in the way are ever moved aside). None where the words are no such grant."""
    text = " ".join(ws)
    w = [x for x in ws if x not in (",", "just", "simply", "please")]
    while w[:1] and w[0] in ("you", "can", "could", "so", "and", "but", "ok", "okay"):
        w = w[1:]
    # "if NP (is) in the way, take it out".
    if w[:1] == ["if"]:
        try:
            way = next(i for i in range(1, len(w)) if w[i : i + 3] == ["in", "the", "way"])
        except StopIteration:
            return None
        np = w[1:way]
        if np[-1:] in (["is"], ["are"]):
            np = np[:-1]
        tail = w[way + 3 :]
        if not (
            len(tail) >= 2
            and tail[0] in _TAKE_OUT
            and tail[1] in _PRONOUNS
            and all(x in ("out", "aside", "away", "of", "the", "way") for x in tail[2:])
        ):
            return None
        ids = _named_ids(np, before, nouns)
        return Grant(ids=ids, text=text) if ids else None
    # "(there is NP in it,) take NP|that out if ...".
    named: list[str] | None = None
    if w[:2] == ["there", "is"] or w[:2] == ["there", "are"]:
        k = 2
        while k < len(w) and w[k] not in _TAKE_OUT:
            k += 1
        said = w[2:k]
        for tail in (["in", "it"], ["in", "there"], ["on", "it"], ["inside"], ["in", "them"]):
            if said[-len(tail) :] == tail:
                said = said[: -len(tail)]
                break
        named, w = said, w[k:]
    if len(w) < 3 or w[0] not in _TAKE_OUT:
        return None
    try:
        out = w.index("out")
    except ValueError:
        return None
    end = _condition_at(w, out + 1)
    if end is None or end != len(w):
        return None
    np = w[1:out]
    if np[:1] and np[0] in _PRONOUNS and len(np) == 1:
        if not named:
            return None
        np = named
    ids = _named_ids(np, before, nouns)
    return Grant(ids=ids, text=text) if ids else None


def grants_apart(
    pieces: list[list[str]], nouns: Nouns
) -> tuple[list[list[str]], Grant | None, str | None]:
    """The instruction's pieces with their grant words taken out, the grants together, and
    why a grant could not be read (None when all were)."""
    ids: list[str] = []
    general = False
    texts: list[str] = []
    error: str | None = None
    out: list[list[str]] = []
    for n, ws in enumerate(pieces):
        spans = [ws]
        said_before = [w for p in pieces[:n] for w in p]
        cuts = [i for i, w in enumerate(ws) if w in (",", "and")]
        # A conditional grant: the whole piece, or after a comma.
        cond = None
        for lo in (0, *(c + 1 for c in cuts)):
            cond = conditional_grant(ws[lo:], [*said_before, *ws[:lo]], nouns)
            if cond is not None:
                rest = ws[:lo]
                while rest and rest[-1] in (",", "and"):
                    rest = rest[:-1]
                break
        if cond is not None:
            ids += [i for i in cond.ids if i not in ids]
            texts.append(cond.text)
            out += [rest] if rest else []
            continue
        # The whole piece, after its last comma or "and", before its first comma.
        tries = [(0, len(ws))]
        if cuts:
            tries += [(cuts[-1] + 1, len(ws)), (0, cuts[0])]
        for lo, hi in tries:
            try:
                got = read_grant(ws[lo:hi], nouns)
            except ClauseError as e:
                error = error or str(e)
                break
            if got is None:
                continue
            ids += [i for i in got.ids if i not in ids]
            general |= got.any
            texts.append(got.text)
            rest = ws[:lo] if lo else ws[hi + 1 :]
            while rest and rest[-1] in (",", "and"):
                rest = rest[:-1]
            spans = [rest] if rest else []
            break
        out += spans
    grant = Grant(tuple(ids), general, "; ".join(texts)) if (ids or general) else None
    return out, grant, error
