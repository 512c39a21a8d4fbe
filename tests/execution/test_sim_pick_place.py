"""A simulated pick-and-place moves the eggplant where the plan says (read from the plant)."""

import math

import numpy as np
import pytest

from tests.support import moves_plan as _plan
from twin.geometry import wrap_angle
from twin.motion.types import GripCommand, MoveCommand
from twin.scene import Pose2, load_scene

SCENE = "examples/scenes/eggplant_and_plate.yaml"


@pytest.fixture(scope="module")
def executed():
    from twin.execution.sim import SimExecutor
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    scene = load_scene(SCENE)
    goal = Pose2(0.25, 0.0, math.radians(-15))
    plan = _plan(scene, [("eggplant", goal, None)])
    motion = plan_motion(build_station(scene), plan)
    return scene, goal, motion, SimExecutor().execute(motion, scene=scene)


def test_plan_is_a_full_pick_and_place(executed):
    _, _, motion, _ = executed
    (pick,) = motion.picks
    kinds = [
        c.segment.name if isinstance(c, MoveCommand) else c.command.name for c in motion.commands()
    ]
    assert kinds == [
        "open",
        "approach",
        "descend",
        "close",
        "lift",
        "transfer",
        "lower",
        "release",
        "retreat",
        "return",
    ]
    holds = [c for c in motion.commands() if isinstance(c, GripCommand) and c.holds]
    assert len(holds) == 1 and holds[0].object_id == "eggplant"
    assert [s.carrying for s in pick.segments] == [
        None,
        None,
        "eggplant",
        "eggplant",
        "eggplant",
        None,
        None,
    ]
    # Segments join up and the plan ends at the look pose.
    segs = pick.segments
    for a, b in zip(segs[:-1], segs[1:], strict=True):
        assert np.allclose(a.end_q, b.start_q)
    assert np.allclose(motion.end_q, motion.start_q)
    assert motion.min_clearance_m > 0.0
    assert motion.duration_s > 0.0


def test_eggplant_ends_within_a_centimetre_and_five_degrees(executed):
    scene, goal, _, result = executed
    egg = result.final.get("eggplant")
    assert math.hypot(egg.pose.x - goal.x, egg.pose.y - goal.y) < 0.01
    d_yaw = wrap_angle(egg.pose.yaw - goal.yaw)
    assert abs(math.degrees(d_yaw)) < 5.0
    assert egg.on is None
    # Read from the simulation: the object really left its start, the plate stayed put.
    start = scene.get("eggplant").pose
    assert math.hypot(egg.pose.x - start.x, egg.pose.y - start.y) > 0.3
    plate, plate0 = result.final.get("plate").pose, scene.get("plate").pose
    assert math.hypot(plate.x - plate0.x, plate.y - plate0.y) < 0.002


def test_no_arm_contact_and_a_log(executed):
    _, _, motion, result = executed
    assert result.collision_free, result.contacts
    assert result.min_clearance_m > 0.0
    assert result.simulated_s > motion.duration_s
    events = [e.event for e in result.log]
    assert "grasped eggplant" in events and "released eggplant" in events
    times = [e.t for e in result.log]
    assert times == sorted(times)


def test_put_on_the_plate_ends_on_it():
    from twin.execution.sim import SimExecutor
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    scene = load_scene(SCENE)
    plate = scene.get("plate")
    goal = Pose2(plate.pose.x, plate.pose.y, math.radians(10))
    plan = _plan(scene, [("eggplant", goal, "plate")])
    result = SimExecutor().execute(plan_motion(build_station(scene), plan), scene=scene)
    egg = result.final.get("eggplant")
    assert egg.on == "plate"
    assert math.hypot(egg.pose.x - goal.x, egg.pose.y - goal.y) < 0.01
    assert result.collision_free, result.contacts


def test_arm_pushed_into_the_table_is_reported_as_contact():
    from pydrake.math import RigidTransform

    from twin.execution.sim import SimExecutor
    from twin.motion.grasp import R_top_down, choose_grasp
    from twin.motion.ik import solve_tcp_pose
    from twin.motion.timing import time_path
    from twin.motion.types import MotionPlan, PickPlace
    from twin.station import build_station

    scene = load_scene(SCENE)
    station = build_station(scene)
    look = np.asarray(station.cell.look_q, float)
    # Fingertips 3 cm into the tabletop, away from the objects.
    q_down = solve_tcp_pose(
        station, RigidTransform(R_top_down(0.0), [0.25, -0.18, -0.015]), q_seed=look
    )
    assert q_down is not None
    seg = time_path([look, q_down], name="into the table")
    pick = PickPlace(
        "eggplant",
        choose_grasp(scene.get("eggplant")),
        (),
        (MoveCommand(seg),),
        RigidTransform(),
    )
    plan = MotionPlan(start_q=look, picks=(pick,), plan_result=_plan(scene, []))
    result = SimExecutor().execute(plan, scene=scene)
    assert not result.collision_free
    assert any("table" in c for c in result.contacts), result.contacts
