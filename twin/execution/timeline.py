"""A MotionPlan laid on one clock: the arm's and fingers' trajectories and the hold windows.

The simulated executor feeds these to the plant's desired-state inputs. A close that
holds an object drives the fingers to the object's width, then ``squeeze_m`` narrower:
the finger actuators' effort limit (the RG2's force) is what then presses on the object,
and friction holds it. A release first takes the fingers back to the object's width (the
force goes), then opens them. A slipping grasp (a disturbance) opens the fingers during
the lift.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from twin.motion.types import MotionPlan, MoveCommand

# Finger speed of the RG2 (about 0.1 m/s), plus a settle time after each gripper move.
FINGER_SPEED = 0.10
GRIPPER_SETTLE_S = 0.15
# Time left for the scene to come to rest after the last command, seconds.
FINAL_SETTLE_S = 0.4
# A slipping grasp lets go this far into the lift (fraction of its duration): the object
# drops back a few centimetres, near where it was taken (from the transfer height a
# round vegetable would roll off the table). The fingers open to the approach width.
SLIP_MOVE = "lift"
SLIP_FRACTION = 0.4
# A squeeze starts or ends over this long, seconds.
SQUEEZE_RAMP_S = 0.02


@dataclass(frozen=True)
class Window:
    """An interval of simulated time concerning one object."""

    object_id: str
    start: float
    end: float


@dataclass(frozen=True)
class Timeline:
    """Every command of a plan on one clock (simulated seconds from 0)."""

    arm_times: np.ndarray
    arm_q: np.ndarray
    arm_v: np.ndarray
    grip_times: np.ndarray
    grip_width: np.ndarray
    # When the fingers hold the object (from the close's end to the release).
    holds: tuple[Window, ...]
    # When the open fingers straddle an object (descend + close, release + retreat).
    touches: tuple[Window, ...]
    events: tuple[tuple[float, str], ...]
    end: float

    def grasp_phase(self, t: float, *, margin: float) -> str | None:
        """The object the open fingers straddle at t (touching it is the grasp itself)."""
        for w in self.touches:
            if w.start <= t <= w.end + margin:
                return w.object_id
        return None


class _Clock:
    """Accumulates samples while the commands are walked in order."""

    def __init__(self, q: np.ndarray, width: float) -> None:
        self.t = 0.0
        self.q = q
        self.width = width
        # The fingers' commanded opening now (narrower than ``width`` while squeezing).
        self.target = width
        self.arm = [(0.0, q, np.zeros(6))]
        self.grip = [(0.0, width)]

    def move(self, seg) -> None:
        for ti, qi, vi in zip(seg.times[1:], seg.positions[1:], seg.velocities[1:], strict=True):
            self.arm.append((self.t + float(ti), qi, vi))
        self.t += seg.duration
        self.q = seg.end_q

    def grip_to(self, width: float, squeeze: float = 0.0) -> float:
        """Move the fingers to width (the arm stands still), then squeeze narrower; returns
        the command's duration."""
        dur = abs(width - self.width) / FINGER_SPEED + GRIPPER_SETTLE_S
        self.grip.append((self.t, self.target))
        if self.target != self.width:
            # The squeeze ends first: the fingers go back to where the object holds them.
            self.grip.append((self.t + SQUEEZE_RAMP_S, self.width))
        reached = self.t + dur - GRIPPER_SETTLE_S
        self.grip.append((max(reached, self.grip[-1][0] + SQUEEZE_RAMP_S), width))
        self.width = width
        self.target = width
        if squeeze > 0:
            self.target = max(0.0, width - squeeze)
            self.grip.append((self.grip[-1][0] + SQUEEZE_RAMP_S, self.target))
        self.t += dur
        self.arm.append((self.t, self.q, np.zeros(6)))
        return dur

    def let_go(self, t: float, width: float) -> None:
        """Open the fingers to width at t, within a move (a slipping grasp)."""
        self.grip.append((t, self.target))
        self.grip.append((t + width / FINGER_SPEED / 4, width))
        self.width = width
        self.target = width

    def arrays(self, end: float):
        self.arm.append((end, self.q, np.zeros(6)))
        self.grip.append((end, self.width))
        at = np.array([a[0] for a in self.arm])
        keep = np.concatenate([[True], np.diff(at) > 1e-9])
        gt = np.array([g[0] for g in self.grip])
        gkeep = np.concatenate([[True], np.diff(gt) > 1e-9])
        return (
            at[keep],
            np.array([a[1] for a in self.arm])[keep],
            np.array([a[2] for a in self.arm])[keep],
            gt[gkeep],
            np.array([g[1] for g in self.grip])[gkeep],
        )


def build_timeline(
    plan: MotionPlan, *, initial_width: float, slip: str | None = None, squeeze_m: float = 0.0
) -> Timeline:
    """Lay every command of the plan on one clock.

    Args:
        plan: The motion plan.
        initial_width: The finger opening at t = 0, metres.
        slip: Id of an object whose grasp slips: the fingers open during the lift.
        squeeze_m: How much narrower than the object the fingers are driven while they
            hold it (their actuators' effort limit sets the force).
    """
    clock = _Clock(np.asarray(plan.start_q, float), initial_width)
    holds: list[Window] = []
    events: list[tuple[float, str]] = []
    touches: list[Window] = []
    held: tuple[str, float] | None = None
    slip_at: float | None = None
    touch_start: float | None = None
    current: str | None = None
    open_width = initial_width
    for cmd in plan.commands():
        if isinstance(cmd, MoveCommand):
            seg = cmd.segment
            if seg.name == "descend":
                touch_start = clock.t
            slips_now = held is not None and held[0] == slip and seg.name == SLIP_MOVE
            if slips_now and slip_at is None:
                slip_at = clock.t + SLIP_FRACTION * seg.duration
                events.append((slip_at, f"grasp of {slip} slips"))
            else:
                slips_now = False
            events.append((clock.t, f"move {seg.name} ({seg.duration:.2f} s)"))
            clock.move(seg)
            if slips_now:
                clock.let_go(slip_at, open_width)
            if seg.name == "retreat" and touch_start is not None and current is not None:
                touches.append(Window(current, touch_start, clock.t))
                touch_start = None
            continue
        c = cmd.command
        current = cmd.object_id
        events.append(
            (clock.t, f"gripper {c.name} to {c.width_m * 1000:.0f} mm ({c.force_n:.0f} N)")
        )
        t0 = clock.t
        if not cmd.holds and held is None:
            open_width = c.width_m
        dur = clock.grip_to(c.width_m, squeeze_m if cmd.holds else 0.0)
        if cmd.holds:
            held = (cmd.object_id, t0 + dur)
            if touch_start is not None:
                touches.append(Window(cmd.object_id, touch_start, t0 + dur))
            touch_start = None
        elif held is not None:
            # A slipping grasp's window still runs to the release: the simulation watches
            # the object leave the opened fingers as it would a grip that fails.
            holds.append(Window(held[0], held[1], t0))
            held, slip_at = None, None
            touch_start = t0
    if held is not None:
        holds.append(Window(held[0], held[1], math.inf))
    end = clock.t + FINAL_SETTLE_S
    arm_t, arm_q, arm_v, grip_t, grip_w = clock.arrays(end)
    return Timeline(
        arm_times=arm_t,
        arm_q=arm_q,
        arm_v=arm_v,
        grip_times=grip_t,
        grip_width=grip_w,
        holds=tuple(holds),
        touches=tuple(touches),
        events=tuple(events),
        end=end,
    )
