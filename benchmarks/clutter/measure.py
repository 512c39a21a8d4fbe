"""Crowded-table figures: satisfied / wrong / refused per split, planning time, bystanders.

Runs the offline reference method with the twin verifier (Drake geometry + reachability)
on the dev and held-out tasks of ``benchmarks/clutter`` and prints, per split: tasks
satisfied, wrong executions, refusals, making-room tasks satisfied, the median and
largest planning time (wall and this process's CPU), and the tasks that moved a
bystander without needing to (a task with no ``may_move``). With ``--execute sim`` every
ok plan is also motion planned and simulated and its read-back end state is scored; the
simulated runs that touched anything are counted.

    .venv/bin/python benchmarks/clutter/measure.py [--execute sim] [--no-make-room]
        [--json OUT.json] [--pictures DIR]

Planning time is ``plan_instruction``'s wall time and this process's CPU time while
planning (Drake's checks may use both cores); execution is not counted in either.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from dataclasses import replace
from pathlib import Path

from twin.bench.methods import build_methods
from twin.bench.pictures import draw_task
from twin.bench.runner import SimExecution, run_task
from twin.bench.scoring import TaskScore, score_plan
from twin.bench.tasks import load_tasks, ordered
from twin.errors import TwinError

HERE = Path(__file__).resolve().parent
SPLITS = ("dev", "heldout")
# The shipped experiences only, as `twin bench` uses by default (no learned ones).
EXPERIENCES = HERE.parents[1] / "experiences"


def _measure(tasks, method, *, execute, make_room: bool, pictures: Path | None) -> list[dict]:
    rows = []
    for task in tasks:
        # Planning alone (CPU of this process), then the same plan executed and scored.
        cpu0 = time.process_time()
        run = run_task(task, method, make_room=make_room)
        cpu = time.process_time() - cpu0
        if execute is not None and run.result.ok:
            try:
                final, executed = execute(task.scene, run.result)
                score = score_plan(task, run.result, final_state=final)
            except TwinError as e:
                final, executed = None, {"error": str(e)}
                score = TaskScore("failed", (), f"execution: {e}")
            run = replace(run, executed=executed, final=final, score=score)
        if pictures is not None:
            draw_task(task, [run], pictures / f"{task.id}.png")
        aside = [a.id for s in run.result.steps for a in s.moved_aside]
        executed = run.executed or {}
        rows.append(
            {
                "task": task.id,
                "objects": len(task.scene.objects),
                "category": task.category,
                "outcome": run.score.outcome,
                "reason": run.score.reason,
                "planning_s": run.result.planning_s,
                "cpu_s": cpu,
                "moved_aside": aside,
                "may_move": list(task.may_move),
                "needless": bool(aside) and not task.may_move,
                "collision_free": executed.get("collision_free") if executed else None,
            }
        )
        print(
            f"  {task.id:34s} {run.score.outcome:9s} plan {run.result.planning_s:5.2f} s "
            f"(cpu {cpu:5.2f} s) aside {aside or '-'}"
            + (f" contact-free {executed.get('collision_free')}" if executed else ""),
            flush=True,
        )
    return rows


def _summary(rows: list[dict]) -> dict:
    n = len(rows)
    ok = [r for r in rows if r["outcome"] == "satisfied"]
    room = [r for r in rows if r["category"] == "make_room"]
    planning = [r["planning_s"] for r in rows]
    cpu = [r["cpu_s"] for r in rows]
    big = [r["planning_s"] for r in rows if r["objects"] >= 15]
    executed = [r for r in rows if r["collision_free"] is not None]
    return {
        "tasks": n,
        "satisfied": len(ok),
        "satisfied_pct": round(100 * len(ok) / n, 1) if n else 0.0,
        "wrong": sum(r["outcome"] == "wrong" for r in rows),
        "refused": sum(r["outcome"] == "refused" for r in rows),
        "failed": sum(r["outcome"] == "failed" for r in rows),
        "make_room_satisfied": f"{sum(r['outcome'] == 'satisfied' for r in room)}/{len(room)}",
        "needless_moves": sum(r["needless"] for r in rows),
        "planning_median_s": round(statistics.median(planning), 3) if planning else None,
        "planning_max_s": round(max(planning), 3) if planning else None,
        "cpu_median_s": round(statistics.median(cpu), 3) if cpu else None,
        "planning_median_15_objects_s": round(statistics.median(big), 3) if big else None,
        "executed": len(executed),
        "executed_contact_free": sum(bool(r["collision_free"]) for r in executed),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--execute", choices=("sim",), help="also simulate every ok plan")
    ap.add_argument("--no-make-room", action="store_true", help="planners never move aside")
    ap.add_argument("--json", type=Path, help="write the rows and summaries here")
    ap.add_argument("--pictures", type=Path, help="save a before/after picture of each task")
    args = ap.parse_args()
    execute = SimExecution() if args.execute == "sim" else None
    out: dict = {"command": "benchmarks/clutter/measure.py", "splits": {}}
    for split in SPLITS:
        tasks = ordered(load_tasks([HERE / split]))
        # One method (and verifier cache) per split, as `twin bench` builds it.
        (method,) = build_methods(
            ("reference",), llm="offline", verifier="twin", experiences_dir=str(EXPERIENCES)
        )
        print(f"{split}: {len(tasks)} tasks", flush=True)
        rows = _measure(
            tasks,
            method,
            execute=execute,
            make_room=not args.no_make_room,
            pictures=args.pictures,
        )
        summary = _summary(rows)
        out["splits"][split] = {"summary": summary, "rows": rows}
        print(f"{split}: {json.dumps(summary)}", flush=True)
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
