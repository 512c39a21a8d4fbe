"""A clause's words cut into units: placement phrases, noun phrases, "and", "except", "too",
verbs and filler (``twin.reasoning.language.reader`` gives them roles).

Move phrases are matched longest first at every word; a noun phrase runs from a
determiner, quantifier, modifier or known noun over the words that continue it; a word
that is none of these is kept as ``unknown`` so that the reader can name it. Words that ask
for what the twin cannot do (a distance, a negation, "swap", "under") raise at once.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from twin.reasoning.language import lexicon, phrases
from twin.reasoning.language.mentions import ClauseError, Mention, Nouns

SUPPORTED = (
    "on, in, to the left/right of, in front of, behind, next to, near, far from, between, "
    "together, off"
)


# "closest to", "furthest from" after a noun: the relation that picks one of its objects.
SUPERLATIVES = {
    **{(w, "to"): "near" for w in ("closest", "nearest", "closer", "nearer")},
    **{(w, "from"): "far_from" for w in ("furthest", "farthest", "further", "farther")},
}


@dataclass
class Unit:
    """One piece of a clause."""

    kind: str  # np, rel, conj, except, too, verb, unknown
    words: list[str]
    phrase: phrases.Phrase | None = None
    mention: Mention | None = None
    positions: list[str] = field(default_factory=list)


def _np_word(w: str, nouns: Nouns) -> bool:
    return (
        w in lexicon.DETERMINERS
        or w in lexicon.UNIVERSAL
        or w in lexicon.NUMBERS
        or w.isdigit()
        or w in ("other", "of", "empty", lexicon.ALONE)
        or lexicon.is_colour(w)
        or w in lexicon.SIZES
        or w in lexicon.POSITIONS
        or w in lexicon.MEASURES
        or w in lexicon.GENERIC
        or w in lexicon.EVERYTHING
        or nouns.knows(w)
    )


def _except_at(ws: list[str], i: int) -> int:
    for e in lexicon.EXCEPT:
        e_words = e.split()
        if ws[i : i + len(e_words)] == e_words:
            return len(e_words)
    return 0


def cut(ws: list[str], nouns: Nouns) -> list[Unit]:
    """Cut a clause's words into units; unsupported words raise at once."""
    for w, unit in itertools.pairwise(ws):
        if (w.replace(".", "", 1).isdigit() or w in lexicon.NUMBERS) and unit in phrases.UNITS:
            raise ClauseError(
                f"'{w} {unit}': the twin has no relation for distances or angles; say where "
                f"it goes instead ({SUPPORTED})"
            )
    units: list[Unit] = []
    i = 0
    while i < len(ws):
        w = ws[i]
        m = phrases.match(ws, i)
        if m is None and w == "to" and i + 1 < len(ws) and ws[i + 1] in lexicon.DETERMINERS:
            m = phrases.Phrase("to", "to"), i + 1  # "move the cup to the tray"
        nxt_np = m is not None and m[1] < len(ws) and _noun_next(ws, m[1], nouns)
        if m is not None and m[0].kind == "position" and nxt_np and w in ("on", "in", "to"):
            # "on the left coaster", "on the right one": "on" and a noun phrase.
            m = (phrases.Phrase("on", w), i + 1) if w != "to" else (phrases.Phrase("to", w), i + 1)
        if m is not None and m[0].kind == "unsupported" and m[0].detail in _MIDDLE and nxt_np:
            m = None  # "the middle block": a position among blocks
        if m is not None:
            phrase, end = m
            if phrase.kind == "unsupported":
                said = f" ('{phrase.text}')" if phrase.text != phrase.detail else ""
                raise ClauseError(
                    f"the twin has no relation for {phrase.detail}{said}; it understands "
                    f"{SUPPORTED}"
                )
            units.append(Unit("rel", ws[i:end], phrase=phrase))
            i = end
            continue
        if w in lexicon.NEGATIONS:
            raise ClauseError(f"'{w}': I do not act on negated instructions; say what to put where")
        prev = ws[i - 1] if i else ""
        if w == "clear" and {"off", "from", "out"} & set(ws[i + 1 :]) and not units:
            units.append(Unit("verb", ["remove"]))  # "clear everything off the mat"
            i += 1
            continue
        if (
            w in phrases.UNSUPPORTED_VERBS
            and not (units and units[-1].kind == "np" and nouns.knows(w))
            and not (prev in lexicon.DETERMINERS and w in lexicon.COLOR_ALIASES)
            # "the hand sanitiser": a modifier of the noun after it, not the verb "hand".
            and not (prev in lexicon.DETERMINERS and _noun_next(ws, i + 1, nouns))
            # "wash bottle", "cut glass vase": the first word of a name the scene has.
            and not any(" ".join(ws[i : i + n]) in nouns.table for n in range(2, nouns.longest + 1))
        ):
            raise ClauseError(
                f"'{w}' is not a placement the twin supports: it only moves objects so that "
                f"a relation holds ({SUPPORTED})"
            )
        n = _except_at(ws, i)
        if n:
            units.append(Unit("except", ws[i : i + n]))
            i += n
            continue
        nxt = ws[i + 1] if i + 1 < len(ws) else ""
        if units and units[-1].kind == "np" and (w, nxt) in SUPERLATIVES:
            # "the block closest to the duck": a relation that picks the object.
            kind = SUPERLATIVES[(w, nxt)]
            units.append(Unit("that", [w]))
            units.append(
                Unit("rel", ws[i : i + 2], phrase=phrases.Phrase(kind, f"{w} {nxt}", "most"))
            )
            i += 2
            continue
        if w == "biggest_first":
            units.append(Unit("order", [w]))
            i += 1
            continue
        if w in ("that", "which", "whose") and units and units[-1].kind == "np":
            units.append(Unit("that", [w]))  # "the can that's next to the bottle"
            i += 1
            continue
        if w in lexicon.CONJUNCTIONS:
            units.append(Unit("conj", [w]))
        elif w in ("too", "also") or ws[i : i + 2] == ["as", "well"]:
            n = 2 if w == "as" else 1
            units.append(Unit("too", ws[i : i + n]))
            i += n
            continue
        elif w in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL:
            units.append(Unit("np", [w]))
        elif w in lexicon.UNIVERSAL and not (i + 1 < len(ws) and _in_np(ws, i + 1, nouns)):
            pass  # "the cup and the mug should both go ...": a floating quantifier
        elif _np_word(w, nouns) and not (
            (w in lexicon.FILLER or w in lexicon.PLACE_VERBS) and not _np_start(ws, i, nouns)
        ):
            j = i + 1
            while (
                j < len(ws)
                and _in_np(ws, j, nouns)
                and (
                    phrases.match(ws, j) is None
                    or (ws[j] in _MIDDLE_WORDS and _noun_next(ws, j + 1, nouns))
                )
            ):
                j += 1
            units.append(Unit("np", ws[i:j]))
            i = j
            continue
        elif w in lexicon.PLACE_VERBS or w in lexicon.TAKE_VERBS:
            units.append(Unit("verb", [w]))
        elif w in lexicon.FILLER:
            pass
        elif units and units[-1].kind == "unknown":
            units[-1].words.append(w)
        else:
            units.append(Unit("unknown", [w]))
        i += 1
    return units


_MIDDLE = ("the middle", "the centre")
_MIDDLE_WORDS = ("middle", "centre", "center")


def _noun_next(ws: list[str], j: int, nouns: Nouns) -> bool:
    """Whether ws[j] is a noun ("coaster") or "one", or words before one ("big green one")."""
    k = j
    while k < len(ws) and (ws[k] in lexicon.SIZES or lexicon.is_colour(ws[k])):
        k += 1
    if k >= len(ws):
        return False
    w = ws[k]
    return (
        (w in ("one", "ones") or nouns.knows(w))
        and w not in lexicon.FILLER
        and (w not in lexicon.PLACE_VERBS)
    )


def _np_start(ws: list[str], i: int, nouns: Nouns) -> bool:
    """Whether a word that may be filler ("back", "one") starts a noun phrase here."""
    w = ws[i]
    nxt = ws[i + 1] if i + 1 < len(ws) else ""
    return (
        nouns.knows(w)
        and w not in lexicon.PLACE_VERBS
        or (w in lexicon.POSITIONS and nouns.knows(nxt))
    )


def _in_np(ws: list[str], j: int, nouns: Nouns | None = None) -> bool:
    """Whether ws[j] continues the noun phrase before it."""
    w = ws[j]
    prev = ws[j - 1] if j > 0 else ""
    if nouns is None:
        return False
    if w in lexicon.CONJUNCTIONS or w in lexicon.NEGATIONS or w in ("too", "also"):
        return False
    if (w, ws[j + 1] if j + 1 < len(ws) else "") in SUPERLATIVES:
        return False
    if w == "of":
        nxt = ws[j + 1] if j + 1 < len(ws) else ""
        return (
            prev in lexicon.MEASURES
            or prev in lexicon.UNIVERSAL
            or prev in ("one", "two")
            or (prev, nxt) in nouns.of_joins
        )
    if w in lexicon.DETERMINERS:
        return prev == "of" or prev in lexicon.UNIVERSAL
    if w in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL or _except_at(ws, j):
        return False
    if _np_word(w, nouns):
        return True
    if w in lexicon.FILLER or w in lexicon.PLACE_VERBS or w in lexicon.TAKE_VERBS:
        return False
    if w in phrases.UNSUPPORTED_VERBS:
        # "the hand sanitiser": a word before the noun, not the verb "hand".
        return prev in lexicon.DETERMINERS and _noun_next(ws, j + 1, nouns)
    # An unknown word after the article is part of the name ("the gizmo").
    return prev in lexicon.DETERMINERS


def drop_from(units: list[Unit]) -> list[Unit]:
    """ "move the cup from the plate to the tray": where it comes from is not a goal."""
    out, skip = [], False
    for u in units:
        if u.kind == "rel" and u.phrase.kind == "from":
            skip = True
            continue
        if skip and u.kind == "np":
            skip = False
            continue
        out.append(u)
    return out


def except_first(units: list[Unit]) -> list[Unit]:
    """ "put the fruit in the bowl except the banana": the exception joins the objects placed."""
    for e, u in enumerate(units):
        if u.kind != "except":
            continue
        r = max((k for k in range(e) if units[k].kind == "rel"), default=None)
        if r is None:
            return units
        end = e + 1
        while end < len(units) and units[end].kind in ("np", "conj"):
            end += 1
        return [*units[:r], *units[e:end], *units[r:e], *units[end:]]
    return units
