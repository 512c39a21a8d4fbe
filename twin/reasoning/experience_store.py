"""The experience store: the shipped experiences and the ones learned on this machine.

Two folders make up the memory, and retrieval searches both:

- the shipped experiences, ``experiences/`` of the repository: human demonstrations,
  versioned with the project and never written;
- the learned experiences, in the user's data folder (``$TWIN_HOME/experiences``, else the
  platform's data folder, e.g. ``~/.local/share/twin/experiences``): what `twin run`
  records after a verified, executed success, what `twin experiences add` records, and
  the retrieval's index cache (``.index.npz``).

An explicit folder (``--experiences DIR``) replaces both: it is read, and written, alone.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import os
import re
import sys
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from twin.errors import ConfigError
from twin.input_limits import parse_yaml, quote, read_text_file
from twin.package_data import EXPERIENCES, data_dir
from twin.reasoning.experience import (
    Experience,
    experience_from_dict,
    roles_for,
    same_experience,
    sentence_for,
)
from twin.reasoning.language.mentions import singular_forms
from twin.reasoning.preferences.arrangement import (
    arrangement_from_dict,
    arrangement_from_scene,
    is_arrangement_data,
)
from twin.relations import Relation
from twin.scene import write_atomically

SHIPPED = "shipped"
LEARNED = "learned"


def shipped_experiences_dir() -> Path:
    """The shipped experiences, read-only: the project's ``experiences/`` folder.

    ``$TWIN_SHIPPED_EXPERIENCES`` names another folder (an install without the source
    tree; the tests, which use a copy of the files git tracks).
    """
    other = os.environ.get("TWIN_SHIPPED_EXPERIENCES", "").strip()
    if other:
        return Path(other).expanduser()
    return REPOSITORY_EXPERIENCES


# The project's own folder of shipped experiences: ``experiences/`` beside the ``twin``
# package in the source tree, package data in a wheel.
REPOSITORY_EXPERIENCES = data_dir(EXPERIENCES)


def user_data_dir() -> Path:
    """Where twin keeps what it learns: ``$TWIN_HOME``, else the platform's data folder."""
    home = os.environ.get("TWIN_HOME", "").strip()
    if home:
        return Path(home).expanduser()
    if sys.platform == "win32":
        base = os.environ.get("LOCALAPPDATA") or str(Path.home() / "AppData" / "Local")
        return Path(base) / "twin"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Application Support" / "twin"
    base = os.environ.get("XDG_DATA_HOME", "").strip() or str(Path.home() / ".local" / "share")
    return Path(base) / "twin"


def learned_experiences_dir() -> Path:
    """The folder of the experiences learned on this machine (and of the index cache)."""
    return user_data_dir() / "experiences"


def _same_folder(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve()
    except OSError:
        return False


def is_shipped_folder(path: str | os.PathLike) -> bool:
    """Whether a folder holds shipped experiences (never written)."""
    return any(
        _same_folder(Path(path), p) for p in (shipped_experiences_dir(), REPOSITORY_EXPERIENCES)
    )


@dataclass
class ExperienceStore:
    """The experiences of the memory; ``errors`` names each file that was skipped, and why.

    ``directory`` is the folder new experiences are saved to (and forgotten from); the
    experiences of ``shipped_directory``, when set, are searched too but never written.
    """

    # The writable folder: learned experiences, one YAML file each, and the index cache.
    directory: Path
    # The experiences, shipped first, in load (then insertion) order.
    experiences: list[Experience] = field(default_factory=list)
    # One line per malformed file that was skipped.
    errors: list[str] = field(default_factory=list)
    # The read-only folder of the shipped experiences (None: the store is one folder).
    shipped_directory: Path | None = None
    # Ids of the experiences that came from ``shipped_directory``.
    shipped_ids: set[str] = field(default_factory=set)
    # The file each loaded or saved experience lives in.
    files: dict[str, Path] = field(default_factory=dict)
    # Remembered whole tables (``kind: arrangement`` files), oldest first as loaded.
    arrangements: list[Any] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.experiences)

    def __iter__(self) -> Iterator[Experience]:
        return iter(self.experiences)

    @property
    def index_path(self) -> Path:
        """The retrieval's embedding cache, beside the learned experiences."""
        return self.directory / ".index.npz"

    def origin(self, exp: Experience) -> str:
        """``shipped`` (versioned with the project, read-only) or ``learned`` (this machine)."""
        return SHIPPED if exp.id in self.shipped_ids else LEARNED

    def get(self, experience_id: str) -> Experience:
        """The experience with this id; ConfigError naming the known ids otherwise."""
        for e in self.experiences:
            if e.id == experience_id:
                return e
        raise ConfigError(
            f"no experience {quote(experience_id)} in {self.where()} ({self._known(experience_id)}; "
            "twin experiences list shows them all)"
        )

    def _known(self, wanted: str, shown: int = 3) -> str:
        """A few ids, nearest in spelling to ``wanted`` first, and how many there are."""
        import difflib

        ids = [e.id for e in self.experiences]
        if not ids:
            return "it holds none"
        near = difflib.get_close_matches(wanted, ids, n=shown, cutoff=0.0)
        more = f" and {len(ids) - len(near)} more" if len(ids) > len(near) else ""
        return f"{len(ids)} known: {', '.join(near)}{more}"

    def where(self) -> str:
        """The store's folders, for messages."""
        if self.shipped_directory is None:
            return str(self.directory)
        return f"{self.shipped_directory} (shipped) and {self.directory} (learned)"

    def find_same(self, exp: Experience) -> Experience | None:
        """A stored experience that says the same as ``exp`` (see ``same_experience``)."""
        return next((e for e in self.experiences if same_experience(e, exp)), None)

    def add(self, exp: Experience) -> bool:
        """Add an experience unless the store already has the same one; whether it was added."""
        if self.find_same(exp) is not None:
            return False
        if any(e.id == exp.id for e in self.experiences):
            raise ConfigError(f"experience id '{exp.id}' is already taken in {self.where()}")
        self.experiences.append(exp)
        return True

    def unique_id(self, stem: str) -> str:
        """An id from ``stem`` that no stored experience (or file) uses yet."""
        base = re.sub(r"[^a-z0-9]+", "_", stem.lower()).strip("_")[:48] or "experience"
        taken = {e.id for e in self.experiences} | {a.id for a in self.arrangements}
        candidate, n = base, 2
        while candidate in taken or (self.directory / f"{candidate}.yaml").exists():
            candidate, n = f"{base}_{n}", n + 1
        return candidate

    def add_arrangement(self, arrangement: Any, *, save: bool = True) -> Path | None:
        """Add a remembered arrangement (``twin.reasoning.preferences``); its file when saved."""
        taken = {e.id for e in self.experiences} | {a.id for a in self.arrangements}
        if arrangement.id in taken:
            raise ConfigError(f"memory id '{arrangement.id}' is already taken in {self.where()}")
        self.arrangements.append(arrangement)
        if not save:
            return None
        if is_shipped_folder(self.directory):
            raise ConfigError(
                f"{self.directory} holds the shipped experiences and is read-only; "
                f"learned ones go to {learned_experiences_dir()} (set TWIN_HOME to move it)"
            )
        path = self.directory / f"{arrangement.id}.yaml"
        text = yaml.safe_dump(
            arrangement.to_yaml(), sort_keys=False, default_flow_style=None, width=100
        )
        write_atomically(path, text)
        self.files[arrangement.id] = path
        return path

    def path_of(self, exp: Experience) -> Path:
        """The file of an experience (where it was loaded from, else where it is saved)."""
        return self.files.get(exp.id, self.directory / f"{exp.id}.yaml")

    def save(self, exp: Experience) -> Path:
        """Write one experience to ``<directory>/<id>.yaml`` atomically; its path.

        Raises:
            ConfigError: ``directory`` is the shipped folder, which is never written.
        """
        if is_shipped_folder(self.directory):
            raise ConfigError(
                f"{self.directory} holds the shipped experiences and is read-only; "
                f"learned ones go to {learned_experiences_dir()} (set TWIN_HOME to move it)"
            )
        path = self.directory / f"{exp.id}.yaml"
        text = yaml.safe_dump(exp.to_yaml(), sort_keys=False, default_flow_style=None, width=100)
        write_atomically(path, text)
        self.files[exp.id] = path
        return path

    def forget(self, experience_id: str) -> Path:
        """Remove a learned experience from the store and delete its file; the file's path.

        Raises:
            ConfigError: no such experience, or a shipped one (those are read-only).
        """
        arrangement = next((a for a in self.arrangements if a.id == experience_id), None)
        if arrangement is not None and experience_id not in self.shipped_ids:
            path = self.files.get(experience_id, self.directory / f"{experience_id}.yaml")
            try:
                path.unlink(missing_ok=True)
            except OSError as e:
                raise ConfigError(f"cannot remove {path}: {e.strerror}") from None
            self.arrangements = [a for a in self.arrangements if a.id != experience_id]
            self.files.pop(experience_id, None)
            return path
        exp = self.get(experience_id)
        if self.origin(exp) == SHIPPED:
            raise ConfigError(
                f"'{experience_id}' is a shipped experience ({self.shipped_directory}): shipped "
                "experiences are versioned with the project and read-only; forget removes "
                "learned ones (twin experiences list shows which is which)"
            )
        path = self.path_of(exp)
        try:
            path.unlink(missing_ok=True)
        except OSError as e:
            raise ConfigError(f"cannot remove {path}: {e.strerror}") from None
        self.experiences = [e for e in self.experiences if e.id != experience_id]
        self.arrangements = [a for a in self.arrangements if a.id != experience_id]
        self.files.pop(experience_id, None)
        return path


def _load_folder(store: ExperienceStore, directory: Path, *, shipped: bool = False) -> None:
    if not directory.exists():
        return
    if not directory.is_dir():
        raise ConfigError(f"{directory}: experiences must be a folder of YAML files")
    for path in sorted([*directory.glob("*.yaml"), *directory.glob("*.yml")]):
        if shipped and path.name.startswith("robot_"):
            # An older twin recorded its runs here; the shipped folder holds human ones.
            store.errors.append(
                f"{path.name}: a learned experience in the shipped folder; move it to "
                f"{learned_experiences_dir()} to keep it"
            )
            continue
        try:
            text = read_text_file(path, what="experience file", name=path.name)
            data = parse_yaml(text, source=path.name)
            if is_arrangement_data(data):
                arrangement = arrangement_from_dict(data, source=path.name)
                if any(a.id == arrangement.id for a in store.arrangements):
                    raise ConfigError(f"{path.name}: id '{arrangement.id}' is used by another file")
                store.arrangements.append(arrangement)
                store.files[arrangement.id] = path
                if shipped:
                    store.shipped_ids.add(arrangement.id)
                continue
            exp = experience_from_dict(data, source=path.name)
            if any(e.id == exp.id for e in store.experiences):
                raise ConfigError(f"{path.name}: id '{exp.id}' is used by another file")
        except (OSError, UnicodeDecodeError, yaml.YAMLError, ConfigError) as e:
            detail = str(e).split("\n")[0]
            if isinstance(e, UnicodeDecodeError):
                detail = "not a text (YAML) file"
            store.errors.append(
                detail if detail.startswith(path.name) else f"{path.name}: {detail}"
            )
            continue
        store.experiences.append(exp)
        store.files[exp.id] = path
        if shipped:
            store.shipped_ids.add(exp.id)


def load_experiences(
    directory: str | os.PathLike | None = None, *, learned: bool = True
) -> ExperienceStore:
    """The experience memory: the shipped and the learned experiences, or one folder.

    Args:
        directory: One folder that replaces both (read and written alone); None, or the
            shipped folder itself, for the memory of this machine.
        learned: With the default memory, also read the learned experiences (False: the
            shipped ones only, e.g. for reproducible benchmark figures).

    A malformed file is skipped and named in ``store.errors``; the others still load. A
    missing folder is an empty store (saving creates it).
    """
    shipped = shipped_experiences_dir()
    if directory is not None and not is_shipped_folder(directory):
        store = ExperienceStore(directory=Path(directory))
        _load_folder(store, store.directory)
        return store
    store = ExperienceStore(directory=learned_experiences_dir(), shipped_directory=shipped)
    _load_folder(store, shipped, shipped=True)
    if learned:
        _load_folder(store, store.directory)
    return store


def open_memory(
    directory: str | os.PathLike | None = None, *, learned: bool = True
) -> ExperienceStore:
    """``load_experiences`` for a folder a user named: ConfigError if it does not exist."""
    if directory is not None:
        path = Path(directory)
        if not path.exists():
            raise ConfigError(
                f"experience folder {path} does not exist (check --experiences; leave it out "
                "to use the shipped and learned experiences)"
            )
        if not path.is_dir():
            raise ConfigError(f"{path}: experiences must be a folder of YAML files")
    return load_experiences(directory, learned=learned)


def _now() -> str:
    return _dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat().replace("+00:00", "Z")


def experience_from_step(
    store: ExperienceStore, *, step: Any, before: Any, relation: Relation, source: str
) -> Experience:
    """An experience of one relation of one verified step (``StepResult``)."""
    ids = list(dict.fromkeys(relation.args))
    after = tuple(step.state.get(i) for i in ids)
    # Anything the objects rest on comes along, so that `on` stays meaningful.
    for o in list(after):
        if o.on is not None and o.on not in ids:
            ids.append(o.on)
            after += (step.state.get(o.on),)
    prior = tuple(before.get(i) for i in ids) if before is not None else None
    text = step.instruction
    words = set(re.findall(r"[a-z0-9_]+", text.lower()))
    words |= {s for w in list(words) for s in singular_forms(w)}
    named = all(
        o.id in words or set(o.label.lower().replace("_", " ").split()) <= words
        for o in after[: len(relation.args)]
    )
    if not named:
        # A clause whose object was implicit ("then beside the carrot"): say it in full.
        text = sentence_for(relation, step.state)
    digest = hashlib.sha1(repr(relation.to_list()).encode()).hexdigest()[:6]
    # Robot-made experiences carry a prefix, so that a folder's listing tells them apart.
    prefix = "robot_" if source == "robot" else ""
    # The whole id (prefix, stem, _digest) fits unique_id's 48 characters.
    room = 48 - len(prefix) - len(digest) - 1
    stem = re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")[:room].strip("_")
    return Experience(
        id=store.unique_id(f"{prefix}{stem}_{digest}"),
        instruction=text,
        objects=after,
        roles=roles_for(relation),
        relation=relation,
        source=source,
        created=_now(),
        before=prior,
    )


def record_success(
    store: ExperienceStore, plan_result: Any, *, source: str = "robot", save: bool = True
) -> list[Experience]:
    """Record a verified plan's steps as experiences (deduplicated); those newly added.

    Each relation of each step becomes one experience over the objects it names.

    Raises:
        ConfigError: the plan is not ``ok`` (only verified successes are remembered).
    """
    if plan_result.status != "ok":
        raise ConfigError(
            f"only a verified (ok) plan can be recorded, this one is {plan_result.status}"
        )
    added = []
    before = plan_result.initial
    for step in plan_result.steps:
        for relation in dict.fromkeys(step.relations):
            exp = experience_from_step(
                store, step=step, before=before, relation=relation, source=source
            )
            if store.add(exp):
                added.append(exp)
                if save:
                    store.save(exp)
        before = step.state
    return added


def record_arrangement(store: ExperienceStore, scene: Any, *, origin: str, save: bool = True):
    """Record a table (an executed success's final state) as a remembered arrangement,
    unless the newest one already shows the same poses; the arrangement, or None."""
    last = store.arrangements[-1] if store.arrangements else None
    if last is not None and sorted(last.ids) == sorted(scene.ids):
        same = all(
            abs(o.pose.x - last.get(o.id).pose.x) < 0.002
            and abs(o.pose.y - last.get(o.id).pose.y) < 0.002
            and o.on == last.get(o.id).on
            for o in scene.objects
        )
        if same:
            return None
    arrangement = arrangement_from_scene(
        scene,
        arrangement_id=store.unique_id(f"robot_table_{scene.name}"),
        source="robot",
        origin=origin,
    )
    store.add_arrangement(arrangement, save=save)
    return arrangement
