"""Safety gates: start tolerance, path reduction, joint limits, TCP box, clearance in the twin."""

import math

import numpy as np
import pytest

from twin.errors import ExecutionError
from twin.execution.safety import SafetyLimits, TrajectoryChecker, check_start, densify
from twin.execution.ur import corner_waypoints, movej_path
from twin.motion.timing import time_path

Q_LOOK = np.array([0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0])


def test_start_within_tolerance_passes_and_outside_names_the_joint():
    check_start(Q_LOOK + 0.04, Q_LOOK, tolerance_rad=0.05)
    with pytest.raises(ExecutionError, match="joint wrist_2 .*off by 3.4 deg"):
        check_start(Q_LOOK + [0, 0, 0, 0, 0.06, 0], Q_LOOK, tolerance_rad=0.05)


def test_moveJ_rows_are_the_planned_polyline_corners():
    wps = [Q_LOOK, Q_LOOK + [0.3, 0, 0, 0, 0, 0], Q_LOOK + [0.3, 0.2, 0, 0, 0, 0]]
    seg = time_path(wps, name="t")
    assert len(seg.positions) > 20  # densely timed
    np.testing.assert_allclose(corner_waypoints(seg.positions), np.array(wps), atol=1e-9)
    rows = movej_path(seg, 0.25)
    assert [r[8] for r in rows] == [0.0, 0.0, 0.0]
    # Speed is the planned peak joint speed times the fraction.
    assert rows[0][6] == pytest.approx(0.25 * np.max(np.abs(seg.velocities)))


def test_densify_keeps_every_step_under_one_degree():
    qs = densify(np.array([Q_LOOK, Q_LOOK + [0.5, -0.3, 0, 0, 0, 0]]))
    assert np.max(np.abs(np.diff(qs, axis=0))) <= math.radians(1.0) + 1e-12
    np.testing.assert_allclose(qs[-1], Q_LOOK + [0.5, -0.3, 0, 0, 0, 0])


@pytest.fixture(scope="module")
def checker():
    from twin.scene import load_scene
    from twin.station import build_station

    scene = load_scene("examples/scenes/eggplant_and_plate.yaml")
    station = build_station(scene)
    return TrajectoryChecker(station, SafetyLimits(), scene=scene)


def test_a_path_high_above_the_table_passes(checker):
    report = checker.check_path(np.array([Q_LOOK, Q_LOOK + [0.4, 0, 0, 0, 0, 0]]), where="pan")
    assert report.checked >= 23 and report.min_clearance_m > 0.0 and report.min_tcp_z_m > 0.2


def test_a_path_into_the_table_is_refused(checker):
    down = Q_LOOK + [0, 1.3, 0, 0, 0, 0]  # shoulder lift swings the arm down through the table
    with pytest.raises(ExecutionError, match="dive: .*(mm from the scene|outside the safe box)"):
        checker.check_path(np.array([Q_LOOK, down]), where="dive")


def test_joint_limits_are_checked_on_every_configuration(checker):
    beyond = Q_LOOK + [0, 0, 1.7, 0, 0, 0]  # elbow past 180 deg (and into the arm)
    with pytest.raises(ExecutionError, match="elbow: joint elbow would reach 180.4 deg"):
        checker.check_path(np.array([Q_LOOK, beyond]), where="elbow")
    spun = Q_LOOK + [0, 0, 0, 0, 0, 6.4]  # wrist 3 past 360 deg
    with pytest.raises(ExecutionError, match="joint wrist_3 would reach"):
        checker.check_path(np.array([Q_LOOK, spun]), where="spin")


def test_objects_in_the_way_count_and_the_handled_one_does_not(checker):
    from twin.objects import object_pose

    scene = checker.station.scene
    eggplant = scene.get("eggplant")
    X = object_pose(scene, eggplant)
    # Find a configuration whose TCP sits on the eggplant: IK-free, scan the shoulder lift.
    st, ctx = checker.station, checker.context
    best = None
    for pan in np.linspace(-1.2, 1.2, 25):
        for lift in np.linspace(0.0, 1.2, 25):
            q = Q_LOOK + [pan, lift, 0, 0, 0, 0]
            st.set_arm_q(ctx, q)
            d = np.linalg.norm(st.tcp_pose(ctx).translation() - X.translation())
            if best is None or d < best[0]:
                best = (d, q)
    assert best[0] < 0.06
    q = best[1]
    assert checker.clearance(q) < checker.clearance(q, ignore=frozenset({"eggplant"}))
