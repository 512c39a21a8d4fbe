"""A remembered arrangement: a whole table as it stood at one time, a first-class memory.

An arrangement is what "like last time", "put it back" and "where it belongs" refer to: every
object's pose, the support or container it rested on, the day it was recorded, an optional
name ("work mode", "sunday brunch") and where it came from (a scene file, a demonstration,
the final table of a run that the robot carried out and verified).

File format (``<id>.yaml`` in the experience memory, beside the experiences)::

    kind: arrangement
    id: desk_work_mode
    name: work mode                  # optional: what a person calls it
    recorded: 2026-12-14             # the day it stood so (YYYY-MM-DD)
    created: "2026-12-14T17:02:00Z"  # ISO 8601, UTC: when it was recorded
    source: human                    # human (a scene file, a demonstration) | robot (a run)
    origin: scenes/desk_mem_1.yaml   # the scene file or run it came from
    workspace: {size: [0.8, 0.55]}
    objects: [...]                   # SPEC scene objects, pose, z and on included
"""

from __future__ import annotations

import datetime as _dt
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from twin.errors import ConfigError
from twin.scene import ObjectState, Scene, Workspace, load_scene, object_from_dict, read_yaml

KIND = "arrangement"
SOURCES = ("human", "robot")
_ID_RE = re.compile(r"^[a-z0-9_]+$")
_DAY_RE = re.compile(r"^\d{4}-\d{2}-\d{2}$")


@dataclass(frozen=True)
class Arrangement:
    """A whole table as it stood at one time."""

    # Unique id, also the file name stem.
    id: str
    # The objects as they stood (SPEC objects with pose, z and on).
    objects: tuple[ObjectState, ...]
    # The day it stood so, YYYY-MM-DD ("" when unknown).
    recorded: str = ""
    # What a person calls it ("work mode"), or None.
    name: str | None = None
    # human (a scene file, a demonstration) or robot (the final table of a verified run).
    source: str = "human"
    # ISO 8601 time of recording, UTC.
    created: str = ""
    # The scene file or run it came from.
    origin: str = ""
    # The workspace's x and y size, metres.
    workspace: tuple[float, float] = (0.70, 0.50)

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(o.id for o in self.objects)

    def has(self, object_id: str) -> bool:
        return any(o.id == object_id for o in self.objects)

    def get(self, object_id: str) -> ObjectState:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def scene(self) -> Scene:
        """The arrangement as a Scene (for relations and pictures)."""
        return Scene(name=self.id, workspace=Workspace(*self.workspace), objects=self.objects)

    def day(self) -> _dt.date | None:
        """The recorded day, or None."""
        try:
            return _dt.date.fromisoformat(self.recorded) if self.recorded else None
        except ValueError:
            return None

    def title(self) -> str:
        """How the reading names it: 'work mode' of 2026-12-14."""
        when = f" of {self.recorded}" if self.recorded else ""
        return f"'{self.name}'{when}" if self.name else f"the table{when}"

    def to_yaml(self) -> dict[str, Any]:
        d: dict[str, Any] = {"kind": KIND, "id": self.id}
        if self.name:
            d["name"] = self.name
        d["recorded"] = self.recorded
        d["created"] = self.created
        d["source"] = self.source
        d["origin"] = self.origin
        d["workspace"] = {"size": list(self.workspace)}
        d["objects"] = [o.to_yaml() for o in self.objects]
        return d


def is_arrangement_data(data: Any) -> bool:
    """Whether a parsed memory file holds an arrangement (``kind: arrangement``)."""
    return isinstance(data, Mapping) and data.get("kind") == KIND


def _day_text(value: Any, *, source: str, field: str = "recorded") -> str:
    if value is None or value == "":
        return ""
    if isinstance(value, _dt.datetime):
        return value.date().isoformat()
    if isinstance(value, _dt.date):
        return value.isoformat()
    if isinstance(value, str) and _DAY_RE.match(value.strip()):
        try:
            return _dt.date.fromisoformat(value.strip()).isoformat()
        except ValueError:
            pass
    raise ConfigError(f"{source}: {field} must be a day YYYY-MM-DD, got {value!r}")


def arrangement_from_dict(data: Any, *, source: str = "arrangement") -> Arrangement:
    """An Arrangement from its YAML structure; ConfigError naming the field otherwise."""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{source}: an arrangement is a mapping with id and objects")
    aid = data.get("id")
    if not isinstance(aid, str) or not _ID_RE.match(aid):
        raise ConfigError(f"{source}: id must be [a-z0-9_]+, got {aid!r}")
    raw = data.get("objects")
    if not isinstance(raw, list) or not raw:
        raise ConfigError(f"{source}: objects must be a non-empty list of SPEC objects")
    try:
        objects = tuple(object_from_dict(d, source=source, index=i) for i, d in enumerate(raw))
    except ConfigError:
        raise
    except Exception as e:  # SceneError: the arrangement's error
        raise ConfigError(str(e)) from None
    name = data.get("name")
    if name is not None and (not isinstance(name, str) or not name.strip()):
        raise ConfigError(f"{source}: name must be text")
    src = data.get("source", "human")
    if src not in SOURCES:
        raise ConfigError(f"{source}: source must be one of {', '.join(SOURCES)}, got {src!r}")
    ws = data.get("workspace") or {"size": [0.70, 0.50]}
    size = ws.get("size") if isinstance(ws, Mapping) else None
    if not isinstance(size, list) or len(size) != 2:
        raise ConfigError(f"{source}: workspace must be {{size: [x, y]}}")
    created = data.get("created", "")
    if isinstance(created, _dt.datetime | _dt.date):
        created = created.isoformat()
    return Arrangement(
        id=aid,
        objects=objects,
        recorded=_day_text(data.get("recorded"), source=source),
        name=name.strip() if isinstance(name, str) else None,
        source=src,
        created=str(created or ""),
        origin=str(data.get("origin") or ""),
        workspace=(float(size[0]), float(size[1])),
    )


def now_iso() -> str:
    return _dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat().replace("+00:00", "Z")


def arrangement_from_scene(
    scene: Scene,
    *,
    arrangement_id: str,
    name: str | None = None,
    recorded: Any = None,
    source: str = "human",
    origin: str = "",
) -> Arrangement:
    """A scene recorded as an arrangement (today when no day is given)."""
    created = now_iso()
    day = _day_text(recorded, source=origin or scene.name) if recorded else created[:10]
    return Arrangement(
        id=arrangement_id,
        objects=tuple(scene.objects),
        recorded=day,
        name=(name.strip() or None) if isinstance(name, str) else None,
        source=source,
        created=created,
        origin=origin,
        workspace=(scene.workspace.size_x, scene.workspace.size_y),
    )


def scene_file_arrangement(
    path: Any, *, arrangement_id: str, name: str | None = None
) -> Arrangement:
    """A scene file recorded as an arrangement.

    A memory scene (one with ``recorded: YYYY-MM-DD``) may carry ``name``: what a person
    calls that arrangement ("work mode"); ``name`` given here wins. Without ``recorded`` the
    scene's ``name`` is a file name, not a person's, and the day is today.
    """
    data = read_yaml(path, what="scene file")
    scene = load_scene(path)
    memory_scene = isinstance(data, Mapping) and "recorded" in data
    file_name = data.get("name") if memory_scene else None
    return arrangement_from_scene(
        scene,
        arrangement_id=arrangement_id,
        name=name if name is not None else (file_name if isinstance(file_name, str) else None),
        recorded=data.get("recorded") if memory_scene else None,
        origin=str(path),
    )
