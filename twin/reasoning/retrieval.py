"""Embedding retrieval: the reference experience of a clause, by sentence embedding.

Every experience's instruction is embedded once with the packaged all-MiniLM-L6-v2
(``twin.reasoning.encoder``, NumPy) and cached beside the learned experiences
(``ExperienceStore.index_path``); a query is one embedding and one dot product per row.
"""

from __future__ import annotations

import os

import numpy as np

from twin.reasoning.encoder import DIMENSION, embed, embedding_model
from twin.reasoning.experience import Experience
from twin.reasoning.experience_store import ExperienceStore
from twin.reasoning.instruction import relation_hint

# Which encoder made a cache's rows: a cache of another encoder is recomputed.
_ENCODER_KEY = "all-MiniLM-L6-v2/mean/unit"


class EmbeddingIndex:
    """Normalised embeddings and a dot-product top-k search (argpartition, no full sort)."""

    def __init__(self, matrix: np.ndarray) -> None:
        self.matrix = np.ascontiguousarray(matrix, dtype=np.float32)

    def __len__(self) -> int:
        return int(self.matrix.shape[0])

    def scores(self, query: np.ndarray) -> np.ndarray:
        """The cosine score of every row for a unit query."""
        # einsum runs one thread: a multi-threaded BLAS matvec is 10x slower on a busy CPU.
        return np.einsum("ij,j->i", self.matrix, np.asarray(query, np.float32).reshape(-1))

    def search(self, query: np.ndarray, k: int) -> list[tuple[int, float]]:
        """Rows and cosine scores of the k best matches of a unit query, best first."""
        n = len(self)
        if n == 0 or k <= 0:
            return []
        scores = self.scores(query)
        k = min(k, n)
        rows = np.argpartition(-scores, k - 1)[:k] if k < n else np.arange(n)
        rows = rows[np.argsort(-scores[rows], kind="stable")]
        return [(int(r), float(scores[r])) for r in rows]


def best_row(scores: np.ndarray, relations: np.ndarray, wanted: str | None) -> int:
    """The best-scoring row whose relation is ``wanted``; the best row when none is.

    The preference looks at every row, not at a window of the nearest: however many
    experiences of other relations crowd the neighbourhood, one of the named relation wins.
    """
    if wanted is not None:
        match = np.flatnonzero(relations == wanted)
        if match.size:
            return int(match[np.argmax(scores[match])])
    return int(np.argmax(scores))


class EmbeddingRetriever:
    """The reference experience of a clause: nearest instruction by sentence embedding.

    The experiences' embeddings are cached in ``store.index_path`` (rows keyed by their
    instruction text); the store may grow (new rows are embedded on the next query).
    """

    # Name for reports.
    name = "embedding"

    def __init__(self, store: ExperienceStore, *, cache: bool = True, rerank: bool = True) -> None:
        self.store = store
        self.cache = cache
        # Prefer an experience of the relation the text names (see ``best_row``).
        self.rerank = rerank
        # Load the encoder now: a missing package is said at once, not at the first query.
        embedding_model()
        # A retriever that asks no language model.
        self.llm_calls = 0
        self._texts: list[str] = []
        self._relations = np.zeros(0, dtype=object)
        self._index = EmbeddingIndex(np.zeros((0, DIMENSION), np.float32))

    def _ensure_index(self) -> None:
        texts = [e.instruction for e in self.store.experiences]
        if texts != self._texts:
            known = dict(zip(self._texts, self._index.matrix, strict=True))
            if len(known) < len(set(texts)):
                known.update(self._load_cached())
            missing = list(dict.fromkeys(t for t in texts if t not in known))
            if missing:
                known.update(zip(missing, embed(missing), strict=True))
                self._save_cached(known)
            matrix = np.stack([known[t] for t in texts]) if texts else self._index.matrix[:0]
            self._texts = texts
            self._index = EmbeddingIndex(matrix)
        self._relations = np.array([e.relation.name for e in self.store.experiences], object)

    def _load_cached(self) -> dict[str, np.ndarray]:
        path = self.store.index_path
        if not self.cache or not path.exists():
            return {}
        try:
            with np.load(path, allow_pickle=False) as data:
                if str(data["encoder"]) != _ENCODER_KEY:
                    return {}
                texts, matrix = [str(t) for t in data["texts"]], data["matrix"]
                if matrix.shape != (len(texts), DIMENSION):
                    return {}
                return dict(zip(texts, matrix.astype(np.float32), strict=True))
        except (OSError, KeyError, ValueError):
            return {}

    def _save_cached(self, rows: dict[str, np.ndarray]) -> None:
        if not self.cache or not rows:
            return
        path = self.store.index_path
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(f".index.{os.getpid()}.tmp.npz")
            np.savez(
                tmp,
                encoder=np.array(_ENCODER_KEY),
                texts=np.array(list(rows)),
                matrix=np.stack(list(rows.values())).astype(np.float32),
            )
            os.replace(tmp, path)
        except OSError:
            pass  # a read-only folder: the index is simply recomputed next time

    def top_k(self, text: str, k: int = 5) -> list[tuple[Experience, float]]:
        """The k experiences whose instructions are nearest to ``text``, with cosine scores."""
        self._ensure_index()
        if not self._texts:
            return []
        hits = self._index.search(embed([text])[0], k)
        return [(self.store.experiences[r], s) for r, s in hits]

    def retrieve(self, text: str) -> Experience | None:
        """The best experience for ``text``; None for an empty store.

        Sentence embeddings weigh the nouns more than the spatial words ("the apple by the
        bowl" lands near "the apple in the bowl"), so the nearest experience of the
        relation the text's placement phrase names wins, however far down it ranks; the
        nearest overall when the text names none or the memory holds none of it.
        """
        self._ensure_index()
        if not self._texts:
            return None
        scores = self._index.scores(embed([text])[0])
        wanted = relation_hint(text) if self.rerank else None
        return self.store.experiences[best_row(scores, self._relations, wanted)]
