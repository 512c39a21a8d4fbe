"""make_verifier's names, and the sanity check ahead of whatever verifier a plan is given."""

import math

import pytest

from twin.errors import ConfigError
from twin.pipeline import apply_placements, plan_instruction
from twin.plan import Move, ParsedClause, ParsedInstruction, StepProposal
from twin.relations import Relation
from twin.scene import Pose2, load_scene
from twin.verification import (
    AcceptFirstVerifier,
    RelationVerifier,
    SanityFirst,
    TwinVerifier,
    make_verifier,
    with_sanity,
)

SCENE = "examples/scenes/eggplant_and_plate.yaml"
RIGHT = ParsedClause(
    "put the eggplant to the right of the plate",
    (Relation("right_of", ("eggplant", "plate")),),
    ("eggplant",),
)


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENE)


def _names(verifier, scene, *placements):
    proposal = StepProposal(RIGHT.text, tuple(placements), RIGHT.relations)
    known = [p for p in placements if scene.has(p.id)]
    after = apply_placements(scene, known)
    checks = verifier.verify(before=scene, after=after, proposal=proposal, parsed=RIGHT)
    return [c.name for c in checks], checks


RIGHT_OF_PLATE = Move("eggplant", Pose2(0.27, 0.02, math.radians(90)))


def test_each_name_gives_its_checks_in_order(scene):
    twin, _ = _names(make_verifier("twin", reachability=False), scene, RIGHT_OF_PLATE)
    assert twin == ["sanity", "instruction", "validity", "geometry", "margin"]
    assert isinstance(make_verifier("auto"), TwinVerifier)
    relations, checks = _names(make_verifier("relations"), scene, RIGHT_OF_PLATE)
    assert relations == ["sanity", "instruction", "validity"] and all(c.ok for c in checks)
    none, checks = _names(make_verifier("none"), scene, RIGHT_OF_PLATE)
    assert none == ["sanity", "unverified"] and all(c.ok for c in checks)


def test_an_unknown_name_is_a_config_error_naming_the_valid_ones():
    with pytest.raises(ConfigError, match="unknown verifier 'drake'.*twin, relations, none"):
        make_verifier("drake")


@pytest.mark.parametrize("name", ["twin", "relations", "none"])
def test_an_insane_reply_stops_at_the_sanity_check(scene, name):
    ghost = Move("banana", Pose2(0.1, 0.1, 0.0))
    verifier = make_verifier(name, reachability=False)
    names, checks = _names(verifier, scene, ghost)
    assert names == ["sanity"] and "'banana' is not an object" in checks[0].detail
    millimetres = Move("eggplant", Pose2(270.0, 20.0, 0.0))
    names, checks = _names(verifier, scene, millimetres)
    assert names == ["sanity"] and "millimetres" in checks[0].detail


def test_with_sanity_wraps_only_a_verifier_that_does_not_check_sanity_itself():
    bare = RelationVerifier()
    wrapped = with_sanity(bare)
    assert isinstance(wrapped, SanityFirst) and wrapped.verifier is bare
    assert with_sanity(wrapped) is wrapped
    twin = TwinVerifier(reachability=False)
    assert with_sanity(twin) is twin


def test_a_plan_given_a_bare_verifier_still_refuses_an_unknown_object(scene):
    class Ghost:
        name = "ghost"

        def propose(self, request):
            return StepProposal(request.clause, (Move("banana", Pose2(0.1, 0.1)),))

    def parse(text, scene):
        return ParsedInstruction(text, (RIGHT,))

    result = plan_instruction(
        scene, RIGHT.text, planner=Ghost(), parse=parse, verifier=AcceptFirstVerifier()
    )
    assert result.status == "refused" and not result.steps
    rounds = result.extra["rejected"]["rounds"]
    assert len(rounds) == 3
    assert all(r["failed"][0]["check"] == "sanity" for r in rounds)
