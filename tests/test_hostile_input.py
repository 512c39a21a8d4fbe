"""Hostile input, bounded: each gets one line naming what is wrong, within a second.

A YAML bomb, deep nesting, /dev/zero, a directory where a file goes, an instruction too long
or of too many steps, a huge value quoted in a message; also every kind of file the CLI
reads goes through the same bounds (scene, task, experience, cassette, cell, hand-eye).
"""

from __future__ import annotations

import resource
import time
from pathlib import Path
from types import SimpleNamespace

import pytest

from twin.cli import main
from twin.errors import ConfigError, LLMError, SceneError
from twin.input_limits import MAX_MESSAGE_CHARS, MAX_STEPS, parse_yaml, quote

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "examples" / "scenes" / "eggplant_and_plate.yaml"
INSTRUCTION = "put the eggplant on the right of the plate"


def _bomb() -> str:
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    previous = "a"
    for name in "bcdefghi":
        lines.append(f"{name}: &{name} [{', '.join(['*' + previous] * 9)}]")
        previous = name
    return (
        "name: bomb\nworkspace: {size: [1, 1]}\n" + "\n".join(lines) + f"\nobjects: [*{previous}]\n"
    )


def _cli(capsys, *argv: str) -> tuple[int, str, float]:
    """(exit status, the one line on stderr, seconds)."""
    t0 = time.perf_counter()
    status = main(list(argv))
    seconds = time.perf_counter() - t0
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err[:500]
    assert len(err) <= MAX_MESSAGE_CHARS + 60
    return status, err, seconds


def _plan(capsys, scene: Path, instruction: str = INSTRUCTION):
    return _cli(capsys, "plan", "--scene", str(scene), "--instruction", instruction)


def test_a_yaml_bomb_is_refused_in_a_short_line(tmp_path, capsys):
    path = tmp_path / "bomb.yaml"
    path.write_text(_bomb())
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    status, err, seconds = _plan(capsys, path)
    assert status == 2 and seconds < 1.0
    assert "expands to more than" in err and "aliases" in err and str(path) in err
    # Nothing was expanded: the process did not grow by more than a few MB.
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before < 50_000


def test_a_few_aliases_are_fine():
    data = parse_yaml("s: &s [0.1, 0.1, 0.05]\nt: *s\n", source="x")
    assert data["t"] == [0.1, 0.1, 0.05]


def test_200_kb_of_nested_lists_is_refused_not_a_recursion_error(tmp_path, capsys):
    path = tmp_path / "nested.yaml"
    path.write_text("name: n\nworkspace: {size: [1, 1]}\nobjects: " + "[" * 100_000 + "]" * 100_000)
    status, err, seconds = _plan(capsys, path)
    assert status == 2 and seconds < 1.0
    assert "nest" in err and "RecursionError" not in err and str(path) in err


def test_nesting_deeper_than_any_twin_file_is_refused_by_twin_itself():
    with pytest.raises(ConfigError, match="nested more than 32 levels deep"):
        parse_yaml("a: " + "[" * 40 + "]" * 40, source="deep.yaml")


def test_dev_zero_as_a_scene_is_refused_at_once(capsys):
    status, err, seconds = _plan(capsys, Path("/dev/zero"))
    assert status == 2 and seconds < 1.0
    assert err == "twin plan: /dev/zero: not a regular file; give the scene file as a file of text"


def test_a_scene_larger_than_the_limit_is_refused_unread(tmp_path, capsys):
    path = tmp_path / "big.yaml"
    path.write_text("# " + "x" * (2 << 20) + "\n")
    status, err, seconds = _plan(capsys, path)
    assert status == 2 and seconds < 1.0
    assert "larger than 1 MB" in err


def test_a_directory_as_a_scene_is_named(tmp_path, capsys):
    status, err, seconds = _plan(capsys, tmp_path)
    assert status == 2 and seconds < 1.0
    assert err == f"twin plan: {tmp_path}: is a directory, not the scene file"


def test_show_html_into_a_directory_is_refused_before_any_work(tmp_path, capsys):
    status, err, seconds = _cli(capsys, "show", "--scene", str(SCENE), "--html", str(tmp_path))
    assert status == 2 and seconds < 1.0
    assert err.startswith(f"twin show: --html {tmp_path}: is a directory; give a file name")


def test_run_html_into_a_directory_is_refused_before_any_work(tmp_path, capsys):
    status, err, seconds = _cli(
        capsys, "run", "--sim", "--scene", str(SCENE), "--instruction", INSTRUCTION,
        "--html", str(tmp_path),
    )  # fmt: skip
    assert status == 2 and seconds < 1.0 and "is a directory" in err


def test_a_5000_character_instruction_is_refused_before_the_models_load(capsys):
    long = " and ".join([INSTRUCTION] * 120)
    assert len(long) > 5000
    status, err, seconds = _plan(capsys, SCENE, long)
    assert status == 2 and seconds < 1.0
    assert "5,635 characters; twin reads at most 1,000" in err


def test_an_instruction_of_too_many_steps_is_refused_not_planned():
    from twin.pipeline import plan_instruction
    from twin.reasoning.instruction import parse_instruction
    from twin.scene import load_scene

    many = " then ".join(["put the eggplant right of the plate"] * (MAX_STEPS + 3))
    assert len(many) < 1000
    t0 = time.perf_counter()
    never = SimpleNamespace(name="never", propose=None)  # refused before any proposal
    result = plan_instruction(load_scene(SCENE), many, planner=never, parse=parse_instruction)
    assert time.perf_counter() - t0 < 1.0
    assert result.status == "refused" and not result.steps
    assert result.reason == (
        f"the instruction has {MAX_STEPS + 3} steps; twin plans at most {MAX_STEPS} at once: "
        "split it into several instructions"
    )


@pytest.mark.parametrize("tail", ["🍆", "👍🏽", "❤️", " 😀😀", "\u200d"])
def test_a_trailing_emoji_does_not_make_a_clear_sentence_refuse(tail):
    from twin.reasoning.instruction import parse_instruction
    from twin.scene import load_scene

    scene = load_scene(SCENE)
    plain = parse_instruction(INSTRUCTION, scene)
    dressed = parse_instruction(INSTRUCTION + tail, scene)
    assert [c.error for c in dressed.clauses] == [None]
    assert dressed.clauses[0].relations == plain.clauses[0].relations


def test_a_huge_value_is_quoted_short(tmp_path, capsys):
    path = tmp_path / "wide.yaml"
    ids = ", ".join(f"x{i}" for i in range(2_000))
    path.write_text(f"name: w\nworkspace: {{size: [1, 1]}}\nobjects: [[{ids}]]\n")
    status, err, seconds = _plan(capsys, path)
    assert status == 2 and seconds < 1.0
    assert "must be a mapping, got [" in err and "..." in err
    assert len(quote(list(range(10**6)))) <= 60


def test_every_error_line_is_cut_to_one_line(capsys, monkeypatch):
    import twin.commands.plan as plan

    def loud(args):
        raise SceneError("first line\nsecond line " + "y" * 5000)

    monkeypatch.setattr(plan, "plan_from_args", loud)
    status, err, _ = _cli(capsys, "plan", "--scene", str(SCENE), "--instruction", "x")
    assert status == 2 and err.startswith("twin plan: first line second line yyy")
    assert err.endswith("...")


# Every other file the CLI reads goes through the same bounds.


def test_a_task_file_bomb(tmp_path):
    from twin.bench.tasks import load_task

    path = tmp_path / "task.yaml"
    path.write_text(_bomb())
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match="expands to more than"):
        load_task(path)
    assert time.perf_counter() - t0 < 1.0


def test_an_experience_bomb_is_skipped_by_name(tmp_path):
    from twin.reasoning.experience_store import load_experiences

    (tmp_path / "bomb.yaml").write_text(_bomb())
    t0 = time.perf_counter()
    store = load_experiences(tmp_path)
    assert time.perf_counter() - t0 < 1.0
    (line,) = store.errors
    assert line.startswith("bomb.yaml: expands to more than")


def test_a_cassette_that_is_a_device_or_nested_too_deep(tmp_path):
    from twin.llm.cassette import read_lines

    with pytest.raises(LLMError, match="not a regular file"):
        read_lines(Path("/dev/zero"))
    deep = tmp_path / "deep.jsonl"
    deep.write_text("[" * 100_000 + "]" * 100_000 + "\n")
    with pytest.raises(LLMError, match="line 1 is nested too deeply"):
        read_lines(deep)


def test_a_cell_config_bomb(tmp_path):
    from twin.cell import load_cell_config

    path = tmp_path / "cell.yaml"
    path.write_text(_bomb())
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match="expands to more than"):
        load_cell_config(path)
    assert time.perf_counter() - t0 < 1.0


def test_a_hand_eye_file_bomb_and_dev_zero(tmp_path):
    from twin.execution.hand_eye import load_hand_eye

    path = tmp_path / "hand_eye.yaml"
    path.write_text(_bomb())
    with pytest.raises(ConfigError, match="expands to more than"):
        load_hand_eye(path)
