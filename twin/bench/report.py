"""The benchmark report: summary.json, report.md (the paper's table), a chart, pictures."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from twin.bench.pictures import draw_task
from twin.bench.runner import TaskRun
from twin.scene import write_atomically

CHART = "success_rate.png"


def _pct(stats: dict[str, Any]) -> str:
    if not stats["tasks"]:
        return "-"
    return f"{100 * stats['success_rate']:.0f}% ({stats['satisfied']}/{stats['tasks']})"


def success_chart(summary: dict[str, Any], path: Path) -> Path:
    """A bar chart PNG of success rate per method and category (matplotlib, Agg)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    methods = list(summary["methods"])
    cats = list(summary["categories"]) + ["mean"]
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(methods) * max(1, len(cats)) / 3, 3.2))
    width = 0.8 / len(cats)
    for j, c in enumerate(cats):
        values = []
        for m in methods:
            s = summary["methods"][m]
            v = s["mean_success_rate"] if c == "mean" else s["categories"][c]["success_rate"]
            values.append(100 * (v or 0.0))
        xs = [i + (j - (len(cats) - 1) / 2) * width for i in range(len(methods))]
        ax.bar(xs, values, width=width, label=c)
    ax.set_xticks(range(len(methods)), methods)
    ax.set_ylabel("success rate (%)")
    # Headroom above 100% for the legend.
    ax.set_ylim(0, 122)
    ax.set_yticks(range(0, 101, 20))
    ax.legend(fontsize=7, ncols=len(cats), loc="upper center")
    ax.set_title(f"twin bench ({summary.get('backend', '')})", fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def report_markdown(
    summary: dict[str, Any], runs: Sequence[TaskRun], *, pictures: Sequence[Path], out: Path
) -> str:
    """The text of report.md."""
    cats = summary["categories"]
    v = summary["versions"]
    lines = [
        "# twin bench report",
        "",
        f"Command: `{summary.get('command', '')}`",
        "",
        f"LLM backend: `{summary.get('backend', '')}`; execution: "
        f"{summary.get('execute') or 'none (planned states scored)'}; seed {summary.get('seed')}; "
        f"twin {v['twin']}, drake {v['drake']}, python {v['python']}.",
        "",
        "## Success rate (tasks satisfied)",
        "",
        "| Method | " + " | ".join(c.capitalize() for c in cats) + " | Mean |",
        "|---|" + "---|" * (len(cats) + 1),
    ]
    for name, s in summary["methods"].items():
        mean = s["mean_success_rate"]
        cells = [_pct(s["categories"][c]) for c in cats]
        lines.append(
            f"| {name} | "
            + " | ".join(cells)
            + f" | {'-' if mean is None else f'{100 * mean:.0f}%'} |"
        )
    lines += [
        "",
        "Mean is the mean of the category rates. A task is satisfied when the plan is ok, "
        "every step's state is valid (docs/spec.md) and meets the task's `expect` entry.",
        "",
        "## Outcomes and cost",
        "",
        "| Method | Verifier | Satisfied | Wrong executions | Refused | Failed | "
        "Mean LLM calls | Mean wall time (s) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, s in summary["methods"].items():
        o = s["overall"]
        verifier = s["verifier"] if s["verified"] else "none (first proposal, scored raw)"
        lines.append(
            f"| {name} | {verifier} | {o['satisfied']}/{o['tasks']} | {o['wrong']} | "
            f"{o['refused']} | {o['failed']} | {o['mean_llm_calls']:.2f} | {o['mean_wall_s']:.3f} |"
        )
    executed = {
        n: s["overall"] for n, s in summary["methods"].items() if "executed" in s["overall"]
    }
    if executed:
        lines += ["", "Simulated executions (the last step scored on the state read back):", ""]
        for name, o in executed.items():
            lines.append(
                f"- {name}: {o['executed']} executed, {o['collisions']} with a collision of "
                "the robot with something other than the grasped object"
            )
    lines += [
        "",
        "A wrong execution (plan ok, task not satisfied) is worse than a refusal. The "
        "baselines are scored on their first, unverified proposal unless `--verify-baselines` "
        "was given, as the paper scored their raw output.",
        "",
        f"![success rate per method]({CHART})",
        "",
        "## Per task",
        "",
        "| Task | Category | Instruction | " + " | ".join(summary["methods"]) + " |",
        "|---|---|---|" + "---|" * len(summary["methods"]),
    ]
    tasks = list({r.task.id: r.task for r in runs}.values())
    for t in tasks:
        cells = [summary["methods"][m]["outcomes"].get(t.id, "-") for m in summary["methods"]]
        lines.append(f"| {t.id} | {t.category} | {t.instruction} | " + " | ".join(cells) + " |")
    misses = [r for r in runs if not r.score.satisfied and r.method not in ("random", "geometric")]
    if misses:
        lines += ["", "Why the planner methods missed:", ""]
        for r in misses:
            reason = (r.score.reason or "").replace("|", "/").replace("\n", " ")
            lines.append(f"- {r.method} {r.task.id} ({r.score.outcome}): {reason}")
    learning = summary.get("learning_curve")
    if learning:
        lines += [
            "",
            "## Learning from the past",
            "",
            learning["description"],
            "",
            "| Memory size | Success rate |",
            "|---|---|",
        ]
        for p in learning["points"]:
            lines.append(
                f"| {p['memory_size']} | {100 * p['success_rate']:.0f}% "
                f"({p['satisfied']}/{p['tasks']}) |"
            )
        lines += ["", f"![learning curve]({learning['chart']})"]
    if pictures:
        lines += ["", "## Pictures", ""]
        for p in pictures:
            lines.append(f"- [{p.stem}]({p.relative_to(out).as_posix()})")
    return "\n".join(lines) + "\n"


def write_report(
    out: Path,
    summary: dict[str, Any],
    runs: Sequence[TaskRun],
    *,
    pictures: bool = True,
) -> dict[str, Path]:
    """Write summary.json, report.md, the chart and (unless off) one picture per task."""
    out.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    drawn: list[Path] = []
    if pictures:
        by_task: dict[str, list[TaskRun]] = {}
        for r in runs:
            by_task.setdefault(r.task.id, []).append(r)
        for tid, task_runs in by_task.items():
            drawn.append(draw_task(task_runs[0].task, task_runs, out / "pictures" / f"{tid}.png"))
    paths["chart"] = success_chart(summary, out / CHART)
    paths["summary"] = out / "summary.json"
    write_atomically(paths["summary"], json.dumps(summary, indent=2) + "\n")
    paths["report"] = out / "report.md"
    write_atomically(paths["report"], report_markdown(summary, runs, pictures=drawn, out=out))
    return paths
