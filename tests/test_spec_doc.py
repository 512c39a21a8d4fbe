"""The contract lives in the project: docs/spec.md, and what a user reads points there."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from twin.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "docs" / "spec.md"
SHARED = ROOT.parent / "shared" / "SPEC.md"


def _body(text: str) -> str:
    # Everything after the preamble (the first section heading on).
    return text[text.index("\n## ") :]


def test_the_contract_is_in_the_repository_and_says_so():
    text = SPEC.read_text()
    preamble = text[: text.index("\n## ")]
    assert "This file is the\ncontract" in preamble
    for section in ("## Scene file", "## Plan result", "## Spatial relations", "## Task file"):
        assert section in text
    assert "cassette" in text.lower()


@pytest.mark.skipif(not SHARED.is_file(), reason="no ../shared/SPEC.md beside this checkout")
def test_it_holds_the_shared_contract_word_for_word_after_the_preamble():
    # Every line of the shared contract, in its order; what the project added in between.
    ours = iter(_body(SPEC.read_text()).splitlines())
    missing = [line for line in _body(SHARED.read_text()).splitlines() if line not in ours]
    assert missing == []


def test_nothing_points_at_the_shared_copy_any_more():
    try:
        files = subprocess.run(
            ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True
        ).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    stale = []
    for name in files:
        if not name.endswith((".py", ".md", ".ipynb", ".yaml", ".toml")):
            continue
        path = ROOT / name
        if path == Path(__file__) or not path.is_file():
            continue
        if "shared/SPEC" in path.read_text(errors="replace"):
            stale.append(name)
    assert stale == []


def test_the_help_of_the_commands_that_read_scenes_names_docs_spec():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    for command in ("plan", "run", "show"):
        scene = next(a for a in sub.choices[command]._actions if a.dest == "scene")
        assert "docs/spec.md" in scene.help, command
    assert "docs/spec.md" in (ROOT / "README.md").read_text()
    for readme in (ROOT / "benchmarks").glob("*/README.md"):
        assert "docs/spec.md" in readme.read_text(), readme
