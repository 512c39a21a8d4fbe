"""Top-down grasps from an object's minimum bounding box, as in the paper.

The RG2 closes across the box's shorter horizontal edge (perpendicular to the longest
edge), centred on the centroid. When that width does not fit the 110 mm stroke but the
length does, the fingers close along the length instead; when neither fits the object
cannot be picked and planning says so.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from twin.cell import RG2_STROKE_M
from twin.errors import PlanningError
from twin.motion.types import Grasp
from twin.scene import ObjectState, Scene

# The fingers must open at least this much wider than the object to pass around it.
MIN_APPROACH_CLEARANCE_M = 0.006
# Opening beyond the object's width used for the approach, when the stroke allows.
APPROACH_CLEARANCE_M = 0.03
# Grasp this far below the top of tall objects...
TOP_OFFSET_M = 0.03
# ...but the TCP (between the fingertips) stays this high above the surface it rests on,
# so that the fingertips (15 mm below it) clear the table.
MIN_TCP_HEIGHT_M = 0.02
# Default grip force, newtons (the RG2 gives up to 40 N).
GRIP_FORCE_N = 20.0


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
    """Height of the TCP above the object's bottom: near the top, not below half height."""
    h = obj.height
    z = max(h - TOP_OFFSET_M, h / 2)
    return min(max(z, MIN_TCP_HEIGHT_M), h)


def _fits(width: float) -> bool:
    return width + MIN_APPROACH_CLEARANCE_M <= RG2_STROKE_M


def choose_grasp(obj: ObjectState, scene: Scene | None = None) -> Grasp:
    """The grasp of an object from its bounding box.

    Args:
        obj: The object to pick.
        scene: Its scene (unused by the box rule; kept for grasps that look at neighbours).

    Returns:
        A top-down Grasp, closing across the width (or along the length when only that fits).

    Raises:
        PlanningError: the object is wider than the RG2 stroke both ways.
    """
    del scene
    length, width = obj.size[0], obj.size[1]
    # The fingers close across the shorter horizontal edge: along the object's y when
    # length >= width, else along its x.
    candidates = [("y", width), ("x", length)] if length >= width else [("x", length), ("y", width)]
    fitting = [(axis, across) for axis, across in candidates if _fits(across)]
    if not fitting:
        raise PlanningError(
            f"cannot grasp '{obj.id}': it is {length * 1000:.0f} x {width * 1000:.0f} mm and the "
            f"RG2 opens only {RG2_STROKE_M * 1000:.0f} mm; move a smaller object instead"
        )
    axis, across = fitting[0]
    # Closing axis in the object frame: O's y (angle pi/2 from O's x) or O's x (angle 0).
    angle_O = math.pi / 2 if axis == "y" else 0.0
    p_OG = np.array([0.0, 0.0, grasp_height(obj) - obj.height / 2])
    return Grasp(
        object_id=obj.id,
        X_OG=RigidTransform(R_top_down(angle_O), p_OG),
        closing_width_m=across,
        open_width_m=min(RG2_STROKE_M, across + APPROACH_CLEARANCE_M),
        axis=axis,
        force_n=GRIP_FORCE_N,
    )


def flipped(grasp: Grasp) -> Grasp:
    """The same grasp turned 180 deg about the approach axis (the RG2 is symmetric)."""
    X_GG2 = RigidTransform(RotationMatrix.MakeZRotation(math.pi), np.zeros(3))
    return Grasp(
        object_id=grasp.object_id,
        X_OG=grasp.X_OG @ X_GG2,
        closing_width_m=grasp.closing_width_m,
        open_width_m=grasp.open_width_m,
        axis=grasp.axis,
        force_n=grasp.force_n,
    )
