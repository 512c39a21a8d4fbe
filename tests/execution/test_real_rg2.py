"""The RG2 driver against a real Modbus TCP server (pymodbus) on loopback."""

import time

import pytest

from twin.errors import ExecutionError
from twin.execution import rg2
from twin.execution.gripper import NoOpGripper, wait_until_done
from twin.execution.rg2 import RG2Gripper
from twin.testing.modbus_rg2 import FakeComputeBox, free_port


def test_move_writes_the_register_map_and_reports_a_grip():
    with FakeComputeBox(width_m=0.100, object_width_m=0.050) as box:
        g = RG2Gripper(box.host, box.port)
        try:
            g.move(0.030, 20.0)
            assert g.busy()
            state = wait_until_done(g, timeout_s=3.0)
            # The fingers stop on the 50 mm object, short of the 30 mm target.
            assert state.grip_detected and state.width_m == pytest.approx(0.050, abs=1e-4)
            assert 0.3 < state.duration_s < 5.0  # fingers take time; generous above
            # Force 20 N = 200 (1/10 N), width 30 mm = 300 (1/10 mm), 16 = grip with offset,
            # written at registers 0..2 of unit 65.
            first = box.writes[0]
            assert (first.unit_id, first.address, first.values) == (65, 0, (200, 300, 16))
            g.move(0.100, 20.0)
            state = wait_until_done(g, timeout_s=3.0)
            assert not state.grip_detected and state.width_m == pytest.approx(0.100, abs=1e-4)
            assert g.fingertip_offset() == pytest.approx(0.0046)
        finally:
            g.close()


def test_out_of_range_command_is_refused_before_anything_is_written():
    with FakeComputeBox() as box:
        g = RG2Gripper(box.host, box.port)
        try:
            with pytest.raises(ExecutionError, match="stroke"):
                g.move(0.150, 20.0)
            with pytest.raises(ExecutionError, match="force"):
                g.move(0.05, 80.0)
            assert box.writes == []
        finally:
            g.close()


def test_gripper_that_stays_busy_times_out_and_is_stopped():
    with FakeComputeBox(stuck_busy=True) as box:
        g = RG2Gripper(box.host, box.port)
        try:
            g.move(0.040, 20.0)
            t0 = time.monotonic()
            with pytest.raises(ExecutionError, match="busy after 0.5 s"):
                wait_until_done(g, timeout_s=0.5)
            assert time.monotonic() - t0 < 10.0  # the 0.5 s timeout, not a hang
            assert box.control_writes() == [rg2.CONTROL_GRIP_WITH_OFFSET, rg2.CONTROL_STOP]
        finally:
            g.close()


def test_no_compute_box_is_a_clear_error_within_seconds():
    port = free_port()
    t0 = time.monotonic()
    with pytest.raises(ExecutionError, match=f"127.0.0.1:{port}.*cable"):
        RG2Gripper("127.0.0.1", port, timeout_s=1.0)
    assert time.monotonic() - t0 < 15.0  # the 1 s timeout, not a hang


def test_noop_gripper_records_and_never_claims_a_grip():
    g = NoOpGripper()
    g.move(0.05, 10.0)
    assert g.commands == [(0.05, 10.0)] and g.width() == 0.05
    assert not g.busy() and not g.senses_grip
