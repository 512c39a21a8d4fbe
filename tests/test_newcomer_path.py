"""The path a newcomer takes: the README's two commands, what CI runs, the demo it names."""

from __future__ import annotations

import re
import shlex
import tomllib
from pathlib import Path

from twin.reasoning.instruction import parse_instruction
from twin.scene import load_scene

ROOT = Path(__file__).resolve().parents[1]


def _commands(path: Path) -> list[str]:
    lines = (ROOT / path).read_text().splitlines()
    return [line.strip() for line in lines if line.strip() and not line.lstrip().startswith("#")]


def test_ci_runs_make_demo_then_make_test_and_checks_the_checkout():
    lines = _commands(Path(".ci/run"))
    makes = [line for line in lines if re.match(r"make\b", line)]
    assert makes == ["make demo", "make test"]
    text = (ROOT / ".ci/run").read_text()
    assert text.index("make test") < text.index('after="$(state)"')
    assert "git status --porcelain --ignored" in text


def test_the_quick_start_is_make_demo_then_make_test():
    readme = (ROOT / "README.md").read_text()
    quick = readme.split("## Quick start", 1)[1].split("```sh", 1)[1].split("```", 1)[0]
    assert quick.split("\n") == ["", "make demo", "make test", ""]


def _demo() -> tuple[str, str]:
    make = (ROOT / "Makefile").read_text()
    recipe = make.split("\ndemo:", 1)[1].split("\n\n", 1)[0].replace("\\\n", " ")
    argv = shlex.split(recipe.split("\n", 1)[1])
    return argv[argv.index("--scene") + 1], argv[argv.index("--instruction") + 1]


def test_the_readme_headline_is_what_the_demo_runs_on_its_scene():
    scene_path, instruction = _demo()
    readme = (ROOT / "README.md").read_text()
    headline = readme.split("## Quick start", 1)[0]
    (example,) = re.findall(r'\("([^"]+)"', headline)
    assert example == instruction
    parsed = parse_instruction(instruction, load_scene(ROOT / scene_path))
    assert parsed.clauses and all(c.error is None for c in parsed.clauses)


def test_notebooks_open_with_an_optional_extra_and_make_notebook():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert any(d.startswith("jupyterlab") for d in project["optional-dependencies"]["notebook"])
    make = (ROOT / "Makefile").read_text()
    assert re.search(r"^notebook:", make, re.M) and ".[test,notebook]" in make
    assert "jupyter lab" in make.split("\nnotebook:", 1)[1].split("\n\n", 1)[0]
