"""The free-space search's vectorised gaps against Shapely's, on a grid of candidates.

The search scores every candidate pose of one object (a 1 cm grid over the workspace,
in one yaw) against each obstacle footprint at once. This times ``twin.geometry``'s
NumPy separating-axis gaps (``box_gaps`` from the centres, ``rect_gaps`` from the
corners) against Shapely doing the same (making the N candidate polygons, then one
vectorised ``shapely.distance``), and reports how far below Shapely's exact distance the
separating-axis gap falls (it is never above it).

    .venv/bin/python benchmarks/footprint_gaps.py --repeats 20
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1e3


def main(argv: list[str] | None = None) -> int:
    import shapely

    from twin.geometry import box_gaps, rect_gaps, rectangle, rectangles
    from twin.reasoning.freespace import GRID_STEP
    from twin.scene import Workspace

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20, help="timed passes of each")
    parser.add_argument("--obstacles", type=int, default=14, help="obstacle footprints")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    ws = Workspace()
    hx, hy = ws.size_x / 2, ws.size_y / 2
    xs = np.arange(-hx, hx + 1e-9, GRID_STEP)
    ys = np.arange(-hy, hy + 1e-9, GRID_STEP)
    gx, gy = np.meshgrid(xs, ys)
    cx, cy = gx.ravel(), gy.ravel()
    length, width, yaw = 0.12, 0.07, 0.4
    rng = np.random.default_rng(args.seed)
    obstacles = [
        rectangle(
            rng.uniform(-hx, hx),
            rng.uniform(-hy, hy),
            *rng.uniform(0.04, 0.25, 2),
            rng.uniform(-math.pi, math.pi),
        )
        for _ in range(args.obstacles)
    ]

    def numpy_centres():
        return [box_gaps(cx, cy, length, width, yaw, p) for p in obstacles]

    def numpy_corners():
        cands = rectangles(cx, cy, length, width, yaw)
        return [rect_gaps(cands, p) for p in obstacles]

    def with_shapely():
        cands = shapely.polygons(rectangles(cx, cy, length, width, yaw))
        return [shapely.distance(cands, shapely.polygons(p)) for p in obstacles]

    a, b, exact = numpy_centres(), numpy_corners(), with_shapely()
    worst_box = max(float(np.max(np.abs(x - y))) for x, y in zip(a, b, strict=True))
    below = np.concatenate([e - x for x, e in zip(a, exact, strict=True)])
    # Where a clearance is judged (the search prefers 15 mm): Shapely's distance under 20 mm.
    near = np.concatenate(exact) < 0.02
    t_box = _median_ms(numpy_centres, args.repeats)
    t_rect = _median_ms(numpy_corners, args.repeats)
    t_shp = _median_ms(with_shapely, args.repeats)
    print(
        f"{len(cx)} candidates ({GRID_STEP * 100:.0f} cm grid over the default workspace) "
        f"x {len(obstacles)} obstacles, median of {args.repeats} passes:"
    )
    print(f"  box_gaps (centres)   {t_box:8.2f} ms")
    print(f"  rect_gaps (corners)  {t_rect:8.2f} ms   max |box - rect| {worst_box:.1e} m")
    print(f"  shapely.distance     {t_shp:8.2f} ms   ({t_shp / t_box:.0f}x box_gaps)")
    print(
        f"  box_gaps above Shapely's distance: max {max(0.0, -below.min()) * 1e3:.1e} mm; "
        f"below it, where Shapely's is under 20 mm ({near.sum()} pairs): "
        f"max {below[near].max() * 1e3:.2f} mm, equal within 1 um in "
        f"{np.mean(np.abs(below[near]) < 1e-6) * 100:.1f}%"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
