"""The offline instruction reader: words -> clauses of SPEC relations between object ids.

An instruction is split into clauses (one step each: "then", "after that", "once that's
done", ";", "and" before a new placement verb). Each clause is read by finding object
mentions (ids, labels, synonyms, categories, colour, size and position words, pronouns)
and placement phrases wherever they are in the sentence
(``twin.reasoning.language.reader``), so wrappers ("would you mind ..."), subject-first
sentences ("the cup should end up behind the plate") and coordinated verbs ("pick up the
pear and set it near the bowl") need no template. It never guesses: a phrase it cannot
ground, an ambiguous mention or a word it does not know becomes the clause's ``error``,
which says what was not understood.
"""

from __future__ import annotations

from dataclasses import replace

from twin.plan import ParsedClause, ParsedInstruction
from twin.reasoning.language import lexicon, phrases, spelling, tokens
from twin.reasoning.language.grants import grants_apart
from twin.reasoning.language.mentions import ClauseError, Nouns, ground, singular_forms
from twin.reasoning.language.reader import Context, Reading, read_clause
from twin.reasoning.language.units import cut
from twin.relations import RELATIONS
from twin.scene import Scene

__all__ = [
    "COLORS",
    "nearest_color_name",
    "parse_clause",
    "parse_instruction",
    "relation_hint",
    "singular_forms",
    "split_clauses",
]

COLORS = lexicon.COLORS


def nearest_color_name(rgb: tuple[float, float, float]) -> str:
    """The colour word a person would use for an object's colour."""
    return lexicon.color_name(rgb)


def split_clauses(text: str) -> list[str]:
    """The clauses of a sequential instruction, in order (empty pieces dropped)."""
    return tokens.split_clauses(text)


_HINT = {
    "together_with": "together",
    "each_beside": "beside",
    "each_near": "near",
    "each_far": "far_from",
    "stack": "on",
    "tower_of": "on",
}


def relation_hint(text: str) -> str | None:
    """The SPEC relation a text's first placement phrase names, without a scene (or None)."""
    ws = tokens.words(text)
    if "one" in ws and "other" in ws:
        return None  # one here and the other there: two relations
    i = 0
    while i < len(ws):
        m = phrases.match(ws, i)
        if m is not None:
            kind = _HINT.get(m[0].kind, m[0].kind)
            if kind in RELATIONS:
                return kind
            i = m[1]
        else:
            i += 1
    return None


def _clause(
    text: str, ws: list[str], scene: Scene, context: Context, nouns: Nouns
) -> tuple[ParsedClause, Reading | None]:
    try:
        reading = read_clause(ws, scene, context, nouns)
    except ClauseError as e:
        return ParsedClause(text=text, error=str(e)), None
    if not reading.relations:
        why = f"I did not understand where to put things in '{text}'"
        return ParsedClause(text=text, error=why), None
    clause = ParsedClause(
        text=text,
        relations=reading.relations,
        moved=reading.moved,
        ignored=reading.ignored,
        movable_references=reading.movable_references,
    )
    return clause, reading


def parse_clause(
    text: str, scene: Scene, *, previous: tuple[str, ...] = (), context: Context | None = None
) -> ParsedClause:
    """One clause -> its relations and moved ids, or an ``error`` saying what was not understood.

    Args:
        text: The clause (already split from a sequential instruction).
        scene: The scene the clause refers to.
        previous: Ids the previous clause moved (for "then beside the carrot", "it").
        context: The fuller reading of earlier clauses (references, relations), if known.
    """
    ctx = context or Context(targets=tuple(previous), mentioned=tuple(previous))
    return _clause(text, tokens.words(text), scene, ctx, Nouns(scene))[0]


def _filler(ws: list[str]) -> bool:
    """A clause of politeness only ("thanks")."""
    return all(w in lexicon.FILLER or w in (",", "thanks", "thank", "cheers") for w in ws)


def _remark(ws: list[str]) -> bool:
    """A remark, not a step: a word of remark ("careful", "ugh", "gonna"), no placement
    phrase, no negation, no "too"."""
    if ws and ws[0] == _ASIDE:
        return True
    return (
        bool(set(ws) & lexicon.REMARK_WORDS)
        and not tokens.places(ws)
        and not set(ws) & lexicon.NEGATIONS
        and not set(ws) & {"too", "also"}
    )


def _remarks_apart(pieces: list[list[str]]) -> list[list[str]]:
    """ "ok so guests are coming, could you ...": the remark before the comma apart."""
    out = []
    for ws in pieces:
        if "," in ws and ws[0] != _ASIDE:
            k = ws.index(",")
            if _remark(ws[:k]) and not _remark(ws[k + 1 :]):
                out += [ws[:k], ws[k + 1 :]]
                continue
        out.append(ws)
    return out


# Marks a piece found to be a remark (a story, a feeling) before the request.
_ASIDE = "\u2042aside"
# "See the blue pot? Move it ...": a question that only points at an object.
_POINTING = frozenset({"see", "notice", "spot", "look", "remember"})
# Words that tell a story or a feeling rather than ask ("my sister is coming", "I'm tired").
_NARRATION = frozenset(
    "i we she he they my our her his their am is are was were said says always".split()
)
_ASKING = frozenset({"want", "wanted", "need", "needs", "like", "let", "please"})


def _first_word(ws: list[str]) -> int:
    k = 0
    while k < len(ws) and (ws[k] in lexicon.FILLER or ws[k] == ","):
        k += 1
    return k


def _imperative(ws: list[str]) -> bool:
    """Words shaped like a command: a verb first, or any word then a noun phrase ("nest the
    beakers", "group the three cups")."""
    k = _first_word(ws)
    if k >= len(ws):
        return False
    w = ws[k]
    if w in lexicon.PLACE_VERBS or w in lexicon.TAKE_VERBS:
        return True
    if w in lexicon.DETERMINERS or w in _NARRATION:
        return False
    nxt = ws[k + 1] if k + 1 < len(ws) else ""
    return nxt in lexicon.DETERMINERS or nxt in lexicon.UNIVERSAL or nxt in lexicon.NUMBERS


def _story(ws: list[str]) -> bool:
    """A story or a feeling before the request ("my sister is coming with her book club",
    "safety first, my old teacher would have a fit"): words of narration, not a command,
    nothing asked, no negation."""
    return (
        bool(set(ws) & _NARRATION)
        and not _imperative(ws)
        and not set(ws) & _ASKING
        and not set(ws) & lexicon.NEGATIONS
    )


def _pointed(ws: list[str]) -> list[str] | None:
    """The noun phrase of "see the blue pot" or of a bare "the cup that's on the saucer"
    (a sentence that only names an object), else None."""
    k = _first_word(ws)
    if k < len(ws) and ws[k] in _POINTING:
        k += 1
    if k >= len(ws) or ws[k] not in lexicon.DETERMINERS or tokens.places(ws[k:]):
        return None
    if any(w in lexicon.PLACE_VERBS or w in lexicon.TAKE_VERBS for w in ws[k:]):
        return None
    return ws[k:]


def _one_object(np: list[str], nouns: Nouns) -> str | None:
    """The id of the one object a noun phrase names here ("the knife thing": the knife),
    else None."""
    if np[-1:] == ["thing"] and len(np) > 2:
        np = np[:-1]
    if not tokens.bare_np(np):
        return None
    try:
        m = ground(np, nouns)
    except ClauseError:
        return None
    return m.objects[0].id if len(m.objects) == 1 and not m.plural else None


def _same_object(np: list[str], nouns: Nouns) -> list[str] | None:
    """ "the knife thing, the box cutter": noun phrases side by side that name one object
    (each grounded alone): the last of them; None where they name several or none."""
    if "," not in np:
        return np
    parts, part = [], []
    for w in [*np, ","]:
        if w == ",":
            if part:
                parts.append(part)
            part = []
        else:
            part.append(w)
    ids = {_one_object(p, nouns) for p in parts}
    return parts[-1] if len(ids) == 1 and None not in ids else None


def _false_start(ws: list[str], nxt: list[str] | None) -> bool:
    """ "yeah put that... put it in the toolbox": a verb and its object, then the same
    said again in full (the next piece places "it")."""
    said = [w for w in ws if (w not in lexicon.FILLER or w == "that") and w != ","]
    if nxt is None or len(said) != 2 or said[0] not in lexicon.PLACE_VERBS:
        return False
    if said[1] not in ("that", "it", "this"):
        return False
    k = _first_word(nxt)
    return nxt[k : k + 1] == [said[0]] and nxt[k + 1 : k + 2] == ["it"] and tokens.places(nxt)


def _asides_apart(pieces: list[list[str]], nouns: Nouns | None = None) -> list[list[str]]:
    """A sentence that points at an object stands for the next one's first "it" ("See the
    blue pot? Move it behind ..." reads "move the blue pot behind ..."); a story before
    ", so" or "anyway" or a colon, when what follows places, is a remark."""
    out: list[list[str]] = []
    pieces = [
        ws
        for k, ws in enumerate(pieces)
        if not _false_start(ws, pieces[k + 1] if k + 1 < len(pieces) else None)
    ]
    i = 0
    while i < len(pieces):
        ws = pieces[i]
        nxt = pieces[i + 1] if i + 1 < len(pieces) else None
        np = _pointed(ws)
        if np is not None and nouns is not None:
            np = _same_object(np, nouns)
        if np is not None and nxt is not None and tokens.places(nxt):
            pro = [k for k, w in enumerate(nxt) if w in ("it", "them")]
            if pro:
                k = pro[0]
                pieces[i + 1] = [*nxt[:k], *np, *nxt[k + 1 :]]
                i += 1
                continue
        for k in range(len(ws) - 1, 0, -1):
            if ws[k - 1] == "," and ws[k] in ("so", "anyway"):
                before, after = ws[: k - 1], ws[k + 1 :]
                if _story(before) and (tokens.places(after) or not after and nxt is not None):
                    out.append([_ASIDE, *before])
                    ws = after
                break
        if (
            nxt is not None
            and _story(ws)
            and tokens.places(nxt)
            and (not tokens.places(ws) or (nxt and nxt[0] == "anyway"))
        ):
            ws = [_ASIDE, *ws]
        if ws:
            out.append(ws)
        i += 1
    return out


def _named(ws: list[str], scene: Scene, nouns: Nouns) -> tuple[str, ...]:
    """The first object a remark names (its subject), if any."""
    ws = [w for w in ws if w != _ASIDE]
    try:
        units = cut(ws, nouns)
    except ClauseError:
        return ()
    for u in units:
        if u.kind == "np" and u.words[0] not in lexicon.PRONOUNS_SINGULAR:
            try:
                m = ground(u.words, nouns)
            except ClauseError:
                continue
            if m.objects:
                return tuple(o.id for o in m.objects)
    return ()


_KEEP_PRONOUNS = frozenset({"it", "them", "those", "these", "both", "all"})


def _keeps(ws: list[str], clause: ParsedClause, before: ParsedClause) -> bool:
    """ "(and) keep them together / it away from the cup" right after the step that moves
    them: a condition on that step, not a step of its own."""
    k = _first_word(ws)
    return (
        k + 1 < len(ws)
        and ws[k] == "keep"
        and ws[k + 1] in _KEEP_PRONOUNS
        and before.error is None
        and bool(before.moved)
        and set(clause.moved) <= set(before.moved)
    )


def _merged(before: ParsedClause, keep: ParsedClause) -> ParsedClause:
    """One clause: the step's relations and those its "keep ..." adds."""
    if keep.error is not None:
        return replace(
            before, text=f"{before.text} and {keep.text}", relations=(), error=keep.error
        )
    return replace(
        before,
        text=f"{before.text} and {keep.text}",
        relations=tuple(dict.fromkeys((*before.relations, *keep.relations))),
    )


# A remark after the request begins with its own subject ("..., I need to weigh it").
_REMARK_SUBJECTS = frozenset({"i", "we", "it", "that", "this", "there"})
# A remark before it says how things stand ("game over", "there are kids around", "lunch
# time"), not how to move them ("upside down, put ..." is no remark).
_STATE_WORDS = frozenset({"over", "done", "finished", "time", "ready", "coming", "late", "here"})
# Words of a wish about the object's state ("..., I want it upside down"): no remark.
_WISHES = frozenset({"want", "wanted", "like", "prefer", "rather", "would", "should", "must"})


def _idle(ws: list[str], nouns: Nouns, *, pronouns: bool = False) -> bool:
    """Words that ask nothing of the table ("game over", "there are kids around", "I need
    to weigh it"): no placement phrase, no verb of placing or taking, no negation, no
    "you", no "too", and no word that names (or may name) an object of the scene; a pronoun
    only where ``pronouns`` (a remark after the request, about what it moved)."""
    if not ws or set(ws) & (lexicon.NEGATIONS | {"you", "too", "also", "except", "but"}):
        return False
    i = 0
    while i < len(ws):
        if ws[i] == "there" and ws[i + 1 : i + 2] in (["is"], ["are"], ["was"], ["were"]):
            i += 2  # "there are kids around": no place
            continue
        m = phrases.match(ws, i)
        if m is not None and m[0].kind not in ("position", "unsupported"):
            return False
        i = m[1] if m is not None else i + 1
    for w in ws:
        if w in lexicon.PLACE_VERBS or w in lexicon.TAKE_VERBS or w in phrases.UNSUPPORTED_VERBS:
            return False
        if w in lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL:
            if not pronouns:
                return False
            continue
        if w in lexicon.FILLER or w in lexicon.DETERMINERS or w == ",":
            continue
        if nouns.knows(w) or w in lexicon.KNOWN_NOUNS or w in lexicon.CATEGORY_WORDS:
            return False
    return True


def _pronoun_last(ws: list[str]) -> bool:
    """Whether each pronoun of a remark is its object, at the end ("I need to weigh it"),
    not the subject of a state asked for ("I need it upside down")."""
    pronouns = lexicon.PRONOUNS_SINGULAR | lexicon.PRONOUNS_PLURAL
    return all(
        all(w in lexicon.FILLER for w in ws[k + 1 :])
        for k, w in enumerate(ws)
        if w in pronouns and k > 0
    )


def _remarks_around(pieces: list[list[str]], nouns: Nouns) -> list[list[str]]:
    """ "game's over, put the pawns in the box", "put the bottle on the scale, I need to
    weigh it": a remark before the request's first comma, or after its last one, that asks
    nothing of the table (``_idle``) is set apart, when the rest is a request that places."""
    out = []
    for ws in pieces:
        if "," in ws and ws[0] != _ASIDE:
            k = ws.index(",")
            before, rest = ws[:k], ws[k + 1 :]
            if (
                _idle(before, nouns)
                and set(before) & (_NARRATION | _STATE_WORDS)
                and tokens.places(rest)
                and _imperative(rest)
            ):
                out.append([_ASIDE, *before])
                ws = rest
        if "," in ws and ws[0] != _ASIDE:
            k = len(ws) - 1 - ws[::-1].index(",")
            rest, after = ws[:k], ws[k + 1 :]
            if (
                after
                and after[0] in _REMARK_SUBJECTS
                and _idle(after, nouns, pronouns=True)
                and not set(after) & _WISHES
                and _pronoun_last(after)
                and tokens.places(rest)
            ):
                out += [rest, [_ASIDE, *after]]
                continue
        out.append(ws)
    return out


def _spelt(
    pieces: list[list[str]], nouns: Nouns
) -> tuple[list[list[str]], dict[int, tuple[str, ...]]]:
    """The pieces with slips of the hand read as the word they mean ("stik": "stick"),
    and per piece (by identity) the words so read, said back ("stik (read as stick)")."""
    scene_words = frozenset(w for k in nouns.table for w in k.split() if w.isalpha()) | frozenset(
        nouns.parts
    )
    out, said = [], {}
    for ws in pieces:
        fixed, notes = [], []
        for w in ws:
            c = None if nouns.knows(w) else spelling.corrected(w, scene_words)
            fixed.append(c or w)
            if c is not None:
                notes.append(f"{w} (read as {c})")
        out.append(fixed)
        if notes:
            said[id(fixed)] = tuple(notes)
    return out, said


_WHERE_IT_WAS = (
    ("back", "where", "it", "was"), ("where", "it", "was"), ("where", "it", "used", "to", "be"),
    ("back", "where", "it", "came", "from"), ("where", "it", "came", "from"),
)  # fmt: skip


def _where_it_was(
    ws: list[str], scene: Scene, ctx: Context, was: dict[str, str | None]
) -> list[str]:
    """ "..., then put the thimble where it was": "it" is what the last step moved, and
    where it was is the support it rested on before that step ("in the tin"). Left as it
    is (and refused: no relation for "where") where it stood on the table, or "it" is not
    one object the last step moved."""
    for phrase in _WHERE_IT_WAS:
        n = len(phrase)
        at = next((i for i in range(len(ws) - n + 1) if tuple(ws[i : i + n]) == phrase), None)
        if at is None:
            continue
        if len(ctx.targets) != 1 or ctx.targets[0] not in was:
            return ws
        under = was[ctx.targets[0]]
        if under is None or not scene.has(under):
            return ws
        prep = "in" if scene.get(under).container else "on"
        return [*ws[:at], prep, "the", *under.split("_"), *ws[at + n :]]
    return ws


def parse_instruction(text: str, scene: Scene) -> ParsedInstruction:
    """Split an instruction into clauses and read each one's SPEC relations.

    Args:
        text: The user's words ("put the eggplant on the plate, then beside the carrot").
        scene: The scene whose objects the words name.

    Returns:
        A ParsedInstruction with one ParsedClause per clause. A clause that names an object
        the table lacks, asks the impossible ("in" a non-support), is ambiguous or cannot be
        read has no relations and an ``error`` that says why; later clauses are still read.
    """
    pieces = tokens.split_words(text)
    if not pieces:
        return ParsedInstruction(text=text, clauses=(ParsedClause(text=text, error="empty"),))
    nouns = Nouns(scene)
    ctx = Context()
    clauses = []
    # "you may move the knife", "move whatever is in the way": no step, a grant to every step.
    pieces, grant, grant_error = grants_apart(pieces, nouns)
    if grant_error is not None:
        return ParsedInstruction(text=text, clauses=(ParsedClause(text=text, error=grant_error),))
    if not pieces:
        why = f"I did not understand where to put things in '{text}'"
        return ParsedInstruction(text=text, clauses=(ParsedClause(text=text, error=why),))
    pieces = _remarks_around(_remarks_apart(_asides_apart(pieces, nouns)), nouns)
    pieces, slips = _spelt(pieces, nouns)
    steps = [ws for ws in pieces if not _remark(ws) and not _filler(ws)]
    was: dict[str, str | None] = {}
    for ws in pieces:
        if steps and (_remark(ws) or _filler(ws)):
            # "careful with the eggs!": no step; what it names first is what a later
            # "them" or "him" may mean.
            said = _named(ws, scene, nouns)
            if said:
                ctx = Context(
                    resting=ctx.resting,
                    targets=ctx.targets,
                    references=said,
                    relations=ctx.relations,
                    mentioned=tuple(dict.fromkeys((*ctx.mentioned, *said))),
                    groups=ctx.groups,
                    remarked=said,
                )
            continue
        said = slips.get(id(ws), ())
        ws = _where_it_was(ws, scene, ctx, was)
        clause, reading = _clause(tokens.join(ws), ws, scene, ctx, nouns)
        if said and clause.error is None:
            clause = replace(clause, ignored=(*clause.ignored, *said))
        if clauses and _keeps(ws, clause, clauses[-1]):
            # "move the pens behind the notebook and keep them together": one step whose
            # placement meets both; a second step could not make the first one's hold.
            clauses[-1] = _merged(clauses[-1], clause)
            continue
        clauses.append(clause)
        if reading is not None:
            # Where each object this clause moves rested before it (for "where it was").
            now = dict(ctx.resting)
            for m in clause.moved:
                if scene.has(m):
                    was[m] = now[m] if m in now else scene.get(m).on
            refs = tuple(
                dict.fromkeys(a for r in clause.relations for a in r.args[1:] if scene.has(a))
            )
            resting = dict(ctx.resting)
            for r in clause.relations:
                if r.args and scene.has(r.args[0]):
                    resting[r.args[0]] = r.args[1] if r.name == "on" else None
            ctx = Context(
                resting=tuple(resting.items()),
                targets=clause.moved,
                references=tuple(r for r in refs if r not in clause.moved),
                relations=clause.relations,
                mentioned=tuple(dict.fromkeys((*ctx.mentioned, *clause.moved, *refs))),
                groups=[*reading.groups, *ctx.groups],
            )
    if grant is not None:
        clauses = [replace(c, may_move_aside=grant.ids, may_move_any=grant.any) for c in clauses]
    return ParsedInstruction(text=text, clauses=tuple(clauses))
