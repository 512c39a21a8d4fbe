"""`twin plan` and `twin bench` on a crowded table: moved_aside in the JSON, in words and
in --explain, and --no-make-room refusing with the object in the way."""

from __future__ import annotations

import json
from pathlib import Path

from twin.cli import main

CLUTTER = Path(__file__).resolve().parents[2] / "benchmarks" / "clutter"
BREAKFAST = str(CLUTTER / "scenes" / "breakfast.yaml")
PLAN = ["plan", "--scene", BREAKFAST, "--verifier", "relations", "--no-reference"]


def test_plan_json_words_and_explain_report_the_moved_aside_bystander(capsys):
    assert main([*PLAN, "--instruction", "put the pear on the saucer", "--json"]) == 0
    step = json.loads(capsys.readouterr().out)["steps"][0]
    assert [a["id"] for a in step["moved_aside"]] == ["cup"]
    assert len(step["moved_aside"][0]["to"]) == 3 and step["moved_aside"][0]["why"]
    assert main([*PLAN, "--instruction", "put the pear on the saucer"]) == 0
    words = capsys.readouterr().out
    assert "first move cup aside" in words
    assert words.index("first move cup aside") < words.index("move pear")
    assert main([*PLAN, "--instruction", "put the pear on the saucer", "--explain"]) == 0
    assert "moved aside first: cup" in capsys.readouterr().out


def test_no_make_room_refuses_and_names_what_is_in_the_way(capsys):
    # The desk's pen lies against the book along its whole length (breakfast's spoon has a
    # free grasp slid along it, past the salt shaker, so it is not boxed in).
    desk = ["plan", "--scene", str(CLUTTER / "scenes" / "desk.yaml"), "--verifier", "relations"]
    code = main([*desk, "--instruction", "put the pen in front of the coaster", "--no-make-room"])
    assert code == 3
    out = capsys.readouterr().out
    assert "book" in out and "boxed in" in out and "--no-make-room" in out


def test_bench_no_make_room_refuses_the_making_room_tasks(tmp_path, capsys):
    tasks = [str(CLUTTER / "dev" / n) for n in ("breakfast-taken.yaml", "breakfast-near.yaml")]
    args = ["bench", *tasks, "--out", str(tmp_path), "--methods", "reference", "--quiet"]
    args += ["--verifier", "relations", "--no-pictures", "--no-make-room"]
    assert main(args) == 0
    taken = json.loads((tmp_path / "clutter-breakfast-taken.json").read_text())
    near = json.loads((tmp_path / "clutter-breakfast-near.json").read_text())
    assert taken["status"] == "refused" and "cup" in taken["reason"]
    assert near["score"]["outcome"] == "satisfied"
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert "--no-make-room" in summary["command"]


def test_run_takes_no_make_room_too():
    from twin.cli import build_parser

    args = build_parser().parse_args(
        ["run", "--sim", "--scene", BREAKFAST, "--instruction", "x", "--no-make-room"]
    )
    assert args.no_make_room is True
