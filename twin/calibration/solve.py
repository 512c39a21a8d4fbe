"""Eye-in-hand calibration from board views: OpenCV's solution, then a joint refinement.

Each view pairs the flange pose X_TF (the arm's joints through the twin's kinematics)
with the board's ChArUco corners in the image. ``cv2.calibrateHandEye`` (Park's method)
solves X_FC from the per-view board poses (``cv2.solvePnP``); then one least-squares fit
of every corner's reprojection refines X_FC and the board's pose X_TB together (and the
pinhole intrinsics, with ``solve_intrinsics``; they start from ``cv2.calibrateCamera``
over the same views). The board lies still and the arm's kinematics are taken as exact,
so the fit's residual is the detection noise alone when the model holds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from twin.calibration.board import BoardView
from twin.errors import CalibrationError
from twin.perception.camera import Intrinsics

# Fewest views a solution needs (hand-eye needs two motions about distinct axes).
MIN_VIEWS = 3
# The views' turns relative to the first must span two axes by at least this much.
MIN_ROTATION_SPREAD_DEG = 5.0
# A fit whose RMS reprojection error is above this is refused (a bad view, a moved
# board or wrong intrinsics, not noise), pixels.
MAX_RMS_PX = 2.0


@dataclass(frozen=True, eq=False)
class View:
    """One calibration view: where the flange was and what the camera saw."""

    # Flange (tool0) pose in T, 4x4.
    X_TF: np.ndarray
    # The detected board.
    board: BoardView


@dataclass(frozen=True, eq=False)
class HandEyeSolution:
    """The solved calibration."""

    # The camera (colour optical frame) in the flange frame, 4x4.
    X_FC: np.ndarray
    # The board in T, 4x4.
    X_TB: np.ndarray
    # The intrinsics used (solved when asked, else the ones given).
    intrinsics: Intrinsics
    # Whether the intrinsics were solved.
    intrinsics_solved: bool
    # OpenCV calibrateHandEye's X_FC before the refinement, 4x4.
    X_FC_initial: np.ndarray
    # RMS corner reprojection error of the refined fit, pixels.
    rms_px: float
    # Views and corners used.
    views: int
    corners: int


def _rt(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import cv2

    rvec, _ = cv2.Rodrigues(np.asarray(X[:3, :3], float))
    return rvec.reshape(3), np.asarray(X[:3, 3], float)


def _X(rvec: np.ndarray, t: np.ndarray) -> np.ndarray:
    import cv2

    X = np.eye(4)
    X[:3, :3] = cv2.Rodrigues(np.asarray(rvec, float).reshape(3, 1))[0]
    X[:3, 3] = t
    return X


def _inv(X: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = X[:3, :3].T
    out[:3, 3] = -X[:3, :3].T @ X[:3, 3]
    return out


def rotation_angle_deg(R: np.ndarray) -> float:
    """The angle of a rotation matrix, degrees."""
    c = (float(np.trace(R)) - 1.0) / 2.0
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def pose_error(X_est: np.ndarray, X_true: np.ndarray) -> tuple[float, float]:
    """(translation error m, rotation error deg) between two 4x4 poses."""
    dt = float(np.linalg.norm(X_est[:3, 3] - X_true[:3, 3]))
    return dt, rotation_angle_deg(X_est[:3, :3].T @ X_true[:3, :3])


def board_pose_in_camera(view: BoardView, intrinsics: Intrinsics) -> np.ndarray | None:
    """X_CB (4x4) of one view by PnP; None when it does not solve."""
    import cv2

    ok, rvec, tvec = cv2.solvePnP(
        view.points_B, view.pixels, intrinsics.K, None, flags=cv2.SOLVEPNP_ITERATIVE
    )
    if not ok:
        return None
    return _X(rvec.reshape(3), tvec.reshape(3))


def _check_spread(views: Sequence[View]) -> None:
    # Hand-eye is unobservable when the flange only translates or turns about one axis.
    R0 = views[0].X_TF[:3, :3]
    axes = []
    for v in views[1:]:
        R = R0.T @ v.X_TF[:3, :3]
        angle = rotation_angle_deg(R)
        if angle >= MIN_ROTATION_SPREAD_DEG:
            w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
            axes.append(w / (np.linalg.norm(w) + 1e-12))
    if len(axes) >= 2:
        s = np.linalg.svd(np.array(axes), compute_uv=False)
        if s[1] > math.sin(math.radians(MIN_ROTATION_SPREAD_DEG)):
            return
    raise CalibrationError(
        "the views turn the camera about fewer than two distinct axes (by at least "
        f"{MIN_ROTATION_SPREAD_DEG:.0f} deg): hand-eye cannot be solved; tilt the camera "
        "towards the board from several sides"
    )


def _camera_matrix_intrinsics(base: Intrinsics, K: np.ndarray) -> Intrinsics:
    from dataclasses import replace

    return replace(base, fx=float(K[0, 0]), fy=float(K[1, 1]), cx=float(K[0, 2]), cy=float(K[1, 2]))


def calibrate_intrinsics(views: Sequence[View], intrinsics: Intrinsics) -> Intrinsics:
    """Pinhole intrinsics from the views by cv2.calibrateCamera (no lens distortion,
    as the twin's perception models it), starting from the given ones."""
    import cv2

    flags = (
        cv2.CALIB_USE_INTRINSIC_GUESS
        | cv2.CALIB_ZERO_TANGENT_DIST
        | cv2.CALIB_FIX_K1
        | cv2.CALIB_FIX_K2
        | cv2.CALIB_FIX_K3
    )
    obj = [v.board.points_B.astype(np.float32) for v in views]
    img = [v.board.pixels.astype(np.float32) for v in views]
    size = (intrinsics.width, intrinsics.height)
    _, K, _, _, _ = cv2.calibrateCamera(
        obj, img, size, intrinsics.K.copy(), np.zeros(5), flags=flags
    )
    return _camera_matrix_intrinsics(intrinsics, K)


def solve_hand_eye(
    views: Sequence[View], intrinsics: Intrinsics, *, solve_intrinsics: bool = False
) -> HandEyeSolution:
    """X_FC (and X_TB, optionally the intrinsics) from the views.

    Raises:
        CalibrationError: too few views, views that do not turn the camera enough, or a
            fit whose reprojection error says the views disagree.
    """
    import cv2
    from scipy.optimize import least_squares

    views = list(views)
    if len(views) < MIN_VIEWS:
        raise CalibrationError(
            f"{len(views)} view(s) of the board; hand-eye needs at least {MIN_VIEWS} "
            "(15 or more for a millimetre)"
        )
    _check_spread(views)
    if solve_intrinsics:
        intrinsics = calibrate_intrinsics(views, intrinsics)
    X_CBs = [board_pose_in_camera(v.board, intrinsics) for v in views]
    used = [(v, X) for v, X in zip(views, X_CBs, strict=True) if X is not None]
    if len(used) < MIN_VIEWS:
        raise CalibrationError(f"the board's pose solved in only {len(used)} view(s)")
    R_c2g, t_c2g = cv2.calibrateHandEye(
        [v.X_TF[:3, :3] for v, _ in used],
        [v.X_TF[:3, 3] for v, _ in used],
        [X[:3, :3] for _, X in used],
        [X[:3, 3] for _, X in used],
        method=cv2.CALIB_HAND_EYE_PARK,
    )
    X_FC0 = np.eye(4)
    X_FC0[:3, :3], X_FC0[:3, 3] = R_c2g, np.asarray(t_c2g).reshape(3)
    # The board in T as the first view has it (a start for the fit).
    v0, X_CB0 = used[0]
    X_TB0 = v0.X_TF @ X_FC0 @ X_CB0

    obs = [v.board for v, _ in used]
    X_FTs = [_inv(v.X_TF) for v, _ in used]
    n_k = 4 if solve_intrinsics else 0
    k0 = np.array([intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy])

    def unpack(x):
        X_FC = _X(x[0:3], x[3:6])
        X_TB = _X(x[6:9], x[9:12])
        k = x[12:16] if n_k else k0
        return X_FC, X_TB, k

    def residuals(x):
        X_FC, X_TB, (fx, fy, cx, cy) = unpack(x)
        X_CF = _inv(X_FC)
        out = []
        for b, X_FT in zip(obs, X_FTs, strict=True):
            X_CB = X_CF @ X_FT @ X_TB
            p = b.points_B @ X_CB[:3, :3].T + X_CB[:3, 3]
            u = fx * p[:, 0] / p[:, 2] + cx
            w = fy * p[:, 1] / p[:, 2] + cy
            out.append(np.concatenate([u - b.pixels[:, 0], w - b.pixels[:, 1]]))
        return np.concatenate(out)

    x0 = np.concatenate([*_rt(X_FC0), *_rt(X_TB0), k0[:n_k]])
    fit = least_squares(residuals, x0, method="lm", x_scale="jac")
    X_FC, X_TB, k = unpack(fit.x)
    r = residuals(fit.x)
    rms = float(np.sqrt(np.mean(r**2)))
    if not math.isfinite(rms) or rms > MAX_RMS_PX:
        raise CalibrationError(
            f"the fit leaves {rms:.2f} px RMS reprojection error (over {MAX_RMS_PX} px): the "
            "board moved, a view is wrong, or the intrinsics are off (try --intrinsics)"
        )
    if solve_intrinsics:
        from dataclasses import replace

        intrinsics = replace(
            intrinsics, fx=float(k[0]), fy=float(k[1]), cx=float(k[2]), cy=float(k[3])
        )
    return HandEyeSolution(
        X_FC=X_FC,
        X_TB=X_TB,
        intrinsics=intrinsics,
        intrinsics_solved=solve_intrinsics,
        X_FC_initial=X_FC0,
        rms_px=rms,
        views=len(used),
        corners=int(sum(b.count for b in obs)),
    )
