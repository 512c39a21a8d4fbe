"""What rests on what: segments -> support relations, and the supports' hidden parts.

An object on a plate, a tray or another object is its own segment (the depth segmenter
cuts at height steps). It rests on the lower segment whose top surface surrounds it; that
support's footprint then includes the part the object hides, and pieces of one support
that the object cut apart (a block across the middle of a box) are one object again.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import cv2
import numpy as np

from twin.geometry import point_in_polygon, rectangle
from twin.perception.measure import Segment, make_segment, measure_footprint


@dataclass(frozen=True)
class SupportOptions:
    """How a resting object is told from one standing next to a lower one."""

    # Width of the ring around a segment that shows what it stands on, pixels.
    ring_px: int = 5
    # A ring pixel on the support's top surface lies within this of its top height.
    surface_m: float = 0.006
    # The object's top is at least this much above its support's.
    step_m: float = 0.01
    # Share of the ring on the support's top that makes it the support.
    min_share: float = 0.35
    # A smaller share is enough when the object's centre lies inside the support.
    min_share_inside: float = 0.1


@dataclass(frozen=True)
class Rest:
    """What one segment stands on."""

    # Index of the segment it rests on (None: the table).
    on: int | None
    # Height of its bottom above the table, metres.
    base: float


def _rings(segments: Sequence[Segment], heights: np.ndarray, ring_px: int) -> list[np.ndarray]:
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * ring_px + 1, 2 * ring_px + 1))
    valid = np.isfinite(heights)
    return [
        cv2.dilate(s.mask.astype(np.uint8), kernel).astype(bool) & ~s.mask & valid for s in segments
    ]


def _shares(
    segments: Sequence[Segment], heights: np.ndarray, options: SupportOptions
) -> np.ndarray:
    # shares[b, a]: the share of b's ring that lies on a's top surface (a lower than b).
    n = len(segments)
    shares = np.zeros((n, n))
    rings = _rings(segments, heights, options.ring_px)
    for b, sb in enumerate(segments):
        fb = sb.footprint
        total = int(rings[b].sum())
        if fb is None or total == 0:
            continue
        for a, sa in enumerate(segments):
            fa = sa.footprint
            if a == b or fa is None or fa.top > fb.top - options.step_m:
                continue
            on_top = rings[b] & sa.mask & (np.abs(heights - fa.top) < options.surface_m)
            shares[b, a] = float(on_top.sum()) / total
    return shares


def _inside(inner: Segment, outer: Segment) -> bool:
    f, g = inner.footprint, outer.footprint
    return point_in_polygon(np.array([f.x, f.y]), rectangle(g.x, g.y, g.length, g.width, g.yaw))


def find_rests(
    segments: Sequence[Segment], heights: np.ndarray, options: SupportOptions | None = None
) -> list[Rest]:
    """Per segment, the segment it rests on (the highest qualifying one) and its base."""
    options = options or SupportOptions()
    shares = _shares(segments, heights, options)
    rests = []
    for b, sb in enumerate(segments):
        best: int | None = None
        for a in np.argsort(-shares[b]):
            a = int(a)
            share = shares[b, a]
            if share <= 0:
                break
            ok = share >= options.min_share or (
                share >= options.min_share_inside and _inside(sb, segments[a])
            )
            if ok and (best is None or segments[a].footprint.top > segments[best].footprint.top):
                best = a
        rests.append(Rest(best, segments[best].footprint.top if best is not None else 0.0))
    return rests


def join_supports(
    segments: Sequence[Segment],
    *,
    depth: np.ndarray | None,
    points: np.ndarray,
    heights: np.ndarray,
    options: SupportOptions | None = None,
) -> tuple[list[Segment], list[Rest]]:
    """Rejoin the pieces of a support that an object on it cut apart, then find the rests.

    Pieces are lower neighbours of one resting object with the same top height (within
    surface_m) that the object rests on or touches with its ring.
    """
    options = options or SupportOptions()
    segments = list(segments)
    for _ in range(len(segments)):
        rests = find_rests(segments, heights, options)
        shares = _shares(segments, heights, options)
        group: list[int] | None = None
        for b, rest in enumerate(rests):
            if rest.on is None:
                continue
            top = segments[rest.on].footprint.top
            pieces = [
                a
                for a in range(len(segments))
                if a != rest.on
                and shares[b, a] >= options.min_share_inside
                and abs(segments[a].footprint.top - top) < options.surface_m
            ]
            if pieces:
                group = [rest.on, *pieces]
                break
        if group is None:
            return segments, rests
        mask = np.logical_or.reduce([segments[k].mask for k in group])
        joined = make_segment(
            mask, depth=depth, points=points, heights=heights, score=segments[group[0]].score
        )
        segments = [s for k, s in enumerate(segments) if k not in group] + [joined]
    return segments, find_rests(segments, heights, options)


def with_hidden_parts(
    segments: Sequence[Segment], rests: Sequence[Rest], *, points: np.ndarray, heights: np.ndarray
) -> list[Segment]:
    """Supports measured with what rests on them: the part under an object is theirs.

    The footprint's centre, sides, yaw and fill come from the union of the support's and
    its resting objects' masks; its top and base stay the support's own.
    """
    out = list(segments)
    for a, s in enumerate(segments):
        above = [segments[b].mask for b, r in enumerate(rests) if r.on == a]
        if not above or s.footprint is None:
            continue
        union = np.logical_or.reduce([s.mask, *above])
        fp = measure_footprint(union, points, heights)
        if fp is None:
            continue
        out[a] = replace(
            s,
            footprint=replace(
                s.footprint,
                x=fp.x,
                y=fp.y,
                length=fp.length,
                width=fp.width,
                yaw=fp.yaw,
                fill=fp.fill,
            ),
        )
    return out
