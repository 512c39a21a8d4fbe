"""The plan result of docs/spec.md, as typed values and as JSON."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from twin.plan import Finding, Move, MovedAside
from twin.relations import Relation
from twin.scene import Scene

STATUSES = ("ok", "refused", "failed")


@dataclass(frozen=True)
class CheckOutcome:
    """One verification check of one step."""

    # Which check: "sanity", "instruction", "validity", "geometry", "reachability", ...
    name: str
    # Whether it passed.
    ok: bool
    # What was found, in words.
    detail: str
    # What a failed check found, as data (None: passed, or nothing more to say).
    finding: Finding | None = None

    def to_json(self) -> dict[str, Any]:
        return {"check": self.name, "ok": self.ok, "detail": self.detail}


@dataclass(frozen=True)
class Rejection:
    """A proposal round that failed verification (and so went back to the planner)."""

    # Round number, 1-based.
    round: int
    # The moves that were proposed.
    moves: tuple[Move, ...]
    # The checks that failed.
    failed: tuple[CheckOutcome, ...]

    def to_json(self) -> dict[str, Any]:
        return {
            "round": self.round,
            "moves": [m.to_json() for m in self.moves],
            "failed": [c.to_json() for c in self.failed],
        }


@dataclass(frozen=True)
class StepResult:
    """One clause of the instruction, planned (and verified when the plan is ok)."""

    # The clause's text.
    instruction: str
    # The objects it moves.
    moves: tuple[Move, ...]
    # The whole scene after the step.
    state: Scene
    # The relations the step was checked against.
    relations: tuple[Relation, ...] = ()
    # The verification checks of the accepted (or last) proposal.
    checks: tuple[CheckOutcome, ...] = ()
    # Proposal rounds used (1 = accepted at once).
    rounds: int = 1
    # Id of the experience used as the template.
    reference: str | None = None
    # Earlier rounds of this step that failed verification, oldest first.
    repairs: tuple[Rejection, ...] = ()
    # Bystanders moved aside before ``moves``, in order, to make room for them.
    moved_aside: tuple[MovedAside, ...] = ()
    # The relations the planner itself claimed (an LLM's reading; the offline planner's
    # equal the parser's), and why the offline parser could not read the clause, if so.
    claimed: tuple[Relation, ...] = ()
    parse_error: str | None = None
    # Words the offline reader read past or read as another ("bananna (read as banana)").
    read_past: tuple[str, ...] = ()
    # What the words allowed to move aside (ParsedClause.may_move_aside / may_move_any).
    may_move_aside: tuple[str, ...] = ()
    may_move_any: bool = False

    @property
    def executed_moves(self) -> tuple[Move, ...]:
        """Every pick-and-place of the step in execution order: moved-aside ones first."""
        return (*self.moved_aside, *self.moves)

    def to_json(self) -> dict[str, Any]:
        return {
            "instruction": self.instruction,
            "moves": [m.to_json() for m in self.moves],
            "moved_aside": [a.to_json() for a in self.moved_aside],
            "state": self.state.to_state(),
            "relations": [r.to_list() for r in self.relations],
            "checks": [c.to_json() for c in self.checks],
            "rounds": self.rounds,
            "reference": self.reference,
            "repairs": [r.to_json() for r in self.repairs],
        }


@dataclass(frozen=True)
class PlanResult:
    """A whole instruction's plan: status ok / refused / failed, and a step per clause."""

    instruction: str
    status: str
    reason: str | None
    steps: tuple[StepResult, ...] = ()
    # The planner that produced it ("offline", "anthropic:...", "random", ...).
    method: str = ""
    # Language-model requests made (retries included).
    llm_calls: int = 0
    # Wall time of planning and verification, seconds.
    planning_s: float = 0.0
    # The scene the plan starts from.
    initial: Scene | None = None
    # Extra sections (e.g. "executed") merged into the JSON.
    extra: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, got {self.status!r}")

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def final_state(self) -> Scene | None:
        return self.steps[-1].state if self.steps else self.initial

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "instruction": self.instruction,
            "status": self.status,
            "reason": self.reason,
            "steps": [s.to_json() for s in self.steps],
            "method": self.method,
            "llm_calls": self.llm_calls,
            "planning_s": round(self.planning_s, 4),
        }
        out.update(self.extra)
        return out


def refused(instruction: str, reason: str, **kw: Any) -> PlanResult:
    """A plan that moves nothing because the instruction cannot be carried out."""
    return PlanResult(instruction=instruction, status="refused", reason=reason, **kw)


def failed(instruction: str, reason: str, **kw: Any) -> PlanResult:
    """A plan that moves nothing because something broke (a backend, a file)."""
    return PlanResult(instruction=instruction, status="failed", reason=reason, **kw)
