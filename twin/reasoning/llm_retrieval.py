"""The paper's retrieval: the LLM scores each stored instruction's similarity, 0..100.

``LLMScoreRetriever`` asks prompt 2 once per stored experience (the paper's form) or, with
``batched=True``, once for all of them; the reference is the best-scoring experience.
"""

from __future__ import annotations

from typing import Any

from twin.llm.base import LLM
from twin.llm.structured import complete_json
from twin.reasoning.prompts import batched_similarity_prompt, similarity_prompt


class LLMScoreRetriever:
    """Retrieval by LLM similarity scores (implements the pipeline's Retriever).

    Args:
        store: Anything with ``.experiences``, a sequence of objects with ``.id`` and
            ``.instruction`` (an ``ExperienceStore``).
        llm: The backend.
        batched: One request for all experiences instead of one per experience.
        min_score: Below this best score there is no reference (None is returned).
        max_json_attempts: Requests per score until the reply is valid.
    """

    def __init__(
        self,
        store: Any,
        llm: LLM,
        *,
        batched: bool = False,
        min_score: float = 0.0,
        max_json_attempts: int = 3,
    ) -> None:
        self.store = store
        self.llm = llm
        self.batched = batched
        self.min_score = min_score
        self.max_json_attempts = max_json_attempts
        self._own_calls = 0

    @property
    def llm_calls(self) -> int:
        """Requests this retriever made."""
        return self._own_calls

    def _ask(self, prompt) -> dict:
        before = self.llm.calls
        try:
            return complete_json(
                self.llm,
                system=prompt.system,
                messages=list(prompt.messages),
                schema=prompt.schema,
                max_attempts=self.max_json_attempts,
            )
        finally:
            self._own_calls += self.llm.calls - before

    def scores(self, text: str) -> list[tuple[Any, float]]:
        """Every experience with its score, best first (ties keep the store's order)."""
        experiences = list(self.store.experiences)
        if not experiences:
            return []
        if self.batched:
            prompt = batched_similarity_prompt(text, [e.instruction for e in experiences])
            values = [float(s) for s in self._ask(prompt)["scores"]]
        else:
            values = [
                float(self._ask(similarity_prompt(text, e.instruction))["score"])
                for e in experiences
            ]
        ranked = sorted(zip(experiences, values, strict=True), key=lambda p: -p[1])
        return ranked

    def top_k(self, text: str, k: int) -> list[tuple[Any, float]]:
        """The k best experiences with their scores."""
        return self.scores(text)[: max(0, k)]

    def retrieve(self, text: str) -> Any | None:
        """The most similar experience, or None (empty store, or best below min_score)."""
        ranked = self.scores(text)
        if not ranked or ranked[0][1] < self.min_score:
            return None
        return ranked[0][0]
