"""The cell's configuration: where the UR5e stands, the table, the gripper, the camera.

Loaded from ``models/cell.yaml`` with Drake's ``yaml_load_typed``. The values here are
frozen dataclasses; ``yaml_load_typed`` needs assignable fields, so loading goes through
mutable twins of these classes made on the fly (``_mutable_schema``), then converts.
"""

from __future__ import annotations

import dataclasses
import math
import os
import typing
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np

from twin.errors import ConfigError
from twin.input_limits import check_yaml_bounds, read_text_file
from twin.package_data import MODELS, data_dir

MODELS_DIR = data_dir(MODELS)
DEFAULT_CELL_FILE = MODELS_DIR / "cell.yaml"


@dataclass(frozen=True)
class MountConfig:
    """The pose of the UR5e's base_link in the table frame T (the mounting plate)."""

    # Position of base_link's origin (the bottom of the base) in T, metres.
    xyz: tuple[float, ...] = (0.0, 0.45, 0.0)
    # Turn of base_link about T's +z, degrees. base_link's +x is where the arm reaches
    # at shoulder_pan = 0 (ROS-I convention; the controller's `base` frame is turned by 180).
    yaw_deg: float = -90.0


@dataclass(frozen=True)
class TableConfig:
    """The table top; models/table/table.sdf draws the same box."""

    # Extent of the top along T's x and y, and its thickness, metres.
    size: tuple[float, ...] = (1.20, 1.10, 0.04)
    # Centre of the top in T (x, y): the workspace is not centred on the table.
    center_xy: tuple[float, ...] = (0.0, 0.15)
    # Height of the top surface above the floor, metres.
    height: float = 0.75


@dataclass(frozen=True)
class GripperConfig:
    """The OnRobot RG2 on the flange."""

    # Largest opening between the fingertip pads, metres (the RG2's stroke: OnRobot's
    # datasheet gives 0-110 mm).
    max_opening_m: float = 0.110
    # Smallest opening, metres.
    min_opening_m: float = 0.0
    # Default grip force, newtons.
    force_n: float = 20.0
    # The force range the RG2 accepts, newtons (OnRobot's datasheet: 3-40 N).
    min_force_n: float = 3.0
    max_force_n: float = 40.0
    # Distance from the flange (tool0) to the TCP between the pads along the tool axis.
    tcp_offset_m: float = 0.190
    # Distance from the flange to the fingertips along the tool axis.
    length_m: float = 0.205
    # A finger pad's thickness along the closing axis and its width across it, metres.
    finger_thickness_m: float = 0.012
    finger_width_m: float = 0.020
    # The housing above the fingers: along the closing axis, across it, and how far its
    # bottom (the end nearer the fingertips) stands above the TCP, metres.
    housing_along_m: float = 0.095
    housing_across_m: float = 0.058
    housing_above_tcp_m: float = 0.055
    # The fingers open at least this much wider than an object to pass around it.
    min_approach_clearance_m: float = 0.006
    # Coulomb coefficient of the fingertip pads' rubber (combined with an object's own as
    # Drake does: twin.materials.pair_friction).
    pad_friction: float = 1.0
    # A grasp is verified only when friction can carry this many times the object's
    # weight (lift accelerations, an off-centre hold): mu * 2 F >= m g hold_margin.
    hold_margin: float = 1.77

    @property
    def tips_below_tcp_m(self) -> float:
        """How far the fingertips reach beyond the TCP along the tool axis."""
        return self.length_m - self.tcp_offset_m

    @property
    def grasp_max_width_m(self) -> float:
        """The widest object the open fingers pass around."""
        return self.max_opening_m - self.min_approach_clearance_m


@dataclass(frozen=True)
class CameraConfig:
    """The wrist RealSense D435's colour/depth camera (both modelled at one optical frame).

    The issue asks for a 640 x 480 image with the D435's 69 x 42 deg colour field of view.
    Those give non-square pixels: fx = 320 / tan(34.5 deg) and fy = 240 / tan(21 deg).
    We keep them as stated (Drake's CameraInfo takes fx != fy); a real D435 at 640 x 480
    has square pixels and a narrower horizontal view, and its calibration would replace
    these numbers.
    """

    # Image width and height, pixels.
    width: int = 640
    height: int = 480
    # Focal lengths, pixels.
    fx: float = 465.60
    fy: float = 625.22
    # Principal point, pixels.
    cx: float = 319.5
    cy: float = 239.5
    # Depth range, metres: nearer or farther reads as no return.
    depth_min_m: float = 0.1
    depth_max_m: float = 10.0
    # Clipping planes of the renderer, metres.
    clipping_near_m: float = 0.01
    clipping_far_m: float = 10.0
    # Pose of the D435 body (its centre, optical axes) in the flange frame tool0:
    # translation (m) and roll-pitch-yaw (deg). Beside the RG2 housing (on tool0's -x),
    # far enough out and down that the housing and fingers stay outside the view; the
    # long side along the closing axis; looking along the tool axis.
    mount_xyz: tuple[float, ...] = (-0.075, 0.0, 0.100)
    mount_rpy_deg: tuple[float, ...] = (0.0, 0.0, 90.0)
    # The D435 body's size along its own x (long side), y and z, metres
    # (models/d435/d435.sdf's box).
    body_size_m: tuple[float, ...] = (0.090, 0.025, 0.025)

    @property
    def fov_x_rad(self) -> float:
        return 2.0 * math.atan(self.width / 2.0 / self.fx)

    @property
    def fov_y_rad(self) -> float:
        return 2.0 * math.atan(self.height / 2.0 / self.fy)


@dataclass(frozen=True)
class BoardConfig:
    """The ChArUco board of the hand-eye calibration (``twin calibrate hand-eye``).

    Printed flat (OpenCV's ``CharucoBoard.generateImage``, no legacy pattern) and laid on
    the table; the calibration first finds it from the look pose, then circles it.
    """

    # Chessboard squares along the board's x (long side) and y.
    squares_x: int = 7
    squares_y: int = 5
    # Side of one chessboard square and of one ArUco marker, metres (as printed).
    square_m: float = 0.040
    marker_m: float = 0.030
    # The ArUco dictionary, by its OpenCV name (cv2.aruco.DICT_...).
    dictionary: str = "DICT_5X5_100"
    # Where it lies on the table: its centre in T (x, y) and the turn of its x about T's
    # +z, degrees. The twin draws it there; on the real cell it is where to put it.
    center_xy: tuple[float, ...] = (0.0, 0.0)
    yaw_deg: float = 0.0


@dataclass(frozen=True)
class VerificationConfig:
    """Margins of the twin's verification, sized from measured errors."""

    # How far a moved object may end from where the twin planned it on the real cell,
    # metres: the 95th percentile measured by benchmarks/robustness.py under the error
    # budget of perception (3 mm / 3 deg, 3 mm size) and hand-eye (2 mm / 0.3 deg).
    # Planar relations must hold by at least this (twin.verification.margin); 0: no margin.
    position_error_m: float = 0.006


@dataclass(frozen=True)
class CellConfig:
    """Everything about the physical cell that is not the scene."""

    # The UR5e base mount in T.
    base: MountConfig = field(default_factory=MountConfig)
    # The table.
    table: TableConfig = field(default_factory=TableConfig)
    # The RG2.
    gripper: GripperConfig = field(default_factory=GripperConfig)
    # The wrist camera.
    camera: CameraConfig = field(default_factory=CameraConfig)
    # The ChArUco board of the hand-eye calibration.
    calibration_board: BoardConfig = field(default_factory=BoardConfig)
    # Margins of verification.
    verification: VerificationConfig = field(default_factory=VerificationConfig)
    # Arm joint angles (rad) where the arm rests, clear of the workspace (tool down, TCP
    # 0.45 m above the workspace's back edge; see models/choose_cell.py).
    home_q: tuple[float, ...] = (-0.72710, -2.22923, 1.56818, -0.91041, -1.57156, -0.72811)
    # Arm joint angles (rad) where the wrist camera looks straight down at the workspace
    # from 0.70 m above T's origin.
    look_q: tuple[float, ...] = (-0.40387, -1.49484, 0.51534, -0.59187, -1.57032, 1.16626)
    # Joint velocity limits for planning, rad/s (UR5e: 180 deg/s every joint).
    velocity_limits: tuple[float, ...] = (3.1416,) * 6
    # Joint acceleration limits for planning, rad/s^2.
    acceleration_limits: tuple[float, ...] = (3.0,) * 6
    # Joint jerk limits for planning, rad/s^3 (UR publishes none; its own movej profiles
    # are trapezoidal, i.e. unbounded jerk): 100 reaches the 3 rad/s^2 above in 30 ms.
    jerk_limits: tuple[float, ...] = (100.0,) * 6
    # Joint torque limits, N m (UR5e: 150 for base, shoulder and elbow, 28 for the
    # wrists): what the twin's inverse dynamics must stay under before anything is sent.
    torque_limits: tuple[float, ...] = (150.0, 150.0, 150.0, 28.0, 28.0, 28.0)
    # Coulomb friction of every contact surface that sets none itself.
    friction: float = 0.8

    def home(self) -> np.ndarray:
        return np.array(self.home_q, dtype=float)

    def look(self) -> np.ndarray:
        return np.array(self.look_q, dtype=float)


def _mutable_type(tp):
    # tuple[float, ...] -> list[float]; frozen dataclass -> its mutable twin.
    if dataclasses.is_dataclass(tp):
        return _mutable_schema(tp)
    if typing.get_origin(tp) is tuple:
        args = [a for a in typing.get_args(tp) if a is not Ellipsis]
        return list[args[0] if args else float]
    return tp


@cache
def _mutable_schema(cls):
    hints = typing.get_type_hints(cls)
    fields = []
    for f in dataclasses.fields(cls):
        tp = _mutable_type(hints[f.name])
        if f.default is not dataclasses.MISSING:
            default = f.default
            value = list(default) if isinstance(default, tuple) else default
            fields.append((f.name, tp, field(default_factory=lambda v=value: v)))
        else:
            sub = f.default_factory
            fields.append((f.name, tp, field(default_factory=lambda s=sub, t=tp: _thaw(s(), t))))
    return dataclasses.make_dataclass(f"_Mutable{cls.__name__}", fields)


def _thaw(value, tp):
    if dataclasses.is_dataclass(value):
        schema = _mutable_schema(type(value))
        hints = typing.get_type_hints(schema)
        return schema(
            **{
                f.name: _thaw(getattr(value, f.name), hints[f.name])
                for f in dataclasses.fields(value)
            }
        )
    if isinstance(value, tuple):
        return list(value)
    return value


def _freeze(value, cls):
    hints = typing.get_type_hints(cls)
    kwargs = {}
    for f in dataclasses.fields(cls):
        v = getattr(value, f.name)
        tp = hints[f.name]
        if dataclasses.is_dataclass(tp):
            v = _freeze(v, tp)
        elif typing.get_origin(tp) is tuple:
            v = tuple(float(x) for x in v)
        kwargs[f.name] = v
    return cls(**kwargs)


def _validate(cell: CellConfig, source: str) -> None:
    limit_fields = ("velocity_limits", "acceleration_limits", "jerk_limits", "torque_limits")
    for name in ("home_q", "look_q", *limit_fields):
        values = getattr(cell, name)
        if len(values) != 6 or not all(math.isfinite(v) for v in values):
            raise ConfigError(f"{source}: field '{name}' must be 6 finite numbers, got {values}")
    for name in limit_fields:
        if any(v <= 0 for v in getattr(cell, name)):
            raise ConfigError(f"{source}: field '{name}' must be positive")
    if len(cell.base.xyz) != 3:
        raise ConfigError(f"{source}: field 'base.xyz' must be [x, y, z]")
    if len(cell.table.size) != 3 or len(cell.table.center_xy) != 2:
        raise ConfigError(f"{source}: 'table.size' must be [x, y, thickness], 'center_xy' [x, y]")
    cam = cell.camera
    if cam.width <= 0 or cam.height <= 0 or cam.fx <= 0 or cam.fy <= 0:
        raise ConfigError(f"{source}: camera width, height, fx, fy must be positive")
    if not 0 < cam.depth_min_m < cam.depth_max_m:
        raise ConfigError(
            f"{source}: camera depth range must satisfy 0 < depth_min_m < depth_max_m"
        )
    if len(cam.mount_xyz) != 3 or len(cam.mount_rpy_deg) != 3:
        raise ConfigError(f"{source}: camera mount_xyz and mount_rpy_deg need 3 numbers each")
    if not 0.0 <= cell.verification.position_error_m <= 0.05:
        raise ConfigError(f"{source}: verification.position_error_m must be in 0..0.05 m")
    b = cell.calibration_board
    if b.squares_x < 3 or b.squares_y < 3 or not 0 < b.marker_m < b.square_m:
        raise ConfigError(
            f"{source}: calibration_board needs at least 3 x 3 squares and 0 < marker_m < square_m"
        )
    if len(b.center_xy) != 2:
        raise ConfigError(f"{source}: calibration_board.center_xy must be [x, y]")
    g = cell.gripper
    if not 0 <= g.min_opening_m < g.max_opening_m:
        raise ConfigError(f"{source}: gripper openings must satisfy 0 <= min < max")


def cell_file() -> Path:
    """The cell file of this process: ``TWIN_CELL`` when set (an edited copy of
    models/cell.yaml, say), else the shipped ``models/cell.yaml``."""
    return Path(os.environ.get("TWIN_CELL") or DEFAULT_CELL_FILE)


@cache
def _cell_at(path: str) -> CellConfig:
    return load_cell_config(path)


def cell_config() -> CellConfig:
    """The cell of this process (``cell_file()``), read once: the stroke, finger and
    housing geometry, camera mount and limits the planners and checks use."""
    return _cell_at(str(cell_file()))


def load_cell_config(path: str | os.PathLike | None = None) -> CellConfig:
    """Load the cell configuration (default ``cell_file()``: ``models/cell.yaml``).

    Raises:
        ConfigError: the file is missing, not YAML, has an unknown field, or a value is
            out of range; the message names the file and the field.
    """
    from pydrake.common.yaml import yaml_load_typed

    path = Path(path) if path is not None else cell_file()
    text = read_text_file(path, what="cell config")
    # Drake's parser has no bounds of its own (aliases, depth).
    check_yaml_bounds(text, source=str(path))
    schema = _mutable_schema(CellConfig)
    try:
        loaded = yaml_load_typed(schema=schema, data=text)
    except Exception as e:  # noqa: BLE001 - yaml_load_typed raises plain RuntimeErrors
        raise ConfigError(f"{path}: {e}") from None
    cell = _freeze(loaded, CellConfig)
    _validate(cell, str(path))
    return cell
