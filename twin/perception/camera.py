"""Pinhole camera geometry of the wrist D435: intrinsics, pixel <-> table frame T.

The camera frame C is the D435 colour optical frame (+z forward, +x right, +y down), the
same convention as Drake's RgbdSensor. Depth is the z coordinate in C, in metres, and is
assumed aligned to the colour image (as ``rs2::align`` gives on the real camera).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any

import numpy as np
import yaml

from twin.cell import load_cell_config
from twin.errors import ConfigError
from twin.poses import pose_matrix, quaternion_rotation, rpy_deg_rotation
from twin.scene import Scene, Workspace, read_yaml, write_atomically
from twin.station import build_station


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of one image stream, like a RealSense ``rs2_intrinsics``."""

    # Image width in pixels.
    width: int
    # Image height in pixels.
    height: int
    # Focal length along u (columns), pixels.
    fx: float
    # Focal length along v (rows), pixels.
    fy: float
    # Principal point u, pixels.
    cx: float
    # Principal point v, pixels.
    cy: float
    # Nearest valid depth, metres (the D435's minimum range).
    depth_min_m: float = 0.1
    # Farthest depth still trusted, metres.
    depth_max_m: float = 3.0
    # Metres per unit of the uint16 depth image (RealSense default 1 mm).
    depth_scale: float = 0.001

    @property
    def K(self) -> np.ndarray:
        """The 3x3 camera matrix."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def fov_y(self) -> float:
        """Vertical field of view, radians."""
        return 2.0 * math.atan2(self.height / 2.0, self.fy)

    def to_yaml(self) -> dict[str, Any]:
        """The ``rs2_intrinsics``-style dump (ppx/ppy for the principal point)."""
        return {
            "width": int(self.width),
            "height": int(self.height),
            "ppx": float(self.cx),
            "ppy": float(self.cy),
            "fx": float(self.fx),
            "fy": float(self.fy),
            "model": "none",
            "coeffs": [0.0, 0.0, 0.0, 0.0, 0.0],
            "depth_min_m": float(self.depth_min_m),
            "depth_max_m": float(self.depth_max_m),
            "depth_scale": float(self.depth_scale),
        }

    @staticmethod
    def from_fov(width: int, height: int, fov_y: float, **kwargs: float) -> Intrinsics:
        """Square-pixel intrinsics with the principal point at the image centre."""
        f = (height / 2.0) / math.tan(fov_y / 2.0)
        return Intrinsics(width, height, f, f, (width - 1) / 2.0, (height - 1) / 2.0, **kwargs)


def intrinsics_from_dict(d: Any, *, source: str = "intrinsics") -> Intrinsics:
    """Intrinsics from a mapping with width, height, fx, fy and cx/cy (or ppx/ppy).

    Raises:
        ConfigError: a field is missing or not a positive number.
    """
    if not isinstance(d, dict):
        raise ConfigError(f"{source}: must be a mapping with width, height, fx, fy, ppx, ppy")
    if "intrinsics" in d and isinstance(d["intrinsics"], dict):
        d = d["intrinsics"]
    aliases = {"cx": ("cx", "ppx"), "cy": ("cy", "ppy")}
    values: dict[str, float] = {}
    for name in ("width", "height", "fx", "fy", "cx", "cy"):
        keys = aliases.get(name, (name,))
        found = [d[k] for k in keys if k in d]
        if not found:
            raise ConfigError(
                f"{source}: missing '{keys[-1]}' (need width, height, fx, fy, ppx, ppy)"
            )
        v = found[0]
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v < 0:
            raise ConfigError(f"{source}: '{name}' must be a non-negative number, got {v!r}")
        values[name] = float(v)
    if values["width"] < 1 or values["height"] < 1 or values["fx"] <= 0 or values["fy"] <= 0:
        raise ConfigError(f"{source}: width, height, fx and fy must be positive")
    coeffs = d.get("coeffs")
    if (
        coeffs
        and any(abs(float(c)) > 1e-9 for c in coeffs)
        and d.get("model")
        not in (
            None,
            "none",
            "inverse_brown_conrady",
        )
    ):
        # D435 colour streams report (near) zero distortion; others would need undistortion.
        raise ConfigError(
            f"{source}: distortion model '{d.get('model')}' with non-zero coeffs is not "
            "supported; undistort the images first"
        )
    extra = {k: float(d[k]) for k in ("depth_min_m", "depth_max_m", "depth_scale") if k in d}
    return Intrinsics(
        width=int(values["width"]),
        height=int(values["height"]),
        fx=values["fx"],
        fy=values["fy"],
        cx=values["cx"],
        cy=values["cy"],
        **extra,
    )


def load_intrinsics(path: str | os.PathLike) -> Intrinsics:
    """Load an intrinsics YAML (or JSON) file; ConfigError naming the file otherwise."""
    data = read_yaml(path, what="intrinsics file", error=ConfigError)
    return intrinsics_from_dict(data, source=str(path))


def save_intrinsics(intrinsics: Intrinsics, path: str | os.PathLike) -> None:
    """Write intrinsics as an rs2_intrinsics-style YAML file."""

    write_atomically(path, yaml.safe_dump(intrinsics.to_yaml(), sort_keys=False))


# --- poses -----------------------------------------------------------------------------------


def pose_to_matrix(X: Any) -> np.ndarray:
    """A 4x4 homogeneous matrix from a Drake RigidTransform or a 4x4 array."""
    if hasattr(X, "GetAsMatrix4"):
        return np.asarray(X.GetAsMatrix4(), float)
    M = np.asarray(X, float)
    if M.shape != (4, 4):
        raise ConfigError(f"a camera pose must be a 4x4 matrix, got shape {M.shape}")
    return M


# The keys of a pose in YAML: a camera pose file's and a hand-eye file's spellings.
POSE_KEYS = frozenset({"matrix", "translation", "rpy_deg", "rotation_rpy_deg", "quaternion_wxyz"})


def load_camera_pose(path: str | os.PathLike) -> np.ndarray:
    """X_TC from a YAML file: ``matrix`` (4x4 rows) or ``translation`` + ``rpy_deg``/``quaternion_wxyz``.

    Raises:
        ConfigError: the file is missing or malformed.
    """
    d = read_yaml(path, what="camera pose", error=ConfigError)
    return camera_pose_from_dict(d, source=str(path))


def camera_pose_from_dict(d: Any, *, source: str = "camera pose") -> np.ndarray:
    """X_TC (4x4) from a mapping; see load_camera_pose."""
    if isinstance(d, dict) and len(d) == 1 and isinstance(next(iter(d.values())), dict):
        d = next(iter(d.values()))  # {X_TC: {...}} or {X_FC: {...}} (hand-eye)
    if not isinstance(d, dict):
        raise ConfigError(f"{source}: must be a mapping with 'matrix' or 'translation'")
    unknown = sorted(set(d) - POSE_KEYS)
    if unknown:
        # A misspelt rotation key must not be read as no rotation.
        raise ConfigError(
            f"{source}: unknown key(s) {', '.join(map(repr, unknown))}; expected 'matrix' or "
            "'translation' with 'rpy_deg' (or the hand-eye file's 'rotation_rpy_deg') or "
            "'quaternion_wxyz'"
        )
    try:
        if "matrix" in d:
            M = np.asarray(d["matrix"], float)
            if M.shape != (4, 4):
                raise ValueError(f"matrix must be 4x4, got {M.shape}")
        else:
            t = np.asarray(d["translation"], float).reshape(3)
            if "quaternion_wxyz" in d:
                R = quaternion_rotation(d["quaternion_wxyz"])
            else:
                R = rpy_deg_rotation(d.get("rpy_deg", d.get("rotation_rpy_deg", [0, 0, 0])))
            M = pose_matrix(R, t)
    except (KeyError, ValueError, TypeError) as e:
        raise ConfigError(
            f"{source}: expected 'matrix' (4x4) or 'translation' [x,y,z] with 'rpy_deg' "
            f"or 'quaternion_wxyz' ({e})"
        ) from None
    if not np.all(np.isfinite(M)) or abs(np.linalg.det(M[:3, :3]) - 1.0) > 1e-3:
        raise ConfigError(f"{source}: the rotation is not a proper rotation matrix")
    return M


def camera_pose_to_dict(X_TC: Any) -> dict[str, Any]:
    """The YAML form of a camera pose (4x4 matrix rows)."""
    M = pose_to_matrix(X_TC)
    return {"X_TC": {"matrix": [[round(float(v), 9) for v in row] for row in M]}}


def look_camera_pose(*, cell: Any = None, q: Any = None, station: Any = None) -> np.ndarray:
    """X_TC of the wrist camera from the arm's forward kinematics at q (default look_q).

    Args:
        cell: A CellConfig (default: load_cell_config()).
        q: Six joint angles in radians; default cell.look_q.
        station: An already built Station to reuse (any scene; only the arm matters).
    """

    if station is None:
        cell = cell if cell is not None else load_cell_config()
        station = build_station(Scene("camera_pose", Workspace(), ()), cell=cell)
    cell = cell if cell is not None else station.cell
    q = np.asarray(cell.look_q if q is None else q, float)
    context = station.create_default_context()
    station.set_arm_q(context, q)
    plant_context = station.plant.GetMyContextFromRoot(context)
    return pose_to_matrix(station.camera_frame.CalcPoseInWorld(plant_context))


# --- projection ------------------------------------------------------------------------------


def deproject(u: Any, v: Any, depth: Any, intrinsics: Intrinsics, X_TC: Any) -> np.ndarray:
    """Table-frame points p_T of pixels (u, v) at depth (metres along the optical axis).

    Accepts scalars or arrays of one shape; returns (..., 3).
    """
    u, v, z = (np.asarray(a, float) for a in (u, v, depth))
    p_C = np.stack(
        [(u - intrinsics.cx) * z / intrinsics.fx, (v - intrinsics.cy) * z / intrinsics.fy, z], -1
    )
    M = pose_to_matrix(X_TC)
    return p_C @ M[:3, :3].T + M[:3, 3]


def project(p_T: Any, intrinsics: Intrinsics, X_TC: Any) -> np.ndarray:
    """Pixel coordinates (..., 2) of table-frame points (..., 3); NaN behind the camera."""
    p_T = np.asarray(p_T, float)
    M = pose_to_matrix(X_TC)
    p_C = (p_T - M[:3, 3]) @ M[:3, :3]
    z = p_C[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = np.where(z > 0, intrinsics.fx * p_C[..., 0] / z + intrinsics.cx, np.nan)
        v = np.where(z > 0, intrinsics.fy * p_C[..., 1] / z + intrinsics.cy, np.nan)
    return np.stack([u, v], -1)


def ray_plane_point(
    u: Any, v: Any, intrinsics: Intrinsics, X_TC: Any, *, height: float = 0.0
) -> np.ndarray:
    """Where the rays through pixels (u, v) meet the horizontal plane z_T = height.

    Returns (..., 3); NaN where a ray does not reach the plane in front of the camera.
    """
    u, v = np.asarray(u, float), np.asarray(v, float)
    M = pose_to_matrix(X_TC)
    d_C = np.stack(
        [(u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy, np.ones_like(u)],
        -1,
    )
    d_T = d_C @ M[:3, :3].T
    o = M[:3, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (height - o[2]) / d_T[..., 2]
    s = np.where(s > 0, s, np.nan)
    return o + d_T * s[..., None]


def pixel_pose_to_table(
    u: float,
    v: float,
    angle: float,
    intrinsics: Intrinsics,
    X_TC: Any,
    *,
    height: float = 0.0,
    step_px: float = 20.0,
) -> tuple[float, float, float]:
    """A planar pose (x, y, yaw) in T from a pixel centroid and an image-plane angle.

    The centroid ray is cut with the plane z_T = height; the yaw is the direction, on that
    plane, of a point step_px further along the image angle (radians, from +u towards +v).

    Raises:
        ValueError: the ray misses the plane (the camera looks away from the table).
    """
    p0 = ray_plane_point(u, v, intrinsics, X_TC, height=height)
    p1 = ray_plane_point(
        u + step_px * math.cos(angle),
        v + step_px * math.sin(angle),
        intrinsics,
        X_TC,
        height=height,
    )
    if not (np.all(np.isfinite(p0)) and np.all(np.isfinite(p1))):
        raise ValueError(f"pixel ({u:.1f}, {v:.1f}) does not look at the table plane")
    d = p1 - p0
    return float(p0[0]), float(p0[1]), math.atan2(float(d[1]), float(d[0]))


def intrinsics_from_cell(cell: Any) -> Intrinsics:
    """The wrist D435's colour intrinsics from a CellConfig's camera settings."""
    c = cell.camera
    return Intrinsics(
        width=int(c.width),
        height=int(c.height),
        fx=float(c.fx),
        fy=float(c.fy),
        cx=float(c.cx),
        cy=float(c.cy),
        depth_min_m=float(c.depth_min_m),
        depth_max_m=float(c.depth_max_m),
    )


def overview_camera_pose(
    intrinsics: Intrinsics, *, size_x: float = 0.70, size_y: float = 0.50, margin: float = 0.06
) -> np.ndarray:
    """X_TC of a camera straight above T's origin that sees the whole workspace.

    Image +u along T's +x and +v along T's -y (the person's view, far side at the top).
    """
    hx = size_x / 2 + margin
    hy = size_y / 2 + margin
    z = max(hx * intrinsics.fx / intrinsics.cx, hy * intrinsics.fy / intrinsics.cy)
    M = np.eye(4)
    M[:3, :3] = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
    M[:3, 3] = [0.0, 0.0, z]
    return M


def workspace_coverage(
    intrinsics: Intrinsics, X_TC: Any, *, size_x: float, size_y: float, samples: int = 21
) -> float:
    """Share of the workspace rectangle (on the table plane) inside the image."""
    xs = np.linspace(-size_x / 2, size_x / 2, samples)
    ys = np.linspace(-size_y / 2, size_y / 2, samples)
    X, Y = np.meshgrid(xs, ys)
    uv = project(np.stack([X, Y, np.zeros_like(X)], -1), intrinsics, X_TC)
    inside = (
        np.isfinite(uv).all(-1)
        & (uv[..., 0] >= 0)
        & (uv[..., 0] <= intrinsics.width - 1)
        & (uv[..., 1] >= 0)
        & (uv[..., 1] <= intrinsics.height - 1)
    )
    return float(inside.mean())
