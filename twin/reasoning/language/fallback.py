"""The sentence-embedding fallback: words the lexicon lacks, matched by meaning.

Used only where the curated words found nothing: a noun that is no label, id, synonym or
category ("the mobile handset"), a scene label the taxonomy does not know (is a "kiwi" a
fruit?), a placement phrase that is not in the bank ("wedged up against"). A match is
accepted only when its cosine similarity clears a threshold AND beats the best
alternative by a margin; otherwise the reader refuses and says which words it did not
understand. The model is the packaged all-MiniLM-L6-v2 that experience retrieval uses;
without it, every fallback answers None (a refusal), never a guess.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from twin.reasoning.encoder import embed
from twin.reasoning.language import phrases
from twin.relations import RELATIONS

# Thresholds (cosine similarity), chosen on the dev part of benchmarks/language only.
NOUN_MIN = 0.72
NOUN_MARGIN = 0.10
CATEGORY_MIN = 0.50
CATEGORY_MARGIN = 0.10
RELATION_MIN = 0.80
RELATION_MARGIN = 0.08


_CACHE: dict[str, np.ndarray] = {}


def _vectors(texts: list[str]) -> list[np.ndarray] | None:
    """Embeddings of texts (one batched call for those not seen before), or None."""
    missing = [t for t in dict.fromkeys(texts) if t not in _CACHE]
    if missing:
        try:
            rows = embed(missing)
        except Exception:  # no model files, no package: no fallback, a refusal instead
            return None
        for t, v in zip(missing, rows, strict=True):
            _CACHE[t] = np.asarray(v, dtype=np.float32)
    return [_CACHE[t] for t in texts]


def _best(query: str, options: list[str]) -> tuple[int, float, float] | None:
    """Index of the option most similar to query, its similarity and its margin."""
    vs = _vectors([query, *options]) if options else None
    if vs is None:
        return None
    q = vs[0]
    sims = [float(np.dot(q, v)) for v in vs[1:]]
    order = np.argsort(sims)[::-1]
    best = float(sims[order[0]])
    second = float(sims[order[1]]) if len(order) > 1 else 0.0
    return int(order[0]), best, best - second


def similar_label(noun: str, labels: list[str]) -> str | None:
    """The scene label a noun means, when the model is sure enough (else None)."""
    found = _best(noun, labels)
    if found is None:
        return None
    i, sim, margin = found
    return labels[i] if sim >= NOUN_MIN and margin >= NOUN_MARGIN else None


def _category_scores(label: str, taxonomy: dict[str, frozenset[str]]) -> list[float] | None:
    """Per taxonomy key (in order), the mean similarity of the label to its three most
    similar members (prototypes), which the small model judges far better than the bare
    word; None without the model."""
    members = [sorted(n.replace("_", " ") for n in taxonomy[k]) for k in taxonomy]
    vs = _vectors([label, *(m for ms in members for m in ms)])
    if vs is None:
        return None
    q, rest = vs[0], vs[1:]
    scores, at = [], 0
    for ms in members:
        sims = sorted((float(np.dot(q, v)) for v in rest[at : at + len(ms)]), reverse=True)
        scores.append(float(np.mean(sims[:3])))
        at += len(ms)
    return scores


def category_of(label: str, taxonomy: dict[str, frozenset[str]]) -> tuple[str | None, bool]:
    """(the nearest taxonomy category of a label the taxonomy lacks, whether the model is
    sure enough); (None, False) without the model."""
    keys = list(taxonomy)
    scores = _category_scores(label, taxonomy)
    if scores is None:
        return None, False
    order = np.argsort(scores)[::-1]
    best, second = scores[order[0]], scores[order[1]]
    ok = best >= CATEGORY_MIN and best - second >= CATEGORY_MARGIN
    # Below the threshold it is no member of any; above it without the margin, unsure.
    return (keys[order[0]] if best >= CATEGORY_MIN else None), ok


def maybe_in_category(label: str, key: str, taxonomy: dict[str, frozenset[str]]) -> bool:
    """Whether a label the taxonomy lacks may belong to category ``key`` as well as to its
    nearest one (categories overlap: a craft knife is sharp and a tool): its score for
    ``key`` clears the threshold and is within the margin of its best. Such an object
    makes a reading of the category ask, never leaves it out."""
    scores = _category_scores(label, taxonomy)
    if scores is None:
        return False
    mine = scores[list(taxonomy).index(key)]
    return mine >= CATEGORY_MIN and mine >= max(scores) - CATEGORY_MARGIN


@lru_cache(maxsize=1)
def _relation_options() -> tuple[tuple[str, str], ...]:
    return tuple((kind, text) for kind in RELATIONS for text in phrases.phrases_of(kind)[:12])


def nearest_relation(words: str) -> tuple[str | None, str]:
    """(relation, phrase): the relation an unknown placement phrase means, or None, and
    the nearest phrase of the bank (for a "did you mean" suggestion either way)."""
    options = _relation_options()
    texts = [t for _, t in options]
    vs = _vectors([words, *texts])
    if vs is None:
        import difflib

        near = difflib.get_close_matches(words, texts, n=1, cutoff=0.0)
        return None, near[0] if near else RELATIONS["beside"].said
    sims = np.array([float(np.dot(vs[0], v)) for v in vs[1:]])
    order = np.argsort(sims)[::-1]
    best_kind, best_text = options[order[0]]
    other = next((sims[j] for j in order[1:] if options[j][0] != best_kind), 0.0)
    ok = sims[order[0]] >= RELATION_MIN and sims[order[0]] - other >= RELATION_MARGIN
    return (best_kind if ok else None), best_text
