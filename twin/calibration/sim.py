"""Hand-eye calibration in the twin: the board drawn on the table, the station's D435.

The twin's camera is mounted off its nominal place by a known error (``mount_error``),
so the solver, which never sees the truth, has something to find; the tour is planned
for the nominal mount, as it would be on the real cell. Each view is rendered by the
station's own wrist camera (``render_station``: arm, gripper and board), the board is
detected, Gaussian pixel noise is added to every corner, and the solution is compared
with the twin's tool0 -> colour optical transform.

Drake's renderer measures pixel positions from the image's corner (a pixel's centre is
at +0.5), OpenCV from the first pixel's centre: the simulated camera's intrinsics as
OpenCV sees them are the cell's with cx and cy half a pixel less (``opencv_intrinsics``;
the corners of a rendered board sit 0.5 px off the cell's projection without it).
"""

from __future__ import annotations

import math
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from twin.calibration.board import (
    BoardImage,
    BoardView,
    board_pose_on_table,
    detect_board,
    make_board,
    with_pixel_noise,
    write_board_image,
)
from twin.calibration.solve import (
    HandEyeSolution,
    View,
    board_pose_in_camera,
    pose_error,
    solve_hand_eye,
)
from twin.calibration.tour import Tour, plan_tour
from twin.cell import CellConfig
from twin.errors import CalibrationError
from twin.perception.camera import Intrinsics, intrinsics_from_cell
from twin.perception.render import render_station
from twin.scene import Scene, Workspace
from twin.station import build_station

# How far the twin's camera sits from its nominal mount: metres and degrees (each
# run draws a direction from its seed).
MOUNT_ERROR = (0.005, 1.0)
# Render label of the board's pixels.
BOARD_LABEL = 900
# Height of the printed face above the table top, metres (paper on the table).
BOARD_Z_M = 0.0005


def opencv_intrinsics(cell: CellConfig) -> Intrinsics:
    """The twin camera's intrinsics in OpenCV's pixel convention (see the module doc)."""
    K = intrinsics_from_cell(cell)
    return replace(K, cx=K.cx - 0.5, cy=K.cy - 0.5)


def _board_mesh(image: BoardImage, folder: Path) -> Path:
    # One textured quad in B (z = 0, printed face towards -z), with the white margin.
    m = image.margin_m
    w, h = image.size_m
    obj = folder / "charuco_board.obj"
    obj.write_text(
        "mtllib charuco_board.mtl\n"
        f"v {-m} {-m} 0\nv {w - m} {-m} 0\nv {w - m} {h - m} 0\nv {-m} {h - m} 0\n"
        "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nvn 0 0 -1\nusemtl board\n"
        "f 1/1/1 4/4/1 3/3/1\nf 1/1/1 3/3/1 2/2/1\n"
    )
    (folder / "charuco_board.mtl").write_text(
        f"newmtl board\nKa 1 1 1\nKd 1 1 1\nmap_Kd {image.path.name}\n"
    )
    return obj


def board_extension(cell: CellConfig, folder: Path):
    """A ``build_station(extend=...)`` hook that lays the board on the twin's table."""
    from pydrake.geometry import (
        GeometryInstance,
        MakePhongIllustrationProperties,
        Mesh,
        PerceptionProperties,
        RenderLabel,
    )
    from pydrake.math import RigidTransform

    image = write_board_image(cell.calibration_board, folder)
    mesh = _board_mesh(image, folder)
    X_TB = board_pose_on_table(cell.calibration_board, z=BOARD_Z_M)

    def extend(parts) -> None:
        scene_graph = parts.scene_graph
        source = scene_graph.RegisterSource("charuco_board")
        instance = GeometryInstance(RigidTransform(X_TB), Mesh(str(mesh)), "charuco_board")
        perception = PerceptionProperties()
        perception.AddProperty("label", "id", RenderLabel(BOARD_LABEL))
        instance.set_perception_properties(perception)
        instance.set_illustration_properties(MakePhongIllustrationProperties([1, 1, 1, 1]))
        scene_graph.RegisterAnchoredGeometry(source, instance)

    return extend, X_TB


def true_cell(cell: CellConfig, seed: int, mount_error=MOUNT_ERROR) -> CellConfig:
    """The cell with the camera mount off by mount_error in a direction drawn from seed."""
    rng = np.random.default_rng(10_000 + seed)
    dt = rng.normal(size=3)
    dr = rng.normal(size=3)
    dt *= mount_error[0] / np.linalg.norm(dt)
    dr *= math.radians(mount_error[1]) / np.linalg.norm(dr)
    from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

    cam = cell.camera
    X = RigidTransform(RollPitchYaw(np.radians(cam.mount_rpy_deg)), list(cam.mount_xyz))
    # Turned about the mount's own axes by the rotation vector dr, shifted by dt.
    turn = RotationMatrix(_rotvec(dr))
    X = RigidTransform(X.rotation() @ turn, X.translation() + dt)
    rpy = np.degrees(RollPitchYaw(X.rotation()).vector())
    return replace(
        cell,
        camera=replace(cam, mount_xyz=tuple(X.translation()), mount_rpy_deg=tuple(rpy)),
    )


def _rotvec(w: np.ndarray) -> np.ndarray:
    import cv2

    return cv2.Rodrigues(np.asarray(w, float).reshape(3, 1))[0]


@dataclass(frozen=True, eq=False)
class SimCalibration:
    """What a calibration in the twin found, and how far from the truth."""

    solution: HandEyeSolution
    # The twin camera's true pose in the flange frame, 4x4.
    X_FC_true: np.ndarray
    # The nominal mount the tour was planned for, 4x4.
    X_FC_nominal: np.ndarray
    translation_error_m: float
    rotation_error_deg: float
    # The same for OpenCV calibrateHandEye's answer before the refinement.
    initial_translation_error_m: float
    initial_rotation_error_deg: float
    # Views planned, and those in which the board was detected.
    poses: int
    detected: int
    noise_px: float
    seed: int
    # The true intrinsics (OpenCV convention) and, when solved, the errors (px).
    intrinsics_true: Intrinsics
    intrinsics_error_px: dict[str, float] | None
    tour: Tour
    cpu_s: float


def _flange_pose(station, context, q) -> np.ndarray:
    station.set_arm_q(context, q)
    return station.tool0_frame.CalcPoseInWorld(station.plant_context(context)).GetAsMatrix4()


def calibrate_in_twin(
    cell: CellConfig,
    *,
    poses: int = 15,
    noise_px: float = 0.5,
    seed: int = 0,
    solve_intrinsics: bool = False,
    mount_error=MOUNT_ERROR,
) -> SimCalibration:
    """Run the whole calibration in the twin and score it against the twin's mount.

    Raises:
        CalibrationError: the board is not seen from the look pose, too few views, or
            the solve failed.
    """

    if noise_px < 0:
        raise CalibrationError(f"--noise-px must be non-negative, got {noise_px}")
    t0 = time.process_time()
    board = make_board(cell.calibration_board)
    truth = true_cell(cell, seed, mount_error)
    K = opencv_intrinsics(cell)
    rng = np.random.default_rng(seed)
    empty = Scene("calibration", Workspace(), ())
    with tempfile.TemporaryDirectory(prefix="twin-charuco-") as tmp:
        extend, _ = board_extension(cell, Path(tmp))
        camera = build_station(empty, cell=truth, camera=True, extend=extend)
        context = camera.create_default_context()
        nominal = build_station(empty, cell=cell)
        nominal_context = nominal.create_default_context()
        pc = nominal.plant_context(nominal_context)
        X_FC_nominal = nominal.camera_frame.CalcPose(pc, nominal.tool0_frame).GetAsMatrix4()
        cpc = camera.plant_context(context)
        X_FC_true = camera.camera_frame.CalcPose(cpc, camera.tool0_frame).GetAsMatrix4()

        def look(q) -> BoardView | None:
            camera.set_arm_q(context, q)
            return detect_board(board, render_station(camera, context).rgb)

        # Find the board from the look pose (the nominal mount places it roughly).
        look_q = np.asarray(cell.look_q, float)
        first = look(look_q)
        X_CB = board_pose_in_camera(first, K) if first is not None else None
        if X_CB is None:
            raise CalibrationError(
                "the board is not seen from the look pose; lay it below the camera "
                "(calibration_board.center_xy in models/cell.yaml)"
            )
        X_TB_seen = _flange_pose(nominal, nominal_context, look_q) @ X_FC_nominal @ X_CB
        tour = plan_tour(nominal, X_TB_seen, views=poses, q_start=look_q, intrinsics=K, seed=seed)
        views = []
        for q in tour.qs:
            seen = look(q)
            if seen is None:
                continue
            X_TF = _flange_pose(nominal, nominal_context, q)
            views.append(View(X_TF=X_TF, board=with_pixel_noise(seen, noise_px, rng)))
    solution = solve_hand_eye(views, K, solve_intrinsics=solve_intrinsics)
    dt, dr = pose_error(solution.X_FC, X_FC_true)
    dt0, dr0 = pose_error(solution.X_FC_initial, X_FC_true)
    k_err = None
    if solve_intrinsics:
        s = solution.intrinsics
        k_err = {
            "fx": s.fx - K.fx,
            "fy": s.fy - K.fy,
            "cx": s.cx - K.cx,
            "cy": s.cy - K.cy,
        }
    return SimCalibration(
        solution=solution,
        X_FC_true=X_FC_true,
        X_FC_nominal=X_FC_nominal,
        translation_error_m=dt,
        rotation_error_deg=dr,
        initial_translation_error_m=dt0,
        initial_rotation_error_deg=dr0,
        poses=len(tour.qs),
        detected=len(views),
        noise_px=noise_px,
        seed=seed,
        intrinsics_true=K,
        intrinsics_error_px=k_err,
        tour=tour,
        cpu_s=time.process_time() - t0,
    )
