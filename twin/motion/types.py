"""The values motion planning hands to the executors (simulated and real).

A ``MotionPlan`` is consumed unchanged by every executor: ``MotionPlan.commands()`` is
its flat, ordered view (joint-space moves and gripper commands).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RigidTransform
from pydrake.trajectories import PiecewisePolynomial

from twin.result import PlanResult

# The keyframes of one pick-and-place, in order.
KEYFRAME_NAMES = (
    "look",
    "pre_grasp",
    "grasp",
    "lift",
    "pre_place",
    "place",
    "release",
    "retreat",
)


@dataclass(frozen=True)
class Grasp:
    """A top-down grasp of one object by the RG2."""

    # Id of the grasped object.
    object_id: str
    # Pose of the gripper's TCP frame G in the object frame O (O at the object's centre).
    X_OG: RigidTransform
    # Finger opening that holds the object (its width across the closing axis), metres.
    closing_width_m: float
    # Finger opening for the approach (wider than the object), metres.
    open_width_m: float
    # Which object axis the fingers close along: "y" (across the width) or "x".
    axis: str
    # Grip force, newtons.
    force_n: float = 20.0
    # Offset of the TCP from the centroid along the object's other horizontal axis, metres.
    offset_m: float = 0.0
    # Whether it is turned 180 deg about the approach axis from its unflipped form.
    flipped: bool = False
    # "box": the fingers either side of the whole object; "rim": a container's wall
    # between them, one finger inside it, one outside (``angle_deg`` says where).
    kind: str = "box"
    # Rim grasps: where on the rim, the angle of the grasp point from the container's x
    # axis in its frame, degrees.
    angle_deg: float = 0.0


@dataclass(frozen=True)
class Keyframe:
    """A named TCP pose of a pick-and-place and the arm configuration that reaches it."""

    # One of KEYFRAME_NAMES.
    name: str
    # Pose of the TCP frame G in the table frame T.
    X_TG: RigidTransform
    # The six UR5e joint angles, radians.
    q: np.ndarray
    # Arm configurations on the TCP's straight line from the previous keyframe to this one
    # (``ik.straight_via``), for a vertical move whose straight line in joint space swings
    # the fingers sideways into a neighbour or a container's wall; empty: that joint line.
    via: tuple[np.ndarray, ...] = ()


@dataclass(frozen=True)
class TrajectorySegment:
    """A timed joint-space move of the arm."""

    # What the move does ("approach", "lift", "transfer", ...).
    name: str
    # Sample times from 0, seconds (N).
    times: np.ndarray
    # Joint positions at those times (N x 6), radians.
    positions: np.ndarray
    # Joint velocities at those times (N x 6), rad/s.
    velocities: np.ndarray
    # Id of the object held in the gripper during the move, or None.
    carrying: str | None = None
    # Whether the path came from RRT-Connect (False: the straight line was free).
    sampled: bool = False
    # How it was timed: "stops" (rest to rest at every waypoint, twin.motion.timing) or
    # "smooth" (part of a blended, jerk-bounded stretch, twin.motion.smooth).
    profile: str = "stops"

    @property
    def duration(self) -> float:
        return float(self.times[-1] - self.times[0]) if len(self.times) else 0.0

    @property
    def start_q(self) -> np.ndarray:
        return self.positions[0]

    @property
    def end_q(self) -> np.ndarray:
        return self.positions[-1]

    def trajectory(self) -> PiecewisePolynomial:
        """The move as a Drake trajectory (cubic Hermite through the samples), 6 rows."""
        if len(self.times) < 2:
            return PiecewisePolynomial(self.positions[0].reshape(-1, 1))
        return PiecewisePolynomial.CubicHermite(
            self.times, self.positions.T.copy(), self.velocities.T.copy()
        )

    def value(self, t: float) -> np.ndarray:
        """Joint positions at time t (clamped to the segment), by linear interpolation."""
        t = min(max(t, float(self.times[0])), float(self.times[-1]))
        return np.array(
            [np.interp(t, self.times, self.positions[:, j]) for j in range(self.positions.shape[1])]
        )


@dataclass(frozen=True)
class GripperCommand:
    """Open or close the RG2."""

    # Finger opening to reach, metres.
    width_m: float
    # Force limit, newtons.
    force_n: float
    # "open" (before the approach), "close" (grasp) or "release".
    name: str


@dataclass(frozen=True)
class MoveCommand:
    """Run one joint-space segment."""

    segment: TrajectorySegment


@dataclass(frozen=True)
class GripCommand:
    """Run one gripper command; `holds` names the object it grasps (None: it lets go)."""

    command: GripperCommand
    object_id: str
    holds: bool


Command = MoveCommand | GripCommand


@dataclass(frozen=True)
class PickPlace:
    """Moving one object: its grasp, keyframes, and the moves and gripper commands in order."""

    # Id of the moved object.
    object_id: str
    # The grasp used.
    grasp: Grasp
    # Keyframes look ... retreat.
    keyframes: tuple[Keyframe, ...]
    # The commands, in the order the executor runs them.
    commands: tuple[Command, ...]
    # Goal pose of the object's frame O in T (what the executor should achieve).
    X_TO_goal: RigidTransform
    # Index of the plan step (instruction clause) this move belongs to.
    step: int = 0

    @property
    def segments(self) -> tuple[TrajectorySegment, ...]:
        return tuple(c.segment for c in self.commands if isinstance(c, MoveCommand))

    @property
    def gripper_commands(self) -> tuple[GripperCommand, ...]:
        return tuple(c.command for c in self.commands if isinstance(c, GripCommand))

    def keyframe(self, name: str) -> Keyframe:
        for k in self.keyframes:
            if k.name == name:
                return k
        raise KeyError(name)


@dataclass(frozen=True)
class MotionPlan:
    """All pick-and-places of a verified plan, ready for an executor."""

    # Arm configuration the plan starts from (radians).
    start_q: np.ndarray
    # The pick-and-places, in order.
    picks: tuple[PickPlace, ...]
    # The verified plan result it carries out.
    plan_result: PlanResult
    # Wall time spent on grasps, IK, paths and timing, seconds.
    planning_s: float = 0.0
    # Smallest distance between the robot (with what it carries) and the scene along every
    # checked trajectory, metres (the grasped object excluded while grasping/placing).
    min_clearance_m: float = float("inf")
    # Per-pick planning figures (IK, path, timing seconds; RRT use), for benchmarks.
    stats: tuple[dict, ...] = field(default_factory=tuple)

    @property
    def duration_s(self) -> float:
        """Total duration of all moves (gripper actions excluded), seconds."""
        return sum(s.duration for p in self.picks for s in p.segments)

    def commands(self) -> Iterator[Command]:
        """Every command of every pick-and-place, in execution order."""
        for p in self.picks:
            yield from p.commands

    @property
    def end_q(self) -> np.ndarray:
        segs = [s for p in self.picks for s in p.segments]
        return segs[-1].end_q if segs else self.start_q
