"""Planar geometry of object footprints (rectangles turned by yaw), in the table frame.

Areas, intersections and distances are Shapely's (GEOS); no Drake. Everything that
scores or checks the SPEC relations stands on it. Polygons are (n x 2) arrays of
corners, counter-clockwise.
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


def wrap_angle(a: float) -> float:
    """Angle wrapped to (-pi, pi]."""
    return math.atan2(math.sin(a), math.cos(a))
