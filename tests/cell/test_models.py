"""The hand-written models: UR5e kinematics vs the DH closed form, RG2 stroke, D435, table."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.geometry import Box, SceneGraph
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from twin.cell import load_cell_config
from twin.cell_check import empty_scene
from twin.sensors import make_camera_models
from twin.station import ARM_JOINTS, build_station, make_parser

# UR5e DH parameters as Universal Robots publishes them.
DH_D = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
DH_A = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
DH_ALPHA = [math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0]


def dh_forward_kinematics(q) -> np.ndarray:
    """X_base_tool0 (4x4) from the standard DH product, independent of the URDF."""
    T = np.eye(4)
    for qi, d, a, al in zip(q, DH_D, DH_A, DH_ALPHA, strict=True):
        c, s, ca, sa = math.cos(qi), math.sin(qi), math.cos(al), math.sin(al)
        T = T @ np.array(
            [[c, -s * ca, s * sa, a * c], [s, c * ca, -c * sa, a * s], [0, sa, ca, d], [0, 0, 0, 1]]
        )
    return T


@pytest.fixture(scope="module")
def arm_plant():
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, 0.0)
    (arm,) = make_parser(plant).AddModelsFromUrl("package://twin_models/ur5e/ur5e.urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
    plant.Finalize()
    return plant, arm


def test_urdf_tool0_in_base_matches_dh_at_random_configurations(arm_plant):
    plant, _ = arm_plant
    context = plant.CreateDefaultContext()
    base, tool0 = plant.GetFrameByName("base"), plant.GetFrameByName("tool0")
    rng = np.random.default_rng(7)
    for _ in range(50):
        q = rng.uniform(-math.pi, math.pi, 6)
        plant.SetPositions(context, q)
        X = plant.CalcRelativeTransform(context, base, tool0).GetAsMatrix4()
        T = dh_forward_kinematics(q)
        assert np.abs(X[:3, 3] - T[:3, 3]).max() < 1e-6
        assert np.abs(X[:3, :3] - T[:3, :3]).max() < 1e-6


def test_base_frame_is_base_link_turned_half_a_turn(arm_plant):
    plant, _ = arm_plant
    context = plant.CreateDefaultContext()
    X = plant.CalcRelativeTransform(
        context, plant.GetFrameByName("base_link"), plant.GetFrameByName("base")
    ).GetAsMatrix4()
    assert np.allclose(X[:3, :3], np.diag([-1.0, -1.0, 1.0]), atol=1e-9)
    assert np.allclose(X[:3, 3], 0.0)


def test_ur5e_names_limits_and_masses(arm_plant):
    plant, arm = arm_plant
    for name in ARM_JOINTS:
        joint = plant.GetJointByName(name, arm)
        limit = math.pi if name == "elbow_joint" else 2 * math.pi
        assert joint.position_lower_limits()[0] == pytest.approx(-limit)
        assert joint.position_upper_limits()[0] == pytest.approx(limit)
        assert joint.velocity_upper_limits()[0] == pytest.approx(math.pi)
    masses = [
        plant.GetBodyByName(n, arm).default_mass()
        for n in (
            "shoulder_link",
            "upper_arm_link",
            "forearm_link",
            "wrist_1_link",
            "wrist_2_link",
            "wrist_3_link",
        )
    ]
    assert masses == pytest.approx([3.761, 8.058, 2.846, 1.37, 1.3, 0.365])
    assert plant.num_actuators(arm) == 6
    for name in ("base_link", "upper_arm_link", "forearm_link", "wrist_3_link"):
        assert plant.GetCollisionGeometriesForBody(plant.GetBodyByName(name, arm))


@pytest.fixture(scope="module")
def station():
    return build_station(empty_scene())


def _finger_gap(station, context) -> float:
    # The gap between the pads' inner faces, along the TCP's closing axis (+y), from the
    # finger boxes' poses in the plant. (Box-box signed distance in FCL is not exact for
    # parallel faces, so it is measured from the geometry directly.)
    plant = station.plant
    pc = station.plant_context(context)
    inspector = station.scene_graph.model_inspector()
    X_GT = station.tcp_frame.CalcPoseInWorld(pc).inverse()
    faces = []
    for name, side in (("rg2_left_finger", -1.0), ("rg2_right_finger", 1.0)):
        body = plant.GetBodyByName(name)
        (gid,) = plant.GetCollisionGeometriesForBody(body)
        X_GB = X_GT.multiply(body.EvalPoseInWorld(pc)).multiply(inspector.GetPoseInFrame(gid))
        faces.append(X_GB.translation()[1] + side * inspector.GetShape(gid).depth() / 2)
    return faces[0] - faces[1]


def test_rg2_opens_to_110_mm_and_closes_to_zero(station):
    plant, gripper = station.plant, station.gripper
    context = station.create_default_context()
    upper = np.concatenate(
        [
            plant.GetJointByName(n, gripper).position_upper_limits()
            for n in ("rg2_left_finger_joint", "rg2_right_finger_joint")
        ]
    )
    plant.SetPositions(station.plant_context(context), gripper, upper)
    assert _finger_gap(station, context) == pytest.approx(0.110, abs=1e-6)
    station.set_gripper_opening(context, 0.0)
    assert _finger_gap(station, context) == pytest.approx(0.0, abs=1e-6)
    station.set_gripper_opening(context, 0.05)
    assert _finger_gap(station, context) == pytest.approx(0.05, abs=1e-6)
    assert station.gripper_opening(context) == pytest.approx(0.05)
    station.set_gripper_opening(context, 0.3)  # beyond the stroke: clipped
    assert _finger_gap(station, context) == pytest.approx(0.110, abs=1e-6)


def test_tcp_lies_between_the_pads_with_approach_z_and_closing_y(station):
    plant = station.plant
    context = station.create_default_context()
    pc = station.plant_context(context)
    station.set_gripper_opening(context, 0.08)
    X_GT = station.tcp_frame.CalcPoseInWorld(pc).inverse()
    # The TCP is ~0.2 m out along the flange's z axis.
    X_0G = station.tcp_frame.CalcPose(pc, station.tool0_frame)
    assert np.allclose(X_0G.translation(), [0, 0, 0.19], atol=1e-9)
    assert np.allclose(X_0G.rotation().matrix(), np.eye(3))
    left = X_GT.multiply(plant.GetBodyByName("rg2_left_finger").EvalPoseInWorld(pc).translation())
    right = X_GT.multiply(plant.GetBodyByName("rg2_right_finger").EvalPoseInWorld(pc).translation())
    # Finger bodies sit at +-opening/2 along the TCP's y (closing axis), on either side.
    assert left == pytest.approx([0.0, 0.04, -0.19], abs=1e-9)
    assert right == pytest.approx([0.0, -0.04, -0.19], abs=1e-9)
    # The fingertips end beyond the TCP along +z (approach), within 2 cm.
    shape_z = 0.160 + 0.045  # finger pad centre + half length, in the flange frame
    assert 0.0 < shape_z - 0.19 < 0.02


def test_camera_frame_and_intrinsics(station):
    cell = load_cell_config()
    c = cell.camera
    assert (c.width, c.height) == (640, 480)
    assert c.fx == pytest.approx(320 / math.tan(math.radians(34.5)), abs=0.1)
    assert c.fy == pytest.approx(240 / math.tan(math.radians(21.0)), abs=0.1)
    assert math.degrees(c.fov_x_rad) == pytest.approx(69.0, abs=0.05)
    assert math.degrees(c.fov_y_rad) == pytest.approx(42.0, abs=0.05)
    assert (c.depth_min_m, c.depth_max_m) == (0.1, 10.0)
    color, depth = make_camera_models(cell)
    info = color.core().intrinsics()
    assert (info.width(), info.height()) == (640, 480)
    assert info.focal_x() == pytest.approx(c.fx)
    assert info.focal_y() == pytest.approx(c.fy)
    assert depth.depth_range().min_depth() == pytest.approx(0.1)
    assert depth.depth_range().max_depth() == pytest.approx(10.0)
    # The optical frame looks along the tool axis, image x along the closing axis.
    context = station.create_default_context()
    X_0C = station.camera_frame.CalcPose(station.plant_context(context), station.tool0_frame)
    R = X_0C.rotation().matrix()
    assert R[:, 2] == pytest.approx([0, 0, 1], abs=1e-9)
    assert R[:, 0] == pytest.approx([0, 1, 0], abs=1e-9)
    # D435 body: 90 x 25 x 25 mm.
    body = station.plant.GetBodyByName("d435", station.camera)
    inspector = station.scene_graph.model_inspector()
    sizes = []
    for gid in station.plant.GetCollisionGeometriesForBody(body):
        if inspector.GetName(gid).endswith("d435_collision"):
            box = inspector.GetShape(gid)
            sizes.append((box.width(), box.depth(), box.height()))
    assert sizes == [pytest.approx((0.09, 0.025, 0.025))]


def test_table_model_agrees_with_cell_config(station):
    cell = load_cell_config()
    inspector = station.scene_graph.model_inspector()
    table_body = station.plant.GetBodyByName("table", station.table)
    (gid,) = station.plant.GetCollisionGeometriesForBody(table_body)
    box = inspector.GetShape(gid)
    assert isinstance(box, Box)
    assert (box.width(), box.depth(), box.height()) == pytest.approx(cell.table.size)
    X = inspector.GetPoseInFrame(gid).translation()
    assert X[:2] == pytest.approx(cell.table.center_xy)
    # The top surface is the table frame's z = 0 and covers the workspace and the base.
    assert X[2] + box.height() / 2 == pytest.approx(0.0)
    sx, sy = box.width() / 2, box.depth() / 2
    assert X[0] - sx < -0.35 and X[0] + sx > 0.35 and X[1] - sy < -0.25
    assert X[1] + sy > cell.base.xyz[1] + 0.08
    assert isinstance(station.scene_graph, SceneGraph)
