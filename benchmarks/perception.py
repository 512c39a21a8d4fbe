"""Perception accuracy and speed on rendered scenes (the examples plus random layouts).

Each scene is rendered by the simulated D435 and observed with the depth segmenter and
no prior (so identities come from nothing); observed objects are matched to the truth by
Hungarian assignment on centre distance (gate 3 cm). Reported per view: centroid error,
yaw error for elongated objects (length/width > 1.5), size error (length, width, height),
found / phantom counts, and the depth segmenter's milliseconds per 640x480 frame.

Views: "overview" (a camera straight above the table seeing the whole workspace),
"look" (the wrist camera at the cell's look_q, the robot self-filtered; it may hide part of
the workspace), and "overview+noise" (Gaussian depth noise, 1.5 mm sigma).

    .venv/bin/python benchmarks/perception.py --random 20 --seed 0

`--layout flat` draws flat things on flat supports (a phone on a notebook, a coaster on a
tray: perception_scenes.flat_scene), the case of issue 23.

`--layout dense` draws crowded layouts instead (perception_scenes.py: pairs 0.5-2 cm apart,
things on a plate or tray, small blocks stacked on larger ones), from a dev or a test split
of seeds; the examples are left out. Found counts objects the view can see (for "look",
the robot and the camera's field of view hide some).

    .venv/bin/python benchmarks/perception.py --layout dense --split test --random 100
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")
os.environ.setdefault("HF_HUB_OFFLINE", "1")

import numpy as np  # noqa: E402

# Objects random layouts draw from: (label, shape, size, support).
CATALOG = [
    ("eggplant", "ellipsoid", (0.20, 0.07, 0.06), False),
    ("carrot", "ellipsoid", (0.17, 0.04, 0.04), False),
    ("potato", "ellipsoid", (0.09, 0.06, 0.05), False),
    ("pineapple", "cylinder", (0.10, 0.10, 0.20), False),
    ("plate", "cylinder", (0.22, 0.22, 0.02), True),
    ("box", "box", (0.12, 0.06, 0.05), False),
    ("cube", "box", (0.06, 0.06, 0.06), False),
    ("can", "cylinder", (0.07, 0.07, 0.12), False),
]


def random_scene(rng: np.random.Generator, n: int, index: int):
    """n catalogue objects at random non-overlapping poses (1 cm apart) in the workspace."""
    from twin.scene import ObjectState, Pose2, Scene, Workspace, overlaps

    ws = Workspace()
    objects: list[ObjectState] = []
    counts: dict[str, int] = {}
    with_plate = rng.random() < 0.6
    for attempt in range(400):
        if len(objects) == n:
            break
        pick = 4 if (with_plate and attempt == 0) else rng.integers(len(CATALOG))
        label, shape, size, support = CATALOG[pick]
        if support and any(o.support for o in objects):
            continue
        counts[label] = counts.get(label, 0) + 1
        pose = Pose2(
            rng.uniform(-ws.size_x / 2 + 0.06, ws.size_x / 2 - 0.06),
            rng.uniform(-ws.size_y / 2 + 0.06, ws.size_y / 2 - 0.06),
            rng.uniform(-math.pi / 2, math.pi / 2),
        )
        color = tuple(float(c) for c in rng.uniform(0.2, 0.9, 3))
        obj = ObjectState(
            f"{label}_{counts[label]}", label, shape, size, pose, support, None, color
        )
        grown = ObjectState("g", "g", shape, (size[0] + 0.02, size[1] + 0.02, size[2]), pose)
        if ws.contains(obj) and not any(overlaps(grown, o) for o in objects):
            objects.append(obj)
        else:
            counts[label] -= 1
    plates = [o for o in objects if o.support]
    if plates and rng.random() < 0.8:
        # Something small on the plate, as after "put X on the plate".
        plate = plates[0]
        label, shape, size, _ = CATALOG[[2, 5, 6][rng.integers(3)]]
        reach = plate.size[0] / 2 - max(size[:2]) / 2 - 0.01
        r, t = rng.uniform(0, max(reach, 0.0)), rng.uniform(0, 2 * math.pi)
        pose = Pose2(
            plate.pose.x + r * math.cos(t), plate.pose.y + r * math.sin(t), rng.uniform(-1.5, 1.5)
        )
        color = tuple(float(c) for c in rng.uniform(0.2, 0.9, 3))
        objects.append(
            ObjectState(f"{label}_on_plate", label, shape, size, pose, False, plate.id, color)
        )
    return Scene(f"random_{index}", ws, tuple(objects))


def perturbed(scene, rng: np.random.Generator):
    """The scene as a twin that is slightly wrong believes it: up to 2 cm and 10 deg off."""
    from twin.scene import Pose2

    return scene.replaced(
        *[
            o.moved(
                Pose2(
                    o.pose.x + rng.uniform(-0.02, 0.02),
                    o.pose.y + rng.uniform(-0.02, 0.02),
                    o.pose.yaw + math.radians(rng.uniform(-10, 10)),
                ),
                on=o.on,
            )
            for o in scene.objects
        ]
    )


def _yaw_err(a: float, b: float) -> float:
    d = math.degrees(a - b) % 180.0
    return min(d, 180.0 - d)


def visible_ids(images, ignore, *, min_px: int = 150) -> set[str]:
    """Ids of the objects with at least min_px pixels in view (not hidden by the robot)."""
    label = images.label if ignore is None else np.where(ignore, -1, images.label)
    values, counts = np.unique(label, return_counts=True)
    return {
        images.label_ids[int(v)]
        for v, c in zip(values, counts, strict=True)
        if int(v) in images.label_ids and c >= min_px
    }


def evaluate(truth, observed, stats: dict, visible: set[str] | None = None) -> None:
    """Match observed objects to the truth and accumulate errors into stats."""
    from scipy.optimize import linear_sum_assignment

    t = [a for a in truth.objects if visible is None or a.id in visible]
    o = list(observed.objects)
    cost = np.full((len(t), len(o)), 1e6)
    for i, a in enumerate(t):
        for j, b in enumerate(o):
            d = math.hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y)
            if d < 0.03:
                cost[i, j] = d
    pairs = (
        [(i, j) for i, j in zip(*linear_sum_assignment(cost), strict=True) if cost[i, j] < 1e6]
        if t and o
        else []
    )
    stats["objects"] += len(t)
    stats["found"] += len(pairs)
    stats["phantoms"] += len(o) - len(pairs)
    size_ok = {}
    for i, j in pairs:
        a, b = t[i], o[j]
        stats["centroid_mm"].append(1000 * math.hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y))
        if a.size[0] > 1.5 * a.size[1]:
            stats["yaw_deg"].append(_yaw_err(a.pose.yaw, b.pose.yaw))
        la, wa = max(a.size[:2]), min(a.size[:2])
        lb, wb = max(b.size[:2]), min(b.size[:2])
        stats["size_mm"].append(1000 * max(abs(la - lb), abs(wa - wb), abs(a.size[2] - b.size[2])))
        size_ok[i] = stats["size_mm"][-1] <= 10
        stats["z_mm"].append(1000 * abs(truth.base_height(a) - observed.base_height(b)))
        stats["shape_ok"] += int(a.shape == b.shape)
        # Support: the observed one must be the truth's (matched by position).
        if a.on is not None or b.on is not None:
            stats["stacked"] += int(a.on is not None)
            sup = next((t[k] for k, m in pairs if o[m].id == b.on), None)
            stats["on_ok"] += int(a.on is not None and sup is not None and sup.id == a.on)
    for i, a in enumerate(t):
        row = stats["kinds"].setdefault(kind_of(truth, a), [0, 0, 0])
        row[0] += 1
        row[1] += int(i in size_ok)
        row[2] += int(size_ok.get(i, False))


def kind_of(scene, obj) -> str:
    """on support / stacked (on another object) / under something / on the table."""
    if obj.on is not None:
        return "on a support" if scene.get(obj.on).support else "stacked"
    if any(o.on == obj.id for o in scene.objects):
        return "under something"
    return "on the table"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--random", type=int, default=20, help="random layouts (2 to 6 objects)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--layout",
        choices=("sparse", "dense", "flat"),
        default="sparse",
        help="sparse: the examples plus layouts 1 cm apart; dense: perception_scenes.py; "
        "flat: flat things on flat supports (perception_scenes.flat_scene)",
    )
    parser.add_argument(
        "--split", choices=("dev", "test"), default="dev", help="dense: which seeds"
    )
    parser.add_argument("--views", default="overview,overview+noise,look")
    parser.add_argument(
        "--without-stacks",
        action="store_true",
        help="dense: leave out the scenes with an object on a non-support (a stack)",
    )
    args = parser.parse_args(argv)

    from twin.cell import load_cell_config
    from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
    from twin.perception.observe import observe_images
    from twin.perception.render import render_scene, render_station, robot_mask
    from twin.perception.segment import DepthSegmenter
    from twin.scene import load_scene
    from twin.station import build_station

    cell = load_cell_config()
    intr = intrinsics_from_cell(cell)
    X_over = overview_camera_pose(intr)
    rng = np.random.default_rng(args.seed)
    if args.layout == "dense":
        from perception_scenes import SPLIT_SEEDS, dense_scene

        scenes = [dense_scene(SPLIT_SEEDS[args.split], k) for k in range(args.random)]
    elif args.layout == "flat":
        from perception_scenes import SPLIT_SEEDS, flat_scene

        scenes = [flat_scene(SPLIT_SEEDS[args.split], k) for k in range(args.random)]
        if args.without_stacks:
            scenes = [s for s in scenes if all(kind_of(s, o) != "stacked" for o in s.objects)]
    else:
        scenes = [load_scene(p) for p in sorted((ROOT / "examples" / "scenes").glob("*.yaml"))]
        scenes += [random_scene(rng, int(rng.integers(2, 7)), k) for k in range(args.random)]
    segmenter = DepthSegmenter()
    views = tuple(v.strip() for v in args.views.split(",") if v.strip())
    table = {
        v: {
            "objects": 0,
            "stacked": 0,
            "on_ok": 0,
            "ids_ok": 0,
            "found": 0,
            "phantoms": 0,
            "shape_ok": 0,
            "centroid_mm": [],
            "yaw_deg": [],
            "size_mm": [],
            "z_mm": [],
            "kinds": {},
            "ms": [],
            "cpu_ms": [],
        }
        for v in views
    }
    for scene in scenes:
        for view in views:
            ignore = None
            if view == "look":
                station = build_station(scene, cell=cell, camera=True)
                context = station.create_default_context()
                station.set_arm_q(context, np.asarray(cell.look_q))
                images = render_station(station, context)
                ignore = robot_mask(station, images)
            else:
                noise = 0.0015 if view.endswith("noise") else 0.0
                images = render_scene(
                    scene,
                    intrinsics=intr,
                    X_TC=X_over,
                    depth_noise_m=noise,
                    seed=len(scene.objects),
                )
            depth = (
                images.depth
                if ignore is None
                else np.where(ignore, 0.0, images.depth).astype(np.float32)
            )
            t0, c0 = time.perf_counter(), time.process_time()
            segmenter.segment(images.rgb, depth, intrinsics=intr, X_TC=images.X_TC)
            table[view]["ms"].append(1000 * (time.perf_counter() - t0))
            table[view]["cpu_ms"].append(1000 * (time.process_time() - c0))
            obs = observe_images(
                images.rgb,
                images.depth,
                intr,
                images.X_TC,
                prior=None,
                segmenter=segmenter,
                workspace=scene.workspace,
                ignore=ignore,
            )
            visible = visible_ids(images, ignore) if args.layout != "sparse" else None
            evaluate(scene, obs.scene, table[view], visible)
            belief = perturbed(scene, rng)
            tracked = observe_images(
                images.rgb,
                images.depth,
                intr,
                images.X_TC,
                prior=belief,
                segmenter=segmenter,
                ignore=ignore,
            )
            table[view]["ids_ok"] += sum(
                int(
                    tracked.scene.has(o.id)
                    and o.id not in tracked.missing
                    and math.hypot(
                        tracked.scene.get(o.id).pose.x - o.pose.x,
                        tracked.scene.get(o.id).pose.y - o.pose.y,
                    )
                    < 0.01
                )
                for o in scene.objects
            )

    n_obj = sum(len(s.objects) for s in scenes)
    where = (
        f"{args.random} {args.layout}{' less those with stacks' if args.without_stacks else ''}, "
        f"{args.split} split"
        if args.layout != "sparse"
        else f"3 examples + {args.random} random, seed {args.seed}"
    )
    print(f"perception benchmark: {len(scenes)} scenes ({n_obj} objects; {where}), depth segmenter")
    head = (
        f"{'view':15s} {'found':>7s} {'phantom':>7s} {'centroid mm':>16s} {'yaw deg*':>14s} "
        f"{'size mm':>14s} {'shape':>5s} {'on':>5s} {'ids kept':>8s} {'ms/frame':>14s} {'cpu ms':>6s}"
    )
    print(head)
    for view in views:
        s = table[view]
        c, y, z, ms = (
            np.array(s[k]) if s[k] else np.array([np.nan])
            for k in ("centroid_mm", "yaw_deg", "size_mm", "ms")
        )
        print(
            f"{view:15s} {s['found']:>3d}/{s['objects']:<3d} {s['phantoms']:>7d} "
            f"{np.mean(c):5.2f} (max {np.max(c):4.1f}) {np.mean(y):4.2f} (max {np.max(y):3.1f}) "
            f"{np.mean(z):4.1f} (max {np.max(z):4.1f}) {s['shape_ok'] / max(s['found'], 1):5.0%} "
            f"{s['on_ok']:>2d}/{s['stacked']:<2d} {s['ids_ok']:>4d}/{s['objects']:<3d} "
            f"{np.median(ms):5.1f} (p95 {np.percentile(ms, 95):3.0f}) {np.median(s['cpu_ms']):6.1f}"
        )
    print(
        "found/phantom/errors/shape/on: observed with no prior, matched to the truth by centre "
        "(3 cm gate); *yaw of objects with length/width > 1.5, modulo 180 deg; size: worst of "
        "length, width, height; ids kept: observed with the truth moved by up to 2 cm and "
        "10 deg as the twin's prior"
    )
    print(
        "ms/frame: wall-clock median of DepthSegmenter.segment on 640x480; cpu ms: process CPU time"
    )
    print("targets: found >= 99%, 0 phantoms, size within 10 mm for >= 99% of the found")
    for view in views:
        s = table[view]
        size = np.array(s["size_mm"]) if s["size_mm"] else np.array([np.nan])
        z = np.array(s["z_mm"]) if s["z_mm"] else np.array([np.nan])
        print(
            f"  {view:15s} found {s['found'] / max(s['objects'], 1):6.1%} of {s['objects']} "
            f"in view, {s['phantoms']} phantoms, size within 10 mm {np.mean(size <= 10):6.1%}, "
            f"base height within 10 mm {np.mean(z <= 10):6.1%}, on right {s['on_ok']}/{s['stacked']}"
        )
        for kind, (n, found, ok) in sorted(s["kinds"].items()):
            print(
                f"    {kind:16s} {n:4d} objects: found {found / n:6.1%}, "
                f"size within 10 mm {ok / max(found, 1):6.1%}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
