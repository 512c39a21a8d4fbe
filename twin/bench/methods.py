"""The methods a benchmark compares, each a StepPlanner run through ``plan_instruction``.

``random`` and ``geometric`` are the paper's baselines (``twin.baselines``);
``no-reference`` and ``reference`` are the placement planner without and with a retrieved
experience (``twin.reasoning.setup.build_reasoning``), with any LLM backend.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from twin.baselines import GeometricPlanner, RandomPlanner
from twin.errors import ConfigError
from twin.pipeline import Retriever
from twin.plan import StepPlanner
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.setup import build_reasoning
from twin.verification import VERIFIERS as VERIFIER_NAMES
from twin.verification import Verifier, make_verifier

METHODS = ("random", "geometric", "no-reference", "reference")
BASELINES = ("random", "geometric")
# The --verifier names of the planner methods: the verification package's, less "none"
# (a benchmark's unverified run is --no-verify, scored as such); sorted, as listed so far.
VERIFIERS = tuple(sorted(name for name in VERIFIER_NAMES if name != "none"))


@dataclass(frozen=True)
class Method:
    """One benchmarked method: a planner with its parser, retriever and verifier."""

    # Method name (random, geometric, no-reference, reference).
    name: str
    # Proposes placements per clause.
    planner: StepPlanner
    # Splits the instruction into clauses and reads their relations.
    parse: Callable
    # Finds the reference experience (None: no reference).
    retriever: Retriever | None
    # Checks each proposal (the sanity check only when unverified).
    verifier: Verifier
    # Whether the verifier is a real one.
    verified: bool
    # The LLM backend ("offline", "cassette:...", "-" for the baselines).
    backend: str
    # What the verifier is ("twin", "relations", "none").
    verifier_name: str
    # Rules for unseen objects of a restore goal from the LLM (None: offline rules only).
    preference_rules: Callable | None = None


def parse_methods(text: str) -> tuple[str, ...]:
    """``--methods random,geometric,...`` as a tuple; ConfigError on an unknown name."""
    names = tuple(n.strip() for n in text.split(",") if n.strip())
    unknown = [n for n in names if n not in METHODS]
    if unknown or not names:
        raise ConfigError(
            f"unknown method(s) {', '.join(unknown) or '(none)'}; use a comma list of "
            f"{', '.join(METHODS)}"
        )
    return tuple(dict.fromkeys(names))


def build_methods(
    names: Sequence[str],
    *,
    llm: str = "offline",
    seed: int = 0,
    verifier: str = "auto",
    no_verify: bool = False,
    verify_baselines: bool = False,
    record: bool = False,
    experiences_dir: str | None = None,
    retrieval: str = "embedding",
) -> list[Method]:
    """Build the named methods.

    Args:
        names: Method names from METHODS.
        llm: Backend spec of the placement planner ("offline", "cassette:FILE", ...).
        seed: Seed of the random baseline.
        verifier: "auto", "relations" or "twin".
        no_verify: Accept every method's first proposal (score raw output).
        verify_baselines: Verify the baselines too (by default they are scored raw, as in
            the paper).
        record: Record LLM replies into the cassette (see make_llm).
        experiences_dir: The experience memory of the reference method (None: the shipped
            experiences only, so that figures do not depend on what this machine learned).
        retrieval: "embedding" or "llm" retrieval of the reference experience.
    """

    if verifier not in VERIFIERS:
        raise ConfigError(f"unknown verifier '{verifier}'; use one of {', '.join(VERIFIERS)}")
    verifier_name = "twin" if verifier == "auto" else verifier
    real_verifier: Verifier | None = None

    def verifier_for(name: str) -> tuple[Verifier, str, bool]:
        nonlocal real_verifier
        if no_verify or (name in BASELINES and not verify_baselines):
            return make_verifier("none"), "none", False
        if real_verifier is None:
            real_verifier = make_verifier(verifier_name)
        return real_verifier, verifier_name, True

    out = []
    for name in parse_methods(",".join(names)):
        v, vname, verified = verifier_for(name)
        if name in BASELINES:
            planner = RandomPlanner(seed=seed) if name == "random" else GeometricPlanner()
            out.append(Method(name, planner, parse_instruction, None, v, verified, "-", vname))
            continue

        reasoning = build_reasoning(
            llm,
            record=record,
            reference=name == "reference",
            experiences_dir=experiences_dir,
            retrieval=retrieval,
            learned=False,
        )
        if reasoning.retriever is not None and type(reasoning.retriever).__name__ == (
            "EmbeddingRetriever"
        ):
            # Load the sentence encoder and index now, so that the first task's wall time
            # is not the model's load time (embedding retrieval asks no LLM).
            reasoning.retriever.top_k("put the object on the plate", 1)
        out.append(
            Method(
                name,
                reasoning.planner,
                reasoning.parse,
                reasoning.retriever,
                v,
                verified,
                llm,
                vname,
                reasoning.preference_rules,
            )
        )
    return out
