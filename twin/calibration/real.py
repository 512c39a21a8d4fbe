"""Hand-eye calibration on the real cell, every move through ``twin run --real``'s gates.

A dry run (the default) reads where the arm stands, plans the tour around where the
board should lie (``calibration_board`` in models/cell.yaml) and checks every move
(joint limits, the TCP box, clearance to the table and the scene's objects) without
sending anything. With ``execute``: the arm goes to the look pose (asked first), the
camera finds the board there, the tour is planned around where it was seen and checked,
the whole tour is asked once, then each view is one gated move; at each view the arm's
actual joints (read back over RTDE) and a capture make one view. The tour ends back at
the look pose; the solution is written only when it solves with a small residual.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from twin.calibration.board import board_pose_on_table, detect_board, make_board
from twin.calibration.solve import HandEyeSolution, View, board_pose_in_camera, solve_hand_eye
from twin.calibration.tour import Tour, plan_tour
from twin.errors import CalibrationError
from twin.motion.paths import plan_path
from twin.perception.camera import intrinsics_from_cell
from twin.result import PlanResult
from twin.station import build_station


@dataclass(frozen=True, eq=False)
class RealCalibration:
    """What a calibration on the cell did."""

    # Whether the arm moved (False: a dry run).
    executed: bool
    # The tour planned (and checked).
    tour: Tour
    # The solution (None for a dry run).
    solution: HandEyeSolution | None
    # Views in which the board was detected.
    detected: int
    # The command log.
    log_path: Any


def _tour_plan(tour: Tour, station):
    """The tour as one MotionPlan (a move per view, and back to the look pose)."""
    # Imported here for start-up time: it loads pydrake.
    from twin.motion.timing import time_path
    from twin.motion.types import MotionPlan, MoveCommand, PickPlace

    moves = []
    for k, path in enumerate(tour.paths):
        name = f"to calibration view {k + 1}" if k < len(tour.qs) else "back to the look pose"
        segment = time_path(list(path), name=name)
        moves.append(PickPlace("", None, (), (MoveCommand(segment),), None))
    result = PlanResult("calibrate hand-eye", "ok", None, initial=station.scene)
    return MotionPlan(start_q=np.asarray(tour.paths[0][0]), picks=tuple(moves), plan_result=result)


def _with_return(tour: Tour, station) -> Tour:
    # Append the checked move from the last view back to the look pose.
    # Imported here for start-up time: it loads pydrake.
    from twin.motion.model import CollisionModel

    model = CollisionModel(station)
    model.configure(station.scene, opening=station.cell.gripper.max_opening_m)
    lower, upper = model.joint_limits()
    look = np.asarray(station.cell.look_q, float)
    path = plan_path(tour.qs[-1], look, is_free=model.is_free, lower=lower, upper=upper)
    if path is None:
        raise CalibrationError("no collision-free move from the last view back to the look pose")
    return replace(tour, paths=(*tour.paths, tuple(path.waypoints)))


def calibrate_on_cell(
    options,
    *,
    cell,
    scene,
    camera,
    poses: int = 15,
    seed: int = 0,
    solve_intrinsics: bool = False,
    report: Callable[[str], None] | None = None,
    confirm: Callable[[str], bool] | None = None,
    control_factory=None,
    receive_factory=None,
) -> RealCalibration:
    """Dry-run or run the calibration on the real cell (see the module doc).

    Args:
        options: twin.execution.real.RealOptions (robot address, execute, yes, speed, log).
        scene: What stands on the table besides the board (obstacles).
        camera: Has ``capture()`` -> frames with rgb and intrinsics (the live D435); may
            be None for a dry run.

    Raises:
        ExecutionError: a move was refused or failed, or not confirmed.
        CalibrationError: the board is not seen, too few views, or the solve failed.
    """
    # Imported here for start-up time: it loads pydrake.
    from twin.execution.real import (
        at_look_pose,
        look_move,
        read_arm_q,
        run_real,
    )

    report = report or (lambda line: None)
    board = make_board(cell.calibration_board)
    station = build_station(scene, cell=cell)
    context = station.create_default_context()
    q = read_arm_q(options, receive_factory=receive_factory)

    def flange(q_arm) -> np.ndarray:
        station.set_arm_q(context, q_arm)
        return station.tool0_frame.CalcPoseInWorld(station.plant_context(context)).GetAsMatrix4()

    pc = station.plant_context(context)
    X_FC_nominal = station.camera_frame.CalcPose(pc, station.tool0_frame).GetAsMatrix4()
    K = intrinsics_from_cell(cell)
    gates = dict(
        station=station,
        report=report,
        confirm=confirm,
        meshcat=None,
        control_factory=control_factory,
        receive_factory=receive_factory,
    )
    if not options.execute:
        # Where the board should lie; the executed run re-plans around where it is seen.

        X_TB = board_pose_on_table(cell.calibration_board)
        tour = _with_return(
            plan_tour(station, X_TB, views=poses, q_start=q, intrinsics=K, seed=seed), station
        )
        plan = _tour_plan(tour, station)
        done = run_real(options, plan_result=plan.plan_result, motion_plan=plan, **gates)
        report(f"dry run: the tour of {poses} views and the way back checked; nothing moved")
        return RealCalibration(False, tour, None, 0, done.log_path)
    if camera is None:
        raise CalibrationError("calibration needs the wrist camera: none is attached")
    if not at_look_pose(station, q):
        report("twin calibrate: going to the look pose first, to find the board")
        move = look_move(station, q)
        run_real(options, plan_result=move.plan_result, motion_plan=move, **gates)
        q = read_arm_q(options, receive_factory=receive_factory)
    frames = camera.capture()
    K = frames.intrinsics
    seen = detect_board(board, frames.rgb)
    X_CB = board_pose_in_camera(seen, K) if seen is not None else None
    if X_CB is None:
        raise CalibrationError(
            "the board is not seen from the look pose; lay it in view (calibration_board."
            "center_xy in models/cell.yaml) and run again"
        )
    X_TB = flange(q) @ X_FC_nominal @ X_CB
    tour = _with_return(
        plan_tour(station, X_TB, views=poses, q_start=q, intrinsics=K, seed=seed), station
    )
    whole = _tour_plan(tour, station)
    # The whole tour through the gates once (nothing moves), then one question.
    run_real(
        replace(options, execute=False),
        plan_result=whole.plan_result,
        motion_plan=whole,
        **gates,
    )
    # Imported here for start-up time: it loads pydrake.
    from twin.execution.real import _ask

    _ask(
        options,
        confirm,
        f"About to move the real UR5e through {len(tour.qs)} calibration views and back at "
        f"{options.speed:.0%} speed. Keep a hand on the e-stop. Type 'yes' to go: ",
    )
    confirmed = replace(options, yes=True)
    views: list[View] = []
    log_path = None
    for k, pick in enumerate(whole.picks):
        one = replace(whole, start_q=pick.segments[0].start_q, picks=(pick,))
        done = run_real(confirmed, plan_result=whole.plan_result, motion_plan=one, **gates)
        log_path = done.log_path
        if k >= len(tour.qs):
            break  # the way back
        q_view = read_arm_q(options, receive_factory=receive_factory)
        frames = camera.capture()
        seen = detect_board(board, frames.rgb)
        report(
            f"view {k + 1}/{len(tour.qs)}: "
            + (f"{seen.count} corners" if seen is not None else "board not found")
        )
        if seen is not None:
            views.append(View(X_TF=flange(q_view), board=seen))
    solution = solve_hand_eye(views, K, solve_intrinsics=solve_intrinsics)
    return RealCalibration(True, tour, solution, len(views), log_path)
