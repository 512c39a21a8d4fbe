"""A crash in one task is that task's failure and the benchmark goes on; a stack of supports
("stack the coasters") is judged, not a crash (issue 22)."""

from __future__ import annotations

import dataclasses

import yaml

from twin.bench.methods import build_methods
from twin.bench.runner import run_benchmark
from twin.bench.tasks import task_from_dict
from twin.pipeline import plan_instruction
from twin.scene import scene_from_dict
from twin.verification.stability import aspect_problem

COASTERS = {
    "name": "coasters",
    "workspace": {"size": [0.7, 0.5]},
    "objects": [
        {"id": f"coaster_{i}", "label": "coaster", "shape": "cylinder",
         "size": [0.1, 0.1, 0.006], "pose": [-0.2 + 0.15 * i, 0.0, 0], "support": True}
        for i in (1, 2, 3)
    ],
}  # fmt: skip


def test_a_stack_of_supports_only_is_judged_not_a_crash():
    scene = scene_from_dict(COASTERS)
    top = dataclasses.replace(scene.get("coaster_2"), on="coaster_1", z=0.006)
    stacked = scene.replaced(top)
    assert aspect_problem(stacked, stacked.get("coaster_2")) is None
    (m,) = build_methods(["reference"])
    result = plan_instruction(
        scene, "stack the coasters", planner=m.planner, parse=m.parse, verifier=m.verifier
    )
    assert result.status in ("ok", "refused"), result.reason
    assert "unexpected error" not in (result.reason or "")


def test_a_crashing_task_fails_alone_and_the_run_goes_on(tmp_path):
    scene = {
        "name": "two", "workspace": {"size": [0.7, 0.5]},
        "objects": [
            {"id": "cup", "label": "cup", "shape": "cylinder", "size": [0.08, 0.08, 0.1],
             "pose": [-0.2, 0.0, 0]},
            {"id": "plate", "label": "plate", "shape": "cylinder", "size": [0.2, 0.2, 0.02],
             "pose": [0.15, 0.0, 0], "support": True},
        ],
    }  # fmt: skip
    (tmp_path / "two.yaml").write_text(yaml.safe_dump(scene))
    tasks = [
        task_from_dict(
            {"id": f"t{i}", "scene": "two.yaml", "instruction": text,
             "expect": [{"all": [["on", "cup", "plate"]]}]},
            path=tmp_path / f"t{i}.yaml",
        )
        for i, text in enumerate(["BOOM put the cup on the plate", "put the cup on the plate"])
    ]  # fmt: skip
    (method,) = build_methods(["reference"])
    parse = method.parse

    def exploding(text, *a, **kw):
        if text.startswith("BOOM"):
            raise ValueError("min() arg is an empty sequence")
        return parse(text, *a, **kw)

    method = dataclasses.replace(method, parse=exploding)
    runs = run_benchmark(tasks, [method], progress=False)
    assert [r.score.outcome for r in runs] == ["failed", "satisfied"]
    assert runs[0].result.reason == "unexpected error: ValueError: min() arg is an empty sequence"


def test_a_slip_the_simulator_saw_fails_the_task_it_is_not_scored_as_done():
    # physical3's dental-1: the probe slipped out at the lift, the executed section listed the
    # slip, and the run was scored from the end state as a wrong execution.
    from pathlib import Path

    from twin.bench.runner import run_task
    from twin.bench.tasks import load_task

    root = Path(__file__).resolve().parents[2]
    task = load_task(root / "benchmarks" / "paper" / "single-1.yaml")
    (m,) = build_methods(["reference"])

    def slipping(scene, result):
        return scene, {"slips": [{"id": "x", "t": 2.5, "drift_m": 0.41, "turn_deg": 90.2}]}

    run = run_task(task, m, execute=slipping)
    assert run.score.outcome == "failed"
    assert "x slipped in the grip (410 mm, 90 deg)" in run.score.reason

    def holding(scene, result):
        return scene, {"slips": []}

    assert run_task(task, m, execute=holding).score.outcome != "failed"
