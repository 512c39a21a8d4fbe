"""Regions that hold several touching known objects, split by the twin's footprints."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from twin.perception.label import Assignment, Labelling
from twin.perception.measure import Segment, Segmentation, make_segment
from twin.scene import Scene


def split_merged(
    segment: Segment, ids: Sequence[str], prior: Scene, seg: Segmentation, depth: np.ndarray
) -> list[Segment]:
    """Split one region among known objects; None for an object that got no usable part.

    Each pixel goes to the known object whose footprint, scaled to unit size, it lies
    deepest in; each part is then measured on its own.
    """
    objs = [prior.get(i) for i in ids]
    vs, us = np.nonzero(segment.mask)
    xy = seg.points[vs, us, :2]
    ok = np.isfinite(xy).all(1)
    cost = np.full((len(us), len(objs)), np.inf)
    for k, o in enumerate(objs):
        c, s = math.cos(o.pose.yaw), math.sin(o.pose.yaw)
        d = xy - [o.pose.x, o.pose.y]
        lx = (d[:, 0] * c + d[:, 1] * s) / (o.size[0] / 2)
        ly = (-d[:, 0] * s + d[:, 1] * c) / (o.size[1] / 2)
        cost[:, k] = np.hypot(lx, ly)
    owner = np.where(ok, cost.argmin(1), -1)
    parts = []
    for k in range(len(objs)):
        mask = np.zeros_like(segment.mask)
        mask[vs[owner == k], us[owner == k]] = True
        part = None
        if mask.sum() >= 20:
            part = make_segment(
                mask, depth=depth, points=seg.points, heights=seg.heights, score=segment.score
            )
        parts.append(part if part is not None and part.footprint is not None else None)
    return parts


def split_merged_regions(
    segments: list[Segment],
    labelling: Labelling,
    prior: Scene | None,
    seg: Segmentation,
    depth: np.ndarray,
) -> tuple[list[Segment], list[Assignment], list[str]]:
    """Split the labelling's merged regions: (segments, assignments, ids no part went to)."""
    segments = list(segments)
    assignments = list(labelling.assignments)
    for index, ids in labelling.merged:
        parts = split_merged(segments[index], ids, prior, seg, depth)
        base = assignments[index]
        first = True
        for oid, part in zip(ids, parts, strict=True):
            if part is None:
                continue
            o = prior.get(oid)
            if first:
                segments[index] = part
                assignments[index] = Assignment(index, oid, o.label, True, base.score)
                first = False
            else:
                segments.append(part)
                assignments.append(Assignment(len(segments) - 1, oid, o.label, True, base.score))
    assigned_ids = {a.id for a in assignments}
    lost = [oid for _, ids in labelling.merged for oid in ids if oid not in assigned_ids]
    return segments, assignments, lost
