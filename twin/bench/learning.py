"""Learning from the past, measured: success rate against the size of the memory.

The reference method starts from an empty (or a given, small) experience store in a
folder of the output, never the repository's ``experiences/``. It works through the tasks
in a seeded order, ``epochs`` times; each verified (ok) plan is recorded as new
experiences (``record_success``). Every ``eval_every`` tasks, and at the start, the whole
task set is planned with the memory as it is (nothing recorded) and scored: those are the
curve's points.
"""

from __future__ import annotations

import random
import shutil
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from twin.bench.methods import build_methods
from twin.bench.runner import run_task
from twin.bench.tasks import Task
from twin.errors import ConfigError
from twin.reasoning.memory import load_experiences, record_success

CHART = "learning_curve.png"


def _memory_dir(out: Path, memory: str | None) -> Path:
    folder = out / "learning" / "memory"
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    if memory:
        src = Path(memory)
        if not src.is_dir():
            raise ConfigError(f"--memory {memory}: no such experience folder")
        for f in sorted(src.glob("*.yaml")):
            shutil.copy(f, folder / f.name)
    return folder


def learning_curve(
    tasks: Sequence[Task],
    *,
    out: Path,
    llm: str = "offline",
    memory: str | None = None,
    epochs: int = 2,
    seed: int = 0,
    verifier: str = "auto",
    no_verify: bool = False,
    retrieval: str = "embedding",
    max_rounds: int | None = None,
    eval_every: int = 5,
    learn_from: Sequence[Task] | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Measure the reference method's success against memory size; write the curve PNG.

    Returns:
        The ``learning_curve`` section of summary.json: ``points`` (memory size, tasks,
        satisfied, success rate), ``attempts`` (the learning passes, one entry per task
        tried) and the chart's file name.

    Args:
        learn_from: Tasks of the learning passes when they should differ from the tasks
            scored (a held-out evaluation); default: the scored tasks themselves.
    """
    from tqdm import tqdm

    if epochs < 1:
        raise ConfigError("--epochs must be at least 1")
    if eval_every < 1:
        raise ConfigError("--eval-every must be at least 1")
    folder = _memory_dir(out, memory)

    def method():
        return build_methods(
            ["reference"],
            llm=llm,
            verifier=verifier,
            no_verify=no_verify,
            experiences_dir=str(folder),
            retrieval=retrieval,
        )[0]

    points: list[dict[str, Any]] = []
    attempts: list[dict[str, Any]] = []
    pool = list(learn_from) if learn_from else list(tasks)
    total = epochs * len(pool) + (2 + epochs * len(pool) // eval_every) * len(tasks)
    bar = tqdm(total=total, desc="learning curve", unit="plan", disable=not progress)

    def evaluate(learned: int) -> None:
        m = method()
        runs = []
        for t in tasks:
            runs.append(run_task(t, m, max_rounds=max_rounds))
            bar.update(1)
        ok = sum(r.score.satisfied for r in runs)
        points.append(
            {
                "learned_tasks": learned,
                "memory_size": len(load_experiences(folder)),
                "tasks": len(runs),
                "satisfied": ok,
                "success_rate": round(ok / len(runs), 4),
            }
        )

    evaluate(0)
    rng = random.Random(seed)
    learned = 0
    for epoch in range(epochs):
        order = list(pool)
        rng.shuffle(order)
        for t in order:
            size = len(load_experiences(folder))
            run = run_task(t, method(), max_rounds=max_rounds)
            bar.update(1)
            added = []
            if run.result.ok:
                added = record_success(load_experiences(folder), run.result)
            attempts.append(
                {
                    "epoch": epoch + 1,
                    "task": t.id,
                    "memory_size": size,
                    "outcome": run.score.outcome,
                    "recorded": [e.id for e in added],
                }
            )
            learned += 1
            if learned % eval_every == 0:
                evaluate(learned)
    if learned % eval_every:
        evaluate(learned)
    bar.close()
    chart = _chart(points, out / CHART, llm=llm)
    return {
        "description": (
            f"The reference method ({llm}) from "
            f"{'the memory in ' + memory if memory else 'an empty memory'}; "
            f"{epochs} seeded pass(es) over {len(pool)} "
            f"{'held-out learning tasks' if learn_from else 'tasks'}, each ok plan recorded "
            f"(record_success); every {eval_every} tasks the {len(tasks)} scored tasks are "
            "planned with the memory as it is (nothing recorded) and scored."
        ),
        "memory_dir": str(folder),
        "learned_from": [t.id for t in pool],
        "points": points,
        "attempts": attempts,
        "chart": chart.name,
    }


def _chart(points: Sequence[dict[str, Any]], path: Path, *, llm: str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(4.5, 3.0))
    xs = [p["memory_size"] for p in points]
    ys = [100 * p["success_rate"] for p in points]
    ax.plot(xs, ys, marker="o")
    for p, x, y in zip(points, xs, ys, strict=True):
        ax.annotate(
            str(p["learned_tasks"]), (x, y), textcoords="offset points", xytext=(3, 4), fontsize=6
        )
    ax.set_xlabel("experiences in memory")
    ax.set_ylabel("success rate (%)")
    ax.set_ylim(0, 105)
    ax.set_title(f"learning from the past ({llm}); labels: tasks learned from", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
