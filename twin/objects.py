"""One mapping from a scene object to Drake: its pose, its solid, its inertia.

Every user of an object's geometry goes through here: the station's plant (simulation and
IK), motion's collision checker, the verifier's geometry twin and perception's renderer.
So the solid that is verified is the solid that is planned around, simulated and drawn.

Frames: T is the table frame (its surface at z = 0); O is the object's frame, at the
centre of its bounding box, turned by its yaw. The station's world frame W is T.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import lru_cache
from typing import Any

from twin.errors import SceneError
from twin.scene import ObjectState, Scene

# A cylinder counts as round (a Drake Cylinder) when its length and width differ by at
# most this fraction of the larger; otherwise it is an elliptic cylinder.
ROUND_TOLERANCE = 1e-3
# An elliptic cylinder (Drake has no such primitive) is a convex prism with this many
# sides, its corners on the ellipse: for collision, distance, rendering and inertia alike.
ELLIPSE_SIDES = 32


# Flat-bottomed solids (boxes, cylinders) also touch what is under them through small
# spheres at the corners (rim) of their bottom face: point contact between two flat faces
# gives one contact point, so a block on a block rocks and sinks (centimetres in a second);
# four to eight points make it rest within a fraction of a millimetre.
REST_SPHERE_RADIUS = 0.0015
# How far the spheres reach below the bottom face: 20 um short of it, so that an object
# placed at its z touches without penetrating, and under load rests on the spheres.
REST_SPHERE_DROP = -2e-5
# Spheres around a cylinder's bottom rim.
REST_RIM_POINTS = 8
# An ellipsoid standing in a scene (a pear, an egg on its side, a lemon) rests on a small
# patch, as the real thing does, not on the single point of an ideal ellipsoid's bottom:
# upright and taller than wide, that point is an unstable balance the simulation would
# tip over at once, on the table as much as in a basket. Its rest spheres stand on a ring
# of this fraction of its half-length and half-width, level with its lowest point.
ELLIPSOID_BASE_FRACTION = 0.35
ELLIPSOID_BASE_POINTS = 6


def rest_points(obj: ObjectState) -> list[tuple[float, float, float]]:
    """p_OS of the rest spheres of an object: the corners or rim of a flat bottom, or an
    ellipsoid's base ring (see ELLIPSOID_BASE_FRACTION)."""
    length, width, height = obj.size
    r = REST_SPHERE_RADIUS
    z = -height / 2.0 + r - REST_SPHERE_DROP
    if obj.shape == "box":
        hx, hy = length / 2.0 - r, width / 2.0 - r
        return [(sx * hx, sy * hy, z) for sx in (1.0, -1.0) for sy in (1.0, -1.0)]
    if obj.shape == "cylinder":
        a, b = length / 2.0 - r, width / 2.0 - r
        return [
            (
                a * math.cos(2 * math.pi * k / REST_RIM_POINTS),
                b * math.sin(2 * math.pi * k / REST_RIM_POINTS),
                z,
            )
            for k in range(REST_RIM_POINTS)
        ]
    if obj.shape == "ellipsoid":
        a, b = ELLIPSOID_BASE_FRACTION * length / 2.0, ELLIPSOID_BASE_FRACTION * width / 2.0
        return [
            (
                a * math.cos(2 * math.pi * k / ELLIPSOID_BASE_POINTS),
                b * math.sin(2 * math.pi * k / ELLIPSOID_BASE_POINTS),
                z,
            )
            for k in range(ELLIPSOID_BASE_POINTS)
        ]
    return []


def bottom_height(scene: Scene, obj: ObjectState) -> float:
    """Height above the table of obj's bottom: the top of the support it rests on (through
    the whole `on` chain), or its own `z` when it rests on nothing."""
    return scene.base_height(obj)


def object_pose(scene: Scene, obj: ObjectState):
    """X_TO: the object's centre, its bottom at ``bottom_height``, turned by its yaw."""
    from pydrake.math import RigidTransform, RotationMatrix

    z = bottom_height(scene, obj) + obj.height / 2.0
    return RigidTransform(RotationMatrix.MakeZRotation(obj.pose.yaw), [obj.pose.x, obj.pose.y, z])


def object_pose_in_world(scene: Scene, obj: ObjectState, X_WT=None):
    """X_WO = X_WT X_TO (X_WT None: the world is the table frame)."""
    X_TO = object_pose(scene, obj)
    return X_TO if X_WT is None else X_WT @ X_TO


def is_round(obj: ObjectState) -> bool:
    """Whether a cylinder's footprint is a circle (see ROUND_TOLERANCE)."""
    length, width = obj.size[0], obj.size[1]
    return abs(length - width) <= ROUND_TOLERANCE * max(length, width)


@lru_cache(maxsize=256)
def _elliptic_prism(a: float, b: float, h: float):
    from pydrake.common import MemoryFile
    from pydrake.geometry import Convex, InMemoryMesh, MeshSource

    ring = [
        (
            a * math.cos(2 * math.pi * i / ELLIPSE_SIDES),
            b * math.sin(2 * math.pi * i / ELLIPSE_SIDES),
        )
        for i in range(ELLIPSE_SIDES)
    ]
    n = ELLIPSE_SIDES
    lines = [f"v {x:.7f} {y:.7f} {-h / 2:.7f}" for x, y in ring]
    lines += [f"v {x:.7f} {y:.7f} {h / 2:.7f}" for x, y in ring]
    # A closed surface (sides and two fans), so that renderers draw it as it is; Drake's
    # proximity engine uses its convex hull, the same solid.
    for i in range(n):
        j = (i + 1) % n
        lines += [f"f {i + 1} {j + 1} {n + j + 1}", f"f {i + 1} {n + j + 1} {n + i + 1}"]
    for i in range(1, n - 1):
        lines += [f"f 1 {i + 2} {i + 1}", f"f {n + 1} {n + i + 1} {n + i + 2}"]
    mesh = InMemoryMesh(mesh_file=MemoryFile("\n".join(lines) + "\n", ".obj", "elliptic_prism"))
    return Convex(MeshSource(mesh))


def object_shape(obj: ObjectState):
    """The Drake shape of an object in its frame O (centre at the origin), for collision,
    distance queries and drawing alike.

    Raises:
        SceneError: the shape is not one of the SPEC's.
    """
    from pydrake.geometry import Box, Cylinder, Ellipsoid

    length, width, height = obj.size
    if obj.shape == "box":
        return Box(length, width, height)
    if obj.shape == "ellipsoid":
        return Ellipsoid(length / 2.0, width / 2.0, height / 2.0)
    if obj.shape == "cylinder":
        if is_round(obj):
            return Cylinder((length + width) / 4.0, height)
        return _elliptic_prism(round(length / 2.0, 7), round(width / 2.0, 7), round(height, 7))
    raise SceneError(f"object '{obj.id}': unknown shape {obj.shape!r}")


# A round or elliptic container's wall is this many flat segments around its inner outline
# (Drake has no hollow cylinder); each overlaps the next by the wall's thickness.
CONTAINER_WALL_SEGMENTS = 24


def object_geometries(obj: ObjectState) -> list[tuple[str, Any, Any]]:
    """The solids of an object in its frame O: (name suffix, X_OS, Drake shape) each.

    One solid (``object_shape``) for most objects; a container (SPEC: walls and a floor of
    thickness `wall`) is its floor plus its walls, open at the top, so that what goes in
    rests on the floor and a finger fits inside the wall.
    """
    from pydrake.geometry import Box, Cylinder
    from pydrake.math import RigidTransform, RotationMatrix

    if not obj.container:
        return [("", RigidTransform(), object_shape(obj))]
    length, width, height = obj.size
    t = min(obj.wall, height)
    floor_z = -height / 2.0 + t / 2.0
    if obj.shape == "box":
        out = [("_floor", RigidTransform([0.0, 0.0, floor_z]), Box(length, width, t))]
        for k, s in enumerate((1.0, -1.0)):
            out.append(
                (
                    f"_wall{k}",
                    RigidTransform([0.0, s * (width - t) / 2, 0.0]),
                    Box(length, t, height),
                )
            )
            out.append(
                (
                    f"_wall{k + 2}",
                    RigidTransform([s * (length - t) / 2, 0.0, 0.0]),
                    Box(t, max(width - 2 * t, 1e-4), height),
                )
            )
        return out
    if is_round(obj):
        floor = Cylinder((length + width) / 4.0, t)
    else:
        floor = _elliptic_prism(round(length / 2.0, 7), round(width / 2.0, 7), round(t, 7))
    out = [("_floor", RigidTransform([0.0, 0.0, floor_z]), floor)]
    a, b = length / 2.0 - t / 2.0, width / 2.0 - t / 2.0
    n = CONTAINER_WALL_SEGMENTS
    for k in range(n):
        t0, t1 = 2 * math.pi * k / n, 2 * math.pi * (k + 1) / n
        p0 = (a * math.cos(t0), b * math.sin(t0))
        p1 = (a * math.cos(t1), b * math.sin(t1))
        chord = math.hypot(p1[0] - p0[0], p1[1] - p0[1])
        yaw = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
        centre = [(p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2, 0.0]
        out.append(
            (
                f"_wall{k}",
                RigidTransform(RotationMatrix.MakeZRotation(yaw), centre),
                Box(chord + t, t, height),
            )
        )
    return out


def object_inertia(obj: ObjectState):
    """The SpatialInertia of the object's solid (about its centre, in O), of its mass."""
    from pydrake.multibody.tree import CalcSpatialInertia, SpatialInertia

    mass = obj.estimated_mass()
    length, width, height = obj.size
    if obj.shape == "box":
        return SpatialInertia.SolidBoxWithMass(mass, length, width, height)
    if obj.shape == "ellipsoid":
        return SpatialInertia.SolidEllipsoidWithMass(mass, length / 2, width / 2, height / 2)
    shape = object_shape(obj)
    if obj.shape == "cylinder" and is_round(obj):
        return SpatialInertia.SolidCylinderWithMass(mass, shape.radius(), height, [0.0, 0.0, 1.0])
    # The prism's own inertia, scaled to the object's mass (unit density, then rescaled).
    unit = CalcSpatialInertia(shape, 1.0)
    return SpatialInertia(
        mass=mass,
        p_PScm_E=unit.get_com(),
        G_SP_E=unit.get_unit_inertia(),
    )


def set_object_poses(plant, plant_context, instances: Mapping[str, Any], scene: Scene) -> None:
    """Put each object's free body (named by its id, in instances[id]) at X_TO, at rest.

    Args:
        plant: A MultibodyPlant whose world frame is T.
        plant_context: Its context.
        instances: Object id -> the model instance of its body.
        scene: Where the objects stand; every object of instances must be in it.
    """
    import numpy as np
    from pydrake.multibody.math import SpatialVelocity

    rest = SpatialVelocity(np.zeros(3), np.zeros(3))
    for obj in scene.objects:
        if obj.id not in instances:
            continue
        body = plant.GetBodyByName(obj.id, instances[obj.id])
        plant.SetFreeBodyPose(plant_context, body, object_pose(scene, obj))
        plant.SetFreeBodySpatialVelocity(context=plant_context, body=body, V_JpJc=rest)
