"""`twin calibrate hand-eye`: where the wrist D435 sits on the flange, from a ChArUco board.

In the twin (--sim) the board is drawn on the table, the station's D435 renders it from
each view, pixel noise is added to the detected corners, and the answer is scored
against the twin's own mount (translation_error_m, rotation_error_deg). On the real cell
(--robot-ip) it is a dry run unless --execute, with the same gates and confirmation as
`twin run --real`. --out writes the hand-eye file that `twin perceive --hand-eye` and
`twin run --real --hand-eye` read.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "calibrate", help="calibrate the wrist camera (hand-eye)", description=__doc__
    )
    sub = p.add_subparsers(dest="what", metavar="WHAT")
    h = sub.add_parser(
        "hand-eye",
        help="solve the D435's pose in the flange frame from views of a ChArUco board",
        description=__doc__,
    )
    where = h.add_mutually_exclusive_group()
    where.add_argument("--sim", action="store_true", help="calibrate in the twin")
    where.add_argument("--robot-ip", metavar="IP", help="calibrate on the real UR5e")
    h.add_argument("--poses", type=int, default=15, help="views of the board (default 15)")
    h.add_argument(
        "--noise-px",
        type=float,
        default=0.5,
        help="with --sim: Gaussian noise added to each detected corner, pixels (default 0.5)",
    )
    h.add_argument("--seed", type=int, default=0, help="seed of the tour (and --sim's noise)")
    h.add_argument("--intrinsics", action="store_true", help="also solve the pinhole intrinsics")
    h.add_argument("--out", type=Path, help="write the hand-eye file (X_FC YAML) here")
    h.add_argument(
        "--intrinsics-out", type=Path, help="with --intrinsics: write the intrinsics YAML here"
    )
    h.add_argument("--cell", type=Path, help="cell config YAML (default models/cell.yaml)")
    h.add_argument("--json", action="store_true", help="print the result as JSON")
    real = h.add_argument_group("real cell (with --robot-ip)")
    real.add_argument(
        "--execute", action="store_true", help="really move (default: a dry run that only checks)"
    )
    real.add_argument("--yes", action="store_true", help="do not ask before moving")
    real.add_argument(
        "--speed", type=float, default=0.25, help="fraction of the planned speed (default 0.25)"
    )
    real.add_argument("--camera-serial", help="the D435's serial number (default: the only one)")
    real.add_argument(
        "--scene",
        type=Path,
        help="what else stands on the table (obstacles), a scene file (docs/spec.md)",
    )
    real.add_argument("--log", type=Path, help="command log (default runs/calibrate-<time>.jsonl)")
    h.set_defaults(func=run)
    p.set_defaults(func=lambda args: _no_what(p))


def _no_what(parser) -> int:
    parser.print_help()
    return 2


def _check(args) -> None:
    from twin.errors import ConfigError

    if not args.sim and not args.robot_ip:
        raise ConfigError("give --sim (calibrate in the twin) or --robot-ip IP (the real cell)")
    if args.poses < 3:
        raise ConfigError(f"--poses {args.poses}: hand-eye needs at least 3 views (15 advised)")
    if not math.isfinite(args.noise_px) or args.noise_px < 0:
        raise ConfigError(f"--noise-px {args.noise_px}: give a non-negative number of pixels")
    if args.intrinsics_out and not args.intrinsics:
        raise ConfigError("--intrinsics-out needs --intrinsics")
    if args.robot_ip is None:
        for flag in ("execute", "yes", "camera_serial", "scene", "log"):
            if getattr(args, flag):
                raise ConfigError(f"--{flag.replace('_', '-')} is for the real cell (--robot-ip)")
    if args.execute and not args.out:
        raise ConfigError("--execute needs --out FILE: where to write the hand-eye file")


def _matrix_dict(M) -> dict:
    # The hand-eye file's own form: translation (m) and quaternion_wxyz.
    from pydrake.math import RotationMatrix

    q = RotationMatrix(M[:3, :3]).ToQuaternion()
    wxyz = [q.w(), q.x(), q.y(), q.z()]
    if wxyz[0] < 0:
        wxyz = [-v for v in wxyz]
    return {
        "translation": [round(float(v), 7) for v in M[:3, 3]],
        "quaternion_wxyz": [round(float(v), 7) for v in wxyz],
    }


def _write(args, solution, notes) -> list[str]:
    from twin.execution.hand_eye import save_hand_eye
    from twin.perception.camera import save_intrinsics

    written = []
    if args.out:
        save_hand_eye(args.out, solution.X_FC, notes=tuple(notes))
        written.append(str(args.out))
    if args.intrinsics_out:
        save_intrinsics(solution.intrinsics, args.intrinsics_out)
        written.append(str(args.intrinsics_out))
    return written


def _solution_dict(solution) -> dict:
    k = solution.intrinsics
    return {
        "X_FC": _matrix_dict(solution.X_FC),
        "views_used": solution.views,
        "corners": solution.corners,
        "reprojection_rms_px": round(solution.rms_px, 4),
        "intrinsics_solved": solution.intrinsics_solved,
        "intrinsics": {"fx": k.fx, "fy": k.fy, "cx": k.cx, "cy": k.cy},
    }


def run(args: argparse.Namespace) -> int:
    from twin.cell import load_cell_config

    _check(args)
    cell = load_cell_config(args.cell)
    if args.sim:
        return _run_sim(args, cell)
    return _run_real(args, cell)


def _run_sim(args, cell) -> int:
    from twin.calibration.sim import calibrate_in_twin

    r = calibrate_in_twin(
        cell,
        poses=args.poses,
        noise_px=args.noise_px,
        seed=args.seed,
        solve_intrinsics=args.intrinsics,
    )
    notes = [
        f"twin calibrate hand-eye --sim: {r.detected} views, {r.noise_px} px noise, seed "
        f"{r.seed}; {r.solution.rms_px:.3f} px RMS; off the twin's mount by "
        f"{r.translation_error_m * 1000:.3f} mm, {r.rotation_error_deg:.4f} deg"
    ]
    written = _write(args, r.solution, notes)
    out = {
        "mode": "sim",
        "translation_error_m": r.translation_error_m,
        "rotation_error_deg": r.rotation_error_deg,
        "opencv_translation_error_m": r.initial_translation_error_m,
        "opencv_rotation_error_deg": r.initial_rotation_error_deg,
        "poses": r.poses,
        "detected": r.detected,
        "noise_px": r.noise_px,
        "seed": r.seed,
        **_solution_dict(r.solution),
        "X_FC_true": _matrix_dict(r.X_FC_true),
        "intrinsics_error_px": r.intrinsics_error_px,
        "written": written,
        "cpu_s": round(r.cpu_s, 2),
    }
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(
            f"hand-eye in the twin: {r.detected}/{r.poses} views, {r.noise_px} px noise: "
            f"{r.translation_error_m * 1000:.2f} mm, {r.rotation_error_deg:.3f} deg from the "
            f"truth (OpenCV's Park alone: {r.initial_translation_error_m * 1000:.2f} mm, "
            f"{r.initial_rotation_error_deg:.3f} deg); {r.solution.rms_px:.2f} px RMS"
        )
        if r.intrinsics_error_px:
            print(
                "intrinsics off by "
                + ", ".join(f"{k} {v:+.2f}" for k, v in r.intrinsics_error_px.items())
                + " px"
            )
        for path in written:
            print(f"wrote {path}")
    return 0


def _run_real(args, cell) -> int:
    from datetime import UTC, datetime

    from twin.calibration.real import calibrate_on_cell
    from twin.commands.real_run import terminal_confirm
    from twin.commands.run import report
    from twin.errors import CameraError
    from twin.execution.real import DEFAULT_LOG_DIR, RealOptions
    from twin.scene import Scene, Workspace, load_scene

    stamp = datetime.now(UTC).strftime("%Y%m%d-%H%M%S")
    options = RealOptions(
        robot_ip=args.robot_ip,
        execute=args.execute,
        yes=args.yes,
        speed=args.speed,
        log=args.log or DEFAULT_LOG_DIR / f"calibrate-{stamp}.jsonl",
    )
    scene = load_scene(args.scene) if args.scene else Scene("calibration", Workspace(), ())
    camera = None
    if args.execute:
        from twin.perception.realsense import CaptureOptions, LiveD435

        camera = LiveD435(CaptureOptions(serial=args.camera_serial))
        try:
            camera.open()
        except CameraError as e:
            raise CameraError(f"calibration needs the wrist D435: {e}") from None
    try:
        r = calibrate_on_cell(
            options,
            cell=cell,
            scene=scene,
            camera=camera,
            poses=args.poses,
            seed=args.seed,
            solve_intrinsics=args.intrinsics,
            report=report,
            confirm=terminal_confirm(),
        )
    finally:
        if camera is not None:
            camera.close()
    return _report_real(args, r)


def _report_real(args, r) -> int:
    out: dict = {"mode": "real", "executed": r.executed, "poses": len(r.tour.qs)}
    if r.solution is not None:
        notes = [
            f"twin calibrate hand-eye on {args.robot_ip}: {r.detected} views, "
            f"{r.solution.rms_px:.3f} px RMS"
        ]
        out.update(_solution_dict(r.solution), detected=r.detected)
        out["written"] = _write(args, r.solution, notes)
    out["log"] = str(r.log_path)
    if args.json:
        print(json.dumps(out, indent=2))
    elif r.solution is not None:
        t = r.solution.X_FC[:3, 3]
        print(
            f"hand-eye: X_FC translation ({t[0]:.4f}, {t[1]:.4f}, {t[2]:.4f}) m from "
            f"{r.detected} views, {r.solution.rms_px:.2f} px RMS"
        )
        for path in out["written"]:
            print(f"wrote {path}")
    else:
        print(f"dry run: {len(r.tour.qs)} views planned and checked; add --execute to calibrate")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(1)
