"""Stacking plans: bottom-up order, what is on top moved first, containers, toppling refused."""

from __future__ import annotations

import math

import pytest

from tests.support import box
from twin.pipeline import plan_instruction
from twin.plan import ParsedClause, ParsedInstruction, Refusal, StepRequest
from twin.reasoning.offline import OfflinePlanner
from twin.reasoning.stacking import StackPlanner, handles
from twin.relations import Relation, holds
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.verification.factory import make_verifier
from twin.verification.stability import StabilityVerifier, stack_problems


def blocks(*extra):
    return Scene(
        "t",
        Workspace(0.7, 0.5),
        (
            box("red", -0.15, -0.05),
            box("green", 0.0, -0.10, (0.045, 0.045, 0.045)),
            box("blue", 0.15, 0.0, (0.04, 0.04, 0.04)),
            *extra,
        ),
    )


def clause(*rels, text="clause"):
    relations = tuple(Relation(r[0], tuple(r[1:])) for r in rels)
    moved = tuple(dict.fromkeys(r.args[0] for r in relations))
    return ParsedClause(text, relations, moved)


def request(scene, parsed):
    return StepRequest(scene=scene, clause=parsed.text, instruction=parsed.text, parsed=parsed)


def propose(scene, *rels):
    return OfflinePlanner().propose(request(scene, clause(*rels)))


def test_a_tower_is_built_bottom_up_whatever_the_order_said():
    # The instruction names the top first; the green block must be in place before it.
    p = propose(blocks(), ("on", "blue", "green"), ("on", "green", "red"))
    assert not isinstance(p, Refusal), p
    assert [x.id for x in p.placements] == ["green", "blue"]
    assert [x.on for x in p.placements] == ["red", "green"]
    red = blocks().get("red")
    assert all(
        (x.pose.x, x.pose.y) == pytest.approx((red.pose.x, red.pose.y)) for x in p.placements
    )


def test_what_rests_on_an_object_to_move_is_moved_aside_first_with_the_reason():
    plate = box("plate", 0.0, 0.15, (0.2, 0.2, 0.02), shape="cylinder", support=True)
    s = blocks(plate)
    s = s.replaced(s.get("blue").moved(Pose2(-0.15, -0.05), on="red"))
    p = propose(s, ("on", "red", "plate"))
    assert not isinstance(p, Refusal), p
    assert [a.id for a in p.moved_aside] == ["blue"]
    assert "blue was on red" in p.moved_aside[0].why
    assert p.moved_aside[0].on is None
    assert [x.id for x in p.placements] == ["red"]


def test_unstacking_takes_the_top_first():
    s = blocks()
    s = s.replaced(s.get("green").moved(Pose2(-0.15, -0.05), on="red"))
    s = s.replaced(s.get("blue").moved(Pose2(-0.15, -0.05), on="green"))
    p = propose(s, ("off", "green", "red"), ("off", "blue", "green"))
    assert not isinstance(p, Refusal), p
    assert [x.id for x in p.placements] == ["blue", "green"]
    after = s.replaced(*(s.get(x.id).moved(x.pose, on=x.on) for x in p.placements))
    assert holds(after, Relation("off", ("green", "red")))
    assert holds(after, Relation("off", ("blue", "green")))


def test_a_taken_top_is_cleared_for_the_new_object():
    s = blocks()
    s = s.replaced(s.get("blue").moved(Pose2(-0.15, -0.05), on="red"))
    p = propose(s, ("on", "green", "red"))
    assert not isinstance(p, Refusal), p
    assert [a.id for a in p.moved_aside] == ["blue"]


def test_wide_on_narrow_is_refused_before_anything_moves():
    plank = box("plank", 0.0, 0.15, (0.16, 0.04, 0.02))
    p = propose(blocks(plank), ("on", "plank", "blue"))
    assert isinstance(p, Refusal) and "too wide to stand on blue" in p.reason


def test_nothing_goes_on_an_ellipsoid():
    apple = box("apple", 0.0, 0.15, (0.07, 0.07, 0.07), shape="ellipsoid")
    p = propose(blocks(apple), ("on", "blue", "apple"))
    assert isinstance(p, Refusal) and "apple" in p.reason


def test_a_container_takes_only_what_fits_inside_its_rim():
    bowl = box("bowl", 0.15, 0.12, (0.12, 0.12, 0.05), shape="cylinder", container=True)
    s = blocks(bowl)
    ok = propose(s, ("on", "red", "bowl"))
    assert not isinstance(ok, Refusal), ok
    long_box = box("long", -0.2, 0.15, (0.14, 0.04, 0.03))
    no = propose(blocks(bowl, long_box), ("on", "long", "bowl"))
    assert isinstance(no, Refusal) and "does not fit inside bowl's rim" in no.reason


def test_the_fingers_must_clear_the_walls_at_release():
    # The block fits inside the 8 cm rim, but the open fingers around it do not.
    mug = box("mug", 0.15, 0.12, (0.09, 0.09, 0.09), shape="cylinder", container=True)
    p = propose(blocks(mug), ("on", "red", "mug"))
    assert isinstance(p, Refusal) and "fingers" in p.reason and "walls" in p.reason


def test_handles_only_stacking_clauses():
    plate = box("plate", 0.0, 0.15, (0.2, 0.2, 0.02), shape="cylinder", support=True)
    s = blocks(plate)
    assert handles(request(s, clause(("on", "red", "blue"))))
    assert handles(request(s, clause(("off", "red", "blue"))))
    assert not handles(request(s, clause(("on", "red", "plate"))))
    assert not handles(request(s, clause(("left_of", "red", "plate"))))


def test_a_plain_relation_with_a_stack_in_one_clause_uses_the_fallback():
    plate = box("plate", 0.0, 0.15, (0.2, 0.2, 0.02), shape="cylinder", support=True)
    p = OfflinePlanner().propose(
        request(blocks(plate), clause(("left_of", "red", "plate"), ("on", "blue", "red")))
    )
    assert not isinstance(p, Refusal), p
    assert [x.id for x in p.placements] == ["red", "blue"]
    assert StackPlanner().propose(
        request(blocks(plate), clause(("left_of", "red", "plate"), ("on", "blue", "red")))
    ) == Refusal(
        "red to the left of plate cannot be planned together with stacking in one clause; "
        "say it as a separate clause ('..., then ...')"
    )


def test_com_outside_the_base_is_a_stability_problem():
    s = blocks()
    leaning = s.replaced(s.get("green").moved(Pose2(-0.15 + 0.02, -0.05), on="red"))
    assert any("centre of mass" in p for p in stack_problems(leaning))
    centred = s.replaced(s.get("green").moved(Pose2(-0.15, -0.05), on="red"))
    assert stack_problems(centred) == []


def test_the_stability_verifier_simulates_the_stack():
    s = blocks()
    centred = s.replaced(s.get("green").moved(Pose2(-0.15, -0.05), on="red"))
    p = propose(s, ("on", "green", "red"))
    (ok,) = StabilityVerifier().verify(before=s, after=centred, proposal=p, parsed=clause())
    assert ok.ok and "in simulation" in ok.detail
    leaning = s.replaced(s.get("green").moved(Pose2(-0.15 + 0.03, -0.05), on="red"))
    (bad,) = StabilityVerifier().verify(before=s, after=leaning, proposal=p, parsed=clause())
    assert not bad.ok


def plan_tower(scene):
    # "red, green, blue" as a tower, through the pipeline and the twin's verifier.
    parsed = clause(("on", "green", "red"), ("on", "blue", "green"), text="tower")
    return plan_instruction(
        scene,
        "tower",
        planner=OfflinePlanner(),
        parse=lambda text, scene: ParsedInstruction(text, (parsed,)),
        verifier=make_verifier("twin"),
    )


def test_a_tower_plan_passes_the_twin_verifier():
    result = plan_tower(blocks())
    assert result.status == "ok", result.reason
    (step,) = result.steps
    assert {c.name for c in step.checks} >= {"stability", "reachability", "geometry"}
    state = {e["id"]: e for e in step.state.to_state()}
    assert state["blue"]["on"] == "green" and state["blue"]["z"] == pytest.approx(0.095)


def test_a_round_container_has_round_walls():
    # 7 x 7 cm fits the bowl's 10 cm square footprint (the SPEC's rim) but not its round
    # walls: the corners would be 5 cm from the centre, the wall 4.5 cm.
    bowl = box("bowl", 0.15, 0.12, (0.10, 0.10, 0.05), shape="cylinder", container=True)
    square = box("square", -0.2, 0.15, (0.07, 0.07, 0.03))
    p = propose(blocks(bowl, square), ("on", "square", "bowl"))
    assert isinstance(p, Refusal) and "does not fit inside bowl's rim" in p.reason


def test_a_stacked_yaw_stays_within_a_half_turn():
    s = blocks()
    s = s.replaced(s.get("red").moved(Pose2(-0.15, -0.05, math.radians(170.0))))
    s = s.replaced(s.get("green").moved(Pose2(0.0, -0.10, math.radians(-100.0))))
    p = propose(s, ("on", "green", "red"))
    assert not isinstance(p, Refusal), p
    assert -math.pi < p.placements[0].pose.yaw <= math.pi


def test_an_upright_pear_stands_where_the_scene_has_it_on_the_table_and_in_a_basket():
    from twin.verification.stability_sim import settle_stacks

    pear = ObjectState("pear", "pear", "ellipsoid", (0.07, 0.065, 0.09), Pose2(0.1, 0.0))
    basket = ObjectState(
        "basket", "basket", "box", (0.20, 0.15, 0.06), Pose2(-0.1, 0.0), container=True
    )
    on_table = Scene("t", Workspace(0.7, 0.5), (pear, basket))
    in_basket = on_table.replaced(pear.moved(Pose2(-0.1, 0.0), on="basket"))
    for scene in (on_table, in_basket):
        drift = settle_stacks(scene, ["basket", "pear"]).drift
        moved, turned = drift["pear"]
        assert moved < 0.005 and turned < 2.0, (scene.get("pear").on, drift)


def test_an_ellipsoid_rests_on_a_small_base_not_a_flat_bottom():
    from twin.objects import rest_points

    pear = ObjectState("pear", "pear", "ellipsoid", (0.07, 0.065, 0.09), Pose2(0.0, 0.0))
    ring = rest_points(pear)
    assert len(ring) >= 3
    # Well inside the outline (a tilted pear still falls), at its lowest point.
    assert max(math.hypot(x, y) for x, y, _ in ring) < 0.5 * 0.035
    assert all(z == pytest.approx(-0.045, abs=0.002) for *_, z in ring)


def test_a_tower_whose_top_block_sits_on_its_base_takes_it_off_first():
    # blue rests on red; the tower red, green, blue needs red's top free for green.
    s = blocks()
    s = s.replaced(s.get("blue").moved(Pose2(-0.15, -0.05), on="red"))
    result = plan_tower(s)
    assert result.status == "ok", result.reason
    (step,) = result.steps
    assert [a.id for a in step.moved_aside] == ["blue"]
    assert step.moved_aside[0].on is None
    assert "its own place after" in step.moved_aside[0].why
    assert [m.id for m in step.moves] == ["green", "blue"]
    state = {e["id"]: e for e in step.state.to_state()}
    assert state["blue"]["on"] == "green" and state["green"]["on"] == "red"


def test_an_own_object_is_moved_aside_only_when_it_must_come_off_first():
    from twin.plan import Move, MovedAside, StepProposal
    from twin.verification.sanity import aside_problem

    s = blocks()
    # green's goal is on red; blue (also the clause's own) stands on the table: no reason
    # to move it aside before its own placement.
    proposal = StepProposal(
        clause="c",
        placements=(
            Move("green", Pose2(-0.15, -0.05), "red"),
            Move("blue", Pose2(-0.15, -0.05), "green"),
        ),
        moved_aside=(MovedAside(id="blue", pose=Pose2(0.2, 0.15), on=None, why="w"),),
    )
    problem = aside_problem(s, proposal, concerned=["green", "blue"])
    assert problem and "one of the instruction's objects" in problem
    on_red = s.replaced(s.get("blue").moved(Pose2(-0.15, -0.05), on="red"))
    assert aside_problem(on_red, proposal, concerned=["green", "blue"]) is None


def test_a_tower_built_part_way_is_finished_without_moving_what_already_stands():
    # As a closed-loop re-plan sees it: green already on red, blue still on the table.
    s = blocks()
    s = s.replaced(s.get("green").moved(Pose2(-0.15, -0.05), on="red"))
    p = propose(s, ("on", "green", "red"), ("on", "blue", "green"))
    assert not isinstance(p, Refusal), p
    assert [x.id for x in p.placements] == ["blue"] and not p.moved_aside
    # Green on red and blue on green already: the order is not circular, only blue moves.
    s2 = s.replaced(s.get("blue").moved(Pose2(-0.15, -0.05), on="green"))
    white = box("white", 0.15, 0.15, (0.035, 0.035, 0.035))
    s2 = s2.replaced(white) if s2.has("white") else Scene("t", s2.workspace, (*s2.objects, white))
    p = propose(s2, ("on", "green", "red"), ("on", "blue", "green"), ("on", "white", "blue"))
    assert not isinstance(p, Refusal), p
    assert [x.id for x in p.placements] == ["white"]


def test_a_pair_standing_on_a_base_that_moves_is_built_again_up_there():
    # Issue 23 ("make a tower with the three boxes", the small box already on the middle
    # one): the middle one goes on the big one, so the small one comes off first, then
    # back onto it; not a circular order, not left behind on the table.
    s = blocks()
    s = s.replaced(s.get("blue").moved(Pose2(0.0, -0.10), on="green"))
    p = propose(s, ("on", "green", "red"), ("on", "blue", "green"))
    assert not isinstance(p, Refusal), p
    assert [a.id for a in p.moved_aside] == ["blue"]
    assert [(x.id, x.on) for x in p.placements] == [("green", "red"), ("blue", "green")]
