"""The RTDE emulator against ur_rtde's own receive interface (loopback only)."""

import time

import numpy as np
import pytest

rtde_receive = pytest.importorskip("rtde_receive")

from twin.testing.rtde_emulator import RTDEEmulator  # noqa: E402

Q0 = [0.1, -1.5, 1.4, -1.6, -1.57, 0.2]


def _wait(pred, timeout=2.0):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if pred():
            return True
        time.sleep(0.01)
    return False


@pytest.fixture()
def emu():
    with RTDEEmulator(q0=Q0) as e:
        yield e


def test_receive_interface_handshakes_and_streams_joint_states(emu):
    r = rtde_receive.RTDEReceiveInterface(emu.host)
    try:
        assert _wait(lambda: len(r.getActualQ()) == 6 and r.getTimestamp() > 0)
        np.testing.assert_allclose(r.getActualQ(), Q0, atol=1e-12)
        assert r.getSafetyMode() == 1 and not r.isProtectiveStopped()
        kinds = [m.type for m in emu.received]
        # Protocol version 2, controller version, output recipe, start - in that order.
        assert kinds[0] == "V" and emu.received[0].payload == 2
        assert kinds.index("v") < kinds.index("O") < kinds.index("S")
        assert "actual_q" in emu.messages("O")[0].payload
        # e-Series rate: the timestamp keeps pace with the wall clock, fed by ~500 Hz
        # packages (compared with the time that really passed: sleeps overrun when shared).
        t0, w0 = r.getTimestamp(), time.monotonic()
        time.sleep(0.2)
        advanced, waited = r.getTimestamp() - t0, time.monotonic() - w0
        assert advanced > 0.15 and abs(advanced - waited) < 0.1
    finally:
        r.disconnect()


def test_commanded_motion_protective_stop_and_dropped_link_are_seen(emu):
    r = rtde_receive.RTDEReceiveInterface(emu.host)
    try:
        target = np.array(Q0) + [0.3, 0, 0, 0, 0, 0]
        emu.command_path([target], speed=1.5)
        assert _wait(lambda: 0.0 < r.getActualQ()[0] - Q0[0] < 0.3)  # seen mid-way
        assert _wait(lambda: abs(r.getActualQ()[0] - target[0]) < 1e-9)
        emu.protective_stop()
        assert _wait(r.isProtectiveStopped)
        assert r.getSafetyMode() == 3
        emu.drop_connections()
        assert _wait(lambda: not r.isConnected())
    finally:
        r.disconnect()
