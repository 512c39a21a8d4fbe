"""URExecutor on the RTDE emulator (receive) + RecordingControl, with the fake RG2.

Faults: a dropped connection mid-trajectory, a start-configuration mismatch, a gripper
that never reports done, a protective stop; each stops the arm and sends nothing further.
"""

import threading
import time

import numpy as np
import pytest

rtde_receive = pytest.importorskip("rtde_receive")

from tests.support.rtde import Q0  # noqa: E402
from twin.errors import ExecutionError  # noqa: E402
from twin.execution.gripper import NoOpGripper  # noqa: E402
from twin.execution.rg2 import RG2Gripper  # noqa: E402
from twin.execution.ur import CommandLog, URExecutor, probe  # noqa: E402
from twin.motion.timing import time_path  # noqa: E402
from twin.motion.types import (  # noqa: E402
    Grasp,
    GripCommand,
    GripperCommand,
    MotionPlan,
    MoveCommand,
    PickPlace,
)
from twin.result import PlanResult  # noqa: E402
from twin.testing.modbus_rg2 import FakeComputeBox  # noqa: E402
from twin.testing.rtde_emulator import RecordingControl  # noqa: E402


def make_plan(start=Q0, *, legs=(0.25, -0.25), fraction=0.5):
    """Two moves with a close and an open of the gripper between them."""
    from pydrake.math import RigidTransform

    qa = np.asarray(start, float)
    qb = qa + [legs[0], 0.1, 0, 0, 0, 0]
    qc = qb + [legs[1], -0.1, 0, 0, 0, 0]
    seg1 = time_path(
        [qa, qa + [legs[0] / 2, 0.1, 0, 0, 0, 0], qb], name="approach", velocity_fraction=fraction
    )
    seg2 = time_path([qb, qc], name="transfer", carrying="cube", velocity_fraction=fraction)
    grasp = Grasp("cube", RigidTransform(), 0.04, 0.08, "y")
    commands = (
        MoveCommand(seg1),
        GripCommand(GripperCommand(0.03, 20.0, "close"), "cube", holds=True),
        MoveCommand(seg2),
        GripCommand(GripperCommand(0.08, 20.0, "release"), "cube", holds=False),
    )
    pick = PickPlace("cube", grasp, (), commands, RigidTransform())
    result = PlanResult(instruction="move the cube", status="ok", reason=None)
    return MotionPlan(start_q=qa, picks=(pick,), plan_result=result)


def make_executor(emu, gripper, tmp_path, **kw):
    control = RecordingControl(emu)
    log = CommandLog(tmp_path / "cmd.jsonl")
    mirrored = []
    ex = URExecutor(
        emu.host,
        gripper=gripper,
        speed_fraction=kw.pop("speed_fraction", 1.0),
        mirror=lambda q: mirrored.append((time.monotonic(), np.array(q))),
        log=log,
        control_factory=lambda ip: control,
        **kw,
    )
    return ex, control, log, mirrored


def test_plan_runs_through_emulator_and_fake_rg2_with_a_mirror(emu, tmp_path):
    plan = make_plan()
    with FakeComputeBox(width_m=0.08, object_width_m=0.04) as box:
        gripper = RG2Gripper(box.host, box.port)
        ex, control, log, mirrored = make_executor(emu, gripper, tmp_path)
        try:
            result = ex.execute(plan, scene=None)
        finally:
            ex.close()
            gripper.close()
        moves = control.sent("moveJ")
        assert len(moves) == 2 and all(c.delivered for c in moves)
        # The first path keeps its middle waypoint; rows are q + [speed, accel, blend 0].
        rows = moves[0].args[0]
        assert len(rows) == 3 and all(len(r) == 9 and r[8] == 0.0 for r in rows)
        np.testing.assert_allclose(rows[-1][:6], plan.picks[0].segments[0].end_q, atol=1e-9)
        assert [w.values[2] for w in box.writes] == [16, 16]
        # The arm really got there, and the twin saw it move at a bounded rate.
        np.testing.assert_allclose(emu.q, plan.end_q, atol=0.006)
        np.testing.assert_allclose(mirrored[-1][1], plan.end_q, atol=0.006)
        span = mirrored[-1][0] - mirrored[0][0]
        assert 5 <= len(mirrored) <= span * 30 + 8
        # Sent asynchronously and followed while moving: the mirror saw the arm mid-way.
        assert all(c.args[1] is True for c in moves)
        pan = [q[0] for _, q in mirrored]
        assert any(0.02 < p < 0.23 for p in pan)
        assert result.completed and result.simulated_s > 0
        lines = (tmp_path / "cmd.jsonl").read_text().splitlines()
        kinds = [e["kind"] for e in log.entries]
        assert len(lines) == len(kinds) and kinds.count("moveJ") == 2 and "fault" not in kinds


def test_speed_fraction_scales_what_is_sent(emu, tmp_path):
    plan = make_plan()
    ex, control, _, _ = make_executor(emu, NoOpGripper(), tmp_path, speed_fraction=0.25)
    slow = ex  # noqa: F841
    from twin.execution.ur import movej_path

    full = movej_path(plan.picks[0].segments[0], 1.0)
    quarter = movej_path(plan.picks[0].segments[0], 0.25)
    assert quarter[0][6] == pytest.approx(full[0][6] / 4) and quarter[0][7] == pytest.approx(
        full[0][7] / 4
    )
    with pytest.raises(ExecutionError, match="--speed"):
        URExecutor(emu.host, gripper=NoOpGripper(), speed_fraction=1.5)


def test_start_mismatch_refuses_and_sends_nothing(emu, tmp_path):
    plan = make_plan(start=Q0 + [0, 0, 0.2, 0, 0, 0])
    ex, control, log, _ = make_executor(emu, NoOpGripper(), tmp_path)
    try:
        with pytest.raises(ExecutionError, match="joint elbow .*off by 11.5 deg"):
            ex.execute(plan, scene=None)
    finally:
        ex.close()  # an ur_rtde interface must be disconnected before its server goes
    assert control.sent("moveJ") == [] and control.sent("servoJ") == []


def test_connection_dropped_mid_trajectory_stops_and_sends_nothing_further(emu, tmp_path):
    plan = make_plan(fraction=0.15)  # slow enough to cut it mid-move
    with FakeComputeBox(width_m=0.08, object_width_m=0.04) as box:
        gripper = RG2Gripper(box.host, box.port)
        ex, control, log, _ = make_executor(emu, gripper, tmp_path)
        cut = threading.Timer(0.4, emu.drop_connections)
        cut.start()
        t0 = time.monotonic()
        try:
            with pytest.raises(ExecutionError, match="lost the .* connection"):
                ex.execute(plan, scene=None)
        finally:
            cut.cancel()
            ex.close()
            gripper.close()
        assert time.monotonic() - t0 < 20.0  # generous: a drop is noticed, not waited out
        moves = control.sent("moveJ")
        assert len(moves) == 1  # the first move only: nothing after the drop
        # With the link down no stop can be sent (ur_rtde's stopJ would block forever):
        # the controller's watchdog, armed after each path, halts the arm instead.
        assert [c.name for c in control.calls if c.t > moves[0].t] == ["setWatchdog", "disconnect"]
        assert box.control_writes() == [8]  # only the gripper's stop, no grip
        q1 = emu.q
        time.sleep(0.3)
        np.testing.assert_allclose(emu.q, q1)  # halted ...
        # ... short of the end.
        assert not np.allclose(q1, plan.picks[0].segments[0].end_q, atol=0.01)
        kinds = [e["kind"] for e in log.entries]
        assert "fault" in kinds and "stop_not_sent" in kinds


def test_gripper_that_never_finishes_stops_the_run(emu, tmp_path):
    plan = make_plan()
    with FakeComputeBox(width_m=0.08, stuck_busy=True) as box:
        gripper = RG2Gripper(box.host, box.port)
        ex, control, log, _ = make_executor(emu, gripper, tmp_path, gripper_timeout_s=0.5)
        try:
            with pytest.raises(ExecutionError, match="gripper still reports busy"):
                ex.execute(plan, scene=None)
        finally:
            ex.close()
            gripper.close()
        assert len(control.sent("moveJ")) == 1
        assert [c.name for c in control.calls][-3:] == ["stopJ", "stopScript", "disconnect"]
        assert all(c.delivered for c in control.sent("stopJ"))
        # The close, then stops (the wait's and the halt's); never the release.
        writes = box.control_writes()
        assert writes[0] == 16 and set(writes[1:]) == {8}


def test_missed_grasp_is_a_fault(emu, tmp_path):
    plan = make_plan()
    with FakeComputeBox(width_m=0.08, object_width_m=None) as box:  # nothing to grip
        gripper = RG2Gripper(box.host, box.port)
        ex, control, _, _ = make_executor(emu, gripper, tmp_path)
        try:
            with pytest.raises(ExecutionError, match="without gripping 'cube'"):
                ex.execute(plan, scene=None)
        finally:
            ex.close()
            gripper.close()
        assert len(control.sent("moveJ")) == 1


def test_protective_stop_mid_move_is_a_fault(emu, tmp_path):
    plan = make_plan(fraction=0.15)
    ex, control, _, _ = make_executor(emu, NoOpGripper(), tmp_path)
    stop = threading.Timer(0.3, emu.protective_stop)
    stop.start()
    try:
        with pytest.raises(ExecutionError, match="protective stop"):
            ex.execute(plan, scene=None)
    finally:
        stop.cancel()
        ex.close()
    assert len(control.sent("moveJ")) == 1 and control.sent("stopJ")


def test_nothing_at_the_address_is_a_clear_error_within_seconds(tmp_path):
    t0 = time.monotonic()
    ex = URExecutor("127.0.0.9", gripper=NoOpGripper(), connect_timeout_s=2.0)
    with pytest.raises(ExecutionError, match=r"127\.0\.0\.9:30004.*cable.*Remote Control.*30004"):
        ex.connect()
    with pytest.raises(ExecutionError, match="127.0.0.9:29999"):
        probe("127.0.0.9", 29999, timeout_s=1.0)
    assert time.monotonic() - t0 < 20.0  # generous: refused at once, no timeout waited


def test_something_silent_at_the_rtde_port_times_out_instead_of_hanging():
    import socket

    from twin.testing.rtde_emulator import free_loopback_host

    host = free_loopback_host()
    with socket.socket() as srv:  # accepts, never answers (not a UR controller)
        srv.bind((host, 30004))
        srv.listen(1)
        ex = URExecutor(host, gripper=NoOpGripper(), connect_timeout_s=0.5)
        t0 = time.monotonic()
        with pytest.raises(ExecutionError, match="no reply within 0.5 s"):
            ex.connect()
        assert time.monotonic() - t0 < 10.0  # generous: the 0.5 s timeout, not a hang


def test_a_grasp_closes_below_the_objects_width_so_the_rg2_senses_the_grip(emu, tmp_path):
    # The plan closes to the object's modelled width (30 mm); the real object is exactly
    # that wide. The RG2 reports a grip only when its fingers stop before the target.
    plan = make_plan()
    with FakeComputeBox(width_m=0.08, object_width_m=0.03) as box:
        gripper = RG2Gripper(box.host, box.port)
        ex, control, log, _ = make_executor(emu, gripper, tmp_path)
        try:
            result = ex.execute(plan, scene=None)
        finally:
            ex.close()
            gripper.close()
        # Width registers (1/10 mm): the close went to 20 mm, the release to 80 mm.
        assert [w.values[1] for w in box.writes] == [200, 800]
    assert result.completed
    close = next(e for e in log.entries if e["kind"] == "gripper" and e["name"] == "close")
    assert close["width_m"] == pytest.approx(0.02) and close["object_width_m"] == 0.03
