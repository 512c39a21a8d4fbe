"""`twin run --sim --disturb`: the simulated table disagrees with the plan, and the loop
notices (the recovery is simulated, not assumed)."""

import json
import math
import shutil

import pytest

from twin.errors import ConfigError
from twin.execution.disturb import (
    RANDOM_NUDGE_M,
    Disturbance,
    fitted,
    nudged,
    parse_disturbance,
    random_disturbance,
    removed,
)
from twin.scene import load_scene

SCENE = "examples/scenes/eggplant_and_plate.yaml"
KITCHEN = "examples/scenes/kitchen_five.yaml"
INSTRUCTION = "put the eggplant on the right of the plate"


def test_the_command_line_forms_and_their_errors():
    assert parse_disturbance("nudge:eggplant:0.03:-0.01") == Disturbance(
        "nudge", "eggplant", 0.03, -0.01
    )
    assert parse_disturbance("slip:carrot") == Disturbance("slip", "carrot")
    assert parse_disturbance("remove:plate") == Disturbance("remove", "plate")
    assert parse_disturbance("random:7") == 7
    for bad in ("push:egg", "nudge:egg:1", "nudge:egg:x:0", "slip:", "random:x", "nudge:egg:3:0"):
        with pytest.raises(ConfigError, match=r"--disturb"):
            parse_disturbance(bad)


def test_random_disturbances_are_reproducible_and_of_every_kind():
    scene = load_scene(KITCHEN)
    picked = ["carrot", "potato"]
    drawn = [random_disturbance(seed, scene, picked) for seed in range(60)]
    assert drawn == [random_disturbance(seed, scene, picked) for seed in range(60)]
    assert {d.kind for d in drawn} == {"nudge", "slip", "remove"}
    for d in drawn:
        assert scene.has(d.object_id) and 0 <= d.after_pick < len(picked)
        if d.kind == "slip":
            assert d.object_id in picked
        if d.kind == "nudge":
            assert RANDOM_NUDGE_M[0] - 1e-9 <= d.distance_m <= RANDOM_NUDGE_M[1] + 1e-9


def test_a_drawn_nudge_turns_until_the_object_stays_on_the_table_and_clear():
    from twin.geometry import polygon_gap

    scene = load_scene(KITCHEN)
    # Straight off the table's right edge: turned, the same length, to somewhere free.
    d = Disturbance("nudge", "pineapple", 0.08, 0.0, seed=3)
    f = fitted(scene, d)
    assert f != d and f.distance_m == pytest.approx(math.hypot(f.dx, f.dy))
    assert RANDOM_NUDGE_M[0] <= f.distance_m <= RANDOM_NUDGE_M[1]
    after = nudged(scene, f)
    moved = after.get("pineapple")
    assert scene.workspace.contains(moved, tolerance=0.0)
    for o in after.objects:
        if o.id != "pineapple":
            assert polygon_gap(moved.footprint(), o.footprint()) > 0.0
    # An explicit nudge is applied as given.
    explicit = Disturbance("nudge", "pineapple", 0.08, 0.0)
    assert fitted(scene, explicit) is explicit


def test_a_nudged_support_carries_what_rests_on_it_and_a_removed_one_drops_it():
    scene = load_scene("examples/scenes/potatoes_and_plate.yaml")
    on_plate = [o for o in scene.objects if o.on == "plate"]
    if not on_plate:
        plate = scene.get("plate")
        first = next(o for o in scene.objects if not o.support)
        scene = scene.replaced(first.moved(plate.pose, on="plate"))
        on_plate = [scene.get(first.id)]
    after = nudged(scene, Disturbance("nudge", "plate", 0.02, 0.01))
    for o in on_plate:
        moved = after.get(o.id)
        assert (moved.pose.x, moved.pose.y) == pytest.approx((o.pose.x + 0.02, o.pose.y + 0.01))
        assert moved.on == "plate"
    gone = removed(scene, "plate")
    assert not gone.has("plate") and all(gone.get(o.id).on is None for o in on_plate)


def _run(capsys, tmp_path, *extra):
    from twin.cli import main

    memory = tmp_path / "experiences"
    if not memory.exists():
        shutil.copytree("experiences", memory, ignore=shutil.ignore_patterns(".*", "robot_*"))
    rc = main(
        ["run", "--sim", "--scene", SCENE, "--instruction", INSTRUCTION]
        + ["--experiences", str(memory), "--json", *extra]
    )
    captured = capsys.readouterr()
    return rc, json.loads(captured.out), captured.err, memory


@pytest.mark.slow  # a simulated run, a look and a re-plan: ~20 s
def test_a_nudge_after_release_is_seen_and_replanned_and_a_relation_still_holding_costs_no_move(
    capsys, tmp_path
):
    # 5 cm behind where it was set, the eggplant is still right of the plate: the look sees
    # the nudge and re-plans from the table as seen, and the re-plan moves nothing (a
    # relation that already holds costs no move). A re-plan that picks again is
    # test_a_slipped_grasp_is_seen_and_the_object_picked_again.
    rc, out, err, memory = _run(capsys, tmp_path, "--disturb", "nudge:eggplant:0:0.05")
    assert rc == 0, err
    ex = out["executed"]
    assert out["disturbances"] == [Disturbance("nudge", "eggplant", 0.0, 0.05).to_json()]
    (only,) = ex["looks"]
    assert only["action"] == "replan"
    (dev,) = only["deviations"]
    assert dev["id"] == "eggplant" and dev["distance_m"] == pytest.approx(0.05, abs=0.005)
    assert ex["loop"] == "done" and ex["replans"] == 1 and ex["satisfied"] is True
    assert [e["event"] for e in ex["log"]].count("grasped eggplant") == 1
    # `executed` reports the table as seen, the re-plan's final state (the nudged eggplant
    # left where it is) and the difference.
    assert ex["state"] == ex["observed"]
    assert {s["id"] for s in ex["planned"]} == {"eggplant", "plate"}
    egg = next(s for s in ex["planned"] if s["id"] == "eggplant")["pose"]
    assert egg[1] == pytest.approx(0.02 + 0.05, abs=0.015)
    assert all(d["distance_m"] < 0.015 for d in ex["difference"])
    (remembered,) = out["remembered"]
    assert (memory / f"{remembered}.yaml").exists()


@pytest.mark.slow  # two simulated runs with a look after each: ~25 s
def test_a_slipped_grasp_is_seen_and_the_object_picked_again(capsys, tmp_path):
    rc, out, err, _ = _run(capsys, tmp_path, "--disturb", "slip:eggplant")
    assert rc == 0, err
    ex = out["executed"]
    assert any("grasp of eggplant slips" in e["event"] for e in ex["log"])
    first = ex["looks"][0]
    assert first["action"] == "replan" and first["deviations"][0]["id"] == "eggplant"
    # The simulation saw the object leave the fingers, and the look that followed says so.
    assert [s["id"] for s in first["slips"]] == ["eggplant"] and ex["slips"][0]["drift_m"] > 0.005
    # It fell back near where it was taken, far from where the plan put it.
    assert first["deviations"][0]["distance_m"] > 0.2
    assert ex["loop"] == "done" and ex["satisfied"] is True


@pytest.mark.slow  # one simulated run and a look: ~15 s
def test_an_object_removed_stops_the_run_and_nothing_is_remembered(capsys, tmp_path):
    rc, out, err, memory = _run(capsys, tmp_path, "--disturb", "remove:plate")
    assert rc == 4
    lines = err.strip().splitlines()
    assert lines[-1].startswith("twin run: stopped: plate vanished") and "Traceback" not in err
    ex = out["executed"]
    assert ex["loop"] == "stopped" and ex["satisfied"] is False
    assert ex["completed"] is False
    assert not out.get("remembered") and not list(memory.glob("robot_*.yaml"))


@pytest.mark.slow  # one simulated run: ~15 s
def test_an_open_loop_run_that_ends_off_the_plan_says_so(capsys, tmp_path):
    # Nobody looks (--no-look), but the plant's end state shows the eggplant fell out of a
    # slipping grasp, far from where the plan set it; nothing is remembered.
    _, out, err, memory = _run(capsys, tmp_path, "--no-look", "--disturb", "slip:eggplant")
    off = out["executed"]["off_plan"]
    assert [d["id"] for d in off] == ["eggplant"], off
    assert off[0]["distance_m"] > 0.2
    assert "twin run: the simulated table ended off the plan: eggplant is" in err
    assert not out.get("remembered") and not list(memory.glob("robot_*.yaml"))


def test_disturb_is_only_for_the_simulation(capsys):
    from twin.cli import main

    rc = main(
        ["run", "--real", "--robot-ip", "127.0.0.9", "--scene", SCENE]
        + ["--instruction", INSTRUCTION, "--disturb", "slip:eggplant"]
    )
    err = capsys.readouterr().err
    assert rc == 2 and "--disturb" in err and "--sim" in err
