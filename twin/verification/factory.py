"""``--verifier`` names -> the verifier a plan runs (the sanity check always first)."""

from __future__ import annotations

from twin.errors import ConfigError
from twin.verification.base import AcceptFirstVerifier, Verifier
from twin.verification.relations import RelationVerifier
from twin.verification.sanity import SanityFirst
from twin.verification.twin_verifier import TwinVerifier

# twin: Drake geometry and reachability; relations: SPEC footprints only; none: the
# first sane proposal is accepted (a benchmark's raw scoring). auto is twin (older name).
VERIFIERS = ("twin", "relations", "none", "auto")


def make_verifier(name: str = "twin", *, cell=None, reachability: bool = True) -> Verifier:
    """The verifier that ``name`` asks for.

    Args:
        name: One of VERIFIERS.
        cell: The cell configuration of the twin's reachability check (None: the default cell).
        reachability: Whether the twin checks the RG2 stroke and IK of each pick and place.

    Raises:
        ConfigError: an unknown name.
    """
    if name in ("twin", "auto"):
        return TwinVerifier(cell=cell, reachability=reachability)
    if name == "relations":
        return SanityFirst(RelationVerifier())
    if name == "none":
        return SanityFirst(AcceptFirstVerifier())
    raise ConfigError(f"unknown verifier {name!r}; use one of {', '.join(VERIFIERS)}")
