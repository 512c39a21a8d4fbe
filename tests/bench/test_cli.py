"""`twin bench` end to end through twin.cli.main: files, summary counts, report, pictures."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from twin.cli import main

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "benchmarks" / "paper"
TASKS = [str(PAPER / f) for f in ("single-1.yaml", "multiple-3.yaml", "sequential-1.yaml")]


def _read(path: Path):
    return json.loads(path.read_text())


def test_bench_baselines_end_to_end(tmp_path, capsys):
    out = tmp_path / "out"
    rc = main(["bench", *TASKS, "--out", str(out), "--methods", "random,geometric", "--quiet"])
    assert rc == 0
    printed = capsys.readouterr().out
    assert "random" in printed and "geometric" in printed and "report.md" in printed
    for method in ("random", "geometric"):
        for tid in ("single-1", "multiple-3", "sequential-1"):
            j = _read(out / method / f"{tid}.json")
            assert j["instruction"] and j["status"] in ("ok", "refused", "failed")
            assert j["score"]["outcome"] in ("satisfied", "wrong", "refused", "failed")
            assert j["bench"]["method"] == method and j["bench"]["verified"] is False
            assert j["task"]["id"] == tid
            if j["status"] == "ok":
                assert len(j["steps"]) == (2 if tid.startswith("sequential") else 1)
                assert all(len(s["state"]) >= 2 for s in j["steps"])
    # With two methods there is no top-level copy.
    assert not (out / "single-1.json").exists()
    summary = _read(out / "summary.json")
    assert summary["tasks"] == ["single-1", "multiple-3", "sequential-1"]
    assert summary["categories"] == ["single", "multiple", "sequential"]
    for method, s in summary["methods"].items():
        o = s["overall"]
        assert o["tasks"] == 3
        assert o["satisfied"] + o["wrong"] + o["refused"] + o["failed"] == 3
        assert sum(c["tasks"] for c in s["categories"].values()) == 3
        assert sum(c["satisfied"] for c in s["categories"].values()) == o["satisfied"]
        outcomes = list(s["outcomes"].values())
        assert outcomes.count("satisfied") == o["satisfied"]
        assert o["success_rate"] == pytest.approx(o["satisfied"] / 3, abs=1e-4)
        for tid, outcome in s["outcomes"].items():
            assert _read(out / method / f"{tid}.json")["score"]["outcome"] == outcome
    report = (out / "report.md").read_text()
    assert "| Method | Single | Multiple | Sequential | Mean |" in report
    assert "twin bench " in report and "drake" in report and "python" in report
    assert "| random |" in report and "| geometric |" in report
    for f in ("success_rate.png", "pictures/single-1.png", "pictures/sequential-1.png"):
        data = (out / f).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000


def test_single_method_writes_top_level_files_and_is_reproducible(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    args = ["bench", TASKS[0], "--methods", "random", "--seed", "7", "--quiet", "--no-pictures"]
    assert main([*args, "--out", str(a)]) == 0
    assert main([*args, "--out", str(b)]) == 0
    ja, jb = _read(a / "single-1.json"), _read(b / "single-1.json")
    assert ja["steps"] == jb["steps"]
    assert ja == _read(a / "random" / "single-1.json")
    assert not (a / "pictures").exists()


def test_verify_baselines_refuses_instead_of_wrong(tmp_path):
    out = tmp_path / "v"
    rc = main(
        [
            "bench",
            TASKS[0],
            "--out",
            str(out),
            "--methods",
            "geometric",
            "--verify-baselines",
            "--verifier",
            "relations",
            "--quiet",
            "--no-pictures",
        ]
    )
    assert rc == 0
    j = _read(out / "single-1.json")
    assert j["bench"]["verified"] is True and j["bench"]["verifier"] == "relations"
    # Verified, a plan is either satisfied or refused: never a wrong execution here.
    assert j["score"]["outcome"] in ("satisfied", "refused")


def test_bad_arguments_are_one_line_errors(tmp_path, capsys):
    assert main(["bench", TASKS[0], "--out", str(tmp_path), "--methods", "magic"]) == 2
    err = capsys.readouterr().err.strip()
    assert "unknown method(s) magic" in err and "\n" not in err
    assert main(["bench", str(tmp_path / "none.yaml"), "--out", str(tmp_path)]) == 2
    assert "no such task file or folder" in capsys.readouterr().err
    assert main(["bench", TASKS[0], "--out", str(tmp_path), "--jobs", "0"]) == 2
    assert "--jobs must be at least 1" in capsys.readouterr().err


def test_jobs_writes_the_sequential_report(tmp_path):
    args = ["bench", *TASKS, "--methods", "random,geometric", "--quiet", "--no-pictures"]
    assert main([*args, "--out", str(tmp_path / "a")]) == 0
    assert main([*args, "--out", str(tmp_path / "b"), "--jobs", "2"]) == 0
    sa, sb = _read(tmp_path / "a" / "summary.json"), _read(tmp_path / "b" / "summary.json")
    for s in (sa, sb):
        s.pop("command", None)
        s.get("meta", {}).pop("command", None)
        for m in s["methods"].values():
            for part in [m["overall"], *m["categories"].values()]:
                part.pop("mean_wall_s", None)
    assert sa == sb


def _listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.glob("*.yaml")) if folder.exists() else []


@pytest.mark.slow
def test_planner_methods_and_the_learning_curve(tmp_path):
    repo_experiences = _listing(ROOT / "experiences")
    out = tmp_path / "lc"
    rc = main(
        [
            "bench",
            TASKS[0],
            TASKS[1],
            "--out",
            str(out),
            "--methods",
            "no-reference,reference",
            "--verifier",
            "relations",
            "--quiet",
            "--no-pictures",
            "--learning-curve",
            "--epochs",
            "1",
            "--learn-from",
            TASKS[0],
            str(ROOT / "benchmarks" / "extra" / "extra-single-6.yaml"),
        ]
    )
    assert rc == 0
    summary = _read(out / "summary.json")
    for method in ("no-reference", "reference"):
        s = summary["methods"][method]
        assert s["backend"] == "offline" and s["verified"] is True
        assert s["overall"]["mean_llm_calls"] == 0
        for tid in ("single-1", "multiple-3"):
            j = _read(out / method / f"{tid}.json")
            # Verified plans are never wrong executions.
            assert j["score"]["outcome"] in ("satisfied", "refused")
            if j["status"] == "ok":
                assert all(c["ok"] for c in j["steps"][0]["checks"])
    lc = summary["learning_curve"]
    assert [p["learned_tasks"] for p in lc["points"]] == [0, 2]
    assert lc["points"][0]["memory_size"] == 0
    assert sorted(lc["learned_from"]) == ["extra-single-6", "single-1"]
    assert sorted(a["task"] for a in lc["attempts"]) == ["extra-single-6", "single-1"]
    assert lc["points"][-1]["tasks"] == 2
    recorded = sum(len(a["recorded"]) for a in lc["attempts"])
    assert lc["points"][-1]["memory_size"] == recorded == len(_listing(out / "learning" / "memory"))
    assert (out / "learning_curve.png").read_bytes()[:4] == b"\x89PNG"
    assert "## Learning from the past" in (out / "report.md").read_text()
    # The repository's memory is never written.
    assert _listing(ROOT / "experiences") == repo_experiences


@pytest.mark.slow
def test_execute_sim_scores_the_simulated_end_state(tmp_path):
    out = tmp_path / "sim"
    rc = main(
        [
            "bench",
            TASKS[0],
            "--out",
            str(out),
            "--methods",
            "reference",
            "--execute",
            "sim",
            "--quiet",
        ]
    )
    assert rc == 0
    j = _read(out / "single-1.json")
    assert j["status"] == "ok"
    ex = j["executed"]
    assert ex["completed"] is True and len(ex["state"]) == 2
    planned = {o["id"]: o["pose"] for o in j["steps"][-1]["state"]}
    for o in ex["state"]:
        # The simulated eggplant ends near its planned pose (the plate does not move).
        assert abs(o["pose"][0] - planned[o["id"]][0]) < 0.03
        assert abs(o["pose"][1] - planned[o["id"]][1]) < 0.03
    # The simulated arm put the eggplant on the plate without touching anything else: the
    # executed end state satisfies the task, and the summary counts no collision.
    assert ex["collision_free"] is True
    assert j["score"]["steps"][0]["detail"].startswith("executed: ")
    assert j["score"]["steps"][0]["met"] is True and j["score"]["outcome"] == "satisfied"
    summary = _read(out / "summary.json")
    assert summary["execute"] == "sim" and "--execute sim" in summary["command"]
    overall = summary["methods"]["reference"]["overall"]
    assert overall["executed"] == 1 and overall["collisions"] == 0
    assert "Simulated executions" in (out / "report.md").read_text()


def test_cassette_backend_pending_then_answered_by_hand(tmp_path):
    cassette = tmp_path / "bench.jsonl"
    args = ["bench", TASKS[0], "--methods", "no-reference", "--llm", f"cassette:{cassette}"]
    args += ["--verifier", "relations", "--quiet", "--no-pictures"]
    assert main([*args, "--out", str(tmp_path / "a")]) == 0
    first = _read(tmp_path / "a" / "single-1.json")
    assert first["status"] == "failed" and first["score"]["outcome"] == "failed"
    assert first["bench"]["backend"] == f"cassette:{cassette}"
    pending = tmp_path / "bench.jsonl.pending.jsonl"
    request = json.loads(pending.read_text().splitlines()[0])
    # Answer it as a person would: the eggplant turned upright, just right of the plate.
    reply = {
        "placements": [{"id": "eggplant", "x": 0.22, "y": 0.02, "yaw_deg": 90, "on": None}],
        "relations": [["right_of", "eggplant", "plate"]],
        "reasoning": "right of the plate, turned to fit",
    }
    request["response"] = json.dumps(reply)
    cassette.write_text(json.dumps(request) + "\n")
    assert main([*args, "--out", str(tmp_path / "b")]) == 0
    second = _read(tmp_path / "b" / "single-1.json")
    assert second["status"] == "ok" and second["score"]["outcome"] == "satisfied"
    assert second["llm_calls"] == 1 and second["bench"]["llm_calls"] == 1
    summary = _read(tmp_path / "b" / "summary.json")
    assert summary["methods"]["no-reference"]["overall"]["mean_llm_calls"] == 1


def test_no_verify_accepts_the_first_proposal_of_every_method(tmp_path):
    out = tmp_path / "nv"
    args = ["bench", TASKS[0], "--out", str(out), "--methods", "no-reference,geometric"]
    assert main([*args, "--no-verify", "--quiet", "--no-pictures"]) == 0
    for method in ("no-reference", "geometric"):
        j = _read(out / method / "single-1.json")
        assert j["bench"]["verified"] is False and j["bench"]["verifier"] == "none"
        assert j["status"] == "ok" and j["steps"][0]["rounds"] == 1
        assert [c["check"] for c in j["steps"][0]["checks"]] == ["sanity", "unverified"]
    assert "--no-verify" in _read(out / "summary.json")["command"]
