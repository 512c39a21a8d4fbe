"""The gripper interface that the real executor drives, and a gripper that does nothing.

Widths are the opening between the fingertips in metres; forces in newtons.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from twin.cell import cell_config
from twin.errors import ExecutionError


@runtime_checkable
class Gripper(Protocol):
    """A parallel gripper: start a move, then poll until it is no longer busy."""

    def move(self, width_m: float, force_n: float) -> None:
        """Start moving the fingers to ``width_m`` with at most ``force_n``; returns at once."""
        ...

    def width(self) -> float:
        """The fingers' current opening, metres."""
        ...

    def busy(self) -> bool:
        """Whether a motion is still going on."""
        ...

    def grip_detected(self) -> bool:
        """Whether the fingers stopped on an object (force reached before the width)."""
        ...

    def stop(self) -> None:
        """Stop any motion now."""
        ...


@dataclass(frozen=True)
class GripperState:
    """What the gripper reported when a move finished."""

    # Opening, metres.
    width_m: float
    # Whether an object is held.
    grip_detected: bool
    # Seconds the move took.
    duration_s: float


def check_gripper_command(width_m: float, force_n: float) -> None:
    """Raise ExecutionError when a command is outside the RG2's stroke or force range."""
    stroke = cell_config().gripper.max_opening_m
    if not 0.0 <= width_m <= stroke + 1e-9:
        raise ExecutionError(
            f"gripper width {width_m * 1000:.1f} mm is outside the RG2 stroke "
            f"0-{stroke * 1000:.0f} mm; the motion plan is wrong, re-plan"
        )
    low, high = cell_config().gripper.min_force_n, cell_config().gripper.max_force_n
    if not low - 1e-9 <= force_n <= high + 1e-9:
        raise ExecutionError(
            f"gripper force {force_n:.1f} N is outside the RG2 range {low:.0f}-{high:.0f} N"
        )


def wait_until_done(
    gripper: Gripper,
    *,
    timeout_s: float,
    poll_s: float = 0.02,
    started_s: float = 0.3,
    on_poll: Callable[[], None] | None = None,
) -> GripperState:
    """Poll ``gripper`` until it is no longer busy; raise ExecutionError after ``timeout_s``.

    A gripper may take a moment to raise its busy bit after a command, so the wait does
    not accept "not busy" as "done" within ``started_s`` unless the width has settled.
    ``on_poll`` runs at every poll (the arm's health check and watchdog kick); what it
    raises ends the wait.
    """
    t0 = time.monotonic()
    last_width = gripper.width()
    while True:
        elapsed = time.monotonic() - t0
        if elapsed > timeout_s:
            gripper.stop()
            raise ExecutionError(
                f"the gripper still reports busy after {timeout_s:.1f} s "
                f"(width {gripper.width() * 1000:.1f} mm); it is stopped. Check for an object "
                "or cable jamming the fingers and the Compute Box's status LED"
            )
        if on_poll is not None:
            on_poll()
        busy = gripper.busy()
        width = gripper.width()
        if not busy and (elapsed >= started_s or abs(width - last_width) < 1e-4):
            return GripperState(width, gripper.grip_detected(), elapsed)
        last_width = width
        time.sleep(poll_s)


class NoOpGripper:
    """A gripper for dry runs: records commands and reports them as done at once."""

    # It cannot tell whether it holds anything, so executors skip the grip check.
    senses_grip = False

    def __init__(self, width_m: float | None = None) -> None:
        self._width = cell_config().gripper.max_opening_m if width_m is None else width_m
        self.commands: list[tuple[float, float]] = []

    def move(self, width_m: float, force_n: float) -> None:
        check_gripper_command(width_m, force_n)
        self.commands.append((width_m, force_n))
        self._width = width_m

    def width(self) -> float:
        return self._width

    def busy(self) -> bool:
        return False

    def grip_detected(self) -> bool:
        return False

    def stop(self) -> None:
        pass
