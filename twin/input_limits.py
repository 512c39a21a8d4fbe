"""Bounds on what twin reads from a user: file size, YAML aliases and nesting, message length.

Every file the CLI reads (scene, task, experience, cassette, cell config, hand-eye, camera
files) goes through ``read_text_file``: a regular file of at most ``MAX_FILE_BYTES``, read
no further than that (``/dev/zero`` and a directory are refused at once). YAML goes through
``parse_yaml``: the document's events are scanned first, refusing nesting deeper than
``MAX_YAML_DEPTH`` and a document whose aliases expand to more than ``MAX_YAML_NODES``
nodes (a "billion laughs" bomb is a few hundred bytes), before anything is built from it.
An error message is one line of at most ``MAX_MESSAGE_CHARS`` (``one_line``), and what it
quotes from the input is cut to a few dozen characters (``quote``).
"""

from __future__ import annotations

import os
import reprlib
import stat
from pathlib import Path
from typing import Any

import yaml

from twin.errors import ConfigError

# The largest input file: a scene of a thousand objects is ~100 kB.
MAX_FILE_BYTES = 1 << 20
# JSON-lines files that grow with use (an LLM cassette holds whole prompts and replies).
MAX_LOG_BYTES = 64 << 20
# Deeper than any twin file (a scene is 4 levels: objects, object, pose, number).
MAX_YAML_DEPTH = 32
# Nodes after expanding aliases: a scene of a thousand objects has ~20,000.
MAX_YAML_NODES = 200_000
# An instruction: the longest in the benchmarks is ~80 characters, a paragraph ~600.
MAX_INSTRUCTION_CHARS = 1000
# Steps (clauses) of one instruction; more is a list of chores, not one request.
MAX_STEPS = 20
# One line a terminal shows whole, more or less.
MAX_MESSAGE_CHARS = 400
# What a message quotes of a value from the input.
MAX_QUOTE_CHARS = 60

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def one_line(text: str, limit: int = MAX_MESSAGE_CHARS) -> str:
    """``text`` on one line (whitespace runs become one space), cut to ``limit`` characters."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= limit else flat[: limit - 3] + "..."


def quote(value: Any, limit: int = MAX_QUOTE_CHARS) -> str:
    """``repr(value)`` for a message, cut to ``limit`` characters.

    ``reprlib`` stops at a few levels and items: a value built from a large input (or a
    YAML bomb's shared lists) is never turned into text whole.
    """
    r = reprlib.Repr()
    r.maxlevel, r.maxlist, r.maxtuple, r.maxdict = 3, 6, 6, 6
    r.maxstring, r.maxother = limit, limit
    return one_line(r.repr(value), limit)


def instruction_too_long(text: str) -> str | None:
    """Why an instruction is too long to read (None when it is not)."""
    if len(text) <= MAX_INSTRUCTION_CHARS:
        return None
    return (
        f"the instruction is {len(text):,} characters; twin reads at most "
        f"{MAX_INSTRUCTION_CHARS:,}: say it in fewer words"
    )


def read_text_file(
    path: str | os.PathLike,
    *,
    what: str,
    error: type[Exception] = ConfigError,
    limit: int = MAX_FILE_BYTES,
    name: str | None = None,
) -> str:
    """The UTF-8 text of a regular file of at most ``limit`` bytes.

    Raises:
        error: the file is missing, a directory, not a regular file (a device, a pipe), larger
            than ``limit``, or not UTF-8 text; one line naming the file (as ``name`` when
            given) and ``what`` it is.
    """
    shown = name or str(path)
    path = Path(path)
    try:
        # O_NONBLOCK: opening a FIFO nobody writes to must not hang.
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except IsADirectoryError:
        raise error(f"{shown}: is a directory, not the {what}") from None
    except OSError as e:
        raise error(f"{shown}: cannot read {what} ({e.strerror or e})") from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise error(f"{shown}: is a directory, not the {what}")
        if not stat.S_ISREG(mode):
            raise error(f"{shown}: not a regular file; give the {what} as a file of text")
        with os.fdopen(os.dup(fd), "rb") as f:
            data = f.read(limit + 1)
    finally:
        os.close(fd)
    if len(data) > limit:
        raise error(
            f"{shown}: larger than {_size(limit)}, too large for the {what} (is this the right file?)"
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise error(f"{shown}: not a text file; the {what} is UTF-8 text") from None


def _size(n: int) -> str:
    return f"{n >> 20} MB" if n >= 1 << 20 else f"{n >> 10} kB"


def parse_yaml(text: str, *, source: str, error: type[Exception] = ConfigError) -> Any:
    """The data of one YAML document, within the depth and alias-expansion bounds.

    Raises:
        error: not valid YAML, nested deeper than ``MAX_YAML_DEPTH`` or expanding to more
            than ``MAX_YAML_NODES`` nodes; one line naming ``source``.
    """
    try:
        check_yaml_bounds(text, source=source, error=error)
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - a safe loader
    except yaml.YAMLError as e:
        raise error(f"{source}: not valid YAML ({yaml_problem(e)})") from None


def yaml_problem(e: yaml.YAMLError) -> str:
    """A YAML error in a few words with its line and column (PyYAML's own text spans lines)."""
    problem = getattr(e, "problem", None) or getattr(e, "context", None) or str(e)
    mark = getattr(e, "problem_mark", None) or getattr(e, "context_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    return one_line(f"{problem}{where}", 160)


def check_yaml_bounds(text: str, *, source: str, error: type[Exception] = ConfigError) -> None:
    """Scan a YAML document's events; refuse deep nesting and aliases that expand too far.

    Each node counts once, an alias as many nodes as what it names: the count is the size of
    the data that loading would build, computed without building it.

    Raises:
        error: too deep or too large (one line naming ``source``).
        yaml.YAMLError: the text is not YAML.
    """
    anchors: dict[str, int] = {}
    # One [node count, anchor] per open collection; the bottom one is the document.
    stack: list[list[Any]] = [[0, None]]
    total = 0
    for event in yaml.parse(text, Loader=_Loader):
        if isinstance(event, yaml.AliasEvent):
            size = anchors.get(event.anchor, 1)
            stack[-1][0] += size
            total += size
        elif isinstance(event, yaml.ScalarEvent):
            stack[-1][0] += 1
            total += 1
            if event.anchor:
                anchors[event.anchor] = 1
        elif isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            stack.append([1, event.anchor])
            total += 1
            if len(stack) - 1 > MAX_YAML_DEPTH:
                raise error(
                    f"{source}: nested more than {MAX_YAML_DEPTH} levels deep "
                    f"(line {event.start_mark.line + 1}); no twin file is"
                )
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            size, anchor = stack.pop()
            stack[-1][0] += size
            if anchor:
                anchors[anchor] = size
        if total > MAX_YAML_NODES:
            raise error(
                f"{source}: expands to more than {MAX_YAML_NODES:,} values (YAML aliases "
                "repeating aliases?); no twin file is that large"
            )


def read_yaml_file(
    path: str | os.PathLike, *, what: str, error: type[Exception] = ConfigError
) -> Any:
    """A YAML file's data, read and parsed within the bounds above."""
    text = read_text_file(path, what=what, error=error)
    return parse_yaml(text, source=str(path), error=error)


def check_output_file(path: str | os.PathLike, *, option: str) -> Path:
    """A file name the user gave for twin to write (``--html F``), checked before any work.

    Raises:
        ConfigError: it names a directory or something that is not a regular file.
    """
    path = Path(path)
    if path.is_dir():
        raise ConfigError(
            f"{option} {path}: is a directory; give a file name, e.g. {path / 'twin.html'}"
        )
    if path.exists() and not path.is_file():
        raise ConfigError(f"{option} {path}: not a regular file; give a file name to write")
    return path
