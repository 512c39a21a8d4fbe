"""Top-down grasp candidates of the RG2 from an object's bounding box.

The fingers close along either horizontal axis of the object where its extent fits the
110 mm stroke (the shorter edge first, as in the paper), centred on the centroid or
off-centre along the other axis for long objects, each also turned 180 deg about the
approach axis (the other wrist configuration). The TCP stands near the top of tall
objects; for flat ones it is as low as the fingertips allow: a few millimetres above
the surface the object rests on, which is an obstacle for them. ``fit_problem`` says why
no candidate can hold an object at all (too thin, too wide), before any planning.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from twin import footprints
from twin.cell import GripperConfig, cell_config
from twin.errors import PlanningError
from twin.footprints import MAX_RELEASE_DROP_M, RIM_RELEASE_CLEARANCE_M  # noqa: F401
from twin.geometry import rectangle, rim_points
from twin.motion.types import Grasp
from twin.scene import ObjectState

# Opening beyond the object's width used for the approach, when the stroke allows.
APPROACH_CLEARANCE_M = 0.03
# Grasp this far below the top of tall objects (but not below half height).
TOP_OFFSET_M = 0.03
# The fingertips stay this far above the surface the object rests on when the object
# is tall enough ...
PREFERRED_FINGERTIP_CLEARANCE_M = 0.005
# ... and at least this far for a flat one: more than the collision model's 2 mm
# padding, so that the table or support is a checked obstacle for them.
FINGERTIP_CLEARANCE_M = 0.003
# The pads must cover at least this much of the object's side to hold it ...
MIN_PAD_CONTACT_M = 0.002
# ... and cover this much where the fingertips can go lower than their preferred
# clearance (down to FINGERTIP_CLEARANCE_M) to do it: held by 1.8 mm of its side (the
# fingertips 5 mm over the table), a 7 mm wrench was squeezed down out of the
# simulated pads as they closed (grasp benchmark seed 1007); by 3.8 mm it is held.
PREFERRED_PAD_CONTACT_M = 0.004
# Objects at least this long across the pads also get off-centre grasps, at these
# fractions of their length either side of the centroid (the outer ones only when the
# pads still sit OFFSET_MARGIN_M inside the end).
MIN_OFFSET_LENGTH_M = 0.06
OFFSET_FRACTIONS = (0.25, 0.4)
OFFSET_MARGIN_M = 0.005

# The thinnest object the pads can hold.
MIN_GRASP_HEIGHT_M = FINGERTIP_CLEARANCE_M + MIN_PAD_CONTACT_M


def gripper() -> GripperConfig:
    """The cell's RG2 (stroke, force, pads, fingertips): read once from models/cell.yaml."""
    return cell_config().gripper


def min_tcp_height_m() -> float:
    """The TCP height above the object's bottom for which the fingertips just clear its
    support."""
    return gripper().tips_below_tcp_m + FINGERTIP_CLEARANCE_M


def R_top_down(closing_angle: float) -> RotationMatrix:
    """Rotation of a TCP pointing down (+z_G = -z_T) with its closing axis +y_G at this angle.

    Args:
        closing_angle: Angle of +y_G in the table plane, from T's +x, radians.
    """
    c, s = math.cos(closing_angle), math.sin(closing_angle)
    y = np.array([c, s, 0.0])
    z = np.array([0.0, 0.0, -1.0])
    x = np.cross(y, z)
    return RotationMatrix(np.column_stack([x, y, z]))


def grasp_height(obj: ObjectState) -> float:
    """Height of the TCP above the object's bottom: near the top of a tall object (not
    below half height), the fingertips 5 mm above the surface it rests on; for a flat one
    (under 9 mm) lower, down to FINGERTIP_CLEARANCE_M, so that the pads grip
    PREFERRED_PAD_CONTACT_M of its side where it can, MIN_PAD_CONTACT_M at least."""
    h = obj.height
    tips = gripper().tips_below_tcp_m
    z = max(h - TOP_OFFSET_M, h / 2.0, tips + PREFERRED_FINGERTIP_CLEARANCE_M)
    # A flat one (under 9 mm) lower, for PREFERRED_PAD_CONTACT_M of its side.
    z = min(z, max(h + tips - PREFERRED_PAD_CONTACT_M, tips + FINGERTIP_CLEARANCE_M))
    # The pads still cover MIN_PAD_CONTACT_M of the side.
    z = min(z, h + gripper().tips_below_tcp_m - MIN_PAD_CONTACT_M)
    return max(z, min_tcp_height_m())


def _fits(width: float) -> bool:
    return width + gripper().min_approach_clearance_m <= gripper().max_opening_m


def _axes(obj: ObjectState) -> list[tuple[str, float, float]]:
    # (closing axis of O, extent across the pads, extent along the pads), shorter first.
    length, width = obj.size[0], obj.size[1]
    both = [("y", width, length), ("x", length, width)]
    return sorted(both, key=lambda a: a[1])


# Rim grasps of a container (SPEC `wall`): the fingertips this far below its rim ...
RIM_GRIP_DEPTH_M = 0.025
# ... and at least this far above its floor; the opening this much wider than the wall
# for the approach, the inner finger that far inside it.
RIM_FLOOR_CLEARANCE_M = 0.005
RIM_APPROACH_CLEARANCE_M = 0.02
# Grasp points around a round rim (every 360/n deg), and along a box's wall (its middle,
# and these fractions of the wall's length either side of it).
RIM_POINTS = 8
RIM_WALL_OFFSETS = (0.25,)


# At a release between a container's walls, where nothing wider fits, the fingers open
# this much wider than the object (elsewhere choice's MIN_FINGER_GAP_M).
MIN_RELEASE_GAP_M = 0.004


def pad_footprints(X_TG, opening: float) -> list[np.ndarray]:
    """Footprints in T (4x2 each) of the two finger pads opened to ``opening`` at X_TG."""
    p = X_TG.translation()
    R = X_TG.rotation().matrix()
    x, y = R[:2, 0], R[:2, 1]
    yaw = math.atan2(x[1], x[0])
    d = opening / 2.0 + gripper().finger_thickness_m / 2.0
    out = []
    for s in (1.0, -1.0):
        c = p[:2] + s * d * y
        out.append(
            rectangle(
                float(c[0]),
                float(c[1]),
                gripper().finger_width_m,
                gripper().finger_thickness_m,
                yaw,
            )
        )
    return out


def release_drop(
    obj: ObjectState, container: ObjectState, tcp_above_bottom: float | None = None
) -> float:
    """``footprints.release_drop`` with motion's grasp height (``grasp_height``)."""
    tcp = grasp_height(obj) if tcp_above_bottom is None else tcp_above_bottom
    return footprints.release_drop(obj, container, tcp)


def rim_graspable(obj: ObjectState) -> bool:
    """Whether a container's rim can be held: one finger inside its wall, one outside,
    the pads on its wall above the floor (SPEC `wall`)."""
    if not obj.container:
        return False
    depth = obj.height - obj.wall - RIM_FLOOR_CLEARANCE_M
    return depth >= MIN_PAD_CONTACT_M and _fits(obj.wall)


def fit_problem(obj: ObjectState) -> str | None:
    """Why no grasp of the RG2 can hold obj (None when one can): too thin or too wide.

    No goal changes this: a planner need not propose moving such an object.
    """
    length, width, height = obj.size
    if height < MIN_GRASP_HEIGHT_M - 1e-9:
        return (
            f"cannot grasp '{obj.id}': it is {height * 1000:.0f} mm thin and the RG2's "
            f"fingertips must stay {FINGERTIP_CLEARANCE_M * 1000:.0f} mm above what it lies "
            f"on and grip at least {MIN_PAD_CONTACT_M * 1000:.0f} mm of its side (it needs "
            f"{MIN_GRASP_HEIGHT_M * 1000:.0f} mm); slide it by hand or choose another object"
        )
    if not any(_fits(across) for _, across, _ in _axes(obj)) and not rim_graspable(obj):
        return (
            f"cannot grasp '{obj.id}': it is {length * 1000:.0f} x {width * 1000:.0f} mm and the "
            f"RG2 opens only {gripper().max_opening_m * 1000:.0f} mm; move a smaller object instead"
        )
    return None


def _rounded(obj: ObjectState) -> bool:
    return obj.shape in ("cylinder", "ellipsoid")


def _grasp(obj: ObjectState, axis: str, across: float, offset: float) -> Grasp:
    # Closing axis in the object frame: O's y (angle pi/2 from O's x) or O's x (angle 0);
    # the offset runs along the other horizontal axis.
    angle_O = math.pi / 2 if axis == "y" else 0.0
    p_OG = np.array([0.0, 0.0, grasp_height(obj) - obj.height / 2])
    p_OG[0 if axis == "y" else 1] = offset
    return Grasp(
        object_id=obj.id,
        X_OG=RigidTransform(R_top_down(angle_O), p_OG),
        closing_width_m=across,
        open_width_m=min(gripper().max_opening_m, across + APPROACH_CLEARANCE_M),
        axis=axis,
        force_n=gripper().force_n,
        offset_m=offset,
    )


def grasp_candidates(obj: ObjectState) -> list[Grasp]:
    """Every top-down grasp worth trying, in order of preference (no scene needed).

    Both closing axes where they fit the stroke (the shorter extent first), centred and,
    for long objects, off-centre along the other axis; each with its 180-deg flip.

    Raises:
        PlanningError: ``fit_problem`` (too thin, too wide both ways).
    """
    problem = fit_problem(obj)
    if problem is not None:
        raise PlanningError(problem)
    out: list[Grasp] = []
    for axis, across, along in _axes(obj):
        if not _fits(across):
            continue
        offsets = [0.0]
        if along >= MIN_OFFSET_LENGTH_M:
            for f in OFFSET_FRACTIONS:
                d = f * along
                if d + gripper().finger_width_m / 2 + OFFSET_MARGIN_M <= along / 2:
                    offsets += [d, -d]
        for offset in offsets:
            width = across
            if _rounded(obj) and offset:
                # A round section is narrower off the centre (its chord).
                width = across * math.sqrt(max(0.0, 1.0 - (2.0 * offset / along) ** 2))
            g = _grasp(obj, axis, width, offset)
            out += [g, flipped(g)]
    # A container is also held by its rim (the only way when it is wider than the stroke).
    return out + rim_candidates(obj)


def _rim_height(obj: ObjectState) -> float:
    # TCP height above the bottom: the fingertips RIM_GRIP_DEPTH_M below the rim, at most
    # down to RIM_FLOOR_CLEARANCE_M above the floor.
    depth = min(RIM_GRIP_DEPTH_M, obj.height - obj.wall - RIM_FLOOR_CLEARANCE_M)
    return obj.height - depth + gripper().tips_below_tcp_m


def rim_candidates(obj: ObjectState) -> list[Grasp]:
    """Rim grasps of a container: the wall between the pads, the closing axis across it
    (the outline's normal there), at points around a round rim or along a box's walls,
    each with its flip. The nearest to the robot (+y) come first."""
    if not rim_graspable(obj):
        return []
    t = obj.wall
    points = rim_points(
        obj.shape,
        obj.length,
        obj.width,
        t,
        round_points=RIM_POINTS,
        wall_offsets=RIM_WALL_OFFSETS,
        pad_width=gripper().finger_width_m,
    )
    z = _rim_height(obj) - obj.height / 2
    out: list[Grasp] = []
    for x, y, normal in points:
        g = Grasp(
            object_id=obj.id,
            X_OG=RigidTransform(R_top_down(normal), [x, y, z]),
            closing_width_m=t,
            open_width_m=min(gripper().max_opening_m, t + 2 * RIM_APPROACH_CLEARANCE_M),
            axis="rim",
            force_n=gripper().force_n,
            kind="rim",
            angle_deg=math.degrees(math.atan2(y, x)),
        )
        out += [g, flipped(g)]
    # The robot stands at +y: the rim's far side (in T) is nearer it, reached more easily.
    yaw = obj.pose.yaw
    return sorted(
        out,
        key=lambda g: (
            -(math.sin(yaw) * g.X_OG.translation()[0] + math.cos(yaw) * g.X_OG.translation()[1])
        ),
    )


def choose_grasp(obj: ObjectState, scene=None) -> Grasp:
    """The preferred grasp of an object (the first candidate), ignoring its neighbours.

    Motion planning and verification choose among all ``grasp_candidates`` with the
    scene; this is their first choice.

    Raises:
        PlanningError: the object is too thin, or wider than the RG2 stroke both ways.
    """
    del scene
    return grasp_candidates(obj)[0]


def flipped(grasp: Grasp) -> Grasp:
    """The same grasp turned 180 deg about the approach axis (the RG2 is symmetric)."""
    X_GG2 = RigidTransform(RotationMatrix.MakeZRotation(math.pi), np.zeros(3))
    return replace(grasp, X_OG=grasp.X_OG @ X_GG2, flipped=not grasp.flipped)


def describe(grasp: Grasp) -> str:
    """A grasp in words: "across its width (70 mm), 20 mm off centre, flipped"."""
    if grasp.kind == "rim":
        words = [
            f"by its rim ({grasp.closing_width_m * 1000:.0f} mm wall) at {grasp.angle_deg:.0f} deg"
        ]
        return ", ".join(words + (["flipped"] if grasp.flipped else []))
    side = "width" if grasp.axis == "y" else "length"
    words = [f"across its {side} ({grasp.closing_width_m * 1000:.0f} mm)"]
    if abs(grasp.offset_m) > 1e-9:
        words.append(f"{grasp.offset_m * 1000:+.0f} mm off centre")
    if grasp.flipped:
        words.append("flipped")
    return ", ".join(words)
