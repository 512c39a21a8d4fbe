"""A crowded scene whose objects start on supports: drawn where they rest, read back so.

The cup starts on the saucer, the apple in the bowl and the toast on the plate (``on``
in the scene file): Meshcat must draw each where it rests on its support (the top, or a
container's floor: the bowl), and the twin's
camera must read the same ``on`` back.
"""

from __future__ import annotations

import struct
from pathlib import Path

import pytest

from twin.scene import load_scene
from twin.station import build_station
from twin.viz import publish, start_meshcat

SCENE = Path(__file__).resolve().parents[2] / "benchmarks" / "clutter" / "scenes" / "breakfast.yaml"
RESTING = (("cup", "saucer"), ("apple", "bowl"), ("toast", "plate"))


def _drawn_xyz(meshcat, path: str) -> tuple[float, float, float]:
    # The packed transform is msgpack: "matrix" then 16 float64s, column-major 4x4.
    packed = meshcat._GetPackedTransform(path)
    i = packed.index(b"matrix") + len(b"matrix") + 3  # array16 header: 0xdc + 2 bytes
    values = [struct.unpack(">d", packed[i + 9 * k + 1 : i + 9 * k + 9])[0] for k in range(16)]
    return values[12], values[13], values[14]


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENE)


def test_objects_resting_on_supports_are_drawn_on_them(scene):
    meshcat = start_meshcat()
    station = build_station(scene, meshcat=meshcat)
    publish(station, station.create_default_context())
    for top, support in RESTING:
        t, s = scene.get(top), scene.get(support)
        tx, ty, tz = _drawn_xyz(meshcat, f"/drake/visualizer/{top}/{top}")
        sx, sy, sz = _drawn_xyz(meshcat, f"/drake/visualizer/{support}/{support}")
        assert (tx, ty) == pytest.approx((t.pose.x, t.pose.y), abs=1e-6)
        # Centre to centre: from the support's centre up to where things rest on it (its top,
        # or a container's floor: SPEC), then half the resting object's height.
        expected = s.rest_height - s.height / 2 + t.height / 2
        assert tz - sz == pytest.approx(expected, abs=1e-4), top


def test_the_twin_camera_reads_back_what_rests_on_what(scene):
    from twin.perception.observe import observe_scene

    observed = observe_scene(scene).scene
    for top, support in RESTING:
        assert observed.get(top).on == support
    assert all(observed.get(o.id).on is None for o in scene.objects if o.on is None)


def test_moved_aside_bystanders_are_picked_and_placed_first(scene):
    from twin.motion.planner import plan_motion
    from twin.pipeline import plan_instruction
    from twin.reasoning.instruction import parse_instruction
    from twin.reasoning.offline import OfflinePlanner

    result = plan_instruction(
        scene,
        "put the salt shaker on the saucer",
        planner=OfflinePlanner(),
        parse=parse_instruction,
    )
    assert result.ok, result.reason
    assert [a.id for a in result.steps[0].moved_aside] == ["cup"]
    motion = plan_motion(build_station(scene), result)
    assert [p.object_id for p in motion.picks] == ["cup", "salt"]
    cup_goal = motion.picks[0].X_TO_goal.translation()
    aside = result.steps[0].moved_aside[0].pose
    assert (cup_goal[0], cup_goal[1]) == pytest.approx((aside.x, aside.y), abs=1e-6)
