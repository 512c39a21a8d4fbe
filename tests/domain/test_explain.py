"""`--explain` shows the offline reading next to a planner's claimed relations when they differ."""

from pathlib import Path

from twin.explain import format_checks
from twin.plan import Move
from twin.relations import Relation
from twin.result import PlanResult, StepResult
from twin.scene import Pose2, load_scene

SCENE = load_scene(
    Path(__file__).resolve().parents[2] / "examples" / "scenes" / "kitchen_five.yaml"
)


def _plan(**step_fields) -> PlanResult:
    step = StepResult(
        instruction="put the carrot next to the plate",
        moves=(Move("carrot", Pose2(0.0, 0.0)),),
        state=SCENE,
        **step_fields,
    )
    return PlanResult("put the carrot next to the plate", "ok", None, steps=(step,), initial=SCENE)


def test_disagreement_shows_both_readings():
    text = format_checks(
        _plan(
            relations=(Relation("beside", ("carrot", "plate")),),
            claimed=(Relation("near", ("carrot", "plate")),),
        )
    )
    assert "offline reading: carrot beside plate" in text
    assert "planner claimed: carrot near plate" in text


def test_a_clause_the_parser_refused_shows_why():
    text = format_checks(
        _plan(
            relations=(Relation("near", ("carrot", "plate")),),
            claimed=(Relation("near", ("carrot", "plate")),),
            parse_error="I did not understand 'zorbly'",
        )
    )
    assert "offline reading: not understood (I did not understand 'zorbly')" in text


def test_agreement_adds_nothing():
    same = (Relation("beside", ("carrot", "plate")),)
    assert "offline reading" not in format_checks(_plan(relations=same, claimed=same))


def test_the_reading_is_said_in_words_always():
    same = (Relation("beside", ("carrot", "plate")),)
    assert "    reading: carrot beside plate" in format_checks(_plan(relations=same, claimed=same))


def test_the_confirmation_before_real_motion_says_the_reading():
    from twin.execution.real import reading_in_words

    same = (Relation("beside", ("carrot", "plate")),)
    assert reading_in_words(_plan(relations=same, claimed=same)) == (
        "I read it as: step 1: carrot beside plate. "
    )
