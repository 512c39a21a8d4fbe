"""Images -> the observed Scene (SPEC model): segment, label, measure, update the twin.

`observe_scene` renders the twin from the wrist camera at the look pose and observes that;
`observe_images` does the same for a real D435 capture. The observed scene keeps the
twin's identities (ids, labels, support flags, colours) for matched objects and measures
where they are and how big; what is new gets a fresh id, what is not seen is flagged.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from twin.cell import load_cell_config
from twin.geometry import wrap_angle
from twin.perception.camera import (
    Intrinsics,
    intrinsics_from_cell,
    pose_to_matrix,
    workspace_coverage,
)
from twin.perception.hidden import (
    capped_supports,
    chain_rest,
    hidden_under,
    hidden_warning,
    tall_warning,
)
from twin.perception.label import Assignment, Labelling, TwinLabeller
from twin.perception.measure import (
    PerceptionError,
    Segment,
    check_image_size,
)
from twin.perception.merged import split_merged_regions
from twin.perception.partial import agrees_with, occluded_by, partial_views
from twin.perception.render import RenderedImages, render_scene, render_station, robot_mask
from twin.perception.segment import DepthSegmenter
from twin.perception.support import (
    Rest,
    find_rests,
    join_supports,
    return_walls,
    split_on_supports,
    split_stacks,
    with_hidden_parts,
)
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.station import build_station

# A footprint this much longer than wide has a measurable yaw.
ELONGATED = 1.15
# Nouns of things other objects may be put on or in (SPEC `support`).
SUPPORT_WORDS = frozenset({"plate", "bowl", "tray", "box", "basket", "dish"})
# What the default depth segmenter cannot tell from the table (see DepthSegmenter).
FLAT_HEIGHT_M = 0.005
# A partial view whose footprint is this much smaller than the twin's is truncated.
TRUNCATED_M = 0.006
# A region whose centre is further than this outside the workspace is not on the tabletop.
OUTSIDE_MARGIN_M = 0.05
# An object the twin had on another is still on it when its top is its known height
# above the other's top, within this.
STACK_TOLERANCE_M = 0.01
# A known object measured this much off the twin's size (any side or the height) is reported.
SIZE_CHANGE_M = 0.02


@dataclass(frozen=True)
class ObservedObject:
    """How one object of the observed scene was seen."""

    # Its id in the observed scene.
    id: str
    # Index of its segment in Observation.segments (None: not seen, kept from the twin).
    segment: int | None
    # Whether the twin already knew it.
    known: bool
    # The shape the measurement suggests (box / cylinder / ellipsoid).
    shape_estimate: str | None
    # Whether its mask reached the image border.
    cut_by_border: bool
    # Height of its bottom above the table, metres (the top of what it rests on).
    z: float = 0.0
    # Not seen because it is hidden under this seen object (the twin's `on` chain).
    hidden_under: str | None = None


# Why a known object was not seen (NotSeen.reason).
NOT_FOUND = "not_found"  # nothing was found where the twin had it
TOO_FLAT = "too_flat"  # too thin above what it lies on for depth to tell (a sheet, a card)
HIDDEN = "hidden"  # under a seen object of its tower


@dataclass(frozen=True)
class NotSeen:
    """A known object this observation did not see, and where the twin expected it.

    It is never dropped from the observed scene when keep_missing (the default): it stays
    at this pose, flagged here.
    """

    # Its id.
    id: str
    # NOT_FOUND, TOO_FLAT or HIDDEN.
    reason: str
    # Where the twin had it: centre in T (metres) and yaw (radians).
    expected: Pose2
    # What the twin had it on (None: the table) and its bottom's height above the table.
    on: str | None = None
    z: float = 0.0
    # HIDDEN: the seen object on top of its tower.
    under: str | None = None

    def where(self) -> str:
        """Where the twin expected it, as words: "(+0.120, -0.050) on tray"."""
        on = f" on {self.on}" if self.on else ""
        return f"({self.expected.x:+.3f}, {self.expected.y:+.3f}){on}"

    def describe(self) -> str:
        why = {
            NOT_FOUND: "not seen",
            TOO_FLAT: "too flat for the depth camera to see",
            HIDDEN: f"hidden under {self.under}",
        }.get(self.reason, self.reason)
        return f"{self.id} {why}; expected at {self.where()}"


@dataclass(frozen=True, eq=False)
class Observation:
    """One observation of the tabletop."""

    # The observed scene (SPEC model); update the twin with station.set_object_poses.
    scene: Scene
    # The segments the objects were measured from (after splitting merged regions).
    segments: tuple[Segment, ...]
    # Per object of scene, how it was seen.
    objects: tuple[ObservedObject, ...]
    # Known objects that were not seen (kept at the twin's pose in scene).
    missing: tuple[str, ...]
    # Everything worth a user's attention (cut by the border, merged, empty table).
    warnings: tuple[str, ...]
    # The capture's camera.
    intrinsics: Intrinsics
    # Camera pose in T, 4x4.
    X_TC: np.ndarray
    # The rendered images (observe_scene only).
    images: RenderedImages | None = None
    # Seconds spent segmenting, and in total.
    segment_seconds: float = 0.0
    seconds: float = 0.0
    # Known objects not seen, and where the twin expected each (see NotSeen).
    not_seen: tuple[NotSeen, ...] = ()


def _not_seen(prior: Scene, oid: str, reason: str, under: str | None = None) -> NotSeen:
    o = prior.get(oid)
    return NotSeen(oid, reason, o.pose, o.on, prior.base_height(o), under)


def estimate_shape(fill: float, flat: float) -> str:
    """box when the footprint fills its rectangle, else cylinder (flat top) or ellipsoid."""
    if fill > 0.9:
        return "box"
    return "cylinder" if flat > 0.6 else "ellipsoid"


def _near_yaw(measured: float, prior: float, period: float) -> float:
    # The measured axis is ambiguous by `period`; choose the turn closest to the prior yaw.
    k = round((prior - measured) / period)
    return wrap_angle(measured + k * period)


def _extents(points_xy: np.ndarray, yaw: float) -> tuple[float, float, float, float]:
    # Centre and extents of points along the axes of yaw.
    c, s = math.cos(yaw), math.sin(yaw)
    local = points_xy @ np.array([[c, -s], [s, c]])
    lo, hi = local.min(0), local.max(0)
    mid = (lo + hi) / 2
    return (
        float(c * mid[0] - s * mid[1]),
        float(s * mid[0] + c * mid[1]),
        float(hi[0] - lo[0]),
        float(hi[1] - lo[1]),
    )


def _sides_along(fp: Any, yaw: float) -> tuple[float, float]:
    # The rectangle's side lengths, the one along yaw first.
    along_long = abs(math.cos(yaw - fp.yaw)) > abs(math.sin(yaw - fp.yaw))
    return (fp.length, fp.width) if along_long else (fp.width, fp.length)


def observe_images(
    rgb: np.ndarray | None,
    depth: np.ndarray,
    intrinsics: Intrinsics,
    X_TC: Any,
    *,
    prior: Scene | None = None,
    segmenter: Any = None,
    labeller: Any = None,
    candidates: Sequence[str] | None = None,
    workspace: Workspace | None = None,
    keep_missing: bool = True,
    name: str | None = None,
    ignore: np.ndarray | None = None,
) -> Observation:
    """Observe one capture: segment, label, measure -> the observed Scene.

    Args:
        rgb: HxWx3 uint8 colour image (may be None for the depth segmenter and twin labeller).
        depth: HxW float metres along the optical axis (0 = no reading), aligned to rgb.
        intrinsics: The colour stream's intrinsics; both images must match its size.
        X_TC: Camera pose in T (RigidTransform or 4x4).
        prior: The twin's scene before this observation (identities, yaw prior).
        segmenter: Default DepthSegmenter().
        labeller: Default TwinLabeller().
        candidates: Nouns for a CLIP labeller (default: the prior's labels).
        workspace: The tabletop (default: the prior's, else 0.70 x 0.50).
        keep_missing: Keep known objects that were not seen at the twin's pose (flagged).
        name: Name of the observed scene.
        ignore: HxW bool pixels to leave out (the robot's own body, see render.robot_mask).

    Raises:
        PerceptionError: image sizes differ from the intrinsics, no table plane, etc.
    """
    t0 = time.perf_counter()
    segmenter = segmenter if segmenter is not None else DepthSegmenter()
    labeller = labeller if labeller is not None else TwinLabeller()
    depth = _checked_depth(rgb, depth, intrinsics, ignore)
    workspace = workspace or (prior.workspace if prior is not None else Workspace())
    X_TC = pose_to_matrix(X_TC)
    warnings = _coverage_warnings(intrinsics, X_TC, workspace)
    seg = segmenter.segment(rgb, depth, intrinsics=intrinsics, X_TC=X_TC)
    warnings += seg.warnings
    segments = _on_tabletop(seg.segments, workspace, warnings)
    if seg.heights is not None and segments:
        # Flat things off the flat tops they lie on first: a coaster's top, with depth
        # noise, would otherwise make its support's top look as wide as the support.
        segments = split_on_supports(segments, depth=depth, points=seg.points, heights=seg.heights)
        segments = split_stacks(segments, depth=depth, points=seg.points, heights=seg.heights)
        segments = return_walls(segments, depth=depth, points=seg.points, heights=seg.heights)
        segments, rests = join_supports(
            segments, depth=depth, points=seg.points, heights=seg.heights
        )
        segments = with_hidden_parts(segments, rests, points=seg.points, heights=seg.heights)
    labelling: Labelling = labeller.label(segments, rgb=rgb, prior=prior, candidates=candidates)
    warnings += labelling.warnings
    segments, assignments, lost = split_merged_regions(segments, labelling, prior, seg, depth)
    rests = (
        find_rests(segments, seg.heights)
        if seg.heights is not None
        else [Rest(None, 0.0)] * len(segments)
    )
    # Objects of a tower under the seen top are hidden, not missing: kept from the twin.
    tower = hidden_under(segments, assignments, prior, list(labelling.missing) + lost)
    assignments, hidden = list(tower.assignments), tower.under
    found = set(hidden) | {a.id for a in assignments if a.known}
    warnings = [w for w in warnings if "not seen" not in w or w.split(" ")[0] not in found]
    warnings += [hidden_warning(oid, top) for oid, top in hidden.items()]
    occluded = occluded_by(segments, assignments, rests)
    objects, observed = _objects(
        segments,
        assignments,
        prior,
        rgb,
        seg.points,
        warnings,
        partial=partial_views(segments, ignore),
        occluded=occluded,
        rests=rests,
        hidden=hidden,
    )
    for oid, top in hidden.items():
        objects.append(prior.get(oid))
        observed.append(ObservedObject(oid, None, True, None, False, prior.get(oid).z, top))
    missing = list(tower.missing)
    not_seen = [_not_seen(prior, oid, HIDDEN, top) for oid, top in hidden.items()]
    if prior is not None:
        # A sheet lying flat (paper, a placemat) is no higher above the table than depth can
        # tell: not seeing it says nothing, so it stays where the twin has it.
        flat = getattr(segmenter, "min_height_m", FLAT_HEIGHT_M)
        for oid in [o for o in missing if prior.get(o).height <= flat]:
            missing.remove(oid)
            not_seen.append(_not_seen(prior, oid, TOO_FLAT))
            objects.append(prior.get(oid))
            observed.append(ObservedObject(oid, None, True, None, False))
            warnings = [w for w in warnings if not w.startswith(f"{oid} not seen")]
            below = prior.get(oid).on or "the table"
            warnings.append(
                f"{oid} is {prior.get(oid).height * 1000:g} mm thin, too flat for the depth "
                f"camera to tell from {below} ({flat * 1000:g} mm): kept where the twin has it"
            )
    not_seen += [_not_seen(prior, oid, NOT_FOUND) for oid in missing]
    # Say where each missing object was expected.
    where = {n.id: n.where() for n in not_seen if n.reason == NOT_FOUND}
    warnings = [
        f"{w}; expected at {where[w.split(' ')[0]]}"
        if w.split(" ")[0] in where and w.startswith(f"{w.split(' ')[0]} not seen")
        else w
        for w in warnings
    ]
    if keep_missing and prior is not None:
        for oid in missing:
            objects.append(prior.get(oid))
            observed.append(ObservedObject(oid, None, True, None, False))
    scene, order = _ordered_scene(capped_supports(objects), prior, workspace, name)
    return Observation(
        scene=scene,
        segments=tuple(segments),
        objects=tuple(observed[k] for k in order),
        missing=tuple(missing),
        warnings=tuple(dict.fromkeys(warnings)),
        intrinsics=intrinsics,
        X_TC=X_TC,
        segment_seconds=seg.seconds,
        seconds=time.perf_counter() - t0,
        not_seen=tuple(not_seen),
    )


def _checked_depth(
    rgb: np.ndarray | None, depth: np.ndarray, intrinsics: Intrinsics, ignore: np.ndarray | None
) -> np.ndarray:
    # The depth image, sizes checked, with the ignored pixels (the robot) set to no reading.
    if depth is None:
        raise PerceptionError("observing needs a depth image aligned to the colour image")
    check_image_size(depth, intrinsics, "depth")
    if ignore is not None:
        check_image_size(ignore, intrinsics, "ignore mask")
        depth = np.where(ignore, 0.0, depth).astype(np.float32)
    if rgb is not None:
        check_image_size(rgb, intrinsics, "colour")
    return depth


def _coverage_warnings(intrinsics: Intrinsics, X_TC: np.ndarray, workspace: Workspace) -> list[str]:
    coverage = workspace_coverage(
        intrinsics, X_TC, size_x=workspace.size_x, size_y=workspace.size_y
    )
    if coverage < 0.98:
        return [
            f"the camera sees {coverage:.0%} of the workspace; objects outside its view are not observed"
        ]
    return []


def _on_tabletop(
    found: Sequence[Segment], workspace: Workspace, warnings: list[str]
) -> list[Segment]:
    # The segments with a measured footprint over the tabletop; the rest are reported.
    segments: list[Segment] = []
    hx, hy = workspace.size_x / 2 + OUTSIDE_MARGIN_M, workspace.size_y / 2 + OUTSIDE_MARGIN_M
    for s in found:
        fp = s.footprint
        if fp is None:
            warnings.append(
                f"a region at pixel ({s.centroid_px[0]:.0f}, {s.centroid_px[1]:.0f}) has no depth; ignored"
            )
        elif abs(fp.x) > hx or abs(fp.y) > hy:
            warnings.append(
                f"a region at ({fp.x:.2f}, {fp.y:.2f}) lies outside the workspace; ignored"
            )
        else:
            segments.append(s)
    return segments


def _ordered_scene(
    objects: list[ObjectState], prior: Scene | None, workspace: Workspace, name: str | None
) -> tuple[Scene, list[int]]:
    # Known objects first, in the twin's order; new ones after.
    order = {o.id: k for k, o in enumerate(prior.objects)} if prior is not None else {}
    ranked = sorted(range(len(objects)), key=lambda k: order.get(objects[k].id, len(order) + k))
    scene = Scene(
        name=name or (prior.name if prior is not None else "observed"),
        workspace=workspace,
        objects=tuple(objects[k] for k in ranked),
    )
    return scene, ranked


def _resting(a, fp, p, rests, by_segment, segments, prior, hidden) -> tuple[str | None, float]:
    # What the object rests on and its bottom's height. A block on the end of another
    # shows too little of the lower one's top to tell from the images alone; when the twin
    # had it there and its known height puts its bottom on that one's top, it still is.
    rest = rests[a.segment]
    if p is not None and p.on in hidden:
        # On a hidden object of its tower (what shows around it, a rim lower down the
        # chain, is not what it stands on): the twin's chain gives its bottom.
        return p.on, prior.base_height(p)
    seen = {oid: segments[k].footprint for k, oid in by_segment.items()}
    by_chain = chain_rest(fp, p, prior, seen, by_segment.get(rest.on))
    if by_chain is not None:
        return by_chain
    if rest.on is not None:
        return by_segment[rest.on], rest.base
    if p is not None and p.on is not None:
        for k, oid in by_segment.items():
            top = segments[k].footprint.top
            if oid == p.on and abs(fp.top - p.size[2] - top) < STACK_TOLERANCE_M:
                return oid, top
    return None, 0.0


def _size_change(oid: str, known: Sequence[float], seen: Sequence[float]) -> list[str]:
    # A known object measured much larger or smaller than the twin has it: the plan is made
    # for what was seen, so say so (a wrong split of a stack, or the wrong scene file).
    sides_k, sides_s = sorted(known[:2]), sorted(seen[:2])
    off = max(abs(sides_k[0] - sides_s[0]), abs(sides_k[1] - sides_s[1]), abs(known[2] - seen[2]))
    if off <= SIZE_CHANGE_M:
        return []

    def dims(size: Sequence[float]) -> str:
        return " x ".join(f"{v:.3f}" for v in size)

    return [
        f"{oid} measures {dims(seen)} m, the twin has {dims(known)} m; "
        "the plan uses what was seen (check the scene file and the view)"
    ]


def _objects(
    segments: Sequence[Segment],
    assignments: Sequence[Assignment],
    prior: Scene | None,
    rgb: np.ndarray | None,
    points: np.ndarray,
    warnings: list[str],
    *,
    partial: dict[int, str],
    occluded: dict[int, str],
    rests: Sequence[Rest],
    hidden: dict[str, str] | None = None,
) -> tuple[list[ObjectState], list[ObservedObject]]:
    ids = [a.id for a in assignments]
    by_segment = {a.segment: a.id for a in assignments}
    objects, observed = [], []
    for a in assignments:
        s = segments[a.segment]
        fp = s.footprint
        p = prior.get(a.id) if (a.known and prior is not None) else None
        on, base = _resting(a, fp, p, rests, by_segment, segments, prior, hidden or {})
        height = max(fp.top - base, 0.005)
        shape_est = estimate_shape(fp.fill, fp.flat)
        prior_yaw = p.pose.yaw if p is not None else fp.yaw
        x, y, length, width = fp.x, fp.y, fp.length, fp.width
        if fp.length > ELONGATED * fp.width:
            # A footprint rectangle is the same turned by 180 deg: keep the twin's sense.
            yaw = _near_yaw(fp.yaw, prior_yaw, math.pi)
        elif fp.fill > 0.9:
            # A near-square box: its sides give the yaw up to quarter turns.
            yaw = _near_yaw(fp.yaw, prior_yaw, math.pi / 2)
            length, width = (fp.length, fp.width) if p is None else _sides_along(fp, yaw)
        else:
            # Round: no measurable axis. Keep the twin's yaw, measure the extents along it.
            yaw = prior_yaw if p is not None else 0.0
            xy = points[s.mask][:, :2]
            xy = xy[np.isfinite(xy).all(1)]
            if len(xy) >= 10:
                x, y, length, width = _extents(xy.astype(float), yaw)
        # A partial view (image border, the robot, a taller neighbour) measures a truncated
        # footprint. When the twin knows the object and what is visible lies inside its
        # footprint, the twin's pose is the better estimate; otherwise say it is partial.
        why = partial.get(a.segment)
        if why is None and a.segment in occluded:
            why = f"partly hidden by {occluded[a.segment]}"
        if why is None and p is not None and prior.resting_on(p.id):
            # A tower's lower part: what rests on it covers its middle, and what shows (a
            # rim, a side at the camera's slant) may not span its footprint.
            upper = [b.id for b in assignments if b.known and rests[b.segment].on == a.segment]
            if upper:
                why = f"partly hidden by {upper[0]}, which rests on it"
        keep = False
        if why is not None:
            truncated = p is None or (
                max(length, width) < max(p.size[:2]) - TRUNCATED_M
                or min(length, width) < min(p.size[:2]) - TRUNCATED_M
            )
            keep = truncated and p is not None and agrees_with(points, s.mask, p)
            if keep:
                warnings.append(
                    f"{a.id} is {why}; what is seen agrees with the twin, kept its pose"
                )
            elif truncated or a.segment in partial:
                warnings.append(f"{a.id} is {why}; its size and pose are partial")
        z = base if on is not None else 0.0
        if on is None:
            tall = tall_warning(
                a.id, height=height, length=length, width=width, flat_top=fp.flat > 0.6, known=p
            )
            warnings.extend([tall] if tall else [])
        if keep:
            obj = replace(p, on=on, z=z)
        elif p is not None:
            obj = replace(p, size=(length, width, height), pose=Pose2(x, y, yaw), on=on, z=z)
            if why is None:
                warnings.extend(_size_change(a.id, p.size, obj.size))
        else:
            color = None
            if rgb is not None:
                color = tuple(float(c) / 255.0 for c in rgb[s.mask].mean(0))
            obj = ObjectState(
                id=a.id,
                label=a.label,
                shape=shape_est,
                size=(length, width, height),
                pose=Pose2(x, y, yaw),
                support=a.label in SUPPORT_WORDS,
                on=on,
                color=color,
                z=z,
            )
        objects.append(obj)
        observed.append(
            ObservedObject(a.id, a.segment, p is not None, shape_est, s.touches_border, base)
        )
    if len(set(ids)) != len(ids):
        raise PerceptionError(f"two regions were given one id ({', '.join(ids)}); report this")
    return objects, observed


def observe_scene(
    scene: Scene,
    *,
    cell: Any = None,
    segmenter: Any = None,
    labeller: Any = None,
    q: Any = None,
    X_TC: Any = None,
) -> Observation:
    """Render the twin's wrist D435 at the look pose and observe that capture.

    Args:
        scene: The twin's scene (what is rendered, and the prior of the observation).
        cell: CellConfig (default models/cell.yaml).
        segmenter: Default DepthSegmenter().
        labeller: Default TwinLabeller().
        q: Arm joint angles for the camera (default cell.look_q).
        X_TC: Render from this camera pose instead of the arm's camera (no arm drawn).
    """

    if X_TC is None:
        cell = cell if cell is not None else load_cell_config()
        station = build_station(scene, cell=cell, camera=True)
        context = station.create_default_context()
        station.set_arm_q(context, np.asarray(cell.look_q if q is None else q, float))
        images = render_station(station, context)
        ignore = robot_mask(station, images)
    else:
        ignore = None
        if cell is None:
            cell = load_cell_config()
        images = render_scene(scene, intrinsics=intrinsics_from_cell(cell), X_TC=X_TC)
    obs = observe_images(
        images.rgb,
        images.depth,
        images.intrinsics,
        images.X_TC,
        prior=scene,
        segmenter=segmenter,
        labeller=labeller,
        ignore=ignore,
    )
    return replace(obs, images=images)


def update_twin(station: Any, context: Any, observation: Observation) -> None:
    """Put the twin's objects where the observation saw them.

    Raises:
        PerceptionError: the observation holds objects the twin lacks (or lacks some of
            the twin's): the station must be rebuilt from observation.scene.
    """
    have, seen = set(station.objects), set(observation.scene.ids)
    if have != seen:
        extra, gone = sorted(seen - have), sorted(have - seen)
        parts = ([f"new: {', '.join(extra)}"] if extra else []) + (
            [f"gone: {', '.join(gone)}"] if gone else []
        )
        raise PerceptionError(
            f"the observation does not hold the twin's objects ({'; '.join(parts)}); "
            "rebuild the station from observation.scene"
        )
    station.set_object_poses(context, observation.scene)
