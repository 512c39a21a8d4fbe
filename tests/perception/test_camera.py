"""Camera geometry: intrinsics files, project/deproject, pixel -> table pose."""

import math

import numpy as np
import pytest

from twin.errors import ConfigError
from twin.perception.camera import (
    Intrinsics,
    camera_pose_from_dict,
    deproject,
    load_intrinsics,
    overview_camera_pose,
    pixel_pose_to_table,
    project,
    save_intrinsics,
    workspace_coverage,
)


def _tilted_pose():
    # A camera 0.6 m up, looking down and tilted 20 deg towards -y.
    return camera_pose_from_dict({"translation": [0.05, 0.25, 0.6], "rpy_deg": [160, 0, 5]})


def test_project_deproject_round_trip():
    intr = Intrinsics(640, 480, 465.9, 625.2, 319.5, 239.5)
    X_TC = _tilted_pose()
    rng = np.random.default_rng(1)
    u = rng.uniform(0, 639, 50)
    v = rng.uniform(0, 479, 50)
    z = rng.uniform(0.3, 1.2, 50)
    p_T = deproject(u, v, z, intr, X_TC)
    uv = project(p_T, intr, X_TC)
    np.testing.assert_allclose(uv[:, 0], u, atol=1e-6)
    np.testing.assert_allclose(uv[:, 1], v, atol=1e-6)
    # And a table point projects to a pixel that deprojects back onto it.
    p = np.array([0.1, -0.05, 0.0])
    uv = project(p, intr, X_TC)
    depth = (np.linalg.inv(X_TC) @ np.append(p, 1.0))[2]
    np.testing.assert_allclose(deproject(uv[0], uv[1], depth, intr, X_TC), p, atol=1e-9)


def test_pixel_pose_to_table_recovers_pose():
    intr = Intrinsics(640, 480, 600.0, 600.0, 319.5, 239.5)
    X_TC = _tilted_pose()
    x, y, yaw = 0.12, -0.04, math.radians(35)
    p0 = project([x, y, 0.03], intr, X_TC)
    p1 = project([x + 0.05 * math.cos(yaw), y + 0.05 * math.sin(yaw), 0.03], intr, X_TC)
    angle = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
    ex, ey, eyaw = pixel_pose_to_table(p0[0], p0[1], angle, intr, X_TC, height=0.03, step_px=5)
    assert abs(ex - x) < 1e-6 and abs(ey - y) < 1e-6
    assert abs(math.degrees(eyaw - yaw)) < 0.5


def test_intrinsics_yaml_round_trip_and_errors(tmp_path):
    intr = Intrinsics(640, 480, 615.1, 615.3, 321.2, 238.7, depth_max_m=4.0)
    path = tmp_path / "intr.yaml"
    save_intrinsics(intr, path)
    assert "ppx" in path.read_text()
    assert load_intrinsics(path) == intr
    (tmp_path / "bad.yaml").write_text("width: 640\nheight: 480\nfx: 600\n")
    with pytest.raises(ConfigError, match="missing"):
        load_intrinsics(tmp_path / "bad.yaml")
    with pytest.raises(ConfigError, match="cannot read"):
        load_intrinsics(tmp_path / "none.yaml")


def test_overview_pose_sees_the_workspace():
    intr = Intrinsics(640, 480, 465.9, 625.2, 319.5, 239.5)
    X = overview_camera_pose(intr)
    assert workspace_coverage(intr, X, size_x=0.7, size_y=0.5) == 1.0
    # Image right is T +x and image up is T +y (the person's view).
    u0, v0 = project([0, 0, 0], intr, X)
    u1, v1 = project([0.1, 0.1, 0], intr, X)
    assert u1 > u0 and v1 < v0


def test_look_pose_camera_from_forward_kinematics():
    from twin.cell import load_cell_config
    from twin.perception.camera import intrinsics_from_cell, look_camera_pose

    cell = load_cell_config()
    X_TC = look_camera_pose(cell=cell)
    assert np.all(np.isfinite(X_TC)) and X_TC[2, 3] > 0.3  # above the table
    assert X_TC[2, 2] < -0.9  # looking down
    intr = intrinsics_from_cell(cell)
    assert workspace_coverage(intr, X_TC, size_x=0.7, size_y=0.5) >= 0.98


def test_a_hand_eye_file_in_its_documented_form_is_read_with_its_rotation(tmp_path):
    import yaml

    from twin.execution.hand_eye import load_hand_eye
    from twin.perception.camera import load_camera_pose

    path = tmp_path / "hand_eye.yaml"
    path.write_text(
        yaml.safe_dump(
            {"X_FC": {"translation": [0.0, -0.08, 0.04], "rotation_rpy_deg": [10.0, 0.0, 90.0]}}
        )
    )
    X_FC = load_camera_pose(path)
    assert np.allclose(X_FC, load_hand_eye(path).GetAsMatrix4(), atol=1e-12)
    assert not np.allclose(X_FC[:3, :3], np.eye(3))
    path.write_text(yaml.safe_dump({"X_FC": {"translation": [0, 0, 0], "rotation_rpy": [0, 0, 1]}}))
    with pytest.raises(ConfigError, match="rotation_rpy"):
        load_camera_pose(path)
