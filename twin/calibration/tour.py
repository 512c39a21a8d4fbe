"""The calibration tour: camera poses around the board, reachable and collision-free.

Candidate views sit on a cap over the board's centre (0.32-0.50 m away, tilted 12-38 deg
from straight down, from every side, turned about the optical axis by up to 60 deg) and
look at a point near the centre. A candidate counts when the arm reaches it (IK of the
flange for the camera's nominal mount), the whole board projects inside the image, and
the twin's collision checker finds the arm clear of the table and the scene's objects.
The views are visited in nearest-neighbour order from where the arm stands; every move
is a joint-space path checked at 1 deg steps (the straight line, else RRT-Connect).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.calibration.board import board_center_B
from twin.cell import BoardConfig
from twin.errors import CalibrationError
from twin.motion.paths import plan_path
from twin.perception.camera import Intrinsics

# The cap of view positions around the board's centre.
DISTANCE_M = (0.32, 0.50)
TILT_DEG = (12.0, 38.0)
ROLL_DEG = 60.0
# Aim within this of the board's centre, metres.
AIM_JITTER_M = 0.02
# Board corners must project this far inside the image, pixels.
IMAGE_MARGIN_PX = 25.0
# Candidates tried per wanted view before giving up.
TRIES_PER_VIEW = 12


@dataclass(frozen=True, eq=False)
class Tour:
    """The views to visit and the moves between them."""

    # Joint angles of each view, in visiting order, radians.
    qs: tuple[np.ndarray, ...]
    # The camera pose each was planned for (nominal mount), 4x4 in T.
    X_TC_planned: tuple[np.ndarray, ...]
    # The joint-space path of each move: start -> view 1, ..., view N-1 -> view N.
    paths: tuple[tuple[np.ndarray, ...], ...]
    # Candidates tried.
    tried: int


def _look_at(position: np.ndarray, target: np.ndarray, roll_rad: float) -> np.ndarray:
    # Camera frame: +z towards the target, +x as near T's +x as that allows (image right),
    # then turned by roll about +z.
    z = target - position
    z = z / np.linalg.norm(z)
    x = np.array([1.0, 0.0, 0.0]) - z[0] * z
    x = x / np.linalg.norm(x)
    y = np.cross(z, x)
    c, s = math.cos(roll_rad), math.sin(roll_rad)
    x, y = c * x + s * y, -s * x + c * y
    X = np.eye(4)
    X[:3, :3] = np.column_stack([x, y, z])
    X[:3, 3] = position
    return X


def _board_visible(X_TC: np.ndarray, X_TB: np.ndarray, board: BoardConfig, K: Intrinsics) -> bool:
    w, h = board.squares_x * board.square_m, board.squares_y * board.square_m
    corners_B = np.array([[0, 0, 0], [w, 0, 0], [w, h, 0], [0, h, 0]], float)
    X_CB = np.linalg.inv(X_TC) @ X_TB
    p = corners_B @ X_CB[:3, :3].T + X_CB[:3, 3]
    if np.any(p[:, 2] < K.depth_min_m):
        return False
    u = K.fx * p[:, 0] / p[:, 2] + K.cx
    v = K.fy * p[:, 1] / p[:, 2] + K.cy
    m = IMAGE_MARGIN_PX
    return bool(np.all((u > m) & (u < K.width - m) & (v > m) & (v < K.height - m)))


def candidate_views(
    X_TB: np.ndarray, board: BoardConfig, count: int, rng: np.random.Generator
) -> list[np.ndarray]:
    """count camera poses X_TC around the board (azimuths spread by the golden angle)."""
    centre = X_TB[:3, :3] @ board_center_B(board) + X_TB[:3, 3]
    golden = math.pi * (3.0 - math.sqrt(5.0))
    phase = rng.uniform(0, 2 * math.pi)
    out = []
    for k in range(count):
        r = rng.uniform(*DISTANCE_M)
        tilt = math.radians(rng.uniform(*TILT_DEG))
        azimuth = phase + k * golden
        position = centre + r * np.array(
            [math.sin(tilt) * math.cos(azimuth), math.sin(tilt) * math.sin(azimuth), math.cos(tilt)]
        )
        aim = centre + np.array([*rng.uniform(-AIM_JITTER_M, AIM_JITTER_M, 2), 0.0])
        out.append(_look_at(position, aim, math.radians(rng.uniform(-ROLL_DEG, ROLL_DEG))))
    return out


def plan_tour(
    station,
    X_TB: np.ndarray,
    *,
    views: int,
    q_start: np.ndarray,
    intrinsics: Intrinsics,
    seed: int = 0,
) -> Tour:
    """Views of the board at X_TB the arm of station reaches, and collision-free moves.

    The station's scene holds what else stands on the table (obstacles).

    Raises:
        CalibrationError: fewer than ``views`` valid views among the candidates, or no
            collision-free move to one.
    """
    from pydrake.math import RigidTransform

    # Imported here for start-up time: it loads pydrake.
    from twin.motion.ik import solve_tcp_pose
    from twin.motion.model import CollisionModel

    if views < 1:
        raise CalibrationError(f"--poses must be at least 1, got {views}")
    board = station.cell.calibration_board
    context = station.create_default_context()
    pc = station.plant_context(context)
    X_FC = station.camera_frame.CalcPose(pc, station.tool0_frame).GetAsMatrix4()
    X_FG = station.tcp_frame.CalcPose(pc, station.tool0_frame).GetAsMatrix4()
    model = CollisionModel(station)
    model.configure(station.scene, opening=station.cell.gripper.max_opening_m)
    lower, upper = model.joint_limits()
    rng = np.random.default_rng(seed)
    tried = 0
    found: list[tuple[np.ndarray, np.ndarray]] = []
    seed_q = np.asarray(station.cell.look_q, float)
    for X_TC in candidate_views(X_TB, board, views * TRIES_PER_VIEW, rng):
        if len(found) == views:
            break
        tried += 1
        if not _board_visible(X_TC, X_TB, board, intrinsics):
            continue
        X_TG = X_TC @ np.linalg.inv(X_FC) @ X_FG
        q = solve_tcp_pose(station, RigidTransform(X_TG), q_seed=seed_q)
        if q is None or not model.is_free(q):
            continue
        found.append((q, X_TC))
    if len(found) < views:
        raise CalibrationError(
            f"only {len(found)} of {views} views of the board are reachable and clear "
            f"({tried} tried); move the board nearer the look pose's view centre or clear "
            "the table around it"
        )
    # Nearest-neighbour order from the start, then check every move.
    order, here, left = [], np.asarray(q_start, float), list(range(len(found)))
    while left:
        k = min(left, key=lambda i: float(np.max(np.abs(found[i][0] - here))))
        order.append(k)
        left.remove(k)
        here = found[k][0]
    paths, here = [], np.asarray(q_start, float)
    for k in order:
        path = plan_path(here, found[k][0], is_free=model.is_free, lower=lower, upper=upper)
        if path is None:
            raise CalibrationError(
                f"no collision-free move to calibration view {len(paths) + 1}; clear the table"
            )
        paths.append(tuple(path.waypoints))
        here = found[k][0]
    return Tour(
        qs=tuple(found[k][0] for k in order),
        X_TC_planned=tuple(found[k][1] for k in order),
        paths=tuple(paths),
        tried=tried,
    )
