"""Instruction -> verified plan: the one loop of propose, verify, repair, refuse.

For every clause of the instruction the planner proposes goal poses, the verifier
checks them on the twin, and a failed check goes back to the planner as feedback for
a bounded number of rounds. A plan is ``ok`` only when every step passed every check;
otherwise nothing moves.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Protocol

from twin.errors import TwinError
from twin.geometry import wrap_angle
from twin.input_limits import MAX_STEPS, instruction_too_long
from twin.plan import (
    Finding,
    Move,
    ParsedClause,
    ParsedInstruction,
    Refusal,
    StepPlanner,
    StepRequest,
)
from twin.reasoning.preferences.memory import (
    MemoryPlanner,
    RestoreClause,
    memory_json,
    reading_words,
    restore_rounds,
    with_memory,
)
from twin.relations import KEEP_POSITION_TOL, KEEP_YAW_TOL_DEG, holds
from twin.result import (
    CheckOutcome,
    PlanResult,
    Rejection,
    StepResult,
    failed,
    refused,
)
from twin.scene import Scene
from twin.verification.base import AcceptFirstVerifier, Verifier
from twin.verification.relations import RelationVerifier
from twin.verification.sanity import with_sanity

DEFAULT_MAX_ROUNDS = 3


class Retriever(Protocol):
    """Finds the reference experience for a clause (the paper's similarity step)."""

    llm_calls: int

    def retrieve(self, text: str) -> object | None: ...


def apply_placements(scene: Scene, placements: Sequence[Move]) -> Scene:
    """The scene with each placed object at its goal pose (and support)."""
    return scene.replaced(*(scene.get(p.id).moved(p.pose, on=p.on) for p in placements))


def feedback_text(failures: Sequence[CheckOutcome]) -> str:
    """The words a planner gets back about a rejected proposal: every failed check."""
    return "; ".join(f"{c.name} check failed: {c.detail}" for c in failures)


def _llm_calls(*parts: object) -> int:
    return sum(int(getattr(p, "llm_calls", 0) or 0) for p in parts if p is not None)


@dataclass(frozen=True)
class _ClauseRefused:
    """Why a clause got no verified step."""

    reason: str
    # The rejected proposals when every round failed verification (None: the planner refused).
    rejected: tuple[Rejection, ...] | None = None


def _plan_clause(
    current: Scene,
    clause: ParsedClause,
    *,
    instruction: str,
    planner: StepPlanner,
    reference: object | None,
    verifier: Verifier,
    max_rounds: int,
    make_room: bool = True,
    placed_earlier: tuple[str, ...] = (),
) -> StepResult | _ClauseRefused:
    """Propose, verify and repair one clause for up to max_rounds rounds."""
    # The paper's baselines, scored raw (verification off, behind the sanity check).
    raw = isinstance(getattr(verifier, "verifier", verifier), AcceptFirstVerifier)
    if (
        not raw
        and clause.relations
        and not clause.error
        and all(holds(current, r) for r in clause.relations)
    ):
        # What the clause asks already holds: it costs no move at all (a needless pick and
        # place is none the user asked for).
        return StepResult(
            instruction=clause.text,
            moves=(),
            state=current,
            relations=clause.relations,
            checks=(
                CheckOutcome(
                    "relations", True, "already holds: " + ", ".join(map(str, clause.relations))
                ),
            ),
            rounds=0,
            claimed=clause.relations,
            parse_error=clause.error,
            read_past=clause.ignored,
            may_move_aside=clause.may_move_aside,
            may_move_any=clause.may_move_any,
        )
    # An object that no grasp can hold (too thin, too wide) is refused before any round
    # is spent on it: no goal a planner proposes changes that.
    unmovable = getattr(verifier, "refusal_before_proposing", None)
    reason = unmovable(current, clause.moved) if unmovable is not None else None
    if reason is not None:
        return _ClauseRefused(f"'{clause.text}': {reason}")
    feedback: list[str] = []
    findings: list[tuple[Finding, ...]] = []
    rejected: list[Rejection] = []
    # A restore goal of several objects may need a round per object (the reach check
    # stops at the first move it cannot do).
    max_rounds = restore_rounds(clause, max_rounds)
    for round_no in range(1, max_rounds + 1):
        request = StepRequest(
            scene=current,
            clause=clause.text,
            instruction=instruction,
            parsed=clause,
            reference=reference,
            feedback=tuple(feedback),
            findings=tuple(findings),
            make_room=make_room,
            placed_earlier=placed_earlier,
        )
        proposal = planner.propose(request)
        if isinstance(proposal, Refusal):
            # After a rejection, what the checks said is part of why (planners read the
            # findings, never these words).
            last = f"; the last proposal was rejected: {feedback[-1]}" if feedback else ""
            return _ClauseRefused(f"'{clause.text}': {proposal.reason}{last}")
        if unmovable is not None and not clause.moved:
            # The objects the planner's own relations place (bystanders moved aside may
            # still be repaired with feedback).
            own = [r.args[0] for r in proposal.relations if r.args]
            reason = unmovable(current, own)
            if reason is not None:
                return _ClauseRefused(f"'{clause.text}': {reason}")
        # Placements of unknown objects cannot be applied; the sanity check refuses them.
        # Moved-aside bystanders go first, then the clause's own objects.
        known = [p for p in getattr(proposal, "executed", proposal.placements) if current.has(p.id)]
        after = apply_placements(current, known)
        checks = tuple(
            verifier.verify(before=current, after=after, proposal=proposal, parsed=clause)
        )
        undone = [a.id for a in proposal.moved_aside if a.id in placed_earlier]
        if undone:
            # Moving aside what an earlier step placed undoes the user's request.
            checks += (
                CheckOutcome(
                    "sanity",
                    False,
                    f"{', '.join(undone)} must stay: an earlier step of this instruction "
                    "placed it; do not move it aside",
                ),
            )
        failures = tuple(c for c in checks if not c.ok)
        moves = tuple(proposal.placements)
        if not failures:
            # A relation that already holds costs no move: an object "put" where it stands
            # is not picked up and put back.
            moves = tuple(m for m in moves if not _stays(current, m))
            return StepResult(
                instruction=clause.text,
                moves=moves,
                state=after,
                relations=clause.relations or proposal.relations,
                checks=checks,
                rounds=round_no,
                reference=proposal.reference,
                repairs=tuple(rejected),
                moved_aside=tuple(proposal.moved_aside),
                claimed=proposal.relations,
                parse_error=clause.error,
                read_past=clause.ignored,
                may_move_aside=clause.may_move_aside,
                may_move_any=clause.may_move_any,
            )
        rejected.append(Rejection(round=round_no, moves=moves, failed=failures))
        feedback.append(feedback_text(failures))
        findings.append(tuple(c.finding for c in failures if c.finding is not None))
    last = feedback[-1] if feedback else "no round was allowed (max_rounds < 1)"
    return _ClauseRefused(
        f"'{clause.text}': no proposal passed verification in {max_rounds} round(s); last: {last}",
        tuple(rejected),
    )


def _stays(scene: Scene, move: Move) -> bool:
    """Whether a move leaves its object where it is (SPEC's keep-pose tolerances)."""
    if not scene.has(move.id):
        return False
    o = scene.get(move.id)
    if o.on != move.on:
        return False
    d = math.hypot(o.pose.x - move.pose.x, o.pose.y - move.pose.y)
    turn = abs(math.degrees(wrap_angle(o.pose.yaw - move.pose.yaw)))
    return d <= KEEP_POSITION_TOL and turn <= KEEP_YAW_TOL_DEG


def plan_instruction(
    scene: Scene,
    instruction: str,
    *,
    planner: StepPlanner,
    parse: Callable[[str, Scene], ParsedInstruction],
    retriever: Retriever | None = None,
    verifier: Verifier | None = None,
    max_rounds: int = DEFAULT_MAX_ROUNDS,
    make_room: bool = True,
) -> PlanResult:
    """Plan and verify an instruction, step by step.

    Args:
        scene: The observed scene.
        instruction: The user's words.
        planner: Proposes placements for each clause.
        parse: Splits the instruction into clauses and reads their relations.
        retriever: Finds the reference experience (None: the no-reference ablation).
        verifier: Checks each proposal (default: relations and SPEC validity); one that
            does not check the reply's sanity itself runs behind ``SanityFirst``.
        max_rounds: Proposals per clause before the plan is refused.
        make_room: Whether a planner may move bystanders aside to make room (SPEC
            "Making room"); False: it refuses and names the object in the way.

    Returns:
        A PlanResult: ``ok`` with one verified step per clause, else ``refused`` or
        ``failed`` with a reason and nothing moved.
    """
    if verifier is None:
        verifier = RelationVerifier()
    verifier = with_sanity(verifier)
    t0 = time.perf_counter()
    calls0 = _llm_calls(planner, retriever)

    def finish(result_fn, reason, **kw) -> PlanResult:
        return result_fn(
            instruction,
            reason,
            llm_calls=_llm_calls(planner, retriever) - calls0,
            planning_s=time.perf_counter() - t0,
            method=planner.name,
            initial=scene,
            **kw,
        )

    if not instruction or not instruction.strip():
        return finish(refused, "the instruction is empty: say what to put where")
    if (too_long := instruction_too_long(instruction)) is not None:
        return finish(refused, too_long)
    steps: list[StepResult] = []
    # What earlier clauses placed is part of the request: later clauses never move it aside.
    placed: list[str] = []
    try:
        current = scene
        clauses = parse(instruction, scene).clauses
        if len(clauses) > MAX_STEPS:
            return finish(
                refused,
                f"the instruction has {len(clauses)} steps; twin plans at most {MAX_STEPS} "
                "at once: split it into several instructions",
            )
        for clause in clauses:
            step = _plan_clause(
                current,
                clause,
                instruction=instruction,
                planner=planner,
                reference=retriever.retrieve(clause.text) if retriever is not None else None,
                verifier=verifier,
                max_rounds=max_rounds,
                make_room=make_room,
                placed_earlier=tuple(placed),
            )
            if isinstance(step, _ClauseRefused):
                if step.rejected is None:
                    return finish(refused, step.reason)
                rejected = {
                    "step": len(steps) + 1,
                    "instruction": clause.text,
                    "rounds": [r.to_json() for r in step.rejected],
                }
                return finish(refused, step.reason, extra={"rejected": rejected})
            steps.append(step)
            placed += [m.id for m in step.moves if m.id not in placed]
            current = step.state
    except TwinError as e:
        return finish(failed, str(e))
    return PlanResult(
        instruction=instruction,
        status="ok",
        reason=None,
        steps=tuple(steps),
        llm_calls=_llm_calls(planner, retriever) - calls0,
        planning_s=time.perf_counter() - t0,
        method=planner.name,
        initial=scene,
    )


def plan_with_memory(scene: Scene, instruction: str, *, memory, planner, parse, **kw):
    """``plan_instruction`` with the memory's restore reading; the result's JSON gains a
    ``memory`` section (which arrangement, the reading, rules, unknown objects) when used."""
    memory.last_clause = None
    wrapped_parse = with_memory(parse, memory)
    result = plan_instruction(
        scene, instruction, planner=MemoryPlanner(planner, memory), parse=wrapped_parse, **kw
    )
    clause = memory.last_clause
    if isinstance(clause, RestoreClause) and clause.ask is not None:
        section: dict = {"kind": clause.ask.kind, "said": clause.ask.said}
        if clause.goal is not None:
            reading = reading_words(clause.goal, scene, clause.ask)
            section = memory_json(clause.goal, clause.ask, reading)
        if clause.error:
            section["refused"] = clause.error
        result = replace(result, extra={**result.extra, "memory": section})
    return result
