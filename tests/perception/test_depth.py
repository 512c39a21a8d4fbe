"""Depth segmenter and observation accuracy on rendered example scenes."""

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from twin.cell import load_cell_config
from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
from twin.perception.measure import PerceptionError, pixel_box
from twin.perception.observe import observe_images, observe_scene
from twin.perception.render import render_scene
from twin.perception.segment import DepthSegmenter
from twin.scene import Pose2, load_scene

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


@pytest.fixture(scope="module")
def view():
    intr = intrinsics_from_cell(load_cell_config())
    return intr, overview_camera_pose(intr)


def _yaw_error_deg(a, b):
    d = math.degrees(a - b) % 180.0
    return min(d, 180.0 - d)


@pytest.mark.parametrize("name", ["eggplant_and_plate", "kitchen_five", "potatoes_and_plate"])
def test_depth_observation_matches_the_scene(name, view):
    intr, X_TC = view
    scene = load_scene(SCENES / f"{name}.yaml")
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC)
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=scene)
    assert obs.missing == ()
    assert len(obs.segments) == len(scene.objects)  # every object found, no phantoms
    for truth in scene.objects:
        seen = obs.scene.get(truth.id)
        assert math.hypot(seen.pose.x - truth.pose.x, seen.pose.y - truth.pose.y) <= 0.005
        if truth.size[0] > 1.5 * truth.size[1]:
            assert _yaw_error_deg(seen.pose.yaw, truth.pose.yaw) <= 5.0
        for a, b in zip(seen.size, truth.size, strict=True):
            assert abs(a - b) <= 0.010, (truth.id, seen.size, truth.size)
        assert seen.shape == truth.shape
    # The shape estimate itself (not just the twin's) is right on these scenes.
    assert [o.shape_estimate for o in obs.objects] == [o.shape for o in obs.scene.objects]


def test_object_on_plate_and_next_to_it(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "potatoes_and_plate.yaml")
    p1, p2, plate = scene.objects
    # potato_1 on the plate, potato_2 5 mm from the plate's rim; the twin believes both
    # about 2 cm off and potato_1 on the table.
    moved = scene.replaced(
        p1.moved(Pose2(0.12, 0.01, math.radians(20)), on="plate"),
        p2.moved(Pose2(-0.055, 0.0, 0.0)),
    )
    belief = scene.replaced(
        p1.moved(Pose2(0.135, 0.02, math.radians(10))), p2.moved(Pose2(-0.07, 0.01, 0.0))
    )
    images = render_scene(moved, intrinsics=intr, X_TC=X_TC)
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=belief)
    assert obs.scene.ids == scene.ids and obs.missing == ()
    seen = obs.scene.get("potato_1")
    assert seen.on == "plate"
    assert abs(seen.height - 0.05) <= 0.006
    assert math.hypot(seen.pose.x - 0.12, seen.pose.y - 0.01) <= 0.005
    assert obs.scene.get("plate").on is None
    assert (
        math.hypot(obs.scene.get("potato_2").pose.x + 0.055, obs.scene.get("potato_2").pose.y)
        < 0.01
    )


def test_touching_objects_are_split_and_flagged(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "potatoes_and_plate.yaml")
    p1, p2, _ = scene.objects
    # Two potatoes side by side, touching along their long sides.
    touching = scene.replaced(p1.moved(Pose2(-0.20, 0.0, 0.0)), p2.moved(Pose2(-0.20, 0.0595, 0.0)))
    images = render_scene(touching, intrinsics=intr, X_TC=X_TC)
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=touching)
    assert any("merged" in w for w in obs.warnings)
    assert obs.missing == ()
    for o in touching.objects[:2]:
        seen = obs.scene.get(o.id)
        assert math.hypot(seen.pose.x - o.pose.x, seen.pose.y - o.pose.y) < 0.01


def test_empty_table_and_border(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    empty = replace(scene, objects=())
    images = render_scene(empty, intrinsics=intr, X_TC=X_TC)
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=scene, keep_missing=False)
    assert obs.scene.objects == ()
    assert set(obs.missing) == {"eggplant", "plate"}
    assert any("empty table" in w for w in obs.warnings)
    # A camera shifted so the eggplant is cut by the image's left border.
    X = X_TC.copy()
    X[0, 3] += 0.30
    images = render_scene(scene, intrinsics=intr, X_TC=X)
    obs = observe_images(images.rgb, images.depth, intr, X, prior=scene)
    assert any("eggplant is cut by the image border" in w for w in obs.warnings)


def test_depth_segmenter_rejects_bad_input(view):
    intr, X_TC = view
    seg = DepthSegmenter()
    with pytest.raises(PerceptionError, match="640x480"):
        seg.segment(None, np.ones((240, 320), np.float32), intrinsics=intr, X_TC=X_TC)
    with pytest.raises(PerceptionError, match="no valid readings"):
        seg.segment(None, np.zeros((480, 640), np.float32), intrinsics=intr, X_TC=X_TC)


def test_look_pose_observation_keeps_ids():
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    obs = observe_scene(scene)
    assert obs.scene.ids == scene.ids
    for truth in scene.objects:
        seen = obs.scene.get(truth.id)
        assert math.hypot(seen.pose.x - truth.pose.x, seen.pose.y - truth.pose.y) <= 0.005


def test_pixel_box_of_synthetic_masks():
    mask = np.zeros((200, 300), bool)
    mask[50:90, 100:220] = True  # 120 x 40 px
    box, centroid, angle = pixel_box(mask)
    assert abs(max(box.w, box.h) - 120) <= 1.5 and abs(min(box.w, box.h) - 40) <= 1.5
    assert abs(centroid[0] - 159.5) < 0.5 and abs(centroid[1] - 69.5) < 0.5
    assert abs(math.degrees(angle)) < 1.0
    # Rotated by 30 deg.
    import cv2

    rot = np.zeros((300, 300), np.uint8)
    pts = cv2.boxPoints(((150, 150), (120, 40), 30)).astype(np.int32)
    cv2.fillPoly(rot, [pts], 1)
    box, centroid, angle = pixel_box(rot.astype(bool))
    assert abs(math.degrees(box.long_axis_angle) - 30) < 2
    assert abs(math.degrees(angle) - 30) < 2


def test_partly_hidden_object_keeps_the_twins_pose_when_consistent(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC)
    eggplant = images.label == next(k for k, v in images.label_ids.items() if v == "eggplant")
    cols = np.nonzero(eggplant.any(0))[0]
    ignore = np.zeros_like(eggplant)
    ignore[:, : (cols.min() + cols.max()) // 2] = True  # hide its left half
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=scene, ignore=ignore)
    assert any("eggplant is partly hidden by the robot" in w and "kept" in w for w in obs.warnings)
    assert obs.scene.get("eggplant").pose == scene.get("eggplant").pose
    # Where the twin is wrong (it believes the eggplant 3 cm to the right, so the visible
    # half sticks out of it), the partial measurement is used and flagged.
    e = scene.get("eggplant")
    wrong = scene.replaced(e.moved(Pose2(e.pose.x + 0.03, e.pose.y, e.pose.yaw)))
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=wrong, ignore=ignore)
    assert any("eggplant is partly hidden" in w and "partial" in w for w in obs.warnings)
    assert obs.scene.get("eggplant").pose != wrong.get("eggplant").pose


@pytest.mark.parametrize("thickness", [0.007, 0.008])
def test_a_coaster_a_few_millimetres_thick_is_seen(view, thickness):
    # A coaster, a phone, a notebook: 7-8 mm above the table, with 1.5 mm depth noise.
    from twin.scene import ObjectState, Scene, Workspace

    coaster = ObjectState(
        "coaster", "coaster", "cylinder", (0.10, 0.10, thickness), Pose2(0.12, -0.05), support=True
    )
    cup = ObjectState("cup", "cup", "cylinder", (0.07, 0.07, 0.09), Pose2(-0.15, 0.05))
    truth = Scene("coaster", Workspace(0.7, 0.5), (coaster, cup))
    intr, X_TC = view
    images = render_scene(truth, intrinsics=intr, X_TC=X_TC, depth_noise_m=0.0015, seed=1)
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=truth)
    assert "coaster" not in obs.missing
    seen = obs.scene.get("coaster")
    assert math.hypot(seen.pose.x - 0.12, seen.pose.y + 0.05) < 0.005
    assert len(obs.scene.objects) == 2, [o.id for o in obs.scene.objects]
