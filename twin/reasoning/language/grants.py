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
    for ws in pieces:
        spans = [ws]
        cuts = [i for i, w in enumerate(ws) if w in (",", "and")]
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
