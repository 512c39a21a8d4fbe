"""Hand-eye calibration: the solver on exact and degenerate views, the board in the twin,
the tour (reachable, seen, collision-free), and `twin calibrate hand-eye --sim`."""

import json
import math

import numpy as np
import pytest

from twin.calibration.board import BoardView, board_pose_on_table, detect_board, make_board
from twin.calibration.solve import View, pose_error, solve_hand_eye
from twin.cell import load_cell_config
from twin.cli import main
from twin.errors import CalibrationError


@pytest.fixture(scope="module")
def cell():
    return load_cell_config()


def _rot(axis, deg):
    import cv2

    return cv2.Rodrigues(np.asarray(axis, float).reshape(3, 1) * math.radians(deg))[0]


def _X(R, t):
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, t
    return X


def _synthetic_views(cell, flanges, X_FC, X_TB, *, shift_board=None):
    """Exact board views of a pinhole camera at X_TF @ X_FC."""
    from twin.calibration.sim import opencv_intrinsics

    board = make_board(cell.calibration_board)
    K = opencv_intrinsics(cell)
    pts = np.asarray(board.getChessboardCorners(), float)
    ids = np.arange(len(pts))
    views = []
    for k, X_TF in enumerate(flanges):
        X_TB_k = X_TB if shift_board is None or k < len(flanges) // 2 else shift_board @ X_TB
        X_CB = np.linalg.inv(X_TF @ X_FC) @ X_TB_k
        p = pts @ X_CB[:3, :3].T + X_CB[:3, 3]
        uv = np.column_stack([K.fx * p[:, 0] / p[:, 2] + K.cx, K.fy * p[:, 1] / p[:, 2] + K.cy])
        views.append(View(X_TF=X_TF, board=BoardView(ids=ids, pixels=uv, points_B=pts)))
    return views, K


def _flanges_over_board(X_FC, X_TB, turns):
    # The camera 0.4 m above the board looking down, turned about axes through the board.
    centre = X_TB[:3, 3] + X_TB[:3, :3] @ [0.14, 0.10, 0]
    X_TC0 = _X(np.diag([1.0, -1.0, -1.0]), centre + [0, 0, 0.4])
    out = []
    for axis, deg in turns:
        R = _rot(axis, deg)
        X_TC = _X(R @ X_TC0[:3, :3], centre + R @ (X_TC0[:3, 3] - centre))
        out.append(X_TC @ np.linalg.inv(X_FC))
    return out


X_FC_TRUE = _X(_rot([0.2, 0.1, 1], 88), [-0.07, 0.012, 0.11])
TURNS = [([1, 0, 0], 0), ([1, 0, 0], 20), ([0, 1, 0], 25), ([1, 1, 0], -20), ([0, 0, 1], 40)]


def test_exact_views_give_the_mount_back(cell):
    X_TB = board_pose_on_table(cell.calibration_board)
    views, K = _synthetic_views(cell, _flanges_over_board(X_FC_TRUE, X_TB, TURNS), X_FC_TRUE, X_TB)
    s = solve_hand_eye(views, K)
    dt, dr = pose_error(s.X_FC, X_FC_TRUE)
    assert dt < 1e-6 and dr < 1e-4 and s.rms_px < 1e-4
    assert pose_error(s.X_TB, X_TB)[0] < 1e-6


def test_views_that_turn_about_one_axis_only_are_refused(cell):
    X_TB = board_pose_on_table(cell.calibration_board)
    turns = [([0, 0, 1], a) for a in (0, 20, 40, 60)]
    views, K = _synthetic_views(cell, _flanges_over_board(X_FC_TRUE, X_TB, turns), X_FC_TRUE, X_TB)
    with pytest.raises(CalibrationError, match="fewer than two distinct axes"):
        solve_hand_eye(views, K)


def test_a_board_that_moved_halfway_is_refused_not_solved(cell):
    X_TB = board_pose_on_table(cell.calibration_board)
    views, K = _synthetic_views(
        cell,
        _flanges_over_board(X_FC_TRUE, X_TB, TURNS + [([0, 1, 1], 15)]),
        X_FC_TRUE,
        X_TB,
        shift_board=_X(np.eye(3), [0.02, 0.0, 0.0]),
    )
    with pytest.raises(CalibrationError, match="RMS reprojection"):
        solve_hand_eye(views, K)


def test_the_twin_draws_the_board_where_opencv_finds_it(cell):
    """Rendered corners sit on the truth's projection in OpenCV's pixel convention."""
    import tempfile
    from pathlib import Path

    from twin.calibration.sim import board_extension, opencv_intrinsics
    from twin.perception.render import render_station
    from twin.scene import Scene, Workspace
    from twin.station import build_station

    board = make_board(cell.calibration_board)
    with tempfile.TemporaryDirectory() as tmp:
        extend, X_TB = board_extension(cell, Path(tmp))
        station = build_station(Scene("c", Workspace(), ()), cell=cell, camera=True, extend=extend)
        context = station.create_default_context()
        station.set_arm_q(context, cell.look_q)
        images = render_station(station, context)
    seen = detect_board(board, images.rgb)
    assert seen is not None and seen.count == 24  # every inner corner of a 7 x 5 board
    K = opencv_intrinsics(cell)
    X_CB = np.linalg.inv(images.X_TC) @ X_TB
    p = seen.points_B @ X_CB[:3, :3].T + X_CB[:3, 3]
    uv = np.column_stack([K.fx * p[:, 0] / p[:, 2] + K.cx, K.fy * p[:, 1] / p[:, 2] + K.cy])
    err = seen.pixels - uv
    assert np.abs(err.mean(axis=0)).max() < 0.1  # no half-pixel bias left
    assert np.sqrt((err**2).mean()) < 0.3  # detection on 26 px squares at 0.7 m: ~0.2 px


def test_the_tour_is_reachable_seen_and_clear_of_what_stands_on_the_table(cell):
    from twin.calibration.sim import opencv_intrinsics
    from twin.calibration.tour import _board_visible, plan_tour
    from twin.motion.model import CollisionModel
    from twin.motion.paths import polyline_free
    from twin.scene import scene_from_dict
    from twin.station import build_station

    # A tall box beside the board: an obstacle the views must keep clear of.
    scene = scene_from_dict(
        {
            "name": "calibration with a box",
            "workspace": {"size": [0.70, 0.50]},
            "objects": [
                {
                    "id": "box",
                    "label": "box",
                    "shape": "box",
                    "size": [0.08, 0.08, 0.25],
                    "pose": [0.22, 0.0, 0],
                }
            ],
        }
    )
    station = build_station(scene, cell=cell)
    X_TB = board_pose_on_table(cell.calibration_board)
    K = opencv_intrinsics(cell)
    tour = plan_tour(station, X_TB, views=8, q_start=np.asarray(cell.look_q), intrinsics=K)
    model = CollisionModel(station)
    model.configure(scene, opening=cell.gripper.max_opening_m)
    assert len(tour.qs) == 8 and len(tour.paths) == 8
    for q, X_TC in zip(tour.qs, tour.X_TC_planned, strict=True):
        assert model.is_free(q)
        assert _board_visible(X_TC, X_TB, cell.calibration_board, K)
    assert all(polyline_free(list(p), model.is_free) for p in tour.paths)
    # The views look at the board from varied sides: tilts spread over 20+ degrees.
    tilts = [math.degrees(math.acos(-X[2, 2])) for X in tour.X_TC_planned]
    assert max(tilts) - min(tilts) > 15 and max(tilts) > 25


def test_calibrate_in_the_twin_meets_a_millimetre_and_writes_a_file_perceive_reads(
    capsys, tmp_path
):
    from twin.execution.hand_eye import load_hand_eye

    out = tmp_path / "hand_eye.yaml"
    rc = main(
        ["calibrate", "hand-eye", "--sim", "--json", "--poses", "15", "--noise-px", "0.5"]
        + ["--out", str(out)]
    )
    captured = capsys.readouterr()
    assert rc == 0, captured.err
    r = json.loads(captured.out)
    assert r["detected"] == 15
    assert r["translation_error_m"] < 0.001 and r["rotation_error_deg"] < 0.2
    # The noise is what is left: the fit's residual is about the noise added.
    assert 0.4 < r["reprojection_rms_px"] < 0.6
    X = load_hand_eye(out).GetAsMatrix4()
    true = np.eye(4)
    from twin.poses import quaternion_rotation

    true[:3, :3] = quaternion_rotation(r["X_FC_true"]["quaternion_wxyz"])
    true[:3, 3] = r["X_FC_true"]["translation"]
    dt, dr = pose_error(X, true)
    assert abs(dt - r["translation_error_m"]) < 1e-5 and dr < 0.2
    # The twin's camera was mounted off nominal: the answer is not the nominal mount.
    from twin.calibration.sim import MOUNT_ERROR

    nominal = load_hand_eye_nominal()
    assert pose_error(X, nominal)[0] > MOUNT_ERROR[0] / 2


def load_hand_eye_nominal():
    from twin.scene import Scene, Workspace
    from twin.station import build_station

    station = build_station(Scene("c", Workspace(), ()))
    pc = station.plant_context(station.create_default_context())
    return station.camera_frame.CalcPose(pc, station.tool0_frame).GetAsMatrix4()


@pytest.mark.parametrize(
    "argv, names",
    [
        (["calibrate", "hand-eye"], "--sim"),
        (["calibrate", "hand-eye", "--sim", "--poses", "2"], "--poses"),
        (["calibrate", "hand-eye", "--sim", "--noise-px", "-1"], "--noise-px"),
        (["calibrate", "hand-eye", "--sim", "--execute"], "--execute"),
        (["calibrate", "hand-eye", "--robot-ip", "127.0.0.9", "--execute"], "--out"),
    ],
)
def test_bad_input_is_one_line_naming_it(capsys, argv, names):
    rc = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and names in err[0]
