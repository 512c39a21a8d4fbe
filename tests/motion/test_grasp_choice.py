"""Grasp candidates chosen with the scene: flat objects, a plate, a close neighbour, refusals."""

import math

import numpy as np
import pytest

from tests.support import moves_plan
from twin.errors import PlanningError
from twin.motion.choice import GraspRefusal, grasp_options
from twin.motion.grasp import grasp_candidates
from twin.scene import ObjectState, Pose2, Scene, Workspace


def _scene(*objs) -> Scene:
    return Scene("t", Workspace(0.70, 0.50), objs)


def _plan(scene, oid, goal, on=None):
    return moves_plan(scene, [(oid, goal, on)])


def _run(scene, oid, goal, on=None):
    from twin.execution.sim import SimExecutor
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    motion = plan_motion(build_station(scene), _plan(scene, oid, goal, on))
    result = SimExecutor().execute(motion, scene=scene)
    return motion, result


def _pose_error(result, oid, goal):
    got = result.final.get(oid).pose
    d = math.hypot(got.x - goal.x, got.y - goal.y)
    # A box's yaw is defined modulo 180 deg.
    dyaw = abs((got.yaw - goal.yaw + math.pi / 2) % math.pi - math.pi / 2)
    return d, math.degrees(dyaw)


def _options(scene, oid, goal, on=None):
    from twin.motion.model import CollisionModel
    from twin.station import build_station

    station = build_station(scene)
    return station, grasp_options(
        station,
        scene,
        scene.get(oid),
        goal,
        on=on,
        q_start=np.asarray(station.cell.look_q, float),
        collisions=CollisionModel(station),
    )


def test_a_flat_object_on_the_table_is_picked_and_placed_in_simulation():
    # A phone, 9 mm thick: the fingertips come down to 3 mm above the table.
    phone = ObjectState("phone", "phone", "box", (0.15, 0.075, 0.009), Pose2(-0.15, -0.10, 0.4))
    goal = Pose2(0.15, 0.05, -0.3)
    motion, result = _run(_scene(phone), "phone", goal)
    (pick,) = motion.picks
    tips = pick.keyframe("grasp").X_TG.translation()[2] - 0.015
    assert tips == pytest.approx(0.005, abs=5e-4)  # 5 mm above the table: 4 mm of side held
    assert result.completed and result.collision_free, result.contacts
    d, dyaw = _pose_error(result, "phone", goal)
    assert d < 0.01 and dyaw < 5.0


def test_a_flat_object_is_put_onto_a_plate_in_simulation():
    plate = ObjectState(
        "plate", "plate", "cylinder", (0.24, 0.24, 0.02), Pose2(0.10, 0.05), support=True
    )
    knife = ObjectState("knife", "knife", "box", (0.20, 0.02, 0.012), Pose2(-0.18, -0.12, 0.2))
    goal = Pose2(0.10, 0.05, 0.5)
    motion, result = _run(_scene(plate, knife), "knife", goal, on="plate")
    assert result.completed and result.collision_free, result.contacts
    assert result.final.get("knife").on == "plate"
    d, dyaw = _pose_error(result, "knife", goal)
    assert d < 0.01 and dyaw < 5.0


def test_an_object_2_cm_from_a_neighbour_on_one_side_is_taken_the_other_way():
    # Both axes fit the stroke; a tall neighbour 2 cm off the block's width side leaves
    # the fingers no room there (17 mm of open finger + padding), so they close along
    # its length instead, and the pick and place go through.
    block = ObjectState("block", "block", "box", (0.09, 0.05, 0.04), Pose2(-0.10, -0.05))
    wall = ObjectState(
        "wall", "wall", "box", (0.16, 0.04, 0.10), Pose2(-0.10, -0.05 + 0.025 + 0.012 + 0.02)
    )
    goal = Pose2(0.15, -0.10, 0.0)
    _, options = _options(_scene(block, wall), "block", goal)
    assert options[0].grasp.axis == "x"  # across the 90 mm length, away from the wall
    assert all(o.grasp.axis == "x" or o.pad_clearance_m > 0.004 for o in options)


def test_a_crowded_object_is_refused_naming_the_neighbour_and_the_pick():
    from twin.motion.witness import obstacles_at

    cube = ObjectState("cube", "cube", "box", (0.04, 0.04, 0.04), Pose2(-0.10, -0.05))
    walls = [
        ObjectState(f"w{i}", "wall", "box", (0.03, 0.03, 0.12), Pose2(-0.10 + dx, -0.05 + dy))
        for i, (dx, dy) in enumerate([(0.04, 0.0), (-0.04, 0.0), (0.0, 0.04), (0.0, -0.04)])
    ]
    scene = _scene(cube, *walls)
    goal = Pose2(0.15, -0.10, 0.0)
    with pytest.raises(GraspRefusal) as e:
        _options(scene, "cube", goal)
    f = e.value.failure
    assert f.phase == "pick" and f.obstacle in {w.id for w in walls}, f
    assert "picking it" in str(e.value) and f"'{f.obstacle}'" in str(e.value)
    assert "no placement" in str(e.value)  # what would help: not another goal
    # The station's own plant sees the same obstacle in that configuration.
    from twin.station import build_station

    assert f.obstacle in obstacles_at(build_station(scene), scene, f, goal=goal, on=None)


@pytest.mark.parametrize(
    "size, words",
    [((0.12, 0.08, 0.003), "3 mm thin"), ((0.15, 0.15, 0.05), "RG2 opens only 110 mm")],
    ids=["sheet", "wide_box"],
)
def test_an_object_no_grasp_can_hold_is_refused_before_any_planning_round(size, words):
    from twin.pipeline import plan_instruction
    from twin.plan import ParsedClause, ParsedInstruction
    from twin.relations import Relation
    from twin.verification import TwinVerifier

    thing = ObjectState("thing", "thing", "box", size, Pose2(-0.1, 0.0))
    scene = _scene(thing)
    with pytest.raises(PlanningError, match=words):
        grasp_candidates(thing)

    class Counting:
        name = "counting"
        calls = 0

        def propose(self, request):
            Counting.calls += 1
            raise AssertionError("no round may be spent on an object no grasp can hold")

    def parse(text, scene):
        clause = ParsedClause(text, (Relation("right_of", ("thing", "thing")),), ("thing",))
        return ParsedInstruction(text, (clause,))

    result = plan_instruction(
        scene, "move the thing", planner=Counting(), parse=parse, verifier=TwinVerifier()
    )
    assert result.status == "refused" and words in result.reason
    assert Counting.calls == 0
