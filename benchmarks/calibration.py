"""Hand-eye calibration in the twin over seeds, noise levels and numbers of views.

Each run is ``twin calibrate hand-eye --sim``: the twin's D435 mounted 5 mm / 1 deg off
its nominal place (a direction per seed), the board at models/cell.yaml's
``calibration_board``, a tour of reachable collision-free views planned from the seed,
Gaussian noise on every detected corner, then OpenCV's Park solution and the joint
reprojection fit. Reported per (views, noise): the median and worst translation and
rotation error of the refined fit and of OpenCV's solution alone, and the CPU time.
Target: 15 views, 0.5 px: translation <= 1 mm, rotation <= 0.2 deg.

    .venv/bin/python benchmarks/calibration.py --seeds 0:5 --noise 0,0.5,1 --poses 8,15
    .venv/bin/python benchmarks/calibration.py --seeds 0:5 --noise 0.5 --poses 15 --intrinsics
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import time


def _range(text: str) -> range:
    a, _, b = text.partition(":")
    return range(int(a), int(b)) if b else range(int(a), int(a) + 1)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--seeds", type=_range, default=range(0, 5))
    p.add_argument("--noise", default="0,0.5,1.0", help="corner noise levels, px")
    p.add_argument("--poses", default="15", help="numbers of views")
    p.add_argument("--intrinsics", action="store_true", help="also solve the intrinsics")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    logging.getLogger("drake").setLevel(logging.ERROR)

    from twin.calibration.sim import calibrate_in_twin
    from twin.cell import load_cell_config
    from twin.errors import CalibrationError

    cell = load_cell_config()
    rows = []
    cpu0, wall0 = time.process_time(), time.perf_counter()
    for n in (int(v) for v in args.poses.split(",")):
        for noise in (float(v) for v in args.noise.split(",")):
            runs, failed = [], 0
            for seed in args.seeds:
                try:
                    runs.append(
                        calibrate_in_twin(
                            cell,
                            poses=n,
                            noise_px=noise,
                            seed=seed,
                            solve_intrinsics=args.intrinsics,
                        )
                    )
                except CalibrationError:
                    failed += 1
            t = [r.translation_error_m * 1000 for r in runs]
            a = [r.rotation_error_deg for r in runs]
            t0 = [r.initial_translation_error_m * 1000 for r in runs]
            a0 = [r.initial_rotation_error_deg for r in runs]
            rows.append(
                {
                    "poses": n,
                    "noise_px": noise,
                    "runs": len(runs),
                    "failed": failed,
                    "translation_mm_median": statistics.median(t) if t else None,
                    "translation_mm_max": max(t) if t else None,
                    "rotation_deg_median": statistics.median(a) if a else None,
                    "rotation_deg_max": max(a) if a else None,
                    "opencv_translation_mm_median": statistics.median(t0) if t0 else None,
                    "opencv_rotation_deg_median": statistics.median(a0) if a0 else None,
                    "within_target": sum(
                        1 for x, y in zip(t, a, strict=True) if x <= 1 and y <= 0.2
                    ),
                    "cpu_s_per_run": statistics.mean(r.cpu_s for r in runs) if runs else None,
                }
            )
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    if args.json:
        print(json.dumps({"rows": rows, "cpu_s": cpu, "wall_s": wall}, indent=2))
        return 0
    print(
        f"hand-eye in the twin, seeds {args.seeds.start}..{args.seeds.stop - 1}"
        + (", intrinsics solved" if args.intrinsics else "")
    )
    print(
        "views  noise px  runs  translation mm med/max  rotation deg med/max  "
        "OpenCV alone mm / deg  within 1 mm & 0.2 deg"
    )
    for r in rows:
        if not r["runs"]:
            print(f"{r['poses']:5d}  {r['noise_px']:8.2f}  0 (all {r['failed']} failed)")
            continue
        print(
            f"{r['poses']:5d}  {r['noise_px']:8.2f}  {r['runs']:4d}  "
            f"{r['translation_mm_median']:10.3f} / {r['translation_mm_max']:6.3f}  "
            f"{r['rotation_deg_median']:9.4f} / {r['rotation_deg_max']:6.4f}  "
            f"{r['opencv_translation_mm_median']:8.2f} / {r['opencv_rotation_deg_median']:6.3f}  "
            f"{r['within_target']}/{r['runs']}"
            + (f"  ({r['failed']} failed)" if r["failed"] else "")
        )
    print(f"CPU {cpu:.1f} s, wall {wall:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
