"""What rests on what: things on a plate or a tray, a block on a block, objects 5 mm apart.

Rendered from the overview camera and observed with no prior (identities from nothing)
and with the scene as the prior (what the twin does each look).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from twin.cell import load_cell_config
from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
from twin.perception.measure import _oriented_box
from twin.perception.observe import observe_images, observe_scene
from twin.perception.render import render_scene
from twin.scene import ObjectState, Pose2, Scene, Workspace, load_scene

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


@pytest.fixture(scope="module")
def view():
    intr = intrinsics_from_cell(load_cell_config())
    return intr, overview_camera_pose(intr)


def _obj(oid, shape, size, x, y, yaw_deg=0.0, *, on=None, support=False, z=0.0):
    return ObjectState(
        oid,
        oid.rstrip("_0123456789"),
        shape,
        size,
        Pose2(x, y, math.radians(yaw_deg)),
        support,
        on,
        (0.3 + 0.1 * len(oid) % 0.6, 0.5, 0.7),
        z=z,
    )


def _observe(scene, view, *, prior=None):
    intr, X_TC = view
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC)
    return observe_images(
        images.rgb, images.depth, intr, X_TC, prior=prior, workspace=scene.workspace
    )


def _nearest(scene, obj):
    return min(
        scene.objects, key=lambda o: math.hypot(o.pose.x - obj.pose.x, o.pose.y - obj.pose.y)
    )


STACKS = Scene(
    "stacks",
    Workspace(),
    (
        _obj("plate", "cylinder", (0.22, 0.22, 0.02), 0.15, 0.05, support=True),
        _obj("lid", "cylinder", (0.06, 0.06, 0.018), 0.12, 0.08, on="plate", z=0.02),
        _obj("cube_1", "box", (0.05, 0.05, 0.05), 0.18, 0.02, 25, on="plate", z=0.02),
        _obj("box", "box", (0.13, 0.06, 0.05), -0.15, -0.05, 10),
        _obj("block", "box", (0.07, 0.035, 0.035), -0.13, -0.045, -20, on="box", z=0.05),
        # 6 mm from the box's side: a separate object, on the table.
        _obj("can", "cylinder", (0.07, 0.07, 0.12), -0.15, 0.021 + 0.006, 0),
    ),
)


def test_objects_on_supports_and_stacks_without_prior(view):
    obs = _observe(STACKS, view)
    seen = obs.scene
    assert len(seen.objects) == len(STACKS.objects)  # nothing merged, no phantom
    ids = {t.id: _nearest(seen, t) for t in STACKS.objects}
    for t in STACKS.objects:
        o = ids[t.id]
        assert math.hypot(o.pose.x - t.pose.x, o.pose.y - t.pose.y) < 0.006, t.id
        assert abs(max(o.size[:2]) - max(t.size[:2])) <= 0.010, (t.id, o.size)
        assert abs(min(o.size[:2]) - min(t.size[:2])) <= 0.010, (t.id, o.size)
        assert abs(o.size[2] - t.size[2]) <= 0.006, (t.id, o.size)
        # What it rests on, and the height of its bottom.
        assert o.on == (ids[t.on].id if t.on else None), t.id
        assert abs(o.z - STACKS.base_height(t)) <= 0.005, (t.id, o.z)
    by_id = {o.id: o for o in obs.objects}
    assert by_id[ids["block"].id].z == pytest.approx(0.05, abs=0.005)


def test_scene_file_on_is_read_back_with_the_prior(view):
    # A scene that starts with things on a support keeps ids, `on` and z.
    obs = observe_scene(STACKS, X_TC=view[1])
    for t in STACKS.objects:
        o = obs.scene.get(t.id)
        assert o.on == t.on, t.id
        assert abs(o.z - STACKS.base_height(t)) <= 0.005
    assert obs.missing == ()


def test_example_scene_with_a_potato_on_the_plate(view):
    scene = load_scene(SCENES / "potatoes_and_plate.yaml")
    p1, _, plate = scene.objects
    on_plate = scene.replaced(p1.moved(Pose2(plate.pose.x, plate.pose.y, 0.3), on=plate.id))
    obs = observe_scene(on_plate, X_TC=view[1])
    assert obs.scene.get(p1.id).on == plate.id
    assert abs(obs.scene.get(plate.id).size[2] - plate.size[2]) < 0.004  # plate not swallowed
    assert abs(obs.scene.get(p1.id).size[2] - p1.size[2]) < 0.006


@pytest.mark.parametrize("gap", [0.005, 0.01, 0.02])
def test_boxes_a_few_millimetres_apart_are_two(gap, view):
    a = _obj("box_1", "box", (0.12, 0.06, 0.05), 0.20, -0.12, 0)
    b = _obj("box_2", "box", (0.12, 0.06, 0.05), 0.20, -0.12 + 0.06 + gap, 0)
    scene = Scene("pair", Workspace(), (a, b))
    seen = _observe(scene, view).scene
    assert len(seen.objects) == 2
    for t in (a, b):
        o = _nearest(seen, t)
        assert abs(o.pose.y - t.pose.y) < 0.004 and abs(min(o.size[:2]) - 0.06) < 0.006


def test_near_square_box_keeps_its_sides():
    # A box's top plus one visible wall tilt the principal axis; the sides still win.
    rng = np.random.default_rng(0)
    yaw = math.radians(30)
    R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    top = rng.uniform([-29, -30], [29, 30], (3000, 2))
    wall = np.stack([rng.uniform(-29, 29, 800), np.full(800, 30.0)], 1)
    xy = (np.concatenate([top, wall]) @ R.T).astype(np.float32)
    import cv2

    box = _oriented_box(xy, cv2.convexHull(xy).reshape(-1, 2))
    assert sorted([box.w, box.h]) == pytest.approx([58, 60], abs=1.0)


def test_block_on_the_end_of_a_box_with_the_twin_as_prior(view):
    # The block hides the end of the box it stands on; the twin's prior (the block's
    # known height) puts it on the box, and the box keeps its whole footprint.
    box = _obj("box", "box", (0.13, 0.06, 0.05), 0.10, -0.10, 0)
    block = _obj("block", "box", (0.05, 0.05, 0.04), 0.14, -0.10, 0, on="box", z=0.05)
    scene = Scene("end", Workspace(), (box, block))
    obs = observe_scene(scene, X_TC=view[1])
    seen = obs.scene
    assert seen.get("block").on == "box"
    assert seen.get("block").z == pytest.approx(0.05, abs=0.005)
    assert seen.get("block").size[2] == pytest.approx(0.04, abs=0.006)
    assert max(seen.get("box").size[:2]) == pytest.approx(0.13, abs=0.01)
    # Moved off the box onto the table: no longer on it.
    off = scene.replaced(block.moved(Pose2(0.12, -0.02, 0.0)))
    seen_off = observe_images(
        *_render(off, view), view[0], view[1], prior=scene, workspace=scene.workspace
    ).scene
    assert seen_off.get("block").on is None and seen_off.get("block").z == 0.0


def _render(scene, view):
    images = render_scene(scene, intrinsics=view[0], X_TC=view[1])
    return images.rgb, images.depth
