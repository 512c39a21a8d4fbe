"""The geometry check: a proposed state on a Drake SceneGraph of the tabletop.

A geometry-only twin (a SceneGraph with one frame per object, each the solid of
``twin.objects`` that motion planning and simulation use too, the table and four
walls just outside the workspace; no arm, no MultibodyPlant) is built once per set of
objects and reused: a new proposal only sets the frames' poses, and
``ComputeSignedDistancePairwiseClosestPoints`` gives every distance the checks need.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from twin.geometry import point_in_polygon
from twin.objects import object_geometries, object_pose
from twin.scene import WORKSPACE_TOLERANCE, ObjectState, Scene

# Two objects that do not rest on one another must be at least this far apart.
DEFAULT_CLEARANCE_M = 0.005
# An object may sink this deep into the table or its support (numerical slack).
PENETRATION_TOLERANCE_M = 0.001
# An object put on a support must touch it within this distance.
REST_TOLERANCE_M = 0.002
# An object on a support whose footprint sticks out of the support's top must still be
# no larger than this many times the support (a carrot across a plate, not a tray on a cup).
SUPPORT_OVERSIZE = 1.5
# Distances are computed up to this far; anything farther is clear.
QUERY_DISTANCE_M = 0.05
# Thickness of the table top and of the walls that mark the workspace edges.
_SLAB_M = 0.05
_WALL_HEIGHT_M = 1.0
# Geometry twins kept, keyed by the objects' ids, shapes and sizes.
_CACHE_SIZE = 8

_WALLS = ("left", "right", "front", "back")
_WALL_WORDS = {
    "left": "left (-x)",
    "right": "right (+x)",
    "front": "front (-y)",
    "back": "back (+y, robot side)",
}


@dataclass(frozen=True)
class PairDistance:
    """Signed distance between two geometries of the twin (negative: interpenetration)."""

    # Object id, or "table" / "wall:<side>".
    a: str
    b: str
    distance: float


class GeometryTwin:
    """A SceneGraph of the table, the workspace walls and a fixed set of objects."""

    def __init__(self, scene: Scene):
        from pydrake.geometry import (
            Box,
            GeometryFrame,
            GeometryInstance,
            ProximityProperties,
            SceneGraph,
        )
        from pydrake.math import RigidTransform

        self.key = twin_key(scene)
        sg = SceneGraph()
        src = sg.RegisterSource("twin_verification")
        self._frames = {}
        self._names = {}
        for obj in scene.objects:
            frame = sg.RegisterFrame(src, GeometryFrame(obj.id))
            # A container is its walls and floor (objects.object_geometries).
            for suffix, X_OS, shape in object_geometries(obj):
                gid = sg.RegisterGeometry(
                    src, frame, GeometryInstance(X_OS, shape, f"{obj.id}{suffix}")
                )
                sg.AssignRole(src, gid, ProximityProperties())
                self._names[gid] = obj.id
            self._frames[obj.id] = frame
        sx, sy = scene.workspace.size_x, scene.workspace.size_y
        # The table top: larger than the workspace, its surface at z = 0.
        anchored = {
            "table": (Box(sx + 1.0, sy + 1.0, _SLAB_M), [0, 0, -_SLAB_M / 2]),
        }
        # Walls just outside the workspace edges: an object touching one leaves the workspace.
        big = max(sx, sy) + 2 * _SLAB_M + 1.0
        z = _WALL_HEIGHT_M / 2 - 0.01
        anchored["wall:left"] = (Box(_SLAB_M, big, _WALL_HEIGHT_M), [-sx / 2 - _SLAB_M / 2, 0, z])
        anchored["wall:right"] = (Box(_SLAB_M, big, _WALL_HEIGHT_M), [sx / 2 + _SLAB_M / 2, 0, z])
        anchored["wall:front"] = (Box(big, _SLAB_M, _WALL_HEIGHT_M), [0, -sy / 2 - _SLAB_M / 2, z])
        anchored["wall:back"] = (Box(big, _SLAB_M, _WALL_HEIGHT_M), [0, sy / 2 + _SLAB_M / 2, z])
        for name, (shape, p) in anchored.items():
            gid = sg.RegisterAnchoredGeometry(src, GeometryInstance(RigidTransform(p), shape, name))
            sg.AssignRole(src, gid, ProximityProperties())
            self._names[gid] = name
        self._scene_graph = sg
        self._source = src
        self._context = sg.CreateDefaultContext()

    def distances(self, scene: Scene, *, max_distance: float = QUERY_DISTANCE_M):
        """Signed distances of every geometry pair closer than max_distance, in ``scene``."""
        from pydrake.geometry import FramePoseVector

        if twin_key(scene) != self.key:
            raise ValueError("this geometry twin was built for another set of objects")
        poses = FramePoseVector()
        for obj in scene.objects:
            poses.set_value(self._frames[obj.id], object_pose(scene, obj))
        self._scene_graph.get_source_pose_port(self._source).FixValue(self._context, poses)
        query = self._scene_graph.get_query_output_port().Eval(self._context)
        out = []
        for r in query.ComputeSignedDistancePairwiseClosestPoints(max_distance):
            a, b = self._names[r.id_A], self._names[r.id_B]
            if a > b:
                a, b = b, a
            out.append(PairDistance(a, b, float(r.distance)))
        return out


def twin_key(scene: Scene) -> tuple:
    """What a geometry twin depends on: the workspace and each object's id, shape and size."""
    ws = (scene.workspace.size_x, scene.workspace.size_y)
    return ws, tuple((o.id, o.shape, tuple(o.size), o.container and o.wall) for o in scene.objects)


class GeometryTwinCache:
    """The last few geometry twins, so that repeated checks of a scene build nothing."""

    def __init__(self, size: int = _CACHE_SIZE):
        self._size = size
        self._twins: OrderedDict[tuple, GeometryTwin] = OrderedDict()
        # Twins built so far (for benchmarks and tests of the reuse).
        self.builds = 0

    def get(self, scene: Scene) -> GeometryTwin:
        key = twin_key(scene)
        twin = self._twins.get(key)
        if twin is None:
            twin = GeometryTwin(scene)
            self.builds += 1
            self._twins[key] = twin
            while len(self._twins) > self._size:
                self._twins.popitem(last=False)
        self._twins.move_to_end(key)
        return twin


def _at(o: ObjectState) -> str:
    return f"{o.id} at ({o.pose.x:.2f}, {o.pose.y:.2f})"


def _cm(d: float) -> str:
    return f"{abs(d) * 100:.1f} cm"


def _support_problems(after: Scene, obj: ObjectState, pair: dict) -> list[str]:
    if not after.has(obj.on):
        return [f"{obj.id} is put on unknown object '{obj.on}'"]
    sup = after.get(obj.on)
    if not sup.is_stackable:
        return [
            f"{obj.id} is put on {sup.id}, which is neither a support (a plate, bowl, tray) "
            "nor a flat-topped object to stack on"
        ]
    centre = np.array([obj.pose.x, obj.pose.y])
    fp = sup.footprint()
    if not point_in_polygon(centre, fp):
        off = math.hypot(obj.pose.x - sup.pose.x, obj.pose.y - sup.pose.y)
        return [
            f"{_at(obj)} is put on {_at(sup)} but its centre is not over it "
            f"({off:.2f} m from the support's centre; put it within "
            f"{min(sup.length, sup.width) / 2:.2f} m of ({sup.pose.x:.2f}, {sup.pose.y:.2f}))"
        ]
    inside = all(point_in_polygon(p, fp, margin=1e-6) for p in obj.footprint())
    big_o, small_o = sorted(obj.size[:2], reverse=True)
    big_s, small_s = sorted(sup.size[:2], reverse=True)
    if not inside and (big_o > SUPPORT_OVERSIZE * big_s or small_o > SUPPORT_OVERSIZE * small_s):
        return [
            f"{obj.id} ({big_o:.2f} x {small_o:.2f} m) does not fit on {sup.id} "
            f"({big_s:.2f} x {small_s:.2f} m): put it on a larger support or beside {sup.id}"
        ]
    d = pair.get(tuple(sorted((obj.id, sup.id))))
    if d is None or d > REST_TOLERANCE_M:
        gap = "more than 5 cm" if d is None else _cm(d)
        return [f"{obj.id} does not rest on {sup.id}: it floats {gap} above it"]
    if d < -REST_TOLERANCE_M:
        return [f"{obj.id} sinks {_cm(d)} into {sup.id}"]
    return []


def geometry_problems(
    after: Scene,
    *,
    moved: Iterable[str],
    twin: GeometryTwin,
    clearance_m: float = DEFAULT_CLEARANCE_M,
) -> tuple[list[str], float | None]:
    """What is physically wrong with ``after`` for the moved objects, in words.

    Args:
        after: The proposed scene.
        moved: Ids of the objects the step moves (only pairs with one of them are judged,
            so a crowded initial scene does not block an unrelated move).
        twin: A geometry twin for the scene's objects.
        clearance_m: Least distance between objects that do not rest on one another.

    Returns:
        The problems (empty when none) and the least clearance between the moved objects
        and any other object that is not their support (None when nothing is within 5 cm).
    """
    moved = set(moved)
    pair: dict[tuple[str, str], float] = {}
    for p in twin.distances(after):  # a container's walls and floor: the nearest counts
        pair[(p.a, p.b)] = min(p.distance, pair.get((p.a, p.b), math.inf))
    problems: list[str] = []
    least: float | None = None
    for (a, b), d in sorted(pair.items(), key=lambda kv: kv[1]):
        if a not in moved and b not in moved:
            continue
        if a == "table" or b == "table":
            obj = after.get(b if a == "table" else a)
            if obj.on is None and d < -PENETRATION_TOLERANCE_M:
                problems.append(f"{_at(obj)} sinks {_cm(d)} into the table")
            continue
        if a.startswith("wall:") or b.startswith("wall:"):
            wall, oid = (a, b) if a.startswith("wall:") else (b, a)
            if d < -WORKSPACE_TOLERANCE:
                obj = after.get(oid)
                side = _WALL_WORDS[wall.split(":", 1)[1]]
                problems.append(
                    f"{_at(obj)} sticks out of the workspace's {side} edge by {_cm(d)}; "
                    f"the workspace spans x +-{after.workspace.size_x / 2:.2f}, "
                    f"y +-{after.workspace.size_y / 2:.2f} m"
                )
            continue
        oa, ob = after.get(a), after.get(b)
        if oa.on == ob.id or ob.on == oa.id:
            continue  # a resting pair: judged by the support check below
        least = d if least is None else min(least, d)
        mover, other = (oa, ob) if oa.id in moved else (ob, oa)
        if d < 0:
            problems.append(
                f"{_at(mover)} interpenetrates {_at(other)} by {_cm(d)}; "
                f"move it at least {_cm(-d + clearance_m)} away from {other.id}"
            )
        elif d < clearance_m:
            problems.append(
                f"{_at(mover)} is only {d * 1000:.1f} mm from {other.id} (needs "
                f"{clearance_m * 1000:.0f} mm clearance); move it {_cm(clearance_m - d)} "
                f"farther from {other.id}"
            )
    for obj in after.objects:
        if obj.on is None:
            continue
        # Judge an object that moved, or whose support moved from under it.
        if obj.id in moved or obj.on in moved:
            problems.extend(_support_problems(after, obj, pair))
    return problems, least
