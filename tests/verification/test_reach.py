"""Reachability on the twin: RG2 stroke and UR5e IK of each pick and place."""

import pytest

from twin.pipeline import apply_placements
from twin.plan import Move, ParsedClause, StepProposal
from twin.relations import Relation
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.verification import TwinVerifier


@pytest.fixture(scope="module")
def verifier():
    return TwinVerifier()


_CELL_WORKSPACE = Workspace(0.70, 0.50)


def _plate_and(*objs, workspace=_CELL_WORKSPACE) -> Scene:
    plate = ObjectState(
        "plate", "plate", "cylinder", (0.22, 0.22, 0.02), Pose2(0.05, 0.02), support=True
    )
    return Scene("t", workspace, (plate, *objs))


def _checks(verifier, scene, placement, relation):
    proposal = StepProposal(clause="c", placements=(placement,))
    after = apply_placements(scene, proposal.placements)
    parsed = ParsedClause("c", (relation,), (placement.id,))
    return {
        c.name: c
        for c in verifier.verify(before=scene, after=after, proposal=proposal, parsed=parsed)
    }


def test_a_pick_and_place_in_the_workspace_is_reachable(verifier):
    egg = ObjectState(
        "eggplant", "eggplant", "ellipsoid", (0.20, 0.07, 0.06), Pose2(-0.18, -0.12, 0.5)
    )
    s = _plate_and(egg)
    checks = _checks(
        verifier,
        s,
        Move("eggplant", Pose2(0.05, 0.02, 0.5), on="plate"),
        Relation("on", ("eggplant", "plate")),
    )
    assert {"instruction", "validity", "geometry", "reachability"} <= set(checks)
    r = checks["reachability"]
    assert r.ok, r.detail
    assert "70 mm" in r.detail and "IK solved" in r.detail


def test_an_object_wider_than_the_rg2_stroke_both_ways_is_refused(verifier):
    crate = ObjectState("crate", "crate", "box", (0.15, 0.15, 0.08), Pose2(-0.2, 0.12))
    s = _plate_and(crate)
    checks = _checks(
        verifier,
        s,
        Move("crate", Pose2(-0.2, -0.14, 0.0)),
        Relation("in_front_of", ("crate", "crate")),
    )
    # The relation is ill-formed on purpose: reachability runs only when the rest passes.
    assert "reachability" not in checks
    checks = _checks(
        verifier,
        s,
        Move("crate", Pose2(0.26, 0.02, 0.0)),
        Relation("right_of", ("crate", "plate")),
    )
    r = checks["reachability"]
    assert not r.ok and "RG2 opens only 110 mm" in r.detail and "150 x 150 mm" in r.detail


def test_a_box_that_fits_along_its_length_is_grasped_that_way(verifier):
    slab = ObjectState("slab", "slab", "box", (0.09, 0.14, 0.03), Pose2(-0.2, 0.12))
    s = _plate_and(slab)
    r = _checks(
        verifier,
        s,
        Move("slab", Pose2(-0.22, -0.10, 0.0)),
        Relation("left_of", ("slab", "plate")),
    )["reachability"]
    assert r.ok and "90 mm" in r.detail


def test_a_placement_beyond_the_arms_reach_is_refused():
    # A larger workspace than the cell's: its front-left corner is about 1 m from the base.
    v = TwinVerifier()
    ws = Workspace(1.10, 0.90)
    cup = ObjectState("cup", "cup", "cylinder", (0.07, 0.07, 0.09), Pose2(-0.10, 0.10))
    s = _plate_and(cup, workspace=ws)
    checks = _checks(
        v, s, Move("cup", Pose2(-0.50, -0.40, 0.0)), Relation("far_from", ("cup", "plate"))
    )
    assert checks["geometry"].ok and checks["instruction"].ok
    r = checks["reachability"]
    assert not r.ok and "cannot reach the pre-place pose of 'cup'" in r.detail
    # The same cup near the robot is fine, on the same (reused) station.
    checks = _checks(
        v, s, Move("cup", Pose2(-0.20, 0.15, 0.0)), Relation("left_of", ("cup", "plate"))
    )
    assert checks["reachability"].ok, checks["reachability"].detail
    assert v._reach.builds == 1


def test_the_open_fingers_must_pass_the_neighbours_at_the_place(verifier):
    # The brick is grasped across its 7 cm width (along T's y at yaw 0), at its centre or
    # off-centre; the block, as long as the brick, has its front face at y = 0.095.
    egg = ObjectState("eggplant", "brick", "box", (0.20, 0.07, 0.06), Pose2(-0.18, -0.12))
    block = ObjectState("block", "block", "box", (0.22, 0.05, 0.05), Pose2(-0.19, 0.12))
    s = _plate_and(egg, block)
    near = Relation("in_front_of", ("eggplant", "block"))
    tight = _checks(verifier, s, Move("eggplant", Pose2(-0.18, 0.095 - 0.005 - 0.035)), near)
    assert tight["geometry"].ok  # 5 mm is clear of the block ...
    r = tight["reachability"]
    # ... but not for a finger: Drake's collision pair names the block, at the place.
    assert not r.ok and "placing it" in r.detail and "finger would hit 'block'" in r.detail
    assert "farther from 'block'" in r.detail
    # The same failure as data, for the planners and making room.
    f = r.finding
    assert (f.object_id, f.reason, f.phase, f.obstacle) == (
        "eggplant",
        "collision",
        "place",
        "block",
    )
    assert f.robot_part.startswith("gripper:") and f.blocking == ("block",) and f.open_gripper_hit
    roomy = _checks(verifier, s, Move("eggplant", Pose2(-0.18, 0.095 - 0.03 - 0.035)), near)
    assert roomy["reachability"].ok, roomy["reachability"].detail
    assert "fingers and the carried object clear everything" in roomy["reachability"].detail


def test_a_yaw_that_aborts_drakes_collision_checker_is_handled():
    # SceneGraphCollisionChecker aborts the process (a C++ assertion, not an exception)
    # when the plant's default quaternion does not survive interpolation bit for bit,
    # as for this tray's yaw; run it in a child process so that a regression fails here.
    import subprocess
    import sys

    code = (
        "from twin.scene import ObjectState, Pose2, Scene, Workspace\n"
        "from twin.verification.reach import ReachabilityChecker\n"
        "tray = ObjectState('tray', 'tray', 'box', (0.26, 0.18, 0.02), "
        "Pose2(-0.0226, 0.0571, -0.8726065511383346), support=True)\n"
        "s = Scene('t', Workspace(0.70, 0.50), (tray,))\n"
        "r = ReachabilityChecker()\n"
        "r.model_for(r.station_for(s))\n"
        "print('built')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and "built" in out.stdout, out.stderr[-500:]
