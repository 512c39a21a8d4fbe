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
