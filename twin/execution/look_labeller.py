"""Naming what a look sees: the twin's labeller, then a size-gated match over the table."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from twin.execution.base import Capture
from twin.scene import Scene

# Perception may find an object this far from where the plan expected it (a slipped
# grasp drops it part-way), metres, when its footprint has the object's size (within
# SIZE_MATCH: a fraction of each side, at least SIZE_MATCH_M); further, it is a new object.
LOOK_GATE_M = 0.60
SIZE_MATCH = 0.25
SIZE_MATCH_M = 0.03


class LookLabeller:
    """The twin's labeller, then a second, size-gated match over the whole table.

    The twin's labeller matches segments near where each object was expected; after a
    slipped grasp an object can lie far from there, and a plain nearest match would then
    swap it with its neighbour. What is left unmatched (known objects not seen, segments
    not named) is matched again, over LOOK_GATE_M, only between footprints of the
    object's own size.
    """

    name = "twin"

    def __init__(self) -> None:
        # Imported here for start-up time: it loads cv2.
        from twin.perception.label import TwinLabeller

        self.near = TwinLabeller()

    def label(self, segments, *, rgb=None, prior=None, candidates=None):
        from scipy.optimize import linear_sum_assignment

        # Imported here for start-up time: it loads cv2.
        from twin.perception.label import Assignment

        first = self.near.label(segments, rgb=rgb, prior=prior, candidates=candidates)
        if prior is None or not first.missing:
            return first
        lost = [prior.get(i) for i in first.missing]
        free = [a for a in first.assignments if not a.known and segments[a.segment].footprint]
        cost = np.full((len(free), len(lost)), 1e6)
        for r, a in enumerate(free):
            fp = segments[a.segment].footprint
            for c, obj in enumerate(lost):
                d = math.hypot(fp.x - obj.pose.x, fp.y - obj.pose.y)
                if d <= LOOK_GATE_M and _same_size(fp, obj):
                    cost[r, c] = d
        found: dict[int, Assignment] = {}
        if cost.size:
            for r, c in zip(*linear_sum_assignment(cost), strict=True):
                if cost[r, c] < 1e6:
                    a, obj = free[r], lost[c]
                    found[a.segment] = Assignment(a.segment, obj.id, obj.label, True, cost[r, c])
        if not found:
            return first
        named = {a.id for a in found.values()}
        return replace(
            first,
            assignments=tuple(found.get(a.segment, a) for a in first.assignments),
            missing=tuple(i for i in first.missing if i not in named),
            warnings=tuple(w for w in first.warnings if w.split(" ")[0] not in named),
        )


def _same_size(fp, obj) -> bool:
    long_side, short_side = max(obj.size[:2]), min(obj.size[:2])
    return abs(fp.length - long_side) <= max(SIZE_MATCH_M, SIZE_MATCH * long_side) and abs(
        fp.width - short_side
    ) <= max(SIZE_MATCH_M, SIZE_MATCH * short_side)


def observe_look(capture: Capture, prior: Scene):
    """Observe a look's capture with the expected scene as the prior (LookLabeller).

    A known object not seen stays in the observed scene where it was expected, listed in
    the observation's missing and not_seen (the loop counts it as vanished).
    """
    # Imported here for start-up time: it loads cv2.
    from twin.perception.observe import observe_images

    return observe_images(
        capture.rgb,
        capture.depth,
        capture.intrinsics,
        capture.X_TC,
        prior=prior,
        labeller=LookLabeller(),
        ignore=capture.ignore,
        name=prior.name,
    )
