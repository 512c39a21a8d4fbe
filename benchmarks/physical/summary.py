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


def _state(task, entries: list[dict]):
    """A plan or executed `state` as a Scene, with the task scene's support flags, container
    flags and walls (a state lists shape, size, pose, z and on only)."""
    from twin.scene import scene_from_dict

    ws = {"size": [task.scene.workspace.size_x, task.scene.workspace.size_y]}
    data = {"name": "state", "workspace": ws, "objects": [dict(o) for o in entries]}
    known = {o.id: o for o in task.scene.objects}
    for o in data["objects"]:
        k = known[o["id"]]
        if k.support:
            o["support"] = True
        if k.container:
            o["container"], o["wall"] = True, k.wall
        if k.stackable is not None:
            o["stackable"] = k.stackable
    return scene_from_dict(data, validate=False)


def _satisfied(run: dict, task, *, executed: bool) -> bool:
    """Whether the run satisfies the task as this set states it (scored again, so that a
    corrected expectation counts): the plan's own states, or with the simulated end state
    as the last one (valid against the task scene, anything moved concerned)."""
    from twin.bench.scoring import meets, score_states
    from twin.relations import validity_violations

    if task.expect_refusal:
        return run["status"] == "refused" and bool(run.get("reason"))
    if run["status"] != "ok":
        return False
    allowed = set(task.may_move)
    states = [_state(task, s["state"]) for s in run["steps"]]
    moved = [
        [m["id"] for m in s["moves"]]
        + [a["id"] for a in s.get("moved_aside", []) if a["id"] in allowed]
        for s in run["steps"]
    ]
    if len(states) != len(task.expect) or not all(
        s.ok for s in score_states(task, states, moved=moved)
    ):
        return False
    if not executed:
        return True
    final = (run.get("executed") or {}).get("state")
    if final is None:
        return False
    end = _state(task, final)
    every = sorted({i for m in moved for i in m})
    if validity_violations(task.scene, end, concerned=every):
        return False
    return meets(end, task.expect[-1])[0]


def _needless(run: dict, task) -> int:
    """Moves that change nothing the task asks: every move of a one-step task whose
    expectation already holds in its scene, else each move that leaves its object where it
    stood (picked up and put back)."""
    import math

    from twin.bench.scoring import meets

    if run["status"] != "ok":
        return 0
    moves = [m for s in run["steps"] for m in [*s["moves"], *s.get("moved_aside", [])]]
    if len(task.expect) == 1 and meets(task.scene, task.expect[0])[0]:
        return len(moves)
    out = 0
    for m in moves:
        o = task.scene.get(m["id"]) if task.scene.has(m["id"]) else None
        if o is not None and math.hypot(o.pose.x - m["to"][0], o.pose.y - m["to"][1]) < 0.002:
            out += 1
    return out


def _error(run: dict) -> bool:
    """Whether the execution stopped with an error (motion refused: nothing moved)."""
    return bool((run.get("executed") or {}).get("error"))


def _planned(run: dict, task) -> bool:
    """Whether the plan itself (its states, before execution) satisfies the task."""
    return _satisfied(run, task, executed=False)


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
    print(
        "| category | tasks | planned | executed in sim | wrong | must-refuse refused | "
        "needless moves |"
    )
    print("|---|---|---|---|---|---|---|")
    for cat in (*CATEGORIES, "all"):
        chosen = [i for i in ids if cat == "all" or _category(i) == cat]
        if not chosen:
            continue
        n = len(chosen)
        planned = sum(i in runs and _planned(runs[i], tasks[i]) for i in chosen)
        sat = sum(i in runs and _satisfied(runs[i], tasks[i], executed=True) for i in chosen)
        # Wrong: an ok plan that does not satisfy the task (a must-refuse one planned too);
        # one whose execution stopped before moving (motion refused it) has failed instead.
        wrong = sum(
            i in runs
            and runs[i]["status"] == "ok"
            and not _error(runs[i])
            and not _satisfied(runs[i], tasks[i], executed=True)
            for i in chosen
        )
        must = [i for i in chosen if tasks[i].expect_refusal]
        refused = sum(i in runs and runs[i]["status"] == "refused" for i in must)
        needless = sum(_needless(runs[i], tasks[i]) for i in chosen if i in runs)
        print(
            f"| {cat} | {n} | {planned}/{n} ({100 * planned / n:.0f}%) | "
            f"{sat}/{n} ({100 * sat / n:.0f}%) | {wrong} | {refused}/{len(must)} | {needless} |"
        )
    for i in ids:
        r = runs.get(i)
        if r is None:
            print(f"- {i}: no result (did not load)")
        elif not _satisfied(r, tasks[i], executed=True):
            why = r["score"].get("reason") or r.get("reason") or ""
            kind = "failed" if _error(r) else "wrong" if r["status"] == "ok" else r["status"]
            print(f"- {i}: {kind}: {why[:200] or 'the corrected expectation is not met'}")
        elif tasks[i].expect_refusal:
            print(f"- {i}: refused as it must: {(r.get('reason') or '')[:200]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
