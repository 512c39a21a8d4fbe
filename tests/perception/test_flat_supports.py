"""Flat things on flat supports (issue 23): a phone 8 mm thick on a 12 mm notebook, a
5 mm coaster on a 20 mm tray. They rise less above their support than the 1 cm steps the
depth segmenter cuts at; they are found by their height above the support's top.
"""

import math

import numpy as np
import pytest

from twin.cell import load_cell_config
from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
from twin.perception.measure import Segment
from twin.perception.observe import observe_images
from twin.perception.render import render_scene
from twin.perception.segment import DepthSegmenter
from twin.perception.support import split_on_supports
from twin.scene import ObjectState, Pose2, Scene, Workspace


@pytest.fixture(scope="module")
def view():
    intr = intrinsics_from_cell(load_cell_config())
    return intr, overview_camera_pose(intr)


def _obj(oid, shape, size, x, y, yaw_deg=0.0, *, on=None, support=False, color=(0.5, 0.5, 0.5)):
    return ObjectState(
        oid, oid, shape, size, Pose2(x, y, math.radians(yaw_deg)), support, on, color
    )


DESK = Scene(
    "desk",
    Workspace(),
    (
        _obj(
            "notebook",
            "box",
            (0.21, 0.148, 0.012),
            -0.16,
            0.06,
            10,
            support=True,
            color=(0.2, 0.55, 0.3),
        ),
        _obj(
            "phone",
            "box",
            (0.147, 0.071, 0.008),
            -0.17,
            0.08,
            25,
            on="notebook",
            color=(0.1, 0.1, 0.1),
        ),
        _obj(
            "tray", "box", (0.30, 0.22, 0.02), 0.15, -0.05, -5, support=True, color=(0.7, 0.5, 0.3)
        ),
        _obj(
            "coaster",
            "cylinder",
            (0.10, 0.10, 0.005),
            0.09,
            -0.01,
            on="tray",
            color=(0.78, 0.62, 0.45),
        ),
        _obj("mug", "cylinder", (0.08, 0.08, 0.09), 0.05, 0.17, color=(0.9, 0.9, 0.85)),
    ),
)


def _observe(scene, view, *, prior=None, noise=0.0):
    intr, X_TC = view
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC, depth_noise_m=noise, seed=3)
    return observe_images(
        images.rgb, images.depth, intr, X_TC, prior=prior, workspace=scene.workspace
    )


def _match(observed, truth):
    # Each true object's nearest observed one (within 3 cm), or None.
    out = {}
    for o in truth.objects:
        best = min(
            observed.objects, key=lambda b: math.hypot(b.pose.x - o.pose.x, b.pose.y - o.pose.y)
        )
        d = math.hypot(best.pose.x - o.pose.x, best.pose.y - o.pose.y)
        out[o.id] = best if d < 0.03 else None
    return out


def _yaw_off(a, b, period):
    d = (a - b) % period
    return math.degrees(min(d, period - d))


@pytest.mark.parametrize("noise", [0.0, 0.0015])
def test_phone_on_notebook_and_coaster_on_tray_found_without_prior(view, noise):
    obs = _observe(DESK, view, noise=noise)
    seen = _match(obs.scene, DESK)
    assert all(seen.values()), {k: v for k, v in seen.items() if v is None}
    assert len(obs.scene.objects) == len(DESK.objects)  # no phantoms
    for oid in ("phone", "coaster", "notebook", "tray"):
        t, o = DESK.get(oid), seen[oid]
        assert math.hypot(o.pose.x - t.pose.x, o.pose.y - t.pose.y) < 0.004, oid
        assert sorted(o.size[:2]) == pytest.approx(sorted(t.size[:2]), abs=0.006), oid
        # A top is the 98th percentile of its heights: depth noise adds about 2 sigma.
        assert o.size[2] == pytest.approx(t.size[2], abs=0.003 + 2 * noise), oid
        assert obs.scene.base_height(o) == pytest.approx(DESK.base_height(t), abs=0.003), oid
    assert _yaw_off(seen["phone"].pose.yaw, DESK.get("phone").pose.yaw, math.pi) < 2.0
    # Each rests on its support, not on the table.
    assert seen["phone"].on == seen["notebook"].id
    assert seen["coaster"].on == seen["tray"].id
    assert seen["notebook"].on is None and seen["tray"].on is None


def test_flat_objects_keep_their_ids_and_supports_with_a_prior(view):
    prior = DESK.replaced(
        DESK.get("phone").moved(Pose2(-0.16, 0.07, math.radians(20)), on="notebook"),
        DESK.get("coaster").moved(Pose2(0.10, -0.02, 0.0), on="tray"),
    )
    obs = _observe(DESK, view, prior=prior)
    assert obs.missing == ()
    assert set(obs.scene.ids) == set(DESK.ids)
    for oid in ("phone", "coaster"):
        t, o = DESK.get(oid), obs.scene.get(oid)
        assert math.hypot(o.pose.x - t.pose.x, o.pose.y - t.pose.y) < 0.004, oid
        assert o.on == t.on
        assert o.z == pytest.approx(DESK.base_height(t), abs=0.003)


def test_a_rounded_top_is_not_cut_into_bands(view):
    # A croissant-like ellipsoid on a tray: its dome spans many heights, no level step.
    scene = Scene(
        "dome",
        Workspace(),
        (
            _obj("tray", "box", (0.30, 0.22, 0.02), 0.0, 0.0, support=True),
            _obj("croissant", "ellipsoid", (0.12, 0.06, 0.04), 0.03, 0.02, 30, on="tray"),
            _obj("potato", "ellipsoid", (0.09, 0.06, 0.05), -0.2, 0.15),
        ),
    )
    obs = _observe(scene, view)
    assert len(obs.scene.objects) == 3
    seen = _match(obs.scene, scene)
    assert seen["croissant"].on == seen["tray"].id


def test_split_on_supports_leaves_one_flat_object_whole(view):
    # A single box on the table has one level: nothing to split.
    intr, X_TC = view
    scene = Scene("one", Workspace(), (_obj("book", "box", (0.24, 0.17, 0.03), 0.0, 0.0),))
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC)
    seg = DepthSegmenter().segment(images.rgb, images.depth, intrinsics=intr, X_TC=X_TC)
    out = split_on_supports(
        seg.segments, depth=images.depth, points=seg.points, heights=seg.heights
    )
    assert len(out) == 1 and isinstance(out[0], Segment)
    assert out[0].area_px == seg.segments[0].area_px
    assert np.array_equal(out[0].mask, seg.segments[0].mask)


def test_an_object_not_seen_is_reported_where_expected_and_kept(view):
    # The twin has the phone on the notebook and a 1 mm card on the tray; the table has
    # neither the phone (taken away) nor anything depth could see of the card.
    from twin.execution.base import Capture
    from twin.execution.closed_loop import LoopConfig, compare
    from twin.execution.look_labeller import observe_look
    from twin.perception.observe import NOT_FOUND, TOO_FLAT

    card = _obj("card", "box", (0.086, 0.054, 0.001), 0.17, -0.08, on="tray")
    prior = Scene("desk", Workspace(), (*DESK.objects, card))
    prior = prior.replaced(prior.get("card").moved(card.pose, on="tray"))
    truth = Scene("desk", Workspace(), tuple(o for o in DESK.objects if o.id != "phone"))
    intr, X_TC = view
    images = render_scene(truth, intrinsics=intr, X_TC=X_TC)
    obs = observe_look(Capture(images.rgb, images.depth, intr, X_TC), prior)
    by_id = {n.id: n for n in obs.not_seen}
    assert set(by_id) == {"phone", "card"}
    phone = by_id["phone"]
    assert phone.reason == NOT_FOUND and phone.on == "notebook"
    assert (phone.expected.x, phone.expected.y) == (
        prior.get("phone").pose.x,
        prior.get("phone").pose.y,
    )
    assert phone.z == pytest.approx(0.012)
    assert by_id["card"].reason == TOO_FLAT and by_id["card"].z == pytest.approx(0.02)
    # Neither is dropped from the observed state: both stay where the twin had them.
    for oid in ("phone", "card"):
        assert (
            obs.scene.get(oid).pose == prior.get(oid).pose
            and obs.scene.get(oid).on == prior.get(oid).on
        )
    assert obs.missing == ("phone",)
    assert any(
        w.startswith("phone not seen") and "expected at (-0.170, +0.080) on notebook" in w
        for w in obs.warnings
    ), obs.warnings
    # The loop still counts the phone as vanished, and says where it was expected.
    (v,) = [d for d in compare(prior, obs.scene, LoopConfig(), not_seen=obs.missing) if d.vanished]
    assert v.object_id == "phone" and v.expected_xy == (-0.17, 0.08)
    assert "at (-0.170, +0.080) on notebook" in v.describe()
