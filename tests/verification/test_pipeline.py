"""The propose -> verify -> repair -> refuse loop with TwinVerifier, and the sanity check."""

import json
import math

import pytest

from twin.explain import format_checks
from twin.pipeline import plan_instruction
from twin.plan import (
    Move,
    ParsedClause,
    ParsedInstruction,
    Refusal,
    StepProposal,
)
from twin.relations import Relation
from twin.scene import load_scene
from twin.verification import TwinVerifier
from twin.verification.sanity import sanity_check

SCENE = "examples/scenes/eggplant_and_plate.yaml"


class Scripted:
    """A planner that answers the given placements (or refusals), one per round."""

    name = "scripted"

    def __init__(self, *answers, relations=()):
        self.answers = list(answers)
        self.relations = tuple(relations)
        self.requests = []

    def propose(self, request):
        self.requests.append(request)
        answer = self.answers[min(len(self.requests), len(self.answers)) - 1]
        if isinstance(answer, Refusal):
            return answer
        return StepProposal(
            clause=request.clause, placements=tuple(answer), relations=self.relations
        )


def _parse(*clauses):
    def parse(text, scene):
        return ParsedInstruction(text, tuple(clauses))

    return parse


RIGHT = ParsedClause(
    "put the eggplant to the right of the plate",
    (Relation("right_of", ("eggplant", "plate")),),
    ("eggplant",),
)


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENE)


@pytest.fixture(scope="module")
def verifier():
    return TwinVerifier(reachability=False)


def _egg(x, y, yaw_deg=0.0, on=None):
    from twin.scene import Pose2

    return Move("eggplant", Pose2(x, y, math.radians(yaw_deg)), on=on)


def test_a_rejected_round_is_repaired_and_kept_in_the_json(scene, verifier):
    # Round 1 on top of the plate, round 2 correct (the plate's right rim is at x = 0.16).
    planner = Scripted([_egg(0.08, 0.02)], [_egg(0.27, 0.02, 90)])
    result = plan_instruction(
        scene, RIGHT.text, planner=planner, parse=_parse(RIGHT), verifier=verifier
    )
    assert result.ok, result.reason
    step = result.steps[0]
    assert step.rounds == 2
    assert [c.name for c in step.checks] == [
        "sanity",
        "instruction",
        "validity",
        "geometry",
        "margin",
    ]
    assert all(c.ok for c in step.checks)
    data = json.loads(json.dumps(result.to_json()))
    (repair,) = data["steps"][0]["repairs"]
    assert repair["round"] == 1 and repair["moves"][0]["to"][:2] == [0.08, 0.02]
    failed = {c["check"] for c in repair["failed"]}
    assert {"instruction", "validity", "geometry"} <= failed
    # The planner heard every failed check, worded to act on.
    (feedback,) = planner.requests[1].feedback
    assert "geometry check failed" in feedback and "interpenetrates plate" in feedback
    assert "to the right of plate" in feedback


def test_no_passing_round_is_refused_with_the_last_reason(scene, verifier):
    planner = Scripted([_egg(-0.30, 0.02)])  # left of the plate, whatever it is told
    result = plan_instruction(
        scene, RIGHT.text, planner=planner, parse=_parse(RIGHT), verifier=verifier, max_rounds=3
    )
    assert result.status == "refused" and not result.steps
    assert "no proposal passed verification in 3 round(s)" in result.reason
    assert "not to the right of plate" in result.reason
    rejected = result.to_json()["rejected"]
    assert rejected["instruction"] == RIGHT.text and len(rejected["rounds"]) == 3
    assert rejected["step"] == 1
    assert len(planner.requests) == 3


def test_a_later_step_failing_refuses_the_whole_plan(scene, verifier):
    on = ParsedClause(
        "put the eggplant on the plate", (Relation("on", ("eggplant", "plate")),), ("eggplant",)
    )
    behind = ParsedClause(
        "then behind the plate", (Relation("behind", ("eggplant", "plate")),), ("eggplant",)
    )
    # Step 1 passes at once; step 2 keeps putting the eggplant off the table's back edge.
    planner = Scripted([_egg(0.05, 0.02, 30, on="plate")], [_egg(0.05, 0.40)])
    result = plan_instruction(
        scene, "x", planner=planner, parse=_parse(on, behind), verifier=verifier
    )
    assert len(planner.requests) == 4
    assert result.to_json()["rejected"]["step"] == 2
    assert result.status == "refused" and result.steps == ()


def test_a_step_with_no_relation_to_check_is_refused(scene, verifier):
    vague = ParsedClause("make it nice", (), ("eggplant",), error="I did not understand")
    result = plan_instruction(
        scene,
        vague.text,
        planner=Scripted([_egg(0.27, 0.02, 90)]),
        parse=_parse(vague),
        verifier=verifier,
    )
    assert result.status == "refused"
    assert "no relation to check" in result.reason and "I did not understand" in result.reason


def test_without_the_parsers_reading_only_the_planners_own_relation_objects_move(scene, verifier):
    from twin.scene import Pose2

    vague = ParsedClause("put it right of the dish", (), (), error="no dish")
    claims = (Relation("right_of", ("eggplant", "plate")),)
    plate_nudged = Move("plate", Pose2(0.04, 0.02))
    bad = Scripted([_egg(0.27, 0.02, 90), plate_nudged], relations=claims)
    result = plan_instruction(
        scene, vague.text, planner=bad, parse=_parse(vague), verifier=verifier, max_rounds=1
    )
    assert result.status == "refused" and "plate must not move" in result.reason
    good = Scripted([_egg(0.27, 0.02, 90)], relations=claims)
    result = plan_instruction(
        scene, vague.text, planner=good, parse=_parse(vague), verifier=verifier
    )
    assert result.ok, result.reason


def test_a_planner_refusal_ends_the_plan(scene, verifier):
    result = plan_instruction(
        scene,
        RIGHT.text,
        planner=Scripted(Refusal("too far")),
        parse=_parse(RIGHT),
        verifier=verifier,
    )
    assert result.status == "refused" and "too far" in result.reason


@pytest.mark.parametrize(
    "x, y, words",
    [
        (270.0, 20.0, "looks like millimetres or pixels"),
        (320.0, 240.0, "looks like millimetres or pixels"),
        (0.27, -1500.0, "looks like millimetres or pixels"),
        (5000.0, 0.0, "is 5000 m from the table centre"),
        (float("nan"), 0.0, "non-finite"),
    ],
)
def test_sanity_names_units_and_nonsense(scene, x, y, words):
    from twin.scene import Pose2

    proposal = StepProposal("c", (Move("eggplant", Pose2(x, y)),))
    outcome = sanity_check(scene, proposal, concerned=("eggplant",))
    assert not outcome.ok and words in outcome.detail
    assert "metres" in outcome.detail or "non-finite" in outcome.detail


def test_sanity_accepts_metres_and_rejects_unknown_or_extra_objects(scene):
    from twin.scene import Pose2

    ok = sanity_check(scene, StepProposal("c", (_egg(0.27, 0.02),)), concerned=("eggplant",))
    assert ok.ok
    unknown = StepProposal("c", (Move("banana", Pose2(0.1, 0.1)),))
    assert "'banana' is not an object" in sanity_check(scene, unknown, concerned=()).detail
    extra = StepProposal("c", (_egg(0.27, 0.02), Move("plate", Pose2(0.0, 0.0))))
    assert "plate must not move" in sanity_check(scene, extra, concerned=("eggplant",)).detail


def test_explain_lists_each_round_and_check(scene, verifier):
    planner = Scripted([_egg(0.08, 0.02)], [_egg(0.27, 0.02, 90)])
    result = plan_instruction(
        scene, RIGHT.text, planner=planner, parse=_parse(RIGHT), verifier=verifier
    )
    text = format_checks(result)
    lines = text.splitlines()
    assert lines[0].startswith("plan ok (scripted")
    assert "accepted in round 2 after 1 repair(s)" in lines[1]
    assert any(
        line.strip().startswith("round 1 rejected: eggplant -> (0.080, 0.020, 0 deg)")
        for line in lines
    )
    assert any(
        "[FAIL] geometry: eggplant at (0.08, 0.02) interpenetrates plate" in line for line in lines
    )
    assert (
        sum("[pass]" in line for line in lines) == 5
    )  # sanity, instruction, validity, geometry, margin
    refused = plan_instruction(
        scene,
        RIGHT.text,
        planner=Scripted([_egg(-0.30, 0.02)]),
        parse=_parse(RIGHT),
        verifier=verifier,
    )
    text = format_checks(refused)
    assert text.startswith("plan refused (scripted") and "step 1 refused" in text
    assert text.count("rejected: eggplant") == 3
