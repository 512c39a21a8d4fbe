"""Slips of the hand in a word the reader would otherwise not know ("the glue stik", "the
diaper on the rihgt"): read as the one word of the scene's and the reader's vocabulary a
letter or two away, and said back as read.

A word is corrected only when all of these hold, so that a real word is never read as
another: it is 4 letters or more, alphabetic, no word the reader knows (the scene's nouns,
the lexicon, the placement phrases), no whole word of the packaged sentence model's
vocabulary (about 20,000 English words: "wipe", "nest" and "lying" are words), no other
ending of a vocabulary word ("leftwards"), and exactly one vocabulary word is 1 edit off
(2 for a word of 6 letters or more). Otherwise it
stays as said and the reader refuses it as before.
"""

from __future__ import annotations

import json
from functools import lru_cache

from twin.reasoning.encoder import model_dir
from twin.reasoning.language import lexicon, phrases
from twin.reasoning.language.tokens import edits


@lru_cache(maxsize=1)
def _english() -> frozenset[str]:
    """The whole words of the sentence model's WordPiece vocabulary (empty without it)."""
    try:
        with open(model_dir() / "tokenizer.json", encoding="utf-8") as f:
            vocab = json.load(f)["model"]["vocab"]
    except Exception:  # no model package: no word is taken for English, none corrected
        return frozenset()
    return frozenset(w for w in vocab if w.isalpha() and w.isascii())


def is_english(word: str) -> bool:
    """Whether a word is a whole word of the sentence model's vocabulary."""
    return word in _english()


@lru_cache(maxsize=1)
def _reader_words() -> frozenset[str]:
    """The words of the reader's own lexicon and phrase bank (scene-independent)."""
    words: set[str] = set()
    for group in (
        lexicon.FILLER, lexicon.DETERMINERS, lexicon.UNIVERSAL, lexicon.EVERYTHING,
        lexicon.GENERIC, lexicon.PLACE_VERBS, lexicon.TAKE_VERBS, lexicon.NEGATIONS,
        lexicon.SIZES, lexicon.POSITIONS, lexicon.COLORS, lexicon.NUMBERS,
        lexicon.REMARK_WORDS,
    ):  # fmt: skip
        words |= set(group)
    for key in phrases.bank():
        words |= set(key)
    return frozenset(w for w in words if w.isalpha())


@lru_cache(maxsize=1)
def _fixed_targets() -> frozenset[str]:
    # What a slip may be read as besides the scene's nouns: the position, size, colour and
    # placement words (not fillers: "pleae" is handled apart, and a filler read for a
    # typo would hide an object's name).
    fixed = set(lexicon.POSITIONS) | set(lexicon.SIZES) | set(lexicon.COLORS)
    fixed |= {w for key in phrases.bank() for w in key if w.isalpha() and len(w) >= 4}
    fixed |= {w for w in lexicon.PLACE_VERBS | lexicon.TAKE_VERBS if w.isalpha()}
    return frozenset(fixed)


def _targets(scene_words: frozenset[str]) -> frozenset[str]:
    return _fixed_targets() | scene_words


def corrected(word: str, scene_words: frozenset[str]) -> str | None:
    """The word a slip means (see the module doc), or None."""
    if len(word) < 4 or not word.isalpha() or not word.isascii():
        return None
    if word in scene_words or word in _reader_words():
        return None
    english = _english()
    if not english or word in english:
        return None
    most = 1 if len(word) <= 5 else 2
    # Another ending of a known word ("leftwards") is a word of its own, not a slip.
    near = {
        t
        for t in _targets(scene_words)
        if len(t) >= 4 and edits(word, t) <= most and not (word.startswith(t) or t.startswith(word))
    }
    if len(near) != 1:
        return None
    return next(iter(near))
