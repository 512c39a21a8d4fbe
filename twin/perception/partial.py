"""Partial views: objects cut by the image border, hidden by the robot or by a neighbour."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from twin.perception.label import Assignment
from twin.perception.measure import Segment
from twin.perception.support import Rest
from twin.scene import ObjectState


def occluded_by(
    segments: Sequence[Segment], assignments: Sequence[Assignment], rests: Sequence[Rest]
) -> dict[int, str]:
    """Segment index -> id of a taller segment right next to it (it may hide a part).

    What rests on a segment hides a part that its footprint already includes: not counted.
    """
    import cv2

    out: dict[int, str] = {}
    kernel = np.ones((7, 7), np.uint8)
    for a in assignments:
        s = segments[a.segment]
        if s.footprint is None:
            continue
        x, y, w, h = cv2.boundingRect(s.mask.astype(np.uint8))
        y0, x0 = max(0, y - 4), max(0, x - 4)
        y1, x1 = min(s.mask.shape[0], y + h + 4), min(s.mask.shape[1], x + w + 4)
        sub = s.mask[y0:y1, x0:x1]
        ring = cv2.dilate(sub.astype(np.uint8), kernel).astype(bool) & ~sub
        for b in assignments:
            t = segments[b.segment]
            if b.segment == a.segment or t.footprint is None or rests[b.segment].on == a.segment:
                continue
            if t.footprint.top > s.footprint.top + 0.01 and (t.mask[y0:y1, x0:x1] & ring).any():
                out[a.segment] = b.id
                break
    return out


def agrees_with(
    points: np.ndarray, mask: np.ndarray, obj: ObjectState, *, margin: float = 0.008
) -> bool:
    """Whether (nearly) all visible points lie inside the object's footprint, grown by margin."""
    xy = points[mask][:, :2]
    xy = xy[np.isfinite(xy).all(1)]
    if len(xy) < 10:
        return False
    c, s = math.cos(obj.pose.yaw), math.sin(obj.pose.yaw)
    d = xy - [obj.pose.x, obj.pose.y]
    lx = np.abs(d[:, 0] * c + d[:, 1] * s)
    ly = np.abs(-d[:, 0] * s + d[:, 1] * c)
    inside = (lx <= obj.size[0] / 2 + margin) & (ly <= obj.size[1] / 2 + margin)
    return float(inside.mean()) >= 0.97


def partial_views(segments: Sequence[Segment], ignore: np.ndarray | None) -> dict[int, str]:
    """Segment index -> why its view is partial (the image border, the robot's body)."""
    partial = {i: "cut by the image border" for i, s in enumerate(segments) if s.touches_border}
    if ignore is not None and ignore.any():
        import cv2

        hidden = cv2.dilate(ignore.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
        for i, s in enumerate(segments):
            if (s.mask & hidden).any():
                partial[i] = "partly hidden by the robot"
    return partial
