"""Every proposed step checked on the twin before anything moves.

``TwinVerifier`` runs six verifiers in order: the sanity of the reply
(``SanityVerifier``), the clause's relations and SPEC validity (``RelationVerifier``,
pure footprint geometry), the physical geometry of the proposed state on a Drake
SceneGraph (``GeometryVerifier``: interpenetration, clearance, table, workspace,
supports), the planar relations' margin against the cell's measured position error
(``twin.verification.margin``), the stability of the stacks it builds (``StabilityVerifier``: rules, then a
Drake settle), and reachability (``ReachabilityVerifier``: RG2 stroke and IK of the pick
and place poses). Each check's detail is worded so that a planner, an LLM included, can
repair its reply.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace

from twin.cell import load_cell_config
from twin.plan import ParsedClause, StepProposal
from twin.relations import Relation
from twin.result import CheckOutcome
from twin.scene import Scene
from twin.verification.base import passed
from twin.verification.geometry import DEFAULT_CLEARANCE_M, GeometryTwinCache, geometry_problems
from twin.verification.margin import margin_check
from twin.verification.reach import ReachabilityChecker, refusal_before_proposing
from twin.verification.relations import RelationVerifier
from twin.verification.sanity import SanityVerifier
from twin.verification.stability import StabilityVerifier

# Problems listed in one check's detail; the rest are counted.
MAX_PROBLEMS_SHOWN = 3


def _hint(relations: Sequence[Relation]) -> str:
    if not relations:
        return ""
    return "; the instruction asks for " + " and ".join(str(r) for r in relations)


def _summary(problems: Sequence[str]) -> str:
    shown = "; ".join(problems[:MAX_PROBLEMS_SHOWN])
    more = len(problems) - MAX_PROBLEMS_SHOWN
    return shown + (f" (and {more} more)" if more > 0 else "")


class GeometryVerifier:
    """The proposed state on the Drake geometry twin (one twin per set of objects).

    Args:
        clearance_m: Least distance between objects that do not rest on one another.
    """

    def __init__(self, *, clearance_m: float = DEFAULT_CLEARANCE_M):
        self.clearance_m = clearance_m
        self.twins = GeometryTwinCache()

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]:
        return (self.check(after, proposal),)

    def check(self, after: Scene, proposal: StepProposal, hint: str = "") -> CheckOutcome:
        """The geometry outcome; ``hint`` is added to a failure's detail."""
        # Moved-aside bystanders are judged like the clause's own objects.
        moved = [p.id for p in proposal.executed]
        problems, least = geometry_problems(
            after, moved=moved, twin=self.twins.get(after), clearance_m=self.clearance_m
        )
        if problems:
            return CheckOutcome("geometry", False, _summary(problems) + hint)
        clear = "more than 5 cm" if least is None else f"{least * 1000:.0f} mm"
        return CheckOutcome(
            "geometry",
            True,
            f"no interpenetration, clearance {clear}, on the table and supports, "
            "inside the workspace",
        )


class ReachabilityVerifier:
    """The RG2 can grasp each moved object and the arm reach its pick and place poses.

    Args:
        cell: The cell configuration (None: ``models/cell.yaml``).
    """

    def __init__(self, cell=None):

        self.checker = ReachabilityChecker(cell=cell)

    @property
    def builds(self) -> int:
        """Stations built so far (a new one only for a new set of objects)."""
        return self.checker.builds

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]:
        return (self.checker.check(before=before, after=after, proposal=proposal),)


class TwinVerifier:
    """The default verifier of `twin plan` and `twin run`: sanity, relations, geometry, reach.

    A reply that fails the sanity check is not checked further; reachability (the
    costliest) is checked only when everything else passed.

    Args:
        cell: The cell configuration (None: ``models/cell.yaml``); used for reachability.
        reachability: Whether to check the RG2 stroke and IK of each pick and place.
        clearance_m: Least distance between objects that do not rest on one another.
    """

    # The sanity check is this verifier's first (see ``with_sanity``).
    checks_sanity = True

    def __init__(
        self, cell=None, *, reachability: bool = True, clearance_m: float = DEFAULT_CLEARANCE_M
    ):
        self.cell = cell
        self.reachability = reachability
        self.clearance_m = clearance_m
        # The cell's measured position error (models/cell.yaml verification): planar
        # relations must hold by at least this (twin.verification.margin).
        self.position_error_m = (
            cell if cell is not None else load_cell_config()
        ).verification.position_error_m
        self._sanity = SanityVerifier()
        self._relations = RelationVerifier()
        self._geometry = GeometryVerifier(clearance_m=clearance_m)
        self._stability = StabilityVerifier()
        # Built on first use: it loads the arm's models.
        self._reach: ReachabilityVerifier | None = None
        # Seconds spent in each check over the verifier's life (for benchmarks).
        self.seconds: dict[str, float] = {}
        # Proposals verified.
        self.calls = 0

    @property
    def geometry_builds(self) -> int:
        """Geometry twins built so far (a new one only for a new set of objects)."""
        return self._geometry.twins.builds

    def _timed(self, name: str, fn):
        t0 = time.perf_counter()
        try:
            return fn()
        finally:
            self.seconds[name] = self.seconds.get(name, 0.0) + time.perf_counter() - t0

    def verify(
        self, *, before: Scene, after: Scene, proposal: StepProposal, parsed: ParsedClause
    ) -> tuple[CheckOutcome, ...]:
        """All checks of one proposed step; the step is accepted only when all pass."""
        kw = {"before": before, "after": after, "proposal": proposal, "parsed": parsed}
        sanity = self._timed("sanity", lambda: self._sanity.verify(**kw))
        if not passed(sanity):
            return sanity
        self.calls += 1
        hint = _hint(parsed.relations or proposal.relations)
        out = list(sanity)
        for c in self._timed("relations", lambda: self._relations.verify(**kw)):
            if not c.ok and c.name == "validity":
                c = replace(c, detail=c.detail + hint)
            out.append(c)
        out.append(self._timed("geometry", lambda: self.check_geometry(after, proposal, hint)))
        if passed(out):
            margin = margin_check(
                before, after, parsed.relations or proposal.relations, error_m=self.position_error_m
            )
            if margin is not None:
                out.append(margin)
        if passed(out):
            # Stacks the step builds must stand (rules, then a Drake settle): before reach.
            out.extend(self._timed("stability", lambda: self._stability.verify(**kw)))
        if self.reachability and passed(out):
            out.extend(self._timed("reachability", lambda: self._reachability().verify(**kw)))
        return tuple(out)

    def refusal_before_proposing(self, scene: Scene, ids) -> str | None:
        """Why one of these objects cannot be picked by any grasp (too thin, too wide), so
        that the pipeline spends no planning round on it; None when each may be."""
        if not self.reachability:
            return None

        return refusal_before_proposing(scene, ids, self.cell)

    def check_geometry(self, after: Scene, proposal: StepProposal, hint: str = "") -> CheckOutcome:
        """The proposed state on the Drake geometry twin."""
        return self._geometry.check(after, proposal, hint)

    def check_reachability(
        self, before: Scene, after: Scene, proposal: StepProposal
    ) -> CheckOutcome:
        """The RG2 can grasp each moved object and the arm reach its pick and place poses."""
        return self._reachability().checker.check(before=before, after=after, proposal=proposal)

    def _reachability(self) -> ReachabilityVerifier:
        if self._reach is None:
            self._reach = ReachabilityVerifier(cell=self.cell)
        return self._reach
