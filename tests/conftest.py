"""Shared test setup.

VTK's headless OpenGL (Mesa llvmpipe) and triton (pulled in by torch, torchvision,
open_clip and sentence-transformers) each bring their own LLVM: importing triton after a
VTK render in the same process segfaults. Loading it first lets both coexist, whatever
order the tests run in (see twin.perception.render.preload_triton).

Tests never read or write the user's own state: ``TWIN_HOME`` (where twin keeps what it
learns) points at a temporary folder for the whole session, and the shipped experiences
the default memory reads (``TWIN_SHIPPED_EXPERIENCES``) are a copy of the files git
tracks; both are set here before any test module is imported so that module-level code
sees them too, and the repository's ``experiences/`` must be exactly as it was when the
session ends. Tests that need the
shipped experiences use a copy of the files git tracks (``shipped_experiences``,
``experiences_copy``).
"""

import os
import shutil
import tempfile
from pathlib import Path

import pytest

from twin.perception.render import preload_triton

_TWIN_HOME = Path(tempfile.mkdtemp(prefix="twin_home_"))
os.environ["TWIN_HOME"] = str(_TWIN_HOME)

preload_triton()

from twin.reasoning.experience_store import REPOSITORY_EXPERIENCES  # noqa: E402
from twin.testing.memory import copy_shipped_experiences  # noqa: E402

# The default memory's shipped half is a copy of the tracked files: a file a run left in
# the repository's experiences/ is never read (subprocesses and notebook kernels inherit it).
os.environ["TWIN_SHIPPED_EXPERIENCES"] = str(
    copy_shipped_experiences(_TWIN_HOME.parent / f"{_TWIN_HOME.name}_shipped")
)


def _listing(folder: Path) -> dict[str, int]:
    return {p.name: p.stat().st_mtime_ns for p in folder.iterdir()} if folder.is_dir() else {}


@pytest.fixture(scope="session", autouse=True)
def twin_home():
    """The session's TWIN_HOME; the shipped experiences folder is checked untouched after."""
    shipped = REPOSITORY_EXPERIENCES
    before = _listing(shipped)
    yield _TWIN_HOME
    after = _listing(shipped)
    shutil.rmtree(_TWIN_HOME, ignore_errors=True)
    shutil.rmtree(os.environ["TWIN_SHIPPED_EXPERIENCES"], ignore_errors=True)
    assert after == before, (
        f"a test changed the shipped {shipped}: {sorted(set(after) ^ set(before))}"
    )


@pytest.fixture(scope="session")
def shipped_experiences(tmp_path_factory) -> Path:
    """A session-wide copy of the tracked shipped experiences (read it, do not write it)."""
    return copy_shipped_experiences(tmp_path_factory.mktemp("shipped") / "experiences")


@pytest.fixture
def experiences_copy(tmp_path) -> Path:
    """A fresh, writable copy of the tracked shipped experiences for one test."""
    return copy_shipped_experiences(tmp_path / "experiences")
