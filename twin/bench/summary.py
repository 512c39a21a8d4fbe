"""Summary figures of a benchmark run: per method, per category and overall."""

from __future__ import annotations

import platform
from collections.abc import Sequence
from typing import Any

from twin import __version__
from twin.bench.runner import TaskRun
from twin.bench.tasks import CATEGORIES


def _stats(runs: Sequence[TaskRun]) -> dict[str, Any]:
    n = len(runs)
    count = {
        o: sum(r.score.outcome == o for r in runs)
        for o in ("satisfied", "wrong", "refused", "failed")
    }
    out: dict[str, Any] = {
        "tasks": n,
        "satisfied": count["satisfied"],
        "success_rate": round(count["satisfied"] / n, 4) if n else None,
        "wrong": count["wrong"],
        "refused": count["refused"],
        "failed": count["failed"],
        "mean_llm_calls": round(sum(r.llm_calls for r in runs) / n, 3) if n else None,
        "mean_wall_s": round(sum(r.wall_s for r in runs) / n, 4) if n else None,
    }
    executed = [r.executed for r in runs if r.executed is not None and "error" not in r.executed]
    if executed:
        # --execute sim: how many executions touched something they should not have.
        out["executed"] = len(executed)
        out["collisions"] = sum(not e.get("collision_free", True) for e in executed)
    return out


def categories_of(runs: Sequence[TaskRun]) -> list[str]:
    """The categories present, the paper's three first."""
    seen = {r.task.category for r in runs}
    return [c for c in CATEGORIES if c in seen] + sorted(seen - set(CATEGORIES))


def versions() -> dict[str, str]:
    """twin, drake and python versions (drake read from package metadata, no import)."""
    from importlib.metadata import version

    return {"twin": __version__, "drake": version("drake"), "python": platform.python_version()}


def summarise(runs: Sequence[TaskRun], *, meta: dict[str, Any] | None = None) -> dict[str, Any]:
    """The ``summary.json`` structure.

    ``methods[m].categories[c]`` and ``methods[m].overall`` hold the success rate (share of
    tasks satisfied), wrong executions, refusals, failures, mean LLM calls and wall time
    per task; ``mean_success_rate`` is the mean of the category rates (the paper's "mean").
    """
    methods: dict[str, Any] = {}
    cats = categories_of(runs)
    for name in dict.fromkeys(r.method for r in runs):
        mine = [r for r in runs if r.method == name]
        per_cat = {c: _stats([r for r in mine if r.task.category == c]) for c in cats}
        rates = [s["success_rate"] for s in per_cat.values() if s["tasks"]]
        first = mine[0].info
        methods[name] = {
            "backend": first.get("backend"),
            "verifier": first.get("verifier"),
            "verified": first.get("verified"),
            "categories": per_cat,
            "overall": _stats(mine),
            "mean_success_rate": round(sum(rates) / len(rates), 4) if rates else None,
            "outcomes": {r.task.id: r.score.outcome for r in mine},
        }
    return {**(meta or {}), "versions": versions(), "categories": cats, "methods": methods}
