"""URExecutor with ur_rtde's real RTDEControlInterface against the emulator's dashboard,
script port and emulated control script (command registers, async progress, watchdog)."""

import threading
import time

import numpy as np
import pytest

rtde_control = pytest.importorskip("rtde_control")

from tests.execution.test_real_executor import make_plan  # noqa: E402
from tests.support.rtde import Q0  # noqa: E402
from twin.errors import ExecutionError  # noqa: E402
from twin.execution.rg2 import RG2Gripper  # noqa: E402
from twin.execution.ur import CommandLog, URExecutor  # noqa: E402
from twin.testing.modbus_rg2 import FakeComputeBox  # noqa: E402
from twin.testing.rtde_emulator import RTDEEmulator  # noqa: E402


@pytest.fixture()
def emu():
    with RTDEEmulator(q0=Q0, side_ports=True) as e:
        yield e


def test_plan_runs_through_ur_rtde_control_interface(emu, tmp_path):
    plan = make_plan()
    with FakeComputeBox(width_m=0.08, object_width_m=0.04) as box:
        gripper = RG2Gripper(box.host, box.port)
        ex = URExecutor(
            emu.host, gripper=gripper, speed_fraction=1.0, log=CommandLog(tmp_path / "l.jsonl")
        )
        try:
            result = ex.execute(plan, scene=None)
        finally:
            ex.close()
            gripper.close()
    assert result.completed
    np.testing.assert_allclose(emu.q, plan.end_q, atol=1e-9)
    names = [n for _, _, n in emu.script_commands]
    # Each moveJ path: ur_rtde stops its script, uploads it with the path, runs it async;
    # twin re-arms the watchdog after each.
    assert names.count("move_path") == 2 and names.count("set_watchdog") == 3
    assert "is in remote control" in emu.dashboard_commands
    assert sum("movej([" in s for s in emu.scripts) == 2


def test_protective_stop_sends_stopj_and_stop_script_through_the_script(emu, tmp_path):
    plan = make_plan(fraction=0.15)
    ex = URExecutor(emu.host, gripper=_NoGrip(), speed_fraction=1.0)
    timer = threading.Timer(0.4, emu.protective_stop)
    timer.start()
    try:
        with pytest.raises(ExecutionError, match="protective stop"):
            ex.execute(plan, scene=None)
    finally:
        timer.cancel()
        ex.close()
    names = [n for _, _, n in emu.script_commands]
    assert names.count("move_path") == 1
    after = [n for n in names[names.index("move_path") + 1 :] if n != "set_watchdog"]
    # stopj, then the script ends: by stopScript, or by the watchdog if it fired first.
    assert after[0] == "stopj" and after[1:] and set(after[1:]) <= {"stop script", "watchdog stop"}


def test_dropped_link_ends_the_run_and_the_watchdog_halts_the_arm(emu, tmp_path):
    plan = make_plan(fraction=0.15)
    ex = URExecutor(emu.host, gripper=_NoGrip(), speed_fraction=1.0)
    timer = threading.Timer(0.4, emu.drop_connections)
    timer.start()
    t0 = time.monotonic()
    try:
        with pytest.raises(ExecutionError, match="lost the .*connection"):
            ex.execute(plan, scene=None)
    finally:
        timer.cancel()
        ex.close()
    assert time.monotonic() - t0 < 30.0  # generous (a shared machine): noticed, not waited out
    time.sleep(0.2)
    names = [n for _, _, n in emu.script_commands]
    assert "watchdog stop" in names and "stopj" not in names
    assert not np.allclose(emu.q, plan.picks[0].segments[0].end_q, atol=0.01)


class _NoGrip:
    """A gripper that is never reached in these tests (the fault comes first)."""

    senses_grip = False

    def move(self, width_m, force_n):
        raise AssertionError("the gripper should not be commanded")

    def width(self):
        return 0.08

    def busy(self):
        return False

    def grip_detected(self):
        return False

    def stop(self):
        pass


def test_a_blended_stretch_streams_servoj_through_ur_rtde(emu, tmp_path):
    from tests.execution.test_real_stream import stretch_plan
    from twin.execution.gripper import NoOpGripper

    plan = stretch_plan()
    ex = URExecutor(
        emu.host, gripper=NoOpGripper(), speed_fraction=1.0, log=CommandLog(tmp_path / "l.jsonl")
    )
    try:
        result = ex.execute(plan, scene=None)
    finally:
        ex.close()
    assert result.completed
    np.testing.assert_allclose(emu.q, plan.end_q, atol=1e-6)
    names = [n for _, _, n in emu.script_commands]
    # ur_rtde's real servoJ reaches the emulated script as command 11, servoStop as 16.
    assert names.count("servoj") > 20 and names.count("servo_stop") == 2
    assert "move_path" not in names
