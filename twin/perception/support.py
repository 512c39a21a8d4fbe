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
    # The object's top is at least this much above its support's (an object's wall given
    # back from what it stands on, see return_walls).
    step_m: float = 0.01
    # A segment rests on a lower one whose top is at least this much lower (a phone on a
    # notebook lies 8 mm above its top, a coaster on a tray 5 mm).
    rest_step_m: float = 0.004
    # Share of the ring on the support's top that makes it the support.
    min_share: float = 0.35
    # A smaller share is enough when the object's centre lies inside the support.
    min_share_inside: float = 0.02
    # Any share is enough for a lower region that lies within this of the object's outline.
    peek_m: float = 0.015
    # A flat top: the points within flat_m of the top cover this share of the area of
    # those within 3 flat_m (a rounded top grows gradually instead).
    flat_m: float = 0.004
    flat_share: float = 0.75
    # ... and those points are at least this share of the ones within 3 flat_m.
    flat_point_share: float = 0.5
    # Points this far outside a flat top's outline, and lower, belong to what it stands on.
    outline_m: float = 0.005
    # That many of them make a second object.
    min_below_px: int = 60
    # The upper object keeps the points this close to its top's outline.
    edge_m: float = 0.0015


@dataclass(frozen=True)
class Rest:
    """What one segment stands on."""

    # Index of the segment it rests on (None: the table).
    on: int | None
    # Height of its bottom above the table, metres.
    base: float


def _box(mask: np.ndarray, pad: int) -> tuple[slice, slice]:
    # The mask's bounding box grown by pad pixels, as slices.
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    H, W = mask.shape
    return slice(max(0, y - pad), min(H, y + h + pad)), slice(max(0, x - pad), min(W, x + w + pad))


def _shares(
    segments: Sequence[Segment], heights: np.ndarray, options: SupportOptions
) -> tuple[np.ndarray, np.ndarray]:
    # shares[b, a]: the share of b's ring that lies on a's top surface (a lower than b);
    # levels[b, a]: the median height of those ring pixels (where b stands on a).
    n = len(segments)
    shares = np.zeros((n, n))
    levels = np.zeros((n, n))
    r = options.ring_px
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    for b, sb in enumerate(segments):
        fb = sb.footprint
        if fb is None:
            continue
        box = _box(sb.mask, r + 1)
        sub = sb.mask[box]
        hb = heights[box]
        ring = cv2.dilate(sub.astype(np.uint8), kernel).astype(bool) & ~sub & np.isfinite(hb)
        total = int(ring.sum())
        if total == 0:
            continue
        for a, sa in enumerate(segments):
            fa = sa.footprint
            if a == b or fa is None or fa.top > fb.top - options.rest_step_m:
                continue
            on_top = ring & sa.mask[box] & (np.abs(hb - fa.top) < options.surface_m)
            shares[b, a] = float(on_top.sum()) / total
            if shares[b, a] > 0:
                levels[b, a] = float(np.median(hb[on_top]))
    return shares, levels


def _hull_mm(xy_m: np.ndarray) -> np.ndarray:
    return cv2.convexHull((xy_m * 1000.0).astype(np.float32)).reshape(-1, 2)


def _outside_hull(xy_m: np.ndarray, hull_mm: np.ndarray, margin_m: float) -> np.ndarray:
    # Points farther than margin outside a convex polygon, on a 0.5 mm raster of it.
    res = 0.5
    pad = 1000.0 * margin_m + 2.0
    lo = hull_mm.min(0) - pad
    size = np.ceil((hull_mm.max(0) + pad - lo) / res).astype(int) + 1
    grid = np.zeros((size[1], size[0]), np.uint8)
    cv2.fillConvexPoly(grid, np.round((hull_mm - lo) / res).astype(np.int32), 1)
    grow = int(round(1000.0 * margin_m / res))
    if grow > 0:
        k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * grow + 1, 2 * grow + 1))
        grid = cv2.dilate(grid, k)
    ij = np.round((xy_m * 1000.0 - lo) / res).astype(int)
    ok = (ij[:, 0] >= 0) & (ij[:, 1] >= 0) & (ij[:, 0] < size[0]) & (ij[:, 1] < size[1])
    out = np.ones(len(xy_m), bool)
    out[ok] = grid[ij[ok, 1], ij[ok, 0]] == 0
    return out


def split_stacks(
    segments: Sequence[Segment],
    *,
    depth: np.ndarray | None,
    points: np.ndarray,
    heights: np.ndarray,
    options: SupportOptions | None = None,
) -> list[Segment]:
    """Split a flat-topped object from the one it stands on when they came as one region.

    A block on a slightly larger block shows little of the lower one's top, and the two
    walls run into each other; but the walls of a box stand under its top's outline, so
    the lower points outside that outline are another object's.
    """
    options = options or SupportOptions()
    out: list[Segment] = []
    for s in segments:
        parts = _split_stack(s, depth=depth, points=points, heights=heights, options=options)
        out.extend(parts)
    return out


def _flat_top(xy: np.ndarray, h: np.ndarray, options: SupportOptions) -> bool:
    # Whether the points near the top cover most of the area of the upper band of heights,
    # and hold a good share of its points: a wall seen at a slant spreads its points evenly
    # over its heights, and from above its top band covers the same thin strip as the rest.
    top = float(np.percentile(h, 98))
    cap, upper = h > top - options.flat_m, h > top - 3 * options.flat_m
    if cap.sum() < 3 or upper.sum() < 3:
        return False
    if cap.sum() < options.flat_point_share * upper.sum():
        return False
    upper_area = cv2.contourArea(_hull_mm(xy[upper]))
    return cv2.contourArea(_hull_mm(xy[cap])) >= options.flat_share * max(upper_area, 1e-9)


def _split_stack(s, *, depth, points, heights, options) -> list[Segment]:
    fp = s.footprint
    if fp is None:
        return [s]
    vs, us = np.nonzero(s.mask & np.isfinite(heights))
    h = heights[vs, us]
    xy = points[vs, us, :2].astype(np.float64)
    cap, upper = h > fp.top - options.flat_m, h > fp.top - 3 * options.flat_m
    if cap.sum() < 30 or upper.sum() < 30:
        return [s]
    cap_hull = _hull_mm(xy[cap])
    cap_area = cv2.contourArea(cap_hull)
    if cap_area < options.flat_share * cv2.contourArea(_hull_mm(xy[upper])):
        return [s]  # a rounded top: no outline to stand under
    below = (h < fp.top - 3 * options.flat_m) & _outside_hull(xy, cap_hull, options.outline_m)
    if int(below.sum()) < options.min_below_px:
        return [s]
    # The upper object: its top's outline (the walls stand under it). The lower one: the
    # rest, up to its own top; what lies between (edge pixels) is neither's.
    inside = ~_outside_hull(xy, cap_hull, options.edge_m)
    lower_top = float(np.percentile(h[below], 95))
    lower = np.zeros_like(s.mask)
    pick = ~inside & (h <= lower_top + options.surface_m)
    lower[vs[pick], us[pick]] = True
    upper_mask = np.zeros_like(s.mask)
    upper_mask[vs[inside], us[inside]] = True
    made = [
        make_segment(m, depth=depth, points=points, heights=heights, score=s.score)
        for m in (upper_mask, lower)
    ]
    return [m for m in made if m.footprint is not None] or [s]


def return_walls(
    segments: Sequence[Segment],
    *,
    depth: np.ndarray | None,
    points: np.ndarray,
    heights: np.ndarray,
    options: SupportOptions | None = None,
) -> list[Segment]:
    """Give the wall of an object back from the lower region it stands on or beside.

    Region growing climbs a cylinder's wall from the foot where it meets a saucer or a
    plate (the wall rises smoothly there), so the lower region takes a band of the upper
    object's wall and measures its top far too high. Nothing of the lower object is seen
    inside the upper one's outline above the lower one's own top: those points are the
    upper object's wall, and the lower object is cut at its own top.
    """
    options = options or SupportOptions()
    out: list[Segment | None] = list(segments)
    cache: dict[int, tuple] = {}

    def pixels(s: Segment) -> tuple:
        # Its finite pixels, their points, heights and convex hull (mm), once per segment.
        if id(s) not in cache:
            box = _box(s.mask, 0)
            vs, us = np.nonzero(s.mask[box] & np.isfinite(heights[box]))
            vs, us = vs + box[0].start, us + box[1].start
            xy = points[vs, us, :2].astype(np.float64)
            hull = _hull_mm(xy) if len(vs) >= 30 else None
            cache[id(s)] = (s, vs, us, xy, heights[vs, us], hull)
        return cache[id(s)]

    order = sorted(
        (k for k, s in enumerate(out) if s.footprint is not None),
        key=lambda k: -out[k].footprint.top,
    )
    for b in order:
        for a in range(len(out)):
            if a == b or out[a] is None or out[b] is None or out[a].footprint is None:
                continue
            moved = _wall_of(pixels(out[b]), pixels(out[a]), out[b], out[a], options)
            if moved is None:
                continue
            lower = out[a].mask & ~moved
            upper = make_segment(
                out[b].mask | moved, depth=depth, points=points, heights=heights, score=out[b].score
            )
            if upper.footprint is None:
                continue
            if not lower.any():
                out[b], out[a] = upper, None
                continue
            rest = make_segment(
                lower, depth=depth, points=points, heights=heights, score=out[a].score
            )
            if rest.footprint is not None:
                out[b], out[a] = upper, rest
    return [s for s in out if s is not None]


def _wall_of(up: tuple, low: tuple, upper: Segment, lower: Segment, options) -> np.ndarray | None:
    # The pixels of lower that are upper's wall (None: none): inside upper's outline and
    # higher than lower's own top, measured away from upper.
    if upper.footprint.top < lower.footprint.top + options.step_m:
        return None
    hull, (_, lv, lu, xy, h, low_hull) = up[5], low
    if hull is None or low_hull is None:
        return None
    grow = 1000.0 * options.outline_m
    if (low_hull.min(0) > hull.max(0) + grow).any() or (low_hull.max(0) < hull.min(0) - grow).any():
        return None  # apart on the table
    outside = _outside_hull(xy, hull, options.outline_m)
    if outside.all():
        return None
    if int(outside.sum()) < 30:
        # All of it under upper's outline: a band of upper's wall cut off on its own, unless
        # it is a flat top (a block peeking out just around the one on it).
        hugs = not _outside_hull(xy, hull, 2 * options.edge_m).any()
        return lower.mask.copy() if hugs and not _flat_top(xy, h, options) else None
    own_top = float(np.percentile(h[outside], 98))
    wall = ~outside & (h > own_top + options.flat_m)
    if int(wall.sum()) < 10:
        return None
    moved = np.zeros_like(lower.mask)
    moved[lv[wall], lu[wall]] = True
    return moved


def _peeks_out(lower: Segment, upper: Segment, margin_m: float) -> bool:
    # Whether all of lower lies within margin of upper's outline: the rim and walls of
    # what upper stands on, showing around it (a block on a block of nearly its size).
    f, g = lower.footprint, upper.footprint
    outline = rectangle(g.x, g.y, g.length + 2 * margin_m, g.width + 2 * margin_m, g.yaw)
    corners = rectangle(f.x, f.y, f.length, f.width, f.yaw)
    return all(point_in_polygon(c, outline) for c in corners)


def _inside(inner: Segment, outer: Segment) -> bool:
    f, g = inner.footprint, outer.footprint
    return point_in_polygon(np.array([f.x, f.y]), rectangle(g.x, g.y, g.length, g.width, g.yaw))


def find_rests(
    segments: Sequence[Segment], heights: np.ndarray, options: SupportOptions | None = None
) -> list[Rest]:
    """Per segment, the segment it rests on (the highest qualifying one) and its base."""
    options = options or SupportOptions()
    shares, levels = _shares(segments, heights, options)
    rests = []
    for b, sb in enumerate(segments):
        best: int | None = None
        for a in np.argsort(-shares[b]):
            a = int(a)
            share = shares[b, a]
            if share <= 0:
                break
            # Pieces of one support (cut apart by b itself) count together.
            top = segments[a].footprint.top
            pieces = sum(
                shares[b, k]
                for k in range(len(segments))
                if shares[b, k] > 0 and abs(segments[k].footprint.top - top) < options.surface_m
            )
            ok = (
                pieces >= options.min_share
                or (share >= options.min_share_inside and _inside(sb, segments[a]))
                or _peeks_out(segments[a], sb, options.peek_m)
            )
            if ok and (best is None or segments[a].footprint.top > segments[best].footprint.top):
                best = a
        rests.append(Rest(best, float(levels[b, best]) if best is not None else 0.0))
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
        shares, _ = _shares(segments, heights, options)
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
    its resting objects' masks (except over a rectangular support already seen whole); its
    top and base stay the support's own.
    """
    out = list(segments)
    for a, s in enumerate(segments):
        # A box whose own pixels already span its rectangle around the object lacks
        # nothing (and an object overhanging its sides must not widen it).
        above = [
            segments[b].mask
            for b, r in enumerate(rests)
            if r.on == a and not (_inside(segments[b], s) and s.footprint.fill > 0.9)
        ]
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


@dataclass(frozen=True)
class LevelOptions:
    """How a flat object is told from the flat top it lies on (split_on_supports)."""

    # An object on a support stands at least this much above the support's top (the
    # depth segmenter's floor above the table, 5 mm, less a millimetre of noise).
    min_step_m: float = 0.004
    # Histogram bin and the window a level's pixels lie within, metres.
    bin_m: float = 0.001
    level_m: float = 0.002
    # A level (a support's top or an object's) holds at least this many pixels.
    min_area_px: int = 120
    # Median filter (pixels) of the heights the levels are read from (depth noise).
    smooth_px: int = 5
    # Share of the ring around an object on the support's level: it lies on that top.
    min_ring_share: float = 0.3
    # Share of the object's pixels on its own top level (a flat top, not a wall).
    min_top_share: float = 0.5
    # Width of that ring, pixels.
    ring_px: int = 5
    # On the object and within twice ring_px of it, the pixels between the two levels (the
    # middle half of the step) are at most this share of the object's.
    max_between_share: float = 0.1


def split_on_supports(
    segments: Sequence[Segment],
    *,
    depth: np.ndarray | None,
    points: np.ndarray,
    heights: np.ndarray,
    options: LevelOptions | None = None,
) -> list[Segment]:
    """Split objects from the flat top they lie on, by their height above that top.

    The depth segmenter cuts at steps over 1 cm; a phone 8 mm thick on a notebook, or a
    coaster on a tray, rises less than that above what it lies on and comes as one region
    with it. Within a region, the lowest broad level is the support's top; a flat-topped
    part at least min_step_m above it, whose ring lies on that top, is an object of its
    own (and may carry another one in turn).
    """
    options = options or LevelOptions()
    out: list[Segment] = []
    todo = list(segments)
    while todo:
        s = todo.pop(0)
        parts = _split_levels(s, depth=depth, points=points, heights=heights, options=options)
        if parts is None:
            out.append(s)
            continue
        support, above = parts
        out.append(support)
        todo.extend(above)
    return out


def _levels(h: np.ndarray, options: LevelOptions) -> list[float]:
    # Heights (ascending) around which at least min_area_px pixels lie within level_m:
    # the fullest window first, its pixels taken out, until no window is full enough.
    lo, hi = float(h.min()), float(h.max())
    if hi - lo < options.min_step_m:
        return []
    edges = np.arange(lo, hi + 2 * options.bin_m, options.bin_m)
    w = max(int(round(options.level_m / options.bin_m)), 1)
    left = h
    levels = []
    for _ in range(8):
        counts, _ = np.histogram(left, edges)
        window = np.convolve(counts, np.ones(2 * w + 1), mode="same")
        k = int(np.argmax(window))
        if window[k] < options.min_area_px:
            break
        # The fullest bin of that window is the level's centre.
        k = max(k - w, 0) + int(np.argmax(counts[max(k - w, 0) : k + w + 1]))
        near = np.abs(left - (edges[k] + edges[k + 1]) / 2) <= options.level_m
        levels.append(float(np.median(left[near])))
        left = left[~near]
        if len(left) < options.min_area_px:
            break
    return sorted(levels)


def _split_levels(s, *, depth, points, heights, options):
    # (the support's part, the objects on it) or None when the segment is one object.
    if s.footprint is None or s.area_px < 2 * options.min_area_px:
        return None
    pad = options.ring_px + options.smooth_px
    box = _box(s.mask, pad)
    sub = s.mask[box]
    hb = heights[box]
    valid = sub & np.isfinite(hb)
    if valid.sum() < 2 * options.min_area_px:
        return None
    # Smoothed heights inside the segment (outside it: the segment's median, so the
    # filter does not pull its border towards the table).
    fill = float(np.median(hb[valid]))
    hs = cv2.medianBlur(np.where(valid, hb, fill).astype(np.float32), options.smooth_px)
    # A level is a flat area, not a strip of wall seen at a slant: it keeps min_area_px
    # pixels through an opening of smooth_px.
    kernel5 = np.ones((options.smooth_px, options.smooth_px), np.uint8)
    levels = [
        v
        for v in _levels(hs[valid], options)
        if cv2.morphologyEx(
            (valid & (np.abs(hs - v) < options.level_m)).astype(np.uint8), cv2.MORPH_OPEN, kernel5
        ).sum()
        >= options.min_area_px
    ]
    if len(levels) < 2:
        return None
    base = levels[0]
    upper = [v for v in levels[1:] if v >= base + options.min_step_m]
    if not upper:
        return None
    cut = (base + upper[0]) / 2
    high = (valid & (hs > cut)).astype(np.uint8)
    high = cv2.morphologyEx(high, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    n, labels, stats, _ = cv2.connectedComponentsWithStats(high, connectivity=4)
    r = options.ring_px
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    wide = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (4 * r + 1, 4 * r + 1))
    on_base = valid & (np.abs(hs - base) < options.level_m)
    taken = np.zeros_like(sub)
    found = []
    for k in range(1, n):
        if stats[k, cv2.CC_STAT_AREA] < options.min_area_px:
            continue
        comp = labels == k
        # Its holes (noise below the cut) are its own.
        comp = _filled(comp) & sub
        top = float(np.median(hs[comp]))
        if np.mean(np.abs(hs[comp] - top) < options.level_m) < options.min_top_share:
            continue  # a slope or a wall, not a flat top
        ring = cv2.dilate(comp.astype(np.uint8), kernel).astype(bool) & ~comp
        if ring.sum() == 0 or (ring & on_base).sum() < options.min_ring_share * ring.sum():
            continue  # not lying on the support's top
        # A step, not a slope: around the object few heights lie between the two levels
        # (a rounded top, cut into bands by its heights, has as many there as in a band).
        near = cv2.dilate(comp.astype(np.uint8), wide).astype(bool) & valid
        q = (top - base) / 4
        between = near & (hs > base + q) & (hs < top - q)
        if between.sum() > options.max_between_share * comp.sum():
            continue
        found.append(comp)
        taken |= comp
    rest = sub & ~taken
    if not found or (rest & on_base).sum() < options.min_area_px:
        return None
    H, W = s.mask.shape

    def full(m: np.ndarray) -> np.ndarray:
        whole = np.zeros((H, W), bool)
        whole[box] = m
        return whole

    made = [
        make_segment(full(m), depth=depth, points=points, heights=heights, score=s.score)
        for m in found
    ]
    support = make_segment(full(rest), depth=depth, points=points, heights=heights, score=s.score)
    made = [m for m in made if m.footprint is not None]
    if support.footprint is None or not made:
        return None
    return support, made


def _filled(mask: np.ndarray) -> np.ndarray:
    # The mask with its holes filled (what the outer contours enclose).
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    out = np.zeros(mask.shape, np.uint8)
    cv2.drawContours(out, contours, -1, 1, thickness=cv2.FILLED)
    return out.astype(bool)
