"""The relation check of a step: the clause's SPEC relations and SPEC validity.

Pure footprint geometry (``twin.relations``), no Drake: the one check every verifier has.
"""

from __future__ import annotations

from twin.plan import ParsedClause, StepProposal
from twin.relations import check as check_relation
from twin.relations import resolve, validity_violations
from twin.result import CheckOutcome
from twin.scene import Scene


def concerned_ids(
    parsed: ParsedClause, proposal: StepProposal, scene: Scene | None = None
) -> tuple[str, ...]:
    """Objects allowed to move: the parser's reading (with a reference its words also name
    among what the clause moves, where the proposal moves it), else those the planner's
    relations place.

    Without the parser's reading, a planner may move only the objects its own relations
    put somewhere (the first argument; every argument of ``together``), so that a reply
    cannot move a bystander by merely listing it.
    """
    if parsed.moved:
        # A reference the clause's words also name among what it moves may move too, where
        # the proposal moves it ("arrange the mugs so the white one is left of the black
        # one": the black one moved right of the white one).
        placing = {p.id for p in proposal.placements}
        refs = [i for i in parsed.movable_references if i in placing and i not in parsed.moved]
        return (*parsed.moved, *refs)
    placed: list[str] = []
    for r in proposal.relations:
        for arg in r.args if r.name == "together" else r.args[:1]:
            found = [o.id for o in resolve(scene, arg)] if scene is not None else []
            placed += found or [arg]
    if placed:
        return tuple(dict.fromkeys(placed))
    return tuple(p.id for p in proposal.placements)


def relation_checks(
    *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
) -> tuple[CheckOutcome, ...]:
    """The instruction's relations (the parser's, else the planner's) and SPEC validity."""
    relations = parsed.relations or proposal.relations
    out = []
    if relations:
        failures = [c for c in (check_relation(after, r) for r in relations) if not c.ok]
        if failures:
            out.append(CheckOutcome("instruction", False, failures[0].detail))
        else:
            out.append(
                CheckOutcome("instruction", True, "; ".join(str(r) for r in relations) + " hold")
            )
    else:
        # Nothing would confirm that the step does what was asked: refuse rather than guess.
        why = f" ({parsed.error})" if parsed.error else ""
        out.append(
            CheckOutcome(
                "instruction",
                False,
                f"no relation to check: the clause was not understood{why} and the planner "
                "named none; say where the object goes, e.g. 'put the cup to the left of the plate'",
            )
        )
    # SPEC "Making room": the moved-aside bystanders are exempt from keeping their pose.
    concerned = (*concerned_ids(parsed, proposal, before), *proposal.aside_ids)
    problems = validity_violations(before, after, concerned=concerned)
    out.append(
        CheckOutcome(
            "validity", not problems, "; ".join(problems) or "no overlap, inside the workspace"
        )
    )
    return tuple(out)


class RelationVerifier:
    """The check that needs no Drake: the clause's SPEC relations and SPEC validity."""

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]:
        return relation_checks(before=before, after=after, proposal=proposal, parsed=parsed)
