"""Vertical moves on the TCP's straight line: a joint-space line between pre-place and place
swings the fingers sideways (preference3's pencil case: 1.3 cm toward its front wall)."""

import math

import numpy as np

from tests.support import box, moves_plan, obj
from twin.motion.paths import interpolate, interpolate_through
from twin.scene import Pose2, Scene, Workspace


def _pencil_case_scene() -> Scene:
    # preference3's homework desk: a 40 cm lamp makes the pre-place 25 cm above the place.
    return Scene(
        "desk",
        Workspace(0.70, 0.50),
        (
            obj("lamp", "cylinder", (0.16, 0.16, 0.40), -0.26, 0.15),
            box(
                "pencil_case",
                0.0,
                0.14,
                (0.21, 0.07, 0.035),
                support=True,
                container=True,
                wall=0.003,
            ),
            box("pencil", -0.15, -0.215, (0.175, 0.008, 0.008), 5.0),
        ),
    )


GOAL = Pose2(0.0, 0.135, 0.0)


def _off_line(station, qs, goal: Pose2) -> float:
    from twin.motion.ik import tcp_pose

    return max(math.hypot(*(tcp_pose(station, q).translation()[:2] - (goal.x, goal.y))) for q in qs)


def test_interpolate_through_keeps_every_waypoint_and_the_step():
    a, b, c = np.zeros(6), np.full(6, 0.1), np.array([0.1, 0.3, 0.1, 0.1, 0.1, 0.1])
    line = interpolate_through([a, b, c], step=0.02)
    assert np.allclose(line[0], a)
    assert np.allclose(line[-1], c)
    assert any(np.allclose(q, b) for q in line)
    assert float(np.max(np.abs(np.diff(line, axis=0)))) <= 0.02 + 1e-12


def test_a_place_whose_joint_line_hits_the_container_wall_follows_the_straight_line():
    from twin.motion.choice import grasp_options
    from twin.verification.reach import ReachabilityChecker

    scene = _pencil_case_scene()
    checker = ReachabilityChecker()
    station = checker.station_for(scene)
    model = checker.model_for(station)
    q0 = np.asarray(station.cell.look_q, float)
    best = grasp_options(
        station, scene, scene.get("pencil"), GOAL, on="pencil_case", q_start=q0, collisions=model
    )[0]
    k = {kf.name: kf for kf in best.keyframes}
    # The joint line from pre-place to place swings the TCP more than a centimetre aside.
    assert _off_line(station, interpolate(k["pre_place"].q, k["place"].q), GOAL) > 0.01
    # The place keyframe carries the straight line instead, which stays on the vertical.
    assert k["place"].via
    line = interpolate_through([k["pre_place"].q, *k["place"].via, k["place"].q])
    assert _off_line(station, line, GOAL) < 0.003


def test_the_motion_plan_lowers_through_the_straight_line_and_the_sim_puts_it_in():
    from twin.execution.sim import SimExecutor
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    scene = _pencil_case_scene()
    station = build_station(scene)
    motion = plan_motion(station, moves_plan(scene, [("pencil", GOAL, "pencil_case")]))
    lower = [p for p in motion.picks[0].keyframes if p.name == "place"][0]
    assert lower.via
    result = SimExecutor().execute(motion, scene=scene)
    got = result.final.get("pencil")
    assert got.on == "pencil_case"
    assert math.hypot(got.pose.x - GOAL.x, got.pose.y - GOAL.y) < 0.01
