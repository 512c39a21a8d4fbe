"""Scoring a plan result against a task (docs/spec.md, "Task file").

A task is *satisfied* when the plan is ``ok``, every step's state is valid relative to the
state before it (the objects that step moves may move, nothing else), and every step meets
its ``expect`` entry. An ``ok`` plan that fails this is a *wrong execution*; refused and
failed plans are counted apart.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from twin.bench.tasks import Expectation, Task
from twin.relations import check, resolve, validity_violations
from twin.result import PlanResult
from twin.scene import Scene

OUTCOMES = ("satisfied", "wrong", "refused", "failed")


@dataclass(frozen=True)
class StepScore:
    """How one step of a plan met its expectation."""

    # The step's clause.
    instruction: str
    # SPEC validity problems of the step's state (empty: valid).
    violations: tuple[str, ...]
    # Whether one alternative of the expect entry holds.
    met: bool
    # Index of the first alternative that holds, or None.
    alternative: int | None
    # Why the expectation fails (the first failing relation of each alternative), or what holds.
    detail: str

    @property
    def ok(self) -> bool:
        return self.met and not self.violations

    def to_json(self) -> dict[str, Any]:
        return {
            "instruction": self.instruction,
            "valid": not self.violations,
            "violations": list(self.violations),
            "met": self.met,
            "alternative": self.alternative,
            "detail": self.detail,
        }


@dataclass(frozen=True)
class TaskScore:
    """The score of one plan result on one task."""

    # satisfied | wrong | refused | failed.
    outcome: str
    # One per expected step (those the plan lacks are scored unmet).
    steps: tuple[StepScore, ...]
    # Why it is not satisfied, in words (None when satisfied).
    reason: str | None

    @property
    def satisfied(self) -> bool:
        return self.outcome == "satisfied"

    def to_json(self) -> dict[str, Any]:
        return {
            "outcome": self.outcome,
            "satisfied": self.satisfied,
            "reason": self.reason,
            "steps": [s.to_json() for s in self.steps],
        }


def meets(state: Scene, expectation: Expectation) -> tuple[bool, int | None, str]:
    """Whether a state meets an expect entry: (met, alternative index, detail)."""
    failures = []
    for i, alt in enumerate(expectation.alternatives):
        results = [check(state, r) for r in alt]
        bad = [c for c in results if not c.ok]
        if not bad:
            return True, i, "; ".join(str(r) for r in alt) + " hold"
        failures.append(bad[0].detail)
    if len(failures) == 1:
        return False, None, failures[0]
    return False, None, " | ".join(f"alternative {i}: {f}" for i, f in enumerate(failures))


def score_states(
    task: Task,
    states: Sequence[Scene],
    *,
    moved: Sequence[Sequence[str]],
    clauses: Sequence[str] | None = None,
) -> tuple[StepScore, ...]:
    """Score a sequence of step states (after each step) of a task.

    Args:
        task: The task (its scene is the state before the first step).
        states: The whole scene after each step.
        moved: Per step, the ids it moved (the objects it concerns).
        clauses: Per step, its text (for the report).
    """
    scores = []
    before = task.scene
    for i, expectation in enumerate(task.expect):
        if i >= len(states):
            scores.append(
                StepScore(
                    instruction="",
                    violations=(),
                    met=False,
                    alternative=None,
                    detail=f"the plan has {len(states)} step(s); the task expects {len(task.expect)}",
                )
            )
            continue
        state = states[i]
        violations = tuple(validity_violations(before, state, concerned=moved[i]))
        met, alt, detail = meets(state, expectation)
        text = clauses[i] if clauses is not None and i < len(clauses) else ""
        scores.append(StepScore(text, violations, met, alt, detail))
        before = state
    return tuple(scores)


def score_plan(task: Task, result: PlanResult, *, final_state: Scene | None = None) -> TaskScore:
    """Score a plan result on a task.

    Args:
        task: The task.
        result: The method's plan result.
        final_state: The state read back after executing the plan (``--execute sim``); it
            replaces the last step's planned state, and must be valid relative to the task's
            scene with every moved object concerned.
    """
    if getattr(task, "expect_refusal", False):
        # The correct result is a refusal with a reason; an ok plan is a wrong execution.
        if result.status == "refused" and result.reason:
            return TaskScore("satisfied", (), None)
        if result.status == "ok":
            return TaskScore("wrong", (), "the task must be refused, but the plan is ok")
        return TaskScore(result.status, (), result.reason or result.status)
    if result.status != "ok":
        return TaskScore(result.status, (), result.reason or result.status)
    states = [s.state for s in result.steps]
    # A bystander moved aside counts as concerned only where the task allows it (may_move);
    # any other one then fails validity's "keep their pose": a wrong execution.
    allowed = set(getattr(task, "may_move", ()))
    moved = [
        [m.id for m in s.moves] + [a.id for a in getattr(s, "moved_aside", ()) if a.id in allowed]
        for s in result.steps
    ]
    clauses = [s.instruction for s in result.steps]
    steps = list(score_states(task, states, moved=moved, clauses=clauses))
    if final_state is not None and steps and len(states) == len(task.expect):
        # The executed end state: validity against the start (anything any step moved may
        # have moved, the allowed moved-aside bystanders included), and the last expectation.
        every_moved = sorted({i for m in moved for i in m})
        violations = tuple(validity_violations(task.scene, final_state, concerned=every_moved))
        met, alt, detail = meets(final_state, task.expect[-1])
        steps[-1] = StepScore(steps[-1].instruction, violations, met, alt, "executed: " + detail)
    stray = _unconcerned_moves(task, result)
    if stray and not [s for s in steps if not s.ok] and len(states) <= len(task.expect):
        # A task with a memory (SPEC): its expect names every object the goal concerns.
        return TaskScore(
            "wrong",
            tuple(steps),
            f"moved {', '.join(stray)}, which the goal does not concern (not in expect or "
            "may_move)",
        )
    extra_steps = len(states) > len(task.expect)
    bad = [(i, s) for i, s in enumerate(steps) if not s.ok]
    if not bad and not extra_steps:
        return TaskScore("satisfied", tuple(steps), None)
    if extra_steps:
        reason = f"the plan has {len(states)} steps; the task expects {len(task.expect)}"
    else:
        i, s = bad[0]
        reason = f"step {i + 1}: " + ("; ".join(s.violations) if s.violations else s.detail)
    return TaskScore("wrong", tuple(steps), reason)


def _unconcerned_moves(task: Task, result: PlanResult) -> list[str]:
    """For a task with a ``memory``: moved objects its expect does not name, nor may_move."""
    if not getattr(task, "memory", ()):
        return []
    named: set[str] = set(getattr(task, "may_move", ()))
    for e in task.expect:
        for alt in e.alternatives:
            for r in alt:
                for a in r.args:
                    named |= {o.id for o in resolve(task.scene, a)} or {a}
    moved: list[str] = []
    for s in result.steps:
        for m in (*s.moves, *getattr(s, "moved_aside", ())):
            if m.id not in named and m.id not in moved:
                moved.append(m.id)
    return moved
