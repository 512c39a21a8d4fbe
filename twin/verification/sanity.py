"""The sanity check of a reply: known ids, finite numbers in metres, nothing else moved.

It runs before every other check: a reply that fails it cannot be applied to the scene
meaningfully, so the other checks are not run.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from twin.footprints import comes_off_first, not_in_the_way
from twin.plan import ParsedClause, StepProposal
from twin.result import CheckOutcome
from twin.scene import Scene
from twin.verification.base import Verifier, passed
from twin.verification.relations import concerned_ids

# A reply coordinate beyond this many metres from the table centre is not in metres.
PLAUSIBLE_RANGE_M = 2.0
# Up to this value, such a coordinate most likely is millimetres (or pixels).
MILLIMETRE_RANGE = 2000.0


def sanity_check(
    before: Scene, proposal: StepProposal, *, concerned: Sequence[str]
) -> CheckOutcome:
    """The reply itself: ids that exist, finite numbers in metres, nothing else moved."""
    seen: set[str] = set()
    for p in proposal.placements:
        if not before.has(p.id):
            return CheckOutcome(
                "sanity", False, f"'{p.id}' is not an object in the scene ({', '.join(before.ids)})"
            )
        if p.id in seen:
            return CheckOutcome("sanity", False, f"{p.id} is placed twice")
        seen.add(p.id)
        values = (p.pose.x, p.pose.y, p.pose.yaw)
        if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
            return CheckOutcome("sanity", False, f"{p.id}'s pose must be three numbers [x, y, yaw]")
        if not all(math.isfinite(v) for v in values):
            return CheckOutcome("sanity", False, f"{p.id}'s pose has a non-finite number")
        far = max(abs(p.pose.x), abs(p.pose.y))
        if far > PLAUSIBLE_RANGE_M:
            return CheckOutcome("sanity", False, _not_metres(before, p.id, p.pose.x, p.pose.y))
        if p.on is not None and not before.has(p.on):
            return CheckOutcome("sanity", False, f"{p.id} is put on unknown object '{p.on}'")
        if p.on == p.id:
            return CheckOutcome("sanity", False, f"{p.id} cannot be put on itself")
        if concerned and p.id not in concerned:
            return CheckOutcome(
                "sanity",
                False,
                f"{p.id} must not move: the instruction concerns only {', '.join(concerned)}",
            )
    if not proposal.placements:
        return CheckOutcome("sanity", False, "no object is moved")
    aside = aside_problem(before, proposal, concerned=concerned)
    if aside is not None:
        return CheckOutcome("sanity", False, aside)
    return CheckOutcome("sanity", True, f"{len(seen)} placement(s) with known ids, in metres")


def aside_problem(before: Scene, proposal: StepProposal, *, concerned: Sequence[str]) -> str | None:
    """What is wrong with the reply's moved-aside bystanders (SPEC "Making room"), or None.

    Each must exist, be a bystander (not one of the clause's own objects, unless it must
    come off its stack first: ``comes_off_first``), move aside once, to finite metres, and
    have been in the way of the step (a goal or the fingers' room).
    """

    seen: set[str] = set()
    for a in proposal.moved_aside:
        if not before.has(a.id):
            return f"moved-aside '{a.id}' is not an object in the scene ({', '.join(before.ids)})"
        if a.id in seen:
            return f"{a.id} is moved twice in one step"
        seen.add(a.id)
        own = a.id in concerned or a.id in {p.id for p in proposal.placements}
        if own and not comes_off_first(before, proposal, a.id):
            return f"{a.id} is one of the instruction's objects, not a bystander to move aside"
        values = (a.pose.x, a.pose.y, a.pose.yaw)
        if not all(isinstance(v, int | float) and math.isfinite(v) for v in values):
            return f"moved-aside {a.id}'s pose must be three finite numbers [x, y, yaw]"
        if max(abs(a.pose.x), abs(a.pose.y)) > PLAUSIBLE_RANGE_M:
            return _not_metres(before, a.id, a.pose.x, a.pose.y)
    idle = not_in_the_way(before, proposal)
    return idle[0] if idle else None


def _not_metres(before: Scene, oid: str, x: float, y: float) -> str:
    far = max(abs(x), abs(y))
    span = (
        f"the table frame is in metres: x within +-{before.workspace.size_x / 2:.2f}, "
        f"y within +-{before.workspace.size_y / 2:.2f}"
    )
    if far <= MILLIMETRE_RANGE:
        return f"{oid} at ({x:g}, {y:g}) looks like millimetres or pixels, not metres; {span}"
    return f"{oid} at ({x:g}, {y:g}) is {far:g} m from the table centre; {span}"


class SanityVerifier:
    """The sanity check as a verifier: the objects allowed to move are the clause's."""

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]:
        del after  # the reply is judged as given, before it is applied
        concerned = concerned_ids(parsed, proposal, before)
        return (sanity_check(before, proposal, concerned=concerned),)


class SanityFirst:
    """A verifier run only after the reply passed the sanity check (whose outcome leads).

    Args:
        verifier: The checks of a sane reply (e.g. ``RelationVerifier``).
    """

    # A verifier that checks the reply's sanity itself (see ``with_sanity``).
    checks_sanity = True

    def __init__(self, verifier: Verifier):
        self.verifier = verifier
        self._sanity = SanityVerifier()

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]:
        kw = {"before": before, "after": after, "proposal": proposal, "parsed": parsed}
        sanity = self._sanity.verify(**kw)
        if not passed(sanity):
            return sanity
        return sanity + tuple(self.verifier.verify(**kw))


def with_sanity(verifier: Verifier) -> Verifier:
    """The verifier as a plan runs it: itself when it checks sanity, else behind SanityFirst."""
    return verifier if getattr(verifier, "checks_sanity", False) else SanityFirst(verifier)
