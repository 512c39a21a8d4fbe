"""The one protocol every check of a proposed step follows."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from twin.plan import ParsedClause, StepProposal
from twin.result import CheckOutcome
from twin.scene import Scene


class Verifier(Protocol):
    """Checks one proposed step; every outcome must pass for the step to be accepted.

    ``before`` is the scene the step starts from, ``after`` the scene with the proposal's
    placements applied (placements of unknown objects left out: the sanity check refuses
    them), ``parsed`` the parser's reading of the clause.
    """

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]: ...


def passed(checks: Sequence[CheckOutcome]) -> bool:
    """Whether every check passed."""
    return all(c.ok for c in checks)


class AcceptFirstVerifier:
    """Verification off: every proposal passes, so the first one is the plan (scored raw)."""

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]:
        return (CheckOutcome("unverified", True, "verification off: first proposal accepted"),)
