"""Footprint geometry: Shapely (GEOS, what ``twin.geometry`` uses) against the hand-written
NumPy code it replaced (shoelace areas, Sutherland-Hodgman clipping, segment distances).

Prints the cost per call of each function on random footprint pairs and how far the two
disagree, then plans every task of the given benchmark folders with the offline planner
(relations verifier: the free-space search evaluates the relations thousands of times)
once with each implementation, and compares the wall time and the plans.

    .venv/bin/python benchmarks/geometry.py --pairs 2000 --tasks benchmarks/paper benchmarks/extra
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")
os.environ.setdefault("HF_HUB_OFFLINE", "1")


# --- the hand-written NumPy geometry, as it was before Shapely --------------------------


def np_polygon_area(poly: np.ndarray) -> float:
    if len(poly) < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _clip(subject, a, b):
    def inside(p):
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) >= -1e-12

    def cross_point(p, q):
        d1, d2 = q - p, b - a
        denom = d1[0] * d2[1] - d1[1] * d2[0]
        if abs(denom) < 1e-15:
            return p
        t = ((a[0] - p[0]) * d2[1] - (a[1] - p[1]) * d2[0]) / denom
        return p + t * d1

    out = []
    n = len(subject)
    for i in range(n):
        p, q = subject[i], subject[(i + 1) % n]
        if inside(q):
            if not inside(p):
                out.append(cross_point(p, q))
            out.append(q)
        elif inside(p):
            out.append(cross_point(p, q))
    return out


def np_intersection_area(p1: np.ndarray, p2: np.ndarray) -> float:
    poly = [np.asarray(v, float) for v in p1]
    for i in range(len(p2)):
        if not poly:
            return 0.0
        poly = _clip(poly, p2[i], p2[(i + 1) % len(p2)])
    return np_polygon_area(np.array(poly)) if len(poly) >= 3 else 0.0


def _point_segment_distance(p, a, b) -> float:
    ab = b - a
    t = float(np.clip(np.dot(p - a, ab) / max(float(np.dot(ab, ab)), 1e-18), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))


def _separated(p1, p2) -> bool:
    for poly in (p1, p2):
        for i in range(len(poly)):
            e = poly[(i + 1) % len(poly)] - poly[i]
            n = np.array([-e[1], e[0]])
            a, b = p1 @ n, p2 @ n
            if a.max() < b.min() - 1e-12 or b.max() < a.min() - 1e-12:
                return True
    return False


def np_polygon_gap(p1: np.ndarray, p2: np.ndarray) -> float:
    if not _separated(p1, p2):
        return 0.0
    best = math.inf
    for poly_a, poly_b in ((p1, p2), (p2, p1)):
        for p in poly_a:
            for i in range(len(poly_b)):
                best = min(
                    best, _point_segment_distance(p, poly_b[i], poly_b[(i + 1) % len(poly_b)])
                )
    return best


def np_point_in_polygon(p, poly, *, margin: float = 0.0) -> bool:
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        e = b - a
        cross = e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0])
        if cross < -margin * float(np.linalg.norm(e)):
            return False
    return True


NUMPY = {
    "polygon_area": np_polygon_area,
    "intersection_area": np_intersection_area,
    "polygon_gap": np_polygon_gap,
    "point_in_polygon": np_point_in_polygon,
}


# --- measurements -----------------------------------------------------------------------


def _pairs(n: int, seed: int):
    from twin.geometry import rectangle

    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        a = rectangle(*rng.uniform(-0.3, 0.3, 2), *rng.uniform(0.02, 0.3, 2), rng.uniform(-3, 3))
        # Half the partners near the first footprint, so overlaps and small gaps are common.
        centre = a.mean(axis=0) + rng.normal(0, 0.08, 2) if rng.random() < 0.5 else None
        centre = rng.uniform(-0.3, 0.3, 2) if centre is None else centre
        b = rectangle(*centre, *rng.uniform(0.02, 0.3, 2), rng.uniform(-3, 3))
        out.append((a, b, rng.uniform(-0.35, 0.35, 2)))
    return out


def _per_call_us(fn, args_list, repeats: int) -> float:
    import twin.geometry

    times = []
    for _ in range(repeats):
        # Every pass makes its polygons afresh (the cost of a footprint seen once).
        twin.geometry._POLYGONS.clear()
        t = time.perf_counter()
        for args in args_list:
            fn(*args)
        times.append(time.perf_counter() - t)
    return statistics.median(times) / len(args_list) * 1e6


def micro(n: int, seed: int, repeats: int) -> None:
    import twin.geometry as shp

    pairs = _pairs(n, seed)
    cases = {
        "polygon_area": [(a,) for a, _, _ in pairs],
        "intersection_area": [(a, b) for a, b, _ in pairs],
        "polygon_gap": [(a, b) for a, b, _ in pairs],
        "point_in_polygon": [(p, a) for a, _, p in pairs],
    }
    print(f"per call, {n} random footprint pairs (seed {seed}), median of {repeats} passes")
    print("(Shapely's time includes making the polygons, nothing cached):")
    print(f"  {'function':<18} {'numpy us':>9} {'shapely us':>11} {'speed-up':>9}  disagreement")
    for name, args_list in cases.items():
        t_np = _per_call_us(NUMPY[name], args_list, repeats)
        t_sh = _per_call_us(getattr(shp, name), args_list, repeats)
        a = [NUMPY[name](*x) for x in args_list]
        b = [getattr(shp, name)(*x) for x in args_list]
        if name == "point_in_polygon":
            diff = f"{sum(x != y for x, y in zip(a, b, strict=True))} of {n} differ"
        else:
            worst = max(abs(x - y) for x, y in zip(a, b, strict=True))
            diff = f"max |diff| {worst:.2e}"
        print(f"  {name:<18} {t_np:9.1f} {t_sh:11.1f} {t_np / t_sh:8.1f}x  {diff}")


_SHAPELY: dict = {}


def _swap(impl: dict, counts: Counter | None) -> None:
    """Point every loaded twin module's geometry names at impl (counting calls)."""
    import twin.geometry as shp

    if not _SHAPELY:
        _SHAPELY.update({name: getattr(shp, name) for name in NUMPY})

    def bound(name, fn):
        def call(*a, **kw):
            if counts is not None:
                counts[name] += 1
            return fn(*a, **kw)

        call.original = _SHAPELY[name]
        return call

    for mod in [m for k, m in sys.modules.items() if k.startswith("twin") and m is not None]:
        for name, original in _SHAPELY.items():
            current = getattr(mod, name, None)
            if current is original or getattr(current, "original", None) is original:
                setattr(mod, name, bound(name, impl[name]))


def planning(folders: list[str], passes: int) -> None:
    from twin.bench.tasks import load_tasks
    from twin.pipeline import plan_instruction
    from twin.reasoning.instruction import parse_instruction
    from twin.reasoning.offline import OfflinePlanner
    from twin.verification import make_verifier

    tasks = load_tasks(folders)
    _swap(NUMPY, None)  # records the Shapely functions before any swap
    shapely_impl = dict(_SHAPELY)

    def run(impl: dict, counts: Counter | None):
        _swap(impl, counts)
        plans, t0 = [], time.perf_counter()
        for task in tasks:
            r = plan_instruction(
                task.scene,
                task.instruction,
                planner=OfflinePlanner(),
                parse=parse_instruction,
                verifier=make_verifier("relations"),
            )
            plans.append((r.status, [[m.to_json() for m in s.moves] for s in r.steps]))
        return time.perf_counter() - t0, plans

    run(shapely_impl, None)  # warm imports and caches
    run(NUMPY, None)
    counts: Counter = Counter()
    run(shapely_impl, counts)
    # Alternate the two, so that load from other work on the machine hits both alike.
    t_sh, t_np = [], []
    for _ in range(passes):
        t, plans_sh = run(shapely_impl, None)
        t_sh.append(t)
        t, plans_np = run(NUMPY, None)
        t_np.append(t)
    _swap(shapely_impl, None)
    same = sum(a == b for a, b in zip(plans_sh, plans_np, strict=True))
    ok = sum(status == "ok" for status, _ in plans_sh)
    calls = ", ".join(f"{k} {v}" for k, v in counts.most_common())
    med_np, med_sh = statistics.median(t_np), statistics.median(t_sh)
    print(f"\nplanning {len(tasks)} tasks ({', '.join(folders)}), offline planner, relations:")
    print(f"  geometry calls per pass: {calls}")
    print(f"  numpy   {med_np:7.2f} s (median of {passes} passes)")
    print(f"  shapely {med_sh:7.2f} s  ({med_np / med_sh:.2f}x)")
    print(f"  same plans: {same} of {len(tasks)}; ok with shapely: {ok}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeats", type=int, default=5, help="passes of each micro benchmark")
    parser.add_argument("--passes", type=int, default=3, help="planning passes per geometry")
    parser.add_argument(
        "--tasks", nargs="*", default=["benchmarks/paper", "benchmarks/extra"], metavar="DIR"
    )
    args = parser.parse_args(argv)
    micro(args.pairs, args.seed, args.repeats)
    if args.tasks:
        planning([str(ROOT / t) for t in args.tasks], args.passes)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
