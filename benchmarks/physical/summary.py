"""The physical-skills benchmark's figures from a `twin bench ... --execute sim` folder.

    twin bench benchmarks/physical --out /tmp/phys --methods reference --execute sim
    python benchmarks/physical/summary.py /tmp/phys [--all-tasks]

Per category (container, flat, needless, stack, tight) and in all: tasks whose plan meets
the task (planned: the plan's own states, scored by the SPEC relations), tasks satisfied in
simulation (executed: the simulated end state scored), wrong executions, and the must-refuse
tasks refused. With --all-tasks a task of the set that has no result (it did not load) counts
as failed. Each task not satisfied is listed with its reason.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

CATEGORIES = ("container", "flat", "needless", "stack", "tight")


def _category(task_id: str) -> str:
    return task_id.removeprefix("phys-").split("-", 1)[0]


def _planned(run: dict, task) -> bool:
    """Whether the plan itself (its states, before execution) satisfies the task."""
    from twin.bench.scoring import score_states
    from twin.scene import scene_from_dict

    if task.expect_refusal:
        return run["status"] == "refused" and bool(run.get("reason"))
    if run["status"] != "ok":
        return False
    ws = {"size": [task.scene.workspace.size_x, task.scene.workspace.size_y]}
    states, moved = [], []
    allowed = set(task.may_move)
    for s in run["steps"]:
        data = {"name": "state", "workspace": ws, "objects": [dict(o) for o in s["state"]]}
        # The scene's container flags and walls: the plan state lists shape and size only.
        known = {o.id: o for o in task.scene.objects}
        for o in data["objects"]:
            k = known[o["id"]]
            if k.support:
                o["support"] = True
            if k.container:
                o["container"], o["wall"] = True, k.wall
        states.append(scene_from_dict(data, validate=False))
        moved.append(
            [m["id"] for m in s["moves"]]
            + [a["id"] for a in s.get("moved_aside", []) if a["id"] in allowed]
        )
    scores = score_states(task, states, moved=moved)
    return len(states) == len(task.expect) and all(s.ok for s in scores)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="the --out folder of twin bench")
    ap.add_argument("--method", default="reference")
    ap.add_argument(
        "--all-tasks", action="store_true", help="count the set's tasks without a result as failed"
    )
    args = ap.parse_args(argv)
    folder = args.out / args.method
    runs = {r["task"]["id"]: r for r in (json.loads(p.read_text()) for p in folder.glob("*.json"))}
    if not runs:
        print(f"{folder}: no task results; run twin bench first", file=sys.stderr)
        return 2
    from twin.bench.tasks import load_tasks

    tasks = {t.id: t for t in load_tasks([Path(__file__).parent])}
    ids = sorted(tasks if args.all_tasks else (i for i in runs if i in tasks))
    print("| category | tasks | planned | executed in sim | wrong | must-refuse refused |")
    print("|---|---|---|---|---|---|")
    for cat in (*CATEGORIES, "all"):
        chosen = [i for i in ids if cat == "all" or _category(i) == cat]
        if not chosen:
            continue
        n = len(chosen)
        planned = sum(i in runs and _planned(runs[i], tasks[i]) for i in chosen)
        sat = sum(i in runs and runs[i]["score"]["satisfied"] for i in chosen)
        wrong = sum(i in runs and runs[i]["score"]["outcome"] == "wrong" for i in chosen)
        must = [i for i in chosen if tasks[i].expect_refusal]
        refused = sum(i in runs and runs[i]["status"] == "refused" for i in must)
        print(
            f"| {cat} | {n} | {planned}/{n} ({100 * planned / n:.0f}%) | "
            f"{sat}/{n} ({100 * sat / n:.0f}%) | {wrong} | {refused}/{len(must)} |"
        )
    for i in ids:
        r = runs.get(i)
        if r is None:
            print(f"- {i}: no result (did not load)")
        elif not r["score"]["satisfied"]:
            why = r["score"].get("reason") or r.get("reason") or ""
            print(f"- {i}: {r['score']['outcome']}: {why[:200]}")
        elif tasks[i].expect_refusal:
            print(f"- {i}: refused as it must: {(r.get('reason') or '')[:200]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
