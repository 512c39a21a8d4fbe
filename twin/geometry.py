"""Planar geometry of object footprints (rectangles turned by yaw), in the table frame.

Areas, intersections and distances of one pair are Shapely's (GEOS); no Drake. Everything
that scores or checks the SPEC relations stands on it. Polygons are (n x 2) arrays of
corners, counter-clockwise.

The free-space search asks the same question of thousands of equal candidate rectangles
at once (``rectangles``, ``box_gaps``, ``rect_gaps``, ``in_convex``): NumPy on separating
axes. ``box_gaps``, from the candidates' centres alone, is 10 to 20 times faster on the
search's 1 cm grid than making the candidates Shapely polygons and asking
``shapely.distance`` (``benchmarks/footprint_gaps.py``); ``rect_gaps`` is the same gap
from the corners, for quads that are not one rectangle moved. The separating-axis gap is
Shapely's distance where edges face each other and a little less at a corner (never
more), so a clearance it grants is there.
"""

from __future__ import annotations

import math

import numpy as np
import shapely

# Corners of a unit rectangle, counter-clockwise.
_UNIT = np.array([[0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5], [0.5, -0.5]])


def rectangle(cx: float, cy: float, length: float, width: float, yaw: float) -> np.ndarray:
    """Corners (4x2, counter-clockwise) of a length x width rectangle centred at (cx, cy).

    Args:
        cx: Centre x in metres.
        cy: Centre y in metres.
        length: Extent along the rectangle's own x axis.
        width: Extent along its own y axis.
        yaw: Rotation about +z in radians.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    R = np.array([[c, -s], [s, c]])
    return (_UNIT * [length, width]) @ R.T + [cx, cy]


# Shapely polygons of recent corner arrays: the free-space search tests many candidate
# poses against the same few obstacles, and making a polygon costs more than the query.
_POLYGONS: dict[bytes, shapely.Polygon] = {}
_POLYGONS_KEPT = 4096


def _polygon(corners: np.ndarray) -> shapely.Polygon:
    # A footprint with a non-finite corner (a reply's NaN) is empty: it covers, overlaps and
    # touches nothing; the sanity check is what refuses such a reply, in words.
    corners = np.ascontiguousarray(corners, float)
    key = corners.tobytes()
    poly = _POLYGONS.get(key)
    if poly is None:
        if len(_POLYGONS) >= _POLYGONS_KEPT:
            _POLYGONS.clear()
        finite = len(corners) >= 3 and bool(np.isfinite(corners).all())
        poly = shapely.polygons(corners) if finite else shapely.Polygon()
        _POLYGONS[key] = poly
    return poly


def polygon_area(poly: np.ndarray) -> float:
    """Area of a simple polygon."""
    return float(_polygon(poly).area)


def intersection_area(p1: np.ndarray, p2: np.ndarray) -> float:
    """Area of the intersection of two polygons."""
    return float(shapely.intersection(_polygon(p1), _polygon(p2)).area)


def polygon_gap(p1: np.ndarray, p2: np.ndarray) -> float:
    """Shortest distance between two polygons; 0 where they touch or overlap (inf if empty)."""
    d = float(shapely.distance(_polygon(p1), _polygon(p2)))
    return math.inf if math.isnan(d) else d


def point_in_polygon(p: np.ndarray, poly: np.ndarray, *, margin: float = 0.0) -> bool:
    """Whether point p lies inside a polygon or on its boundary (or within margin of it)."""
    x, y = float(p[0]), float(p[1])
    if not (math.isfinite(x) and math.isfinite(y)):
        return False
    if margin <= 0.0:
        return bool(shapely.intersects_xy(_polygon(poly), x, y))
    return bool(shapely.dwithin(_polygon(poly), shapely.Point(x, y), margin))


# --- many equal rectangles at once (the free-space search) ---------------------------------


def rectangles(cx: np.ndarray, cy: np.ndarray, length: float, width: float, yaw: float):
    """Corners (N x 4 x 2) of N equal rectangles at centres (cx, cy)."""
    base = rectangle(0.0, 0.0, length, width, yaw)
    return base[None, :, :] + np.stack([cx, cy], axis=1)[:, None, :]


def box_gaps(
    cx: np.ndarray, cy: np.ndarray, length: float, width: float, yaw: float, poly: np.ndarray
) -> np.ndarray:
    """``rect_gaps`` of N equal rectangles centred at (cx, cy), from their centres alone
    (a rectangle's projection on an axis is its centre's, plus or minus a fixed radius)."""
    best = np.full(np.shape(cx), -np.inf)
    c, s = math.cos(yaw), math.sin(yaw)
    normals = [(c, s), (-s, c)]
    for i in range(len(poly)):
        e = poly[(i + 1) % len(poly)] - poly[i]
        length_e = math.hypot(e[0], e[1])
        if length_e > 1e-12:
            normals.append((-e[1] / length_e, e[0] / length_e))
    for nx, ny in normals:
        radius = length / 2 * abs(c * nx + s * ny) + width / 2 * abs(-s * nx + c * ny)
        centre = cx * nx + cy * ny
        pb = poly @ np.array([nx, ny])
        sep = np.maximum(pb.min() - (centre + radius), (centre - radius) - pb.max())
        best = np.maximum(best, sep)
    return np.clip(best, 0.0, None)


def rect_gaps(cands: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """The separation (N,) of each of N convex quads (N x 4 x 2, all with the same edge
    directions) from one convex polygon (M x 2): 0 where they touch or overlap, else the
    largest gap along a separating axis (the exact gap when edges face each other, a
    little less at a corner: never more, so a clearance it grants is there)."""
    n = len(cands)
    if n == 0:
        return np.zeros(0)
    best = np.full(n, -np.inf)
    edges = [cands[0, 1] - cands[0, 0], cands[0, 2] - cands[0, 1]]
    edges += [poly[(i + 1) % len(poly)] - poly[i] for i in range(len(poly))]
    for e in edges:
        length = math.hypot(e[0], e[1])
        if length < 1e-12:
            continue
        normal = np.array([-e[1], e[0]]) / length
        pa = cands @ normal
        pb = poly @ normal
        sep = np.maximum(pb.min() - pa.max(axis=1), pa.min(axis=1) - pb.max())
        best = np.maximum(best, sep)
    return np.clip(best, 0.0, None)


def in_convex(points: np.ndarray, poly: np.ndarray, *, tol: float = 1e-9) -> np.ndarray:
    """Which points (... x 2) lie inside a convex counter-clockwise polygon (on its edge
    within tol, in square metres of the edge's cross product)."""
    inside = np.ones(points.shape[:-1], bool)
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        cross = (b[0] - a[0]) * (points[..., 1] - a[1]) - (b[1] - a[1]) * (points[..., 0] - a[0])
        inside &= cross >= -tol
    return inside


# --- angles ----------------------------------------------------------------------------------


def wrap_angle(a: float) -> float:
    """Angle wrapped to (-pi, pi]."""
    return math.atan2(math.sin(a), math.cos(a))


def rim_points(
    shape: str,
    length: float,
    width: float,
    wall: float,
    *,
    round_points: int = 8,
    wall_offsets: tuple[float, ...] = (0.25,),
    pad_width: float = 0.02,
) -> list[tuple[float, float, float]]:
    """Where a container's rim may be held, in its frame O: (x, y, outward normal angle)
    on the centre line of its wall; ``round_points`` around a round or elliptic rim, the
    middle of each side of a box and ``wall_offsets`` of its length either side (where a
    pad of ``pad_width`` still lies on the side)."""
    a, b = length / 2 - wall / 2, width / 2 - wall / 2
    out: list[tuple[float, float, float]] = []
    if shape == "box":
        for nx, ny, half_along in ((0, 1, a), (0, -1, a), (1, 0, b), (-1, 0, b)):
            for f in (0.0, *wall_offsets, *(-f for f in wall_offsets)):
                d = f * 2 * half_along
                if abs(d) + pad_width / 2 + wall > half_along:
                    continue
                out.append((nx * a if nx else d, ny * b if ny else d, math.atan2(ny, nx)))
        return out
    for k in range(round_points):
        th = 2 * math.pi * k / round_points
        x, y = a * math.cos(th), b * math.sin(th)
        out.append((x, y, math.atan2(y / (b * b), x / (a * a))))
    return out
