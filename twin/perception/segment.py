"""Segmenters: images -> `Segment`s (mask, rotated box, centroid, angle, footprint).

`DepthSegmenter` needs no learned weights: it fits the table plane in the depth image and
splits what stands above it into connected regions. `SamSegmenter` prompts Segment
Anything with a grid of single points, as the paper does, and uses depth (when given) to
drop the table and to measure each mask on the table.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any, Protocol

import cv2
import numpy as np

from twin.perception.camera import Intrinsics, pose_to_matrix
from twin.perception.measure import (
    PerceptionError,
    Segmentation,
    check_image_size,
    depth_points,
    fit_table_plane,
    height_map,
    make_segment,
    nms_masks,
)

SAM_CHECKPOINT_URLS = {
    "vit_b": "https://dl.fbaipublicfiles.com/segment_anything/sam_vit_b_01ec64.pth",
    "vit_l": "https://dl.fbaipublicfiles.com/segment_anything/sam_vit_l_0b3195.pth",
    "vit_h": "https://dl.fbaipublicfiles.com/segment_anything/sam_vit_h_4b8939.pth",
}


class Segmenter(Protocol):
    """Turns one capture into segments."""

    name: str

    def segment(
        self, rgb: np.ndarray, depth: np.ndarray | None, *, intrinsics: Intrinsics, X_TC: Any
    ) -> Segmentation: ...


def _table_measurements(depth: np.ndarray, intrinsics: Intrinsics, X_TC: Any):
    check_image_size(depth, intrinsics, "depth")
    points = depth_points(depth, intrinsics, X_TC)
    plane = fit_table_plane(points, camera_position=pose_to_matrix(X_TC)[:3, 3])
    return points, plane, height_map(points, plane)


class DepthSegmenter:
    """Objects as connected regions standing above the fitted table plane."""

    name = "depth"

    def __init__(
        self,
        *,
        min_height_m: float = 0.005,
        max_height_m: float = 0.45,
        edge_jump_m: float = 0.010,
        edge_reach_px: int = 3,
        min_area_px: int = 120,
        open_px: int = 3,
        smooth_px: int = 5,
    ) -> None:
        """Configure the segmenter.

        Args:
            min_height_m: A pixel this far above the table belongs to an object.
            max_height_m: Above this it is not a tabletop object (the gripper, an arm).
            edge_jump_m: A pixel with a point this much higher within edge_reach_px lies at
                the foot of a step between two objects (an object on a plate or on another
                object, one object seen in front of a taller one).
            edge_reach_px: How far (pixels) that higher point may be: a wall seen at a slant
                rises over several pixels, not in one.
            min_area_px: Regions smaller than this are noise.
            open_px: Size of the morphological opening that removes speckle.
            smooth_px: A pixel less than twice min_height_m above the table belongs to an
                object when the median of the heights around it (this wide) is above
                min_height_m: depth noise does not break up a magazine lying 6 mm high
                (0 or 1: no median).
        """
        self.min_height_m = min_height_m
        self.max_height_m = max_height_m
        self.edge_jump_m = edge_jump_m
        self.edge_reach_px = edge_reach_px
        self.min_area_px = min_area_px
        self.open_px = open_px
        self.smooth_px = smooth_px

    def segment(
        self, rgb: np.ndarray | None, depth: np.ndarray | None, *, intrinsics: Intrinsics, X_TC: Any
    ) -> Segmentation:
        """Segment one capture (rgb is only checked for size; depth is required)."""
        t0 = time.perf_counter()
        if depth is None:
            raise PerceptionError("the depth segmenter needs a depth image; pass --depth DEPTH.png")
        if rgb is not None:
            check_image_size(rgb, intrinsics, "colour")
        points, plane, heights = _table_measurements(depth, intrinsics, X_TC)
        h = np.nan_to_num(heights, nan=-1.0).astype(np.float32)
        above = h > self.min_height_m
        if self.smooth_px > 1:
            # Low things by the median around them (noise), the rest pixel by pixel.
            hs = cv2.medianBlur(h, min(int(self.smooth_px) | 1, 5))
            above = np.where(h > 2 * self.min_height_m, above, hs > self.min_height_m)
        fg = above & (h < self.max_height_m)
        labels = self._regions(h, fg)
        segments = []
        # Only the labels that survived: `_regions` zeroes the specks but keeps their
        # numbers, so a full-image mask per label number would be built for nothing.
        areas = np.bincount(labels.ravel())
        for k in np.flatnonzero(areas >= self.min_area_px):
            if k == 0:
                continue
            mask = labels == k
            segments.append(make_segment(mask, depth=depth, points=points, heights=heights))
        warnings = [] if segments else ["empty table: nothing stands above the table plane"]
        return Segmentation(
            segments=tuple(segments),
            plane=plane,
            heights=heights,
            points=points,
            warnings=tuple(warnings),
            seconds=time.perf_counter() - t0,
        )

    def _regions(self, h: np.ndarray, fg: np.ndarray) -> np.ndarray:
        # Cut the foot of every height step (pixels with a much higher point close by), so
        # that an object on a plate, on another object, or in front of a taller one is its
        # own region; then give the cut pixels back to the region they continue smoothly.
        r = max(int(self.edge_reach_px), 1)
        hf = np.where(fg, h, -1.0).astype(np.float32)
        high = cv2.dilate(hf, np.ones((2 * r + 1, 2 * r + 1), np.uint8))
        core = (fg & ~(high - h > self.edge_jump_m)).astype(np.uint8)
        if self.open_px > 1:
            kernel = np.ones((self.open_px, self.open_px), np.uint8)
            core = cv2.morphologyEx(core, cv2.MORPH_OPEN, kernel)
        n, labels, stats, _ = cv2.connectedComponentsWithStats(core, connectivity=4)
        small = np.nonzero(stats[:, cv2.CC_STAT_AREA] < self.min_area_px)[0]
        labels[np.isin(labels, small[small > 0])] = 0
        return grow_labels(labels, h, fg, max_step_m=self.edge_jump_m, passes=4 * r + 4)


def grow_labels(
    labels: np.ndarray, h: np.ndarray, fg: np.ndarray, *, max_step_m: float, passes: int
) -> np.ndarray:
    """Grow labelled regions into unlabelled foreground pixels across smooth height steps.

    Each pass gives an unlabelled foreground pixel the label of the 4-neighbour whose height
    is closest to its own, when that step is below max_step_m.
    """
    labels = labels.astype(np.int32, copy=True)
    # Only pixels within `passes` steps of a region can be reached: leaving out the rest
    # (depth-noise specks far out on the table) changes nothing but the work.
    size = 2 * passes + 1
    near = cv2.dilate((labels > 0).astype(np.uint8), np.ones((size, size), np.uint8))
    fg = fg & near.astype(bool)
    if not fg.any():
        return labels
    # Work inside the foreground's bounding box: the rest of the frame is table.
    x, y, w, hh = cv2.boundingRect(fg.astype(np.uint8))
    box = (slice(max(0, y - 1), y + hh + 1), slice(max(0, x - 1), x + w + 1))
    lab, sub_h, sub_fg = labels[box].copy(), h[box], fg[box]
    # (destination, source) views of the four neighbours, and their smooth steps: the
    # heights do not change between passes.
    whole = slice(None)
    pairs = [
        ((whole, slice(1, None)), (whole, slice(None, -1))),
        ((whole, slice(None, -1)), (whole, slice(1, None))),
        ((slice(1, None), whole), (slice(None, -1), whole)),
        ((slice(None, -1), whole), (slice(1, None), whole)),
    ]
    steps = []
    for dst, src in pairs:
        step = np.abs(sub_h[src] - sub_h[dst])
        steps.append(np.where(step < max_step_m, step, np.inf).astype(np.float32))
    for _ in range(passes):
        todo = sub_fg & (lab == 0)
        if not todo.any():
            break
        best = np.full(sub_h.shape, np.inf, np.float32)
        new = np.zeros_like(lab)
        for (dst, src), step in zip(pairs, steps, strict=True):
            nl = lab[src]
            take = todo[dst] & (nl > 0) & (step < best[dst])
            best[dst][take] = step[take]
            new[dst][take] = nl[take]
        if not new.any():
            break
        lab = np.where(new > 0, new, lab)
    labels[box] = lab
    return labels


def missing_checkpoint_message(checkpoint: str | os.PathLike | None, model_type: str) -> str:
    url = SAM_CHECKPOINT_URLS.get(model_type, SAM_CHECKPOINT_URLS["vit_b"])
    name = url.rsplit("/", 1)[-1]
    where = f"'{checkpoint}' does not exist" if checkpoint else "no checkpoint given"
    return (
        f"SAM checkpoint {where}; download the official {name} from the segment-anything "
        f"repository's model checkpoints ({url}) and pass --sam-checkpoint PATH "
        "(or use --segmenter depth, which needs no weights)"
    )


class SamSegmenter:
    """Segment Anything with a grid of single-point prompts, as in the paper."""

    name = "sam"

    def __init__(
        self,
        checkpoint: str | os.PathLike | None = None,
        model_type: str = "vit_b",
        *,
        points_per_side: int = 16,
        iou_threshold: float = 0.80,
        nms_threshold: float = 0.6,
        min_area_px: int = 120,
        max_area_fraction: float = 0.25,
        table_m: float = 0.008,
        batch: int = 64,
        device: str = "cpu",
        model: Any = None,
    ) -> None:
        """Load SAM.

        Args:
            checkpoint: Path of the official weights (e.g. sam_vit_b_01ec64.pth).
            model_type: "vit_b", "vit_l" or "vit_h".
            points_per_side: The prompt grid is points_per_side^2 points.
            iou_threshold: Masks whose predicted IoU is lower are dropped.
            nms_threshold: Of two masks overlapping by more IoU, the weaker is dropped.
            min_area_px: Smaller masks are noise.
            max_area_fraction: Larger masks (share of the image) are the table.
            table_m: A mask whose median height above the table plane is lower is the table.
            batch: Prompts decoded at once.
            device: torch device.
            model: An already built `Sam` (tests); checkpoint and model_type are then unused.

        Raises:
            PerceptionError: the checkpoint is missing or unreadable.
        """
        if model is None:
            # Check the cheap things before importing torch.
            if model_type not in SAM_CHECKPOINT_URLS:
                raise PerceptionError(
                    f"unknown SAM model type '{model_type}'; use vit_b, vit_l or vit_h"
                )
            if checkpoint is None or not Path(checkpoint).is_file():
                raise PerceptionError(missing_checkpoint_message(checkpoint, model_type))
        from segment_anything import SamPredictor, sam_model_registry

        if model is None:
            try:
                model = sam_model_registry[model_type](checkpoint=str(checkpoint))
            except Exception as e:  # noqa: BLE001 - a corrupt or mismatched file
                raise PerceptionError(
                    f"cannot load SAM checkpoint '{checkpoint}' as {model_type} ({type(e).__name__}: "
                    f"{str(e)[:200]}); is it the {model_type} file?"
                ) from None
        model.to(device)
        model.eval()
        self.predictor = SamPredictor(model)
        self.points_per_side = points_per_side
        self.iou_threshold = iou_threshold
        self.nms_threshold = nms_threshold
        self.min_area_px = min_area_px
        self.max_area_fraction = max_area_fraction
        self.table_m = table_m
        self.batch = batch
        self.device = device

    def prompt_grid(self, width: int, height: int) -> np.ndarray:
        """(N, 2) prompt points (u, v), cell centres of a points_per_side grid."""
        n = self.points_per_side
        us = (np.arange(n) + 0.5) * width / n
        vs = (np.arange(n) + 0.5) * height / n
        return np.stack(np.meshgrid(us, vs), -1).reshape(-1, 2)

    def predict_masks(self, rgb: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """One mask per single-point prompt: the best of SAM's three by predicted IoU.

        Returns:
            (masks N x H x W bool, scores N).
        """
        import torch

        self.predictor.set_image(np.ascontiguousarray(rgb, np.uint8))
        h, w = rgb.shape[:2]
        masks_out, scores_out = [], []
        with torch.no_grad():
            for start in range(0, len(points), self.batch):
                pts = torch.as_tensor(points[start : start + self.batch], dtype=torch.float32)
                coords = self.predictor.transform.apply_coords_torch(pts, (h, w))[:, None, :]
                labels = torch.ones(coords.shape[:2], dtype=torch.int64)
                masks, iou, _ = self.predictor.predict_torch(
                    coords.to(self.device), labels.to(self.device), multimask_output=True
                )
                best = iou.argmax(dim=1)
                rows = torch.arange(len(best))
                masks_out.append(masks[rows, best].cpu().numpy())
                scores_out.append(iou[rows, best].cpu().numpy())
        return np.concatenate(masks_out).astype(bool), np.concatenate(scores_out).astype(float)

    def segment(
        self, rgb: np.ndarray, depth: np.ndarray | None, *, intrinsics: Intrinsics, X_TC: Any
    ) -> Segmentation:
        """Segment one capture; depth (optional) drops the table and measures footprints."""
        t0 = time.perf_counter()
        check_image_size(rgb, intrinsics, "colour")
        points = plane = heights = None
        if depth is not None:
            points, plane, heights = _table_measurements(depth, intrinsics, X_TC)
        masks, scores = self.predict_masks(
            rgb, self.prompt_grid(intrinsics.width, intrinsics.height)
        )
        total = intrinsics.width * intrinsics.height
        candidates, cand_scores = [], []
        for m, s in zip(masks, scores, strict=True):
            area = int(m.sum())
            if s < self.iou_threshold or area < self.min_area_px:
                continue
            if area > self.max_area_fraction * total:
                continue  # the table (or the whole view)
            if heights is not None:
                hm = heights[m]
                hm = hm[np.isfinite(hm)]
                if len(hm) == 0 or float(np.median(hm)) < self.table_m:
                    continue  # lies on the table plane: a patch of table
            candidates.append(m)
            cand_scores.append(float(s))
        kept = nms_masks(candidates, cand_scores, iou_threshold=self.nms_threshold)
        segments = tuple(
            make_segment(
                candidates[i], depth=depth, points=points, heights=heights, score=cand_scores[i]
            )
            for i in kept
        )
        warnings = () if segments else ("empty table: SAM found no object masks",)
        return Segmentation(
            segments=segments,
            plane=plane,
            heights=heights,
            points=points,
            warnings=warnings,
            seconds=time.perf_counter() - t0,
        )
