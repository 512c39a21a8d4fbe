"""Round-4 blind set tasks the planner missed, planned end to end with the twin verifier
(benchmarks/language4)."""

from pathlib import Path

import pytest

from twin.bench.scoring import score_plan
from twin.bench.tasks import load_task

BENCH = Path(__file__).resolve().parents[2] / "benchmarks" / "language4"


def _plan(task):
    from twin.pipeline import plan_instruction
    from twin.reasoning.instruction import parse_instruction
    from twin.reasoning.offline import OfflinePlanner
    from twin.verification import make_verifier

    return plan_instruction(
        task.scene,
        task.instruction,
        planner=OfflinePlanner(),
        parse=parse_instruction,
        verifier=make_verifier("twin"),
    )


@pytest.mark.parametrize(
    "name",
    [
        # "clear the tray": the nail polish taken off beside the bottle the verifier rejected
        # three times at the same clearance; a rejected round now keeps it farther away.
        "lang4-bathroom-10",
        # The whisk and the spatula both on the board, egg_3 left where it is.
        "lang4-baking-10",
        # "together beside the basket": the first polish was held to be together with the
        # second where it stood, far from the basket; now the second joins the first.
        "lang4-bathroom-13",
    ],
)
def test_satisfied(name):
    task = load_task(BENCH / f"{name}.yaml")
    result = _plan(task)
    assert score_plan(task, result).outcome == "satisfied", result.reason
