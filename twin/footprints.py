"""Footprints of the gripper around an object, and the yaws the free-pose search tries.

The RG2's finger pads and housing as table-plane rectangles around an object grasped at
its centre (the closing axis as motion grasps it), whole-footprint tests on a support, and
the yaws a search tries. Pure NumPy on the SPEC footprints; no Drake. The vectorised gaps
of many candidate rectangles are footprint geometry, in ``twin.geometry``.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from twin.cell import GripperConfig, cell_config
from twin.geometry import rect_gaps, rectangle, rim_points, wrap_angle
from twin.plan import StepProposal
from twin.scene import ObjectState, Pose2, Scene

# The RG2's fingers and housing as footprints, from the cell (models/cell.yaml's gripper:
# pad thickness and width, housing size and height above the TCP, stroke); open, the pads
# stand this far off the object (motion's narrowest opening), metres.
FINGER_OFFSET = 0.005
# Letting go between a container's walls the pads may stand this close (motion's
# MIN_RELEASE_GAP_M, halved).
RELEASE_OFFSET = 0.002
# Margin around the pads when judging whether a neighbour is in their way.
FINGER_MARGIN = 0.002
# Grasp this far below an object's top, not below half its height, the TCP at least
# MIN_TCP_HEIGHT above what it rests on (motion's grasp rule).
TOP_OFFSET = 0.03
MIN_TCP_HEIGHT = 0.02
# A neighbour this close under the housing's bottom counts as in its way.
HOUSING_SLACK = 0.01
# Clearance a placed object keeps to its neighbours when the table allows it (a
# bystander closer than this to a goal footprint is in its way).
PREFERRED_CLEARANCE = 0.015


def gripper() -> GripperConfig:
    """The cell's RG2 (read once, see ``twin.cell.cell_config``)."""
    return cell_config().gripper


# --- the gripper's fingers ------------------------------------------------------------------


def closing_along_y(obj: ObjectState) -> bool:
    """Whether the RG2 closes along the object's own y (across its width), as motion grasps."""
    if obj.length >= obj.width:
        return obj.width <= gripper().grasp_max_width_m or obj.length > gripper().grasp_max_width_m
    return obj.length > gripper().grasp_max_width_m


def graspable(obj: ObjectState) -> bool:
    """Whether the object fits the RG2's stroke along one of its axes, or is a container
    held by its rim."""
    return min(obj.length, obj.width) <= gripper().grasp_max_width_m or rim_graspable(obj)


def grasp_axes(obj: ObjectState) -> list[bool]:
    """The closing axes (True: along the object's y) to try: the one motion tries first,
    then the other where the width across it fits the stroke."""
    first = closing_along_y(obj)
    other = not first
    fits = (obj.width if other else obj.length) <= gripper().grasp_max_width_m
    return [first, other] if fits else [first]


def finger_rects(
    obj: ObjectState,
    pose: Pose2 | None = None,
    *,
    margin: float = 0.0,
    along_y: bool | None = None,
    offset: float = FINGER_OFFSET,
):
    """The two finger pads' footprints (2x4x2) around the object open for the grasp
    (closing along its y or x; None: the axis motion tries first), ``offset`` off its sides."""
    pose = pose or obj.pose
    along_y = closing_along_y(obj) if along_y is None else along_y
    half = (obj.width if along_y else obj.length) / 2
    d = half + offset + gripper().finger_thickness_m / 2
    axis = pose.yaw + (math.pi / 2 if along_y else 0.0)
    ux, uy = math.cos(axis), math.sin(axis)
    size_along, size_across = (
        gripper().finger_thickness_m + 2 * margin,
        gripper().finger_width_m + 2 * margin,
    )
    return np.stack(
        [
            rectangle(pose.x + s * d * ux, pose.y + s * d * uy, size_along, size_across, axis)
            for s in (1.0, -1.0)
        ]
    )


def _outline(obj: ObjectState) -> np.ndarray:
    """Points of the object's outline: its rectangle's corners, or its ellipse for round shapes."""
    if obj.shape == "box":
        return obj.footprint()
    t = np.linspace(0.0, 2 * math.pi, 16, endpoint=False)
    local = np.stack([obj.length / 2 * np.cos(t), obj.width / 2 * np.sin(t)], axis=1)
    c, s = math.cos(obj.pose.yaw), math.sin(obj.pose.yaw)
    return local @ np.array([[c, s], [-s, c]]) + [obj.pose.x, obj.pose.y]


def wholly_on(obj: ObjectState, support: ObjectState) -> bool:
    """Whether obj's whole outline lies on the support's top (its disc, for a cylinder)."""
    corners = _outline(obj) - [support.pose.x, support.pose.y]
    c, s = math.cos(-support.pose.yaw), math.sin(-support.pose.yaw)
    local = corners @ np.array([[c, s], [-s, c]])
    a, b = support.length / 2, support.width / 2
    if support.shape == "box":
        return bool(
            (np.abs(local[:, 0]) <= a + 1e-9).all() and (np.abs(local[:, 1]) <= b + 1e-9).all()
        )
    return bool((((local[:, 0] / a) ** 2 + (local[:, 1] / b) ** 2) <= 1.0 + 1e-9).all())


def centre_on(obj: ObjectState, support: ObjectState) -> bool:
    """Whether obj's centre lies over the support's top (its disc, for a cylinder)."""
    dx, dy = obj.pose.x - support.pose.x, obj.pose.y - support.pose.y
    c, s = math.cos(-support.pose.yaw), math.sin(-support.pose.yaw)
    lx, ly = c * dx - s * dy, s * dx + c * dy
    a, b = support.length / 2, support.width / 2
    if support.shape == "box":
        return abs(lx) <= a and abs(ly) <= b
    return (lx / a) ** 2 + (ly / b) ** 2 <= 1.0


def fits_on(obj: ObjectState, support: ObjectState) -> bool:
    """Whether obj's footprint fits wholly on the support in one of the searched yaws."""
    return any(
        wholly_on(obj.moved(Pose2(support.pose.x, support.pose.y, yaw), on=support.id), support)
        for yaw in yaw_options(obj.pose.yaw)
    )


def housing_rect(
    obj: ObjectState,
    pose: Pose2 | None = None,
    *,
    margin: float = 0.0,
    along_y: bool | None = None,
):
    """The RG2 housing's footprint (4x2) above the object grasped at its centre."""
    pose = pose or obj.pose
    along_y = closing_along_y(obj) if along_y is None else along_y
    axis = pose.yaw + (math.pi / 2 if along_y else 0.0)
    return rectangle(
        pose.x,
        pose.y,
        gripper().housing_along_m + 2 * margin,
        gripper().housing_across_m + 2 * margin,
        axis,
    )


# Rim grasps (motion's grasp.rim_candidates): the fingertips this far below the rim, at
# least RIM_FLOOR_CLEARANCE above the floor; the approach opening this much either side.
RIM_GRIP_DEPTH = 0.025
RIM_FLOOR_CLEARANCE = 0.005
RIM_APPROACH_CLEARANCE = 0.02


def rim_graspable(obj: ObjectState) -> bool:
    """Whether a container can be held by its rim (motion's ``rim_graspable``)."""
    return (
        obj.container
        and obj.height - obj.wall - RIM_FLOOR_CLEARANCE >= 0.002
        and obj.wall <= gripper().grasp_max_width_m
    )


def rim_depth(obj: ObjectState) -> float:
    """How far below the rim the fingertips reach in a rim grasp."""
    return min(RIM_GRIP_DEPTH, obj.height - obj.wall - RIM_FLOOR_CLEARANCE)


def rim_grasp_rects(
    obj: ObjectState, *, margin: float = 0.0
) -> list[tuple[np.ndarray, np.ndarray]]:
    """For each rim grasp of a container at its pose: its two pads' footprints (2x4x2), one
    inside the wall and one outside, open for the approach, and the housing's (4x2)."""
    if not rim_graspable(obj):
        return []
    c, s = math.cos(obj.pose.yaw), math.sin(obj.pose.yaw)
    d = obj.wall / 2 + RIM_APPROACH_CLEARANCE + gripper().finger_thickness_m / 2
    out = []
    for x, y, normal in rim_points(obj.shape, obj.length, obj.width, obj.wall):
        px, py = obj.pose.x + c * x - s * y, obj.pose.y + s * x + c * y
        axis = obj.pose.yaw + normal
        ux, uy = math.cos(axis), math.sin(axis)
        size = (gripper().finger_thickness_m + 2 * margin, gripper().finger_width_m + 2 * margin)
        pads = np.stack(
            [rectangle(px + k * d * ux, py + k * d * uy, *size, axis) for k in (1.0, -1.0)]
        )
        housing = rectangle(
            px,
            py,
            gripper().housing_along_m + 2 * margin,
            gripper().housing_across_m + 2 * margin,
            axis,
        )
        out.append((pads, housing))
    return out


# --- the yaws a search tries ---------------------------------------------------------------


def yaw_options(yaw: float) -> list[float]:
    """Yaws to try, in order: the kept one, a quarter turn, the table axes, the diagonals."""
    out: list[float] = []
    for a in (yaw, yaw + math.pi / 2, 0.0, math.pi / 2, yaw + math.pi / 4, yaw - math.pi / 4):
        # A footprint is the same turned by half a turn.
        a = wrap_angle(a)
        if all(abs(math.sin(a - b)) > 1e-6 for b in out):
            out.append(a)
    return out


def _turn(a: float, b: float) -> float:
    """Smallest angle between two footprint yaws (a footprint repeats every half turn)."""
    d = abs(wrap_angle(a - b))
    return min(d, math.pi - d)


# --- who stands where the fingers go (making room) ---------------------------------------


# An object whose open fingers would not fit inside a container's walls at the floor is
# let go with the fingertips this far above the rim, to drop (at most MAX_RELEASE_DROP_M)
# and settle on the floor (planner and motion alike).
RIM_RELEASE_CLEARANCE_M = 0.005
MAX_RELEASE_DROP_M = 0.04


def release_drop(
    obj: ObjectState, container: ObjectState, tcp_above_bottom: float | None = None
) -> float:
    """How far above the container's floor obj's bottom is let go so that the fingertips
    clear the rim by RIM_RELEASE_CLEARANCE_M (0: they already do); the TCP that far above
    obj's bottom (None: the grasp height ``fingertip_height`` assumes)."""
    h = obj.height
    tcp = (
        min(max(max(h - TOP_OFFSET, h / 2), MIN_TCP_HEIGHT), h)
        if tcp_above_bottom is None
        else tcp_above_bottom
    )
    tips = container.floor + tcp - gripper().tips_below_tcp_m
    return max(0.0, container.top + RIM_RELEASE_CLEARANCE_M - tips)


def fingertip_height(scene: Scene, obj: ObjectState) -> float:
    """Height above the table of the RG2's fingertips when it grasps ``obj`` where it is."""
    h = obj.height
    tcp = min(max(max(h - TOP_OFFSET, h / 2), MIN_TCP_HEIGHT), h)
    return scene.base_height(obj) + tcp - gripper().tips_below_tcp_m


def _exempt(scene: Scene, obj: ObjectState) -> set[str]:
    """Objects the fingers never collide with: obj itself, what it rests on, what rests on it."""
    out = {obj.id} | {o.id for o in scene.chain_below(obj)}
    return out | {o.id for o in scene.objects if o.on == obj.id}


# Grasps slid along a long object (motion's grasp.grasp_candidates): where it is at least
# MIN_OFFSET_LENGTH long, the pads may also close these fractions of its length either side
# of its centre, keeping OFFSET_MARGIN inside its ends.
MIN_OFFSET_LENGTH = 0.06
OFFSET_FRACTIONS = (0.25, 0.4)
OFFSET_MARGIN = 0.005


def grasp_offsets(along: float) -> list[float]:
    """Offsets (metres, along the pads) of the grasps motion tries on an object this long
    across the closing axis: the centre first, then slid either way."""
    out = [0.0]
    if along >= MIN_OFFSET_LENGTH:
        for f in OFFSET_FRACTIONS:
            d = f * along
            if d + gripper().finger_width_m / 2 + OFFSET_MARGIN <= along / 2:
                out += [d, -d]
    return out


def _slid_grasps(obj: ObjectState, along_y: bool) -> list[tuple[ObjectState, Pose2]]:
    """For each grasp offset along one closing axis: the object as its pads see it there (a
    round section is narrower off its centre: its chord) and where the pads' centre is."""
    along = obj.length if along_y else obj.width
    c, s = math.cos(obj.pose.yaw), math.sin(obj.pose.yaw)
    ux, uy = (c, s) if along_y else (-s, c)
    out = []
    for d in grasp_offsets(along):
        proxy = obj
        if d and obj.shape in ("cylinder", "ellipsoid"):
            chord = math.sqrt(max(0.0, 1.0 - (2.0 * d / along) ** 2))
            length, width, height = obj.size
            size = (length, width * chord, height) if along_y else (length * chord, width, height)
            proxy = replace(obj, size=size)
        out.append((proxy, Pose2(obj.pose.x + d * ux, obj.pose.y + d * uy, obj.pose.yaw)))
    return out


def finger_blockers(
    scene: Scene,
    obj: ObjectState,
    pose: Pose2 | None = None,
    *,
    on: str | None = None,
    any_axis: bool = False,
    exact: bool = False,
) -> tuple[str, ...]:
    """Objects standing where the open fingers go down beside ``obj`` (at ``pose``).

    Each closing axis that fits the stroke is tried (an object about as wide as long is
    taken either way, as motion's grasp candidates do); the fewest in the way are named,
    none when one axis is free. any_axis: every object in the way of any of them instead
    (what may be moved aside when the twin finds the free axis's grasp blocked too).
    exact: the finger pads alone at no padding (touching the object's sides, no margin
    around them; the housing, whose height over a neighbour is the RG2's, not the SPEC's, is
    left out): an object in the way of every grasp then is in it for certain (SPEC "Making
    room").
    """
    margin, offset, slack = (
        (0.0, 0.0, 0.0) if exact else (FINGER_MARGIN, FINGER_OFFSET, HOUSING_SLACK)
    )
    placed = obj if pose is None else obj.moved(pose, on=on)
    probe = scene.replaced(placed) if scene.has(obj.id) else scene
    tips = fingertip_height(probe, probe.get(obj.id))
    housing_z = tips + gripper().tips_below_tcp_m + gripper().housing_above_tcp_m - slack
    exempt = _exempt(probe, probe.get(obj.id))
    tops = {o.id: probe.base_height(o) + o.height for o in probe.objects}
    # What stands above the fingertips, with its footprint.
    near = [
        (o.id, tops[o.id], o.footprint())
        for o in probe.objects
        if o.id not in exempt and tops[o.id] > tips
    ]
    per_axis = []
    for along_y in grasp_axes(placed):
        for proxy, at in _slid_grasps(placed, along_y):
            rects = finger_rects(proxy, at, margin=margin, along_y=along_y, offset=offset)
            housing = housing_rect(proxy, at, margin=margin, along_y=along_y)
            per_axis.append(
                tuple(
                    oid
                    for oid, top, fp in near
                    if (rect_gaps(rects, fp) <= 0.0).any()
                    or (
                        not exact
                        and top > housing_z
                        and (rect_gaps(housing[None], fp) <= 0.0).any()
                    )
                )
            )
    # A container may be held by its rim instead: its pads and housing higher up, one
    # finger inside its wall (what it holds is for the collision checker).
    rim_tips = probe.base_height(probe.get(obj.id)) + placed.height - rim_depth(placed)
    rim_housing_z = rim_tips + gripper().tips_below_tcp_m + gripper().housing_above_tcp_m - slack
    for rects, housing in rim_grasp_rects(placed, margin=margin):
        per_axis.append(
            tuple(
                oid
                for oid, top, fp in near
                if top > rim_tips
                and (
                    (rect_gaps(rects, fp) <= 0.0).any()
                    or (
                        not exact
                        and top > rim_housing_z
                        and (rect_gaps(housing[None], fp) <= 0.0).any()
                    )
                )
            )
        )
    if any_axis:
        return tuple(dict.fromkeys(oid for ids in per_axis for oid in ids))
    # The fewest; on a tie the axis motion tries first.
    return min(per_axis, key=len)


def comes_off_first(before: Scene, proposal: StepProposal, oid: str) -> bool:
    """Whether oid must come off its stack before the step's placements: it rests (through
    its `on` chain) on an object another placement picks, or on a stackable top (not a
    plate) another placement goes on. A bystander then moves aside; one of the clause's own
    objects (a tower's top block sitting on its base) moves aside first and to its goal later.
    """
    below = {o.id for o in before.chain_below(before.get(oid))}
    for p in proposal.placements:
        if p.id == oid:
            continue
        if p.id in below:
            return True
        if p.on in below and before.has(p.on) and not before.get(p.on).support:
            return True
    return False


def not_in_the_way(before: Scene, proposal: StepProposal) -> list[str]:
    """Moved-aside objects that were in nobody's way (they must not move), with the reason.

    A bystander may move aside only when, where it stood, it overlapped (or stood within
    the clearance of) a placed object's goal footprint, or stood where the open fingers go
    at that object's pick or goal.
    """
    out = []
    if not proposal.moved_aside:
        return out
    placed = [
        (before.get(p.id), p) for p in proposal.placements if before.has(p.id) and p.id is not None
    ]
    for a in proposal.moved_aside:
        if not before.has(a.id):
            continue
        b = before.get(a.id)
        needed = False
        for obj, p in placed:
            goal = obj.moved(p.pose, on=p.on)
            if goal.on != b.id and b.on != obj.id:
                gap = float(rect_gaps(goal.footprint()[None], b.footprint())[0])
                if gap < PREFERRED_CLEARANCE:
                    needed = True
            if a.id in finger_blockers(before, obj, any_axis=True) or a.id in _goal_fingers(
                before, obj, p
            ):
                needed = True
        if comes_off_first(before, proposal, a.id):
            needed = True
        if not needed:
            out.append(
                f"{a.id} is moved aside but it is in no one's way (neither at the goal of "
                f"{', '.join(o.id for o, _ in placed) or 'the step'} nor where the fingers go)"
            )
    return out


def _goal_fingers(before: Scene, obj: ObjectState, p) -> tuple[str, ...]:
    try:
        return finger_blockers(before, obj, p.pose, on=p.on, any_axis=True)
    except Exception:  # an unknown support: the sanity check names it
        return ()
