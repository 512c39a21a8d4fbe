"""Every proposed step checked on the twin before anything moves.

``TwinVerifier`` implements the pipeline's ``Verifier``: the clause's relations and
SPEC validity (pure footprint geometry, ``twin.relations``), the physical geometry of
the proposed state on a Drake SceneGraph (interpenetration, clearance, table,
workspace, supports), and reachability (RG2 stroke and IK of the pick and place poses).
Each check's detail is worded so that a planner, an LLM included, can repair its reply.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

from twin.pipeline import relation_checks
from twin.reasoning.types import ParsedClause, StepProposal
from twin.relations import Relation
from twin.result import CheckOutcome
from twin.scene import Scene
from twin.verification.geometry import DEFAULT_CLEARANCE_M, GeometryTwinCache, geometry_problems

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


class TwinVerifier:
    """The default verifier of `twin plan` and `twin run`: relations, geometry, reach.

    Args:
        cell: The cell configuration (None: ``models/cell.yaml``); used for reachability.
        reachability: Whether to check the RG2 stroke and IK of each pick and place.
        clearance_m: Least distance between objects that do not rest on one another.
    """

    def __init__(
        self, cell=None, *, reachability: bool = True, clearance_m: float = DEFAULT_CLEARANCE_M
    ):
        self.cell = cell
        self.reachability = reachability
        self.clearance_m = clearance_m
        self._twins = GeometryTwinCache()
        self._reach = None
        # Seconds spent in each check over the verifier's life (for benchmarks).
        self.seconds: dict[str, float] = {}
        # Proposals verified.
        self.calls = 0

    @property
    def geometry_builds(self) -> int:
        """Geometry twins built so far (a new one only for a new set of objects)."""
        return self._twins.builds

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
        self.calls += 1
        relations = parsed.relations or proposal.relations
        hint = _hint(relations)
        out = list(
            self._timed(
                "relations",
                lambda: relation_checks(
                    before=before, after=after, proposal=proposal, parsed=parsed
                ),
            )
        )
        out = [
            c if c.ok or c.name != "validity" else CheckOutcome(c.name, False, c.detail + hint)
            for c in out
        ]
        out.append(self._timed("geometry", lambda: self.check_geometry(after, proposal, hint)))
        if self.reachability:
            if all(c.ok for c in out):
                out.append(
                    self._timed(
                        "reachability", lambda: self.check_reachability(before, after, proposal)
                    )
                )
        return tuple(out)

    def check_geometry(self, after: Scene, proposal: StepProposal, hint: str = "") -> CheckOutcome:
        """The proposed state on the Drake geometry twin."""
        moved = [p.id for p in proposal.placements]
        problems, least = geometry_problems(
            after, moved=moved, twin=self._twins.get(after), clearance_m=self.clearance_m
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

    def check_reachability(
        self, before: Scene, after: Scene, proposal: StepProposal
    ) -> CheckOutcome:
        """The RG2 can grasp each moved object and the arm reach its pick and place poses."""
        if self._reach is None:
            from twin.verification.reach import ReachabilityChecker

            self._reach = ReachabilityChecker(cell=self.cell)
        return self._reach.check(before=before, after=after, proposal=proposal)
