"""The wrist D435's pose on the UR5e flange, from an eye-in-hand calibration file."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from twin.errors import ConfigError
from twin.input_limits import read_yaml_file
from twin.poses import quaternion_rotation, rpy_deg_rotation


def load_hand_eye(path: str | Path):
    """The camera-to-flange transform X_FC from a hand-eye YAML file.

    The file holds ``X_FC: {translation: [x, y, z], rotation_rpy_deg: [r, p, y]}`` (metres,
    degrees, roll-pitch-yaw about fixed x, y, z) or ``quaternion_wxyz: [w, x, y, z]`` in
    place of ``rotation_rpy_deg``; F is the UR5e tool flange frame (tool0), C the D435 colour
    optical frame.

    Raises:
        ConfigError: the file is missing or malformed.
    """
    from pydrake.math import RigidTransform, RotationMatrix

    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"hand-eye file {p} does not exist; see docs/real_cell.md for its format")
    data = read_yaml_file(p, what="hand-eye file")
    x = data.get("X_FC") if isinstance(data, dict) else None
    if not isinstance(x, dict) or "translation" not in x:
        raise ConfigError(f"hand-eye file {p}: expected a mapping 'X_FC' with 'translation'")
    t = _floats(x["translation"], 3, p, "X_FC.translation")
    if float(np.linalg.norm(t)) > 0.5:
        raise ConfigError(
            f"hand-eye file {p}: the camera is {np.linalg.norm(t):.2f} m from the flange; "
            "translation is in metres (a wrist camera is within ~0.2 m)"
        )
    if "quaternion_wxyz" in x:
        w, qx, qy, qz = _floats(x["quaternion_wxyz"], 4, p, "X_FC.quaternion_wxyz")
        n = math.sqrt(w * w + qx * qx + qy * qy + qz * qz)
        if abs(n - 1.0) > 1e-3:
            raise ConfigError(f"hand-eye file {p}: quaternion_wxyz has norm {n:.4f}, not 1")
        R = quaternion_rotation([w, qx, qy, qz])
    elif "rotation_rpy_deg" in x:
        R = rpy_deg_rotation(_floats(x["rotation_rpy_deg"], 3, p, "X_FC.rotation_rpy_deg"))
    else:
        raise ConfigError(f"hand-eye file {p}: give X_FC.rotation_rpy_deg or X_FC.quaternion_wxyz")
    return RigidTransform(RotationMatrix(R), t)


def _floats(v: Any, n: int, path: Path, name: str) -> np.ndarray:
    if not isinstance(v, list) or len(v) != n:
        raise ConfigError(f"hand-eye file {path}: {name} must be a list of {n} numbers, got {v!r}")
    try:
        out = np.array([float(e) for e in v])
    except (TypeError, ValueError):
        raise ConfigError(f"hand-eye file {path}: {name} must be numbers, got {v!r}") from None
    if not np.all(np.isfinite(out)):
        raise ConfigError(f"hand-eye file {path}: {name} must be finite, got {v!r}")
    return out


def save_hand_eye(path: str | Path, X_FC: Any, *, notes: tuple[str, ...] = ()) -> None:
    """Write X_FC (RigidTransform or 4x4) as a hand-eye file that load_hand_eye reads.

    The rotation is written as ``quaternion_wxyz`` (exact to 1e-9); ``notes`` become
    comment lines at the top (how it was measured).
    """
    import yaml

    # Imported here for start-up time: it loads shapely.
    from twin.scene import write_atomically

    M = np.asarray(X_FC.GetAsMatrix4() if hasattr(X_FC, "GetAsMatrix4") else X_FC, float)
    from pydrake.math import RotationMatrix

    q = RotationMatrix(M[:3, :3]).ToQuaternion()
    wxyz = [q.w(), q.x(), q.y(), q.z()]
    if wxyz[0] < 0:
        wxyz = [-v for v in wxyz]
    data = {
        "X_FC": {
            "translation": [round(float(v), 9) for v in M[:3, 3]],
            "quaternion_wxyz": [round(float(v), 9) for v in wxyz],
        }
    }
    header = "".join(f"# {line}\n" for line in notes)
    header = (
        "# D435 colour optical frame C in the UR5e flange frame F (tool0); see "
        "docs/real_cell.md\n" + header
    )
    write_atomically(path, header + yaml.safe_dump(data, sort_keys=False))
