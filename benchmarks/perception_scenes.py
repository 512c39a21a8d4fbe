"""Random dense tabletop layouts for the perception benchmark.

Objects stand 0.5-2 cm apart (footprint gap), small things rest on a plate or a tray, and
small blocks are stacked on larger ones: the cases where a depth segmenter merges regions.
Each scene is drawn from its own generator seeded by (split seed, index), so the dev and
test splits are disjoint and any scene can be regenerated alone.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

# The seed of each split's generators: tune on dev, report test.
SPLIT_SEEDS = {"dev": 1001, "test": 2002}
# Footprint gaps of the crowded pairs, metres.
NEAR_GAP = (0.005, 0.02)
# No two table-standing objects come closer than this.
MIN_GAP = 0.005

# (label, shape, size, support): things that stand on the table.
TABLE_THINGS = [
    ("eggplant", "ellipsoid", (0.20, 0.07, 0.06), False),
    ("carrot", "ellipsoid", (0.17, 0.04, 0.04), False),
    ("potato", "ellipsoid", (0.09, 0.06, 0.05), False),
    ("apple", "ellipsoid", (0.075, 0.075, 0.07), False),
    ("pineapple", "cylinder", (0.10, 0.10, 0.20), False),
    ("can", "cylinder", (0.07, 0.07, 0.12), False),
    ("mug", "cylinder", (0.08, 0.08, 0.09), False),
    ("box", "box", (0.12, 0.06, 0.05), False),
    ("book", "box", (0.16, 0.11, 0.03), False),
    ("cube", "box", (0.06, 0.06, 0.06), False),
    ("block", "box", (0.08, 0.04, 0.04), False),
]
SUPPORTS = [
    ("plate", "cylinder", (0.22, 0.22, 0.02), True),
    ("tray", "box", (0.26, 0.18, 0.02), True),
]
# Small things put on a support or on top of a stackable object.
SMALL = [
    ("potato", "ellipsoid", (0.08, 0.055, 0.045), False),
    ("cube", "box", (0.05, 0.05, 0.05), False),
    ("block", "box", (0.07, 0.035, 0.035), False),
    ("lid", "cylinder", (0.06, 0.06, 0.02), False),
    ("apple", "ellipsoid", (0.065, 0.065, 0.06), False),
]


def _gap(a, b) -> float:
    from twin.geometry import polygon_gap

    return polygon_gap(a.footprint(), b.footprint())


def _make(rng, entry, counts, pose, *, on=None, suffix=""):
    from twin.scene import ObjectState

    label, shape, size, support = entry
    # Vary each size by up to 15% so no two scenes hold exactly the same objects.
    k = rng.uniform(0.85, 1.15, 3)
    size = tuple(round(float(s * f), 4) for s, f in zip(size, k, strict=True))
    if shape == "cylinder" and abs(entry[2][0] - entry[2][1]) < 1e-9:
        size = (size[0], size[0], size[2])
    if support:
        size = (size[0], size[1], entry[2][2])
    counts[label] = counts.get(label, 0) + 1
    color = tuple(float(c) for c in rng.uniform(0.2, 0.9, 3))
    return ObjectState(
        f"{label}_{counts[label]}{suffix}", label, shape, size, pose, support, on, color
    )


def _next_to(rng, anchor, obj, gap: float):
    # Slide obj out from the anchor's centre along a random direction until the
    # footprint gap is `gap` (bisection: the gap grows with the distance).
    from twin.scene import Pose2

    t = rng.uniform(0, 2 * math.pi)
    lo, hi = 0.0, 0.5
    for _ in range(30):
        d = (lo + hi) / 2
        pose = Pose2(anchor.pose.x + d * math.cos(t), anchor.pose.y + d * math.sin(t), obj.pose.yaw)
        g = _gap(anchor, obj.moved(pose))
        lo, hi = (d, hi) if g < gap else (lo, d)
    return obj.moved(
        Pose2(anchor.pose.x + hi * math.cos(t), anchor.pose.y + hi * math.sin(t), obj.pose.yaw)
    )


def _fits(ws, obj, placed) -> bool:
    return ws.contains(obj) and all(_gap(obj, o) >= MIN_GAP - 1e-4 for o in placed)


def _on_top(rng, base, entry, counts, resting, *, margin: float):
    # A small object with its centre well inside base's footprint, clear of resting ones.
    from twin.scene import Pose2

    for _ in range(40):
        obj = _make(rng, entry, counts, Pose2(0, 0, rng.uniform(-math.pi / 2, math.pi / 2)))
        c, s = math.cos(base.pose.yaw), math.sin(base.pose.yaw)
        rx = max(base.size[0] / 2 - max(obj.size[:2]) / 2 - margin, 0.0)
        ry = max(base.size[1] / 2 - max(obj.size[:2]) / 2 - margin, 0.0)
        lx, ly = rng.uniform(-rx, rx), rng.uniform(-ry, ry)
        if base.shape != "box" and math.hypot(lx / max(rx, 1e-6), ly / max(ry, 1e-6)) > 1:
            continue
        pose = Pose2(base.pose.x + c * lx - s * ly, base.pose.y + s * lx + c * ly, obj.pose.yaw)
        obj = obj.moved(pose, on=base.id)
        if all(_gap(obj, o) >= 0.01 for o in resting):
            return obj
        counts[entry[0]] -= 1
    return None


def dense_scene(split_seed: int, index: int):
    """One crowded layout: 4-7 objects on the table, pairs 0.5-2 cm apart, things on a
    support, sometimes a small block stacked on a larger one."""
    from twin.scene import Pose2, Scene, Workspace

    rng = np.random.default_rng([split_seed, index])
    ws = Workspace()
    counts: dict[str, int] = {}
    table: list = []
    if rng.random() < 0.75:
        sup = SUPPORTS[rng.integers(len(SUPPORTS))]
        table.append(
            _make(
                rng,
                sup,
                counts,
                Pose2(rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1), rng.uniform(-1.5, 1.5)),
            )
        )
    n = int(rng.integers(4, 8))
    for _ in range(300):
        if len(table) >= n:
            break
        entry = TABLE_THINGS[rng.integers(len(TABLE_THINGS))]
        yaw = rng.uniform(-math.pi / 2, math.pi / 2)
        obj = _make(rng, entry, counts, Pose2(0, 0, yaw))
        if table and rng.random() < 0.7:
            obj = _next_to(rng, table[rng.integers(len(table))], obj, rng.uniform(*NEAR_GAP))
        else:
            hx, hy = ws.size_x / 2 - 0.05, ws.size_y / 2 - 0.05
            obj = obj.moved(Pose2(rng.uniform(-hx, hx), rng.uniform(-hy, hy), yaw))
        if _fits(ws, obj, table):
            table.append(obj)
        else:
            counts[entry[0]] -= 1
    on_top: list = []
    for base in table:
        if base.support:
            for _ in range(int(rng.integers(1, 3))):
                resting = [o for o in on_top if o.on == base.id]
                obj = _on_top(
                    rng, base, SMALL[rng.integers(len(SMALL))], counts, resting, margin=0.01
                )
                if obj is not None:
                    on_top.append(obj)
        elif base.shape == "box" and min(base.size[:2]) >= 0.05 and rng.random() < 0.35:
            # A stack: a small box on a larger one.
            entry = ("cube", "box", (0.04, 0.04, 0.04), False)
            if max(base.size[:2]) >= 0.1:
                entry = SMALL[2] if rng.random() < 0.5 else SMALL[1]
            obj = _on_top(rng, base, entry, counts, [], margin=0.004)
            if obj is not None and max(obj.size[:2]) < min(base.size[:2]) + 0.03:
                on_top.append(obj)
    return Scene(f"dense_{split_seed}_{index}", ws, tuple(table + on_top))


# Flat supports (issue 23): what flat things lie on. (label, shape, size, support).
FLAT_SUPPORTS = [
    ("notebook", "box", (0.21, 0.148, 0.012), True),
    ("book", "box", (0.24, 0.17, 0.03), True),
    ("tray", "box", (0.30, 0.22, 0.02), True),
    ("magazine", "box", (0.28, 0.21, 0.006), True),
    ("board", "box", (0.30, 0.20, 0.015), True),
    ("plate", "cylinder", (0.22, 0.22, 0.02), True),
]
# Flat things that lie on them, their thickness kept (5 mm and up: what depth can tell).
FLAT_THINGS = [
    ("phone", "box", (0.147, 0.071, 0.008), False),
    ("coaster", "cylinder", (0.10, 0.10, 0.005), False),
    ("wallet", "box", (0.11, 0.09, 0.015), False),
    ("card_box", "box", (0.09, 0.06, 0.02), False),
    ("remote", "box", (0.17, 0.045, 0.02), False),
    ("sticky_notes", "box", (0.076, 0.076, 0.012), False),
    ("eraser", "box", (0.06, 0.025, 0.012), False),
    ("passport", "box", (0.125, 0.088, 0.006), False),
]


def flat_scene(split_seed: int, index: int):
    """Flat things on flat supports (a phone on a notebook, a coaster on a tray): 2-3
    supports with 1-2 things each (5-20 mm thick, their thickness not varied), and 1-3
    objects standing on the table beside them."""
    from twin.scene import Pose2, Scene, Workspace

    rng = np.random.default_rng([split_seed, 23, index])
    ws = Workspace()
    counts: dict[str, int] = {}
    table: list = []
    n_sup, n_other = int(rng.integers(2, 4)), int(rng.integers(1, 4))
    for _ in range(300):
        if len(table) >= n_sup + n_other:
            break
        entry = (
            FLAT_SUPPORTS[rng.integers(len(FLAT_SUPPORTS))]
            if len(table) < n_sup
            else TABLE_THINGS[rng.integers(len(TABLE_THINGS))]
        )
        yaw = rng.uniform(-math.pi / 2, math.pi / 2)
        hx, hy = ws.size_x / 2 - 0.05, ws.size_y / 2 - 0.05
        obj = _make(rng, entry, counts, Pose2(rng.uniform(-hx, hx), rng.uniform(-hy, hy), yaw))
        if _fits(ws, obj, table):
            table.append(obj)
        else:
            counts[entry[0]] -= 1
    on_top: list = []
    for base in table:
        if not base.support:
            continue
        for _ in range(int(rng.integers(1, 3))):
            resting = [o for o in on_top if o.on == base.id]
            entry = FLAT_THINGS[rng.integers(len(FLAT_THINGS))]
            obj = _on_top(rng, base, entry, counts, resting, margin=0.01)
            if obj is None:
                continue
            # The thing's own thickness (the floor of what depth can tell is the point).
            size = (obj.size[0], obj.size[1], entry[2][2])
            if max(obj.size[:2]) > min(base.size[:2]) - 0.02:
                counts[entry[0]] -= 1
                continue
            on_top.append(replace(obj, size=size))
    return Scene(f"flat_{split_seed}_{index}", ws, tuple(table + on_top))
