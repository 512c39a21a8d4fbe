"""The safety-gated run of a verified motion plan on the real cell (``twin run --real``).

Dry run is the default: connect read-only, read the arm's state, check the exact paths
that would be sent, show the plan in Meshcat, move nothing. ``RealOptions.execute`` adds a
confirmation (asked through the caller's ``confirm``; ``yes`` skips it, no ``confirm``
refuses), then runs the plan at ``speed`` (default 25%) with the twin mirroring the arm.
These functions take typed options and report through a callback: they neither print nor
read a terminal (the command does).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from twin.errors import ConfigError, ExecutionError
from twin.execution.base import ExecutionResult
from twin.execution.closed_loop import run_closed_loop
from twin.execution.gripper import NoOpGripper
from twin.execution.hand_eye import load_hand_eye
from twin.execution.loop_view import meshcat_drawer
from twin.execution.rg2 import RG2Gripper
from twin.execution.safety import (
    CHECK_STEP_RAD,
    SafetyLimits,
    SafetyReport,
    TrajectoryChecker,
    check_start,
)
from twin.execution.ur import (
    SERVO_DT,
    CommandLog,
    StreamTrajectory,
    URExecutor,
    movej_path,
    probe,
    probe_rtde,
    streamed,
)
from twin.motion.dynamics import check_plan
from twin.motion.timing import time_path
from twin.motion.types import MotionPlan, MoveCommand, PickPlace
from twin.result import PlanResult
from twin.station import build_station
from twin.viz import publish, start_meshcat

# Where command logs go unless RealOptions.log names a file.
DEFAULT_LOG_DIR = Path("runs")

# Progress lines go to a Report; a Confirm gets the question and says whether to go on.
Report = Callable[[str], None]
Confirm = Callable[[str], bool]

__all__ = [
    "RealOptions",
    "RealRun",
    "at_look_pose",
    "load_hand_eye",
    "look_move",
    "preflight",
    "read_arm_q",
    "run_real",
]


@dataclass(frozen=True)
class RealOptions:
    """How to reach the real cell and what to do there.

    Raises:
        ConfigError: no robot address, or a speed outside (0, 1].
    """

    # The UR controller's address.
    robot_ip: str
    # The OnRobot Compute Box (Modbus TCP), HOST[:PORT]; needed to execute a pick.
    gripper_ip: str | None = None
    # Really move (False: a dry run that connects read-only and sends nothing).
    execute: bool = False
    # Already confirmed (the dry run looked right): no question before moving.
    yes: bool = False
    # Fraction of the planned joint speed and acceleration sent to the arm.
    speed: float = 0.25
    # The hand-eye calibration YAML (X_FC), see load_hand_eye.
    hand_eye: str | Path | None = None
    # The JSON-lines command log (default runs/real-<time>.jsonl).
    log: str | Path | None = None

    def __post_init__(self) -> None:
        if not self.robot_ip:
            raise ConfigError("--real needs --robot-ip ADDRESS (the UR controller's IP)")
        if not (0.0 < float(self.speed) <= 1.0):
            raise ConfigError(
                f"--speed {self.speed} is out of range: give a fraction in (0, 1] of the "
                "planned speed (default 0.25)"
            )


@dataclass(frozen=True, eq=False)
class RealRun:
    """What a real run did."""

    # Whether the plan was sent to the arm (False: a dry run).
    executed: bool
    # The command log.
    log_path: Path
    # The station that mirrored the arm (its Meshcat stays up while this is held), or None.
    view: Any = None
    # Whether a Meshcat was started for this run (the caller may keep it up for a look).
    started_view: bool = False
    # The execution, when the plan was sent.
    execution: ExecutionResult | None = None
    # The closed loop's outcome, when the table was looked at after each pick-and-place.
    loop: Any = None


def _quiet(_line: str) -> None:
    pass


def check_motion_plan(
    station, motion_plan, *, speed_fraction: float, limits: SafetyLimits
) -> SafetyReport:
    """Check every path that would be sent (joint limits, TCP box, clearance).

    What is checked is what is sent: the servoJ targets of a streamed segment (every
    SERVO_DT, kept where a joint has moved CHECK_STEP_RAD since the last one kept, and
    interpolated linearly in between), or the rows of a moveJ path. Objects are where
    the plan has them before each pick; the picked object is not an obstacle during its
    own pick-and-place (the fingers must reach it).
    """

    plan_result = motion_plan.plan_result
    scene = plan_result.initial or station.scene
    checker = TrajectoryChecker(station, limits, scene=scene)
    checked, min_clear, min_z = 0, math.inf, math.inf
    for i, pick in enumerate(motion_plan.picks):
        checker.set_scene(scene)
        for cmd in pick.commands:
            if not isinstance(cmd, MoveCommand):
                continue
            rows = sent_configurations(cmd.segment, speed_fraction)
            where = f"pick {i + 1} ('{pick.object_id}'), move '{cmd.segment.name}'"
            r = checker.check_path(rows, where=where, ignore=frozenset({pick.object_id}))
            checked += r.checked
            min_clear, min_z = min(min_clear, r.min_clearance_m), min(min_z, r.min_tcp_z_m)
        scene = _after_pick(plan_result, scene, pick)
    return SafetyReport(checked=checked, min_clearance_m=min_clear, min_tcp_z_m=min_z)


def sent_configurations(segment, speed_fraction: float) -> np.ndarray:
    """The joint configurations a segment sends: its servoJ targets (thinned to one per
    CHECK_STEP_RAD of joint motion, first and last kept) or its moveJ rows."""

    if not streamed(segment):
        return np.array(movej_path(segment, speed_fraction))[:, :6]
    targets = StreamTrajectory([segment], speed_fraction).samples(SERVO_DT)
    keep = [0]
    for i in range(1, len(targets)):
        if np.max(np.abs(targets[i] - targets[keep[-1]])) >= CHECK_STEP_RAD:
            keep.append(i)
    if keep[-1] != len(targets) - 1:
        keep.append(len(targets) - 1)
    return targets[keep]


def _after_pick(plan_result, scene, pick):
    """The scene with the picked object where its step leaves it."""
    steps = plan_result.steps
    if not steps:
        return scene
    state = steps[min(pick.step, len(steps) - 1)].state
    if not state.has(pick.object_id):
        return scene
    return scene.replaced(state.get(pick.object_id))


def _view_station(station, meshcat):
    """The station to draw in: the given one if it has a Meshcat, else one built for it.

    ``meshcat="auto"`` starts a local Meshcat (its URL is printed) when the station has
    none; ``None`` draws nothing.
    """
    if station is None or getattr(station, "visualizer", None) is not None or meshcat is None:
        return station

    mc = start_meshcat() if meshcat == "auto" else meshcat
    return build_station(station.scene, cell=station.cell, meshcat=mc)


def _make_mirror(station):
    """A callback that puts actual joint positions into a twin context (and its Meshcat)."""
    if station is None:
        return None
    context = station.create_default_context()
    draws = getattr(station, "visualizer", None) is not None

    def mirror(q: np.ndarray) -> None:
        station.set_arm_q(context, q)
        if draws:
            publish(station, context)

    return mirror


def look_move(station, q_from: np.ndarray):
    """A motion plan of one straight joint-space move from q_from to the cell's look pose.

    It goes through run_real like any plan: the same gates (joint limits, the TCP box,
    clearance to the table and the scene's objects), the confirmation, the command log.
    """

    look = np.asarray(station.cell.look_q, float)
    segment = time_path([np.asarray(q_from, float), look], name="to the look pose")
    move = PickPlace("", None, (), (MoveCommand(segment),), None)
    result = PlanResult("go to the look pose", "ok", None, initial=station.scene)
    return MotionPlan(start_q=np.asarray(q_from, float), picks=(move,), plan_result=result)


def at_look_pose(station, q: np.ndarray, *, limits: SafetyLimits | None = None) -> bool:
    """Whether the arm at q stands at the cell's look pose (within the start tolerance)."""
    tolerance = (limits or SafetyLimits()).start_tolerance_rad
    look = np.asarray(station.cell.look_q, float)
    return bool(np.max(np.abs(np.asarray(q, float) - look)) <= tolerance)


def reading_in_words(plan_result: Any) -> str:
    """How the instruction was read, step by step, for the confirmation before real motion
    ("I read it as: step 1: pen_2 on pen_tray. "); empty when there are no relations."""
    steps = [
        f"step {i}: {'; '.join(str(r) for r in getattr(s, 'relations', ()))}"
        for i, s in enumerate(getattr(plan_result, "steps", ()), 1)
        if getattr(s, "relations", ())
    ]
    return f"I read it as: {'; '.join(steps) if len(steps) > 1 else steps[0]}. " if steps else ""


def _ask(options: RealOptions, confirm: Confirm | None, question: str) -> None:
    if options.yes:
        return
    if confirm is None:
        raise ExecutionError(
            "refusing to move the arm: --execute needs a typed confirmation and there is no "
            "terminal; run it interactively, or add --yes once the dry run looks right"
        )
    if not confirm(question):
        raise ExecutionError("not confirmed: nothing was sent to the arm")


def preflight(options: RealOptions, *, timeout_s: float = 2.5) -> None:
    """Check that the robot (and gripper) answer before anything slow is done.

    ``twin run --real`` calls this before perceiving and planning so that a wrong
    address ends within seconds.

    Raises:
        ExecutionError: nothing answers at the robot's RTDE port or the gripper's Modbus port.
    """

    probe_rtde(options.robot_ip, timeout_s=timeout_s)
    if options.gripper_ip:
        try:
            probe(*_host_port(options.gripper_ip, 502), timeout_s=timeout_s)
        except ExecutionError as e:
            raise ExecutionError(f"gripper: {e}".replace("UR controller", "Compute Box")) from None


def read_arm_q(options: RealOptions, *, receive_factory=None) -> np.ndarray:
    """The real arm's joint positions (rad), read once over RTDE, so motion starts there.

    Raises:
        ExecutionError: nothing answers at ``options.robot_ip`` or the arm reports no state.
    """
    arm = URExecutor(options.robot_ip, gripper=NoOpGripper(), receive_factory=receive_factory)
    try:
        arm.connect()
        return arm.actual_q()
    finally:
        arm.close()


def run_real(
    options: RealOptions,
    *,
    plan_result,
    motion_plan,
    station,
    report: Report | None = None,
    confirm: Confirm | None = None,
    control_factory=None,
    receive_factory=None,
    meshcat="auto",
    loop=None,
) -> RealRun:
    """Run (or dry-run) a verified motion plan on the real cell.

    Args:
        options: Where the cell is and what to do (a dry run unless ``execute``).
        plan_result: The verified plan (must be ok).
        motion_plan: Its motion, planned from the arm's actual joints.
        station: The twin's station of the plan's initial scene.
        report: Gets each progress line (default: dropped).
        confirm: Asked before the arm moves; returns whether to go (None: no one to ask,
            so an unconfirmed ``execute`` is refused).
        control_factory: Replaces ur_rtde's control interface (tests).
        receive_factory: Replaces ur_rtde's receive interface (tests).
        meshcat: Where the twin mirrors the arm ("auto": the station's Meshcat, else a new
            local one; None: nowhere).
        loop: A closed-loop setup (twin.execution.closed_loop.LoopSetup): look at the table
            after every pick-and-place and re-plan or stop when it is not as planned.

    Raises:
        ExecutionError: a fault or refusal (the message ends with the command log's path).
        ConfigError: an option cannot work (``execute`` without a gripper address).
    """
    report = report or _quiet
    if not plan_result.ok:
        raise ExecutionError(
            f"the plan is {plan_result.status} ({plan_result.reason}): nothing to run"
        )
    stamp = datetime.now(UTC).strftime("%Y%m%d-%H%M%S")
    log = CommandLog(Path(options.log or DEFAULT_LOG_DIR / f"real-{stamp}.jsonl"))
    report(f"twin run --real: command log {log.path}")
    log(
        "start",
        robot_ip=options.robot_ip,
        execute=options.execute,
        speed=options.speed,
        instruction=plan_result.instruction,
    )
    session = _Session(options, log=log, report=report, limits=SafetyLimits())
    try:
        session.open(
            station,
            grips=any(p.gripper_commands for p in motion_plan.picks),
            meshcat=meshcat,
            control_factory=control_factory,
            receive_factory=receive_factory,
        )
        start_error = session.check(station, motion_plan)
        if not options.execute:
            session.dry_run(motion_plan, start_error)
            return RealRun(False, log.path, session.view, session.view is not station)
        if start_error is not None:
            log("refused", reason=str(start_error))
            raise start_error
        n_moves = sum(1 for p in motion_plan.picks for _ in p.segments)
        _ask(
            options,
            confirm,
            f"{reading_in_words(plan_result)}About to move the real UR5e: {n_moves} moves at "
            f"{options.speed:.0%} speed. Keep a hand on the e-stop. Type 'yes' to go: ",
        )
        log("confirmed")
        return session.execute(plan_result, motion_plan, station, loop=loop, confirm=confirm)
    except ExecutionError as e:
        log("error", message=str(e))
        raise ExecutionError(f"{e} (command log: {log.path})") from None
    finally:
        session.close()


class _Session:
    """One connection to the cell: gripper, mirrored twin, arm; closed in reverse order."""

    def __init__(self, options: RealOptions, *, log, report: Report, limits) -> None:
        self.options, self.log, self.report, self.limits = options, log, report, limits
        self.closers: list = [log.close]
        self.view = None
        self.mirror = None
        self.executor: URExecutor | None = None
        self.q: np.ndarray | None = None

    def close(self) -> None:
        for close in reversed(self.closers):
            close()

    def _gripper(self, *, grips: bool):
        options = self.options
        if options.gripper_ip:
            host, port = _host_port(options.gripper_ip, 502)
            gripper = RG2Gripper(host, port, log=self.log)
            self.closers.append(gripper.close)
            self.report(f"gripper at {options.gripper_ip}: opening {gripper.width() * 1000:.1f} mm")
            return gripper
        if options.execute and grips:
            raise ConfigError(
                "--execute needs --gripper-ip ADDRESS (the OnRobot Compute Box) to pick anything"
            )
        return NoOpGripper()

    def open(self, station, *, grips, meshcat, control_factory, receive_factory) -> None:
        """Read the hand-eye file, reach the gripper and the arm, start the mirror."""
        if self.options.hand_eye:
            X_FC = load_hand_eye(self.options.hand_eye)
            p = X_FC.translation()
            self.report(f"hand-eye X_FC: translation ({p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}) m")
            self.log("hand_eye", path=str(self.options.hand_eye), X_FC=X_FC.GetAsMatrix4())
        gripper = self._gripper(grips=grips)
        self.view = _view_station(station, meshcat)
        if self.view is not None and getattr(self.view, "meshcat", None) is not None:
            self.report(f"twin: the arm is mirrored at {self.view.meshcat.web_url()}")
        self.mirror = _make_mirror(self.view)
        self.executor = URExecutor(
            self.options.robot_ip,
            gripper=gripper,
            speed_fraction=self.options.speed,
            mirror=self.mirror,
            log=self.log,
            limits=self.limits,
            control_factory=control_factory,
            receive_factory=receive_factory,
        )
        self.closers.append(self.executor.close)
        self.executor.connect()
        self.q = self.executor.actual_q()
        if self.mirror is not None:
            self.mirror(self.q)
        self.report("arm at [" + ", ".join(f"{math.degrees(v):.1f}" for v in self.q) + "] deg")
        self.log("state", actual_q=self.q)

    def check(self, station, motion_plan) -> ExecutionError | None:
        """The safety gates on every path; returns the start mismatch (if any) for later.

        Raises:
            ExecutionError: a path fails a gate (even in a dry run).
        """
        report = check_motion_plan(
            station, motion_plan, speed_fraction=self.options.speed, limits=self.limits
        )
        n_moves = sum(1 for p in motion_plan.picks for _ in p.segments)
        self.report(
            f"safety: {n_moves} moves, {report.checked} configurations checked, least "
            f"clearance {report.min_clearance_m * 1000:.1f} mm, lowest TCP "
            f"{report.min_tcp_z_m * 1000:.1f} mm"
        )
        self.log("safety", checked=report.checked, min_clearance_m=report.min_clearance_m)

        dyn = check_plan(motion_plan, station.cell, speed_fraction=self.options.speed)
        self.report(
            f"dynamics at {self.options.speed:.0%} speed: peak joint speed "
            f"{100 * dyn.velocity:.0f}%, acceleration {100 * dyn.acceleration:.0f}%, torque "
            f"{100 * dyn.torque:.0f}% of the UR5e's limits"
        )
        self.log(
            "dynamics",
            velocity=dyn.velocity,
            acceleration=dyn.acceleration,
            torque=dyn.torque,
            samples=dyn.samples,
        )
        if dyn.violation is not None:
            raise ExecutionError(dyn.violation.message())
        try:
            check_start(self.q, motion_plan.start_q, tolerance_rad=self.limits.start_tolerance_rad)
        except ExecutionError as e:
            return e
        return None

    def dry_run(self, motion_plan, start_error) -> None:
        _preview(self.view, motion_plan, self.mirror, speed_fraction=self.options.speed)
        if start_error is not None:
            self.report(f"dry run: --execute would refuse: {start_error}")
        speed = self.options.speed
        self.report(
            f"dry run: nothing was sent to the arm; add --execute to run "
            f"{motion_plan.duration_s / speed:.0f} s of motion at {speed:.0%} speed"
        )
        self.log("dry_run_done")

    def execute(self, plan_result, motion_plan, station, *, loop, confirm) -> RealRun:
        t0 = time.monotonic()
        n_moves = sum(1 for p in motion_plan.picks for _ in p.segments)
        if loop is None:
            result = self.executor.execute(motion_plan, scene=plan_result.initial or station.scene)
            self.report(
                f"executed {n_moves} moves in {time.monotonic() - t0:.1f} s; "
                "the scene is the planned one until it is perceived again"
            )
            self.log("executed", wall_s=result.wall_s)
            return RealRun(True, self.log.path, self.view, False, execution=result)

        meshcat = getattr(self.view, "meshcat", None)
        if loop.on_look is None and meshcat is not None:
            # The mirrored twin also shows each look: what was seen, and the plan's ghosts.
            from dataclasses import replace

            loop = replace(loop, on_look=meshcat_drawer(meshcat))
        arm = _RealArm(self, station, confirm=confirm)
        outcome = run_closed_loop(plan_result, arm=arm, setup=loop, first=motion_plan)
        self.report(
            f"executed {outcome.picks_done} pick-and-place(s) in {time.monotonic() - t0:.1f} s, "
            f"looking at the table after each: {outcome.status}"
            + (f" ({outcome.reason})" if outcome.reason else "")
        )
        self.log("executed", wall_s=time.monotonic() - t0, loop=outcome.status)
        return RealRun(True, self.log.path, self.view, False, loop=outcome)


class _RealArm:
    """The closed loop's arm on the real cell: each motion plan passes the gates first."""

    def __init__(self, session: _Session, station, *, confirm: Confirm | None) -> None:
        self.session, self.station, self.confirm = session, station, confirm

    def q(self) -> np.ndarray:
        return self.session.executor.actual_q()

    def execute(self, motion_plan, *, scene, replanned: bool = False) -> ExecutionResult:

        s = self.session
        station = build_station(scene, cell=self.station.cell)
        s.q = s.executor.actual_q()
        start_error = s.check(station, motion_plan)
        if start_error is not None:
            raise start_error
        if replanned:
            _ask(
                s.options,
                self.confirm,
                f"Re-planned from what the camera sees: {len(motion_plan.picks)} more "
                "pick-and-place(s). Type 'yes' to go: ",
            )
        return s.executor.execute(motion_plan, scene=scene)


def _host_port(address: str, default_port: int) -> tuple[str, int]:
    host, _, port = address.partition(":")
    if port and not port.isdigit():
        raise ConfigError(f"address {address!r}: give HOST or HOST:PORT")
    return host, int(port) if port else default_port


# Frame period of the dry run's playback in Meshcat, seconds.
PREVIEW_DT = 1.0 / 30.0


def _preview(station, motion_plan, mirror, *, speed_fraction: float = 1.0) -> None:
    """Play the timed trajectory in the twin (Meshcat) at the speed it would be sent,
    without touching the arm (gripper actions are not waited for)."""
    if station is None or mirror is None or getattr(station, "meshcat", None) is None:
        return
    for seg in (s for p in motion_plan.picks for s in p.segments):
        T = seg.duration / speed_fraction
        t0 = time.monotonic()
        while (t := time.monotonic() - t0) < T:
            mirror(seg.value(t * speed_fraction))
            time.sleep(PREVIEW_DT)
        mirror(seg.end_q)
    mirror(motion_plan.end_q)
