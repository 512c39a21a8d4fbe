"""Measurements shared by the segmenters: table plane, height map, masks -> boxes.

A mask (HxW bool) becomes a `Segment`: its rotated pixel box (cv2.minAreaRect), pixel
centroid and angle, and, when depth is known, the table-frame footprint measured from the
mask's 3D points projected on the table (minimum-area rectangle in metres).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import cv2
import numpy as np

from twin.errors import TwinError
from twin.geometry import wrap_angle
from twin.perception.camera import Intrinsics, pose_to_matrix


class PerceptionError(TwinError):
    """Images could not be turned into objects (bad input, no table, missing weights)."""


@dataclass(frozen=True)
class RotatedBox:
    """A rotated rectangle in the cv2.minAreaRect convention (pixels or millimetres)."""

    # Centre, first coordinate.
    cx: float
    # Centre, second coordinate.
    cy: float
    # Side length along the rectangle's angle.
    w: float
    # The other side length.
    h: float
    # Angle of the w side from the first axis towards the second, degrees.
    theta_deg: float

    @property
    def long_axis_angle(self) -> float:
        """Angle (radians, wrapped to (-pi/2, pi/2]) of the longer side."""
        a = math.radians(self.theta_deg if self.w >= self.h else self.theta_deg + 90.0)
        return _wrap_half(a)


@dataclass(frozen=True)
class Footprint:
    """An object's footprint measured on the table, in T (metres, radians)."""

    # Centre x in T.
    x: float
    # Centre y in T.
    y: float
    # Longer side of the minimum-area rectangle.
    length: float
    # Shorter side.
    width: float
    # Direction of the longer side, wrapped to (-pi/2, pi/2].
    yaw: float
    # Height of the top above the table plane (98th percentile).
    top: float
    # Height of what it stands on, from the ring of pixels around it (0 on the table).
    base: float
    # Convex hull area over rectangle area: ~1 box, ~pi/4 round.
    fill: float
    # Share of the hull near the top height: ~1 flat-topped, small for rounded tops.
    flat: float
    # Number of 3D points it was measured from.
    n_points: int


@dataclass(frozen=True, eq=False)
class Segment:
    """One segmented object in an image."""

    # HxW boolean mask.
    mask: np.ndarray
    # Minimum-area rotated box of the mask, pixels (u right, v down).
    box_px: RotatedBox
    # Mask centroid (u, v), pixels.
    centroid_px: tuple[float, float]
    # Image-plane angle of the mask's long axis, radians from +u towards +v.
    angle: float
    # Mask area, pixels.
    area_px: int
    # Whether the mask reaches the image border (the object may be cut).
    touches_border: bool
    # Median and minimum depth of the mask, metres (NaN without depth).
    depth_median: float
    depth_min: float
    # Table-frame measurement (None without depth).
    footprint: Footprint | None
    # Confidence: SAM's predicted IoU, 1.0 for the depth segmenter.
    score: float = 1.0


@dataclass(frozen=True)
class Plane:
    """The table plane in T: points p with normal . p = offset (normal up, unit)."""

    normal: tuple[float, float, float]
    offset: float
    # Share of the valid depth points on it.
    inlier_fraction: float


@dataclass(frozen=True, eq=False)
class Segmentation:
    """What a segmenter found in one capture."""

    segments: tuple[Segment, ...]
    # The fitted table plane (None without depth).
    plane: Plane | None
    # Height above the plane per pixel, metres (NaN where no depth); None without depth.
    heights: np.ndarray | None
    # Table-frame point per pixel (HxWx3, NaN where no depth); None without depth.
    points: np.ndarray | None
    # Things the segmenter noticed (empty table, border).
    warnings: tuple[str, ...] = ()
    # Seconds spent.
    seconds: float = 0.0


def _wrap_half(a: float) -> float:
    # Wrap to (-pi/2, pi/2]: a rectangle's axis has no direction.
    a = wrap_angle(a)
    if a <= -math.pi / 2:
        a += math.pi
    elif a > math.pi / 2:
        a -= math.pi
    return a


@lru_cache(maxsize=4)
def _pixel_rays(width: int, height: int, fx: float, fy: float, cx: float, cy: float) -> np.ndarray:
    u, v = np.meshgrid(np.arange(width, dtype=np.float32), np.arange(height, dtype=np.float32))
    return np.stack([(u - cx) / fx, (v - cy) / fy, np.ones_like(u)], -1)


def check_image_size(image: np.ndarray, intrinsics: Intrinsics, what: str) -> None:
    """PerceptionError when an image's size differs from the intrinsics."""
    shape = tuple(np.shape(image)[:2])
    if shape != (intrinsics.height, intrinsics.width):
        raise PerceptionError(
            f"the {what} image is {shape[1] if len(shape) > 1 else '?'}x{shape[0]} but the "
            f"intrinsics say {intrinsics.width}x{intrinsics.height}; use the intrinsics of "
            "this stream (or align depth to colour)"
        )


def depth_points(depth: np.ndarray, intrinsics: Intrinsics, X_TC: Any) -> np.ndarray:
    """HxWx3 table-frame points of a depth image; NaN where there is no valid reading."""
    rays = _pixel_rays(
        intrinsics.width,
        intrinsics.height,
        intrinsics.fx,
        intrinsics.fy,
        intrinsics.cx,
        intrinsics.cy,
    )
    d = np.asarray(depth, np.float32)
    valid = np.isfinite(d) & (d >= intrinsics.depth_min_m) & (d <= intrinsics.depth_max_m)
    d = np.where(valid, d, np.nan).astype(np.float32)
    M = pose_to_matrix(X_TC).astype(np.float32)
    p_C = rays * d[..., None]
    return p_C @ M[:3, :3].T + M[:3, 3]


def fit_table_plane(
    points: np.ndarray,
    *,
    camera_position: np.ndarray,
    inlier_m: float = 0.004,
    max_tilt_deg: float = 20.0,
    iterations: int = 64,
    stride: int = 6,
    seed: int = 0,
) -> Plane:
    """RANSAC then least squares fit of the dominant near-horizontal plane (the table).

    Raises:
        PerceptionError: too few depth points or no horizontal plane.
    """
    sample = points[::stride, ::stride].reshape(-1, 3)
    sample = sample[np.isfinite(sample).all(1)]
    if len(sample) < 200:
        raise PerceptionError(
            "the depth image has almost no valid readings; check the depth PNG (uint16 "
            "millimetres) and the depth scale"
        )
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(sample), size=(iterations, 3))
    a, b, c = sample[idx[:, 0]], sample[idx[:, 1]], sample[idx[:, 2]]
    n = np.cross(b - a, c - a)
    norm = np.linalg.norm(n, axis=1)
    ok = norm > 1e-9
    n[ok] /= norm[ok, None]
    n[n[:, 2] < 0] *= -1
    ok &= n[:, 2] > math.cos(math.radians(max_tilt_deg))
    if not ok.any():
        raise PerceptionError(
            "no horizontal table plane in the depth image; is the camera looking at the table?"
        )
    n, a = n[ok], a[ok]
    off = np.einsum("ij,ij->i", n, a)
    counts = (np.abs(sample @ n.T - off) < inlier_m).sum(0)
    best = int(np.argmax(counts))
    normal, offset = n[best], off[best]
    # Refine: least squares (SVD) on the inliers of the best hypothesis.
    for _ in range(2):
        inl = sample[np.abs(sample @ normal - offset) < inlier_m]
        if len(inl) < 3:
            break
        centre = inl.mean(0)
        _, _, vt = np.linalg.svd(inl - centre, full_matrices=False)
        normal = vt[2] * (1 if vt[2][2] > 0 else -1)
        offset = float(normal @ centre)
    # The table faces the camera: flip if the camera were below the plane.
    if float(normal @ np.asarray(camera_position, float)) < offset:
        normal, offset = -normal, -offset
    fraction = float((np.abs(sample @ normal - offset) < inlier_m).mean())
    return Plane(tuple(float(v) for v in normal), float(offset), fraction)


def height_map(points: np.ndarray, plane: Plane) -> np.ndarray:
    """Signed height of each point above the plane, metres (NaN stays NaN)."""
    return points @ np.asarray(plane.normal, np.float32) - np.float32(plane.offset)


def box_of_points(xy: np.ndarray) -> RotatedBox:
    """Minimum-area rectangle of 2D points (same units in and out)."""
    rect = cv2.minAreaRect(np.ascontiguousarray(xy, np.float32))
    (cx, cy), (w, h), theta = rect
    return RotatedBox(float(cx), float(cy), float(w), float(h), float(theta))


def _oriented_box(
    xy: np.ndarray, hull: np.ndarray, *, min_aspect: float = 1.1, max_tighter: float = 0.96
) -> RotatedBox:
    # The minimum-area rectangle of an ellipse is nearly the same area at any angle, so its
    # angle is noisy; the points' principal axis is exact for ellipses and rectangles alike.
    # Near-square shapes have no principal axis: keep minAreaRect there.
    centre = xy.mean(0)
    cov = np.cov((xy - centre).T)
    evals, evecs = np.linalg.eigh(cov)
    if evals[0] <= 0 or evals[1] / evals[0] < min_aspect**2:
        return box_of_points(hull)
    axis = evecs[:, 1]
    yaw = math.atan2(float(axis[1]), float(axis[0]))
    c, s = math.cos(yaw), math.sin(yaw)
    local = (hull - centre) @ np.array([[c, -s], [s, c]])
    lo, hi = local.min(0), local.max(0)
    mid = (lo + hi) / 2
    cx = centre[0] + c * mid[0] - s * mid[1]
    cy = centre[1] + s * mid[0] + c * mid[1]
    axis_box = RotatedBox(
        float(cx), float(cy), float(hi[0] - lo[0]), float(hi[1] - lo[1]), math.degrees(yaw)
    )
    # Points spread unevenly (a box's top and one visible wall) tilt the principal axis
    # of a near-square box; its sides are then the tighter rectangle. An ellipse's
    # rectangles all have about the same area, so the axis stays.
    tight = box_of_points(hull)
    if tight.w * tight.h < max_tighter * axis_box.w * axis_box.h:
        return tight
    return axis_box


def pixel_box(mask: np.ndarray) -> tuple[RotatedBox, tuple[float, float], float]:
    """Rotated box, centroid (u, v) and long-axis angle of a mask, pixels."""
    m8 = mask.astype(np.uint8)
    contours, _ = cv2.findContours(m8, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    if not contours:
        raise ValueError("empty mask")
    # The outer contours hold every extreme pixel: the box of all pixels, cheaply.
    box = box_of_points(np.concatenate(contours).reshape(-1, 2).astype(np.float32))
    m = cv2.moments(m8, binaryImage=True)
    if m["m00"] > 0:
        centroid = (m["m10"] / m["m00"], m["m01"] / m["m00"])
        angle = 0.5 * math.atan2(2 * m["mu11"], m["mu20"] - m["mu02"])
    else:
        centroid, angle = (box.cx, box.cy), box.long_axis_angle
    return box, (float(centroid[0]), float(centroid[1])), float(angle)


def measure_footprint(
    mask: np.ndarray,
    points: np.ndarray,
    heights: np.ndarray,
    *,
    ring_px: int = 4,
    table_m: float = 0.008,
) -> Footprint | None:
    """The table-frame footprint of a mask from its 3D points (None if too few)."""
    sel = mask & np.isfinite(heights)
    if int(sel.sum()) < 10:
        return None
    p = points[sel]
    h = heights[sel]
    xy_mm = (p[:, :2] * 1000.0).astype(np.float32)
    hull = cv2.convexHull(xy_mm).reshape(-1, 2)
    box = _oriented_box(xy_mm, hull)
    top = float(np.percentile(h, 98))
    # The surface it stands on: heights just outside its silhouette, without what is higher
    # than the object itself (an occluder or a neighbour leaning on it).
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * ring_px + 1, 2 * ring_px + 1))
    ring = cv2.dilate(mask.astype(np.uint8), kernel).astype(bool) & ~mask & np.isfinite(heights)
    ring &= heights < float(np.median(h))
    base = float(np.median(heights[ring])) if ring.any() else 0.0
    base = base if table_m < base < top - table_m else 0.0
    hull_area = float(cv2.contourArea(hull))
    rect_area = max(box.w * box.h, 1e-9)
    high = xy_mm[h > base + 0.9 * (top - base)]
    high_area = float(cv2.contourArea(cv2.convexHull(high))) if len(high) >= 3 else 0.0
    return Footprint(
        x=box.cx / 1000.0,
        y=box.cy / 1000.0,
        length=max(box.w, box.h) / 1000.0,
        width=min(box.w, box.h) / 1000.0,
        yaw=box.long_axis_angle,
        top=top,
        base=base,
        fill=min(1.0, hull_area / rect_area),
        flat=min(1.0, high_area / max(hull_area, 1e-9)),
        n_points=int(sel.sum()),
    )


def make_segment(
    mask: np.ndarray,
    *,
    depth: np.ndarray | None,
    points: np.ndarray | None,
    heights: np.ndarray | None,
    score: float = 1.0,
    pad: int = 6,
) -> Segment:
    """A Segment from a mask and (optionally) the capture's depth measurements.

    Works inside the mask's bounding box (padded for the ring around it): a frame's
    segments cost little more than their pixels.
    """
    mask = np.asarray(mask, bool)
    H, W = mask.shape
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    if w == 0 or h == 0:
        raise ValueError("empty mask")
    y0, y1, x0, x1 = max(0, y - pad), min(H, y + h + pad), max(0, x - pad), min(W, x + w + pad)
    sub = mask[y0:y1, x0:x1]
    box, (cu, cv), angle = pixel_box(sub)
    box = RotatedBox(box.cx + x0, box.cy + y0, box.w, box.h, box.theta_deg)
    border = x == 0 or y == 0 or x + w == W or y + h == H
    dmed = dmin = math.nan
    footprint = None
    if depth is not None:
        d = depth[y0:y1, x0:x1][sub]
        d = d[np.isfinite(d) & (d > 0)]
        if len(d):
            dmed, dmin = float(np.median(d)), float(d.min())
    if points is not None and heights is not None:
        footprint = measure_footprint(sub, points[y0:y1, x0:x1], heights[y0:y1, x0:x1])
    return Segment(
        mask=mask,
        box_px=box,
        centroid_px=(cu + x0, cv + y0),
        angle=angle,
        area_px=int(sub.sum()),
        touches_border=bool(border),
        depth_median=dmed,
        depth_min=dmin,
        footprint=footprint,
        score=float(score),
    )


def mask_iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two boolean masks."""
    union = int(np.logical_or(a, b).sum())
    return int(np.logical_and(a, b).sum()) / union if union else 0.0


def nms_masks(masks: list[np.ndarray], scores: list[float], *, iou_threshold: float) -> list[int]:
    """Indices of masks kept by greedy non-maximum suppression on mask IoU, best first."""
    order = sorted(range(len(masks)), key=lambda i: -scores[i])
    kept: list[int] = []
    for i in order:
        if all(mask_iou(masks[i], masks[j]) <= iou_threshold for j in kept):
            kept.append(i)
    return kept
