"""The scene model of docs/spec.md: objects on a tabletop, in the table frame T.

Files store yaw in degrees; code uses radians. Everything here is a frozen value:
a changed scene is a new ``Scene``.
"""

from __future__ import annotations

import math
import os
import re
import tempfile
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from twin.errors import SceneError
from twin.geometry import intersection_area, polygon_area, rectangle
from twin.input_limits import quote, read_yaml_file
from twin.materials import object_mass

SHAPES = ("box", "cylinder", "ellipsoid")
_ID_RE = re.compile(r"^[a-z0-9_]+$")

# Tolerance of SPEC validity: a footprint may stick out of the workspace by this much.
WORKSPACE_TOLERANCE = 0.005
# SPEC: two footprints overlap when they share more than this fraction of the smaller one.
OVERLAP_FRACTION = 0.02
# SPEC 3D: an object's `z` matches the top of what it rests on within this, metres.
Z_TOLERANCE = 0.005
# SPEC: a container's wall and floor thickness when the scene gives none, metres.
DEFAULT_WALL = 0.005
# Shapes with a flat top: stackable unless marked `stackable: false` (SPEC).
FLAT_TOP_SHAPES = ("box", "cylinder")
# The largest Coulomb coefficient a scene may give an object (SPEC: 0..1.5).
MAX_FRICTION = 1.5


@dataclass(frozen=True)
class Pose2:
    """A planar pose in the table frame T."""

    # Position along T's +x (to the person's right), metres.
    x: float
    # Position along T's +y (away from the person, towards the robot), metres.
    y: float
    # Rotation about T's +z, radians.
    yaw: float = 0.0

    @property
    def yaw_deg(self) -> float:
        return math.degrees(self.yaw)

    def to_list(self) -> list[float]:
        """The file form [x, y, yaw_deg], rounded to 0.1 mm and 0.01 deg."""
        return [round(self.x, 4), round(self.y, 4), round(self.yaw_deg, 2)]

    @staticmethod
    def from_list(values: Iterable[float]) -> Pose2:
        x, y, yaw_deg = (float(v) for v in values)
        return Pose2(x, y, math.radians(yaw_deg))


@dataclass(frozen=True)
class ObjectState:
    """One tabletop object: what it is, how big, where."""

    # Unique id, [a-z0-9_]+.
    id: str
    # The noun language uses for it ("potato" for potato_1 and potato_2).
    label: str
    # One of SHAPES.
    shape: str
    # (length along the object's x, width along its y, height), metres.
    size: tuple[float, float, float]
    # Pose of the object's centre in T.
    pose: Pose2
    # Whether other objects may rest on or in it (plate, bowl, tray, box).
    support: bool = False
    # Id of the support it rests on, or None when it stands on the table.
    on: str | None = None
    # Display colour, r g b in 0..1.
    color: tuple[float, float, float] | None = None
    # Mass in kg (None: the default of its label, see twin.objects.MATERIALS).
    mass: float | None = None
    # Coulomb friction coefficient of its surface, 0..1.5 (None: its label's default).
    friction: float | None = None
    # A catalog model name, when one exists.
    model: str | None = None
    # Height of the object's bottom above the table surface, metres (the top of what it
    # rests on; 0 on the table).
    z: float = 0.0
    # Whether others may rest on it; None: the SPEC default (a support, or a box or an
    # upright cylinder). Read it through ``is_stackable``.
    stackable: bool | None = None
    # A support with walls (bowl, box, mug): what goes in must fit inside its footprint.
    container: bool = False
    # SPEC: a container's wall and floor thickness, metres.
    wall: float = DEFAULT_WALL

    @property
    def is_stackable(self) -> bool:
        """SPEC: a support, or a box/cylinder not marked ``stackable: false``."""
        if self.support:
            return True
        if self.stackable is not None:
            return self.stackable
        return self.shape in FLAT_TOP_SHAPES

    @property
    def top(self) -> float:
        """Height of the object's top above the table, metres."""
        return self.z + self.size[2]

    @property
    def rest_height(self) -> float:
        """Height above its bottom where what rests on it stands: a container's floor
        (its `wall`, SPEC), else its top."""
        return self.wall if self.container else self.size[2]

    @property
    def floor(self) -> float:
        """Height above the table where what rests on it stands (``rest_height`` up)."""
        return self.z + self.rest_height

    @property
    def length(self) -> float:
        return self.size[0]

    @property
    def width(self) -> float:
        return self.size[1]

    @property
    def height(self) -> float:
        return self.size[2]

    def footprint(self):
        """Corners (4x2) of the SPEC footprint rectangle."""
        return rectangle(self.pose.x, self.pose.y, self.size[0], self.size[1], self.pose.yaw)

    @property
    def footprint_area(self) -> float:
        return self.size[0] * self.size[1]

    def moved(self, pose: Pose2, *, on: str | None = None, z: float | None = None) -> ObjectState:
        """This object at another pose (and support).

        Without ``z`` it stands on the table when ``on`` is None; on something, ``Scene.replaced``
        sets ``z`` to the top of what it rests on.
        """
        if z is None:
            z = 0.0 if on is None else self.z
        return replace(self, pose=pose, on=on, z=float(z))

    def estimated_mass(self) -> float:
        """Mass in kg: the given one, or its label's density (``twin.materials``)."""
        return object_mass(self)

    def to_state(self) -> dict[str, Any]:
        """The SPEC plan-result `state` entry."""
        return {
            "id": self.id,
            "label": self.label,
            "shape": self.shape,
            "size": [round(v, 4) for v in self.size],
            "pose": self.pose.to_list(),
            "z": round(self.z, 4),
            "on": self.on,
        }

    def to_yaml(self) -> dict[str, Any]:
        """The SPEC scene-file entry."""
        d: dict[str, Any] = {
            "id": self.id,
            "label": self.label,
            "shape": self.shape,
            "size": [round(v, 4) for v in self.size],
            "pose": self.pose.to_list(),
        }
        if self.support:
            d["support"] = True
        if self.container:
            d["container"] = True
            if self.wall != DEFAULT_WALL:
                d["wall"] = self.wall
        if self.stackable is not None:
            d["stackable"] = self.stackable
        if self.z != 0.0:
            d["z"] = round(self.z, 4)
        if self.on is not None:
            d["on"] = self.on
        if self.color is not None:
            d["color"] = [round(c, 3) for c in self.color]
        if self.mass is not None:
            d["mass"] = self.mass
        if self.friction is not None:
            d["friction"] = self.friction
        if self.model is not None:
            d["model"] = self.model
        return d


@dataclass(frozen=True)
class Workspace:
    """The usable tabletop rectangle, centred on T's origin."""

    # Extent along x, metres.
    size_x: float = 0.70
    # Extent along y, metres.
    size_y: float = 0.50

    def corners(self):
        return rectangle(0.0, 0.0, self.size_x, self.size_y, 0.0)

    def contains(self, obj: ObjectState, *, tolerance: float = WORKSPACE_TOLERANCE) -> bool:
        """Whether obj's footprint lies inside, within tolerance."""
        fp = obj.footprint()
        hx, hy = self.size_x / 2 + tolerance, self.size_y / 2 + tolerance
        return bool((abs(fp[:, 0]) <= hx + 1e-12).all() and (abs(fp[:, 1]) <= hy + 1e-12).all())


@dataclass(frozen=True)
class Scene:
    """A whole tabletop: the workspace and every object on it."""

    # A short name for the scene.
    name: str
    # The usable tabletop.
    workspace: Workspace
    # The objects, in file order.
    objects: tuple[ObjectState, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        object.__setattr__(self, "objects", tuple(self.objects))
        # A resting object at z 0 has no stated height: it sits at the top of its chain.
        if any(o.on is not None and o.z == 0.0 for o in self.objects):
            object.__setattr__(
                self,
                "objects",
                tuple(
                    replace(o, z=self.base_height(o)) if o.on is not None and o.z == 0.0 else o
                    for o in self.objects
                ),
            )

    @property
    def ids(self) -> list[str]:
        return [o.id for o in self.objects]

    def get(self, object_id: str) -> ObjectState:
        """The object with this id; SceneError naming the known ids otherwise."""
        for o in self.objects:
            if o.id == object_id:
                return o
        raise SceneError(
            f"unknown object '{object_id}'; the scene has: {', '.join(self.ids) or 'nothing'}"
        )

    def has(self, object_id: str) -> bool:
        return any(o.id == object_id for o in self.objects)

    def with_label(self, label: str) -> list[ObjectState]:
        """Objects whose label (or id) is this word."""
        return [o for o in self.objects if o.label == label or o.id == label]

    def replaced(self, *objs: ObjectState) -> Scene:
        """This scene with the given objects (matched by id) replaced."""
        new = {o.id: o for o in objs}
        unknown = set(new) - set(self.ids)
        if unknown:
            raise SceneError(f"cannot replace unknown objects: {', '.join(sorted(unknown))}")
        return replace(self, objects=tuple(new.get(o.id, o) for o in self.objects)).settled()

    def base_height(self, obj: ObjectState) -> float:
        """Height above the table of obj's bottom: the top of the `on` chain below it (a
        container's floor, SPEC), or its own `z` when it rests on nothing."""
        height, seen, cur = 0.0, {obj.id}, obj
        while cur.on is not None and cur.on not in seen and self.has(cur.on):
            seen.add(cur.on)
            cur = self.get(cur.on)
            height += cur.rest_height
        return height + cur.z

    def settled(self) -> Scene:
        """This scene with every resting object's `z` at the top of its `on` chain."""
        changed = []
        for o in self.objects:
            if o.on is None:
                continue
            z = self.base_height(o)
            if abs(z - o.z) > 1e-9:
                changed.append(replace(o, z=z))
        if not changed:
            return self
        new = {o.id: o for o in changed}
        return replace(self, objects=tuple(new.get(o.id, o) for o in self.objects))

    def chain_below(self, obj: ObjectState) -> list[ObjectState]:
        """What obj rests on, then what that rests on, down to the table (cycle-safe)."""
        out, seen, cur = [], {obj.id}, obj
        while cur.on is not None and cur.on not in seen and self.has(cur.on):
            seen.add(cur.on)
            cur = self.get(cur.on)
            out.append(cur)
        return out

    def resting_on(self, obj_id: str) -> list[ObjectState]:
        """The objects that rest directly on obj_id."""
        return [o for o in self.objects if o.on == obj_id]

    def to_state(self) -> list[dict[str, Any]]:
        """The SPEC `state` list: every object."""
        return [o.to_state() for o in self.objects]

    def to_yaml(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "workspace": {"size": [self.workspace.size_x, self.workspace.size_y]},
            "objects": [o.to_yaml() for o in self.objects],
        }


def overlaps(a: ObjectState, b: ObjectState) -> bool:
    """SPEC overlap: intersection above 2% of the smaller footprint."""
    smaller = min(polygon_area(a.footprint()), polygon_area(b.footprint()))
    return intersection_area(a.footprint(), b.footprint()) > OVERLAP_FRACTION * smaller


def rests_on(scene: Scene, a: ObjectState, b: ObjectState) -> bool:
    """Whether one of a, b rests on the other, directly or through a chain of `on`."""
    if a.on == b.id or b.on == a.id:
        return True
    return any(o.id == b.id for o in scene.chain_below(a)) or any(
        o.id == a.id for o in scene.chain_below(b)
    )


# --- parsing ---------------------------------------------------------------------------------


def _where(source: str, obj_id: str | None, fld: str | None) -> str:
    parts = [source]
    if obj_id is not None:
        parts.append(f"object '{obj_id}'")
    if fld is not None:
        parts.append(f"field '{fld}'")
    return ": ".join(parts)


def _numbers(value: Any, n: int, where: str, what: str) -> list[float]:
    if not isinstance(value, list | tuple) or len(value) != n:
        raise SceneError(f"{where}: must be {what} ({n} numbers), got {quote(value)}")
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise SceneError(f"{where}: must be {what} ({n} finite numbers), got {quote(value)}")
        out.append(float(v))
    return out


# What a tabletop object can measure, in metres: beyond these a size is in the wrong unit
# (millimetres read as metres) or not an object the cell can handle.
MIN_OBJECT_SIZE_M = 0.002
# A real object may be thinner than that in height when it lies flat: a sheet of paper
# (0.1 mm), a placemat, a drawing under the crayons. It cannot be picked (the RG2's
# fingertips need a side to grip: motion.grasp.fit_problem says so) but it is a support or
# an obstacle like any other object.
MIN_SHEET_THICKNESS_M = 0.00005
MAX_OBJECT_FOOTPRINT_M = 1.0
MAX_OBJECT_HEIGHT_M = 1.0
# A yaw beyond this many degrees is garbage, not an angle to normalise.
MAX_YAW_DEG = 3600.0


def _check_size(size: list[float], where: str) -> None:
    length, width, height = size
    if min(length, width) < MIN_OBJECT_SIZE_M:
        raise SceneError(
            f"{where}: {min(length, width):g} m is smaller than {MIN_OBJECT_SIZE_M * 1000:g} mm "
            f"across; sizes are in metres [length, width, height], got {size}"
        )
    if height < MIN_SHEET_THICKNESS_M:
        raise SceneError(
            f"{where}: {height:g} m is thinner than a sheet of paper "
            f"({MIN_SHEET_THICKNESS_M * 1000:g} mm); sizes are in metres "
            f"[length, width, height], got {size}"
        )
    if max(length, width) > MAX_OBJECT_FOOTPRINT_M:
        raise SceneError(
            f"{where}: {max(length, width):g} m across is larger than a tabletop object "
            f"(at most {MAX_OBJECT_FOOTPRINT_M:g} m); sizes are in metres, got {size}"
        )
    if height > MAX_OBJECT_HEIGHT_M:
        raise SceneError(
            f"{where}: {height:g} m tall is taller than the cell can handle (at most "
            f"{MAX_OBJECT_HEIGHT_M:g} m); sizes are in metres [length, width, height], got {size}"
        )


def _normalised_yaw_deg(yaw_deg: float, where: str) -> float:
    """The yaw in (-180, 180] degrees; SceneError for an absurd one."""
    if abs(yaw_deg) > MAX_YAW_DEG:
        raise SceneError(
            f"{where}: yaw {yaw_deg:.6g} deg is not an angle (use degrees, e.g. -180..180)"
        )
    return -((180.0 - yaw_deg) % 360.0 - 180.0)


def object_from_dict(d: Any, *, source: str = "scene", index: int = 0) -> ObjectState:
    """An ObjectState from a SPEC scene-file entry; SceneError naming the field otherwise."""
    if not isinstance(d, Mapping):
        raise SceneError(f"{source}: objects[{index}] must be a mapping, got {quote(d)}")
    # YAML 1.1 (PyYAML) reads a bare `on:` key as the boolean True.
    d = {("on" if k is True else k): v for k, v in d.items()}
    oid = d.get("id")
    if oid is not None and not isinstance(oid, str):
        kind = "number" if isinstance(oid, int | float) else type(oid).__name__
        raise SceneError(
            f"{_where(source, None, 'id')}: objects[{index}] id must be a string of [a-z0-9_]+, "
            f'got {quote(oid)}, which YAML reads as a {kind}; quote it: id: "{oid}"'
        )
    if not isinstance(oid, str) or not _ID_RE.match(oid):
        raise SceneError(
            f"{_where(source, None, 'id')}: objects[{index}] needs an id of [a-z0-9_]+, got {quote(oid)}"
        )
    known = {"id", "label", "shape", "size", "pose", "support", "on", "color", "mass", "model"}
    known |= {"friction", "z", "stackable", "container", "wall"}
    extra = set(d) - known
    if extra:
        raise SceneError(
            f"{_where(source, oid, None)}: unknown field(s) {', '.join(sorted(map(str, extra)))}; "
            f"known fields are {', '.join(sorted(known))}"
        )
    label = d.get("label", oid)
    if not isinstance(label, str) or not label.strip():
        raise SceneError(f"{_where(source, oid, 'label')}: must be a non-empty word")
    shape = d.get("shape")
    if shape not in SHAPES:
        raise SceneError(
            f"{_where(source, oid, 'shape')}: unknown shape {quote(shape)}; use one of {', '.join(SHAPES)}"
        )
    size = _numbers(d.get("size"), 3, _where(source, oid, "size"), "[length, width, height]")
    if any(s <= 0 for s in size):
        raise SceneError(f"{_where(source, oid, 'size')}: sizes must be positive, got {size}")
    _check_size(size, _where(source, oid, "size"))
    pose = _numbers(d.get("pose"), 3, _where(source, oid, "pose"), "[x, y, yaw_deg]")
    pose[2] = _normalised_yaw_deg(pose[2], _where(source, oid, "pose"))
    support = d.get("support", False)
    if not isinstance(support, bool):
        raise SceneError(f"{_where(source, oid, 'support')}: must be true or false")
    on = d.get("on")
    if on is not None and not isinstance(on, str):
        raise SceneError(f"{_where(source, oid, 'on')}: must be an object id or null")
    color = d.get("color")
    if color is not None:
        color = _numbers(color, 3, _where(source, oid, "color"), "[r, g, b]")
        if any(c < 0 or c > 1 for c in color):
            raise SceneError(f"{_where(source, oid, 'color')}: components must lie in 0..1")
        color = tuple(color)
    mass = d.get("mass")
    if mass is not None:
        if isinstance(mass, bool) or not isinstance(mass, int | float) or not mass > 0:
            raise SceneError(f"{_where(source, oid, 'mass')}: must be a positive number of kg")
        mass = float(mass)
    friction = d.get("friction")
    if friction is not None:
        if (
            isinstance(friction, bool)
            or not isinstance(friction, int | float)
            or not 0 <= friction <= MAX_FRICTION
        ):
            raise SceneError(
                f"{_where(source, oid, 'friction')}: must be a Coulomb coefficient in "
                f"0..{MAX_FRICTION}, got {friction!r}"
            )
        friction = float(friction)
    model = d.get("model")
    if model is not None and not isinstance(model, str):
        raise SceneError(f"{_where(source, oid, 'model')}: must be a catalog name")
    z = d.get("z", 0.0)
    if isinstance(z, bool) or not isinstance(z, int | float) or not math.isfinite(z) or z < 0:
        raise SceneError(
            f"{_where(source, oid, 'z')}: must be a height >= 0 in metres, got {quote(z)}"
        )
    stackable = d.get("stackable")
    if stackable is not None and not isinstance(stackable, bool):
        raise SceneError(f"{_where(source, oid, 'stackable')}: must be true or false")
    container = d.get("container", False)
    if not isinstance(container, bool):
        raise SceneError(f"{_where(source, oid, 'container')}: must be true or false")
    # A container is a support with walls.
    support = support or container
    wall = d.get("wall", DEFAULT_WALL)
    if "wall" in d and (
        isinstance(wall, bool)
        or not isinstance(wall, int | float)
        or not 0 < wall < min(size[0] / 2, size[1] / 2, size[2])
    ):
        raise SceneError(
            f"{_where(source, oid, 'wall')}: must be the wall thickness in metres, above 0, "
            f"under half the length and width and under the height, got {wall!r}"
        )
    return ObjectState(
        id=oid,
        label=label.strip(),
        shape=shape,
        size=tuple(size),
        pose=Pose2.from_list(pose),
        support=support,
        on=on,
        color=color,
        mass=mass,
        friction=friction,
        model=model,
        z=float(z),
        stackable=stackable,
        container=container,
        wall=float(wall),
    )


def validate_scene(scene: Scene, *, source: str = "scene") -> None:
    """Raise SceneError naming the object when the scene breaks a SPEC rule.

    Checks: unique ids, `on` names a support, footprints inside the workspace, no overlaps
    between objects that do not rest on one another.
    """
    seen: set[str] = set()
    for o in scene.objects:
        if o.id in seen:
            raise SceneError(f"{_where(source, o.id, 'id')}: duplicate id")
        seen.add(o.id)
    for o in scene.objects:
        if o.on is not None:
            if o.on not in seen:
                raise SceneError(f"{_where(source, o.id, 'on')}: names unknown object '{o.on}'")
            below = scene.get(o.on)
            if not below.is_stackable:
                raise SceneError(
                    f"{_where(source, o.id, 'on')}: nothing can rest on '{o.on}' (a "
                    f"{below.shape} that is not stackable; set support: true or stackable: true)"
                )
            if any(b.id == o.id for b in scene.chain_below(o)) or o.on == o.id:
                raise SceneError(f"{_where(source, o.id, 'on')}: the `on` chain loops back to it")
            if abs(o.z - scene.base_height(o)) > Z_TOLERANCE and not _on_floor(o, below):
                raise SceneError(
                    f"{_where(source, o.id, 'z')}: z {o.z:.3f} m is not the top of '{o.on}' "
                    f"({scene.base_height(o):.3f} m); fix z or leave it out"
                )
        ws = scene.workspace
        l, w = o.size[0], o.size[1]
        if not ((l <= ws.size_x and w <= ws.size_y) or (w <= ws.size_x and l <= ws.size_y)):
            raise SceneError(
                f"{_where(source, o.id, 'size')}: {l:g} x {w:g} m does not fit the "
                f"{ws.size_x:.2f} x {ws.size_y:.2f} m workspace; sizes are in metres"
            )
        if not scene.workspace.contains(o):
            raise SceneError(
                f"{_where(source, o.id, 'pose')}: footprint at ({o.pose.x:.3f}, {o.pose.y:.3f}) "
                f"leaves the {scene.workspace.size_x:.2f} x {scene.workspace.size_y:.2f} m workspace"
            )
    objs = scene.objects
    for i, a in enumerate(objs):
        for b in objs[i + 1 :]:
            if rests_on(scene, a, b):
                continue
            if overlaps(a, b):
                raise SceneError(
                    f"{_where(source, a.id, 'pose')}: overlaps '{b.id}'; move one of them "
                    f"or set 'on' if it rests on the other"
                )


def _on_floor(o: ObjectState, container: ObjectState) -> bool:
    """SPEC: contents of a container rest between its floor (z + wall) and its rim."""
    return container.container and (
        container.z + container.wall - Z_TOLERANCE <= o.z <= container.top + Z_TOLERANCE
    )


def scene_from_dict(data: Any, *, source: str = "scene", validate: bool = True) -> Scene:
    """A Scene from the SPEC YAML structure; SceneError naming file, object and field."""
    if not isinstance(data, Mapping):
        raise SceneError(
            f"{source}: a scene file must be a mapping with 'objects' (format: docs/spec.md), got {quote(data)}"
        )
    name = data.get("name", Path(source).stem)
    ws = data.get("workspace", {"size": [0.70, 0.50]})
    if not isinstance(ws, Mapping):
        raise SceneError(f"{_where(source, None, 'workspace')}: must be {{size: [x, y]}}")
    sx, sy = _numbers(ws.get("size"), 2, _where(source, None, "workspace.size"), "[x, y]")
    if sx <= 0 or sy <= 0:
        raise SceneError(f"{_where(source, None, 'workspace.size')}: must be positive")
    raw = data.get("objects")
    if not isinstance(raw, list):
        raise SceneError(f"{_where(source, None, 'objects')}: must be a list of objects")
    objects = tuple(object_from_dict(d, source=source, index=i) for i, d in enumerate(raw))
    scene = Scene(name=str(name), workspace=Workspace(sx, sy), objects=objects)
    # An object that rests on another without a stated z sits at the top of the chain.
    given_z = {d.get("id") for d in raw if isinstance(d, Mapping) and "z" in d}
    scene = Scene(
        name=scene.name,
        workspace=scene.workspace,
        objects=tuple(
            o if o.id in given_z or o.on is None else replace(o, z=scene.base_height(o))
            for o in scene.objects
        ),
    )
    if validate:
        validate_scene(scene, source=source)
    return scene


def read_yaml(path: str | os.PathLike, *, what: str, error: type[Exception] = SceneError) -> Any:
    """A YAML file's data; ``error`` naming the file (and ``what`` it is) when it cannot be
    read or parsed, or breaks the bounds of ``twin.input_limits`` (size, depth, aliases)."""
    return read_yaml_file(path, what=what, error=error)


def load_scene(path: str | os.PathLike, *, validate: bool = True) -> Scene:
    """Load a SPEC scene YAML file.

    Raises:
        SceneError: the file is missing, not YAML, or breaks the SPEC; the message names
            the file, the object and the field.
    """
    data = read_yaml(path, what="scene file")
    return scene_from_dict(data, source=str(path), validate=validate)


def dump_scene(scene: Scene) -> str:
    """The SPEC YAML text of a scene."""
    return yaml.safe_dump(scene.to_yaml(), sort_keys=False, default_flow_style=None)


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_atomically(path: str | os.PathLike, text: str) -> None:
    """Write text to path so that a crash leaves either the old or the new file.

    The file gets the permissions a plain ``open`` would give it (0666 less the umask), not
    the temporary file's 0600.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def save_scene(scene: Scene, path: str | os.PathLike) -> None:
    """Write a scene as SPEC YAML, atomically."""
    write_atomically(path, dump_scene(scene))
