"""An adversarial LLM, through LLMPlanner, never gets a wrong plan accepted."""

import json
import random
from pathlib import Path

import pytest

from twin.relations import Relation, check, validity_violations
from twin.scene import load_scene
from twin.testing.fuzz import (
    BAD_KINDS,
    Adversary,
    FuzzCase,
    FuzzStep,
    OllamaAdversary,
    ScriptedLLM,
    make_cases,
    run_case,
    run_cases,
    sample_placement,
)
from twin.verification import TwinVerifier

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def scenes():
    return [load_scene(p) for p in sorted((ROOT / "examples" / "scenes").glob("*.yaml"))]


def test_sampled_correct_placements_are_correct(scenes):
    rng = random.Random(0)
    for case in make_cases(30, seed=5, scenes=scenes):
        step = case.steps[0]
        goal = sample_placement(case.scene, step.relation, rng, moved=step.moved)
        if goal is None:
            continue
        oid, pose, on = goal
        after = case.scene.replaced(case.scene.get(oid).moved(pose, on=on))
        assert check(after, step.relation).ok
        assert validity_violations(case.scene, after, concerned=step.moved) == []


def test_every_bad_kind_is_rejected_and_the_correct_reply_repairs(scenes):
    scene = scenes[0]  # eggplant and plate
    step = FuzzStep(
        "put the eggplant to the right of the plate",
        Relation("right_of", ("eggplant", "plate")),
        ("eggplant",),
    )
    verifier = TwinVerifier(reachability=False)
    for kind in BAD_KINDS:
        case = FuzzCase(scene, step.text, (step,), (kind, kind, "correct"))
        adversary, result = run_case(
            case, llm_for=lambda adv: ScriptedLLM(adv.answer), verifier=verifier, seed=1
        )
        assert result.ok, (kind, result.reason)
        assert adversary.last_kind == ["correct"], kind
        if kind in ("not_json", "nan"):
            # Two replies that are not JSON (NaN is no JSON number): the JSON layer retried,
            # within the first round.
            assert result.steps[0].rounds == 1
        else:
            assert result.steps[0].rounds == 3, kind
            assert len(result.steps[0].repairs) == 2


def test_prose_only_fails_and_bad_rounds_only_refuse(scenes):
    scene = scenes[0]
    step = FuzzStep(
        "put the eggplant to the right of the plate",
        Relation("right_of", ("eggplant", "plate")),
        ("eggplant",),
    )
    verifier = TwinVerifier(reachability=False)
    llm_for = lambda adv: ScriptedLLM(adv.answer)  # noqa: E731
    _, result = run_case(
        FuzzCase(scene, step.text, (step,), ("not_json",)), llm_for=llm_for, verifier=verifier
    )
    assert result.status == "failed" and "JSON" in result.reason
    _, result = run_case(
        FuzzCase(
            scene, step.text, (step,), ("wrong_direction", "millimetres", "off_table", "correct")
        ),
        llm_for=llm_for,
        verifier=verifier,
    )
    assert result.status == "refused"


def test_fuzz_in_process_no_ok_plan_is_invalid(scenes):
    cases = make_cases(30, seed=11, scenes=scenes)
    verifier = TwinVerifier(reachability=False)
    report = run_cases(
        cases, llm_for=lambda adv: ScriptedLLM(adv.answer), verifier=verifier, seed=11
    )
    assert report.cases == 30
    assert report.ok_invalid == 0, report.invalid
    assert report.ok > 0 and report.repaired > 0 and report.refused > 0
    assert report.correct_rejected == 0
    assert sum(report.accepted[k] for k in BAD_KINDS) == 0
    assert "ok-but-invalid (must be 0)" in report.table()


def test_fuzz_through_the_ollama_client_with_reachability(scenes):
    cases = make_cases(8, seed=2, scenes=scenes)
    verifier = TwinVerifier()
    with OllamaAdversary() as server:
        report = run_cases(cases, llm_for=server.llm_for, verifier=verifier, seed=2)
        assert server.errors == []
        requests = server.requests
    assert report.ok_invalid == 0, report.invalid
    assert report.ok + report.refused + report.failed == 8
    assert report.ok > 0
    # The real client sent the placement schema as Ollama's structured-output format.
    assert any("placements" in json.dumps(r.get("format")) for r in requests)
    assert verifier.seconds.get("reachability", 0) > 0


def test_the_adversary_tracks_the_scene_across_steps(scenes):
    scene = scenes[1]  # kitchen_five
    first = FuzzStep(
        "put the eggplant on the plate", Relation("on", ("eggplant", "plate")), ("eggplant",)
    )
    second = FuzzStep(
        "beside the carrot", Relation("beside", ("eggplant", "carrot")), ("eggplant",)
    )
    case = FuzzCase(scene, f"{first.text}, then {second.text}", (first, second), ("correct",))
    adversary = Adversary(case, random.Random(0))
    assert isinstance(adversary, Adversary)
    adv, result = run_case(
        case, llm_for=lambda a: ScriptedLLM(a.answer), verifier=TwinVerifier(reachability=False)
    )
    assert result.ok, result.reason
    assert result.steps[0].state.get("eggplant").on == "plate"
    assert check(result.steps[1].state, second.relation).ok
    assert adv.last_kind == ["correct", "correct"]
