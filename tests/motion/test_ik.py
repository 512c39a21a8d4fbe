"""IK keyframes of a pick-and-place reach their TCP poses (checked by forward kinematics)."""

import math

import numpy as np
import pytest

from twin.errors import PlanningError
from twin.motion.choice import keyframes_for
from twin.motion.ik import solve_tcp_pose, tcp_pose
from twin.motion.types import KEYFRAME_NAMES
from twin.scene import Pose2, load_scene

SCENE = "examples/scenes/eggplant_and_plate.yaml"


@pytest.fixture(scope="module")
def setup():
    from twin.station import build_station

    scene = load_scene(SCENE)
    return build_station(scene), scene


def test_keyframes_reach_their_tcp_poses_to_a_millimetre(setup):
    station, scene = setup
    egg = scene.get("eggplant")
    goal = Pose2(0.25, 0.0, math.radians(-20))
    kfs = keyframes_for(station, scene, egg, goal, on=None)
    assert tuple(k.name for k in kfs) == KEYFRAME_NAMES
    for k in kfs:
        X = tcp_pose(station, k.q)
        assert np.linalg.norm(X.translation() - k.X_TG.translation()) < 1e-3, k.name
        R_err = X.rotation().inverse().multiply(k.X_TG.rotation())
        assert R_err.ToAngleAxis().angle() < math.radians(1.0), k.name
    by = {k.name: k for k in kfs}
    # Top-down at the grasp, 10 cm above it before, at the eggplant's centre in x-y.
    assert by["grasp"].X_TG.rotation().matrix()[:, 2] == pytest.approx([0, 0, -1], abs=1e-9)
    assert by["pre_grasp"].X_TG.translation()[2] == pytest.approx(
        by["grasp"].X_TG.translation()[2] + 0.10
    )
    assert by["grasp"].X_TG.translation()[:2] == pytest.approx([egg.pose.x, egg.pose.y])
    assert by["place"].X_TG.translation()[:2] == pytest.approx([goal.x, goal.y])
    # Joint limits hold and the arm stays in one branch: the elbow and wrist 2 keep their
    # sign, and the shoulder and elbow never swing far between keyframes.
    plant = station.plant
    lower = plant.GetPositionsFromArray(station.arm, plant.GetPositionLowerLimits())
    upper = plant.GetPositionsFromArray(station.arm, plant.GetPositionUpperLimits())
    for a, b in zip(kfs[1:-1], kfs[2:], strict=True):
        assert np.sign(a.q[2]) == np.sign(b.q[2]) and np.sign(a.q[4]) == np.sign(b.q[4])
        assert np.all(np.abs(b.q[1:4] - a.q[1:4]) < math.pi / 3), (a.name, b.name)
    for k in kfs:
        assert np.all(k.q >= lower - 1e-9) and np.all(k.q <= upper + 1e-9)


def test_place_on_the_plate_is_higher_by_its_height(setup):
    station, scene = setup
    egg = scene.get("eggplant")
    plate = scene.get("plate")
    on_plate = keyframes_for(station, scene, egg, Pose2(plate.pose.x, plate.pose.y, 0.0))
    on_table = keyframes_for(station, scene, egg, Pose2(0.25, 0.0, 0.0), on=None)
    z_plate = next(k for k in on_plate if k.name == "place").X_TG.translation()[2]
    z_table = next(k for k in on_table if k.name == "place").X_TG.translation()[2]
    assert z_plate - z_table == pytest.approx(plate.height, abs=1e-6)


def test_out_of_reach_names_the_keyframe(setup):
    station, scene = setup
    egg = scene.get("eggplant")
    with pytest.raises(PlanningError, match=r"pre-place|place.*eggplant"):
        keyframes_for(station, scene, egg, Pose2(0.0, -1.2, 0.0), on=None)


def test_solve_tcp_pose_returns_none_when_unreachable(setup):
    station, _ = setup
    from pydrake.math import RigidTransform

    q_seed = np.asarray(station.cell.look_q, float)
    assert solve_tcp_pose(station, RigidTransform([0.0, -2.0, 0.2]), q_seed=q_seed) is None
    X = tcp_pose(station, q_seed)
    q = solve_tcp_pose(station, X, q_seed=q_seed + 0.05)
    assert q is not None
    assert np.linalg.norm(tcp_pose(station, q).translation() - X.translation()) < 1e-3


def test_keyframe_against_a_neighbour_is_caught_with_the_collision_model():
    from dataclasses import replace

    from twin.motion.model import CollisionModel
    from twin.scene import ObjectState
    from twin.station import build_station

    base = load_scene(SCENE)
    # A pillar 8 mm beside where the eggplant goes, on the side a finger comes down.
    pillar = ObjectState("pillar", "pillar", "box", (0.06, 0.06, 0.30), Pose2(0.20, -0.173, 0.0))
    scene = replace(base, objects=base.objects + (pillar,))
    station = build_station(scene)
    egg = scene.get("eggplant")
    goal = Pose2(0.20, -0.10, 0.0)
    assert len(keyframes_for(station, scene, egg, goal, on=None)) == 8
    with pytest.raises(PlanningError, match=r"placing it at \(0.200, -0.100\).*hit 'pillar'") as e:
        keyframes_for(station, scene, egg, goal, on=None, collisions=CollisionModel(station))
    # The refusal carries Drake's collision pair, at the place.
    assert (e.value.failure.phase, e.value.failure.obstacle) == ("place", "pillar")
    # With room to spare the same check passes.
    far = Pose2(0.25, 0.15, 0.0)
    assert (
        len(keyframes_for(station, scene, egg, far, on=None, collisions=CollisionModel(station)))
        == 8
    )
