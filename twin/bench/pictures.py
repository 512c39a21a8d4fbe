"""Top-down pictures of a task, drawn to scale: the scene before, and after each method."""

from __future__ import annotations

import math
import textwrap
from collections.abc import Sequence
from pathlib import Path

from twin.bench.runner import TaskRun
from twin.bench.tasks import Task
from twin.drawing import ARROW_COLOUR, draw_move, draw_scene, moved
from twin.scene import Scene

OUTCOME_COLOURS = {
    "satisfied": "#2a7f2a",
    "wrong": "#c0392b",
    "refused": "#b9770e",
    "failed": "#7f8c8d",
}


def _draw_scene(ax, scene: Scene) -> None:
    draw_scene(scene, ax=ax, title="", fontsize=6, axis_labels=False)
    ax.tick_params(labelsize=6)


# Bystanders moved aside to make room: their arrows and a ring around where they went.
ASIDE_COLOUR = "#d35400"


def _draw_path(ax, task: Task, states: Sequence[Scene], aside: frozenset = frozenset()) -> None:
    # Each moved object: a ghost where it started, an arrow for every step that moved it.
    from matplotlib.patches import Circle

    for o in task.scene.objects:
        track = [o] + [s.get(o.id) for s in states if s.has(o.id)]
        steps = [(a, b) for a, b in zip(track, track[1:], strict=False) if moved(a, b)]
        colour = ASIDE_COLOUR if o.id in aside else ARROW_COLOUR
        for i, (a, b) in enumerate(steps):
            draw_move(ax, o if i == 0 else a, b, ghost=i == 0, colour=colour)
        if o.id in aside and steps:
            end = steps[-1][1]
            r = 0.6 * max(end.length, end.width)
            ax.add_patch(
                Circle((end.pose.x, end.pose.y), r, fill=False, ec=ASIDE_COLOUR, lw=1.2, zorder=6)
            )
    if aside:
        ax.text(
            0.98,
            0.98,
            "moved aside: " + ", ".join(sorted(aside)),
            transform=ax.transAxes,
            ha="right",
            va="top",
            fontsize=5.5,
            color=ASIDE_COLOUR,
            zorder=7,
        )


def draw_task(task: Task, runs: Sequence[TaskRun], path: Path) -> Path:
    """Save a PNG: the scene before, then each method's end state with arrows old -> new.

    Args:
        task: The task (its scene is the "before" panel; its instruction the title).
        runs: The runs of this task (one panel each).
        path: Where to write the PNG.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = 1 + len(runs)
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 2.9 * rows + 0.4), squeeze=False)
    flat = list(axes.flat)
    _draw_scene(flat[0], task.scene)
    flat[0].set_title("before", fontsize=8)
    for ax, run in zip(flat[1:], runs, strict=False):
        states = [s.state for s in run.result.steps]
        if run.final is not None and states:
            # The executed end state, drawn with the task's colours.
            states = states[:-1] + [
                task.scene.replaced(
                    *(
                        task.scene.get(o.id).moved(o.pose, on=o.on)
                        for o in run.final.objects
                        if task.scene.has(o.id)
                    )
                )
            ]
        _draw_scene(ax, states[-1] if states else task.scene)
        aside = frozenset(a.id for s in run.result.steps for a in getattr(s, "moved_aside", ()))
        _draw_path(ax, task, states, aside)
        outcome = run.score.outcome
        ax.set_title(f"{run.method}: {outcome}", fontsize=8, color=OUTCOME_COLOURS[outcome])
        if outcome != "satisfied" and run.score.reason:
            ax.text(
                0.02,
                0.02,
                textwrap.fill(run.score.reason, 60)[:300],
                transform=ax.transAxes,
                fontsize=5,
                va="bottom",
                bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"},
                zorder=7,
            )
    for ax in flat[n:]:
        ax.axis("off")
    fig.suptitle(f"{task.id}: {task.instruction}", fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
