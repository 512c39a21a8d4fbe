"""Restore goals the default twin verifier accepts: verifier clearance, margin, finger room,
repairs from typed findings, execution order; and the Meshcat ghosts of remembered places."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from twin.plan import Finding
from twin.reasoning.preferences.goal import Repair, build_goal
from twin.reasoning.preferences.memory import (
    memory_from_scene_files,
    memory_json,
    reading_words,
    restore_clause,
)
from twin.reasoning.preferences.view import REMEMBERED_PATH, draw_remembered
from twin.relations import gap, holds
from twin.scene import load_scene

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "benchmarks" / "preference" / "scenes"
DESK_MEMORY = [SCENES / f"desk_mem_{i}.yaml" for i in range(1, 5)]

WORKSPACE = {"size": [0.8, 0.55]}


def _box(oid, pose, size, **kw):
    return {"id": oid, "label": kw.pop("label", oid), "shape": "box", "size": size,
            "pose": pose, "mass": 0.2, **kw}  # fmt: skip


def _write(path: Path, objects, **top) -> Path:
    path.write_text(yaml.safe_dump({**top, "workspace": WORKSPACE, "objects": objects}))
    return path


def test_the_remembered_places_are_drawn_as_ghosts_in_meshcat(monkeypatch):
    # A local Meshcat (localhost only): the tests' DRAKE_ALLOW_NETWORK=none forbids it.
    monkeypatch.setenv("DRAKE_ALLOW_NETWORK", "meshcat")
    msgpack = pytest.importorskip("msgpack")
    from pydrake.geometry import Meshcat, MeshcatParams

    memory = memory_from_scene_files(DESK_MEMORY, today="2026-12-21")
    scene = load_scene(SCENES / "desk_messy_1.yaml")
    clause = restore_clause("tidy up the desk", scene, memory)
    goal = clause.goal
    assert goal is not None and goal.ghosts
    section = memory_json(goal, clause.ask, reading_words(goal, scene, clause.ask))
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    drawn = draw_remembered(meshcat, scene, section)
    assert drawn == len(goal.ghosts)
    for ghost in goal.ghosts:
        path = f"{REMEMBERED_PATH}/{ghost.id}"
        assert meshcat.HasPath(path), path
        message = msgpack.unpackb(meshcat._GetPackedTransform(path))
        m = np.array(message["matrix"]).reshape(4, 4).T  # column-major
        assert m[0, 3] == pytest.approx(ghost.pose.x, abs=1e-9)
        assert m[1, 3] == pytest.approx(ghost.pose.y, abs=1e-9)
        yaw = math.atan2(m[1, 0], m[0, 0])
        assert math.cos(yaw - ghost.pose.yaw) == pytest.approx(1.0, abs=1e-9)
    ghost_ids = {g.id for g in goal.ghosts}
    others = [o.id for o in scene.objects if o.id not in ghost_ids]
    assert others and not any(meshcat.HasPath(f"{REMEMBERED_PATH}/{o}") for o in others)
    # Drawn again with no goal: the ghosts are gone.
    assert draw_remembered(meshcat, scene, {}) == 0
    assert not meshcat.HasPath(f"{REMEMBERED_PATH}/{goal.ghosts[0].id}")


def _tight_table(tmp_path: Path):
    """A remembered arrangement whose pair stood 2 mm apart (under the verifier's 5 mm),
    and today's table with both moved away."""
    remembered = [
        _box("laptop", [-0.05, 0.05, 0], [0.32, 0.22, 0.02], label="laptop"),
        _box("box_a", [0.22, -0.1, 0], [0.05, 0.05, 0.08], label="tea box"),
        _box("box_b", [0.272, -0.1, 0], [0.05, 0.05, 0.08], label="coffee tin"),
    ]
    today = [
        remembered[0],
        _box("box_a", [-0.25, -0.2, 0], [0.05, 0.05, 0.08], label="tea box"),
        _box("box_b", [0.05, -0.2, 0], [0.05, 0.05, 0.08], label="coffee tin"),
    ]
    mem = _write(tmp_path / "mem.yaml", remembered, recorded="2026-12-20")
    now = _write(tmp_path / "now.yaml", today)
    return mem, now


def test_a_tight_remembered_pair_is_restored_with_the_verifiers_clearance(tmp_path):
    mem, now = _tight_table(tmp_path)
    memory = memory_from_scene_files([mem], today="2026-12-21")
    scene = load_scene(now)
    clause = restore_clause("tidy up the table", scene, memory)
    assert clause.error is None, clause.error
    goal = clause.goal
    final = scene.replaced(*(scene.get(p.id).moved(p.pose, on=p.on) for p in goal.placements))
    assert {"box_a", "box_b"} <= set(goal.moved)
    assert gap(final.get("box_a"), final.get("box_b")) >= 0.005
    assert all(holds(final, r) for r in goal.relations)
    assert any(r.name == "together" for r in goal.relations)


def test_a_tight_remembered_pair_passes_the_twin_verifier(tmp_path):
    from twin.bench.methods import build_methods
    from twin.bench.runner import run_task
    from twin.bench.tasks import load_task

    mem, now = _tight_table(tmp_path)
    task_file = tmp_path / "task.yaml"
    task_file.write_text(
        yaml.safe_dump(
            {
                "id": "tight-1",
                "category": "restore",
                "scene": now.name,
                "memory": [mem.name],
                "today": "2026-12-21",
                "instruction": "tidy up the table",
                "expect": [
                    {"all": [["together", "box_a", "box_b"], ["left_of", "box_a", "box_b"]]}
                ],
            }
        )
    )
    method = build_methods(["reference"], verifier="twin")[0]
    run = run_task(load_task(task_file), method)
    assert run.result.status == "ok", run.result.reason
    assert run.score.satisfied, run.score.reason
    state = run.result.steps[-1].state
    assert gap(state.get("box_a"), state.get("box_b")) >= 0.005


def _pick_table(tmp_path: Path):
    """Today a short block stands with a tall tin 8 mm beside it, where the open fingers go
    down at the block's pick; both are restored to places far apart."""
    remembered = [
        _box("laptop", [-0.05, 0.1, 0], [0.32, 0.22, 0.02], label="laptop"),
        _box("block", [0.25, -0.15, 0], [0.05, 0.04, 0.03], label="block"),
        _box("tin", [-0.28, -0.15, 0], [0.05, 0.05, 0.12], label="tin"),
    ]
    today = [
        remembered[0],
        _box("block", [0.0, -0.16, 0], [0.05, 0.04, 0.03], label="block"),
        # Beside the block across its width (the axis the RG2 closes along).
        _box("tin", [0.0, -0.16 + 0.02 + 0.008 + 0.025, 0], [0.05, 0.05, 0.12], label="tin"),
    ]
    mem = _write(tmp_path / "mem.yaml", remembered, recorded="2026-12-20")
    now = _write(tmp_path / "now.yaml", today)
    return memory_from_scene_files([mem], today="2026-12-21"), load_scene(now)


def test_a_pick_blocked_by_a_restored_neighbour_goes_after_it(tmp_path):
    from twin.footprints import finger_blockers

    memory, scene = _pick_table(tmp_path)
    assert "tin" in finger_blockers(scene, scene.get("block"))
    clause = restore_clause("tidy up the table", scene, memory)
    assert clause.error is None, clause.error
    order = [p.id for p in clause.goal.placements]
    assert order.index("tin") < order.index("block")


def test_a_pick_finding_orders_the_blocker_first_and_a_bystander_is_refused(tmp_path):
    from twin.plan import Refusal
    from twin.reasoning.preferences.memory import learn

    memory, scene = _pick_table(tmp_path)
    arrangement = memory.arrangements[-1]
    goal = build_goal(scene, arrangement, None)
    order = [p.id for p in goal.placements]
    first, then = order
    # The verifier found `first`'s pick blocked by `then`, still standing where it was.
    hit = Finding(object_id=first, reason="collision", phase="pick", obstacle=then,
                  robot_part="gripper:rg2_left_finger")  # fmt: skip
    repair = learn(Repair(), goal, (hit,), round_no=0)
    assert repair.before == ((then, first),)
    again = build_goal(scene, arrangement, None, repair=repair)
    assert [p.id for p in again.placements] == [then, first]
    # A pick blocked by what the goal does not move: no placement changes it.
    stuck = Finding(object_id=first, reason="collision", phase="pick", obstacle="laptop")
    assert isinstance(learn(Repair(), goal, (stuck,), round_no=0), Refusal)
    # A place the fingers hit: that pose is excluded and the next one is elsewhere.
    place = Finding(object_id=first, reason="collision", phase="place", obstacle="laptop",
                    robot_part="gripper:rg2_left_finger")  # fmt: skip
    repair = learn(Repair(), goal, (place,), round_no=0)
    was = next(p.pose for p in goal.placements if p.id == first)
    assert repair.excluded == ((first, was),) and first in repair.turned
    moved = build_goal(scene, arrangement, None, repair=repair)
    now = next(p.pose for p in moved.placements if p.id == first)
    assert math.hypot(now.x - was.x, now.y - was.y) >= 0.03 - 1e-9


P3 = ROOT / "benchmarks" / "preference3" / "scenes"


def _bench_memory():
    return memory_from_scene_files(
        [P3 / "wb_mem_monday.yaml", P3 / "wb_mem_saturday.yaml"], today="2026-12-21"
    )


def test_a_restore_moves_aside_the_bystander_standing_where_its_object_belongs():
    # pref3-wb-11: the mug (no rule: it stays unless it must move) stands on the pliers'
    # spot in front of the vise; no pose where the pliers' remembered relations hold is
    # free of it even at zero clearance, so it is moved aside first (SPEC "Making room").
    scene = load_scene(P3 / "wb_now_3.yaml")
    clause = restore_clause("pliers go back where they live", scene, _bench_memory())
    assert clause.error is None, clause.error
    goal = clause.goal
    assert [m.id for m in goal.moved_aside] == ["mug"] and goal.moved == ("pliers",)
    cleared = scene.replaced(*(scene.get(m.id).moved(m.pose, on=None) for m in goal.moved_aside))
    final = cleared.replaced(*(cleared.get(p.id).moved(p.pose, on=p.on) for p in goal.placements))
    assert all(holds(final, r) for r in goal.relations)
    from twin.relations import validity_violations

    assert not list(validity_violations(scene, final, concerned=["pliers", "mug"]))


def test_a_restore_moves_no_bystander_where_a_place_is_free_and_asks_when_room_is_off(tmp_path):
    from twin.plan import Refusal, StepRequest
    from twin.reasoning.preferences.memory import MemoryPlanner

    # Room beside the cup: the block goes there, nothing is moved aside.
    board = _box("board", [0.0, 0.12, 0], [0.40, 0.20, 0.01])
    mem = _write(tmp_path / "mem.yaml",
                 [board, _box("block", [0.0, -0.03, 0], [0.05, 0.05, 0.05])],
                 name="m", recorded="2026-12-20")  # fmt: skip
    now = _write(tmp_path / "now.yaml",
                 [board, _box("block", [0.28, -0.18, 0], [0.05, 0.05, 0.05]),
                  _box("cup", [0.0, -0.03, 0], [0.06, 0.06, 0.09])])  # fmt: skip
    scene = load_scene(now)
    clause = restore_clause("put the block back", scene, memory_from_scene_files([mem]))
    assert clause.error is None, clause.error
    assert clause.goal.moved_aside == () and clause.goal.moved == ("block",)
    # Where the place is taken for certain, making room off: refused naming the bystander.
    scene = load_scene(P3 / "wb_now_3.yaml")
    text = "pliers go back where they live"
    memory = _bench_memory()
    clause = restore_clause(text, scene, memory)
    planner = MemoryPlanner(type("Inner", (), {"name": "offline"})(), memory)
    request = StepRequest(scene=scene, clause=text, instruction=text, parsed=clause,
                          make_room=False)  # fmt: skip
    out = planner.propose(request)
    assert isinstance(out, Refusal) and out.needs_aside == ("mug",)
