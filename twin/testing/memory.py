"""The shipped experiences as git tracks them, for tests that must not read a user's state."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from twin.reasoning.experience_store import REPOSITORY_EXPERIENCES


def tracked_experience_files() -> list[Path]:
    """The shipped experience files that git tracks (no stray file a run left in the folder).

    Outside a git checkout (an unpacked sdist) the folder's human-made files stand in.
    """
    folder = REPOSITORY_EXPERIENCES
    try:
        out = subprocess.run(
            ["git", "ls-files", "-z", "--", "."],
            cwd=folder,
            capture_output=True,
            text=True,
            check=True,
            timeout=30,
        ).stdout
        files = [folder / n for n in out.split("\0") if n.endswith((".yaml", ".yml"))]
    except (OSError, subprocess.SubprocessError):
        files = []
    if not files:
        files = [p for p in folder.glob("*.yaml") if not p.name.startswith("robot_")]
    return sorted(files)


def copy_shipped_experiences(destination: Path) -> Path:
    """Copy the tracked shipped experiences into ``destination`` (created); the folder."""
    destination = Path(destination)
    destination.mkdir(parents=True, exist_ok=True)
    for path in tracked_experience_files():
        shutil.copy2(path, destination / path.name)
    return destination
