"""Instructions that name no relation, read as restore / put-away goals.

"tidy up the desk", "put everything back", "like last time", "like yesterday", "like on
2026-12-17", "work mode please", "put the mug where it belongs", "put the markers away",
"clear the table": the words say WHICH objects (all of them, or those named) and WHICH
remembered arrangement (the most recent, one of a day, one of a name); the place itself
comes from the memory (``twin.reasoning.preferences.goal``).

The reading is pure words and dates: ``read_restore`` returns None when the text is no
restore request, a ``RestoreAsk`` otherwise (with ``error`` set when it must be refused:
a day or name that no arrangement has, an ambiguous "the apple", "put it back" with no
referent).
"""

from __future__ import annotations

import datetime as _dt
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from twin.reasoning.language.lexicon import (
    CATEGORY_WORDS,
    TAXONOMY,
    colour_fits,
    colour_word,
    is_colour,
)
from twin.reasoning.language.mentions import singular_forms
from twin.reasoning.language.spelling import is_english
from twin.reasoning.language.tokens import TEXT_SPEAK
from twin.relations import Relation
from twin.scene import ObjectState, Scene

# Which arrangement: the most recent, the last of a day, the one of a name.
LATEST, DAY, NAME = "latest", "day", "name"

# Words that make an instruction with no relation a restore / put-away request.
_RESTORE = re.compile(
    r"\b(tidy|tidied|tidying|clean(ed|ing)? up|clear(ed|ing)? (up|away|off)|clear the"
    r"|declutter|straighten(ed|ing)? up|put (things|everything|stuff|it all)"
    r"|back|away|belongs?|where (it|they|this|these|that|those) (go|goes|lives?|live|was|were)"
    r"|like (last time|yesterday|before|it was|they were|on|the|for|that|this|we|always|usual)"
    r"|as (always|usual|before)|same as|reset"
    r"|where (does|do|the|my|your|our|his|her|their) \b[\w\s]*\b(go|goes|belongs?|lives?)"
    r"|(the way|how) (it|they|things|everything) (was|were|is|are)"
    r"|(set|make|arrange|lay|get)\b[\w\s]*\b(like|as it was|as before|up for|for the))\b"
)
_WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")
_MONTHS = (
    "january february march april may june july august september october november december"
).split()
_HOLIDAYS = {"christmas": (12, 25), "xmas": (12, 25), "new year": (1, 1), "halloween": (10, 31)}
# Words of the whole table (a scope of everything), and fillers.
_TABLE_WORDS = frozenset(
    """table desk counter countertop bench workbench surface room kitchen bathroom office
    place area top sink everything things stuff all it them mess""".split()
)
_FILLER = frozenset(
    """a an the my our your his her their this that these those please could would can you
    we i me us put place set make get arrange lay move bring tidy tidied clean up clear away
    off back where belong belongs belonged go goes went was were is are be been it its it's
    like last time yesterday before and to for of on in into onto at again how with what
    look looks did do does day today morning afternoon evening tonight had have has just
    so kindly now everything things stuff all them mess ones one always usually they there
    thing which when after as same way declutter straighten sort out nice neat setup
    """.split()
)


@dataclass(frozen=True)
class RestoreAsk:
    """What a restore / put-away instruction asks, in words and dates."""

    # The instruction's text.
    text: str
    # "restore" (the whole table) or "put-away" (the objects named).
    kind: str
    # Ids of the objects named (None: everything on the table).
    objects: tuple[str, ...] | None
    # Which arrangement: LATEST, DAY or NAME.
    select: str = LATEST
    # The day (YYYY-MM-DD) of DAY, the name of NAME.
    value: str = ""
    # How the words said it ("yesterday", "on friday"), for the reading.
    said: str = ""
    # Why it must be refused (None: it can be planned).
    error: str | None = None
    # Ids the words say to leave where they are ("the phone can stay where it is", "leave
    # the mug alone"): out of the goal, whatever the memory says of them.
    leave: tuple[str, ...] = ()
    # (objects, support) the words say they go back on or in ("the markers back in their
    # box"): the goal must put them there (the support itself is not moved for it).
    onto: tuple[tuple[tuple[str, ...], str], ...] = ()
    # Relations the same instruction asks besides the restore, in the same step ("put
    # everything back, and put my mug in front of the water pot"): the goal places their
    # first object so that they hold (it is out of the restore itself).
    asked: tuple[Relation, ...] = ()


# Slips of the hand in restore words, word for word (the reader's text-speak besides):
# "put teh brushes bak".
_SLIPS = {
    **TEXT_SPEAK,
    "bak": "back", "bck": "back", "bakc": "back", "awy": "away", "aways": "away",
    "wer": "where", "belogns": "belongs", "belnogs": "belongs",
}  # fmt: skip


def _words(text: str) -> list[str]:
    raw = re.findall(r"[a-z0-9]+(?:-[0-9]+)*", text.lower().replace("'s", ""))
    return [_SLIPS.get(w, w) for w in raw]


def _label_words(o: ObjectState) -> tuple[str, ...]:
    return tuple(o.label.lower().replace("_", " ").split())


def _forms(word: str) -> set[str]:
    return {word, *singular_forms(word)}


def _past_weekday(today: _dt.date, name: str) -> _dt.date:
    back = (today.weekday() - _WEEKDAYS.index(name)) % 7 or 7
    return today - _dt.timedelta(days=back)


def _day_said(text: str, words: list[str], today: _dt.date | None) -> tuple[str, str] | None:
    """(YYYY-MM-DD, how it was said) of a day the words name, or None."""
    if m := re.search(r"\b(\d{4}-\d{2}-\d{2})\b", text):
        try:
            return _dt.date.fromisoformat(m.group(1)).isoformat(), m.group(1)
        except ValueError:
            return None
    if today is None:
        return None
    low = " ".join(words)
    if "day before yesterday" in low:
        return (today - _dt.timedelta(days=2)).isoformat(), "the day before yesterday"
    if "yesterday" in words or "last night" in low:
        return (today - _dt.timedelta(days=1)).isoformat(), "yesterday"
    for w in ("today", "morning", "afternoon", "tonight", "evening"):
        if w in words and (w == "today" or "this" in words):
            return today.isoformat(), "today" if w == "today" else f"this {w}"
    for holiday, (mo, d) in _HOLIDAYS.items():
        if re.search(rf"\b{holiday}\b", low):
            day = _dt.date(today.year, mo, d)
            if day > today:
                day = _dt.date(today.year - 1, mo, d)
            return day.isoformat(), holiday
    for name in _WEEKDAYS:
        if name in words:
            return _past_weekday(today, name).isoformat(), name
    if m := re.search(r"\b(\d{1,2})(?:st|nd|rd|th)\b(?:\s+of\s+([a-z]+))?", low):
        d = int(m.group(1))
        month = m.group(2)
        mo = _MONTHS.index(month) + 1 if month in _MONTHS else today.month
        year = today.year
        try:
            day = _dt.date(year, mo, d)
            if day > today:
                day = _dt.date(year - 1, mo, d) if month else _prev_month(today, d)
        except ValueError:
            return None
        return day.isoformat(), f"the {m.group(0)}"
    return None


def _prev_month(today: _dt.date, d: int) -> _dt.date:
    y, m = (today.year, today.month - 1) if today.month > 1 else (today.year - 1, 12)
    return _dt.date(y, m, d)


def _content(word: str) -> bool:
    return len(word) >= 4 and word not in _FILLER and word not in _TABLE_WORDS


def _says_phrase(words: list[str], phrase: list[str]) -> bool:
    """Whether the words hold the phrase, word for word (each in any of its forms)."""
    n = len(phrase)
    return n > 0 and any(
        all(_forms(w) & _forms(p) for w, p in zip(words[i : i + n], phrase, strict=True))
        for i in range(len(words) - n + 1)
    )


def _name_matches(words: list[str], names: Sequence[str]) -> list[str]:
    """The remembered names the words say: those said whole ("clean bench", "drawing"),
    else those of which a content word is said ("work" for "work mode")."""
    whole = [n for n in names if _says_phrase(words, _words(n))]
    if whole:
        # A name said word for word is meant over one that only shares a word with the
        # words ("drawing mode": 'drawing', not 'homework mode').
        return whole
    said = {f for w in words for f in _forms(w)}
    # "every day" for the arrangement called "everyday".
    said |= {f for a, b in zip(words, words[1:], strict=False) for f in _forms(a + b)}
    out = []
    for name in names:
        parts = [p for p in _words(name) if _content(p) and p not in _WEEKDAYS]
        if parts and any(_forms(p) & said for p in parts):
            out.append(name)
    return out


def _colour_is(o: ObjectState, colour: str) -> bool:
    """Whether the object has the colour a word says (``colour_word``'s: "gold" spans bins)."""
    return getattr(o, "color", None) is not None and colour_fits(o.color, colour)


# "where the tapes go": a relative clause naming a kind's place, not what to put back.
_RELATIVE = re.compile(
    r"\bwhere (the|my|your|our|his|her|their) [\w ]+? (go|goes|belongs?|lives?)\b"
)


# A label word that is also a modal verb, and what follows the verb ("can you", "can stay").
_MODALS = frozenset({"can", "may"})
_MODAL_NEXT = frozenset("you i we u it they he she stay stays remain be".split())

# Words for the surface itself ("tidy up the desk"), never an object's head noun.
_SURFACES = frozenset("table desk counter bench workbench cart vanity shelf".split())


@dataclass(frozen=True)
class _Said:
    """What the words name: groups of objects (one per noun phrase, or per colour of a
    distributive "the red and the blue paint"), singular or plural, and what they name
    that is not on the table (a remembered label gone from it, a colour no such object has)."""

    groups: tuple[tuple[ObjectState, ...], ...]
    numbers: tuple[str, ...]
    missing: tuple[str, ...] = ()
    # The index of each group's first word.
    starts: tuple[int, ...] = ()


def _colours_before(words: list[str], i: int) -> list[str]:
    """The colours said before the noun at ``i``: "red" of "the red paint", "red" and
    "blue" of "the red and the blue paint" / "red, blue and yellow paints" (distributive)."""
    out: list[str] = []
    j = i - 1
    while j >= 0 and is_colour(words[j]):
        out.insert(0, colour_word(words[j]))
        j -= 1
        while j >= 0 and words[j] == "the":
            j -= 1
        if j >= 0 and words[j] in ("and", "or"):
            j -= 1
            while j >= 0 and words[j] == "the":
                j -= 1
        elif out and j >= 0 and not is_colour(words[j]):
            break
    return out


def _mentions(
    words: list[str], scene: Scene, absent: Sequence[ObjectState] = ()
) -> tuple[list[list[ObjectState]], list[str]]:
    said = _said(words, scene, absent)
    return [list(g) for g in said.groups], list(said.numbers)


def _said(words: list[str], scene: Scene, absent: Sequence[ObjectState] = ()) -> _Said:
    """Groups of objects the words name (one group per noun phrase), and singular nouns.

    A label is matched longest first ("pen tray" before "pen"); colour words before it keep
    the objects of each colour (one group per colour); a plural keeps them all. ``absent``
    are remembered objects not on the table now: a noun that names one of them (and nothing
    on the table) is said back as missing, never widened to the whole table.
    """
    labels: dict[tuple[str, ...], list[ObjectState]] = {}
    for o in scene.objects:
        for key in dict.fromkeys((_label_words(o), (o.id,))):
            labels.setdefault(key, []).append(o)
    gone: dict[tuple[str, ...], list[ObjectState]] = {}
    for o in absent:
        for key in dict.fromkeys((_label_words(o), (o.id,))):
            if key not in labels:
                gone.setdefault(key, []).append(o)
    # A label's head noun names it too ("the spoon" for the bar spoon): people drop the
    # modifier. Only where no object's whole label is that word (then that one is meant).
    heads: dict[tuple[str, ...], list[ObjectState]] = {}
    for o in scene.objects:
        words_ = _label_words(o)
        if len(words_) > 1 and (words_[-1],) not in labels and words_[-1] not in _SURFACES:
            heads.setdefault((words_[-1],), []).append(o)
    # The last word of a one-word compound label names it too ("the brushes" for the
    # paintbrushes), where both halves are words and no other label is that word.
    for o in scene.objects:
        (*rest, last) = _label_words(o)
        if rest or len(last) < 8:
            continue
        for cut in range(3, len(last) - 3):
            first, tail = last[:cut], last[cut:]
            if (tail,) not in labels and is_english(first) and is_english(tail):
                heads.setdefault((tail,), []).append(o)
                break
    labels.update(heads)
    head_only = set(heads)
    for o in absent:
        words_ = _label_words(o)
        head = (words_[-1],)
        if len(words_) > 1 and head not in labels and words_[-1] not in _SURFACES:
            gone.setdefault(head, []).append(o)
    labels.update({k: v for k, v in gone.items() if k not in labels})
    absent_ids = {o.id for o in absent}
    # Category words ("the toys", "the fruit") name the objects of that category.
    groups: list[list[ObjectState]] = []
    numbers: list[str] = []
    missing: list[str] = []
    starts: list[int] = []
    i = 0
    used = [False] * len(words)
    keys = sorted(labels, key=len, reverse=True)
    while i < len(words):
        hit = None
        for key in keys:
            n = len(key)
            seg = words[i : i + n]
            if len(seg) < n:
                continue
            ok = all(a == b for a, b in zip(seg[:-1], key[:-1], strict=True)) and (
                key[-1] in _forms(seg[-1])
            )
            if ok:
                hit = (key, n)
                break
        if hit is None:
            i += 1
            continue
        key, n = hit
        after = words[i + n] if i + n < len(words) else ""
        if key[-1] in _MODALS and after in _MODAL_NEXT:
            i += 1  # "can you ...": the verb, not the primer can
            continue
        if (
            key in head_only
            and (i == 0 or words[i - 1] in ("and", "then"))
            and (after in _POSSESSIVE or after in ("a", "an", "these", "those", "them", "it"))
        ):
            i += 1  # "stick the lip balms back": the verb, not the USB stick
            continue
        objs = list(labels[key])
        if key not in head_only and after and any((f,) in head_only for f in _forms(after)):
            # "the paint pots": the second noun says what the paints are, no other object.
            n += 1
            plural = (after,) not in head_only
        else:
            plural = words[i + n - 1] != key[-1]
        for k in range(i, i + n):
            used[k] = True
        number = "p" if plural or words[i - 1 : i] in (["all"], ["both"]) else "s"
        if all(o.id in absent_ids for o in objs):
            missing.append(f"the {' '.join(key)}")
            i += n
            continue
        colours = _colours_before(words, i) if n == 1 or key != (objs[0].id,) else []
        if not colours:
            groups.append(objs)
            numbers.append(number)
            starts.append(i)
        for colour in colours:
            # One group per colour said ("the red and the blue paint": a red one and a blue
            # one); a colour that none of them has names nothing here.
            mine = [o for o in objs if _colour_is(o, colour)]
            if not mine:
                missing.append(f"the {colour} {' '.join(key)}")
                continue
            groups.append(mine)
            numbers.append(number)
            starts.append(i)
        i += n
    return _Said(tuple(tuple(g) for g in groups), tuple(numbers), tuple(missing), tuple(starts))


def named_groups(text: str, scene: Scene) -> list[tuple[list[ObjectState], str]]:
    """The groups of objects a phrase names, each with "s" (singular noun) or "p"."""
    said = _said(_words(text), scene)
    return [(list(g), n) for g, n in zip(said.groups, said.numbers, strict=True)]


def _category_objects(words: list[str], scene: Scene) -> list[ObjectState] | None:
    for w in words:
        key = CATEGORY_WORDS.get(w)
        if key is not None:
            members = TAXONOMY.get(key, frozenset())
            objs = [
                o
                for o in scene.objects
                if o.label.replace(" ", "_") in members or o.label.split()[-1] in members
            ]
            return objs
    return None


# Words that say what to leave where it is, and where the phrase after "leave" ends.
_STAY = frozenset("stay stays remain remains".split())
_STAY_AUX = frozenset("can may could should will is are fine".split())
_LEAVE = (("leave",), ("leaving",), ("don", "t", "touch"), ("do", "not", "touch"),
          ("don", "t", "move"), ("do", "not", "move"), ("except",), ("apart", "from"),
          ("other", "than"), ("but", "not"))  # fmt: skip
_LEAVE_END = frozenset(
    "alone be where wherever as and but please thanks then it is are cheers thank".split()
)
# Words before a support the objects go back on or in.
_INTO = frozenset("in on into onto inside".split())
_POSSESSIVE = frozenset("its their his her my the your our".split())
# A partial restore with no verb: "just the razors", "only the glasses case, please".
_ONLY = re.compile(
    r"^\W*(?:(?:ok|okay|so|and|oh)\W+)?(?:just|only)\s+(?:the|my|your|our|his|her|these|those)\b"
)


_THINGS = re.compile(r"\b(?:the|my|your|our|his|her)\s+([a-z]+)\s+(?:things|stuff|bits|kit|gear)\b")


def _things_of(
    words: list[str], scene: Scene, homes: Mapping[str, str | None] | None
) -> list[ObjectState]:
    """ "the paint things": the objects whose label says paint (the paint box, the
    paintbrushes) and those that stood on the same support with them (the water cup on the
    art tray); none where the word names fewer than two labels ("my craft things")."""
    m = _THINGS.search(" ".join(words))
    if m is None:
        return []
    word = m.group(1)
    forms = _forms(word)

    def says(o: ObjectState) -> bool:
        ws = _label_words(o)
        if forms & set(ws):
            return True
        return len(ws) == 1 and ws[0].startswith(word) and is_english(ws[0][len(word) :])

    members = [o for o in scene.objects if says(o)]
    if len(members) < 2:
        # "my craft things" with one craft knife: the things of the whole table.
        return []
    homes = homes or {}
    places = {homes.get(o.id) for o in members if o.id in homes}
    if len(places) == 1 and None not in places:
        (place,) = places
        members += [
            o
            for o in scene.objects
            if homes.get(o.id) == place and o not in members and scene.has(place)
        ]
    return members


def _left_alone(text: str) -> tuple[list[str], list[str]]:
    """(the words of the request, the words of what it says to leave where it is)."""
    keep: list[str] = []
    leave: list[str] = []
    for seg in re.split(r"[,.;!?]+|\s-+\s", text.lower()):
        ws = _words(seg)
        stay = [k for k, w in enumerate(ws) if w in _STAY]
        if stay and not any(w in ("back", "away") for w in ws):
            # "the phone can stay where it is": what comes before the verb stays.
            k = stay[0]
            leave += [w for w in ws[:k] if w not in _STAY_AUX]
            continue
        out: list[str] = []
        k = 0
        while k < len(ws):
            trig = next((t for t in _LEAVE if tuple(ws[k : k + len(t)]) == t), None)
            if trig is None:
                out.append(ws[k])
                k += 1
                continue
            k += len(trig)
            while k < len(ws) and ws[k] not in _LEAVE_END:
                leave.append(ws[k])
                k += 1
            if k < len(ws) and ws[k] == "alone":
                k += 1
        keep += out
    return keep, leave


def read_restore(
    text: str,
    scene: Scene,
    *,
    names: Sequence[str] = (),
    today: _dt.date | None = None,
    out_of_place: Sequence[str] | None = None,
    absent: Sequence[ObjectState] = (),
    homes: Mapping[str, str | None] | None = None,
) -> RestoreAsk | None:
    """The restore / put-away request of an instruction with no relation, or None.

    Args:
        text: The instruction.
        scene: The table as it is now.
        names: The names of the remembered arrangements ("work mode").
        today: The day "yesterday" and "on friday" count from (None: no relative days).
        out_of_place: Ids not where the memory has them (a singular "the apple" that fits
            two objects is still clear when only one of them is out of place).
        absent: Remembered objects of this table that are not on it now ("put the trowel
            away" with no trowel here is refused naming it, never read as the whole table).
        homes: What each remembered object stood on (None: the table), newest record:
            "their box" is the one the markers went in.
    """
    low = text.lower()
    words = _words(text)
    named = _name_matches(words, names)
    only = bool(_ONLY.search(low))
    if not named and not only and not _RESTORE.search(low) and not _RESTORE.search(" ".join(words)):
        return None
    request, leave_words = _left_alone(text)
    day = _day_said(text, words, today)
    select, value, said = LATEST, "", "the most recent"
    error = None
    if len(named) > 1:
        error = (
            f"'{text}' fits several remembered arrangements ({', '.join(repr(n) for n in named)})"
            ": say which one"
        )
    elif named:
        select, value, said = NAME, named[0], f"'{named[0]}'"
    elif day is not None:
        select, value, said = DAY, day[0], day[1]
    elif re.search(r"\b(that|one|some|other) time\b", low) and "last time" not in low:
        error = f"'{text}': which time? name the day or the arrangement " + (
            f"({', '.join(repr(n) for n in names)} or a day)" if names else "(a day)"
        )
    # The objects: the nouns said, else the whole table. The nouns of a relative clause
    # ("put it where the tapes go") say where, not what, when others are said too.
    said_now = _said(request, scene, absent)
    if (rel := _RELATIVE.search(" ".join(request))) is not None:
        joined = " ".join(request)
        rest = _words(joined[: rel.start()] + " " + joined[rel.end() :])
        outside = _said(rest, scene, absent)
        if outside.groups:
            request, said_now = rest, outside
    groups, numbers = [list(g) for g in said_now.groups], list(said_now.numbers)
    kit = _things_of(request, scene, homes)
    if kit:
        groups, numbers = [*groups, kit], [*numbers, "p"]
        said_now = replace(said_now, starts=(*said_now.starts, 0))
    if only and not groups and not named and not _RESTORE.search(" ".join(words)):
        return None
    leave: list[str] = []
    for objs in _said(leave_words, scene).groups:
        leave += [o.id for o in objs if o.id not in leave]
    # A support said after "back in / on": where the objects before it go, not one to move.
    onto: list[tuple[tuple[str, ...], str]] = []
    riders: list[str] = []
    kept_groups: list[tuple[list[ObjectState], str]] = []
    last_dest: tuple[int, list[ObjectState]] | None = None
    for objs, number, start in zip(groups, numbers, said_now.starts, strict=True):
        prev = request[start - 1] if start >= 1 else ""
        prev2 = request[start - 2] if start >= 2 else ""
        into = prev in _INTO or (prev in _POSSESSIVE and prev2 in _INTO)
        if last_dest is not None and not into:
            # "back in its rack, rest or tin": the next supports of the list too.
            said_before = {w for o in last_dest[1] for w in _label_words(o)}
            between = request[last_dest[0] + 1 : start]
            into = start > last_dest[0] and all(
                w in ("or", "and", *_POSSESSIVE) or w in said_before for w in between
            )
        supports = [o for o in objs if o.support or o.container]
        if into and supports:
            last_dest = (start, objs)
        if not (into and supports):
            kept_groups.append((objs, number))
            riders += [o.id for o in objs]
            continue
        if not riders:
            if any(w in ("everything", "all", "things", "stuff") for w in request[:start]):
                # "everything back in its rack, rest or tin": where everything goes.
                continue
            # "put teh brushes bak on the tray" with no brush understood: what goes there is
            # not known, and the tray is no object to put back.
            if error is None:
                error = (
                    f"I did not understand what goes back on or in the {objs[0].label} in "
                    f"'{text}': say which objects"
                )
            continue
        known = [r for r in riders if homes is not None and r in homes]
        fits = [o for o in supports if all(homes[r] == o.id for r in known)] if known else supports
        if len(fits) == 1:
            onto.append((tuple(riders), fits[0].id))
        elif error is None:
            said_noun = f"'{' '.join(request[start - 1 : start + 2])}'"
            if not fits:
                where = ", ".join(f"{r} in {homes[r] or 'no support'}" for r in known)
                error = (
                    f"{said_noun}: {', '.join(o.id for o in supports)} is not where the memory "
                    f"has them ({where}): say where they go"
                )
            else:
                error = (
                    f"{said_noun} could be any of {', '.join(o.id for o in fits)}: say which one"
                )
        riders = []
    groups = [g for g, _ in kept_groups]
    numbers = [n for _, n in kept_groups]
    if said_now.missing and error is None:
        error = (
            f"{' and '.join(dict.fromkeys(said_now.missing))} "
            f"{'is' if len(said_now.missing) == 1 else 'are'} not on the table now: "
            "there is nothing to put back"
        )
    objects: tuple[str, ...] | None = None
    kind = "restore"
    if groups:
        ids: list[str] = []
        for objs, number in zip(groups, numbers, strict=True):
            if number == "s" and len(objs) > 1:
                away = [o for o in objs if out_of_place is None or o.id in out_of_place]
                if len(away) == 1:
                    objs = away
                elif error is None:
                    cands = ", ".join(o.id for o in (away or objs))
                    error = (
                        f"'the {objs[0].label}' could be any of {cands}: say which one "
                        "(by colour or position)"
                    )
            ids += [o.id for o in objs if o.id not in ids]
        objects = tuple(ids)
        kind = "put-away"
    else:
        cat = _category_objects(words, scene)
        if cat is not None and cat and "table" not in words:
            # "clean up the toys": the whole table's toys are what is tidied.
            objects, kind = None, "restore"
        elif re.search(
            r"\b(put|place|move|bring) (it|them|this|that|these|those) (back|away)"
            r"(?! (?:like|the way|how|as (?:it|they) (?:was|were)))",
            low,
        ):
            if error is None:
                error = (
                    f"'{text}': '{re.search(r'(it|them|this|that|these|those) (back|away)', low).group(1)}'"
                    " names no object here: say which object to put back"
                )
    # Words after "like" that name no arrangement, day or object: an unknown name.
    if (
        error is None
        and select == LATEST
        and (m := re.search(r"\blike (?:on |for |the |a )*(.+)$", low))
    ):
        rest = [w for w in _words(m.group(1)) if _content(w)]
        known_objects = {w for o in scene.objects for w in _label_words(o)}
        unknown = [w for w in rest if not (_forms(w) & known_objects) and w not in ("last",)]
        if unknown:
            said_name = " ".join(_words(m.group(1)))
            error = f"no remembered arrangement is called '{said_name}'" + (
                f" (the named ones: {', '.join(repr(n) for n in names)})" if names else ""
            )
    if objects is not None:
        objects = tuple(i for i in objects if i not in leave)
    return RestoreAsk(
        text=text,
        kind=kind,
        objects=objects,
        select=select,
        value=value,
        said=said,
        error=error,
        leave=tuple(leave),
        onto=tuple(onto),
    )
