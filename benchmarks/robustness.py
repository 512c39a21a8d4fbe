"""Robustness of verified plans: executed in a perturbed twin standing in for the real cell.

The task's scene is the truth (the real table). The twin believes what its errors make of
it, plans and verifies there (the offline reference method with the twin verifier, as
``twin bench`` runs it), plans the motion there, and the plan is simulated on the truth
(``SimExecutor``, open loop: no look after each move):

- ``pose``: perception off by ``level`` mm in a random direction and ``level`` deg of yaw,
  per object;
- ``size``: perception's length, width (and the height of what nothing rests on) each off
  by +-``level`` mm;
- ``hand_eye``: the camera's true mount off the hand-eye file's by ``level`` mm and
  ``level``/10 deg (a random direction): the whole table is seen moved by the rigid
  error this makes at the look pose (depth points map rigidly, so this is what depth
  perception reports);
- ``joint``: every joint off its reading by +-``level`` deg: the arm moves to other poses
  than planned, and the look pose (so the table as seen) is off too;
- ``placed``: no perception; the scene file says where things are and each object (its
  stack with it) stands ``level`` mm off in a random direction;
- ``friction``/``mass``: the truth's object friction drawn from 0.3-0.8 (``level`` times
  as wide about 0.55, never under 0.05) and masses off by up to +-30 % (times ``level``);
  the twin plans with the scene's (or its labels') own, and the simulator's friction
  grasps hold (or lose) the true ones;
- ``target``: the issue's budget at once: pose 3 mm / 3 deg, size 3 mm, hand-eye
  2 mm / 0.3 deg, friction 0.3-0.8, mass +-30 %.

A verified plan succeeds when it runs to the end without the robot touching anything but
what it holds, the true end table meets the task's last expectation, and nothing else
moved (SPEC validity against the true start). A task that must be refused fails when the
perturbed twin's plan is ok.

Each run records how far each moved object ended from where the twin planned it (in the
truth's frame): per row, the 95th percentile of those is the measured error budget
that margins have to cover. Each verified plan also records its margins in the twin:
``motion`` (its least robot clearance), ``relation`` (the largest shift, of 2-12 mm,
of any one moved object in any direction that keeps the task met in the twin's own end
state), ``geometry`` (the least gap between objects in that end state), ``hold`` (the
least, over its grasps, of what friction carries over what the weight needs, force and
torque, with the twin's mass and friction: the grip check passes it at
``gripper.hold_margin``). A failure is flagged by the checks whose margin is under the
budget (they would have refused it with a margin of the budget), and so is a success
(the price of that margin); the hold budget is the 5th percentile over the row's grasps
of the true ratio over the twin's (flagged: twin ratio times it under 1).

    .venv/bin/python benchmarks/robustness.py --sets paper --kinds target --seeds 0:1
    .venv/bin/python benchmarks/robustness.py --sets paper,stacking:test,clutter:dev \\
        --kinds target --jobs 2 --json target.json
    .venv/bin/python benchmarks/robustness.py --sets paper,stacking:test,clutter:dev \\
        --kinds pose,hand_eye,joint,placed --levels pose=1.5,3,6 --seeds 0:1 --json out.json
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")

from twin.testing.perturb import (  # noqa: E402
    Errors,
    errors_for,
    moved_by,
    offset_plan,
    stack_of,
    worlds,
)

EXPERIENCES = ROOT / "experiences"
SETS = {
    "paper": ROOT / "benchmarks" / "paper",
    "stacking": ROOT / "benchmarks" / "stacking",
    "clutter": ROOT / "benchmarks" / "clutter",
}
# Default error sizes per kind (the unit is the kind's: mm, deg, mm).
LEVELS = {
    "pose": (1.5, 3.0, 6.0),
    "size": (3.0, 6.0),
    "hand_eye": (1.0, 2.0, 4.0),
    "joint": (0.05, 0.1, 0.2),
    "placed": (2.0, 5.0, 10.0),
    "friction": (1.0, 2.0),
    "mass": (1.0, 2.0),
    "target": (1.0,),
}


# --- what would have predicted it ------------------------------------------------------------


def relation_slack_m(task, state, moved, *, steps=(0.002, 0.004, 0.006, 0.008, 0.012)) -> float:
    """The largest shift (of the tried ones) of any one moved object, in any of 8
    directions, that keeps the task's last expectation met in ``state``; 0 when none."""
    from twin.bench.scoring import meets

    if not task.expect:
        return math.inf
    best = 0.0
    for d in steps:
        for oid in moved:
            for k in range(8):
                a = k * math.pi / 4
                shifted = moved_by(
                    state, stack_of(state, oid), np.array([math.cos(a), math.sin(a)]) * d
                )
                if not meets(shifted, task.expect[-1])[0]:
                    return best
        best = d
    return best


def hold_ratios(motion, belief, truth, cell) -> tuple[float, float]:
    """(twin, truth): the least over the plan's grasps of what friction carries over what
    the weight needs (force, and torque for an off-centre grasp), with the twin's mass
    and friction and with the true ones."""
    from twin.motion.hold import hold_check

    def ratio(obj, offset):
        c = hold_check(obj, cell, offset_m=offset)
        r = c.carry_n / c.weight_n
        if c.torque_nm > 0:
            r = min(r, c.torsion_nm / c.torque_nm)
        return r

    twin, true = math.inf, math.inf
    for pick in motion.picks:
        oid, offset = pick.object_id, pick.grasp.offset_m
        if belief.has(oid) and truth.has(oid):
            twin = min(twin, ratio(belief.get(oid), offset))
            true = min(true, ratio(truth.get(oid), offset))
    return twin, true


def geometry_least_m(state, moved) -> float | None:
    from twin.verification.geometry import GeometryTwinCache, geometry_problems

    _, least = geometry_problems(state, moved=list(moved), twin=GeometryTwinCache().get(state))
    return least


# --- one run ------------------------------------------------------------------------------


def run_one(task, method, cell, errors: Errors, seed: int) -> dict:
    from twin.bench.scoring import meets
    from twin.errors import TwinError
    from twin.execution.sim import SimExecutor
    from twin.motion.planner import plan_motion
    from twin.pipeline import plan_instruction
    from twin.station import build_station

    cpu0, wall0 = time.process_time(), time.perf_counter()
    rec: dict = {"task": task.id, "seed": seed}
    truth, belief, dq = worlds(task, errors, cell, seed)
    try:
        result = plan_instruction(
            belief,
            task.instruction,
            planner=method.planner,
            parse=method.parse,
            retriever=method.retriever,
            verifier=method.verifier,
        )
    except TwinError as e:
        rec.update(outcome="not verified", reason=f"planning: {e}")
        return _done(rec, cpu0, wall0)
    refusal_task = bool(getattr(task, "expect_refusal", False))
    if not result.ok:
        rec.update(outcome="correctly refused" if refusal_task else "not verified")
        rec["reason"] = result.reason
        return _done(rec, cpu0, wall0)
    if refusal_task:
        rec.update(outcome="failed", failure="should have been refused")
        return _done(rec, cpu0, wall0)
    moved = sorted(
        {m.id for s in result.steps for m in s.moves}
        | {a.id for s in result.steps for a in getattr(s, "moved_aside", ())}
    )
    try:
        motion = plan_motion(
            build_station(belief, cell=cell), result, start_q=np.asarray(cell.look_q)
        )
    except TwinError as e:
        rec.update(outcome="not verified", reason=f"motion: {e}")
        return _done(rec, cpu0, wall0)
    planned = result.steps[-1].state
    try:
        ex = SimExecutor(cell).execute(offset_plan(motion, dq), scene=truth)
        final, fault = ex.final, None if ex.completed else "stopped"
        contacts = list(ex.contacts)
        collision_free = ex.collision_free
    except TwinError as e:
        final, fault, contacts, collision_free = None, str(e), [], False
    # How far each moved object ended from where the twin planned it (truth's frame: the
    # twin's plan is in its own frame, which is off by its errors).
    ends = {}
    if final is not None:
        for oid in moved:
            if final.has(oid) and planned.has(oid):
                a, b = final.get(oid).pose, planned.get(oid).pose
                ends[oid] = round(math.hypot(a.x - b.x, a.y - b.y), 4)
    met = (
        final is not None and meets(final, task.expect[-1])[0] if task.expect else final is not None
    )
    others = []
    if final is not None:
        for o in truth.objects:
            if o.id in moved or not final.has(o.id):
                continue
            f = final.get(o.id).pose
            if math.hypot(f.x - o.pose.x, f.y - o.pose.y) > 0.005:
                others.append(o.id)
    ok = fault is None and collision_free and met and not others
    slack = relation_slack_m(task, planned, [m for m in moved if planned.has(m)])
    least = geometry_least_m(planned, moved)
    hold_twin, hold_true = hold_ratios(motion, belief, truth, cell)
    margins = {
        "motion_clearance_m": round(float(motion.min_clearance_m), 4),
        "relation_slack_m": slack,
        "geometry_least_m": None if least is None else round(float(least), 4),
        "hold_ratio": round(hold_twin, 2),
    }
    rec.update(margins=margins, end_offsets_m=ends, hold_ratio_true=round(hold_true, 2))
    rec["slips"] = [s.object_id for s in ex.slips] if final is not None else []
    if ok:
        rec["outcome"] = "succeeded"
    else:
        what = []
        if fault:
            what.append(f"fault: {fault}")
        if not collision_free:
            what.append("robot contact: " + ", ".join(contacts[:3]))
        if not met:
            what.append("task not met in the truth")
        if others:
            what.append("moved bystanders: " + ", ".join(others))
        rec.update(outcome="failed", failure="; ".join(what))
    return _done(rec, cpu0, wall0)


def _done(rec, cpu0, wall0) -> dict:
    rec["cpu_s"] = round(time.process_time() - cpu0, 2)
    rec["wall_s"] = round(time.perf_counter() - wall0, 2)
    return rec


# --- the table ------------------------------------------------------------------------------


def load_set(spec: str):
    """'paper', 'stacking', 'stacking:test' (ids starting test-), 'clutter:dev' (a folder)."""
    from twin.bench.tasks import load_tasks, ordered

    name, _, part = spec.partition(":")
    if name not in SETS:
        raise SystemExit(f"unknown set '{name}'; use {', '.join(SETS)}")
    folder = SETS[name]
    if name == "clutter":
        folders = [folder / part] if part else [folder / "dev", folder / "heldout"]
        tasks = ordered(load_tasks(folders))
    else:
        tasks = ordered(load_tasks([folder]))
        if part:
            tasks = [t for t in tasks if t.id.startswith(part)]
    return tasks


def _levels(text: str | None) -> dict[str, tuple[float, ...]]:
    out = dict(LEVELS)
    for item in (text or "").split(";"):
        if item.strip():
            k, _, v = item.partition("=")
            out[k.strip()] = tuple(float(x) for x in v.split(","))
    return out


def _range(text: str) -> range:
    a, _, b = text.partition(":")
    return range(int(a), int(b)) if b else range(int(a), int(a) + 1)


def flagged_by(rec: dict, budget_m: float, hold_factor: float = 1.0) -> list[str]:
    """The checks that, with a margin of budget_m (and a hold margin of 1/hold_factor),
    would have refused this run's plan."""
    m = rec.get("margins")
    if not m:
        return []
    out = []
    if m.get("hold_ratio") is not None and m["hold_ratio"] * hold_factor < 1.0:
        out.append("hold")
    if m["motion_clearance_m"] < budget_m:
        out.append("motion")
    if m["relation_slack_m"] < budget_m:
        out.append("relation")
    if m["geometry_least_m"] is not None and m["geometry_least_m"] < budget_m:
        out.append("geometry")
    return out


def summarise(records: list[dict]) -> dict:
    """One row of the table: success of the verified plans, the measured error budget (the
    95th percentile of how far moved objects ended from the twin's plan), and which
    failures a margin of that budget would have refused (and which successes)."""
    verified = [r for r in records if r["outcome"] in ("succeeded", "failed")]
    ok = [r for r in verified if r["outcome"] == "succeeded"]
    failed = [r for r in verified if r["outcome"] == "failed"]
    ends = sorted(v for r in verified for v in r.get("end_offsets_m", {}).values())
    budget = ends[int(0.95 * (len(ends) - 1))] if ends else 0.0
    # How much of the twin's hold ratio the truth keeps (5th percentile).
    factors = sorted(
        r["hold_ratio_true"] / r["margins"]["hold_ratio"]
        for r in verified
        if r.get("margins")
        and math.isfinite(r["margins"]["hold_ratio"])
        and r["margins"]["hold_ratio"] > 0
    )
    hold_factor = factors[int(0.05 * (len(factors) - 1))] if factors else 1.0
    for r in records:
        r["flagged_by"] = flagged_by(r, budget, hold_factor)
    return {
        "runs": len(records),
        "verified": len(verified),
        "succeeded": len(ok),
        "success_pct": round(100.0 * len(ok) / len(verified), 1) if verified else None,
        "not_verified": sum(r["outcome"] == "not verified" for r in records),
        "correctly_refused": sum(r["outcome"] == "correctly refused" for r in records),
        "end_offset_mm_median": round(1000 * statistics.median(ends), 1) if ends else None,
        "budget_mm": round(1000 * budget, 1),
        "hold_factor_p5": round(hold_factor, 2),
        "hold_margin_needed": round(1.0 / hold_factor, 2) if hold_factor > 0 else None,
        "slips": sum(bool(r.get("slips")) for r in verified),
        "failures_flagged": sum(bool(r["flagged_by"]) for r in failed),
        "successes_flagged": sum(bool(r["flagged_by"]) for r in ok),
        "failures": [
            {
                "task": r["task"],
                "seed": r["seed"],
                "what": r["failure"],
                "flagged_by": r["flagged_by"],
            }
            for r in failed
        ],
        "cpu_s": round(sum(r["cpu_s"] for r in records), 1),
    }


def print_table(table: list[dict]) -> None:
    print(
        "kind       level  verified  succeeded  success %  end offset mm median/p95  "
        "failures flagged  successes flagged  not verified  slips  hold margin needed"
    )
    for r in table:
        pct = r["success_pct"] if r["success_pct"] is not None else "-"
        print(
            f"{r['kind']:9s} {r['level']:6.2f}  {r['verified']:8d}  {r['succeeded']:9d}  "
            f"{pct:>9}  {r['end_offset_mm_median']}/{r['budget_mm']:<19}  "
            f"{r['failures_flagged']:>7d}/{r['verified'] - r['succeeded']:<8d}  "
            f"{r['successes_flagged']:>9d}/{r['succeeded']:<7d}  {r['not_verified']:>12d}  "
            f"{r.get('slips', 0):>5d}  {r.get('hold_margin_needed')}"
        )
        for f in r["failures"]:
            print(
                f"    failed: {f['task']} seed {f['seed']}: {f['what']} (flagged by {f['flagged_by']})"
            )


def _tasks(sets: str, only: str | None) -> list:
    tasks = [t for spec in sets.split(",") for t in load_set(spec)]
    if only:
        keep = set(only.split(","))
        tasks = [t for t in tasks if t.id in keep]
    return tasks


# A worker's tasks, method and cell (``_init_worker``).
_WORKER: dict = {}


def _init_worker(sets: str, only: str | None) -> None:
    from twin.bench.methods import build_methods
    from twin.cell import load_cell_config

    logging.getLogger("drake").setLevel(logging.ERROR)
    (method,) = build_methods(
        ("reference",), llm="offline", verifier="twin", experiences_dir=str(EXPERIENCES)
    )
    _WORKER.update(tasks=_tasks(sets, only), method=method, cell=load_cell_config())


def _run_work(item: tuple[str, float, int, int]) -> dict:
    kind, level, i, seed = item
    w = _WORKER
    rec = run_one(w["tasks"][i], w["method"], w["cell"], errors_for(kind, level), seed)
    rec.update(kind=kind, level=level)
    return rec


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument(
        "--sets", default="paper", help="comma-separated: paper, stacking[:test], clutter[:dev]"
    )
    p.add_argument("--kinds", default="target", help=f"comma-separated: {', '.join(LEVELS)}")
    p.add_argument("--levels", help="override levels, e.g. 'pose=1,3;joint=0.1'")
    p.add_argument("--seeds", type=_range, default=range(0, 1))
    p.add_argument("--only", help="comma-separated task ids")
    p.add_argument("--json", type=Path, help="write every run and the table here")
    p.add_argument("--report", type=Path, help="print the table of an earlier --json file")
    p.add_argument("--jobs", type=int, default=1, help="runs at once, in this many processes")
    args = p.parse_args(argv)
    if args.jobs < 1:
        p.error(f"--jobs must be at least 1, not {args.jobs}")
    if args.report:
        runs = json.loads(args.report.read_text())["runs"]
        groups: dict = {}
        for r in runs:
            groups.setdefault((r["kind"], r["level"]), []).append(r)
        print_table([{"kind": k, "level": v, **summarise(rs)} for (k, v), rs in groups.items()])
        return 0
    logging.getLogger("drake").setLevel(logging.ERROR)
    tasks = _tasks(args.sets, args.only)
    levels = _levels(args.levels)
    for kind in args.kinds.split(","):
        if kind not in levels:
            p.error(f"unknown error kind '{kind}'; use {', '.join(LEVELS)}")
    cpu0, wall0 = time.process_time(), time.perf_counter()
    work = [
        (kind, level, i, seed)
        for kind in args.kinds.split(",")
        for level in levels[kind]
        for i in range(len(tasks))
        for seed in args.seeds
    ]
    if args.jobs > 1:
        from concurrent.futures import ProcessPoolExecutor

        pool = ProcessPoolExecutor(
            max_workers=args.jobs, initializer=_init_worker, initargs=(args.sets, args.only)
        )
        done = pool.map(_run_work, work)
    else:
        _init_worker(args.sets, args.only)
        pool, done = None, map(_run_work, work)
    table, records = [], []
    for rec in done:
        print(
            f"{rec['kind']:9s} {rec['level']:5.2f} {rec['task']:34s} {rec['outcome']:18s} "
            f"{rec.get('failure', '')} margins {rec.get('margins')} "
            f"end offsets {rec.get('end_offsets_m')} cpu {rec['cpu_s']} s",
            flush=True,
        )
        records.append(rec)
    if pool is not None:
        pool.shutdown()
    groups: dict = {}
    for rec in records:
        groups.setdefault((rec["kind"], rec["level"]), []).append(rec)
    for (kind, level), rs in groups.items():
        table.append({"kind": kind, "level": level, **summarise(rs)})
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    print()
    print_table(table)
    runs_cpu = sum(r["cpu_s"] for r in records)
    print(
        f"CPU {runs_cpu:.0f} s in the runs ({args.jobs} process(es); this process {cpu:.0f} s), "
        f"wall {wall:.0f} s"
    )
    if args.json:
        args.json.write_text(
            json.dumps({"table": table, "runs": records, "cpu_s": runs_cpu}, indent=2)
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
