"""One solid per scene object: the station, the collision model, the verifier's geometry
twin and the renderer all see the same shape at the same X_TO."""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.geometry import Convex, Cylinder, Role

from twin.objects import ELLIPSE_SIDES, is_round, object_pose, object_shape
from twin.scene import ObjectState, Pose2, Scene, Workspace


@pytest.fixture(scope="module")
def scene() -> Scene:
    tray = ObjectState(
        "tray", "tray", "box", (0.26, 0.18, 0.02), Pose2(0.10, 0.05, 0.3), support=True
    )
    return Scene(
        "solids",
        Workspace(0.70, 0.50),
        (
            tray,
            # An elliptic cylinder resting on the tray (its bottom at the tray's top).
            ObjectState(
                "dish", "dish", "cylinder", (0.12, 0.08, 0.03), Pose2(0.10, 0.05, 0.7), on="tray"
            ),
            # Round within the tolerance: a Drake Cylinder everywhere.
            ObjectState("cup", "cup", "cylinder", (0.08, 0.08004, 0.10), Pose2(-0.20, 0.10)),
            ObjectState("egg", "egg", "ellipsoid", (0.20, 0.07, 0.06), Pose2(-0.15, -0.12, -0.4)),
            ObjectState("phone", "phone", "box", (0.15, 0.075, 0.009), Pose2(0.20, -0.15, 1.2)),
        ),
    ).settled()


def _solids(query, names) -> dict[str, tuple]:
    # name -> (lowest and highest corner in T of its oriented bounding box, X_WG) of each
    # object's proximity geometry (the solid itself, not any contact helper).
    inspector = query.inspector()
    out = {}
    for gid in inspector.GetAllGeometryIds(Role.kProximity):
        name = names(inspector, gid)
        if name is None or not inspector.GetName(gid).endswith(("_collision", name)):
            continue
        obb = query.ComputeObbInWorld(gid)
        X = obb.pose()
        h = obb.half_width()
        corners = np.array(
            [
                X.multiply(np.array([sx, sy, sz]) * h)
                for sx in (-1, 1)
                for sy in (-1, 1)
                for sz in (-1, 1)
            ]
        )
        out[name] = (
            corners.min(axis=0),
            corners.max(axis=0),
            query.GetPoseInWorld(gid).GetAsMatrix4(),
        )
    return out


def _station_solids(station, context):
    plant = station.plant

    def names(inspector, gid):
        body = plant.GetBodyFromFrameId(inspector.GetFrameId(gid))
        return body.name() if body.name() in station.objects else None

    sg_context = station.scene_graph.GetMyContextFromRoot(context)
    return _solids(station.scene_graph.get_query_output_port().Eval(sg_context), names)


def test_the_station_the_collision_model_and_the_geometry_twin_agree(scene):
    from twin.motion.model import CollisionModel
    from twin.station import build_station
    from twin.verification.geometry import GeometryTwin

    station = build_station(scene)
    want = _station_solids(station, station.create_default_context())
    assert sorted(want) == sorted(scene.ids)
    for obj in scene.objects:
        lower, upper, X = want[obj.id]
        assert X == pytest.approx(object_pose(scene, obj).GetAsMatrix4())
        # The bottom sits on what the object rests on.
        assert lower[2] == pytest.approx(scene.base_height(obj), abs=1e-6)
        assert upper[2] == pytest.approx(scene.base_height(obj) + obj.height, abs=1e-6)

    model = CollisionModel(station)
    model.configure(scene, opening=0.05)
    model.checker.UpdatePositions(model.full_q(np.asarray(station.cell.look_q, float)))
    query = model.checker.model_context().GetQueryObject()

    def model_names(inspector, gid):
        body = model.plant.GetBodyFromFrameId(inspector.GetFrameId(gid))
        return body.name() if body.name() in model.objects else None

    got = _solids(query, model_names)
    twin = GeometryTwin(scene)
    twin.distances(scene)
    twin_query = twin._scene_graph.get_query_output_port().Eval(twin._context)
    from_twin = _solids(
        twin_query, lambda i, g: i.GetName(g) if i.GetName(g) in scene.ids else None
    )
    for other in (got, from_twin):
        assert sorted(other) == sorted(want)
        for oid, (lo, up, X) in want.items():
            assert other[oid][0] == pytest.approx(lo, abs=1e-9), oid
            assert other[oid][1] == pytest.approx(up, abs=1e-9), oid
            assert other[oid][2] == pytest.approx(X, abs=1e-9), oid


def test_one_rule_for_round_and_one_solid_for_elliptic_cylinders(scene):
    cup, dish = scene.get("cup"), scene.get("dish")
    assert is_round(cup) and isinstance(object_shape(cup), Cylinder)
    assert not is_round(dish)
    shape = object_shape(dish)
    assert isinstance(shape, Convex) and shape.GetConvexHull().num_vertices() == 2 * ELLIPSE_SIDES
    # Built once: every user gets the very same shape.
    assert object_shape(dish) is shape


def test_the_renderer_draws_that_solid(scene):
    from pydrake.math import RigidTransform, RollPitchYaw

    from twin.perception.camera import Intrinsics
    from twin.perception.render import render_scene

    intr = Intrinsics(320, 240, 300.0, 300.0, 160.0, 120.0)
    height = 0.60
    X_TC = RigidTransform(RollPitchYaw(np.pi, 0.0, 0.0), [0.10, 0.05, height])
    images = render_scene(scene, intrinsics=intr, X_TC=X_TC)
    dish = scene.get("dish")
    label = next(k for k, v in images.label_ids.items() if v == "dish")
    mask = images.label == label
    top = scene.base_height(dish) + dish.height
    # Its top is where the station has it (depth from the camera) ...
    assert np.median(images.depth[mask]) == pytest.approx(height - top, abs=1e-4)
    # ... and its footprint is the prism's: area of the 32-gon inscribed in the ellipse.
    a, b = dish.size[0] / 2, dish.size[1] / 2
    area = 0.5 * ELLIPSE_SIDES * a * b * np.sin(2 * np.pi / ELLIPSE_SIDES)
    pixels = area * (300.0 / (height - top)) ** 2
    assert mask.sum() == pytest.approx(pixels, rel=0.03)


def test_x_to_stands_an_object_on_its_support_or_at_its_own_z(scene):
    from dataclasses import replace

    dish, tray = scene.get("dish"), scene.get("tray")
    # On the tray: its bottom at the tray's top, whatever z it was given.
    X = object_pose(scene, replace(dish, z=0.5))
    assert X.translation()[2] == pytest.approx(tray.height + dish.height / 2)
    # On nothing: at its own z (a measured height above the table).
    free = replace(scene.get("phone"), z=0.03)
    X = object_pose(scene.replaced(free), free)
    assert X.translation()[2] == pytest.approx(0.03 + free.height / 2)
    assert X.rotation().matrix()[1, 0] == pytest.approx(np.sin(free.pose.yaw))
