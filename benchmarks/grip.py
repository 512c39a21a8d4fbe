"""Friction grasps: does the simulated RG2 hold what verification passes, and is every slip seen?

Each case is one object picked and placed in the Drake twin, planned for what is believed
(the label's nominal mass and friction) and simulated on what is true (heavier, more
slippery, or grasped off its centre: ``twin.testing.grip``). Per case:

- ``verified``: whether verification's grip check (``twin.motion.hold``) passes the true
  object (what the twin would say had it known the mass and friction);
- ``placed``: the object ends within 1 cm / 5 deg of the goal;
- ``slip``: the simulation reported a slip in the grip (``executed.slips``).

Figures: cases not placed whose slip was reported (target 100 %: a grasp that fails is
never reported as done), slips reported on cases placed anyway, and whether every case
verification passes is placed. Run:

    .venv/bin/python benchmarks/grip.py [--only heavy]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")

from twin.motion.hold import hold_check  # noqa: E402
from twin.scene import ObjectState, Pose2  # noqa: E402

START = Pose2(-0.15, -0.05, 0.0)
GOAL = Pose2(0.20, -0.05, 0.0)


@dataclass(frozen=True)
class Case:
    name: str
    kind: str
    truth: ObjectState
    # Grasp offset forced along the pads, metres (None: the planner's choice).
    offset_m: float | None = None


def _obj(oid, label, shape, size, **kw) -> ObjectState:
    return ObjectState(oid, label, shape, size, START, **kw)


EGGPLANT = _obj("eggplant", "eggplant", "ellipsoid", (0.20, 0.07, 0.06))
MUG = _obj("mug", "mug", "cylinder", (0.08, 0.08, 0.09))
BLOCK = _obj("block", "block", "box", (0.05, 0.05, 0.05))
PLANK = _obj("plank", "plank", "box", (0.24, 0.03, 0.03), mass=0.1)

CASES = [
    Case("eggplant nominal", "nominal", EGGPLANT),
    Case("mug nominal", "nominal", MUG),
    Case("block nominal", "nominal", BLOCK),
    Case("eggplant 1.5 kg mu 0.1", "heavy", replace(EGGPLANT, mass=1.5, friction=0.1)),
    Case("mug 1.0 kg mu 0.2", "heavy", replace(MUG, mass=1.0, friction=0.2)),
    Case("block 0.6 kg mu 0.1", "heavy", replace(BLOCK, mass=0.6, friction=0.1)),
    Case("block 0.3 kg mu 0.1", "heavy", replace(BLOCK, mass=0.3, friction=0.1)),
    Case("mug 0.4 kg mu 0.05", "slippery", replace(MUG, mass=0.4, friction=0.05)),
    Case("plank 0.1 kg 96 mm off", "off-centre", PLANK, 0.096),
    Case("plank 0.2 kg 96 mm off", "off-centre", replace(PLANK, mass=0.2), 0.096),
    Case("plank 0.3 kg 96 mm off", "off-centre", replace(PLANK, mass=0.3), 0.096),
    Case("plank 0.5 kg 96 mm off", "off-centre", replace(PLANK, mass=0.5), 0.096),
    Case("plank 0.5 kg 60 mm off", "off-centre", replace(PLANK, mass=0.5), 0.06),
]


def main(argv=None) -> int:
    from twin.cell import load_cell_config
    from twin.testing.grip import run_grip

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", help="run only cases of this kind (nominal, heavy, ...)")
    args = parser.parse_args(argv)
    cell = load_cell_config()
    rows = []
    t0, c0 = time.perf_counter(), time.process_time()
    for case in CASES:
        if args.only and case.kind != args.only:
            continue
        believed = replace(case.truth, mass=None if case.kind != "off-centre" else 0.05)
        believed = replace(believed, friction=None)
        check = hold_check(case.truth, cell, offset_m=case.offset_m or 0.0)
        w0, p0 = time.perf_counter(), time.process_time()
        run = run_grip(believed, case.truth, GOAL, offset_m=case.offset_m, cell=cell)
        placed = run.position_error_m <= 0.01 and run.yaw_error_deg <= 5.0
        slip = bool(run.result.slips)
        rows.append((case, check.ok, placed, slip, run, time.process_time() - p0))
        worst = run.result.slips[0] if slip else None
        print(
            f"{case.name:28s} {case.kind:10s} verified={check.ok!s:5s} placed={placed!s:5s} "
            f"slip={slip!s:5s} err={run.position_error_m * 1000:6.1f} mm "
            f"{run.yaw_error_deg:5.1f} deg"
            + (
                f" grip drift {worst.drift_m * 1000:.0f} mm {worst.turn_deg:.0f} deg"
                if worst
                else ""
            )
            + f" ({time.perf_counter() - w0:.0f} s wall, {time.process_time() - p0:.0f} s CPU)",
            flush=True,
        )
    failed = [r for r in rows if not r[2]]
    caught = [r for r in failed if r[3]]
    false_alarms = [r for r in rows if r[2] and r[3]]
    verified = [r for r in rows if r[1]]
    print(
        f"\nnot placed: {len(failed)}, of them slip reported: {len(caught)} "
        f"({100 * len(caught) / max(1, len(failed)):.0f} %); slips reported on placed cases: "
        f"{len(false_alarms)}; verified (true mass/friction) and placed: "
        f"{sum(r[2] for r in verified)}/{len(verified)}; "
        f"{time.perf_counter() - t0:.0f} s wall, {time.process_time() - c0:.0f} s CPU"
    )
    return 0 if len(caught) == len(failed) else 1


if __name__ == "__main__":
    sys.exit(main())
