"""The benchmark's verifier names are the verification package's (twin/bench/methods.py)."""

from __future__ import annotations

import pytest

from twin.bench.methods import VERIFIERS, build_methods
from twin.errors import ConfigError
from twin.verification import VERIFIERS as VERIFIER_NAMES


def test_the_planner_methods_take_every_verifier_but_none():
    assert set(VERIFIERS) == set(VERIFIER_NAMES) - {"none"}
    with pytest.raises(
        ConfigError, match="unknown verifier 'none'; use one of auto, relations, twin"
    ):
        build_methods(["geometric"], verifier="none")


def test_the_bench_command_offers_the_same_names():
    # The command line keeps its own tuple so that `twin --help` does not import the
    # verifiers; this keeps the two the same.
    from twin.cli import build_parser

    parser = build_parser()
    bench = parser._subparsers._group_actions[0].choices["bench"]
    (action,) = [a for a in bench._actions if "--verifier" in a.option_strings]
    assert tuple(action.choices) == VERIFIERS
    # `twin plan` offers the verifying ones only, by the same names.
    plan = parser._subparsers._group_actions[0].choices["plan"]
    (action,) = [a for a in plan._actions if "--verifier" in a.option_strings]
    assert set(action.choices) <= set(VERIFIERS) - {"auto"}


def test_a_verified_planner_method_gets_the_named_verifier():
    (method,) = build_methods(["geometric"], verifier="relations", verify_baselines=True)
    assert (method.verifier_name, method.verified) == ("relations", True)
    (method,) = build_methods(["geometric"], verifier="auto")
    assert (method.verifier_name, method.verified) == ("none", False)
