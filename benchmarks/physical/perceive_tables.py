"""Perception on the physical set's tables: each scene rendered by the overview D435 and
observed with the depth segmenter and no prior; found objects per kind (on the table, on a
support, under something), matched to the truth as benchmarks/perception.py does.

    python benchmarks/physical/perceive_tables.py study_desk desk_pens
    python benchmarks/physical/perceive_tables.py benchmarks/physical2/scenes

A name is a scene of this set's scenes/; a path is a scene file or a folder of them.
`--look`: instead, the wrist camera at the cell's look pose with the scene as the prior
(what the closed loop sees): per table the known objects not seen (by reason), the new
segments, and the known objects seen more than 1 cm from where they are.

    python benchmarks/physical/perceive_tables.py --look benchmarks/physical/scenes
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))


def _look(scene) -> tuple[str, tuple[int, int, int]]:
    # The look view with the scene as the prior: what was not seen, new, or off.
    import math

    from twin.perception.observe import observe_scene

    obs = observe_scene(scene)
    new = [o.id for o in obs.scene.objects if not scene.has(o.id)]
    off = [
        o.id
        for o in scene.objects
        if o.id not in obs.missing
        and math.hypot(obs.scene.get(o.id).pose.x - o.pose.x, obs.scene.get(o.id).pose.y - o.pose.y)
        > 0.01
    ]
    on_support = [n for n in obs.not_seen if n.on is not None]
    counts = (len(obs.not_seen), len(on_support), len(new))
    return (
        f"not seen {len(obs.not_seen)} ({', '.join(f'{n.id} {n.reason}' for n in obs.not_seen)}), "
        f"of them on a support {len(on_support)}; new segments {len(new)}; off > 1 cm "
        f"{len(off)} ({', '.join(off)})"
    ), counts


def main(argv: list[str]) -> int:
    from perception import evaluate

    from twin.cell import load_cell_config
    from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
    from twin.perception.observe import observe_images
    from twin.perception.render import render_scene
    from twin.perception.segment import DepthSegmenter
    from twin.scene import load_scene

    cell = load_cell_config()
    intr = intrinsics_from_cell(cell)
    X = overview_camera_pose(intr)
    segmenter = DepthSegmenter()
    here = Path(__file__).parent / "scenes"
    look = "--look" in argv
    argv = [a for a in argv if a != "--look"]
    files: list[Path] = []
    for arg in argv or [str(here)]:
        path = Path(arg)
        if path.is_dir():
            files += sorted(path.glob("*.yaml"))
        elif path.suffix == ".yaml":
            files.append(path)
        else:
            files.append(here / f"{arg}.yaml")
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        print(f"no such scene: {', '.join(missing)}", file=sys.stderr)
        return 2
    totals: dict[str, list[int]] = {}
    looked = [0, 0, 0]
    phantoms = 0
    for file in files:
        name = file.stem
        scene = load_scene(file)
        if look:
            text, counts = _look(scene)
            print(f"{name}: {text}")
            looked = [a + b for a, b in zip(looked, counts, strict=True)]
            continue
        im = render_scene(scene, intrinsics=intr, X_TC=X, depth_noise_m=0.0, seed=1)
        obs = observe_images(
            im.rgb,
            im.depth,
            intr,
            im.X_TC,
            prior=None,
            segmenter=segmenter,
            workspace=scene.workspace,
        )
        stats = {
            "objects": 0,
            "found": 0,
            "phantoms": 0,
            "centroid_mm": [],
            "yaw_deg": [],
            "size_mm": [],
            "z_mm": [],
            "shape_ok": 0,
            "stacked": 0,
            "on_ok": 0,
            "kinds": {},
        }
        evaluate(scene, obs.scene, stats)
        kinds = ", ".join(f"{k} {v[1]}/{v[0]}" for k, v in sorted(stats["kinds"].items()))
        print(
            f"{name}: found {stats['found']}/{stats['objects']} ({kinds}), "
            f"phantoms {stats['phantoms']}"
        )
        phantoms += stats["phantoms"]
        for kind, row in stats["kinds"].items():
            total = totals.setdefault(kind, [0, 0])
            total[0], total[1] = total[0] + row[0], total[1] + row[1]
    if look:
        print(
            f"all {len(files)} tables: not seen {looked[0]} (on a support {looked[1]}), "
            f"new segments {looked[2]}"
        )
        return 0
    kinds = ", ".join(f"{k} {v[1]}/{v[0]}" for k, v in sorted(totals.items()))
    print(f"all {len(files)} tables: {kinds}, phantoms {phantoms}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
