"""plan_motion: every move of every step, each from the state the previous one left."""

import math

import numpy as np
import pytest

from tests.support import moves_plan
from twin.errors import PlanningError
from twin.motion.types import MoveCommand
from twin.result import refused
from twin.scene import Pose2, load_scene

SCENE = "examples/scenes/potatoes_and_plate.yaml"


@pytest.fixture(scope="module")
def station_scene():
    from twin.station import build_station

    scene = load_scene(SCENE)
    return build_station(scene), scene


def _steps(scene, moves):
    return moves_plan(scene, moves, step_per_move=True, instruction="moves")


def test_two_steps_chain_from_the_previous_state(station_scene):
    from twin.motion.planner import plan_motion

    station, scene = station_scene
    plate = scene.get("plate")
    first = Pose2(plate.pose.x, plate.pose.y, math.radians(20))
    second = Pose2(0.28, -0.15, 0.0)
    plan = _steps(scene, [("potato_1", first, "plate"), ("potato_1", second, None)])
    motion = plan_motion(station, plan)
    assert [p.object_id for p in motion.picks] == ["potato_1", "potato_1"]
    assert [p.step for p in motion.picks] == [0, 1]
    grasp_2 = motion.picks[1].keyframe("grasp").X_TG.translation()
    place_1 = motion.picks[0].keyframe("place").X_TG.translation()
    # The second pick grasps the potato where the first put it (on the plate).
    assert grasp_2[:2] == pytest.approx([first.x, first.y], abs=1e-6)
    assert grasp_2[2] == pytest.approx(place_1[2] - 0.003, abs=1e-6)
    segs = [c.segment for c in motion.commands() if isinstance(c, MoveCommand)]
    for a, b in zip(segs[:-1], segs[1:], strict=True):
        assert np.allclose(a.end_q, b.start_q)
    # Only the last pick returns to the look pose.
    assert [s.name for s in motion.picks[0].segments][-1] == "retreat"
    assert [s.name for s in motion.picks[1].segments][-1] == "return"
    assert motion.planning_s > 0 and motion.duration_s == pytest.approx(
        sum(s.duration for s in segs)
    )


def test_a_plan_that_is_not_ok_is_not_moved(station_scene):
    from twin.motion.planner import plan_motion

    station, scene = station_scene
    with pytest.raises(PlanningError, match="refused"):
        plan_motion(station, refused("x", "no", initial=scene))


def test_the_plate_is_too_wide_to_grasp(station_scene):
    from twin.motion.planner import plan_motion

    station, scene = station_scene
    plan = _steps(scene, [("plate", Pose2(0.1, -0.1, 0.0), None)])
    with pytest.raises(PlanningError, match="cannot grasp 'plate'"):
        plan_motion(station, plan)


class _FakeModel:
    """is_free/clearance of a world where `blocked(q)` collides."""

    def __init__(self, blocked):
        self.blocked, self.checked = blocked, []

    def is_free(self, q):
        self.checked.append(np.asarray(q))
        return not self.blocked(np.asarray(q))

    def clearance(self, q):
        return 0.05


def _stretch(model):
    from twin.cell import load_cell_config
    from twin.motion.planner import _Planned, _time_stretch, _Timer
    from twin.motion.smooth import Leg, MotionLimits

    a = np.zeros(6)
    b = np.array([0.8, 0.0, 0.0, 0.0, 0.0, 0.0])
    c = np.array([0.8, 0.8, 0.0, 0.0, 0.0, 0.0])
    setups = []
    planned = [
        _Planned(Leg("approach", (a, b)), lambda: setups.append("free"), 0.05),
        _Planned(Leg("descend", (b, c)), lambda: setups.append("straddle"), 0.05),
    ]
    limits = MotionLimits.from_cell(load_cell_config(), velocity_fraction=0.5)
    segs, least, fig = _time_stretch(model, planned, limits, _Timer())
    return segs, fig, setups, b


def test_a_blend_is_checked_under_both_moves_and_kept_when_free():
    # The obstacle sits on the far side of the corner: the blend (inside it) is free.
    model = _FakeModel(lambda q: q[0] > 0.85)
    segs, fig, setups, corner = _stretch(model)
    assert fig["blends"] == 1 and fig["corner_stops"] == 0
    assert set(setups) == {"free", "straddle"}  # both moves' collision setups
    assert np.max(np.abs(segs[0].velocities[-1])) > 0.05  # no stop at the corner
    # The blended path leaves the corner, within the blend radius of it.
    gap = np.min(np.linalg.norm(np.concatenate([s.positions for s in segs]) - corner, axis=1))
    assert 1e-3 < gap < 0.25
    # Every checked blend point is dense enough (1 deg apart at most).
    pts = np.array(model.checked)
    assert np.max(np.abs(np.diff(pts, axis=0)).max(axis=1)[:5]) <= np.radians(1.0) + 1e-9


def test_a_blend_that_collides_is_halved_then_replaced_by_a_stop():
    # Everything inside the corner collides (the two checked lines do not): every blend,
    # at any radius, passes there.
    model = _FakeModel(lambda q: q[0] < 0.8 - 1e-9 and q[1] > 1e-9)
    segs, fig, _, corner = _stretch(model)
    assert fig["blends"] == 0 and fig["corner_stops"] == 1
    # The arm stops exactly at the checked corner.
    assert np.allclose(segs[0].end_q, corner)
    assert np.max(np.abs(segs[0].velocities[-1])) < 1e-9
