"""`twin show`: draw the cell and a scene in Meshcat (and optionally save a static page)."""

from __future__ import annotations

import argparse
import time

# Frames of the recorded home -> look -> home animation, and their spacing.
ANIMATION_FRAMES = 25
FRAME_DT = 0.04


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "show",
        help="draw the cell and a scene in Meshcat",
        description=(
            "Build the twin of a scene and draw it in Meshcat: the arm moves from home_q "
            "to look_q (the camera's view of the workspace) and back. Serves until Ctrl-C "
            "unless --no-wait or --wait is given."
        ),
    )
    parser.add_argument("--scene", required=True, help="scene YAML file (format: docs/spec.md)")
    parser.add_argument("--cell", default=None, help="cell config YAML (default models/cell.yaml)")
    parser.add_argument("--html", default=None, help="also save a static HTML page here")
    parser.add_argument("--port", type=int, default=None, help="Meshcat port (default: first free)")
    wait = parser.add_mutually_exclusive_group()
    wait.add_argument(
        "--wait", type=float, default=None, metavar="SECONDS", help="serve this long, then exit"
    )
    wait.add_argument("--no-wait", action="store_true", help="return at once")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from twin.cell import load_cell_config
    from twin.errors import ConfigError
    from twin.input_limits import check_output_file
    from twin.scene import load_scene
    from twin.station import build_station
    from twin.viz import (
        animate_joints,
        draw_camera_view,
        draw_workspace,
        frame_cell,
        publish,
        save_static_html,
        start_meshcat,
        start_recording,
        stop_and_save,
    )

    if args.wait is not None and args.wait < 0:
        raise ConfigError("--wait must be 0 or more seconds")
    if args.html:
        check_output_file(args.html, option="--html")
    scene = load_scene(args.scene)
    cell = load_cell_config(args.cell)
    meshcat = start_meshcat(port=args.port)
    station = build_station(scene, cell=cell, meshcat=meshcat)
    frame_cell(meshcat, cell)  # this cell's table and arm, not the default one's
    context = station.create_default_context()
    draw_workspace(meshcat, scene.workspace)

    home, look = cell.home(), cell.look()
    s = np.linspace(0.0, 1.0, ANIMATION_FRAMES)[:, None]
    path = np.vstack([home + s * (look - home), look + s * (home - look)])
    start_recording(station)
    animate_joints(station, context, path, dt=FRAME_DT)
    stop_and_save(station)
    station.set_arm_q(context, look)
    draw_camera_view(station, context)
    publish(station, context)

    seconds = 0.0 if args.no_wait else args.wait
    drawn = f"twin show: {scene.name} ({len(scene.objects)} objects)"
    if seconds == 0.0:
        # The server stops as the command returns: its URL would be dead when read.
        print(f"{drawn}; the Meshcat server closed as twin show returned", end="")
        print(
            ": open the saved page"
            if args.html
            else ": --html FILE saves a page that "
            "plays without it, --wait SECONDS keeps the server up"
        )
    else:
        print(f"{drawn} at {meshcat.web_url()}")
    if args.html:
        save_static_html(meshcat, args.html)
        print(f"twin show: saved {args.html}")
    try:
        if seconds is None:
            print("twin show: serving; Ctrl-C to stop")
            while True:
                time.sleep(1.0)
        elif seconds > 0:
            time.sleep(seconds)
    except KeyboardInterrupt:
        pass
    return 0
