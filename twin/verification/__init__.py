"""Verification on the twin: every proposed step is checked before anything moves.

Relations and SPEC validity, the physical geometry on a Drake SceneGraph, and
reachability (RG2 stroke and IK), composed by ``TwinVerifier``.
"""

from twin.verification.twin_verifier import TwinVerifier

__all__ = ["TwinVerifier"]
