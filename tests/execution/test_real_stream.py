"""Blended stretches are streamed (servoJ at 500 Hz) and followed by the emulated arm;
the protective-stop prediction refuses a plan the UR5e could not drive."""

import dataclasses

import numpy as np
import pytest

rtde_receive = pytest.importorskip("rtde_receive")

from tests.support.rtde import Q0  # noqa: E402
from twin.errors import ExecutionError  # noqa: E402
from twin.execution.gripper import NoOpGripper  # noqa: E402
from twin.execution.ur import (  # noqa: E402
    SERVO_DT,
    CommandLog,
    StreamTrajectory,
    URExecutor,
    stream_groups,
    streamed,
)
from twin.motion.smooth import (  # noqa: E402
    Leg,
    MotionLimits,
    corner_radii,
    stretch_polyline,
    time_stretch,
)
from twin.motion.types import (  # noqa: E402
    Grasp,
    GripCommand,
    GripperCommand,
    MotionPlan,
    MoveCommand,
    PickPlace,
)
from twin.result import PlanResult  # noqa: E402
from twin.testing.rtde_emulator import RecordingControl  # noqa: E402

LIMITS = MotionLimits(velocity=(1.5708,) * 6, acceleration=(3.0,) * 6, jerk=(100.0,) * 6)


def stretch_plan(start=Q0, *, scene=None):
    """approach + descend as one blended stretch, a close, then a lift."""
    from pydrake.math import RigidTransform

    qa = np.asarray(start, float)
    qb = qa + np.array([0.25, 0.1, -0.1, 0.0, 0.0, 0.2])
    qc = qb + np.array([0.0, 0.06, -0.08, 0.02, 0.0, 0.0])
    legs = [Leg("approach", (qa, qb)), Leg("descend", (qb, qc))]
    wps, _ = stretch_polyline(legs)
    (s1, s2), _ = time_stretch(legs, corner_radii(wps), LIMITS)
    (s3,), _ = time_stretch([Leg("lift", (qc, qb), carrying="cube")], [], LIMITS)
    grasp = Grasp("cube", RigidTransform(), 0.04, 0.08, "y")
    commands = (
        MoveCommand(s1),
        MoveCommand(s2),
        GripCommand(GripperCommand(0.03, 20.0, "close"), "cube", holds=True),
        MoveCommand(s3),
    )
    pick = PickPlace("cube", grasp, (), commands, RigidTransform())
    result = PlanResult(instruction="pick", status="ok", reason=None, initial=scene)
    return MotionPlan(start_q=qa, picks=(pick,), plan_result=result)


def test_a_stretch_is_one_stream_and_a_rest_to_rest_move_is_its_own():
    plan = stretch_plan()
    groups = stream_groups(plan.commands())
    assert [len(g) for g in groups] == [2, 1, 1]
    assert all(streamed(c.segment) for c in groups[0])


def test_the_emulated_arm_follows_the_streamed_trajectory(emu, tmp_path):
    plan = stretch_plan()
    control = RecordingControl(emu)
    log = CommandLog(tmp_path / "cmd.jsonl")
    ex = URExecutor(
        emu.host,
        gripper=NoOpGripper(),
        speed_fraction=0.5,
        log=log,
        control_factory=lambda ip: control,
    )
    try:
        result = ex.execute(plan, scene=None)
    finally:
        ex.close()
    assert result.completed
    np.testing.assert_allclose(emu.q, plan.end_q, atol=1e-9)
    servo = control.sent("servoJ")
    segs = [c.segment for c in plan.commands() if isinstance(c, MoveCommand)]
    # Two streams (approach+descend, lift) at half speed: at most one target per SERVO_DT
    # of the slowed clock (a loaded machine sends fewer, later ones, on the same clock).
    wall = sum(s.duration for s in segs) / 0.5
    assert wall / 0.05 <= len(servo) <= wall / SERVO_DT + 4
    assert [c.args[3] for c in servo[:1]] == [SERVO_DT]
    # Every target lies on the planned trajectory: at the time it was sent, within the
    # sampling of the clock.
    first = StreamTrajectory(segs[:2], 0.5)
    targets = np.array([c.args[0] for c in servo])
    dense = first.samples(SERVO_DT / 4)
    stream_1 = targets[: int(np.argmin(np.linalg.norm(targets - segs[1].end_q, axis=1))) + 1]
    gaps = [np.min(np.max(np.abs(dense - t), axis=1)) for t in stream_1]
    assert max(gaps) < 1e-3
    # The stream does not stop at the approach/descend handover: the targets keep moving.
    handover = int(np.argmin(np.linalg.norm(stream_1 - segs[0].end_q, axis=1)))
    step = np.max(np.abs(stream_1[min(handover + 1, len(stream_1) - 1)] - stream_1[handover]))
    assert step > 1e-4
    kinds = [e["kind"] for e in log.entries]
    assert kinds.count("servoJ_stream") == 2 and kinds.count("servoStop") == 2
    assert "moveJ" not in kinds


def test_a_protective_stop_mid_stream_is_a_fault(emu, tmp_path):
    import threading

    plan = stretch_plan()
    control = RecordingControl(emu)
    ex = URExecutor(
        emu.host, gripper=NoOpGripper(), speed_fraction=0.3, control_factory=lambda ip: control
    )
    timer = threading.Timer(0.3, emu.protective_stop)
    timer.start()
    try:
        with pytest.raises(ExecutionError, match="protective stop"):
            ex.execute(plan, scene=None)
    finally:
        timer.cancel()
        ex.close()
    names = [c.name for c in control.calls]
    assert "stopJ" in names
    assert names.index("stopJ") > max(i for i, n in enumerate(names) if n == "servoJ")


def test_torques_beyond_the_limits_are_predicted_before_sending():
    from twin.cell import load_cell_config
    from twin.motion.dynamics import check_plan

    cell = load_cell_config()
    plan = stretch_plan()
    ok = check_plan(plan, cell, speed_fraction=1.0)
    assert ok.violation is None and 0 < ok.torque < 1 and ok.velocity <= 1 + 1e-9
    # An arm whose shoulder could hold only 5 N m would protective-stop: refused, named.
    weak = dataclasses.replace(cell, torque_limits=(150.0, 5.0, 150.0, 28.0, 28.0, 28.0))
    bad = check_plan(plan, weak, speed_fraction=1.0)
    assert bad.violation is not None
    assert bad.violation.kind == "torque" and bad.violation.joint_name == "shoulder_lift"
    assert "protective-stop" in bad.violation.message()
    # Twice the planned speed breaks the acceleration (4x) and velocity limits.
    fast = dataclasses.replace(cell, velocity_limits=(0.5,) * 6)
    assert check_plan(plan, fast, speed_fraction=1.0).violation.kind == "velocity"
