"""The placement phrase bank: word sequences -> SPEC relations, and those the SPEC lacks.

Phrases are generated from a few productive patterns (preposition x side x "hand side"
x "of", intensifiers such as "just" or "right" before any phrase) and matched longest
first over the instruction's words, so "right next to" is ``beside`` while "right of"
is ``right_of``. Words that name a placement the SPEC has no relation for ("in the middle
of the table", "under", "10 cm", "swap") are phrases too, of kind ``unsupported``, so that
they are refused with that reason instead of being read as object names.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache


@dataclass(frozen=True)
class Phrase:
    """What a matched word sequence means."""

    # A SPEC relation name, or one of: together, together_with, each_beside, each_near,
    # each_far, stack (on top of each other), tower_of, there, from, position, unsupported.
    kind: str
    # The words as matched.
    text: str
    # For ``position``: the side word; for ``unsupported``: what it is, for the message.
    detail: str = ""


def _sides(side: str) -> list[str]:
    out = []
    for prep in ("to the", "on the", "at the", "over to the", "off to the", "towards the", "to"):
        for tail in ("", " hand side", " hand", " side", " handside"):
            out.append(f"{prep} {side}{tail} of")
    return [*out, f"{side} of", f"{side} hand side of", f"{side} side of", f"{side}ward of"]


_RELATIONS: dict[str, list[str]] = {
    "left_of": _sides("left"),
    "right_of": _sides("right"),
    "in_front_of": [
        "in front of", "in the front of", "at the front of", "to the front of",
        "on the front side of", "at the front side of", "front of", "on the near side of",
        "on the front of", "in front side of",
    ],
    "behind": [
        "behind", "in back of", "at the back of", "to the back of", "on the back side of",
        "at the back side of", "at the rear of", "to the rear of", "on the far side of",
        "back of", "round the back of", "around the back of", "on the back of",
    ],
    "on": [
        "on", "onto", "on to", "in", "into", "inside", "inside of", "within", "on top of",
        "atop", "upon", "on the top of", "onto the top of", "in to",
    ],
    "beside": [
        "next to", "beside", "by", "alongside", "alongside of", "along side", "adjacent to",
        "by the side of", "at the side of", "to the side of", "on the side of", "next door to",
        "up against", "up next to", "right up against",
    ],
    "near": [
        "near", "near to", "nearby", "close to", "close by", "in the vicinity of",
        "not far from", "not far away from", "within reach of", "closer to", "nearer to",
        "nearer", "near by", "in the neighbourhood of", "handy to", "somewhere near",
        "close beside", "close up to",
    ],
    "far_from": [
        "far from", "far away from", "away from", "well away from", "a long way from",
        "a long way away from", "a good distance from", "at a distance from", "distant from",
        "far off from", "further from", "farther from", "further away from",
        "farther away from", "as far as possible from", "as far away as possible from",
        "as far as you can from", "well clear of", "clear away from", "nowhere near",
    ],
    "between": [
        "between", "in between", "midway between", "halfway between", "in the gap between",
        "in the space between", "betwixt", "in the middle between",
    ],
    "off": ["off", "off of", "out of", "down from", "off the top of", "away off"],
    "from": ["from"],
    "together": [
        "together", "close together", "all together", "in a group", "grouped together",
        "clustered together", "in one group", "bunched together", "right together",
    ],
    "together_with": ["together with", "along with", "in a group with"],
    "each_beside": [
        "next to each other", "next to one another", "beside each other",
        "beside one another", "side by side", "by each other", "alongside each other",
        "alongside one another",
    ],
    "each_near": [
        "near each other", "near one another", "close to each other", "close to one another",
    ],
    "each_far": [
        "far from each other", "far from one another", "away from each other",
        "far apart", "apart from each other", "away from one another",
    ],
    "stack": [
        "on top of each other", "on top of one another", "on each other", "on one another",
        "one on top of the other", "in a stack", "into a stack", "in a tower", "into a tower",
    ],
    "tower_of": [
        f"{a}{n} {p}"
        for a in ("a ", "the ", "")
        for n in ("tower", "stack", "pile")
        for p in ("of", "with", "from", "out of", "using", "made of")
    ],
    "there": ["there", "in there", "on there", "into there", "over there", "there too"],
    "table": [
        f"{p} the {t}"
        for p in ("on", "onto", "down on", "back on", "on to")
        for t in ("table", "tabletop", "table top", "bare table")
    ],
}  # fmt: skip

# Bare sides without "of": a modifier ("the tomato on the left") or, at the end of a
# clause, a direction without a reference ("move the cup to the left").
_POSITIONS = {
    f"{prep} the {side}{tail}": side
    for prep in ("on", "to", "at", "in")
    for side in ("left", "right", "front", "back")
    for tail in ("", " hand side", " side")
} | {"in front": "front"}

_UNSUPPORTED = {
    "the middle": "the middle", "middle": "the middle", "centre": "the centre",
    "center": "the centre", "corner": "a corner", "corners": "a corner", "edge": "the edge",
    "edges": "the edge", "under": "under", "underneath": "under", "beneath": "under",
    "below": "below", "above": "above", "over the top of": "above", "opposite": "opposite",
    "opposite to": "opposite", "across from": "opposite", "across": "across",
    "facing": "facing", "diagonal": "diagonal", "diagonally": "diagonal",
    "around": "around", "round": "around", "in a row": "in a row", "in a line": "in a line",
    "row": "a row", "line": "a line", "lined up": "a line", "circle": "a circle",
    "ring": "a circle", "pyramid": "a pyramid", "upside down": "upside down",
    "on its side": "on its side", "upright": "upright", "towards": "towards",
    "toward": "towards", "halfway": "halfway", "half way": "halfway",
    "on the other side of": "the other side of", "outside": "outside",
    "outside of": "outside", "in place of": "instead of", "instead of": "instead of",
    "where": "where", "same place": "the same place", "same spot": "the same place",
}  # fmt: skip
# Verbs that ask for something other than a placement.
UNSUPPORTED_VERBS = frozenset(
    """
    swap swapping switch switching exchange exchanging trade rotate rotating turn turning
    spin spinning flip flipping twist cut cutting chop chopping peel peeling slice wash
    open pour eat fill empty clean hide hang hanging sort shake squeeze throw
    juggle break fold press hold give hand show point count find look mix stir spread
    cook bake drink kick hit smash crush clear sweep replace reverse shuffle
    invert tilt balance hang lean
    """.split()
)
UNITS = frozenset(
    """
    cm centimetre centimetres centimeter centimeters mm millimetre millimetres millimeter
    millimeters m metre metres meter meters inch inches ft foot feet degree degrees deg
    """.split()
)

# Clause joiners: the instruction continues with a new step.
JOINERS = (
    "and then", "then", "and after that", "after that", "after this", "and afterwards",
    "afterwards", "afterward", "once that is done", "once that has been done",
    "once you have done that", "once done", "when that is done", "when you are done",
    "when done", "and finally", "finally", "and next", "next", "after which", "and later",
    "later", "and lastly", "lastly", "followed by",
)  # fmt: skip
# Intensifiers allowed before any phrase ("just behind", "right next to").
INTENSIFIERS = frozenset({"just", "right", "directly", "immediately", "somewhere", "exactly"})


@cache
def bank() -> dict[tuple[str, ...], Phrase]:
    """Every phrase, as a word tuple -> Phrase."""
    out: dict[tuple[str, ...], Phrase] = {}
    for text, what in _UNSUPPORTED.items():
        out[tuple(text.split())] = Phrase("unsupported", text, what)
    for text, side in _POSITIONS.items():
        out[tuple(text.split())] = Phrase("position", text, side)
    for kind, texts in _RELATIONS.items():
        for text in texts:
            out[tuple(text.split())] = Phrase(kind, text)
    # "the apple on its left": the side of the object just named ("its" binds like "it").
    for side, kind in (("left", "left_of"), ("right", "right_of")):
        for prep in ("on", "to", "at"):
            for tail in ("", " side", " hand side"):
                out[tuple(f"{prep} its {side}{tail}".split())] = Phrase(kind, "", "its")
    for text, kind in (("in its front", "in_front_of"), ("at its back", "behind")):
        out[tuple(text.split())] = Phrase(kind, text, "its")
    return out


@cache
def _max_len() -> int:
    return max(len(k) for k in bank())


def match(words: list[str], i: int) -> tuple[Phrase, int] | None:
    """The longest phrase starting at words[i] (intensifiers included), and its end index."""
    table = bank()
    start = i
    for _ in range(2):
        for n in range(min(_max_len(), len(words) - i), 0, -1):
            p = table.get(tuple(words[i : i + n]))
            if p is not None:
                return Phrase(p.kind, " ".join(words[start : i + n]), p.detail), i + n
        if words[i] in INTENSIFIERS and i + 1 < len(words):
            i += 1
        else:
            return None
    return None


def phrases_of(kind: str) -> list[str]:
    """The bank's phrases of one relation (for the embedding fallback and suggestions)."""
    return list(_RELATIONS.get(kind, ()))
