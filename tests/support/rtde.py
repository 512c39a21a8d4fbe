"""The RTDE emulator set-up the real-executor tests share (the ``emu`` fixture is in
tests/execution/conftest.py)."""

import numpy as np

# The arm's start: elbow up, the wrist pointing down.
Q0 = np.array([0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0])
