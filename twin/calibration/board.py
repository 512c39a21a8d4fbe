"""The ChArUco board: its OpenCV model, its printed image, its pose on the table, detection.

Board frame B is OpenCV's: origin at the outer corner of the first square, x along the
``squares_x`` side, y along the other, z = x cross y into the board (the printed face
looks along -z). Lying face up on the table, B's z points down.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from twin.cell import BoardConfig
from twin.errors import ConfigError

# Fewest ChArUco corners of a view that counts (its pose from fewer is poorly fixed).
MIN_CORNERS = 8
# Printed image resolution: pixels per square (the twin's texture; 80 keeps the texture
# finer than the rendered pixels at 0.3 m).
PIXELS_PER_SQUARE = 80


def make_board(config: BoardConfig):
    """The cv2.aruco.CharucoBoard of the config.

    Raises:
        ConfigError: OpenCV has no aruco module, or the dictionary name is unknown.
    """
    import cv2

    aruco = getattr(cv2, "aruco", None)
    if aruco is None or not hasattr(aruco, "CharucoDetector"):
        raise ConfigError(
            f"OpenCV {cv2.__version__} has no aruco.CharucoDetector; install "
            "opencv-python-headless >= 4.7 (or opencv-contrib-python-headless)"
        )
    code = getattr(aruco, config.dictionary, None)
    if not isinstance(code, int):
        raise ConfigError(
            f"calibration_board.dictionary '{config.dictionary}' is not an OpenCV ArUco "
            "dictionary (e.g. DICT_5X5_100)"
        )
    dictionary = aruco.getPredefinedDictionary(code)
    n_markers = (config.squares_x * config.squares_y) // 2
    if n_markers > dictionary.bytesList.shape[0]:
        raise ConfigError(
            f"calibration_board: {config.squares_x} x {config.squares_y} squares need "
            f"{n_markers} markers; {config.dictionary} has {dictionary.bytesList.shape[0]}"
        )
    return aruco.CharucoBoard(
        (config.squares_x, config.squares_y), config.square_m, config.marker_m, dictionary
    )


@dataclass(frozen=True)
class BoardImage:
    """The printed board: a PNG and the size of the paper it covers."""

    # The image file (white margin included).
    path: Path
    # Width and height of the printed image, metres.
    size_m: tuple[float, float]
    # Width of the white margin around the squares, metres.
    margin_m: float


def write_board_image(
    config: BoardConfig, folder: str | Path, *, pixels_per_square: int = PIXELS_PER_SQUARE
) -> BoardImage:
    """Write the board as a PNG (half a square of white margin) into folder."""
    import cv2

    board = make_board(config)
    margin = pixels_per_square // 2
    w = config.squares_x * pixels_per_square + 2 * margin
    h = config.squares_y * pixels_per_square + 2 * margin
    image = board.generateImage((w, h), marginSize=margin, borderBits=1)
    path = Path(folder) / "charuco_board.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), image):
        raise ConfigError(f"could not write the board image {path}")
    per_px = config.square_m / pixels_per_square
    return BoardImage(path=path, size_m=(w * per_px, h * per_px), margin_m=margin * per_px)


def board_center_B(config: BoardConfig) -> np.ndarray:
    """The centre of the squares in B."""
    return np.array(
        [config.squares_x * config.square_m / 2, config.squares_y * config.square_m / 2, 0]
    )


def board_pose_on_table(config: BoardConfig, *, z: float = 0.0) -> np.ndarray:
    """X_TB (4x4) of the board lying face up at its configured place, top at height z."""
    c, s = math.cos(math.radians(config.yaw_deg)), math.sin(math.radians(config.yaw_deg))
    Rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    flip = np.diag([1.0, -1.0, -1.0])  # B's z down into the table
    R = Rz @ flip
    X = np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = np.array([*config.center_xy, z]) - R @ board_center_B(config)
    return X


@dataclass(frozen=True, eq=False)
class BoardView:
    """The board as detected in one image."""

    # ChArUco corner ids, (N,) int.
    ids: np.ndarray
    # Their pixel positions, (N, 2) float (OpenCV's convention: pixel centres at integers).
    pixels: np.ndarray
    # Their positions in B, (N, 3) float, metres.
    points_B: np.ndarray

    @property
    def count(self) -> int:
        return int(len(self.ids))


def detect_board(board, rgb: np.ndarray) -> BoardView | None:
    """The board's ChArUco corners in an RGB image; None when fewer than MIN_CORNERS show."""
    import cv2

    gray = cv2.cvtColor(np.asarray(rgb, np.uint8), cv2.COLOR_RGB2GRAY)
    detector = cv2.aruco.CharucoDetector(board)
    corners, ids, _, _ = detector.detectBoard(gray)
    if ids is None or len(ids) < MIN_CORNERS:
        return None
    ids = ids.reshape(-1).astype(int)
    pixels = corners.reshape(-1, 2).astype(float)
    points = np.asarray(board.getChessboardCorners(), float)[ids]
    if board.checkCharucoCornersCollinear(ids.reshape(-1, 1).astype(np.int32)):
        return None
    return BoardView(ids=ids, pixels=pixels, points_B=points)


def with_pixel_noise(view: BoardView, sigma_px: float, rng: Any) -> BoardView:
    """The view with Gaussian noise of sigma_px added to every corner coordinate."""
    if sigma_px <= 0:
        return view
    noisy = view.pixels + rng.normal(0.0, sigma_px, view.pixels.shape)
    return BoardView(ids=view.ids, pixels=noisy, points_B=view.points_B)
