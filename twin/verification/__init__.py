"""Verification on the twin: every proposed step is checked before anything moves.

One protocol (``Verifier``, ``base``) and one verifier per check: the sanity of the
reply (``sanity``), the clause's relations and SPEC validity (``relations``), the
physical geometry on a Drake SceneGraph (``geometry``), the stability of stacks
(``stability``), and reachability (RG2 stroke and IK, ``reach``), composed by
``TwinVerifier`` (``twin_verifier``). ``make_verifier`` (``factory``) builds the one a
``--verifier`` name asks for; ``twin plan``, ``twin run``, ``twin bench``, the notebooks
and the benchmark scripts all get theirs from it.
"""

from twin.verification.base import AcceptFirstVerifier, Verifier, passed
from twin.verification.factory import VERIFIERS, make_verifier
from twin.verification.relations import RelationVerifier, concerned_ids, relation_checks
from twin.verification.sanity import SanityFirst, SanityVerifier, sanity_check, with_sanity
from twin.verification.twin_verifier import GeometryVerifier, ReachabilityVerifier, TwinVerifier

__all__ = [
    "VERIFIERS",
    "AcceptFirstVerifier",
    "GeometryVerifier",
    "ReachabilityVerifier",
    "RelationVerifier",
    "SanityFirst",
    "SanityVerifier",
    "TwinVerifier",
    "Verifier",
    "concerned_ids",
    "make_verifier",
    "passed",
    "relation_checks",
    "sanity_check",
    "with_sanity",
]
