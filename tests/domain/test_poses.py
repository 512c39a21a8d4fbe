"""Rotations from the YAML forms (twin/poses.py) are Drake's conventions."""

from __future__ import annotations

import numpy as np
import pytest

from twin.poses import pose_matrix, quaternion_rotation, rpy_deg_rotation, rpy_rotation


def test_roll_pitch_yaw_is_drakes():
    from pydrake.math import RollPitchYaw, RotationMatrix

    rng = np.random.default_rng(1)
    for rpy in rng.uniform(-3.0, 3.0, (50, 3)):
        drake = RotationMatrix(RollPitchYaw(rpy)).matrix()
        np.testing.assert_allclose(rpy_rotation(*rpy), drake, atol=1e-15)
    np.testing.assert_allclose(rpy_deg_rotation([0, 0, 90]) @ [1, 0, 0], [0, 1, 0], atol=1e-15)


def test_a_quaternion_is_normalised_and_drakes():
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.math import RotationMatrix

    rng = np.random.default_rng(2)
    for q in rng.normal(size=(50, 4)):
        unit = q / np.linalg.norm(q)
        drake = RotationMatrix(Quaternion(*unit)).matrix()
        np.testing.assert_allclose(quaternion_rotation(3.0 * q), drake, atol=1e-14)


def test_pose_matrix_and_malformed_input():
    M = pose_matrix(rpy_deg_rotation([0, 0, 90]), [0.1, 0.2, 0.3])
    np.testing.assert_allclose(M @ [1, 0, 0, 1], [0.1, 1.2, 0.3, 1], atol=1e-15)
    with pytest.raises(ValueError):
        rpy_deg_rotation([1, 2])
    with pytest.raises(ValueError):
        quaternion_rotation([1, 0, 0])
