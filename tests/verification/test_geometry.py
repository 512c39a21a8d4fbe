"""The Drake geometry check and TwinVerifier on hand-built proposals (no reachability)."""

import math

import pytest

from twin.pipeline import apply_placements
from twin.plan import Move, ParsedClause, StepProposal
from twin.relations import Relation
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.verification import TwinVerifier
from twin.verification.geometry import GeometryTwin, geometry_problems


def _scene() -> Scene:
    return Scene(
        name="t",
        workspace=Workspace(0.70, 0.50),
        objects=(
            ObjectState(
                "eggplant",
                "eggplant",
                "ellipsoid",
                (0.20, 0.07, 0.06),
                Pose2(-0.18, -0.08, math.radians(30)),
            ),
            ObjectState(
                "plate", "plate", "cylinder", (0.22, 0.22, 0.02), Pose2(0.05, 0.02), support=True
            ),
            ObjectState("box", "box", "box", (0.06, 0.06, 0.08), Pose2(0.25, -0.15)),
            ObjectState("cup", "cup", "cylinder", (0.08, 0.06, 0.10), Pose2(-0.25, 0.15)),
        ),
    )


@pytest.fixture(scope="module")
def verifier():
    return TwinVerifier(reachability=False)


def _verify(verifier, scene, placements, relations=(), moved=None):
    proposal = StepProposal(clause="c", placements=tuple(placements))
    after = apply_placements(scene, proposal.placements)
    parsed = ParsedClause("c", tuple(relations), tuple(moved or (p.id for p in placements)))
    return {
        c.name: c
        for c in verifier.verify(before=scene, after=after, proposal=proposal, parsed=parsed)
    }


def test_a_correct_placement_passes_every_check(verifier):
    s = _scene()
    checks = _verify(
        verifier,
        s,
        [Move("eggplant", Pose2(0.05, 0.02, 0.5), on="plate")],
        [Relation("on", ("eggplant", "plate"))],
    )
    assert {"sanity", "instruction", "validity", "geometry"} <= set(checks)
    assert all(c.ok for c in checks.values()), checks


def test_interpenetration_is_refused_with_its_depth(verifier):
    s = _scene()
    checks = _verify(
        verifier,
        s,
        [Move("eggplant", Pose2(0.10, 0.02, 0.0))],
        [Relation("right_of", ("eggplant", "plate"))],
    )
    g = checks["geometry"]
    assert not g.ok
    assert "interpenetrates plate" in g.detail and "cm" in g.detail
    assert "to the right of plate" in g.detail  # the hint an LLM can act on


def test_clearance_below_5_mm_is_refused_but_7_mm_passes():
    s = _scene()
    twin = GeometryTwin(s)
    box = s.get("box")
    # The box's left face at 3 mm from the plate's rim (the plate's edge is at x = 0.16).
    near = s.replaced(box.moved(Pose2(0.16 + 0.003 + 0.03, 0.02)))
    problems, least = geometry_problems(near, moved=["box"], twin=twin)
    assert any("only 3.0 mm from plate" in p for p in problems), problems
    assert least == pytest.approx(0.003, abs=2e-4)
    clear = s.replaced(box.moved(Pose2(0.16 + 0.007 + 0.03, 0.02)))
    problems, least = geometry_problems(clear, moved=["box"], twin=twin)
    assert problems == [] and least == pytest.approx(0.007, abs=2e-4)


def test_pairs_that_the_step_does_not_touch_are_not_judged():
    # The initial scene has the cup 2 mm from the box; moving the eggplant is still fine.
    s = _scene()
    s = s.replaced(s.get("cup").moved(Pose2(0.25 - 0.03 - 0.04 - 0.002, -0.15)))
    twin = GeometryTwin(s)
    after = s.replaced(s.get("eggplant").moved(Pose2(-0.2, 0.1, 0.0)))
    problems, _ = geometry_problems(after, moved=["eggplant"], twin=twin)
    assert problems == []
    problems, _ = geometry_problems(after, moved=["cup"], twin=twin)
    assert problems and "from box" in problems[0]


def test_sticking_out_of_the_workspace_names_the_edge():
    s = _scene()
    twin = GeometryTwin(s)
    after = s.replaced(s.get("box").moved(Pose2(0.0, -0.25 - 0.02)))
    problems, _ = geometry_problems(after, moved=["box"], twin=twin)
    assert len(problems) == 1 and "front (-y) edge by 5.0 cm" in problems[0]
    # Within the SPEC's 5 mm tolerance it is inside.
    after = s.replaced(s.get("box").moved(Pose2(0.0, -0.25 + 0.03 - 0.004)))
    assert geometry_problems(after, moved=["box"], twin=twin)[0] == []


def test_put_on_a_non_support_or_off_its_centre_is_refused(verifier):
    s = _scene()
    # Nothing rests on an eggplant (a box is stackable, a round vegetable is not).
    checks = _verify(verifier, s, [Move("box", Pose2(-0.18, -0.08, 0.0), on="eggplant")])
    assert not checks["geometry"].ok and "eggplant" in checks["geometry"].detail
    checks = _verify(verifier, s, [Move("box", Pose2(0.20, 0.02, 0.0), on="plate")])
    assert not checks["geometry"].ok and "centre is not over it" in checks["geometry"].detail


def test_an_object_too_large_for_its_support_is_refused():
    big = ObjectState("tray", "tray", "box", (0.40, 0.30, 0.03), Pose2(-0.10, 0.0))
    cup = ObjectState(
        "saucer", "saucer", "cylinder", (0.10, 0.10, 0.01), Pose2(0.25, 0.0), support=True
    )
    s = Scene("t", Workspace(0.70, 0.50), (big, cup))
    twin = GeometryTwin(s)
    after = s.replaced(big.moved(Pose2(0.20, 0.0), on="saucer"))
    problems, _ = geometry_problems(after, moved=["tray"], twin=twin)
    assert any("does not fit on saucer" in p for p in problems), problems
    # A carrot 1.4x the plate's width, centred on it: allowed (footprint overhangs).
    carrot = ObjectState("carrot", "carrot", "ellipsoid", (0.14, 0.03, 0.03), Pose2(-0.2, 0.0))
    s2 = Scene("t", Workspace(0.70, 0.50), (carrot, cup))
    after = s2.replaced(carrot.moved(Pose2(0.25, 0.0), on="saucer"))
    assert geometry_problems(after, moved=["carrot"], twin=GeometryTwin(s2))[0] == []


def test_a_support_moved_from_under_an_object_is_refused():
    s = _scene()
    egg = s.get("eggplant").moved(Pose2(0.05, 0.02, 0.0), on="plate")
    s = s.replaced(egg)
    twin = GeometryTwin(s)
    after = s.replaced(s.get("plate").moved(Pose2(-0.2, 0.12)))
    problems, _ = geometry_problems(after, moved=["plate"], twin=twin)
    assert any("eggplant" in p and "not over it" in p for p in problems), problems


def test_two_objects_on_one_plate_must_not_touch():
    s = _scene()
    twin = GeometryTwin(s)
    after = s.replaced(
        s.get("eggplant").moved(Pose2(0.05, 0.06, 0.0), on="plate"),
        s.get("box").moved(Pose2(0.05, 0.02, 0.0), on="plate"),
    )
    problems, _ = geometry_problems(after, moved=["eggplant", "box"], twin=twin)
    assert any("interpenetrates" in p for p in problems), problems


def test_elliptic_cylinders_use_their_real_outline():
    # The cup is 8 x 6 cm: along y its rim is 3 cm from its centre, not 4.
    s = _scene()
    twin = GeometryTwin(s)
    cup = s.get("cup")
    box = s.get("box")
    after = s.replaced(box.moved(Pose2(cup.pose.x, cup.pose.y - 0.03 - 0.03 - 0.01)))
    problems, least = geometry_problems(after, moved=["box"], twin=twin)
    assert problems == [] and least == pytest.approx(0.01, abs=1e-3)


def test_the_geometry_twin_is_reused_for_one_set_of_objects():
    v = TwinVerifier(reachability=False)
    s = _scene()
    for x in (-0.1, 0.0, 0.1):
        _verify(v, s, [Move("box", Pose2(x, -0.18, 0.0))])
    assert v.geometry_builds == 1 and v.calls == 3
    other = Scene("u", s.workspace, s.objects[:2])
    _verify(v, other, [Move("eggplant", Pose2(-0.2, 0.1, 0.0))])
    assert v.geometry_builds == 2
