"""Top-down pictures of scenes in the table frame T, to scale (matplotlib).

Shared by the benchmark's per-task pictures and the notebooks: footprints as rectangles
(boxes) or ellipses (cylinders, ellipsoids), the workspace, and arrows for moves.
"""

from __future__ import annotations

import math
from typing import Any

from twin.scene import ObjectState, Scene

WORKSPACE_COLOUR = "#f4efe6"
ARROW_COLOUR = "#1f4e79"


def draw_object(ax: Any, o: ObjectState, *, ghost: bool = False, fontsize: float = 7) -> None:
    """One object's footprint; a ghost (dashed, unfilled, unlabelled) marks where it was."""
    from matplotlib.patches import Ellipse, Rectangle

    colour = o.color or (0.6, 0.6, 0.6)
    style = {
        "facecolor": "none" if ghost else colour,
        "edgecolor": colour if ghost else "black",
        "linestyle": "--" if ghost else "-",
        "linewidth": 1.0,
        "alpha": 0.8 if ghost else 0.9,
        # Objects resting on a support are drawn above it.
        "zorder": 1 if ghost else (2 if o.on is None else 3),
    }
    angle = math.degrees(o.pose.yaw)
    if o.shape == "box":
        patch = Rectangle(
            (o.pose.x - o.length / 2, o.pose.y - o.width / 2),
            o.length,
            o.width,
            angle=angle,
            rotation_point="center",
            **style,
        )
    else:
        patch = Ellipse((o.pose.x, o.pose.y), o.length, o.width, angle=angle, **style)
    ax.add_patch(patch)
    if not ghost:
        # A support's name goes near its front edge, clear of what rests on its centre.
        y = o.pose.y - 0.36 * min(o.length, o.width) if o.support else o.pose.y
        ax.text(o.pose.x, y, o.id, ha="center", va="center", fontsize=fontsize, zorder=5)


def draw_move(
    ax: Any, a: ObjectState, b: ObjectState, *, ghost: bool = True, colour: str = ARROW_COLOUR
) -> None:
    """An arrow from where an object was (a, drawn as a ghost) to where it is (b)."""
    if ghost:
        draw_object(ax, a, ghost=True)
    ax.annotate(
        "",
        xy=(b.pose.x, b.pose.y),
        xytext=(a.pose.x, a.pose.y),
        arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.1},
        zorder=6,
    )


def moved(a: ObjectState, b: ObjectState, *, tolerance: float = 1e-3) -> bool:
    """Whether an object's centre moved by more than tolerance metres."""
    return math.hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y) > tolerance


def draw_scene(
    scene: Scene,
    *,
    ax: Any = None,
    title: str | None = None,
    before: Scene | None = None,
    fontsize: float = 7,
    axis_labels: bool = True,
) -> Any:
    """A top-down picture of a scene, to scale (metres); returns the matplotlib Figure.

    Args:
        scene: What to draw.
        ax: A matplotlib Axes to draw into (default: a new figure).
        title: The axes' title (default: the scene's name; "" for none).
        before: An earlier state: each object that moved since is drawn there dashed,
            with an arrow to where it is now.
        fontsize: Size of the object labels.
        axis_labels: Name the axes (x right, y towards the robot).
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    if ax is None:
        _, ax = plt.subplots(figsize=(5.0, 3.8))
    ws = scene.workspace
    ax.add_patch(
        Rectangle(
            (-ws.size_x / 2, -ws.size_y / 2),
            ws.size_x,
            ws.size_y,
            facecolor=WORKSPACE_COLOUR,
            edgecolor="#555555",
            linestyle=":",
            zorder=0,
        )
    )
    for o in scene.objects:
        draw_object(ax, o, fontsize=fontsize)
        if before is not None and before.has(o.id) and moved(before.get(o.id), o):
            draw_move(ax, before.get(o.id), o)
    m = 0.04
    ax.set_xlim(-ws.size_x / 2 - m, ws.size_x / 2 + m)
    ax.set_ylim(-ws.size_y / 2 - m, ws.size_y / 2 + m)
    ax.set_aspect("equal")
    if axis_labels:
        ax.set_xlabel("x (m, right)")
        ax.set_ylabel("y (m, towards the robot)")
    title = scene.name if title is None else title
    if title:
        ax.set_title(title, fontsize=9)
    return ax.figure
