"""The real UR5e through ur_rtde: connect, mirror the arm into the twin, run motion plans.

The motion planner times the moves between two gripper actions as one smooth
trajectory (``twin.motion.smooth``): those moves are *streamed*, one ``servoJ`` target
every SERVO_DT (the e-Series controller's 500 Hz), interpolated from the planned samples
on a clock slowed by ``speed_fraction`` (speeds scale by it, accelerations by its
square), so the arm follows exactly the timed trajectory the safety gates checked
sample by sample; ``servoStop`` ends each stream at rest. A segment timed the old way
(a rest-to-rest polyline, e.g. ``twin.motion.timing.time_path``) is sent as one ``moveJ``
path (rows q1..q6, speed, acceleration, blend 0): the controller moves exactly along
the checked polyline; speed and acceleration are its planned peaks times
``speed_fraction``.

While a move runs the executor polls the receive interface: a lost connection, a
protective stop or any safety mode other than normal/reduced, a dropped control script,
or a timeout stops the arm (``stopJ``, then ``stopScript``), ends the run with an
ExecutionError and sends nothing further. The controller's RTDE watchdog (``setWatchdog``,
kicked while moving and while the gripper works) stops the program by itself when
inputs stop arriving: that covers a pulled cable, where no stop can be sent, and a dead
process. Every command is written to a JSON-lines log.
"""

from __future__ import annotations

import gc
import json
import math
import socket
import time
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from twin.errors import ExecutionError
from twin.execution.gripper import Gripper, check_gripper_command, wait_until_done
from twin.execution.safety import SafetyLimits, check_speed, check_start

RTDE_PORT = 30004
DASHBOARD_PORT = 29999
# Safety modes (RTDE safety_mode) in which the arm may move: NORMAL, REDUCED.
MOVING_SAFETY_MODES = (1, 2)
SAFETY_MODE_NAMES = {
    1: "normal",
    2: "reduced",
    3: "protective stop",
    4: "recovery",
    5: "safeguard stop",
    6: "system emergency stop",
    7: "robot emergency stop",
    8: "violation",
    9: "fault",
    10: "validate joint id",
    11: "undefined",
    12: "automatic mode safeguard stop",
    13: "system three-position enabling stop",
}
# A move is reached when every joint is within this of the segment's end, radians.
REACHED_TOL_RAD = 0.005
# Default moveJ speed/acceleration (UR's own), used when a segment has no timing.
UR_DEFAULT_SPEED = 1.05
UR_DEFAULT_ACCELERATION = 1.4
# Minimum rate of RTDE inputs the controller's watchdog expects, Hz (kicked at 50 Hz).
WATCHDOG_HZ = 10.0
# A grasp closes this far below the object's modelled width: the RG2 reports a grip only
# when its fingers stop on the object before reaching the target, so a target equal to
# the width would read as a miss; the force limit bounds the squeeze.
GRIP_SQUEEZE_M = 0.010
KICK_PERIOD_S = 0.02
# Streaming: the e-Series servo period, servoJ's lookahead (smoothing, s) and gain.
SERVO_DT = 0.002
SERVO_LOOKAHEAD_S = 0.03
SERVO_GAIN = 300.0
# Deceleration of servoStop at the end of a stream, rad/s^2.
SERVO_STOP_DECELERATION = 3.0


def connection_help(host: str, port: int, detail: str) -> str:
    """The message for a controller that does not answer."""
    return (
        f"no UR controller answers at {host}:{port} ({detail}): check the Ethernet cable, "
        "that the robot's IP is this one (Settings > System > Network on the pendant), that "
        "the robot is in Remote Control mode, and that RTDE (port 30004) is not blocked "
        "(Settings > Security > Services)"
    )


def probe(host: str, port: int, *, timeout_s: float) -> None:
    """Raise ExecutionError unless a TCP connection to host:port opens within timeout_s."""
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            return
    except TimeoutError:
        raise ExecutionError(
            connection_help(host, port, f"no reply within {timeout_s:.1f} s")
        ) from None
    except OSError as e:
        raise ExecutionError(connection_help(host, port, e.strerror or str(e))) from None


def probe_rtde(host: str, *, timeout_s: float) -> None:
    """Raise ExecutionError unless an RTDE server answers a protocol request in time.

    ur_rtde's own connect waits without a timeout (and holds the GIL) when something
    accepts the connection but never answers, so twin asks first: request protocol
    version 2 ('V', uint16 2) and expect a 'V' reply.
    """
    import struct

    try:
        with socket.create_connection((host, RTDE_PORT), timeout=timeout_s) as s:
            s.settimeout(timeout_s)
            s.sendall(struct.pack(">HBH", 5, ord("V"), 2))
            header = s.recv(3)
    except TimeoutError:
        raise ExecutionError(
            connection_help(host, RTDE_PORT, f"no reply within {timeout_s:.1f} s")
        ) from None
    except OSError as e:
        raise ExecutionError(connection_help(host, RTDE_PORT, e.strerror or str(e))) from None
    if len(header) < 3 or header[2] != ord("V"):
        raise ExecutionError(
            connection_help(host, RTDE_PORT, "something answers there, but not RTDE")
        )


class CommandLog:
    """A JSON-lines file with one timestamped line per command sent and event seen."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = self.path.open("a", encoding="utf-8")
        self._t0 = time.monotonic()
        self.entries: list[dict[str, Any]] = []

    def __call__(self, kind: str, **fields: Any) -> None:
        entry = {
            "time": datetime.now(UTC).isoformat(timespec="milliseconds"),
            "t": round(time.monotonic() - self._t0, 4),
            "kind": kind,
            **fields,
        }
        self.entries.append(entry)
        self._file.write(json.dumps(entry, default=_jsonable) + "\n")
        self._file.flush()

    def close(self) -> None:
        self._file.close()


def _jsonable(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    return str(v)


def corner_waypoints(positions: np.ndarray, *, tol: float = 1e-6) -> np.ndarray:
    """The corners of a sampled joint-space polyline (first, last and each turn)."""
    pts = np.asarray(positions, dtype=float)
    keep = [pts[0]]
    for i in range(1, len(pts) - 1):
        a, b, c = keep[-1], pts[i], pts[i + 1]
        ab, bc = b - a, c - b
        if np.linalg.norm(ab) < tol:
            continue
        # b is a corner when c is off the line a-b, or the path turns back.
        u = ab / np.linalg.norm(ab)
        off = bc - np.dot(bc, u) * u
        if np.linalg.norm(off) > tol or np.dot(bc, u) < -tol:
            keep.append(b)
    if len(pts) > 1 and np.linalg.norm(pts[-1] - keep[-1]) > tol:
        keep.append(pts[-1])
    return np.array(keep)


def segment_speed(segment, speed_fraction: float) -> tuple[float, float]:
    """moveJ speed (rad/s) and acceleration (rad/s^2) of the leading axis for a segment."""
    v = np.asarray(segment.velocities, dtype=float)
    t = np.asarray(segment.times, dtype=float)
    v_peak = float(np.max(np.abs(v))) if v.size else 0.0
    if len(t) > 1:
        dv = np.abs(np.diff(v, axis=0)) / np.maximum(np.diff(t), 1e-9)[:, None]
        a_peak = float(np.max(dv))
    else:
        a_peak = 0.0
    v_peak = v_peak if v_peak > 1e-6 else UR_DEFAULT_SPEED
    a_peak = a_peak if a_peak > 1e-6 else UR_DEFAULT_ACCELERATION
    return speed_fraction * v_peak, speed_fraction * a_peak


def movej_path(segment, speed_fraction: float, *, blend_m: float = 0.0) -> list[list[float]]:
    """The rows of ``moveJ(path)`` for a segment: q1..q6, speed, acceleration, blend."""
    corners = corner_waypoints(segment.positions)
    speed, accel = segment_speed(segment, speed_fraction)
    rows = []
    for i, q in enumerate(corners):
        blend = blend_m if 0 < i < len(corners) - 1 else 0.0
        rows.append([*map(float, q), speed, accel, blend])
    return rows


def streamed(segment) -> bool:
    """Whether a segment is streamed (servoJ): it was timed as part of a smooth stretch.
    A segment timed to stop at each waypoint is sent as one moveJ path instead."""
    return getattr(segment, "profile", "stops") == "smooth" and len(segment.times) > 1


def stream_groups(commands) -> list[list]:
    """The plan's commands grouped: a list of consecutive streamed segments (one stream,
    from rest to rest), or a single other command."""
    # Imported here for start-up time: it loads pydrake, shapely.
    from twin.motion.types import MoveCommand

    groups: list[list] = []
    for cmd in commands:
        if isinstance(cmd, MoveCommand) and streamed(cmd.segment):
            last = groups[-1] if groups else None
            if (
                last
                and isinstance(last[0], MoveCommand)
                and streamed(last[-1].segment)
                and np.max(np.abs(last[-1].segment.velocities[-1])) > 1e-9
            ):  # the previous segment hands over moving: the same stream
                last.append(cmd)
                continue
        groups.append([cmd])
    return groups


class StreamTrajectory:
    """The samples of consecutive segments on one clock, slowed by ``speed_fraction``;
    ``q(t)`` interpolates positions with velocities (cubic Hermite) at wall time t."""

    def __init__(self, segments, speed_fraction: float) -> None:
        times, qs, vs, t0 = [], [], [], 0.0
        for i, seg in enumerate(segments):
            k = 0 if i == 0 else 1  # each segment starts where the previous one ended
            times.append(np.asarray(seg.times[k:], float) + t0)
            qs.append(np.asarray(seg.positions[k:], float))
            vs.append(np.asarray(seg.velocities[k:], float))
            t0 += seg.duration
        f = float(speed_fraction)
        self.times = np.concatenate(times) / f
        self.q = np.concatenate(qs)
        self.v = np.concatenate(vs) * f
        self.duration = float(self.times[-1])

    def sample(self, t: float) -> np.ndarray:
        if t <= 0:
            return self.q[0].copy()
        if t >= self.duration:
            return self.q[-1].copy()
        i = int(np.searchsorted(self.times, t)) - 1
        i = min(max(i, 0), len(self.times) - 2)
        h = self.times[i + 1] - self.times[i]
        x = (t - self.times[i]) / h
        h00, h10 = 2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x
        h01, h11 = -2 * x**3 + 3 * x**2, x**3 - x**2
        return h00 * self.q[i] + h10 * h * self.v[i] + h01 * self.q[i + 1] + h11 * h * self.v[i + 1]

    def samples(self, dt: float) -> np.ndarray:
        """The targets streamed every dt (the last one is the end)."""
        n = max(1, math.ceil(self.duration / dt))
        return np.array([self.sample(min(k * dt, self.duration)) for k in range(n + 1)])


class URExecutor:
    """Runs MotionPlans on a UR5e with ur_rtde, mirroring the arm into the twin.

    Args:
        robot_ip: The controller's address.
        gripper: The gripper to drive (``RG2Gripper``, or ``NoOpGripper`` for arm-only runs).
        speed_fraction: Fraction of the planned speed and acceleration sent (default 25%).
        mirror: Called with the arm's actual joint positions while it moves, at most
            ``mirror_hz`` times a second (e.g. updates the plant context and Meshcat).
        log: Called as ``log(kind, **fields)`` for every command and event
            (a :class:`CommandLog`).
        limits: Safety thresholds (start tolerance, joint limits, ...).
        receive_factory: Makes the receive interface from the address (tests pass one
            bound to the RTDE emulator); default ``rtde_receive.RTDEReceiveInterface``.
        control_factory: Makes the control interface; default
            ``rtde_control.RTDEControlInterface``.
        connect_timeout_s: How long to wait for the controller to answer.
        gripper_timeout_s: How long a gripper move may stay busy.
    """

    def __init__(
        self,
        robot_ip: str,
        *,
        gripper: Gripper,
        speed_fraction: float = 0.25,
        mirror: Callable[[np.ndarray], None] | None = None,
        log: Callable[..., None] | None = None,
        limits: SafetyLimits | None = None,
        receive_factory: Callable[[str], Any] | None = None,
        control_factory: Callable[[str], Any] | None = None,
        connect_timeout_s: float = 2.5,
        gripper_timeout_s: float = 5.0,
        mirror_hz: float = 30.0,
        poll_s: float = 0.004,
    ) -> None:
        self.robot_ip = robot_ip
        self.gripper = gripper
        self.limits = limits or SafetyLimits()
        check_speed(speed_fraction, self.limits)
        self.speed_fraction = speed_fraction
        self.mirror = mirror
        self.log = log or (lambda *a, **k: None)
        self._receive_factory = receive_factory
        self._control_factory = control_factory
        self.connect_timeout_s = connect_timeout_s
        self.gripper_timeout_s = gripper_timeout_s
        self.mirror_period = 1.0 / mirror_hz
        self.poll_s = poll_s
        self.receive: Any = None
        self.control: Any = None
        self._last_mirror = -math.inf
        self._last_kick = -math.inf
        self._halted = False

    # -- connections -------------------------------------------------------------------

    def connect(self) -> None:
        """Open the receive interface (read-only: enough for a dry run)."""
        if self.receive is not None:
            return
        probe_rtde(self.robot_ip, timeout_s=self.connect_timeout_s)
        factory = self._receive_factory
        if factory is None:
            import rtde_receive

            factory = rtde_receive.RTDEReceiveInterface
        try:
            self.receive = factory(self.robot_ip)
        except RuntimeError as e:
            raise ExecutionError(connection_help(self.robot_ip, RTDE_PORT, str(e))) from None
        self.log("connect", interface="receive", host=self.robot_ip, port=RTDE_PORT)
        self._check_health(where="after connecting")

    def connect_control(self) -> None:
        """Open the control interface (uploads ur_rtde's control script): needed to move."""
        self.connect()
        if self.control is not None:
            return
        factory = self._control_factory
        if factory is None:
            import rtde_control

            probe(self.robot_ip, DASHBOARD_PORT, timeout_s=self.connect_timeout_s)
            factory = rtde_control.RTDEControlInterface
        try:
            self.control = factory(self.robot_ip)
        except RuntimeError as e:
            raise ExecutionError(
                f"the UR controller at {self.robot_ip} refused the control connection ({e}): "
                "put the robot in Remote Control mode on the pendant, release the brakes, and "
                "make sure no other program (or ur_rtde client) holds control"
            ) from None
        self.log("connect", interface="control", host=self.robot_ip)
        self._arm_watchdog()

    def _arm_watchdog(self) -> None:
        # The controller stops the program (and the arm) when inputs stop arriving for
        # 1 / WATCHDOG_HZ s: what protects the cell when this process or the cable dies.
        # ur_rtde re-uploads its script for every moveJ path (a new program, without the
        # old one's watchdog), so this runs again after each path is sent.
        self.log("setWatchdog", min_frequency=WATCHDOG_HZ)
        try:
            self.control.setWatchdog(WATCHDOG_HZ)
        except RuntimeError as e:
            raise ExecutionError(
                f"the UR controller at {self.robot_ip} did not accept the RTDE watchdog ({e})"
            ) from None
        self._last_kick = time.monotonic()

    def close(self) -> None:
        """Disconnect both interfaces (no motion command is sent)."""
        for name in ("control", "receive"):
            if getattr(self, name) is not None:
                try:
                    getattr(self, name).disconnect()
                except RuntimeError:
                    pass
                setattr(self, name, None)
        # ur_rtde's interfaces abort the process when their destructor runs on a thread
        # other than the one that made them (e.g. a garbage collection started by some
        # other thread): no frame may keep one alive, and leftovers go now, here.
        gc.collect()

    # -- state -------------------------------------------------------------------------

    def actual_q(self) -> np.ndarray:
        """The arm's actual joint positions (fault when the link or safety state is bad)."""
        self._check_health(where="reading the arm")
        q = np.asarray(self.receive.getActualQ(), dtype=float)
        if q.shape != (6,):
            raise ExecutionError(
                f"the controller at {self.robot_ip} sent no joint state yet; check that "
                "the robot is powered on"
            )
        return q

    def _check_health(self, *, where: str) -> None:
        if self.receive is None or not self.receive.isConnected():
            raise ExecutionError(
                f"lost the RTDE connection to {self.robot_ip} {where}: check the cable and "
                "the controller (its watchdog stops the arm when twin's inputs stop)"
            )
        if self.receive.isProtectiveStopped():
            raise ExecutionError(
                f"the arm is in a protective stop {where}: check for a collision, unlock it "
                "on the pendant and move it back to the look pose before running again"
            )
        mode = int(self.receive.getSafetyMode())
        if mode not in MOVING_SAFETY_MODES:
            raise ExecutionError(
                f"the arm's safety mode is {SAFETY_MODE_NAMES.get(mode, mode)} {where}: "
                "clear it on the pendant before running again"
            )
        if self.control is not None and not self.control.isConnected():
            raise ExecutionError(
                f"lost the control connection to {self.robot_ip} {where}; the controller's "
                "watchdog stops the arm"
            )

    def _kick(self) -> None:
        now = time.monotonic()
        if self.control is not None and now - self._last_kick >= KICK_PERIOD_S:
            self._last_kick = now
            try:
                self.control.kickWatchdog()
            except RuntimeError as e:
                raise ExecutionError(
                    f"lost the control connection to {self.robot_ip} ({e}); the controller's "
                    "watchdog stops the arm"
                ) from None

    def _mirror(self, q: np.ndarray, *, force: bool = False) -> None:
        now = time.monotonic()
        if self.mirror is not None and (force or now - self._last_mirror >= self.mirror_period):
            self._last_mirror = now
            self.mirror(q)

    # -- execution ---------------------------------------------------------------------

    def check_start(self, start_q: np.ndarray) -> np.ndarray:
        """Raise ExecutionError unless the arm is at ``start_q``; returns the actual q."""
        q = self.actual_q()
        check_start(q, start_q, tolerance_rad=self.limits.start_tolerance_rad)
        return q

    def execute(self, motion_plan, *, scene):
        """Run a MotionPlan; returns an ExecutionResult or raises ExecutionError on a fault.

        On a fault the arm is stopped and nothing further is sent.
        """
        # Imported here for start-up time: it loads pydrake, shapely, yaml.
        from twin.execution.base import ExecutionResult, LogEntry
        from twin.motion.types import GripCommand, MoveCommand

        t_wall = time.monotonic()
        events: list[LogEntry] = []

        def event(text: str) -> None:
            events.append(LogEntry(time.monotonic() - t_wall, text))

        self.connect_control()
        q = self.check_start(motion_plan.start_q)
        self._mirror(q, force=True)
        moved_s = 0.0
        try:
            for group in stream_groups(motion_plan.commands()):
                cmd = group[0]
                if isinstance(cmd, MoveCommand) and streamed(cmd.segment):
                    moved_s += self._stream([c.segment for c in group])
                    for c in group:
                        event(f"move {c.segment.name}")
                elif isinstance(cmd, MoveCommand):
                    moved_s += self._run_segment(cmd.segment)
                    event(f"move {cmd.segment.name}")
                elif isinstance(cmd, GripCommand):
                    self._run_grip(cmd)
                    event(f"gripper {cmd.command.name} {cmd.command.width_m:.3f} m")
                else:
                    raise ExecutionError(f"unknown motion command {type(cmd).__name__}")
        except ExecutionError as e:
            self.halt(reason=str(e))
            raise
        except KeyboardInterrupt:
            self.halt(reason="interrupted")
            raise
        self.log("done", moved_s=round(moved_s, 3))
        final = motion_plan.plan_result.final_state or scene
        return ExecutionResult(
            final=final,
            collision_free=True,
            min_clearance_m=motion_plan.min_clearance_m,
            planning_s=motion_plan.planning_s,
            simulated_s=moved_s,
            wall_s=time.monotonic() - t_wall,
            log=tuple(events),
            completed=True,
        )

    def _run_segment(self, segment) -> float:
        rows = movej_path(segment, self.speed_fraction)
        end = np.array(rows[-1][:6])
        self.log("moveJ", segment=segment.name, path=rows, asynchronous=True)
        t0 = time.monotonic()
        try:
            ok = self.control.moveJ(rows, True)
        except RuntimeError as e:
            raise ExecutionError(
                f"the controller at {self.robot_ip} did not take the '{segment.name}' move ({e})"
            ) from None
        if ok is False:
            raise ExecutionError(
                f"the controller at {self.robot_ip} rejected the '{segment.name}' move; "
                "check the pendant's log"
            )
        self._arm_watchdog()
        expected = sum(
            _leg_time(a[:6], b[:6], b[6], b[7]) for a, b in zip(rows[:-1], rows[1:], strict=True)
        )
        timeout = 2.0 * expected + 3.0
        where = f"during the '{segment.name}' move"
        while True:
            self._check_health(where=where)
            self._kick()
            q = np.asarray(self.receive.getActualQ(), dtype=float)
            self._mirror(q)
            reached = bool(np.all(np.abs(q - end) <= REACHED_TOL_RAD))
            if reached and self.control.getAsyncOperationProgress() < 0:
                self._mirror(q, force=True)
                return time.monotonic() - t0
            if time.monotonic() - t0 > timeout:
                raise ExecutionError(
                    f"the '{segment.name}' move did not finish within {timeout:.1f} s "
                    f"(expected {expected:.1f} s at {self.speed_fraction:.0%} speed); the arm was "
                    "stopped: check the pendant for a stop or a speed slider below 100%"
                )
            time.sleep(self.poll_s)

    def _stream(self, segments) -> float:
        """Stream consecutive segments as servoJ targets at SERVO_DT, then servoStop."""
        traj = StreamTrajectory(segments, self.speed_fraction)
        names = [s.name for s in segments]
        label = "', '".join(names)
        self.log(
            "servoJ_stream",
            segments=names,
            duration_s=round(traj.duration, 4),
            dt=SERVO_DT,
            lookahead_time=SERVO_LOOKAHEAD_S,
            gain=SERVO_GAIN,
            start=traj.q[0],
            end=traj.q[-1],
        )
        where = f"during the '{label}' move"
        t0 = time.monotonic()
        k = 0
        while True:
            self._check_health(where=where)
            self._kick()
            t = time.monotonic() - t0
            target = traj.sample(t)
            try:
                self.control.servoJ(
                    list(map(float, target)), 0.0, 0.0, SERVO_DT, SERVO_LOOKAHEAD_S, SERVO_GAIN
                )
            except RuntimeError as e:
                raise ExecutionError(
                    f"the controller at {self.robot_ip} did not take the '{label}' move ({e})"
                ) from None
            self._mirror(np.asarray(self.receive.getActualQ(), dtype=float))
            if t >= traj.duration:
                break
            k += 1
            # The next tick on the stream's own clock (a late tick sends the later target).
            time.sleep(max(0.0, t0 + k * SERVO_DT - time.monotonic()))
        self.log("servoStop", a=SERVO_STOP_DECELERATION)
        try:
            self.control.servoStop(SERVO_STOP_DECELERATION)
        except RuntimeError as e:
            raise ExecutionError(
                f"the controller at {self.robot_ip} did not stop the '{label}' stream ({e})"
            ) from None
        end = traj.q[-1]
        timeout = 2.0
        t_end = time.monotonic()
        while True:
            self._check_health(where=where)
            self._kick()
            q = np.asarray(self.receive.getActualQ(), dtype=float)
            self._mirror(q)
            if bool(np.all(np.abs(q - end) <= REACHED_TOL_RAD)):
                self._mirror(q, force=True)
                return time.monotonic() - t0
            if time.monotonic() - t_end > timeout:
                raise ExecutionError(
                    f"the arm did not reach the end of the '{label}' move within {timeout:.1f} s "
                    "of the last servoJ target; the arm was stopped: check the pendant"
                )
            time.sleep(self.poll_s)

    def _run_grip(self, cmd) -> None:
        g = cmd.command
        check_gripper_command(g.width_m, g.force_n)
        target = max(0.0, g.width_m - GRIP_SQUEEZE_M) if cmd.holds else g.width_m
        self._check_health(where=f"before the gripper {g.name}")
        self.log(
            "gripper",
            name=g.name,
            width_m=target,
            object_width_m=g.width_m if cmd.holds else None,
            force_n=g.force_n,
            object=cmd.object_id,
        )
        self.gripper.move(target, g.force_n)
        where = f"during the gripper {g.name}"

        def on_poll() -> None:
            self._check_health(where=where)
            self._kick()

        state = wait_until_done(self.gripper, timeout_s=self.gripper_timeout_s, on_poll=on_poll)
        self.log("gripper_done", width_m=state.width_m, grip_detected=state.grip_detected)
        if cmd.holds and getattr(self.gripper, "senses_grip", True) and not state.grip_detected:
            raise ExecutionError(
                f"the gripper closed to {state.width_m * 1000:.1f} mm without gripping "
                f"'{cmd.object_id}': the object is not where the twin has it; re-perceive the scene"
            )

    def halt(self, *, reason: str) -> None:
        """Stop the arm and the control script, and the gripper; best effort, logged."""
        if self._halted:
            return
        self._halted = True
        self.log("fault", reason=reason)
        link_up = (
            self.control is not None
            and self.control.isConnected()
            and self.receive is not None
            and self.receive.isConnected()
        )
        if self.control is not None and not link_up:
            # ur_rtde's stopJ blocks forever without a controller to answer; with the
            # link down the controller's watchdog stops the program instead.
            self.log("stop_not_sent", reason="link down: the controller's watchdog stops the arm")
        elif self.control is not None:
            for name, call in (
                ("stopJ", lambda: self.control.stopJ(2.0)),
                ("stopScript", self.control.stopScript),
            ):
                self.log(name)
                try:
                    call()
                except RuntimeError as e:
                    self.log("send_failed", command=name, error=str(e))
        try:
            self.gripper.stop()
        except ExecutionError as e:
            self.log("send_failed", command="gripper stop", error=str(e))


def _leg_time(qa, qb, v: float, a: float) -> float:
    """Time of a trapezoidal move of the leading axis over qa -> qb."""
    d = float(np.max(np.abs(np.asarray(qb) - np.asarray(qa))))
    if d <= 0:
        return 0.0
    if d <= v * v / a:
        return 2.0 * math.sqrt(d / a)
    return d / v + v / a
