"""The simulated cell for the closed loop: the Drake twin as the world, its D435 as the camera.

The world's true table (``truth``) is what the simulation leaves after each pick-and-place,
read back from the plant, with the disturbances applied; the camera renders that table
from the look pose. The loop only ever sees the rendering, never ``truth`` itself.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from twin.cell import load_cell_config
from twin.execution.base import Capture, ExecutionResult
from twin.execution.disturb import Disturbance, fitted, nudged, removed
from twin.execution.sim import SimExecutor
from twin.objects import object_pose
from twin.perception.render import render_station, robot_mask
from twin.scene import Scene
from twin.station import build_station

# Where a removed object's body is put for the camera (out of view, below the floor).
AWAY = np.array([0.0, 0.0, -10.0])


class SimCell:
    """The Drake simulation as the closed loop's arm and camera.

    Args:
        truth: The table as it really is at the start.
        cell: The cell configuration (None: models/cell.yaml).
        disturbances: What makes the table disagree with the plan (each happens once).
        meshcat: Draw the simulated runs in this Meshcat.
    """

    def __init__(
        self,
        truth: Scene,
        *,
        cell=None,
        disturbances: Sequence[Disturbance] = (),
        meshcat=None,
    ) -> None:

        self.truth = truth
        self.cell = cell if cell is not None else load_cell_config()
        self.pending = list(disturbances)
        self.applied: list[Disturbance] = []
        self.meshcat = meshcat
        self._q = np.asarray(self.cell.look_q, float)
        self._picks = 0
        self._camera = None  # (station, context), built at the first capture

    def q(self) -> np.ndarray:
        return self._q

    def execute(self, motion_plan, *, scene: Scene, replanned: bool = False) -> ExecutionResult:
        """Simulate the plan on the true table (``scene`` is what the plan believed)."""
        picked = {p.object_id for p in motion_plan.picks}
        slip = next((d for d in self.pending if d.kind == "slip" and d.object_id in picked), None)
        if slip is not None:
            self.pending.remove(slip)
            self.applied.append(slip)
        executor = SimExecutor(
            self.cell, meshcat=self.meshcat, slip=slip.object_id if slip else None
        )
        result = executor.execute(motion_plan, scene=self.truth)
        self.truth = result.final
        self._q = np.asarray(motion_plan.end_q, float)
        for d in [d for d in self.pending if d.kind != "slip" and d.after_pick <= self._picks]:
            self.pending.remove(d)
            if not self.truth.has(d.object_id):
                continue
            if d.kind == "remove":
                self.truth = removed(self.truth, d.object_id)
                self.applied.append(d)
            else:
                d = fitted(self.truth, d)
                self.truth = nudged(self.truth, d)
                self.applied.append(d)
        self._picks += 1
        return result

    def capture(self) -> Capture:
        """Render the true table with the twin's D435 from where the arm is."""

        if self._camera is None:
            station = build_station(self.truth, cell=self.cell, camera=True)
            self._camera = (station, station.create_default_context())
        station, context = self._camera
        station.set_arm_q(context, self._q)
        pc = station.plant_context(context)
        for oid in station.objects:
            body = station.object_body(oid)
            if self.truth.has(oid):
                X = object_pose(self.truth, self.truth.get(oid))
            else:
                from pydrake.math import RigidTransform

                X = RigidTransform(AWAY)
            station.plant.SetFreeBodyPose(pc, body, X)
        images = render_station(station, context)
        return Capture(
            rgb=images.rgb,
            depth=images.depth,
            intrinsics=images.intrinsics,
            X_TC=images.X_TC,
            ignore=robot_mask(station, images),
        )
