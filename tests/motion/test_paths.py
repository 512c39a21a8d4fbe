"""Collision-free paths: straight line when free, RRT-Connect around an obstacle."""

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform

from twin.motion.grasp import R_top_down
from twin.motion.paths import edge_free, interpolate, plan_path, rrt_connect, shortcut
from twin.scene import ObjectState, Pose2, load_scene

SCENE = "examples/scenes/eggplant_and_plate.yaml"


def _wall_free(q):
    # A 2-D wall at |x| < 0.2 with a gap at the bottom.
    return not (abs(q[0]) < 0.2 and q[1] > -0.8)


def test_rrt_connect_goes_around_a_wall_and_shortcut_keeps_it_free():
    a, b = np.array([-0.5, 0.5]), np.array([0.5, 0.5])
    assert not edge_free(a, b, _wall_free)
    raw = rrt_connect(a, b, is_free=_wall_free, lower=np.full(2, -1.0), upper=np.full(2, 1.0))
    assert raw is not None
    short = shortcut(raw, _wall_free)
    assert len(short) <= len(raw)
    for p, q in zip(short[:-1], short[1:], strict=True):
        assert all(_wall_free(x) for x in interpolate(p, q, step=0.002))
    path = plan_path(a, b, is_free=_wall_free, lower=np.full(2, -1.0), upper=np.full(2, 1.0))
    assert path is not None and path.sampled
    assert path.waypoints[0] == pytest.approx(a) and path.waypoints[-1] == pytest.approx(b)


def test_straight_line_used_when_free():
    path = plan_path(
        np.zeros(2), np.ones(2) * 0.5, is_free=lambda q: True, lower=-np.ones(2), upper=np.ones(2)
    )
    assert not path.sampled and len(path.waypoints) == 2


def test_interpolate_never_steps_more_than_a_degree():
    qs = interpolate(np.zeros(6), np.array([1.0, -2.0, 0.5, 0, 0, 3.0]))
    assert np.max(np.abs(np.diff(qs, axis=0))) <= math.radians(1.0) + 1e-12


@pytest.fixture(scope="module")
def tower_setup():
    from twin.motion.model import CollisionModel
    from twin.station import build_station

    base = load_scene(SCENE)
    tower = ObjectState("tower", "tower", "box", (0.05, 0.30, 0.40), Pose2(-0.02, -0.05, 0.0))
    scene = base.replaced(base.get("plate").moved(Pose2(0.22, 0.12, 0.0)))
    from dataclasses import replace

    scene = replace(scene, objects=scene.objects + (tower,))
    station = build_station(scene)
    return station, CollisionModel(station), scene


def test_arm_path_around_a_tower_is_collision_free_at_fine_resolution(tower_setup):
    from twin.motion.ik import solve_tcp_pose

    station, model, scene = tower_setup
    model.configure(scene, opening=0.10)
    seed = np.asarray(station.cell.look_q, float)
    R = R_top_down(math.pi / 2)
    qa = solve_tcp_pose(station, RigidTransform(R, [-0.20, -0.10, 0.15]), q_seed=seed)
    qb = solve_tcp_pose(station, RigidTransform(R, [0.18, -0.10, 0.15]), q_seed=seed)
    assert qa is not None and qb is not None
    assert model.is_free(qa) and model.is_free(qb)
    # The 40 cm tower stands between them: the straight line hits it.
    assert not edge_free(qa, qb, model.is_free)
    lower, upper = model.joint_limits()
    path = plan_path(qa, qb, is_free=model.is_free, lower=lower, upper=upper, timeout_s=5.0)
    assert path is not None and path.sampled
    # Check independently, twice as fine as the planner did.
    for p, q in zip(path.waypoints[:-1], path.waypoints[1:], strict=True):
        for x in interpolate(p, q, step=math.radians(0.5)):
            assert model.is_free(x)
    assert model.min_clearance(list(path.waypoints)) > 0.0


def test_carried_object_collides_with_the_table(tower_setup):
    station, model, scene = tower_setup
    from twin.motion.grasp import choose_grasp
    from twin.motion.ik import solve_tcp_pose

    egg = scene.get("eggplant")
    g = choose_grasp(egg)
    seed = np.asarray(station.cell.look_q, float)
    R = R_top_down(math.pi / 2)
    # TCP 2 cm above the table: free with open fingers, not while holding the eggplant,
    # whose bottom then reaches under the table top.
    q = solve_tcp_pose(station, RigidTransform(R, [0.25, -0.15, 0.021]), q_seed=seed)
    assert q is not None
    model.configure(scene, opening=0.10)
    assert model.is_free(q)
    model.configure(scene, opening=g.closing_width_m, carry=(egg, g.X_OG.inverse()))
    assert not model.is_free(q)
    model.configure(scene, opening=0.10)
    assert model.is_free(q)
