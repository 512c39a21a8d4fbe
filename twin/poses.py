"""Rotations and rigid poses as the YAML files state them: roll-pitch-yaw or a quaternion.

Pure NumPy, no Drake, so that perception reads a camera pose without loading Drake; the
rotations are Drake's conventions (``RollPitchYaw``: R = Rz(yaw) Ry(pitch) Rx(roll) about
fixed axes; ``Quaternion``: w, x, y, z). The camera pose (``perception.camera``) and the
hand-eye calibration (``execution.hand_eye``) both read theirs with these; each file
keeps its own keys and its own error messages.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def rpy_rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """The 3x3 rotation of roll, pitch, yaw (radians) about fixed x, y, z, as Drake's."""
    cr, sr, cp, sp, cy, sy = (
        math.cos(roll),
        math.sin(roll),
        math.cos(pitch),
        math.sin(pitch),
        math.cos(yaw),
        math.sin(yaw),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def rpy_deg_rotation(rpy_deg: Sequence[float] | np.ndarray) -> np.ndarray:
    """The 3x3 rotation of [roll, pitch, yaw] in degrees (see ``rpy_rotation``)."""
    r, p, y = np.radians(np.asarray(rpy_deg, float).reshape(3))
    return rpy_rotation(r, p, y)


def quaternion_rotation(wxyz: Sequence[float] | np.ndarray) -> np.ndarray:
    """The 3x3 rotation of a quaternion [w, x, y, z], normalised first."""
    w, x, y, z = np.asarray(wxyz, float).reshape(4)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def pose_matrix(R: np.ndarray, t: Sequence[float] | np.ndarray) -> np.ndarray:
    """The 4x4 homogeneous matrix of rotation R (3x3) and translation t (3)."""
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = R, np.asarray(t, float).reshape(3)
    return M
