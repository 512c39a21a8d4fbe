"""`twin run --real`'s camera steps: the look at the start and the closed loop's camera.

On the real cell the arm goes to the look pose first (with --execute; a dry run moves
nothing, so it looks only when the arm already stands there) and the live D435 capture
becomes the observed scene, with the scene file as the prior (ids, labels). Without a
camera (none attached, busy, or --no-look) the scene is the file's, the plan runs open
loop and nothing is remembered: nobody looked at the table afterwards.
"""

from __future__ import annotations

import sys


def terminal_confirm():
    """A confirmation typed at the terminal, or None when there is no terminal to ask."""
    if sys.stdin is None or not sys.stdin.isatty():
        return None

    def confirm(question: str) -> bool:
        print(question, end="", file=sys.stderr, flush=True)
        return sys.stdin.readline().strip().lower() == "yes"

    return confirm


def check_camera_library(args) -> None:
    """A camera asked for by serial needs pyrealsense2: say what to install before anything.

    Raises:
        ConfigError: pyrealsense2 cannot be loaded (one line naming what to install).
    """
    if args.no_look or not args.camera_serial:
        return
    from twin.errors import ConfigError
    from twin.perception.realsense import realsense_missing

    try:
        import pyrealsense2  # noqa: F401
    except ImportError as e:
        raise ConfigError(f"--camera-serial {args.camera_serial}: {realsense_missing(e)}") from None


def open_camera(args):
    """The opened live D435, or (None, why not) when there is none to use."""
    if args.no_look:
        return None, "--no-look: the scene is the file's and nobody looks after each move"
    from twin.errors import CameraError

    try:
        from twin.perception.realsense import CaptureOptions, LiveD435

        camera = LiveD435(CaptureOptions(serial=args.camera_serial))
        camera.open()
    except CameraError as e:
        return None, (
            f"no camera: {e}; the scene is the file's, the run is open loop (no look after "
            "each move) and --execute refuses unless --no-look says so"
        )
    return camera, None


def real_camera(camera, options, cell, arm_q):
    """The closed loop's camera on the real cell (pose from the arm's joints, hand-eye)."""
    from twin.execution.real import load_hand_eye
    from twin.execution.real_camera import RealCamera

    X_FC = load_hand_eye(options.hand_eye) if options.hand_eye else None
    return RealCamera(camera, arm_q=arm_q, cell=cell, X_FC=X_FC)


def look_at_start(args, options, *, cell, scene, q, camera, report, confirm):
    """(observed scene, perceived, notes, arm joints) after the first look.

    Raises:
        ExecutionError: moving to the look pose was refused or failed.
    """
    from twin.execution.real import at_look_pose, look_move, read_arm_q, run_real
    from twin.station import build_station

    if camera is None:
        return scene, False, [], q
    station = build_station(scene, cell=cell)
    if not at_look_pose(station, q):
        if not options.execute:
            return (
                scene,
                False,
                [
                    "the arm is not at the look pose and a dry run moves nothing: the scene "
                    "is the file's (--execute goes to the look pose first and looks)"
                ],
                q,
            )
        report("twin run --real: going to the look pose first")
        move = look_move(station, q)
        run_real(
            options,
            plan_result=move.plan_result,
            motion_plan=move,
            station=station,
            report=report,
            confirm=confirm,
            meshcat=None,
        )
        q = read_arm_q(options)
    from twin.perception.observe import observe_images

    capture = real_camera(camera, options, cell, lambda: q).capture()
    observation = observe_images(
        capture.rgb,
        capture.depth,
        capture.intrinsics,
        capture.X_TC,
        prior=scene,
        ignore=capture.ignore,
        name=scene.name,
    )
    return observation.scene, True, list(observation.warnings), q


def wait_for_a_look(done, report) -> None:
    """Keep a dry run's Meshcat up until the user has looked (it lives with this process)."""
    if not done.executed and done.started_view and terminal_confirm() is not None:
        report("press Enter to close the Meshcat view")
        sys.stdin.readline()
