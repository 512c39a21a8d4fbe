"""Experience memory: past arrangements that succeeded, where they live, and retrieval.

The memory is three modules, re-exported here:

- ``twin.reasoning.experience``: the schema (``Experience``, its YAML form, deduplication);
- ``twin.reasoning.experience_store``: the shipped (read-only) and learned folders, loading,
  saving, forgetting and recording a verified plan's steps;
- ``twin.reasoning.retrieval``: the sentence-embedding index and the retriever.
"""

from twin.reasoning.encoder import embed, embedding_model
from twin.reasoning.experience import (
    SOURCES,
    Experience,
    experience_from_dict,
    roles_for,
    same_experience,
    sentence_for,
)
from twin.reasoning.experience_store import (
    LEARNED,
    SHIPPED,
    ExperienceStore,
    experience_from_step,
    learned_experiences_dir,
    load_experiences,
    open_memory,
    record_success,
    shipped_experiences_dir,
    user_data_dir,
)
from twin.reasoning.retrieval import EmbeddingIndex, EmbeddingRetriever, best_row

__all__ = [
    "LEARNED",
    "SHIPPED",
    "SOURCES",
    "EmbeddingIndex",
    "EmbeddingRetriever",
    "Experience",
    "ExperienceStore",
    "best_row",
    "embed",
    "embedding_model",
    "experience_from_dict",
    "experience_from_step",
    "learned_experiences_dir",
    "load_experiences",
    "open_memory",
    "record_success",
    "roles_for",
    "same_experience",
    "sentence_for",
    "shipped_experiences_dir",
    "user_data_dir",
]
