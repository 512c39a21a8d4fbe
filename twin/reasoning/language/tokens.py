"""Words of an instruction: normalising, and splitting it into clauses (steps).

A clause ends at a joiner ("then", "after that", "once that's done", ";", "."), and at
"and" followed by a new placement verb when the words before already say where something
goes ("put the cup on the plate and move the pen ..."). "pick up the pear and set it near
the bowl" stays one clause: its first half places nothing.
"""

from __future__ import annotations

import itertools
import re
import unicodedata

from twin.reasoning.language import lexicon, phrases

_CONTRACTIONS = {
    "don't": "do not", "doesn't": "does not", "can't": "can not", "cannot": "can not",
    "won't": "will not", "shouldn't": "should not", "isn't": "is not", "aren't": "are not",
    "that's": "that is", "it's": "it is", "there's": "there is", "i'd": "i would",
    "i'm": "i am", "you're": "you are", "let's": "let us", "we'd": "we would",
    "you'd": "you would", "i've": "i have", "you've": "you have", "what's": "what is",
    "we're": "we are", "they're": "they are", "he's": "he is", "she's": "she is",
}  # fmt: skip
# Politeness wrappers and asides that say nothing about where things go ("would you be so
# kind as to put ...", "if it's not too much trouble, ...": no negation of the request), a
# leading address ("robot put ...") and "any one, I don't care which" (any will do).
_WRAPPERS = re.compile(
    r"\b(?:(?:would|could|will) you )?be so kind as to\b"
    r"|\bif it is not (?:too much )?(?:trouble|a bother|a problem)\b"
    r"|\bif you do not mind\b"
    r"|^(?:hey |ok |okay )?(?:robot|bot)\b"
    r"|(?:,\s*)?\bi do not (?:really )?care which(?: one)?\b"
)
# "Dr. Patel": a title's full stop ends no sentence.
_TITLE = re.compile(r"\b(dr|mr|mrs|ms|prof|st)\.")
_HAND = re.compile(r"\b(left|right)[\s-]*hand(ed)?\b")


# "in 10 min": a time, not a placement.
_TIME = re.compile(
    r"\bin (?:\d+|a few|a couple of) (?:min|mins|minutes|hours?|hrs?|sec|secs|seconds)\b"
)
# "everything you can write with": the things for writing (a category of the taxonomy).
_WRITE = re.compile(
    r"\b(?:everything|anything|all the things|the things|things|stuff|all the stuff) "
    r"(?:that )?(?:you|i|we|one) (?:can|could) (write|draw) with\b"
)
# Where emoji stood: a break between sentences when a command follows ("... all over him 😅
# keep the juice box away from him"), else nothing.
PICTURE = "\u2042"
# Emoji and other pictographs say nothing about where things go: "... plate 🍆" or "👍".
# (Symbols, modifiers, format characters such as the zero-width joiner, unassigned code
# points; also the variation selectors and the keycap mark that dress emoji.)
_SYMBOL_CATEGORIES = frozenset({"So", "Sk", "Cf", "Cs", "Co", "Cn"})
_EMOJI_MARKS = frozenset("\ufe0e\ufe0f\u20e3")


def _drop_symbols(text: str) -> str:
    if text.isascii():
        return text
    return "".join(
        f" {PICTURE} " if unicodedata.category(c) in _SYMBOL_CATEGORIES or c in _EMOJI_MARKS else c
        for c in text
    )


# Said of a stack: the biggest at the bottom.
BIGGEST_FIRST = "biggest_first"
_COLOUR = "|".join(sorted(set(lexicon.COLORS) | set(lexicon.COLOR_ALIASES), key=len, reverse=True))
_DISTRIBUTIVE = re.compile(
    rf"\b(?P<det>the |all the |both the )?(?P<cols>(?:(?:{_COLOUR})(?: ,| and| , and| or)? )+)"
    rf"(?P<noun>[a-z]+s)\b"
)


def _distribute(t: str) -> str:
    """ "the red, blue and green blocks" -> "the red block , the blue block and the green
    block" (a colour list before a plural noun: one of each)."""

    def one(m: re.Match) -> str:
        cols = [c for c in re.split(r"\s+|,", m.group("cols")) if c and c not in ("and", "or")]
        if len(cols) < 2:
            return m.group(0)
        noun = m.group("noun")
        single = noun[:-2] if noun.endswith(("ches", "shes", "xes", "sses")) else noun[:-1]
        parts = [f"the {c} {single}" for c in cols]
        return " , ".join(parts[:-1]) + f" and {parts[-1]}"

    return _DISTRIBUTIVE.sub(one, t)


# Hesitations ("uh put the ...", "uh no"): no word of the request.
_HESITATION = re.compile(r"\b(?:u+h+|u+m+|e+r+m*|u+h+m+|h+m+)\b")
# Text-speak for "you" ("could u put ...").
_YOU = re.compile(r"\bu\b")
# Other text-speak and the commonest slips of the hand, word for word ("pls put da cup in2
# da bowl thx", "hammer n pliers", "cn you put teh ..."): each has one reading.
TEXT_SPEAK = {
    "da": "the", "teh": "the", "hte": "the", "th": "the", "n": "and",
    "in2": "into", "into2": "into", "on2": "onto", "cn": "can", "cud": "could",
    "wud": "would", "thx": "thanks", "thnx": "thanks", "thanx": "thanks", "tnx": "thanks",
    "ty": "thanks", "ur": "your", "nxt": "next", "bhind": "behind", "b4": "before",
    "pl0x": "please", "plox": "please", "srry": "sorry", "sry": "sorry",
}  # fmt: skip
_TEXT_SPEAK = re.compile(r"(?<![\w'])(" + "|".join(map(re.escape, TEXT_SPEAK)) + r")(?![\w'])")


def _edits(a: str, b: str) -> int:
    """Levenshtein distance (insert, delete, substitute, swap of neighbours count 1)."""
    prev2: list[int] = []
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb)))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        prev2, prev = prev, cur
    return prev[-1]


def edits(a: str, b: str) -> int:
    """How many single-letter edits (insert, delete, substitute, swap) turn a into b."""
    return _edits(a, b)


def _politeness_typo(w: str) -> bool:
    """ "pleaase", "plese", "pleeease": "please" misspelt (doubled letters, or one edit off
    a word of 5 or more letters). Dropped like "please"; the rest must still read."""
    if w == "please" or len(w) < 5 or not w.isalpha():
        return False
    collapsed = re.sub(r"(.)\1+", r"\1", w)
    return collapsed in ("please", "plese") or _edits(w, "please") == 1


def normalise(text: str) -> str:
    """Lower case, plain quotes and spaces, contractions spelled out, "left-hand" -> "left";
    emoji and other symbols dropped."""
    t = _drop_symbols(text).lower().replace("’", "'").replace("‘", "'").replace("-", " ")
    t = re.sub(rf"(?:\s*{PICTURE}\s*)+", f" {PICTURE} ", t)
    t = re.sub(r"\s[\u2013\u2014]+\s|[\u2013\u2014]", " , ", t)
    t = re.sub(r"[!?]+", " . ", t)
    t = re.sub(r"[\"()]+", " ", t)
    for short, long in _CONTRACTIONS.items():
        t = re.sub(rf"\b{re.escape(short)}\b", long, t)
    t = re.sub(r"\b(\w+)n't\b", r"\1 not", t)
    t = _WRAPPERS.sub(" ", _TITLE.sub(r"\1", t))
    t = re.sub(r"\bthats\b", "that is", t)
    t = _HESITATION.sub(" ", t)
    t = _YOU.sub("you", t)
    t = _TEXT_SPEAK.sub(lambda m: TEXT_SPEAK[m.group(1)], t)
    t = " ".join("please" if _politeness_typo(w) else w for w in t.split(" "))
    # "move the camera so its to the right of the vase": "it's" without its apostrophe.
    t = re.sub(r"\bso its\b", "so it is", t)
    # "grab whichever battery is nearer the card": the battery that is nearer it.
    t = re.sub(r"\bwhichever ((?:[a-z]+ ){0,3}?[a-z]+) (is|are)\b", r"the \1 that \2", t)
    # "the cup (that's) the most to the right", "cup most right": the rightmost one.
    t = re.sub(
        r"\b(?:that is |which is )?(?:the )?most (?:to the |at the |on the )?(left|right)\b"
        r"(?! of\b)",
        r"on the \1",
        t,
    )
    t = re.sub(
        r"\b(?:that is |which is )?(?:the )?most (?:to the |at the |in the )?(front|back)\b"
        r"(?! of\b)",
        r"at the \1",
        t,
    )
    # "the spoon that's further from the plate" (of two): the farthest from it.
    t = re.sub(r"\b(?:that is |which is )?(?:further|farther) (?:away )?from\b", "farthest from", t)
    # "the saucer that has nothing on it": the empty saucer (no negated request).
    t = re.sub(
        r"\b(the|a|an) ((?:[a-z]+ ){0,2}?)([a-z]+) (?:that has|which has|with) nothing "
        r"(?:on|in) (?:it|them)\b",
        r"\1 empty \2\3",
        t,
    )
    t = re.sub(
        r"\b(the|a|an) ((?:[a-z]+ ){0,2}?)([a-z]+) (?:that|which) is empty\b", r"\1 empty \2\3", t
    )
    # "group the three cups" (and nothing more): put them together.
    t = re.sub(
        r"\b(?:group|gather|cluster) ((?:the|all the|all|these|those|my) [a-z ]+?)\s*(?=[.;!?]|$)",
        r"put \1 together",
        t,
    )
    t = re.sub(r"\btogether together\b", "together", t)  # "gather the pawns together"
    # "the bottle on right side": on the right.
    t = re.sub(r"\bon (?:the )?(right|left) side\b", r"on the \1", t)
    # "the medium-sized beaker": the middle one by size.
    t = re.sub(r"\b(?:medium|middle|mid) sized?\b", "medium", t)
    t = re.sub(r"'s\b", "", t)  # "the table's middle", "my mum's cup": the noun is enough
    t = t.replace("'", " ")
    t = _HAND.sub(r"\1", t)
    # "would it be possible to put ...": the "it" of the wrapper names no object.
    t = re.sub(
        r"\b(?:would|will|is|could) it be (?:possible|ok|okay|alright) (?:for you )?to\b", "", t
    )
    t = _TIME.sub(" ", t)
    # "clear the plate, put whatever's on it next to the basket": what is on it comes off
    # and goes there.
    t = re.sub(
        r"\bclear (?:off )?((?:the|my) (?:[a-z]+ ){0,2}?[a-z]+) ?,? (?:and |then )?"
        r"(?:put|move|place|set|stick|pop) (?:whatever|everything|anything|all|what) "
        r"(?:that )?(?:is |was )?(?:on|in) (?:it|there)\b",
        r"take everything off \1 and put them",
        t,
    )
    # "clear the tray" (and nothing said of where things go): what rests on it comes off
    # (SPEC: each is then no longer on it).
    t = re.sub(
        r"\bclear (?:off |up )?((?:the|my) (?:[a-z]+ ){0,2}?[a-z]+)\s*(?=$|[.;]|, then\b|then\b)",
        r"take everything off \1 ",
        t,
    )
    # "the cup on the far right", "the far left one": the rightmost, the leftmost.
    t = re.sub(r"\b(on|at|to) the (?:very |far |extreme )(left|right)\b", r"\1 the \2", t)
    t = re.sub(r"\bthe (?:very |far )(left|right)(?=\s)", r"the \1", t)
    # "the green crayon, the one lying by itself over there", "the crayon on its own": the
    # one apart from everything (lexicon.ALONE, checked against the scene).
    alone = (
        r"(?:that is |which is )?(?:lying |sitting |standing |that is lying )?(?:all )?"
        r"(?:by itself|on its own)(?: over there| there)?"
    )
    t = re.sub(
        rf"\bthe ((?:[a-z]+ ){{0,3}}?[a-z]+) ?,? the one {alone}\b",
        rf"the {lexicon.ALONE} \1",
        t,
    )
    t = re.sub(rf"\bthe ((?:[a-z]+ ){{0,3}}?[a-z]+) {alone}\b", rf"the {lexicon.ALONE} \1", t)
    # "in front of the, uh, the glue stick": the determiner said twice.
    t = re.sub(r"\b(?:the|a|an)(?:\s*,)+\s*(?=(?:the|a|an) )", "", t)
    # "can you put ...": a modal before "you" is a request, never the noun "can".
    t = re.sub(r"(?<!the )(?<!a )(?<!that )\b(?:can|could|would|will) (?=you\b|u\b)", " ", t)
    # "but leave the play-doh and the crayons out": an exception.
    t = re.sub(r"(?:,\s*)?\b(?:but )?leave (.+?) out\b", r" except \1", t)
    t = re.sub(r"(?:,\s*)?\b(?:but )?leave out\b", " except ", t)
    # "... but leave the pawns where they are": they stay (an exception where the group
    # would take them in; a bystander keeps its place anyway).
    t = re.sub(
        r"(?:,\s*)?\b(?:but |and )?(?:leave|keep) (.+?) (?:where|as) (?:it is|they are)\b",
        r" except \1",
        t,
    )
    # "tidy up a bit: the scalpel and the pipette go on the tray": the heading of the
    # placements after the colon.
    t = re.sub(r"^(?:please )?(?:tidy|clean) up(?: a bit| a little)?\s*:", " ", t)
    # "stack the blocks, biggest at the bottom": the biggest first.
    t = re.sub(
        r"(?:,\s*)?\b(?:with )?(?:the )?(?:biggest|largest|big|large)(?: one| block| box)? "
        r"(?:at the bottom|on the bottom|first|underneath)",
        f" {BIGGEST_FIRST} ",
        t,
    )
    t = _WRITE.sub(lambda m: f"all the {m.group(1)[:-1]}ing things", t)
    t = re.sub(r"\b(?:gonna|going to)\b", " gonna ", t)
    t = re.sub(r"(\d)\s*(cm|mm|m|in)\b", r"\1 \2", t)
    t = re.sub(r"\s*([,;:])\s*", r" \1 ", t)
    t = re.sub(r"(?<!\d)\.|\.(?!\d)", " . ", t)  # a full stop, not a decimal point
    return _distribute(re.sub(r"\s+", " ", t)).strip(" ,.")


def words(text: str) -> list[str]:
    """The words and punctuation marks of a normalised text."""
    return [w for w in normalise(text).split() if w != PICTURE]


def join(ws: list[str]) -> str:
    """A clause's words as text."""
    if ws[:1] == [LINE_UP]:
        return f"line up {' '.join(ws[4:])}, {ws[1]} on the {ws[2]}"
    return re.sub(r"\s+([,;.:])", r"\1", " ".join(ws)).strip(" ,.;:")


def _joiner_at(ws: list[str], i: int) -> int:
    """The length of the clause joiner starting at ws[i] (0 when none)."""
    for joiner in phrases.JOINERS:
        j = joiner.split()
        if ws[i : i + len(j)] == j:
            return len(j)
    return 0


def places(ws: list[str]) -> bool:
    """Whether words contain a placement phrase of the bank (any kind but a bare side)."""
    return _places(ws)


def _places(ws: list[str]) -> bool:
    """Whether words contain a placement phrase of the bank (any kind but a bare side)."""
    i = 0
    while i < len(ws):
        m = phrases.match(ws, i)
        # Not one that picks an object: "take the block that is on the plate and ...".
        picks = i > 0 and ws[i - 1] in ("that", "which", "is", "are") and "that" in ws[:i]
        if m is not None and m[0].kind not in ("position", "from") and not picks:
            return True
        i = m[1] if m is not None else i + 1
    return False


def _is_verb(w: str) -> bool:
    return w in lexicon.PLACE_VERBS or w in lexicon.TAKE_VERBS


def _takes_out(current: list[str], ws: list[str], k: int) -> bool:
    """ "take the highlighter out of the tray and put it beside the notes": one move, one
    step (what is taken out is "it" of the next verb)."""
    if not set(current) & lexicon.TAKE_VERBS:
        return False
    kinds = set()
    i = 0
    while i < len(current):
        m = phrases.match(current, i)
        if m is not None:
            kinds.add(m[0].kind)
        i = m[1] if m is not None else i + 1
    rest = ws[k + 1 : k + 4]
    return kinds <= {"off", "from", "position"} and bool(
        set(rest) & (lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL)
    )


_CORRECTIONS = (
    ("sorry", ",", "i", "meant"), ("sorry", "i", "meant"), ("sorry", ",", "i", "mean"),
    ("sorry", "i", "mean"), ("i", "meant"), ("no", "wait", ","), ("no", ",", "wait", ","),
)  # fmt: skip


def _modifier_kind(w: str) -> str | None:
    if lexicon.is_colour(w):
        return "colour"
    if w in lexicon.SIZES:
        return "size"
    if w in lexicon.POSITIONS:
        return "position"
    return None


# Words that take back the placement just said: "..., no, to the left of ...", "..., no
# sorry, in front of it", "..., sorry, I meant behind it".
_TAKE_BACK = frozenset({"no", "sorry", "wait", "actually", "oops", "i", "mean", "meant", ","})


def _placement_corrected(ws: list[str]) -> list[str] | None:
    """ "put the cup in front of the tray, no, to the left of the notebook": the correction
    (a placement phrase right after the take-back words) replaces the one placement said
    before it; "it" in the correction is that placement's reference ("..., no sorry, in
    front of it"). None when this is not such a correction; left as it is (and so refused)
    when the words before say more than one placement."""
    for at in range(1, len(ws)):
        # (After a comma, or a new sentence: "... the glue stick? no sorry, behind it".)
        if ws[at - 1] not in (",", ".") or ws[at] not in ("no", "sorry"):
            continue
        k = at
        while k < len(ws) and ws[k] in _TAKE_BACK:
            k += 1
        taken = set(ws[at:k])
        if "meant" in taken or "mean" in taken:
            if "i" not in taken:
                return None
        elif taken & {"i"}:
            return None
        # "..., no actually, just put it behind the tape measure": the same object again.
        again = k
        while again < len(ws) and ws[again] in ("just", "simply", "instead"):
            again += 1
        if (
            again + 1 < len(ws)
            and ws[again] in lexicon.PLACE_VERBS
            and ws[again + 1] in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL
        ):
            k = again + 2
        m = phrases.match(ws, k) if k < len(ws) else None
        if m is None or m[0].kind in ("position", "from", "unsupported"):
            return None
        before = ws[: at - 1]
        said = []
        i = 0
        while i < len(before):
            p = phrases.match(before, i)
            if p is not None and p[0].kind not in ("position", "from"):
                said.append((i, p[1]))
            i = p[1] if p is not None else i + 1
        if len(said) != 1 or any(w in (",", "and", "then") for w in before[said[0][1] :]):
            return ws
        start, end = said[0]
        old_ref = before[end:]
        fix = ws[k:]
        if not old_ref:
            return ws
        fix = [w2 for f in fix for w2 in (old_ref if f == "it" else [f])]
        return [*before[:start], *fix]
    return None


def bare_np(ws: list[str]) -> bool:
    """Words that can only be a noun phrase: a determiner first, then no verb, placement
    phrase, negation, pronoun or joiner."""
    if len(ws) < 2 or ws[0] not in ("the", "a", "an", "that", "this"):
        return False
    bad = lexicon.PLACE_VERBS | lexicon.TAKE_VERBS | lexicon.NEGATIONS | lexicon.PRONOUNS_SINGULAR
    if any(w in bad or w in (",", ".", "and", "then", "you", "i") for w in ws):
        return False
    return not any(phrases.match(ws, i) is not None for i in range(len(ws)))


# Take-back words before a noun said again: "the onesie, no wait, I mean the rattle".
_NOUN_TAKE_BACK = (
    ("no", "wait", "i", "mean"), ("no", "wait", ",", "i", "mean"), ("no", "sorry", "i", "mean"),
    ("no", "i", "mean"), ("sorry", "i", "mean"), ("no", "wait", "i", "meant"),
    ("sorry", "i", "meant"), ("i", "mean"), ("i", "meant"),
)  # fmt: skip


def _noun_corrected(ws: list[str]) -> list[str]:
    """ "the yellow thing, the onesie, no wait I mean the rattle, ...": the noun phrase said
    after the take-back words replaces the one just before them (both between commas or
    the sentence's edges); left as it is where either is more than a noun phrase."""
    for marker in _NOUN_TAKE_BACK:
        n = len(marker)
        at = next((i for i in range(1, len(ws) - n + 1) if tuple(ws[i : i + n]) == marker), None)
        if at is None or ws[at - 1] != ",":
            continue
        start = at - 1
        while start > 0 and ws[start - 1] not in (",", "."):
            start -= 1
        end = at + n
        while end < len(ws) and ws[end] == ",":
            end += 1
        stop = end
        while stop < len(ws) and ws[stop] not in (",", "."):
            stop += 1
        # The noun phrase just before ("put the onesie, no wait ...": "the onesie").
        dets = [k for k in range(start, at - 1) if ws[k] in ("the", "a", "an", "that", "this")]
        if dets:
            start = dets[-1]
        old, new = ws[start : at - 1], ws[end:stop]
        if not (bare_np(old) and bare_np(new)):
            return ws
        # Which noun is taken back must be plain: no other noun phrase said before it in
        # the sentence but a generic one it stands beside ("the yellow thing, the onesie");
        # "put the onesie in the basket, no wait, the rattle" could take back either.
        begin = start
        while begin > 0 and ws[begin - 1] != ".":
            begin -= 1
        said = [w for w in ws[begin:start] if w not in lexicon.FILLER]
        nps = [k for k, w in enumerate(said) if w in ("the", "a", "an", "that", "this")]
        if nps and not (
            len(nps) == 1
            and said[-1:] == [","]
            and said[-2:-1] in (["thing"], ["one"])
            and all(_modifier_kind(w) for w in said[nps[0] + 1 : -2])
        ):
            return ws
        return [*ws[:start], *new, *ws[stop:]]
    return ws


def _apposed(ws: list[str]) -> list[str]:
    """ "the yellow thing, the rattle": the generic noun's modifiers given to the noun said
    beside it ("the yellow rattle"; refused later where it is not yellow)."""
    for i in range(len(ws) - 3):
        if ws[i] != "the":
            continue
        j = i + 1
        while j < len(ws) and _modifier_kind(ws[j]) is not None:
            j += 1
        if j == i + 1 or j + 2 >= len(ws) or ws[j] not in ("thing", "one") or ws[j + 1] != ",":
            continue
        stop = j + 2
        while stop < len(ws) and ws[stop] not in (",", "."):
            stop += 1
        other = ws[j + 2 : stop]
        if other[:1] != ["the"] or not bare_np(other) or other[-1] in ("thing", "one"):
            continue
        return [*ws[:i], "the", *ws[i + 1 : j], *other[1:], *ws[stop:]]
    return ws


def _that_as_it(ws: list[str]) -> list[str]:
    """ "pop that in the basket": "that" after a verb and before a placement is "it"."""
    out = list(ws)
    for i in range(1, len(ws) - 1):
        if (
            ws[i] == "that"
            and ws[i - 1] in lexicon.PLACE_VERBS | lexicon.TAKE_VERBS
            and phrases.match(ws, i + 1) is not None
        ):
            out[i] = "it"
    return out


def _corrected(ws: list[str]) -> list[str]:
    ws = _that_as_it(_apposed(_noun_corrected(ws)))
    fixed = _placement_corrected(ws)
    if fixed is not None:
        return fixed
    return _modifier_corrected(ws)


def _modifier_corrected(ws: list[str]) -> list[str]:
    """ "put the clear tumbler on the tray, sorry, I meant the blue one": the correction's
    modifier replaces the one word of the same kind said before ("the blue tumbler"). Left
    as it is (and so not understood) when none or several words of that kind were said, or
    the correction is more than "the <modifier> one"."""
    for marker in _CORRECTIONS:
        n = len(marker)
        at = next((i for i in range(len(ws) - n + 1) if tuple(ws[i : i + n]) == marker), None)
        if at is None:
            continue
        before = ws[:at]
        while before and before[-1] in (",", "."):
            before = before[:-1]
        after = ws[at + n :]
        while after[:1] == [","]:
            after = after[1:]
        if after[:1] == ["the"]:
            after = after[1:]
        # "the pink one" and, after a comma, the rest of the request ("put the red nail
        # polish, no wait, the pink one, in the basket": the pink one goes in the basket).
        rest = after[2:]
        if rest[:1] == [","]:
            rest = rest[1:]
        elif rest and rest != ["."]:
            return ws
        fix = after[:2]
        if len(fix) != 2 or fix[1] != "one" or _modifier_kind(fix[0]) is None:
            return ws
        if any(w in (",", "no", "wait", "sorry", "mean", "meant") for w in rest):
            return ws
        kind = _modifier_kind(fix[0])
        said = [i for i, w in enumerate(before) if _modifier_kind(w) == kind]
        if len(said) != 1:
            return ws
        rest = [w for w in rest if w != "."]
        return [*before[: said[0]], fix[0], *before[said[0] + 1 :], *rest]
    return ws


_ORDER_VERBS = ("line up", "arrange", "put", "place", "set out", "lay out", "order", "line")
_ORDERS = {
    ("from", "left", "to", "right"): "left", ("left", "to", "right"): "left",
    ("from", "right", "to", "left"): "right", ("right", "to", "left"): "right",
}  # fmt: skip


def _in_order(ws: list[str]) -> list[str]:
    """ "line up the paint pots from left to right: white, red, green" -> "put the white paint
    pot to the left of the red paint pot and the red paint pot to the left of the green paint
    pot" (each named by its colour; the reader then grounds every one)."""
    text = " ".join(ws)
    for verb in _ORDER_VERBS:
        for order, side in _ORDERS.items():
            m = re.fullmatch(
                rf"{verb} (?:the |all the )?(?P<noun>[a-z ]+?s)(?: up)? {' '.join(order)}"
                rf"(?: in (?:this|that|the following) order)? ?:? "
                rf"(?P<list>(?:[a-z]+ ?(?:,|and|, and) ?)+[a-z]+)",
                text,
            )
            if m is None:
                continue
            items = [w for w in re.split(r"[\s,]+", m.group("list")) if w and w != "and"]
            if len(items) < 2 or not all(_modifier_kind(w) == "colour" for w in items):
                return ws
            noun = m.group("noun")
            single = noun[:-1]
            parts = [
                f"the {a} {single} to the {side} of the {b} {single}"
                for a, b in itertools.pairwise(items)
            ]
            return ["put", *" and ".join(parts).split()]
    return ws


# "line up the bottles by height, tallest on the left": LINE_UP <size word> <side> <measure:
# area, length or height> <noun phrase>, read by the reader as a row from that side, each left of the next.
LINE_UP = "\u2042line"
_SUPERLATIVES = "|".join(
    w for w in lexicon.SIZES if w.endswith("est") or w in ("high", "low", "big", "small")
)
_LINE_VERB = r"(?:line up|line|arrange|order|sort|lay out|set out|put)"
_LINE_NP = (
    r"(?P<np>(?:the |all the |these |those |my )?(?:[a-z]+ ){0,3}?[a-z]+s"
    # "the bottles and the toothpaste": more objects in the same line.
    r"(?: (?:,|and|, and) (?:the |all the |my )?(?:[a-z]+ ){0,2}?[a-z]+)*)(?: up)?"
)
_SIDE_OF = r"(?:one )?(?:on|at|to) the (?P<{}>left|right)"
_LINES = (
    # "line up the bottles by height , tallest on the left"
    rf"{_LINE_VERB} {_LINE_NP} (?:by (?:height|size|length) (?:, )?)?(?:with )?(?:the )?"
    rf"(?P<s1>{_SUPERLATIVES}) {_SIDE_OF.format('side1')}",
    # "line the beakers up from biggest to smallest , left to right"
    rf"{_LINE_VERB} {_LINE_NP} from (?:the )?(?P<s1>{_SUPERLATIVES}) to (?:the )?"
    rf"(?P<s2>{_SUPERLATIVES}) (?:, )?(?:from )?(?P<side1>left|right) to (?:the )?(?:left|right)",
    # "line up the lenses from shortest on the left to tallest on the right"
    rf"{_LINE_VERB} {_LINE_NP} from (?:the )?(?P<s1>{_SUPERLATIVES}) {_SIDE_OF.format('side1')}"
    rf" to (?:the )?(?P<s2>{_SUPERLATIVES}) {_SIDE_OF.format('side2')}",
    # "line the beakers up left to right , from biggest to smallest"
    rf"{_LINE_VERB} {_LINE_NP} (?:from )?(?P<side1>left|right) to (?:the )?(?:left|right) (?:, )?"
    rf"(?:from )?(?:the )?(?P<s1>{_SUPERLATIVES}) to (?:the )?(?P<s2>{_SUPERLATIVES})",
)


def _line_up(ws: list[str]) -> list[str]:
    """ "line up the three pill bottles by height, tallest on the left", "line the beakers
    up from biggest to smallest, left to right", "... from shortest on the left to tallest
    on the right": LINE_UP, the size word of the first end, its side, the measure, the noun
    phrase. Left as it is (a line is then refused) when the two ends are not opposite
    extremes of one measure, or the sides are not opposite."""
    text = " ".join(ws).strip(" .")
    for pattern in _LINES:
        m = re.fullmatch(pattern, text)
        if m is None:
            continue
        first = m.group("s1")
        side = m.group("side1")
        measure = lexicon.SIZES[first][0]
        groups = m.groupdict()
        if groups.get("s2"):
            a, b = lexicon.SIZES[first], lexicon.SIZES[groups["s2"]]
            if {a[0], b[0]} == {"length", "height"} and a[1] == -b[1]:
                # "from shortest to tallest": short as against tall is height.
                measure = "height"
            elif a[0] != b[0] or a[1] != -b[1]:
                return ws
        if groups.get("side2") and groups["side2"] == side:
            return ws
        return [LINE_UP, first, side, measure, *m.group("np").split()]
    return ws


def split_words(text: str) -> list[list[str]]:
    """The clauses of an instruction, as word lists."""
    ws = _in_order(_corrected(normalise(text).split()))
    clauses: list[list[str]] = []
    current: list[str] = []
    i = 0
    while i < len(ws):
        w = ws[i]
        if w == PICTURE:
            if current and i + 1 < len(ws) and _is_verb(ws[i + 1]):
                clauses.append(current)
                current = []
            i += 1
            continue
        if w in (";", ".", ":"):
            clauses.append(current)
            current = []
            i += 1
            continue
        n = _joiner_at(ws, i)
        # "then" inside "and then the ball too" still ends the clause; "next" only when a
        # clause was already said ("next to" is a placement).
        if n and not (ws[i] == "next" and i + 1 < len(ws) and ws[i + 1] in ("to", "door")):
            if current:
                clauses.append(current)
                current = []
            i += n
            continue
        if w == "and" and i + 1 < len(ws):
            k = i + 1
            while k < len(ws) and ws[k] in ("also", "please", "just", "now", "carefully"):
                k += 1
            if (
                k < len(ws)
                and _is_verb(ws[k])
                and _places(current)
                and not _takes_out(current, ws, k)
            ):
                clauses.append(current)
                current = []
                i = k
                continue
        current.append(w)
        i += 1
    clauses.append(current)
    # "pick the carrot up, then pop it onto the plate": picking up is not a step of its own.
    merged: list[list[str]] = []
    for c in clauses:
        if merged and not _places(merged[-1]) and set(merged[-1]) & lexicon.TAKE_VERBS:
            merged[-1] = [*merged[-1], "and", *c]
        else:
            merged.append(c)
    clauses = merged
    out = []
    for c in clauses:
        c = [w for w in c]
        while c and c[0] in (",", "and", "first", "firstly", "now", "also", "so"):
            c = c[1:]
        while c and c[-1] in (",", "and"):
            c = c[:-1]
        if c:
            out.append(_line_up(c))
    return out


def split_clauses(text: str) -> list[str]:
    """The clauses of a sequential instruction, in order (empty pieces dropped)."""
    return [join(c) for c in split_words(text)]
