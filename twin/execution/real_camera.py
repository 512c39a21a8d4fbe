"""The wrist D435 on the real cell as the closed loop's camera.

Each capture comes from the live camera (``twin.perception.realsense.LiveD435``, or any
object with its ``capture()``); its pose in T is the camera's pose at the arm's actual
joints: the flange's pose from the twin's kinematics times the hand-eye calibration X_FC
when one is given, else the cell's nominal mount. Without a hand-eye file the twin also
marks the robot's own pixels (where it draws the arm at those joints) to be left out.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from twin.execution.base import Capture
from twin.perception.camera import pose_to_matrix
from twin.perception.render import render_station, robot_mask
from twin.scene import Scene, Workspace
from twin.station import build_station


class RealCamera:
    """Captures from the live D435 with the pose the arm's joints give.

    Args:
        camera: Has ``capture()`` returning CapturedFrames (rgb, depth_m, intrinsics).
        arm_q: Returns the arm's actual joint positions, radians.
        cell: The cell configuration.
        X_FC: The hand-eye calibration (RigidTransform, camera in the flange frame), or
            None for the cell's nominal mount.
    """

    def __init__(self, camera: Any, *, arm_q: Callable[[], np.ndarray], cell, X_FC=None):
        self.camera = camera
        self.arm_q = arm_q
        self.cell = cell
        self.X_FC = X_FC
        self._station = None

    def _twin(self):
        if self._station is None:
            station = build_station(Scene("capture", Workspace(), ()), cell=self.cell, camera=True)
            self._station = (station, station.create_default_context())
        return self._station

    def pose_and_mask(self, q: np.ndarray, shape: tuple[int, int]):
        """X_TC (4x4) at joints q, and the robot's own pixels (None with a hand-eye file)."""

        station, context = self._twin()
        station.set_arm_q(context, np.asarray(q, float))
        if self.X_FC is not None:
            X_TF = station.tool0_frame.CalcPoseInWorld(station.plant_context(context))
            return pose_to_matrix(X_TF @ self.X_FC), None

        rendered = render_station(station, context)
        ignore = robot_mask(station, rendered) if rendered.rgb.shape[:2] == shape else None
        return pose_to_matrix(station.camera_pose(context)), ignore

    def capture(self) -> Capture:
        """One settled capture of the table from where the arm stands.

        Raises:
            CameraError: no camera, a busy one, or frames that stopped coming.
        """
        frames = self.camera.capture()
        X_TC, ignore = self.pose_and_mask(self.arm_q(), frames.depth_m.shape)
        return Capture(
            rgb=frames.rgb,
            depth=frames.depth_m,
            intrinsics=frames.intrinsics,
            X_TC=X_TC,
            ignore=ignore,
        )
