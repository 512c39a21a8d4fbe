"""Labellers: twin identities under perturbation; CLIP plumbing; SAM plumbing."""

import math
from pathlib import Path

import numpy as np
import pytest

from twin.cell import load_cell_config
from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
from twin.perception.label import ClipLabeller, TwinLabeller, best_matches, crop_masked
from twin.perception.measure import PerceptionError, nms_masks
from twin.perception.observe import observe_images
from twin.perception.render import render_scene
from twin.perception.segment import DepthSegmenter, SamSegmenter
from twin.scene import Pose2, load_scene

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


@pytest.fixture(scope="module")
def view():
    intr = intrinsics_from_cell(load_cell_config())
    return intr, overview_camera_pose(intr)


def test_twin_labeller_keeps_ids_when_the_scene_is_perturbed(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "kitchen_five.yaml")
    rng = np.random.default_rng(3)
    # The world moved a little from what the twin believes: every object by up to 3 cm.
    moved = scene.replaced(
        *[
            o.moved(
                Pose2(
                    o.pose.x + rng.uniform(-0.03, 0.03),
                    o.pose.y + rng.uniform(-0.03, 0.03),
                    o.pose.yaw + rng.uniform(-0.2, 0.2),
                )
            )
            for o in scene.objects
        ]
    )
    images = render_scene(moved, intrinsics=intr, X_TC=X_TC)
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=scene)
    assert obs.scene.ids == scene.ids and obs.missing == ()
    for truth in moved.objects:
        seen = obs.scene.get(truth.id)
        assert math.hypot(seen.pose.x - truth.pose.x, seen.pose.y - truth.pose.y) < 0.005
    # Observing again with the observation as the prior keeps every id.
    again = observe_images(images.rgb, images.depth, intr, X_TC, prior=obs.scene)
    assert again.scene.ids == obs.scene.ids


def test_twin_labeller_new_and_missing_objects(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "kitchen_five.yaml")
    without_carrot = scene
    world = type(scene)(
        scene.name, scene.workspace, tuple(o for o in scene.objects if o.id != "carrot")
    )
    images = render_scene(world, intrinsics=intr, X_TC=X_TC)
    seg = DepthSegmenter().segment(images.rgb, images.depth, intrinsics=intr, X_TC=X_TC)
    lab = TwinLabeller().label(seg.segments, prior=without_carrot)
    assert lab.missing == ("carrot",)
    assert any("carrot not seen" in w for w in lab.warnings)
    # With no prior, everything is new: object_1.., labelled others.
    lab = TwinLabeller().label(seg.segments, prior=None)
    assert sorted(a.id for a in lab.assignments) == [f"object_{k}" for k in range(1, 5)]
    assert {a.label for a in lab.assignments} == {"others"}


def test_best_matches_argmax_of_cosine_similarity():
    texts = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    images = np.array([[0.1, 0.9, 0.0], [5.0, 0.0, 1.0], [0.0, 0.2, 0.3]])
    best, sims = best_matches(images, texts)
    assert list(best) == [1, 0, 2]
    assert sims[1] == pytest.approx(5 / math.sqrt(26))


def test_crop_masked_blanks_background():
    rgb = np.full((40, 50, 3), 7, np.uint8)
    mask = np.zeros((40, 50), bool)
    mask[10:20, 15:30] = True
    crop = crop_masked(rgb, mask, pad=2)
    assert crop.shape == (14, 19, 3)
    assert (crop[2:12, 2:17] == 7).all() and (crop[0] == 255).all()


@pytest.mark.slow
def test_clip_labeller_random_model_end_to_end(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC)
    seg = DepthSegmenter().segment(images.rgb, images.depth, intrinsics=intr, X_TC=X_TC)
    clip = ClipLabeller("ViT-B-32", pretrained=None)
    emb = clip.encode_text(["eggplant", "plate", "others"])
    assert emb.shape == (3, 512) and np.allclose(np.linalg.norm(emb, axis=1), 1.0, atol=1e-5)
    lab = clip.label(seg.segments, rgb=images.rgb, prior=scene)
    assert len(lab.assignments) == 2
    assert {a.label for a in lab.assignments} <= {"eggplant", "plate", "others"}
    assert len({a.id for a in lab.assignments}) == 2


def test_missing_weights_messages(tmp_path):
    with pytest.raises(PerceptionError, match="sam_vit_b_01ec64.pth"):
        SamSegmenter(tmp_path / "sam_vit_b_01ec64.pth")
    with pytest.raises(PerceptionError, match="do not exist"):
        ClipLabeller("ViT-B-32", pretrained=str(tmp_path / "clip.bin"))


def test_nms_removes_duplicates():
    a = np.zeros((20, 20), bool)
    a[2:10, 2:10] = True
    b = a.copy()
    b[2:10, 10] = True  # nearly the same mask
    c = np.zeros((20, 20), bool)
    c[12:18, 12:18] = True
    assert nms_masks([a, b, c], [0.9, 0.95, 0.8], iou_threshold=0.6) == [1, 2]


def _tiny_sam():
    import torch
    from segment_anything.modeling import (
        ImageEncoderViT,
        MaskDecoder,
        PromptEncoder,
        Sam,
        TwoWayTransformer,
    )

    torch.manual_seed(0)
    img, dim = 256, 64
    return Sam(
        image_encoder=ImageEncoderViT(
            img_size=img,
            patch_size=16,
            embed_dim=dim,
            depth=1,
            num_heads=2,
            out_chans=dim,
            window_size=0,
            global_attn_indexes=(),
        ),
        prompt_encoder=PromptEncoder(
            embed_dim=dim,
            image_embedding_size=(img // 16, img // 16),
            input_image_size=(img, img),
            mask_in_chans=8,
        ),
        mask_decoder=MaskDecoder(
            num_multimask_outputs=3,
            transformer=TwoWayTransformer(depth=1, embedding_dim=dim, mlp_dim=128, num_heads=2),
            transformer_dim=dim,
            iou_head_depth=2,
            iou_head_hidden_dim=64,
        ),
    )


def test_sam_segmenter_plumbing_on_a_tiny_random_model(view):
    intr, X_TC = view
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC)
    sam = SamSegmenter(
        model=_tiny_sam(),
        points_per_side=4,
        iou_threshold=-1e9,
        min_area_px=1,
        max_area_fraction=1.0,
        table_m=-1.0,
    )
    points = sam.prompt_grid(intr.width, intr.height)
    assert points.shape == (16, 2)
    masks, scores = sam.predict_masks(images.rgb, points[:3])
    assert masks.shape == (3, 480, 640) and masks.dtype == bool and scores.shape == (3,)
    seg = sam.segment(images.rgb, images.depth, intrinsics=intr, X_TC=X_TC)
    assert seg.plane is not None
    for s in seg.segments:  # whatever a random model finds gets boxes and footprints
        assert s.mask.shape == (480, 640) and s.area_px > 0
    with pytest.raises(PerceptionError, match="640x480"):
        sam.segment(images.rgb[:100], None, intrinsics=intr, X_TC=X_TC)
    # And through observe_images: whatever a random SAM finds becomes a valid scene.
    sam.points_per_side = 2
    obs = observe_images(images.rgb, images.depth, intr, X_TC, prior=scene, segmenter=sam)
    assert set(obs.scene.ids) >= set(scene.ids)  # unseen known objects are kept, flagged
