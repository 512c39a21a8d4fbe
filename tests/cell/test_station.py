"""The station built from scenes: objects as free bodies, state setters, camera, simulation."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from pydrake.geometry import Convex, Cylinder, Ellipsoid
from pydrake.systems.analysis import Simulator
from pydrake.systems.primitives import ConstantVectorSource

from twin.cell_check import penetrations
from twin.errors import SceneError
from twin.materials import object_friction
from twin.objects import ELLIPSE_SIDES, object_geometries, object_pose
from twin.scene import Pose2, load_scene
from twin.station import build_station

SCENES = sorted((Path(__file__).resolve().parents[2] / "examples" / "scenes").glob("*.yaml"))


@pytest.fixture(scope="module")
def kitchen():
    return load_scene(Path(SCENES[0]).parent / "kitchen_five.yaml")


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_every_example_scene_builds_with_objects_at_their_poses(path):
    scene = load_scene(path)
    station = build_station(scene)
    context = station.create_default_context()
    assert sorted(station.objects) == sorted(scene.ids)
    for obj in scene.objects:
        instance = station.objects[obj.id]
        assert station.plant.GetModelInstanceName(instance) == obj.id
        body = station.plant.GetBodyByName(obj.id, instance)
        assert body.is_floating_base_body()
        assert body.default_mass() == pytest.approx(obj.estimated_mass())
        X = station.object_pose(context, obj.id)
        assert X.translation() == pytest.approx(
            [obj.pose.x, obj.pose.y, scene.base_height(obj) + obj.height / 2]
        )
        yaw = math.atan2(X.rotation().matrix()[1, 0], X.rotation().matrix()[0, 0])
        assert math.isclose(math.cos(yaw - obj.pose.yaw), 1.0, abs_tol=1e-9)
    # The arm starts at home_q, the gripper open.
    assert station.arm_q(context) == pytest.approx(station.cell.home())
    assert station.gripper_opening(context) == pytest.approx(0.110)


def test_object_shapes_follow_the_scene(kitchen):
    station = build_station(kitchen)
    inspector = station.scene_graph.model_inspector()
    for obj in kitchen.objects:
        # The solid itself; the small rest spheres under a flat bottom are extra.
        (gid,) = [
            g
            for g in station.plant.GetCollisionGeometriesForBody(station.object_body(obj.id))
            if inspector.GetName(g).endswith("_collision")
        ]
        shape = inspector.GetShape(gid)
        props = inspector.GetProximityProperties(gid)
        # Each object's own coefficient (scene ``friction``, else its label's: twin.materials).
        mu = props.GetProperty("material", "coulomb_friction").static_friction()
        assert mu == pytest.approx(object_friction(obj))
        if obj.shape == "cylinder":
            assert isinstance(shape, Cylinder)
            assert (shape.radius(), shape.length()) == pytest.approx((obj.size[0] / 2, obj.height))
        elif obj.shape == "ellipsoid":
            assert isinstance(shape, Ellipsoid)
            assert (shape.a(), shape.b(), shape.c()) == pytest.approx(np.array(obj.size) / 2)
    # Labels set the coefficient: a carrot's skin is not a glazed plate.
    assert object_friction(kitchen.get("carrot")) == pytest.approx(0.5)
    assert object_friction(kitchen.get("plate")) == pytest.approx(0.4)


def test_a_container_is_its_floor_and_walls(kitchen):
    bowl = dataclasses.replace(kitchen.get("plate"), size=(0.16, 0.16, 0.06), container=True)
    station = build_station(kitchen.replaced(bowl))
    inspector = station.scene_graph.model_inspector()
    names = {
        inspector.GetName(g)
        for g in station.plant.GetCollisionGeometriesForBody(station.object_body("plate"))
        if "_collision" in inspector.GetName(g)
    }
    assert names == {f"plate::plate_collision{suffix}" for suffix, _, _ in object_geometries(bowl)}
    assert "plate::plate_collision_floor" in names and len(names) > 2


def test_elliptic_cylinder_is_a_convex_prism_inside_its_footprint(kitchen):
    plate = kitchen.get("plate")
    oval = dataclasses.replace(plate, size=(0.24, 0.16, 0.02))
    station = build_station(kitchen.replaced(oval))
    inspector = station.scene_graph.model_inspector()
    (gid,) = [
        g
        for g in station.plant.GetCollisionGeometriesForBody(station.object_body("plate"))
        if inspector.GetName(g).endswith("_collision")
    ]
    shape = inspector.GetShape(gid)
    assert isinstance(shape, Convex)
    hull = shape.GetConvexHull()
    v = np.array([hull.vertex(i) for i in range(hull.num_vertices())])
    assert len(v) == 2 * ELLIPSE_SIDES
    assert v.max(axis=0) == pytest.approx([0.12, 0.08, 0.01], abs=1e-6)
    # Its corners lie on the ellipse.
    assert (v[:, 0] / 0.12) ** 2 + (v[:, 1] / 0.08) ** 2 == pytest.approx(1.0, abs=1e-5)


def test_object_on_a_support_stands_on_its_top(kitchen):
    eggplant = kitchen.get("eggplant").moved(Pose2(0.0, 0.01, 0.3), on="plate")
    scene = kitchen.replaced(eggplant)
    X = object_pose(scene, eggplant)
    assert X.translation()[2] == pytest.approx(0.02 + 0.03)


def test_set_object_poses_updates_the_twin_and_rejects_other_objects(kitchen):
    station = build_station(kitchen)
    context = station.create_default_context()
    moved = kitchen.replaced(kitchen.get("potato").moved(Pose2(-0.1, 0.2, 1.0)))
    station.set_object_poses(context, moved)
    X = station.object_pose(context, "potato")
    assert X.translation() == pytest.approx([-0.1, 0.2, 0.025])
    assert X.rotation().matrix()[1, 0] == pytest.approx(math.sin(1.0))
    fewer = dataclasses.replace(kitchen, objects=kitchen.objects[1:])
    with pytest.raises(SceneError, match="carrot"):
        station.set_object_poses(context, fewer)
    with pytest.raises(SceneError, match="no object 'ghost'"):
        station.object_body("ghost")


@pytest.mark.parametrize("which", ["home_q", "look_q"])
def test_no_collision_at_home_and_look(kitchen, which):
    station = build_station(kitchen)
    context = station.create_default_context()
    station.set_arm_q(context, getattr(station.cell, which))
    assert penetrations(station, context) == []
    # The arm is well clear of the table and the objects: lowest point of the gripper.
    assert station.tcp_pose(context).translation()[2] > 0.3


def test_collision_query_sees_the_gripper_in_an_object(kitchen):
    # The filters must not hide real contacts: put the TCP inside the plate's rim area.
    station = build_station(kitchen)
    context = station.create_default_context()
    pineapple = kitchen.get("pineapple")
    from twin.cell_check import solve_top_down

    q = solve_top_down(station, (pineapple.pose.x, pineapple.pose.y, 0.1))
    assert q is not None
    station.set_arm_q(context, q)
    pairs = penetrations(station, context)
    assert any("pineapple" in a or "pineapple" in b for a, b, _ in pairs)


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_camera_at_look_sees_table_and_every_object(path):
    kitchen = load_scene(path)
    station = build_station(kitchen, camera=True)
    context = station.create_default_context()
    station.set_arm_q(context, station.cell.look())
    rgb = np.asarray(station.diagram.GetOutputPort("rgb_image").Eval(context).data)
    label = np.asarray(station.diagram.GetOutputPort("label_image").Eval(context).data)[..., 0]
    depth = np.asarray(station.diagram.GetOutputPort("depth_image").Eval(context).data)[..., 0]
    assert rgb.shape == (480, 640, 4)
    table_label = int(station.plant.GetBodyByName("table", station.table).index())
    assert (label == table_label).mean() > 0.3
    for obj in kitchen.objects:
        assert (label == station.render_label(obj.id)).sum() > 200, obj.id
    # Nothing of the arm or gripper in view: every pixel is the table or an object.
    known = {table_label, *(station.render_label(i) for i in kitchen.ids)}
    assert set(np.unique(label)) <= known
    # The table plane is ~0.70 m away at the image centre's surroundings.
    assert 0.5 < float(np.median(depth)) < 0.71


def test_discrete_station_holds_the_arm_and_objects_rest(kitchen):
    station = build_station(kitchen, time_step=0.002)
    assert set(station.exported_inputs) == {"arm_desired_state", "gripper_desired_state"}
    context = station.create_default_context()
    simulator = Simulator(station.diagram, context)
    simulator.AdvanceTo(0.3)
    assert station.arm_q(context) == pytest.approx(station.cell.home(), abs=2e-3)
    for obj in kitchen.objects:
        X = station.object_pose(context, obj.id)
        assert X.translation() == pytest.approx(object_pose(kitchen, obj).translation(), abs=3e-3)


def test_hold_position_holds_a_new_configuration(kitchen):
    station = build_station(kitchen, time_step=0.002)
    context = station.create_default_context()
    station.set_arm_q(context, station.cell.look())
    station.set_gripper_opening(context, 0.06)
    station.hold_position(context)
    Simulator(station.diagram, context).AdvanceTo(0.2)
    assert station.arm_q(context) == pytest.approx(station.cell.look(), abs=2e-3)
    assert station.gripper_opening(context) == pytest.approx(0.06, abs=1e-3)


def test_extend_hook_connects_a_controller_before_build(kitchen):
    target = np.concatenate([np.array(kitchen and (0.2, -1.6, 1.4, -1.4, -1.57, 0.0)), np.zeros(6)])

    def add_controller(parts):
        source = parts.builder.AddSystem(ConstantVectorSource(target))
        parts.builder.Connect(
            source.get_output_port(), parts.plant.get_desired_state_input_port(parts.arm)
        )

    station = build_station(kitchen, time_step=0.002, extend=add_controller)
    assert set(station.exported_inputs) == {"gripper_desired_state"}
    context = station.create_default_context()
    Simulator(station.diagram, context).AdvanceTo(1.0)
    assert station.arm_q(context) == pytest.approx(target[:6], abs=2e-2)


def test_setters_accept_a_plant_context_too(kitchen):
    station = build_station(kitchen)
    plant_context = station.plant.CreateDefaultContext()
    station.set_arm_q(plant_context, station.cell.look())
    station.set_gripper_opening(plant_context, 0.04)
    assert station.arm_q(plant_context) == pytest.approx(station.cell.look())
    assert station.gripper_opening(plant_context) == pytest.approx(0.04)
    with pytest.raises(ValueError, match="6 joint angles"):
        station.set_arm_q(plant_context, [0.0] * 5)


def test_rg2_grasps_and_lifts_an_object_in_simulation(kitchen):
    # Fingers around the potato's narrow side, close, lift the TCP 10 cm: the potato
    # comes along, held by friction between the pads.
    from pydrake.systems.primitives import TrajectorySource
    from pydrake.trajectories import PiecewisePolynomial

    from twin.cell_check import solve_top_down

    potato = kitchen.get("potato")
    probe = build_station(kitchen)
    q_grasp = solve_top_down(probe, (potato.pose.x, potato.pose.y, potato.height / 2), yaw=0.0)
    q_lift = solve_top_down(
        probe, (potato.pose.x, potato.pose.y, potato.height / 2 + 0.1), yaw=0.0, seeds=[q_grasp]
    )
    assert q_grasp is not None and q_lift is not None
    path = PiecewisePolynomial.FirstOrderHold(
        [0.0, 0.8, 1.6, 2.0], np.column_stack([q_grasp, q_grasp, q_lift, q_lift])
    )

    def drive_arm(parts):
        source = parts.builder.AddSystem(TrajectorySource(path, output_derivative_order=1))
        parts.builder.Connect(
            source.get_output_port(), parts.plant.get_desired_state_input_port(parts.arm)
        )

    station = build_station(kitchen, time_step=0.002, extend=drive_arm)
    context = station.create_default_context()
    station.set_arm_q(context, q_grasp)
    station.exported_inputs["gripper_desired_state"].FixValue(context, np.zeros(4))
    Simulator(station.diagram, context).AdvanceTo(2.0)
    # The pads hold it (SAP contact lets the ellipsoid roll a little in the grasp, so the
    # opening lies between its height and its width).
    assert potato.height - 5e-3 < station.gripper_opening(context) < potato.width + 2e-3
    p = station.object_pose(context, "potato").translation()
    assert p[:2] == pytest.approx([potato.pose.x, potato.pose.y], abs=5e-3)
    assert p[2] == pytest.approx(potato.height / 2 + 0.1, abs=1e-2)
    # Nothing else moved.
    for obj in kitchen.objects:
        if obj.id != "potato":
            q = station.object_pose(context, obj.id).translation()
            assert q == pytest.approx(object_pose(kitchen, obj).translation(), abs=2e-3)
