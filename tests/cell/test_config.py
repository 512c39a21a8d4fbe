"""models/cell.yaml: loading, errors, and the checks that justify its numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from twin.cell import CellConfig, load_cell_config
from twin.cell_check import (
    camera_sees_workspace,
    check_top_down_reach,
    empty_scene,
    project_to_image,
    workspace_grid,
)
from twin.errors import ConfigError
from twin.scene import Workspace
from twin.station import build_station


@pytest.fixture(scope="module")
def cell() -> CellConfig:
    return load_cell_config()


@pytest.fixture(scope="module")
def station(cell):
    return build_station(empty_scene(), cell=cell)


def test_default_file_loads_into_frozen_config(cell):
    assert isinstance(cell, CellConfig)
    assert cell.base.xyz[1] > 0.25  # behind the workspace
    assert len(cell.home_q) == 6 and len(cell.look_q) == 6
    assert cell.velocity_limits == pytest.approx((math.pi,) * 6, abs=1e-4)
    assert cell.gripper.max_opening_m == pytest.approx(0.110)
    with pytest.raises(AttributeError):
        cell.base = None  # type: ignore[misc]


def test_dataclass_defaults_are_the_default_file(cell):
    # CellConfig() and models/cell.yaml describe the same cell.
    assert CellConfig() == cell


def test_partial_file_keeps_defaults(tmp_path):
    path = tmp_path / "cell.yaml"
    path.write_text("base: {xyz: [0.0, 0.5, 0.0], yaw_deg: -90}\n")
    cell = load_cell_config(path)
    assert cell.base.xyz == (0.0, 0.5, 0.0)
    assert cell.camera.width == 640


@pytest.mark.parametrize(
    "text, words",
    [
        ("bass: {xyz: [0, 0.5, 0]}\n", ["bass"]),
        ("home_q: [0, 0, 0]\n", ["home_q", "6"]),
        ("camera: {depth_min_m: 5.0, depth_max_m: 1.0}\n", ["depth"]),
        ("camera: {fx: -1}\n", ["fx"]),
        ("velocity_limits: [1, 1, 1, 1, 1, 0]\n", ["velocity_limits"]),
    ],
)
def test_bad_cell_files_name_the_field(tmp_path, text, words):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as e:
        load_cell_config(path)
    message = str(e.value)
    assert str(path) in message
    for w in words:
        assert w in message


def test_missing_cell_file(tmp_path):
    with pytest.raises(ConfigError, match="cannot read"):
        load_cell_config(tmp_path / "nope.yaml")


def test_top_down_reach_covers_the_workspace_with_margin(station):
    # A coarse grid (corners, edge midpoints, centre) of the workspace grown by 2 cm, at
    # the lowest and highest TCP heights a pick or place uses.
    points = workspace_grid(Workspace(), margin=0.02, nx=3, ny=3)
    report = check_top_down_reach(station, points, heights=(0.02, 0.25))
    assert report.all_reached, report.unreached()
    # Every answer really puts the TCP there, pointing down.
    context = station.create_default_context()
    for p, q in zip(report.points, report.q, strict=True):
        station.set_arm_q(context, q)
        X = station.tcp_pose(context)
        assert X.translation() == pytest.approx(p, abs=2e-4)
        assert X.rotation().matrix()[:, 2] == pytest.approx([0, 0, -1], abs=2e-3)


def test_reach_check_can_fail_beyond_the_arm(station):
    report = check_top_down_reach(station, np.array([[0.0, -0.6]]), heights=(0.25,))
    assert not report.all_reached


def test_look_pose_camera_looks_down_on_the_whole_workspace(cell, station):
    context = station.create_default_context()
    station.set_arm_q(context, cell.look())
    X_TC = station.camera_pose(context)
    R = X_TC.rotation().matrix()
    # Straight down, image right = T +x, image down = T -y.
    assert R[:, 2] == pytest.approx([0, 0, -1], abs=2e-3)
    assert R[:, 0] == pytest.approx([1, 0, 0], abs=2e-3)
    height = X_TC.translation()[2]
    assert 0.6 <= height <= 0.75
    assert np.hypot(*X_TC.translation()[:2]) < 0.01
    ws = Workspace()
    assert camera_sees_workspace(cell, X_TC, ws)
    # ... and the view is not needlessly wide: a workspace 20% taller would not fit.
    assert not camera_sees_workspace(cell, X_TC, Workspace(ws.size_x, ws.size_y * 1.2))
    # Pixel geometry agrees with the FOV: the table centre projects to the principal point.
    u, v, z = project_to_image(cell, X_TC, np.array([[0.0, 0.0, 0.0]]))[0]
    assert (u, v) == pytest.approx((cell.camera.cx, cell.camera.cy), abs=2.0)
    assert z == pytest.approx(height, abs=1e-3)


def test_home_pose_is_clear_above_the_back_of_the_workspace(cell, station):
    context = station.create_default_context()
    station.set_arm_q(context, cell.home())
    p = station.tcp_pose(context).translation()
    assert p[2] > 0.35
    assert p[1] > 0.15
