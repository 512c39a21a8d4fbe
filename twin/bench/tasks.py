"""Benchmark task files (docs/spec.md, "Task file"): a scene, an instruction, expectations.

A task file names its scene relative to itself and lists one ``expect`` entry per step:
``all: [[relation, a, b], ...]`` or ``any: [[[...], ...], [[...], ...]]`` (alternatives,
each a list of relations that must hold together).
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from twin.errors import ConfigError, SceneError
from twin.relations import RELATIONS, Relation, resolve
from twin.scene import Scene, load_scene, read_yaml

CATEGORIES = ("single", "multiple", "sequential")


@dataclass(frozen=True)
class Expectation:
    """What one step of a task must meet: any one of its alternatives, all relations of it."""

    # Alternatives; each a tuple of relations that must all hold. `all:` gives one.
    alternatives: tuple[tuple[Relation, ...], ...]

    def to_json(self) -> dict[str, Any]:
        if len(self.alternatives) == 1:
            return {"all": [r.to_list() for r in self.alternatives[0]]}
        return {"any": [[r.to_list() for r in alt] for alt in self.alternatives]}


@dataclass(frozen=True)
class Task:
    """One benchmark task."""

    # Unique id ("single-1").
    id: str
    # The task file.
    path: Path
    # The scene file (resolved).
    scene_path: Path
    # The scene the task starts from.
    scene: Scene
    # The instruction given to the method.
    instruction: str
    # single | multiple | sequential (or another word for extra sets).
    category: str
    # One entry per step of the instruction.
    expect: tuple[Expectation, ...]
    # Free words describing the task (phrasing kind, ...).
    tags: tuple[str, ...] = ()
    # The correct result is a refusal (SPEC: ``expect: []`` with ``expect_refusal: true``).
    expect_refusal: bool = False
    # Bystanders a correct plan may move aside to make room (SPEC "Making room"); moving
    # any other bystander is a wrong execution.
    may_move: tuple[str, ...] = ()
    # Scene files recorded as remembered arrangements, oldest first, before planning
    # (SPEC: a task's optional ``memory``), resolved.
    memory: tuple[Path, ...] = ()
    # The day "yesterday" counts from (SPEC: a task's optional ``today``), YYYY-MM-DD.
    today: str | None = None


def _relation(item: Any, *, where: str, scene: Scene) -> Relation:
    if not isinstance(item, list | tuple) or len(item) < 2:
        raise ConfigError(f"{where}: a relation is [name, object, ...], got {item!r}")
    name = item[0]
    # YAML 1.1 reads a bare `on` as the boolean True.
    if name is True:
        name = "on"
    if name not in RELATIONS:
        raise ConfigError(
            f"{where}: unknown relation {name!r}; use one of {', '.join(RELATIONS)} "
            '(quote "on" in YAML)'
        )
    args = []
    for a in item[1:]:
        if not isinstance(a, str):
            raise ConfigError(f"{where}: relation {name}: argument {a!r} must be an id or label")
        if not resolve(scene, a):
            raise ConfigError(
                f"{where}: relation {name}: no object '{a}' in scene '{scene.name}' "
                f"(ids: {', '.join(scene.ids)})"
            )
        args.append(a)
    try:
        return Relation(name, tuple(args))
    except ValueError as e:
        raise ConfigError(f"{where}: {e}") from None


def _expectation(entry: Any, *, where: str, scene: Scene) -> Expectation:
    if not isinstance(entry, Mapping) or len(entry) != 1 or next(iter(entry)) not in ("all", "any"):
        raise ConfigError(
            f"{where}: an expect entry is {{all: [...]}} or {{any: [...]}}, got {entry!r}"
        )
    kind, value = next(iter(entry.items()))
    if not isinstance(value, list) or not value:
        raise ConfigError(f"{where}: '{kind}' needs a non-empty list")
    if kind == "all":
        alts = [value]
    else:
        alts = value
        if any(not isinstance(a, list) or not a for a in alts):
            raise ConfigError(f"{where}: each 'any' alternative is a non-empty list of relations")
    return Expectation(
        tuple(
            tuple(
                _relation(r, where=f"{where}: {kind}[{i}]" if kind == "any" else where, scene=scene)
                for r in alt
            )
            for i, alt in enumerate(alts)
        )
    )


def task_from_dict(data: Any, *, path: Path) -> Task:
    """A Task from a parsed task file; ConfigError naming the file and field otherwise."""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{path}: a task file is a mapping with id, scene, instruction, expect")
    for key in ("id", "scene", "instruction", "expect"):
        if key not in data:
            raise ConfigError(f"{path}: missing field '{key}'")
    tid, instruction = data["id"], data["instruction"]
    if not isinstance(tid, str) or not tid.strip():
        raise ConfigError(f"{path}: field 'id' must be a non-empty string")
    if not isinstance(instruction, str) or not instruction.strip():
        raise ConfigError(f"{path}: field 'instruction' must be a non-empty string")
    if not isinstance(data["scene"], str):
        raise ConfigError(f"{path}: field 'scene' must be a path relative to the task file")
    scene_path = (path.parent / data["scene"]).resolve()
    try:
        scene = load_scene(scene_path)
    except SceneError as e:
        raise ConfigError(f"{path}: field 'scene': {e}") from None
    category = data.get("category", "single")
    if not isinstance(category, str):
        raise ConfigError(f"{path}: field 'category' must be a word ({', '.join(CATEGORIES)})")
    expect = data["expect"]
    expect_refusal = data.get("expect_refusal", False)
    if not isinstance(expect_refusal, bool):
        raise ConfigError(f"{path}: field 'expect_refusal' must be true or false")
    if expect_refusal and expect != []:
        raise ConfigError(f"{path}: a task with 'expect_refusal: true' has 'expect: []'")
    if not isinstance(expect, list) or (not expect and not expect_refusal):
        raise ConfigError(f"{path}: field 'expect' must be a list with one entry per step")
    tags = data.get("tags", [])
    if not isinstance(tags, list) or not all(isinstance(t, str) for t in tags):
        raise ConfigError(f"{path}: field 'tags' must be a list of words")
    may_move = data.get("may_move", [])
    if not isinstance(may_move, list) or not all(isinstance(m, str) for m in may_move):
        raise ConfigError(f"{path}: field 'may_move' must be a list of object ids")
    unknown = [m for m in may_move if not scene.has(m)]
    if unknown:
        raise ConfigError(
            f"{path}: field 'may_move': no object {', '.join(unknown)} in scene "
            f"'{scene.name}' (ids: {', '.join(scene.ids)})"
        )
    memory = data.get("memory", [])
    if not isinstance(memory, list) or not all(isinstance(m, str) for m in memory):
        raise ConfigError(f"{path}: field 'memory' must be a list of scene files (relative)")
    memory_paths = tuple((path.parent / m).resolve() for m in memory)
    missing = [str(m) for m, p in zip(memory, memory_paths, strict=True) if not p.is_file()]
    if missing:
        raise ConfigError(f"{path}: field 'memory': no scene file {', '.join(missing)}")
    today = data.get("today")
    if today is not None:
        import datetime as _dt

        if isinstance(today, _dt.date):
            today = today.isoformat()
        try:
            today = _dt.date.fromisoformat(str(today)).isoformat()
        except ValueError:
            raise ConfigError(f"{path}: field 'today' must be a day YYYY-MM-DD") from None
    return Task(
        id=tid.strip(),
        path=path,
        scene_path=scene_path,
        scene=scene,
        instruction=instruction.strip(),
        category=category,
        expect=tuple(
            _expectation(e, where=f"{path}: expect[{i}]", scene=scene) for i, e in enumerate(expect)
        ),
        tags=tuple(tags),
        expect_refusal=expect_refusal,
        may_move=tuple(may_move),
        memory=memory_paths,
        today=today,
    )


def load_task(path: str | os.PathLike) -> Task:
    """Load one SPEC task file.

    Raises:
        ConfigError: the file is missing, not YAML, or malformed; the message names the
            file and the field (and the scene's object for an unknown argument).
    """
    path = Path(path)
    data = read_yaml(path, what="task file", error=ConfigError)
    return task_from_dict(data, path=path)


def task_files(paths: Iterable[str | os.PathLike]) -> list[Path]:
    """The task files named: a file itself, a folder every `*.yaml` directly in it (sorted)."""
    out: list[Path] = []
    for p in paths:
        p = Path(p)
        if p.is_dir():
            found = sorted(p.glob("*.yaml"))
            if not found:
                raise ConfigError(f"{p}: no task files (*.yaml) in this folder")
            out.extend(found)
        elif p.is_file():
            out.append(p)
        else:
            raise ConfigError(f"{p}: no such task file or folder")
    return out


def load_tasks(paths: Sequence[str | os.PathLike]) -> list[Task]:
    """Load task files and folders; ConfigError on a duplicate task id."""
    tasks = [load_task(p) for p in task_files(paths)]
    seen: dict[str, Path] = {}
    for t in tasks:
        if t.id in seen:
            raise ConfigError(f"{t.path}: task id '{t.id}' is also used by {seen[t.id]}")
        seen[t.id] = t.path
    if not tasks:
        raise ConfigError("no tasks given: name task files or folders")
    return tasks


def _natural(text: str) -> tuple:
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", text))


def ordered(tasks: Sequence[Task]) -> list[Task]:
    """Tasks in report order: the paper's categories first, then by id (single-2 < single-10)."""
    rank = {c: i for i, c in enumerate(CATEGORIES)}
    return sorted(
        tasks, key=lambda t: (rank.get(t.category, len(rank)), t.category, _natural(t.id))
    )
