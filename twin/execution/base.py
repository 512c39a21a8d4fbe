"""What every cell (the Drake simulation, the real UR5e) takes and returns: the ``Arm`` that
runs motion plans, the ``Camera`` that looks, and their values."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from twin.motion.types import MotionPlan
from twin.scene import Scene


@dataclass(frozen=True)
class LogEntry:
    """One timestamped event of an execution."""

    # Seconds since the execution started (simulated time in the sim, wall time on the robot).
    t: float
    # What happened ("move approach", "gripper close 0.070 m", "contact arm-table", ...).
    event: str

    def to_json(self) -> dict[str, Any]:
        return {"t": round(self.t, 3), "event": self.event}


@dataclass(frozen=True)
class Slip:
    """A held object that moved in the grip by more than the executor's tolerance."""

    object_id: str
    # When it first went past the tolerance, seconds since the execution started.
    t: float
    # The worst drift of its pose in the TCP frame over the hold, metres, and turn, degrees.
    drift_m: float
    turn_deg: float

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.object_id,
            "t": round(self.t, 3),
            "drift_m": round(self.drift_m, 4),
            "turn_deg": round(self.turn_deg, 1),
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Slip:
        return cls(str(d["id"]), float(d["t"]), float(d["drift_m"]), float(d["turn_deg"]))

    def sentence(self) -> str:
        """The log's and the bench's words for it."""
        return (
            f"{self.object_id} slipped in the grip ({self.drift_m * 1000:.0f} mm, "
            f"{self.turn_deg:.0f} deg)"
        )

    def describe(self) -> str:
        return (
            f"the grasp of {self.object_id} slipped ({self.drift_m * 1000:.0f} mm, "
            f"{self.turn_deg:.0f} deg in the fingers)"
        )


@dataclass(frozen=True)
class ExecutionResult:
    """The outcome of running a MotionPlan."""

    # The scene read back after execution (from the simulated plant, or re-perceived).
    final: Scene
    # Whether nothing but the grasped object touched the arm or gripper.
    collision_free: bool
    # Least distance seen between the robot (and what it carried) and the scene, metres.
    min_clearance_m: float
    # Motion planning wall time, seconds.
    planning_s: float
    # Duration of the executed motion (simulated or real), seconds.
    simulated_s: float
    # Wall time of the execution, seconds.
    wall_s: float
    # Timestamped commands and events.
    log: tuple[LogEntry, ...] = ()
    # Whether every command ran (False: stopped on a fault, see the log).
    completed: bool = True
    # Contacts of the robot with something other than the grasped object, in words.
    contacts: tuple[str, ...] = field(default_factory=tuple)
    # Held objects that slipped in the grip (the simulation watches; empty on the robot).
    slips: tuple[Slip, ...] = ()

    def to_json(self) -> dict[str, Any]:
        """The `executed` section of `twin run --json`."""
        return {
            "state": self.final.to_state(),
            "collision_free": self.collision_free,
            "min_clearance_m": round(self.min_clearance_m, 4),
            "planning_s": round(self.planning_s, 3),
            "simulated_s": round(self.simulated_s, 3),
            "wall_s": round(self.wall_s, 3),
            "completed": self.completed,
            "contacts": list(self.contacts),
            "slips": [s.to_json() for s in self.slips],
            "log": [e.to_json() for e in self.log],
        }


@dataclass(frozen=True, eq=False)
class Capture:
    """One colour + depth capture of the table, with the camera's pose."""

    # HxWx3 uint8 RGB (None: depth only).
    rgb: np.ndarray | None
    # HxW float metres along the optical axis (0 = no reading), aligned to rgb.
    depth: np.ndarray
    # The colour stream's intrinsics (twin.perception.camera.Intrinsics).
    intrinsics: Any
    # Camera pose in T, 4x4.
    X_TC: np.ndarray
    # HxW bool pixels showing the robot itself (left out), or None.
    ignore: np.ndarray | None = None


class Camera(Protocol):
    """Captures the table from the arm's current pose (the look pose in the loop)."""

    def capture(self) -> Capture: ...


class Arm(Protocol):
    """Runs motion plans on a cell and says where the arm is."""

    def q(self) -> np.ndarray: ...

    def execute(
        self, motion_plan: MotionPlan, *, scene: Scene, replanned: bool = False
    ) -> ExecutionResult: ...
