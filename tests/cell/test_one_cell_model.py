"""One cell model: every number of the cell comes from models/cell.yaml (or the copy
TWIN_CELL names), and the RG2 model draws what cell.yaml says."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml

from tests.support import ROOT, obj
from twin.cell import DEFAULT_CELL_FILE, cell_config, load_cell_config
from twin.scene import Scene, Workspace

RG2 = ROOT / "models" / "rg2" / "rg2.urdf"


def _box(link) -> tuple[list[float], float]:
    """The link's largest collision box: its size and its centre along the tool axis."""
    boxes = []
    for coll in link.findall("collision"):
        box = coll.find("geometry/box")
        if box is not None:
            size = [float(v) for v in box.get("size").split()]
            boxes.append((size, float(coll.find("origin").get("xyz").split()[2])))
    return max(boxes, key=lambda b: float(np.prod(b[0])))


def test_the_rg2_model_draws_the_cells_gripper():
    g = load_cell_config(DEFAULT_CELL_FILE).gripper
    urdf = ET.parse(RG2).getroot()
    links = {link.get("name"): link for link in urdf.findall("link")}
    joints = {j.get("name"): j for j in urdf.findall("joint")}
    finger, z = _box(links["rg2_left_finger"])
    assert finger[:2] == pytest.approx([g.finger_width_m, g.finger_thickness_m])
    # The fingertips (the pads' far ends) and the TCP frame along the tool axis.
    assert z + finger[2] / 2 == pytest.approx(g.length_m)
    tcp = joints["rg2_tcp_fixed_joint"].find("origin").get("xyz").split()
    assert float(tcp[2]) == pytest.approx(g.tcp_offset_m)
    housing, hz = _box(links["rg2_base_link"])
    assert housing[:2] == pytest.approx([g.housing_across_m, g.housing_along_m])
    assert g.tcp_offset_m - (hz + housing[2] / 2) == pytest.approx(g.housing_above_tcp_m)
    # Each finger travels half the stroke; the force stays within the joint's effort.
    limit = joints["rg2_left_finger_joint"].find("limit")
    assert 2 * float(limit.get("upper")) == pytest.approx(g.max_opening_m)
    assert g.force_n <= float(limit.get("effort"))


def test_the_d435_model_is_the_cells_camera_body():
    sdf = ET.parse(ROOT / "models" / "d435" / "d435.sdf").getroot()
    sizes = [[float(v) for v in e.text.split()] for e in sdf.iter("size")]
    assert list(load_cell_config(DEFAULT_CELL_FILE).camera.body_size_m) in sizes


@pytest.fixture
def edited_cell(tmp_path, monkeypatch):
    """A copy of cell.yaml with a 70 mm stroke, half the joint speed and the camera 2 cm
    further out, named by TWIN_CELL."""
    data = yaml.safe_load(DEFAULT_CELL_FILE.read_text())
    data["gripper"]["max_opening_m"] = 0.070
    data["velocity_limits"] = [v / 2 for v in data["velocity_limits"]]
    data["camera"]["mount_xyz"] = [-0.095, 0.0, 0.100]
    path = tmp_path / "cell.yaml"
    path.write_text(yaml.safe_dump(data))
    monkeypatch.setenv("TWIN_CELL", str(path))
    return path


def _scene(*objs):
    return Scene("cell", Workspace(0.70, 0.50), tuple(objs))


WIDE = obj("tin", "box", (0.08, 0.08, 0.06), 0.0, 0.0)


def test_planning_follows_the_cell(edited_cell, monkeypatch):
    from twin import footprints

    assert footprints.graspable(WIDE) is False
    monkeypatch.delenv("TWIN_CELL")
    assert footprints.graspable(WIDE) is True


def test_motion_and_verification_follow_the_cell(edited_cell):
    from twin.motion.grasp import fit_problem, grasp_candidates
    from twin.motion.timing import time_path
    from twin.pipeline import plan_instruction
    from twin.reasoning.instruction import parse_instruction
    from twin.reasoning.offline import OfflinePlanner
    from twin.verification import make_verifier

    assert "70 mm" in fit_problem(WIDE)
    narrow = obj("pen", "box", (0.15, 0.02, 0.02), 0.0, 0.0)
    assert max(g.open_width_m for g in grasp_candidates(narrow)) <= 0.070 + 1e-9
    seg = time_path([np.zeros(6), np.full(6, 1.0)], name="t", velocity_fraction=1.0)
    assert np.max(np.abs(seg.velocities)) <= cell_config().velocity_limits[0] + 1e-9
    assert cell_config().velocity_limits[0] == pytest.approx(np.pi / 2, abs=1e-3)
    scene = _scene(WIDE, obj("plate", "box", (0.2, 0.2, 0.02), 0.15, 0.1))
    result = plan_instruction(
        scene,
        # Right, not left: the tin already lies left of the plate, and a clause that
        # already holds costs no move (nothing to grasp, nothing to refuse).
        "put the tin to the right of the plate",
        planner=OfflinePlanner(),
        parse=parse_instruction,
        verifier=make_verifier("twin"),
    )
    assert result.status == "refused" and "70 mm" in result.reason
    assert "cannot grasp 'tin'" in result.reason


def test_the_simulator_follows_the_cell(edited_cell, monkeypatch):
    from twin.perception.camera import look_camera_pose
    from twin.station import build_station

    scene = _scene(obj("pen", "box", (0.15, 0.02, 0.02), 0.0, 0.0))
    edited = build_station(scene)
    assert edited.cell.gripper.max_opening_m == pytest.approx(0.070)
    ctx = edited.create_default_context()
    fingers = edited.plant.GetPositions(edited.plant_context(ctx), edited.models.gripper)
    assert 2 * fingers.max() == pytest.approx(0.070)
    moved = look_camera_pose(station=edited)
    monkeypatch.delenv("TWIN_CELL")
    shipped = look_camera_pose(station=build_station(scene))
    assert np.linalg.norm(moved[:3, 3] - shipped[:3, 3]) == pytest.approx(0.02, abs=1e-6)


def test_the_gripper_gate_follows_the_cells_force_range(tmp_path, monkeypatch):
    from twin.errors import ExecutionError
    from twin.execution.gripper import check_gripper_command

    check_gripper_command(0.05, 20.0)
    data = yaml.safe_load(DEFAULT_CELL_FILE.read_text())
    data["gripper"]["max_force_n"] = 15.0
    path = tmp_path / "cell.yaml"
    path.write_text(yaml.safe_dump(data))
    monkeypatch.setenv("TWIN_CELL", str(path))
    with pytest.raises(ExecutionError, match="3-15 N"):
        check_gripper_command(0.05, 20.0)
