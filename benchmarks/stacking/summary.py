"""The stacking benchmark's figures from a `twin bench ... --execute sim` output folder.

    twin bench benchmarks/stacking --out /tmp/st --methods reference --execute sim
    python benchmarks/stacking/summary.py /tmp/st

Per split (dev: tuned on; test: held out; fresh: held out, written later, run once) and in all: tasks satisfied (scored by the SPEC
relations on the simulated end state), wrong executions, impossible tasks refused, towers
(stacks on a non-support) standing after the 2 s hold, and how far every placed object
settled from its planned pose (the targets: 5 mm and 2 deg).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path


def _split(task_id: str) -> str:
    return task_id.split("-", 1)[0]


def _state(entries: list[dict]) -> dict[str, dict]:
    return {e["id"]: e for e in entries}


def _settle(run: dict) -> list[tuple[str, float, float]]:
    """(id, distance m, turn deg) of each object the plan placed, planned vs simulated."""
    executed = run.get("executed") or {}
    if "state" not in executed or not run.get("steps"):
        return []
    planned = _state(run["steps"][-1]["state"])
    final = _state(executed["state"])
    placed = {m["id"] for s in run["steps"] for m in s["moves"]}
    out = []
    for oid in sorted(placed):
        p, f = planned[oid], final[oid]
        d = math.dist([*p["pose"][:2], p.get("z", 0.0)], [*f["pose"][:2], f.get("z", 0.0)])
        turn = abs((f["pose"][2] - p["pose"][2] + 180.0) % 360.0 - 180.0)
        out.append((oid, d, turn))
    return out


def _towers(run: dict, supports: set[str]) -> tuple[int, int]:
    """(stacked pairs planned, those still resting on each other in the simulated end state).

    A stacked pair is an object on an object that is not a plate, tray or container.
    """
    executed = run.get("executed") or {}
    if "state" not in executed or not run.get("steps"):
        return 0, 0
    planned = _state(run["steps"][-1]["state"])
    final = _state(executed["state"])
    planned_pairs = [
        (o["id"], o["on"]) for o in planned.values() if o.get("on") and o["on"] not in supports
    ]
    standing = sum(final[a].get("on") == b for a, b in planned_pairs)
    return len(planned_pairs), standing


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="the --out folder of twin bench")
    ap.add_argument("--method", default="reference")
    args = ap.parse_args(argv)
    folder = args.out / args.method
    runs = [json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))]
    if not runs:
        print(f"{folder}: no task results; run twin bench first", file=sys.stderr)
        return 2
    from twin.bench.tasks import load_tasks

    here = Path(__file__).parent
    tasks = {t.id: t for t in load_tasks([here])}
    rows = []
    for split in ("dev", "test", "fresh", "all"):
        chosen = [r for r in runs if split == "all" or _split(r["task"]["id"]) == split]
        if not chosen:
            continue
        n = len(chosen)
        sat = sum(r["score"]["satisfied"] for r in chosen)
        wrong = sum(r["score"]["outcome"] == "wrong" for r in chosen)
        impossible = [r for r in chosen if tasks[r["task"]["id"]].expect_refusal]
        refused = sum(r["status"] == "refused" for r in impossible)
        executed = [r for r in chosen if (r.get("executed") or {}).get("state")]
        planned_t = standing = 0
        settles = []
        for r in executed:
            supports = {o.id for o in tasks[r["task"]["id"]].scene.objects if o.support}
            a, b = _towers(r, supports)
            planned_t += a
            standing += b
            settles += _settle(r)
        worst_d = max((d for _, d, _ in settles), default=0.0)
        worst_t = max((t for _, _, t in settles), default=0.0)
        within = sum(d <= 0.005 and t <= 2.0 for _, d, t in settles)
        collision_free = sum(bool(r["executed"].get("collision_free")) for r in executed)
        rows.append(
            f"| {split} | {n} | {sat}/{n} ({100 * sat / n:.0f}%) | {wrong} | "
            f"{refused}/{len(impossible)} | {standing}/{planned_t} | {within}/{len(settles)} | "
            f"{worst_d * 1000:.1f} mm, {worst_t:.1f} deg | {collision_free}/{len(executed)} |"
        )
    print(
        "| split | tasks | satisfied (sim end state) | wrong | impossible refused | "
        "stacked pairs standing after 2 s | placed within 5 mm / 2 deg | worst settle | "
        "executions collision-free |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    failed = [r for r in runs if not r["score"]["satisfied"]]
    for r in failed:
        why = r["score"].get("reason") or r.get("reason") or ""
        print(f"- {r['task']['id']}: {r['score']['outcome']}: {why[:160]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
