"""Arm-motion time per pick-and-place: blended time-optimal stretches against today's stops.

Over the paper's tasks (``benchmarks/paper``, planned by the reference method) and the
grasp benchmark's cases (``benchmarks/grasp.py``'s generator, seeds given), every
pick-and-place is planned by ``twin.motion.planner`` and measured:

- ``new``: its arm-motion time as planned (blended stretches between the gripper
  actions, jerk-bounded, at ``--fraction`` of the joint speed limit);
- ``old``: the same checked polylines timed the old way (``twin.motion.timing.time_path``:
  a rest-to-rest trapezoid per piece at the same speed fraction and 3 rad/s^2);
- ``bound``: Drake's TOPP-RA (``pydrake.multibody.optimization.Toppra``) on the same
  blended paths within the same velocity and acceleration limits, no jerk bound (the
  time-optimal bound for its path), and ``bound100`` the same at 100 % of the limits;
- limit violations: the fine-grid peaks of every stretch (1 ms, exact path derivatives)
  over the velocity, acceleration and jerk limits, and the twin's inverse-dynamics
  torques over the UR5e's torque limits (``twin.motion.dynamics.check_plan``);
- the least clearance of every timed path (lines and blends), and the timing cost
  (CPU seconds of the time parameterisation, and of the blend re-checks).

Targets (issue 25): median new <= 0.5 x old, new <= 1.15 x bound, 0 violations, every
timed path >= 5 mm from the scene, timing <= 100 ms per pick-and-place.

    .venv/bin/python benchmarks/motion_time.py --grasp-seeds 0:30
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")

from twin.errors import PlanningError  # noqa: E402


def _pieces(wps, radii):
    """The stretch split where it keeps a sharp corner (the arm stops there)."""
    from twin.motion.smooth import _turns

    start, out = 0, []
    for c in range(1, len(wps) - 1):
        if radii[c - 1] <= 0 and _turns(wps, c):
            out.append((wps[start : c + 1], radii[start : c - 1]))
            start = c
    out.append((wps[start:], radii[start:]))
    return out


def bound_s(stretch: dict, limits) -> float:
    """Drake TOPP-RA's time for a stretch's blended path(s) within ``limits``."""
    from twin.motion.smooth import blended_path, time_optimal

    total = 0.0
    for wps, radii in _pieces(stretch["waypoints"], stretch["radii"]):
        bp = blended_path(wps, radii)
        if not bp.static:
            total += time_optimal(bp, limits).end_time()
    return total


def measure_pick(pick, stats: dict, cell, fraction: float, old_acceleration: float) -> dict:
    from twin.motion.smooth import MotionLimits
    from twin.motion.timing import time_path

    lim = MotionLimits.from_cell(cell, velocity_fraction=fraction)
    full = MotionLimits.from_cell(cell, velocity_fraction=1.0)
    v, a, j = lim.arrays()
    violations = 0
    for st in stats["stretches"]:
        violations += int(np.any(np.array(st["peak_v"]) > v * (1 + 1e-6)))
        violations += int(np.any(np.array(st["peak_a"]) > a * (1 + 1e-6)))
        violations += int(np.any(np.array(st["peak_j"]) > j * (1 + 1e-6)))
    old = sum(
        time_path(
            list(w), name=n, velocity_fraction=fraction, acceleration=old_acceleration
        ).duration
        for n, w, _ in stats["paths"]
    )
    new = sum(s.duration for s in pick.segments)
    return {
        "object": pick.object_id,
        "new_s": new,
        "old_s": old,
        "bound_s": sum(bound_s(st, lim) for st in stats["stretches"]),
        "bound100_s": sum(bound_s(st, full) for st in stats["stretches"]),
        "violations": violations,
        "timing_cpu_s": stats.get("timing_cpu", 0.0),
        "blend_cpu_s": stats.get("blend_cpu", 0.0),
        "timing_wall_s": stats.get("timing", 0.0),
        "blends": stats.get("blends", 0),
        "corner_stops": stats.get("corner_stops", 0),
        "stops": sum(1 for c in pick.commands if not hasattr(c, "segment")),
    }


def plan_cases(args):
    """(label, station, PlanResult) for every paper task and grasp case."""
    from twin.bench.methods import build_methods
    from twin.bench.tasks import load_tasks, ordered
    from twin.pipeline import plan_instruction

    if args.paper:
        (method,) = build_methods(("reference",), llm="offline")
        for task in ordered(load_tasks([ROOT / "benchmarks" / "paper"])):
            result = plan_instruction(
                task.scene,
                task.instruction,
                planner=method.planner,
                parse=method.parse,
                retriever=method.retriever,
                verifier=method.verifier,
            )
            if result.ok:
                yield f"paper/{task.id}", task.scene, result
    if args.grasp_seeds:
        import grasp as grasp_bench

        a, b = (int(x) for x in args.grasp_seeds.split(":"))
        for seed in range(a, b):
            case = grasp_bench.make_case(seed)
            if case is not None:
                yield f"grasp/{seed}", case.scene, grasp_bench._plan_result(case)


FREE_MOVES = ("approach", "transfer", "return")


def _free_clearance(motion) -> float:
    """Least clearance of the free moves' checked lines and of every blend (the timed
    path is pieces of those lines and the blends), from the planner's own checks."""
    least = np.inf
    for stats in motion.stats:
        for name, _, c in stats["paths"]:
            if name in FREE_MOVES:
                least = min(least, c)
        for st in stats["stretches"]:
            least = min(least, st["blend_clearance"])
    return float(least)


def _q(values, p):
    return float(np.percentile(values, p)) if values else float("nan")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fraction", type=float, default=0.5, help="speed fraction planned")
    parser.add_argument("--grasp-seeds", default="0:30", help="grasp cases A:B ('' for none)")
    parser.add_argument("--no-paper", dest="paper", action="store_false")
    parser.add_argument(
        "--acceleration",
        type=float,
        default=None,
        help="joint acceleration limit to plan with instead of the cell's, rad/s^2 "
        "(the old way keeps 3 rad/s^2)",
    )
    parser.add_argument(
        "--jerk", type=float, default=None, help="joint jerk limit instead of the cell's"
    )
    parser.add_argument("--json", type=Path, default=None, help="write every row here")
    args = parser.parse_args(argv)

    from twin.motion.dynamics import ArmDynamics, check_plan
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    rows, clear, torque_bad, planned, failed = [], [], 0, 0, []
    dyn = None
    t_all = time.process_time()
    from twin.cell import load_cell_config

    # The old way at the cell file's own acceleration (3 rad/s^2), whatever is planned.
    old_acceleration = float(min(load_cell_config().acceleration_limits))
    cell = None
    if args.acceleration is not None or args.jerk is not None:
        import dataclasses

        cell = load_cell_config()
        if args.acceleration is not None:
            cell = dataclasses.replace(cell, acceleration_limits=(args.acceleration,) * 6)
        if args.jerk is not None:
            cell = dataclasses.replace(cell, jerk_limits=(args.jerk,) * 6)
    free_clear = []
    for label, scene, result in plan_cases(args):
        station = build_station(scene, cell=cell) if cell else build_station(scene)
        try:
            motion = plan_motion(station, result, velocity_fraction=args.fraction)
        except PlanningError as e:
            failed.append((label, str(e)))
            continue
        planned += 1
        dyn = dyn or ArmDynamics(station.cell)
        report = check_plan(motion, station.cell, speed_fraction=1.0, dynamics=dyn)
        torque_bad += report.violation is not None
        clear.append(motion.min_clearance_m)
        free_clear.append(_free_clearance(motion))
        for pick, stats in zip(motion.picks, motion.stats, strict=True):
            row = measure_pick(pick, stats, station.cell, args.fraction, old_acceleration)
            row["case"] = label
            row["torque_peak"] = report.torque
            rows.append(row)
    new = [r["new_s"] for r in rows]
    old = [r["old_s"] for r in rows]
    ratio_old = [r["new_s"] / r["old_s"] for r in rows if r["old_s"] > 0]
    ratio_bound = [r["new_s"] / r["bound_s"] for r in rows if r["bound_s"] > 0]
    cost = [1000 * r["timing_cpu_s"] for r in rows]
    blend_cost = [1000 * r["blend_cpu_s"] for r in rows]
    print(f"plans {planned} ({len(failed)} not planned), pick-and-places {len(rows)}")
    for label, err in failed[:5]:
        print(f"  not planned: {label}: {err}")
    print(
        f"arm-motion time per pick-and-place at {args.fraction:.0%} speed: new median "
        f"{statistics.median(new):.2f} s, p90 {_q(new, 90):.2f} s; old median "
        f"{statistics.median(old):.2f} s, p90 {_q(old, 90):.2f} s"
    )
    print(
        f"new / old: median {statistics.median(ratio_old):.3f}, max {max(ratio_old):.3f} "
        "(target median <= 0.5)"
    )
    print(
        f"new / TOPP-RA bound (same limits, no jerk bound): median "
        f"{statistics.median(ratio_bound):.3f}, max {max(ratio_bound):.3f} (target <= 1.15)"
    )
    b100 = [r["bound100_s"] for r in rows]
    print(f"TOPP-RA bound at 100% of the limits: median {statistics.median(b100):.2f} s")
    print(
        f"limit violations (v, a, jerk on the 1 ms grid): {sum(r['violations'] for r in rows)}; "
        f"plans over a torque limit: {torque_bad}; peak torque "
        f"{max(r['torque_peak'] for r in rows):.0%} of the limit"
    )
    print(
        f"least clearance of a timed plan: {1000 * min(clear):.1f} mm "
        f"(plans under 5 mm: {sum(c < 0.005 for c in clear)}); of the free moves (approach, "
        f"transfer, return, with every blend): {1000 * min(free_clear):.1f} mm "
        f"(under 5 mm: {sum(c < 0.005 for c in free_clear)})"
    )
    print(
        f"timing CPU per pick-and-place: median {statistics.median(cost):.0f} ms, max "
        f"{max(cost):.0f} ms (target <= 100 ms); blend re-checks median "
        f"{statistics.median(blend_cost):.0f} ms"
    )
    print(
        f"stops per pick-and-place (gripper actions): {statistics.median(r['stops'] for r in rows)}"
        f", corner stops {sum(r['corner_stops'] for r in rows)}, blends "
        f"{sum(r['blends'] for r in rows)}; total CPU {time.process_time() - t_all:.0f} s"
    )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
