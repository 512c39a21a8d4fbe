"""The robot keeps the cell's measured position error (models/cell.yaml
``verification.position_error_m``) from a neighbour at the grasp, place and release: a
grasp collision-free by only the checker's 2 mm padding is no grasp (robustness runs: a
finger planned 2.5 mm from a stapler touched it under the error budget)."""

import numpy as np
import pytest

from twin.motion.choice import GraspRefusal, grasp_options
from twin.scene import ObjectState, Pose2, Scene, Workspace

GOAL = Pose2(-0.10, 0.0, 0.0)
CUBE = ObjectState("cube", "block", "box", (0.04, 0.04, 0.04), Pose2(0.15, -0.10, 0.0))


def _walls(gap: float) -> tuple[ObjectState, ObjectState]:
    # 5 cm boxes (under the housing, over the fingertips) beside the goal on its +x and +y sides, ``gap`` from the cube's faces
    # there: whichever axis the fingers close along, one finger stands between the cube
    # and a box.
    half = 0.02 + gap + 0.03
    east = ObjectState("east", "box", "box", (0.06, 0.08, 0.05), Pose2(GOAL.x + half, GOAL.y, 0))
    north = ObjectState("north", "box", "box", (0.08, 0.06, 0.05), Pose2(GOAL.x, GOAL.y + half, 0))
    return east, north


def _options(scene: Scene, **kw):
    from twin.motion.model import CollisionModel
    from twin.station import build_station

    station = build_station(scene)
    return grasp_options(
        station,
        scene,
        scene.get("cube"),
        GOAL,
        on=None,
        q_start=np.asarray(station.cell.look_q, float),
        collisions=CollisionModel(station),
        **kw,
    )


def test_a_place_whose_fingers_come_within_the_error_budget_of_a_neighbour_is_refused():
    # 18.5 mm from the cube: the fingers at the release (opened 2-5 mm each side) are
    # collision-free at the checker's 2 mm padding but 1.5-4.5 mm from a box.
    scene = Scene("t", Workspace(0.70, 0.50), (CUBE, *_walls(0.0185)))
    assert _options(scene, margin_m=0.0)  # what the 2 mm padding alone accepted
    with pytest.raises(GraspRefusal) as e:
        _options(scene)
    f = e.value.failure
    assert f.reason == "margin" and f.phase == "place"
    assert f.obstacle in ("east", "north") and f.robot_part.startswith("gripper:")
    assert f.clearance_m < f.margin_m == pytest.approx(0.006)
    assert "under the 6 mm" in str(e.value)


def test_a_place_with_the_budget_of_room_is_kept():
    scene = Scene("t", Workspace(0.70, 0.50), (CUBE, *_walls(0.025)))
    assert _options(scene)


def test_the_finding_of_a_margin_refusal_reads_as_a_collision_with_the_neighbour():
    from twin.verification.reach import finding_of

    scene = Scene("t", Workspace(0.70, 0.50), (CUBE, *_walls(0.0185)))
    with pytest.raises(GraspRefusal) as e:
        _options(scene)
    found = finding_of(e.value.failure)
    assert found.reason == "margin" and found.hits
    assert found.blocking == (found.obstacle,)
    numbers = dict(found.numbers)
    assert numbers["clearance_m"] < numbers["margin_m"]
