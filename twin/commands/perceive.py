"""`twin perceive`: wrist D435 images -> the observed objects (a SPEC `state` list).

Without --image it renders the twin of --scene from the look pose; with --image/--depth
it observes a real capture (uint16 millimetre depth aligned to colour); with --live it
captures one from the attached D435 (pyrealsense2).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "perceive",
        help="observe the tabletop from the wrist camera (rendered twin or a real capture)",
        description=__doc__,
    )
    p.add_argument("--scene", type=Path, help="the twin's scene YAML (rendered, and the prior)")
    p.add_argument("--image", type=Path, help="real capture: colour PNG/JPEG")
    p.add_argument("--depth", type=Path, help="real capture: depth PNG, uint16 millimetres")
    p.add_argument("--intrinsics", type=Path, help="real capture: rs2_intrinsics-style YAML")
    p.add_argument(
        "--live",
        action="store_true",
        help="capture from the attached wrist D435 (colour + depth aligned, its own intrinsics)",
    )
    p.add_argument("--serial", help="with --live: the D435's serial number (default: the only one)")
    p.add_argument(
        "--camera-pose",
        type=Path,
        help="X_TC YAML (matrix or translation + rpy_deg); default: look pose",
    )
    p.add_argument(
        "--hand-eye",
        type=Path,
        help="YAML of the camera pose in the UR5e flange tool0 (X_FC); with --joints",
    )
    p.add_argument(
        "--joints",
        help="6 joint angles of the capture in degrees, comma-separated; write --joints=-10,... "
        "when the first is negative (default look_q)",
    )
    p.add_argument("--cell", type=Path, help="cell config YAML (default models/cell.yaml)")
    p.add_argument("--segmenter", choices=("depth", "sam"), default="depth")
    p.add_argument("--sam-checkpoint", type=Path, help="SAM weights, e.g. sam_vit_b_01ec64.pth")
    p.add_argument("--sam-model", default="vit_b", help="SAM model type (vit_b, vit_l, vit_h)")
    p.add_argument("--labeller", choices=("twin", "clip"), default="twin")
    p.add_argument("--clip-model", default="ViT-B-32", help="open_clip architecture")
    p.add_argument("--clip-pretrained", help="CLIP weights file or open_clip tag")
    p.add_argument("--objects", help="candidate names for CLIP, comma-separated (plus 'others')")
    p.add_argument(
        "--save-images", type=Path, help="write rgb.png, depth.png, intrinsics.yaml here"
    )
    p.add_argument(
        "--save-scene", type=Path, help="write the observed scene as a scene file (docs/spec.md)"
    )
    p.add_argument(
        "--json",
        action="store_true",
        help="print the observed objects as a `state` list (docs/spec.md)",
    )
    p.add_argument(
        "--details",
        action="store_true",
        help="with --json: print {state, missing, warnings, segments, observed, camera_position}",
    )
    p.set_defaults(func=run)


def _joints(text: str | None, cell):
    import numpy as np

    from twin.errors import ConfigError

    if text is None:
        return np.asarray(cell.look_q, float)
    try:
        q = [math.radians(float(v)) for v in text.split(",")]
    except ValueError:
        raise ConfigError(
            f"--joints must be 6 comma-separated angles in degrees, got '{text}'"
        ) from None
    if len(q) != 6:
        raise ConfigError(f"--joints needs 6 angles, got {len(q)}")
    return np.asarray(q)


def _make_segmenter(args):
    from twin.errors import ConfigError
    from twin.perception.segment import DepthSegmenter, SamSegmenter

    if args.segmenter == "sam":
        return SamSegmenter(args.sam_checkpoint, args.sam_model)
    if args.sam_checkpoint is not None:
        raise ConfigError("--sam-checkpoint needs --segmenter sam")
    return DepthSegmenter()


def _make_labeller(args):
    from twin.errors import ConfigError
    from twin.perception.label import ClipLabeller, TwinLabeller

    if args.labeller == "clip":
        if not args.clip_pretrained:
            raise ConfigError(
                "--labeller clip needs --clip-pretrained PATH_OR_TAG (the CLIP weights); "
                "or use --labeller twin, which needs none"
            )
        return ClipLabeller(args.clip_model, args.clip_pretrained)
    return TwinLabeller()


def _check_args(args: argparse.Namespace) -> str:
    # Which source the command observes: "render", "files" or "live".
    from twin.errors import ConfigError

    if args.details and not args.json:
        raise ConfigError(
            "--details adds to the JSON output: use --json --details (the text form already "
            "marks what was not seen, and prints the warnings)"
        )
    files = args.image is not None or args.depth is not None or args.intrinsics is not None
    if args.live and files:
        raise ConfigError("--live captures from the camera; leave out --image/--depth/--intrinsics")
    if args.serial is not None and not args.live:
        raise ConfigError("--serial chooses the camera for --live; add --live")
    if not files and not args.live and args.scene is None:
        raise ConfigError(
            "give --scene FILE (render the twin), --image RGB --depth DEPTH (a capture) "
            "or --live (the attached D435)"
        )
    if files and (args.image is None or args.depth is None or args.intrinsics is None):
        raise ConfigError(
            "a real capture needs --image RGB.png, --depth DEPTH.png and --intrinsics FILE"
        )
    if args.camera_pose is not None and args.hand_eye is not None:
        raise ConfigError("give --camera-pose or --hand-eye, not both")
    if args.save_images is not None and args.live is False and files:
        raise ConfigError(
            "--save-images writes the rendered twin or the live capture; it needs --scene "
            "without --image, or --live"
        )
    if args.objects and args.labeller != "clip":
        raise ConfigError("--objects names CLIP's candidates; add --labeller clip")
    return "live" if args.live else ("files" if files else "render")


def _observe_rendered(args, prior, cell, segmenter, labeller, candidates):
    from twin.perception.observe import observe_images, observe_scene

    observation = observe_scene(prior, cell=cell, segmenter=segmenter, labeller=labeller)
    if candidates is not None:
        observation = observe_images(
            observation.images.rgb,
            observation.images.depth,
            observation.intrinsics,
            observation.X_TC,
            prior=prior,
            segmenter=segmenter,
            labeller=labeller,
            candidates=candidates,
        )
    return observation, observation.images


def _capture_pose(args, cell, shape):
    # X_TC of a real capture, and the robot's own pixels where the twin can draw them.
    from twin.perception.camera import load_camera_pose, pose_to_matrix
    from twin.perception.render import render_station, robot_mask
    from twin.scene import Scene, Workspace
    from twin.station import build_station

    if args.camera_pose is not None:
        return load_camera_pose(args.camera_pose), None
    station = build_station(Scene("capture", Workspace(), ()), cell=cell, camera=True)
    context = station.create_default_context()
    station.set_arm_q(context, _joints(args.joints, cell))
    if args.hand_eye is not None:
        X_FC = load_camera_pose(args.hand_eye)
        X_TF = pose_to_matrix(station.tool0_frame.CalcPoseInWorld(station.plant_context(context)))
        return X_TF @ X_FC, None
    rendered = render_station(station, context)
    ignore = robot_mask(station, rendered) if rendered.rgb.shape[:2] == shape else None
    return pose_to_matrix(station.camera_pose(context)), ignore


def _live_capture(args):
    # One settled capture from the attached D435, as the images perception takes.
    from twin.perception.realsense import CaptureOptions, capture_frames
    from twin.perception.render import RenderedImages

    frames = capture_frames(CaptureOptions(serial=args.serial))
    return frames, RenderedImages(
        rgb=frames.rgb,
        depth=frames.depth_m,
        label=None,
        label_ids={},
        intrinsics=frames.intrinsics,
        X_TC=None,
    )


def _observe_capture(args, source, prior, cell, segmenter, labeller, candidates):
    from dataclasses import replace

    from twin.perception.camera import load_intrinsics
    from twin.perception.observe import observe_images
    from twin.perception.render import load_capture

    images = None
    if source == "live":
        frames, images = _live_capture(args)
        rgb, depth, intrinsics = frames.rgb, frames.depth_m, frames.intrinsics
    else:
        intrinsics = load_intrinsics(args.intrinsics)
        rgb, depth = load_capture(args.image, args.depth, intrinsics)
    X_TC, ignore = _capture_pose(args, cell, depth.shape)
    observation = observe_images(
        rgb,
        depth,
        intrinsics,
        X_TC,
        prior=prior,
        segmenter=segmenter,
        labeller=labeller,
        candidates=candidates,
        ignore=ignore,
    )
    if images is not None:
        images = replace(images, X_TC=observation.X_TC)
    return observation, images


def _print_observation(args, observation) -> None:
    import numpy as np

    if args.json and not args.details:
        # SPEC: the observed objects as a `state` list; what a person should know goes to
        # stderr, as in the text form.
        print(json.dumps(observation.scene.to_state(), indent=2))
    elif args.json:
        out = {
            "state": observation.scene.to_state(),
            "missing": list(observation.missing),
            "not_seen": [
                {
                    "id": n.id,
                    "reason": n.reason,
                    "expected": n.expected.to_list(),
                    "on": n.on,
                    "z": round(n.z, 4),
                    "under": n.under,
                }
                for n in observation.not_seen
            ],
            "warnings": list(observation.warnings),
            "segments": len(observation.segments),
            "observed": [
                {
                    "id": o.id,
                    "known": o.known,
                    "seen": o.segment is not None,
                    "shape_estimate": o.shape_estimate,
                    "cut_by_border": o.cut_by_border,
                    "z": round(o.z, 4),
                    "hidden_under": o.hidden_under,
                }
                for o in observation.objects
            ],
            "camera_position": [round(float(v), 4) for v in np.asarray(observation.X_TC)[:3, 3]],
        }
        print(json.dumps(out, indent=2))
        return
    else:
        z = {o.id: o.z for o in observation.objects}
        under = {o.id: o.hidden_under for o in observation.objects if o.hidden_under}
        for o in observation.scene.objects:
            x, y, yaw = o.pose.to_list()
            where = f" on {o.on} (bottom {z.get(o.id, 0.0) * 1000:.0f} mm up)" if o.on else ""
            seen = "" if o.id not in observation.missing else "  (not seen: kept from the twin)"
            if o.id in under:
                seen = f"  (hidden under {under[o.id]}: kept from the twin)"
            print(
                f"{o.id:14s} {o.label:12s} {o.shape:9s} "
                f"{o.size[0] * 1000:5.0f} x {o.size[1] * 1000:4.0f} x {o.size[2] * 1000:4.0f} mm "
                f"at ({x:+.3f}, {y:+.3f}) {yaw:+6.1f} deg{where}{seen}"
            )
    for w in observation.warnings:
        print(f"warning: {w}", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    from twin.cell import load_cell_config
    from twin.perception.render import save_images
    from twin.scene import load_scene, save_scene

    source = _check_args(args)
    candidates = [w.strip() for w in args.objects.split(",") if w.strip()] if args.objects else None
    prior = load_scene(args.scene) if args.scene is not None else None
    cell = load_cell_config(args.cell)
    segmenter = _make_segmenter(args)
    labeller = _make_labeller(args)
    if source == "render":
        observation, images = _observe_rendered(args, prior, cell, segmenter, labeller, candidates)
    else:
        observation, images = _observe_capture(
            args, source, prior, cell, segmenter, labeller, candidates
        )
    if args.save_images is not None:
        save_images(images, args.save_images)
    if args.save_scene is not None:
        save_scene(observation.scene, args.save_scene)
    _print_observation(args, observation)
    return 0
