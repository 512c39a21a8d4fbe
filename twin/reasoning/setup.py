"""The reasoning stage, assembled: planner, retriever and parser for a method spec."""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass

from twin.errors import ConfigError
from twin.llm.factory import make_llm
from twin.plan import ParsedInstruction, StepPlanner
from twin.reasoning.experience_store import ExperienceStore, open_memory
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.llm_planner import LLMPlanner, with_involved_objects
from twin.reasoning.llm_retrieval import LLMScoreRetriever
from twin.reasoning.offline import OfflinePlanner
from twin.reasoning.preferences.rules import llm_rule_source
from twin.reasoning.retrieval import EmbeddingRetriever
from twin.scene import Scene

RETRIEVALS = ("embedding", "llm", "llm-batched")


@dataclass(frozen=True)
class Reasoning:
    """What `twin plan` hands to ``plan_instruction``."""

    # Proposes each clause's placements.
    planner: StepPlanner
    # Finds the reference experience (None: the no-reference ablation).
    retriever: object | None
    # Instruction -> clauses of relations.
    parse: Callable[[str, Scene], ParsedInstruction]
    # The language model behind planner and retriever (None offline).
    llm: object | None
    # The experience memory (also where successes are recorded).
    store: ExperienceStore | None = None
    # Rules for objects the remembered arrangements have not seen, from the language model
    # (TidyBot's summarisation; None offline: the taxonomy and embedding rules alone).
    preference_rules: Callable | None = None


def build_reasoning(
    llm: str = "offline",
    *,
    record: bool = False,
    reference: bool = True,
    experiences_dir: str | os.PathLike | None = None,
    retrieval: str = "embedding",
    learned: bool = True,
) -> Reasoning:
    """The planner, retriever and parser of a method.

    Args:
        llm: "offline" (template transfer, no model) or an LLM spec for
            ``twin.llm.factory.make_llm`` ("anthropic:MODEL", "ollama:MODEL", "cassette:FILE").
        record: Let a cassette record the live backend's answers.
        reference: Retrieve a past experience as the template (False: the no-reference ablation).
        experiences_dir: One experience folder that replaces the memory (None: the shipped
            ``experiences/`` and the ones learned on this machine); it must exist.
        retrieval: "embedding" (sentence embeddings), "llm" (one LLM score per experience) or
            "llm-batched" (one LLM request for all).
        learned: With the default memory, also search the learned experiences.

    Raises:
        ConfigError: an unknown spec or retrieval, or LLM retrieval without an LLM.
    """
    if retrieval not in RETRIEVALS:
        raise ConfigError(f"unknown retrieval {retrieval!r}; use one of {', '.join(RETRIEVALS)}")
    spec = (llm or "offline").strip()
    store = open_memory(experiences_dir, learned=learned)
    if spec == "offline":
        if reference and retrieval != "embedding":
            raise ConfigError(
                f"retrieval {retrieval!r} asks a language model: give --llm SPEC, "
                "or use --retrieval embedding"
            )
        if record:
            raise ConfigError("--record needs a cassette LLM (--llm cassette:FILE=anthropic:MODEL)")
        retriever = None
        if reference:
            retriever = EmbeddingRetriever(store)
        return Reasoning(
            planner=OfflinePlanner(),
            retriever=retriever,
            parse=parse_instruction,
            llm=None,
            store=store,
        )

    model = make_llm(spec, record=record)  # ConfigError listing the valid forms if malformed
    planner = LLMPlanner(model)
    parse = with_involved_objects(parse_instruction, planner)
    retriever = None
    if reference:
        if retrieval == "embedding":
            retriever = EmbeddingRetriever(store)
        else:
            retriever = LLMScoreRetriever(store, model, batched=retrieval == "llm-batched")
    return Reasoning(
        planner=planner,
        retriever=retriever,
        parse=parse,
        llm=model,
        store=store,
        preference_rules=llm_rule_source(model),
    )
