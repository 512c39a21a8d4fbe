"""Safety gates of the real executor: what is checked before anything is sent to the arm.

The checks run on the exact joint paths that :mod:`twin.execution.ur` sends (the
waypoint rows of ``moveJ``, interpolated linearly in joint space at 1 deg, which is how
the controller moves between them): joint limits, the TCP inside a box above the table,
and the clearance between the robot and the scene (Drake signed distances in the twin).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from twin.errors import ExecutionError

# UR5e joint position limits, radians (every joint +-360 deg; the elbow +-180 deg since
# its cable and the forearm would hit the upper arm beyond).
UR5E_LOWER = np.array(
    [-2 * math.pi, -2 * math.pi, -math.pi, -2 * math.pi, -2 * math.pi, -2 * math.pi]
)
UR5E_UPPER = -UR5E_LOWER
JOINT_NAMES = ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3")
# Arm links whose distance to the table cannot change (base, and shoulder turning about z).
FIXED_LINKS = ("base_link", "shoulder_link")
# Check step along a path: the largest joint move between two checked configurations.
CHECK_STEP_RAD = math.radians(1.0)


@dataclass(frozen=True)
class WorkspaceBox:
    """An axis-aligned box in the table frame T that the TCP must stay inside, metres."""

    # Lower corner (x, y, z).
    lo: tuple[float, float, float]
    # Upper corner (x, y, z).
    hi: tuple[float, float, float]

    def contains(self, p: np.ndarray) -> bool:
        return bool(np.all(p >= np.array(self.lo) - 1e-9) and np.all(p <= np.array(self.hi) + 1e-9))


@dataclass(frozen=True)
class SafetyLimits:
    """The thresholds of the gates."""

    # Largest difference per joint between the arm's actual configuration and the plan's
    # start, radians.
    start_tolerance_rad: float = 0.05
    # Joint position limits, radians.
    lower: tuple[float, ...] = tuple(UR5E_LOWER)
    upper: tuple[float, ...] = tuple(UR5E_UPPER)
    # Least allowed distance between robot and scene (table, objects not being handled),
    # metres; the TCP must reach down to the objects, so this is small.
    min_clearance_m: float = 0.0
    # Lowest TCP height above the tabletop, metres.
    tcp_min_z_m: float = 0.005
    # Highest TCP height above the tabletop, metres.
    tcp_max_z_m: float = 1.0
    # How far outside the table's extent (x, and y in front) the TCP may go, metres.
    table_margin_m: float = 0.05
    # Largest speed fraction accepted (the plan's timing times this is what is sent).
    max_speed_fraction: float = 1.0


@dataclass(frozen=True)
class SafetyReport:
    """What the trajectory check found (it passed when it returns)."""

    # Configurations checked.
    checked: int
    # Least robot-scene clearance seen, metres.
    min_clearance_m: float
    # Lowest TCP height seen, metres.
    min_tcp_z_m: float


def check_start(
    actual_q: Sequence[float], start_q: Sequence[float], *, tolerance_rad: float
) -> None:
    """Raise ExecutionError unless the arm is at the plan's start within ``tolerance_rad``."""
    actual = np.asarray(actual_q, dtype=float)
    start = np.asarray(start_q, dtype=float)
    diff = np.abs(actual - start)
    if np.all(diff <= tolerance_rad):
        return
    j = int(np.argmax(diff))
    raise ExecutionError(
        f"the arm is not where the plan starts: joint {JOINT_NAMES[j]} is at "
        f"{math.degrees(actual[j]):.1f} deg, the plan starts at {math.degrees(start[j]):.1f} deg "
        f"(off by {math.degrees(diff[j]):.1f} deg, tolerance {math.degrees(tolerance_rad):.1f} deg); "
        "move the arm to the plan's start (the look pose) "
        f"[{', '.join(f'{math.degrees(v):.1f}' for v in start)}] deg with the pendant, then run again"
    )


def check_speed(speed_fraction: float, limits: SafetyLimits) -> None:
    """Raise ExecutionError unless 0 < speed_fraction <= the limit."""
    if not 0.0 < speed_fraction <= limits.max_speed_fraction:
        raise ExecutionError(
            f"--speed {speed_fraction} is out of range: give a fraction in (0, "
            f"{limits.max_speed_fraction}] of the planned speed (default 0.25)"
        )


def densify(waypoints: np.ndarray, *, step: float = CHECK_STEP_RAD) -> np.ndarray:
    """The joint-space polyline through ``waypoints`` at ``step`` (all waypoints kept)."""
    out = [waypoints[0]]
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
        n = max(1, math.ceil(float(np.max(np.abs(b - a))) / step))
        for s in np.linspace(0.0, 1.0, n + 1)[1:]:
            out.append(a + s * (b - a))
    return np.array(out)


def check_joint_limits(q: np.ndarray, limits: SafetyLimits, *, where: str) -> None:
    lo, hi = np.array(limits.lower), np.array(limits.upper)
    bad = np.where((q < lo - 1e-9) | (q > hi + 1e-9))[0]
    if len(bad):
        j = int(bad[0])
        raise ExecutionError(
            f"{where}: joint {JOINT_NAMES[j]} would reach {math.degrees(q[j]):.1f} deg, outside "
            f"its limits [{math.degrees(lo[j]):.0f}, {math.degrees(hi[j]):.0f}] deg; nothing was sent"
        )


def workspace_box(station, limits: SafetyLimits) -> WorkspaceBox:
    """The TCP box: over the table's extent (plus a margin), from just above it up."""
    t = station.cell.table
    cx, cy = t.center_xy
    hx, hy = t.size[0] / 2 + limits.table_margin_m, t.size[1] / 2 + limits.table_margin_m
    return WorkspaceBox(
        lo=(cx - hx, cy - hy, limits.tcp_min_z_m), hi=(cx + hx, cy + hy, limits.tcp_max_z_m)
    )


class TrajectoryChecker:
    """Checks joint paths against limits, the TCP box and clearance in the Drake twin."""

    def __init__(self, station, limits: SafetyLimits, *, scene=None) -> None:
        self.station = station
        self.limits = limits
        self.box = workspace_box(station, limits)
        self.context = station.create_default_context()
        if scene is not None:
            self.set_scene(scene)
        plant = station.plant
        inspector = station.scene_graph.model_inspector()
        self._robot = set()
        for instance in (station.arm, station.gripper, getattr(station, "camera", None)):
            if instance is None:
                continue
            for body_index in plant.GetBodyIndices(instance):
                body = plant.get_body(body_index)
                if body.name() in FIXED_LINKS:
                    continue  # bolted to the table: its clearance never changes
                self._robot.update(plant.GetCollisionGeometriesForBody(body))
        self._object_of: dict = {}
        for object_id, instance in station.objects.items():
            for body_index in plant.GetBodyIndices(instance):
                for g in plant.GetCollisionGeometriesForBody(plant.get_body(body_index)):
                    self._object_of[g] = object_id
        self._inspector = inspector
        self._sg_context = station.scene_graph.GetMyContextFromRoot(self.context)

    def set_scene(self, scene) -> None:
        """Put the objects where they are before the next pick (geometry only: poses)."""
        # Imported here for start-up time: it loads shapely, yaml.
        from twin.objects import object_pose

        plant = self.station.plant
        pc = self.station.plant_context(self.context)
        for obj in scene.objects:
            if obj.id in self.station.objects:
                body = plant.GetBodyByName(obj.id, self.station.objects[obj.id])
                plant.SetFreeBodyPose(pc, body, object_pose(scene, obj))

    def clearance(self, q: np.ndarray, *, ignore: frozenset[str] = frozenset()) -> float:
        """Least signed distance between robot and scene at ``q`` (objects in ``ignore`` skipped)."""
        self.station.set_arm_q(self.context, q)
        query = self.station.scene_graph.get_query_output_port().Eval(self._sg_context)
        best = math.inf
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(max_distance=0.10):
            a_robot, b_robot = pair.id_A in self._robot, pair.id_B in self._robot
            if a_robot == b_robot:
                continue  # robot-robot is filtered by the model; scene-scene is not ours
            other = pair.id_B if a_robot else pair.id_A
            if self._object_of.get(other) in ignore:
                continue
            best = min(best, pair.distance)
        return best

    def check_path(
        self, waypoints: np.ndarray, *, where: str, ignore: frozenset[str] = frozenset()
    ) -> SafetyReport:
        """Check the polyline through ``waypoints``; raise ExecutionError on the first fault."""
        qs = densify(np.asarray(waypoints, dtype=float))
        min_clear, min_z = math.inf, math.inf
        for q in qs:  # limits first: geometry beyond a joint limit means nothing
            check_joint_limits(q, self.limits, where=where)
        for q in qs:
            self.station.set_arm_q(self.context, q)
            p = self.station.tcp_pose(self.context).translation()
            min_z = min(min_z, float(p[2]))
            if not self.box.contains(p):
                raise ExecutionError(
                    f"{where}: the TCP would reach ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m, outside "
                    f"the safe box {self.box.lo} .. {self.box.hi} above the table; nothing was sent"
                )
            d = self.clearance(q, ignore=ignore)
            min_clear = min(min_clear, d)
            if d < self.limits.min_clearance_m:
                raise ExecutionError(
                    f"{where}: the robot would come {d * 1000:.1f} mm from the scene (at least "
                    f"{self.limits.min_clearance_m * 1000:.1f} mm required); nothing was sent"
                )
        return SafetyReport(checked=len(qs), min_clearance_m=min_clear, min_tcp_z_m=min_z)
