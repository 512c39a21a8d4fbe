"""Fuzzing verification with an adversarial language model: running cases, judging plans.

Cases come from ``twin.testing.fuzz_cases``, the model's answers from ``twin.testing.adversary``,
asked in process (``ScriptedLLM``) or over HTTP by the real ``ollama`` client against a
loopback fake server (``OllamaAdversary``). ``judge`` checks an ``ok`` plan independently
of the pipeline's own checks, against the relations the case was generated from (not the
parser's reading) and SPEC validity.
"""

from __future__ import annotations

import random
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field

from twin.llm.factory import make_llm
from twin.pipeline import plan_instruction
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.llm_planner import LLMPlanner
from twin.relations import check, validity_violations
from twin.result import PlanResult
from twin.scene import overlaps
from twin.testing.adversary import Adversary
from twin.testing.fuzz_cases import (  # noqa: F401 - the fuzzing API in one place
    BAD_KINDS,
    KINDS,
    FuzzCase,
    FuzzStep,
    make_cases,
    random_scene,
    sample_placement,
)
from twin.testing.llm_servers import FakeOllama


@dataclass(frozen=True)
class Verdict:
    """How one case ended."""

    # "ok", "ok_invalid" (an ok plan that breaks validity or the instruction), "refused",
    # "failed".
    outcome: str
    # Whether some step of an ok plan needed more than one round.
    repaired: bool
    # Why an ok plan is invalid, or the plan's reason.
    detail: str


def judge(case: FuzzCase, result: PlanResult) -> Verdict:
    """Check a plan against the case's own relations and SPEC validity, step by step."""
    if result.status != "ok":
        return Verdict(result.status, False, result.reason or "")
    if len(result.steps) != len(case.steps):
        return Verdict(
            "ok_invalid", False, f"{len(result.steps)} steps for {len(case.steps)} clauses"
        )
    before = case.scene
    for want, got in zip(case.steps, result.steps, strict=True):
        rc = check(got.state, want.relation)
        if not rc.ok:
            return Verdict("ok_invalid", False, f"{want.relation}: {rc.detail}")
        problems = validity_violations(before, got.state, concerned=want.moved)
        if problems:
            return Verdict("ok_invalid", False, "; ".join(problems))
        for o in got.state.objects:
            for p in got.state.objects:
                if o.id < p.id and o.on != p.id and p.on != o.id and overlaps(o, p):
                    return Verdict("ok_invalid", False, f"{o.id} overlaps {p.id}")
        before = got.state
    repaired = any(s.rounds > 1 for s in result.steps)
    return Verdict("ok", repaired, "")


class ScriptedLLM:
    """An in-process LLM whose replies come from a function (no HTTP)."""

    def __init__(self, answer, *, name: str = "fuzz:scripted"):
        self.name = name
        self.calls = 0
        self._answer = answer

    def complete(self, *, system, messages, schema=None) -> str:
        self.calls += 1
        return self._answer(system=system, messages=[m.to_dict() for m in messages], schema=schema)


@dataclass
class FuzzReport:
    """Counts over all cases, and the reply kinds sent and accepted."""

    cases: int = 0
    ok: int = 0
    ok_invalid: int = 0
    repaired: int = 0
    refused: int = 0
    failed: int = 0
    # Correct replies rejected by verification (false alarms) and steps with none possible.
    correct_rejected: int = 0
    infeasible: int = 0
    sent: Counter = field(default_factory=Counter)
    accepted: Counter = field(default_factory=Counter)
    # (instruction, why) of every ok plan that is not valid: must stay empty.
    invalid: list[tuple[str, str]] = field(default_factory=list)
    # (instruction, failed checks) of every correct reply that verification rejected.
    false_alarms: list[tuple[str, str]] = field(default_factory=list)
    # The first failed check of each of them.
    false_alarm_checks: Counter = field(default_factory=Counter)
    # (instruction, reason) of the failed plans.
    failures: list[tuple[str, str]] = field(default_factory=list)

    def add(self, case: FuzzCase, adversary: Adversary, result: PlanResult) -> Verdict:
        verdict = judge(case, result)
        self.cases += 1
        self.sent.update(adversary.sent)
        self.infeasible += adversary.infeasible
        for step, failed in _rejections(result):
            kinds = adversary.rounds[step] if step < len(adversary.rounds) else []
            for round_no, checks in failed:
                if round_no <= len(kinds) and kinds[round_no - 1] == "correct":
                    self.correct_rejected += 1
                    self.false_alarms.append((case.instruction, checks))
                    self.false_alarm_checks[checks.split(":", 1)[0]] += 1
        if verdict.outcome == "ok":
            self.ok += 1
            self.repaired += verdict.repaired
            self.accepted.update(adversary.last_kind)
        elif verdict.outcome == "ok_invalid":
            self.ok_invalid += 1
            self.accepted.update(adversary.last_kind)
            self.invalid.append((case.instruction, verdict.detail))
        elif verdict.outcome == "refused":
            self.refused += 1
        else:
            self.failed += 1
            self.failures.append((case.instruction, verdict.detail))
        return verdict

    def table(self) -> str:
        """The figures as a text table."""
        rows = [
            ("cases", self.cases),
            ("ok", self.ok),
            ("ok-but-invalid (must be 0)", self.ok_invalid),
            ("repaired (ok after a rejected round)", self.repaired),
            ("refused", self.refused),
            ("failed", self.failed),
            ("correct replies rejected (false alarms)", self.correct_rejected),
            *(
                (f"  ... first failed check: {k}", v)
                for k, v in sorted(self.false_alarm_checks.items())
            ),
            ("replies with no correct placement possible", self.infeasible),
        ]
        lines = [f"{k:<40} {v:>6}" for k, v in rows]
        lines.append("")
        lines.append(f"{'reply kind':<22} {'sent':>6} {'in an ok plan':>14}")
        for kind in KINDS:
            lines.append(f"{kind:<22} {self.sent[kind]:>6} {self.accepted[kind]:>14}")
        return "\n".join(lines)


def _rejections(result: PlanResult):
    """(step index, [(round, failed checks in words)]) of every rejected round of a plan."""
    out = []
    for i, step in enumerate(result.steps):
        rounds = [
            (r.round, "; ".join(f"{c.name}: {c.detail}" for c in r.failed)) for r in step.repairs
        ]
        out.append((i, rounds))
    rejected = result.extra.get("rejected")
    if rejected:
        rounds = [
            (r["round"], "; ".join(f"{c['check']}: {c['detail']}" for c in r["failed"]))
            for r in rejected["rounds"]
        ]
        out.append((rejected["step"] - 1, rounds))
    return out


def run_case(case: FuzzCase, *, llm_for, verifier, seed: int = 0, max_rounds: int = 3):
    """Plan one case with LLMPlanner over the adversary; (adversary, plan result)."""

    adversary = Adversary(case, random.Random(seed))
    planner = LLMPlanner(llm_for(adversary))
    result = plan_instruction(
        case.scene,
        case.instruction,
        planner=planner,
        parse=parse_instruction,
        verifier=verifier,
        max_rounds=max_rounds,
    )
    return adversary, result


def run_cases(cases: Sequence[FuzzCase], *, llm_for, verifier, seed: int = 0) -> FuzzReport:
    """Every case through the pipeline; the report of how they ended.

    Args:
        cases: From ``make_cases``.
        llm_for: Adversary -> the LLM backend that asks it (in process, or over HTTP).
        verifier: The pipeline's verifier (TwinVerifier).
        seed: Seed of the adversary's choices.
    """
    report = FuzzReport()
    for i, case in enumerate(cases):
        adversary, result = run_case(
            case, llm_for=llm_for, verifier=verifier, seed=seed * 100_003 + i
        )
        report.add(case, adversary, result)
    return report


class OllamaAdversary:
    """The adversary behind a loopback fake Ollama server, asked by the real ``ollama`` client.

    Use as a context manager; ``llm_for(adversary)`` makes the adversary the one the server
    answers with and returns ``make_llm("ollama:fake")`` pointed at the server (through
    ``OLLAMA_HOST``, as a user would).
    """

    def __init__(self, *, model: str = "fake") -> None:
        self.model = model
        self._adversary: Adversary | None = None
        self._server = None
        self._old_host: str | None = None

    def _reply(self, body: dict) -> str:
        messages = list(body.get("messages") or [])
        system = None
        if messages and messages[0].get("role") == "system":
            system = messages.pop(0).get("content")
        return self._adversary.answer(system=system, messages=messages, schema=body.get("format"))

    def __enter__(self) -> OllamaAdversary:
        import os

        self._server = FakeOllama(reply=self._reply).__enter__()
        self._old_host = os.environ.get("OLLAMA_HOST")
        os.environ["OLLAMA_HOST"] = self._server.url
        return self

    def __exit__(self, *exc) -> None:
        import os

        if self._old_host is None:
            os.environ.pop("OLLAMA_HOST", None)
        else:
            os.environ["OLLAMA_HOST"] = self._old_host
        self._server.__exit__(*exc)

    @property
    def requests(self) -> list[dict]:
        """Every request body the fake server received."""
        return list(self._server.requests)

    @property
    def errors(self) -> list:
        """Exceptions the adversary raised inside the server (must stay empty)."""
        return list(self._server.errors)

    def llm_for(self, adversary: Adversary):

        self._adversary = adversary
        return make_llm(f"ollama:{self.model}")
