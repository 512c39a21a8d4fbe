"""Perception on the physical set's tables: each scene rendered by the overview D435 and
observed with the depth segmenter and no prior; found objects per kind (on the table, on a
support, under something), matched to the truth as benchmarks/perception.py does.

    python benchmarks/physical/perceive_tables.py study_desk desk_pens
    python benchmarks/physical/perceive_tables.py benchmarks/physical2/scenes

A name is a scene of this set's scenes/; a path is a scene file or a folder of them.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))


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
    phantoms = 0
    for file in files:
        name = file.stem
        scene = load_scene(file)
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
    kinds = ", ".join(f"{k} {v[1]}/{v[0]}" for k, v in sorted(totals.items()))
    print(f"all {len(files)} tables: {kinds}, phantoms {phantoms}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
