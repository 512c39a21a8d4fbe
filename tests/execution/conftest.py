"""Fixtures of the execution tests."""

import pytest

from tests.support.rtde import Q0


@pytest.fixture()
def emu():
    """An RTDE emulator at Q0 on a free loopback port (receive only)."""
    from twin.testing.rtde_emulator import RTDEEmulator

    with RTDEEmulator(q0=Q0) as e:
        yield e
