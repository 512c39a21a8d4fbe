"""The perturbed twin of benchmarks/robustness.py: each error does what it says, and only it."""

import math
from dataclasses import dataclass

import numpy as np
import pytest

from twin.cell import load_cell_config
from twin.scene import load_scene
from twin.testing.perturb import (
    Errors,
    camera_error_transform,
    errors_for,
    friction_range,
    offset_plan,
    placed_off,
    seen_through,
    worlds,
)


@dataclass(frozen=True)
class _Task:
    id: str
    scene: object


@pytest.fixture(scope="module")
def tower():
    return load_scene("benchmarks/stacking/scenes/tower_of_three.yaml")


def _xy(o):
    return np.array([o.pose.x, o.pose.y])


def test_no_errors_leave_the_twin_as_the_truth(tower):
    truth, belief, dq = worlds(_Task("t", tower), Errors(), load_cell_config(), 0)
    assert truth == tower and belief == tower and not np.any(dq)


def test_perception_errors_move_each_object_by_their_size(tower):
    truth, belief, _ = worlds(_Task("t", tower), errors_for("pose", 3.0), load_cell_config(), 0)
    assert truth == tower
    for t, b in zip(truth.objects, belief.objects, strict=True):
        assert np.linalg.norm(_xy(b) - _xy(t)) == pytest.approx(0.003, abs=1e-9)
        assert abs(math.degrees(b.pose.yaw - t.pose.yaw)) == pytest.approx(3.0)


def test_a_placed_off_stack_moves_as_one(tower):
    import numpy.random as npr

    moved = placed_off(tower, 5.0, npr.default_rng(1))
    bases = [o for o in tower.objects if o.on is None]
    for base in bases:
        d = _xy(moved.get(base.id)) - _xy(base)
        assert np.linalg.norm(d) == pytest.approx(0.005)
        for top in tower.resting_on(base.id):
            np.testing.assert_allclose(_xy(moved.get(top.id)) - _xy(top), d, atol=1e-12)


def test_a_hand_eye_error_shifts_the_seen_table_by_its_lever(tower):
    import numpy.random as npr

    cell = load_cell_config()
    E, dq = camera_error_transform(cell, errors_for("hand_eye", 2.0), npr.default_rng(0))
    assert not np.any(dq)
    seen = seen_through(tower, E)
    shifts = [
        np.linalg.norm(_xy(s) - _xy(t)) for s, t in zip(seen.objects, tower.objects, strict=True)
    ]
    # 2 mm of translation and 0.2 deg of turn 0.7 m above: at most 2 + 2.4 mm, at least
    # half a millimetre.
    assert all(0.0005 < s < 0.0046 for s in shifts)
    E0, _ = camera_error_transform(cell, Errors(), npr.default_rng(0))
    np.testing.assert_allclose(E0, np.eye(4), atol=1e-12)


def test_a_joint_offset_moves_the_plan_and_the_look(tower):
    import numpy.random as npr

    from twin.motion.timing import time_path
    from twin.motion.types import MotionPlan, MoveCommand, PickPlace
    from twin.result import PlanResult

    cell = load_cell_config()
    E, dq = camera_error_transform(cell, errors_for("joint", 0.1), npr.default_rng(0))
    np.testing.assert_allclose(np.abs(np.degrees(dq)), 0.1)
    assert np.linalg.norm(E[:2, 3]) > 1e-4  # the look pose is off too
    q0 = np.asarray(cell.look_q)
    seg = time_path([q0, q0 + 0.1], name="m")
    plan = MotionPlan(
        q0, (PickPlace("", None, (), (MoveCommand(seg),), None),), PlanResult("x", "ok", None)
    )
    shifted = offset_plan(plan, dq)
    np.testing.assert_allclose(shifted.start_q, q0 + dq)
    np.testing.assert_allclose(shifted.picks[0].segments[0].positions, seg.positions + dq)
    np.testing.assert_allclose(shifted.picks[0].segments[0].times, seg.times)


def test_friction_and_mass_spread_the_truth_only(tower):
    cell = load_cell_config()
    truth, belief, _ = worlds(_Task("t", tower), errors_for("friction", 1.0), cell, 0)
    assert belief == tower
    for t, o in zip(truth.objects, tower.objects, strict=True):
        assert o.friction is None and 0.3 <= t.friction <= 0.8
        assert t.mass == o.mass and t.pose == o.pose
    truth, belief, _ = worlds(_Task("t", tower), errors_for("mass", 1.0), cell, 0)
    assert belief == tower
    ratios = [
        t.mass / o.estimated_mass() for t, o in zip(truth.objects, tower.objects, strict=True)
    ]
    assert all(0.7 <= r <= 1.3 for r in ratios) and any(abs(r - 1) > 0.01 for r in ratios)
    assert all(t.friction == o.friction for t, o in zip(truth.objects, tower.objects, strict=True))
    # The budget carries both; a level widens them about their middle.
    target = errors_for("target", 1.0)
    assert (target.friction, target.mass, target.pose_mm, target.hand_eye_deg) == (1, 1, 3, 0.3)
    assert friction_range(1.0) == pytest.approx((0.3, 0.8))
    assert friction_range(2.0) == pytest.approx((0.05, 1.05))
    truth, _, _ = worlds(_Task("t", tower), errors_for("mass", 2.0), cell, 3)
    ratios = [
        t.mass / o.estimated_mass() for t, o in zip(truth.objects, tower.objects, strict=True)
    ]
    assert all(0.4 <= r <= 1.6 for r in ratios)


def test_an_unknown_kind_is_named():
    from twin.errors import ConfigError

    with pytest.raises(ConfigError, match="'wobble'"):
        errors_for("wobble", 1.0)
