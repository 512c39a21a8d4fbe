"""The closed loop on the paper's 15 tasks in simulation, with a random disturbance in half the runs.

Each task runs twice as `twin run --sim` does (perceive with the twin's D435, plan and
verify offline with the shipped experiences, then pick-and-place by pick-and-place with a
look after each): once undisturbed and once with a random disturbance (nudge 3-8 cm after a
release, a grasp that slips, an object removed), drawn with seed BASE + task index. The
simulated truth (never shown to the loop) decides the outcome of each disturbed run:

- detected: a look after the disturbance found the object off the plan;
- recovered: detected, re-planned, and the true final table meets the task;
- stopped correctly: the run stopped naming the disturbed object (a removed object);
- missed: the disturbance (larger than 2 cm) was not noticed, or the run ended "done"
  with a true table that fails the task.

A remembered failure is a run the loop would remember (done, the table as seen satisfies
the instruction) whose true table fails the task. The look step's wall time (capture,
perception, comparison) is reported per pick-and-place, with the arm time of the extra
returns to the look pose.

Targets: 100 % of disturbances > 2 cm detected, >= 90 % recovered by re-planning (of the
recoverable: nudges and slips), 0 remembered failures, look step <= 1.5 s per pick-and-place.
Dev seeds (tuning): --base 0; held-out seeds (reported): --base 1000.

    .venv/bin/python benchmarks/closed_loop.py --base 0 --out /tmp/closed_loop_dev
    .venv/bin/python benchmarks/closed_loop.py --base 1000 --out /tmp/closed_loop_heldout
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")

# A disturbance larger than this must be detected, metres.
MUST_DETECT_M = 0.02


def _planner():
    from twin.pipeline import plan_instruction
    from twin.reasoning.setup import build_reasoning
    from twin.verification import make_verifier

    reasoning = build_reasoning("offline", learned=False)
    verifier = make_verifier("twin")

    def plan(scene, instruction):
        return plan_instruction(
            scene,
            instruction,
            planner=reasoning.planner,
            parse=reasoning.parse,
            retriever=reasoning.retriever,
            verifier=verifier,
        )

    return plan


def _meets_task(task, scene) -> bool:
    from twin.bench.scoring import meets

    return bool(task.expect) and meets(scene, task.expect[-1])[0]


def _effect_m(d, expected, truth_after) -> float:
    """How far the disturbance left its object from where the plan expected it."""
    if d.kind == "remove":
        return math.inf
    if not truth_after.has(d.object_id) or not expected.has(d.object_id):
        return math.inf
    a, b = truth_after.get(d.object_id).pose, expected.get(d.object_id).pose
    return math.hypot(a.x - b.x, a.y - b.y)


def run_one(task, plan, cell, *, seed: int | None) -> dict:
    """One task, undisturbed (seed None) or with random_disturbance(seed)."""
    from twin.commands.run import plan_motion_on
    from twin.execution.closed_loop import LoopSetup, run_closed_loop
    from twin.execution.disturb import random_disturbance
    from twin.execution.sim_cell import SimCell
    from twin.perception.observe import observe_scene

    t0 = time.perf_counter()
    observed = observe_scene(task.scene, cell=cell).scene
    result = plan(observed, task.instruction)
    record: dict = {"task": task.id, "seed": seed, "plan": result.status}
    if not result.ok:
        record["outcome"] = "not planned"
        return record
    picked = [m.id for s in result.steps for m in getattr(s, "executed_moves", s.moves)]
    disturbance = random_disturbance(seed, task.scene, picked) if seed is not None else None
    world = SimCell(task.scene, cell=cell, disturbances=[disturbance] if disturbance else [])
    motion = plan_motion_on(cell)
    setup = LoopSetup(
        camera=world,
        replan=lambda scene: plan(scene, task.instruction),
        plan_motion=motion,
    )
    # The truth right after each pick-and-place's disturbance, for the effect size.
    truths, arm_s = [], []
    execute = world.execute

    def recording_execute(motion_plan, **kw):
        out = execute(motion_plan, **kw)
        truths.append(world.truth)
        arm_s.append(motion_plan.duration_s)
        return out

    world.execute = recording_execute
    first = motion(observed, result, start_q=world.q())
    loop = run_closed_loop(result, arm=world, setup=setup, first=first)
    seen_ok = loop.status == "done" and loop.satisfied
    true_ok = _meets_task(task, world.truth)
    n_picks = len(loop.executions)
    record.update(
        picks=n_picks,
        loop=loop.status,
        reason=loop.reason,
        replans=loop.replans,
        satisfied_as_seen=loop.satisfied,
        true_final_meets_task=true_ok,
        remembered_failure=seen_ok and not true_ok,
        look_s=[round(v.seconds, 3) for v in loop.looks],
        look_cpu_s=[round(v.cpu_seconds, 3) for v in loop.looks],
        # Each pick-and-place returns to the look pose (the open-loop plan only at the
        # end): the arm time this adds, against the whole plan's motion planned at once.
        extra_arm_s=round(sum(arm_s) - first.duration_s, 3) if seed is None else None,
        wall_s=round(time.perf_counter() - t0, 2),
        false_alarms=sum(1 for v in loop.looks if v.action != "continue") if seed is None else 0,
    )
    if disturbance is None:
        record["outcome"] = "clean" if true_ok else "clean run failed"
        return record
    applied = world.applied[0] if world.applied else None
    record["disturbance"] = (applied or disturbance).to_json()
    if applied is None:
        record["outcome"] = "not applied"  # the run stopped before it could happen
        return record
    at = min(
        applied.after_pick if applied.kind != "slip" else _slip_pick(loop, applied), n_picks - 1
    )
    effect = _effect_m(applied, loop.looks[at].expected, truths[at])
    detected = any(v.action != "continue" for v in loop.looks[at:])
    named = loop.reason is not None and applied.object_id in loop.reason
    record.update(effect_m=None if math.isinf(effect) else round(effect, 4), detected=detected)
    if effect <= MUST_DETECT_M and not detected:
        record["outcome"] = "small, not detected"
    elif not detected:
        record["outcome"] = "missed"
    elif loop.status == "done" and true_ok:
        record["outcome"] = "recovered"
    elif loop.status == "stopped" and named:
        record["outcome"] = "stopped correctly"
    elif loop.status == "stopped":
        record["outcome"] = "stopped, other reason"
    else:
        record["outcome"] = "missed"
    return record


def _slip_pick(loop, d) -> int:
    for i, look in enumerate(loop.looks):
        if look.object_id == d.object_id:
            return i
    return 0


def summarise(records: list[dict]) -> dict:
    disturbed = [r for r in records if r.get("seed") is not None and "disturbance" in r]
    must = [r for r in disturbed if r.get("effect_m") is None or r["effect_m"] > MUST_DETECT_M]
    recoverable = [r for r in must if r["disturbance"]["kind"] != "remove"]
    removals = [r for r in must if r["disturbance"]["kind"] == "remove"]
    looks = [s for r in records for s in r.get("look_s", [])]
    cpu = [s for r in records for s in r.get("look_cpu_s", [])]
    picks = sum(r.get("picks", 0) for r in records)
    clean = [r for r in records if r.get("extra_arm_s") is not None]
    extra = sum(r["extra_arm_s"] for r in clean)
    clean_picks = sum(r["picks"] for r in clean)

    def count(rs, outcome):
        return sum(1 for r in rs if r["outcome"] == outcome)

    return {
        "runs": len(records),
        "disturbed": len(disturbed),
        "larger_than_2cm": len(must),
        "detected": sum(1 for r in must if r["detected"]),
        "recoverable": len(recoverable),
        "recovered": count(recoverable, "recovered"),
        "removals": len(removals),
        "stopped_correctly": count(must, "stopped correctly"),
        "missed": count(must, "missed"),
        "stopped_other": count(must, "stopped, other reason"),
        "remembered_failures": sum(1 for r in records if r.get("remembered_failure")),
        "clean_runs": sum(1 for r in records if r.get("seed") is None),
        "clean_ok": sum(1 for r in records if r.get("outcome") == "clean"),
        "false_alarms": sum(r.get("false_alarms", 0) for r in records),
        "picks": picks,
        "look_s_median": round(statistics.median(looks), 3) if looks else None,
        "look_s_max": round(max(looks), 3) if looks else None,
        "look_s_p90": round(sorted(looks)[int(0.9 * (len(looks) - 1))], 3) if looks else None,
        "look_cpu_s_median": round(statistics.median(cpu), 3) if cpu else None,
        "look_cpu_s_max": round(max(cpu), 3) if cpu else None,
        "extra_arm_s_per_pick": round(extra / clean_picks, 3) if clean_picks else None,
        "not_planned": sum(1 for r in records if r["outcome"] == "not planned"),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tasks", default=str(ROOT / "benchmarks" / "paper"))
    parser.add_argument("--base", type=int, default=1000, help="seed of task i is BASE + i")
    parser.add_argument("--only", help="comma-separated task ids")
    parser.add_argument("--no-clean", action="store_true", help="skip the undisturbed runs")
    parser.add_argument("--out", default="/tmp/closed_loop")
    args = parser.parse_args(argv)

    from twin.bench.tasks import load_tasks, ordered
    from twin.cell import load_cell_config

    # A task's seed is BASE + its index among all the tasks, with or without --only.
    tasks = list(enumerate(ordered(load_tasks([args.tasks]))))
    if args.only:
        keep = set(args.only.split(","))
        tasks = [(i, t) for i, t in tasks if t.id in keep]
    plan, cell = _planner(), load_cell_config()
    records = []
    for i, task in tasks:
        for seed in ([None] if not args.no_clean else []) + [args.base + i]:
            rec = run_one(task, plan, cell, seed=seed)
            records.append(rec)
            d = rec.get("disturbance")
            what = f"{d['kind']}:{d['id']}" if d else "clean"
            print(
                f"{task.id:13s} {what:18s} {rec['outcome']:20s} effect "
                f"{rec.get('effect_m')} m, {rec.get('replans', 0)} re-plan(s), looks "
                f"{rec.get('look_s')} s, {rec.get('wall_s')} s"
                + (f" | {rec['reason']}" if rec.get("reason") else ""),
                flush=True,
            )
    summary = summarise(records)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "runs.json").write_text(json.dumps(records, indent=2))
    (out / "summary.json").write_text(json.dumps({"base": args.base, **summary}, indent=2))
    print(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
