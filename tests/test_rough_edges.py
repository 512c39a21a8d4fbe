"""Rough edges a new user hit, one test each (the --no-wait URL and the page's permissions
are in test_cell_viz; the YAML bombs and friends in test_hostile_input)."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest

from twin.cli import main

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "examples" / "scenes" / "eggplant_and_plate.yaml"
INSTRUCTION = "put the eggplant on the right of the plate"


def _err_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    return err


def test_a_missing_cassette_is_named_and_no_pending_file_is_written(tmp_path, capsys):
    cassette = tmp_path / "MISSING.jsonl"
    argv = ["plan", "--scene", str(SCENE), "--instruction", INSTRUCTION]
    assert main([*argv, "--llm", f"cassette:{cassette}"]) == 2
    err = _err_line(capsys)
    assert f"the cassette {cassette} does not exist" in err and "--record" in err
    assert list(tmp_path.iterdir()) == []


def test_recording_a_new_cassette_is_still_allowed(monkeypatch):
    from twin.llm.factory import check_llm_spec

    monkeypatch.setenv("ANTHROPIC_API_KEY", "sk-test")
    check_llm_spec("cassette:/nowhere/new.jsonl=anthropic:m", record=True)


def test_anthropic_without_a_key_is_said_before_the_heavy_imports(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "ANTHROPIC_API_KEY"}
    code = (
        "import sys, time; t = time.process_time(); import twin.cli as c\n"
        "s = c.main(['plan', '--scene', sys.argv[1], '--instruction', 'x', '--llm', 'anthropic:x'])\n"
        "print(s, time.process_time() - t, 'torch' in sys.modules, 'anthropic' in sys.modules)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, str(SCENE)], env=env, capture_output=True, text=True,
        timeout=120, cwd=tmp_path,
    )  # fmt: skip
    status, cpu, torch, anthropic = out.stdout.split()
    assert status == "2" and torch == "False" and anthropic == "False"
    assert float(cpu) < 1.5
    assert out.stderr.strip() == (
        "twin plan: set ANTHROPIC_API_KEY to use anthropic:x (or replay a recorded cassette "
        "with --llm cassette:FILE)"
    )


def test_an_empty_search_is_refused(capsys):
    assert main(["experiences", "search", "  "]) == 2
    assert "search needs some words" in _err_line(capsys)


def test_experiences_list_columns_line_up_with_long_ids(experiences_copy, capsys):
    from twin.reasoning.experience import experience_from_dict
    from twin.reasoning.experience_store import load_experiences

    store = load_experiences(experiences_copy)
    data = store.get("cup_on_saucer").to_yaml()
    data["id"] = "a_very_long_learned_experience_id_" + "x" * 30
    store.save(experience_from_dict(data, source="test"))
    assert main(["experiences", "--experiences", str(experiences_copy), "list"]) == 0
    lines = [line for line in capsys.readouterr().out.splitlines() if "human" in line]
    assert len(lines) == len(store.experiences) + 1
    starts = {line.index(" human ") for line in lines}
    assert len(starts) == 1  # the origin column starts at one place on every line


def test_an_unknown_experience_names_a_few_and_the_count(experiences_copy, capsys):
    assert (
        main(["experiences", "--experiences", str(experiences_copy), "show", "cup_on_sacuer"]) == 2
    )
    err = _err_line(capsys)
    n = len(list(experiences_copy.glob("*.yaml")))
    assert f"({n} known: cup_on_saucer, " in err and f"and {n - 3} more" in err
    assert "twin experiences list shows them all" in err and "tomato_in_front_of_plate" not in err


def test_perceive_details_without_json_is_an_error(capsys):
    t0 = time.perf_counter()
    assert main(["perceive", "--scene", str(SCENE), "--details"]) == 2
    assert time.perf_counter() - t0 < 1.0
    assert "--details adds to the JSON output: use --json --details" in _err_line(capsys)


def test_atomic_writes_respect_the_umask(tmp_path):
    from twin.scene import write_atomically

    old = os.umask(0o027)
    try:
        write_atomically(tmp_path / "page.html", "<html></html>")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "page.html").stat().st_mode) == 0o640


@pytest.mark.parametrize("word", ["TWIN_HOME", "experiences forget"])
def test_the_quick_start_says_the_demo_remembers_and_how_to_forget(word):
    readme = (ROOT / "README.md").read_text()
    quick = readme.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    assert word in quick


def test_a_reader_that_goes_away_ends_the_output_quietly(tmp_path):
    # `twin experiences list | head -0`: the pipe's read end is closed before twin writes.
    read, write = os.pipe()
    os.close(read)
    try:
        done = subprocess.run(
            [sys.executable, "-m", "twin", "experiences", "list"],
            stdout=write, stderr=subprocess.PIPE, text=True, timeout=120,
            env=dict(os.environ, TWIN_HOME=str(tmp_path)),
        )  # fmt: skip
    finally:
        os.close(write)
    assert done.returncode == 141 and done.stderr == ""
