"""Remembered arrangements: restore / put-away goals, rules by kind, the memory and the CLI."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path

import pytest

from twin.bench.methods import build_methods
from twin.bench.runner import run_task
from twin.bench.tasks import load_task
from twin.reasoning.preferences.arrangement import (
    arrangement_from_dict,
)
from twin.reasoning.preferences.memory import (
    PreferenceMemory,
    memory_from_scene_files,
    restore_clause,
    with_memory,
)
from twin.reasoning.preferences.reading import DAY, LATEST, NAME, read_restore
from twin.reasoning.preferences.rules import rule_for
from twin.scene import load_scene

ROOT = Path(__file__).resolve().parents[2]
SET = ROOT / "benchmarks" / "preference"
SCENES = SET / "scenes"
DESK_MEMORY = [SCENES / f"desk_mem_{i}.yaml" for i in range(1, 5)]
TODAY = dt.date(2026, 12, 21)


@pytest.fixture(scope="module")
def desk_memory() -> PreferenceMemory:
    return memory_from_scene_files(DESK_MEMORY, today=TODAY.isoformat())


def test_memory_scene_files_keep_their_day_and_name(desk_memory):
    first, _, third, last = desk_memory.arrangements
    assert (first.name, first.recorded) == ("work mode", "2026-12-14")
    assert (third.name, third.recorded) == ("weekend", "2026-12-19")
    assert last.name is None and last.recorded == "2026-12-20"
    again = arrangement_from_dict(first.to_yaml())
    assert again.ids == first.ids and again.name == first.name and again.recorded == "2026-12-14"


def test_reading_says_which_objects_and_which_arrangement():
    scene = load_scene(SCENES / "desk_messy_1.yaml")
    names = ["work mode", "weekend"]
    tidy = read_restore("tidy up the desk", scene, names=names, today=TODAY)
    assert tidy.kind == "restore" and tidy.objects is None and tidy.select == LATEST
    mug = read_restore("put the mug where it belongs", scene, names=names, today=TODAY)
    assert mug.kind == "put-away" and mug.objects == ("mug",)
    markers = read_restore("put the markers away", scene, names=names, today=TODAY)
    assert set(markers.objects) == {"marker_1", "marker_2"}
    saturday = read_restore("make it look like it did on saturday", scene, today=TODAY)
    assert (saturday.select, saturday.value) == (DAY, "2026-12-19")
    yesterday = read_restore("like yesterday please", scene, today=TODAY)
    assert (yesterday.select, yesterday.value) == (DAY, "2026-12-20")
    named = read_restore("work mode please", scene, names=names, today=TODAY)
    assert (named.select, named.value) == (NAME, "work mode")
    # No relation and no restore words: not a restore request.
    assert read_restore("what is on the desk", scene, names=names, today=TODAY) is None
    # "it" with no referent, a name no arrangement has: refused with the reason.
    assert "names no object" in read_restore("put it back where it was", scene).error
    assert (
        "called 'baking day'" in read_restore("make it like baking day", scene, names=names).error
    )


def test_a_relation_instruction_is_left_to_the_reader(desk_memory):
    from twin.reasoning.instruction import parse_instruction

    scene = load_scene(SCENES / "desk_messy_1.yaml")
    parse = with_memory(parse_instruction, desk_memory)
    parsed = parse("put the mug to the left of the laptop", scene)
    assert [str(r) for r in parsed.clauses[0].relations] == [
        str(r)
        for r in parse_instruction("put the mug to the left of the laptop", scene)
        .clauses[0]
        .relations
    ]
    assert desk_memory.last_clause is None


def test_tidy_up_carries_the_newest_arrangement_over_to_the_moved_laptop(desk_memory):
    from twin.relations import holds

    scene = load_scene(SCENES / "desk_messy_2.yaml")
    clause = restore_clause("tidy up the desk", scene, desk_memory)
    goal = clause.goal
    assert clause.error is None and goal.arrangement.recorded == "2026-12-20"
    assert goal.anchor == "laptop" and goal.shift[0] > 0.03  # the laptop was pushed right
    final = scene.replaced(*(scene.get(p.id).moved(p.pose, on=p.on) for p in goal.placements))
    assert all(holds(final, r) for r in goal.relations)
    assert any(str(r) == "pen on pen_tray" or r.args == ("pen", "pen_tray") for r in goal.relations)
    assert "stapler" not in goal.moved and "laptop" not in goal.moved


def test_unseen_objects_follow_their_kind_or_stay_named(desk_memory):
    last = desk_memory.arrangements[-1]
    scene = load_scene(SCENES / "desk_messy_3.yaml")
    present = set(scene.ids)
    if scene.has("pen"):
        rule, _ = rule_for(scene.get("pen"), last.objects, present)
        assert rule is not None and rule.target == ("pen_tray",)
    rule, why = rule_for(scene.get("stapler"), last.objects, present)
    assert rule is None and why
    clause = restore_clause("put the stapler where it belongs", scene, desk_memory)
    assert clause.error.startswith("I don't know where the stapler belongs")
    tidy = restore_clause("clean up the desk", scene, desk_memory)
    assert tidy.error is None
    assert [u.object_id for u in tidy.goal.unknown] == ["stapler"]
    assert "stapler" not in tidy.goal.moved


def test_no_arrangement_of_that_day_is_refused_naming_the_days(desk_memory):
    scene = load_scene(SCENES / "desk_messy_1.yaml")
    clause = restore_clause("set the desk up like on friday", scene, desk_memory)
    assert "2026-12-18" in clause.error and "2026-12-20" in clause.error


# The fast regression part of benchmarks/preference (all of it: benchmarks/preference.py).
FAST = [
    "desk-restore-1",
    "desk-partial-1",
    "desk-named-2",
    "desk-putaway-2",
    "desk-unseen-1",
    "desk-norule-1",
    "desk-refuse-1",
    "kitchen-refuse-2",
]


@pytest.fixture(scope="module")
def reference():
    return build_methods(["reference"], verifier="relations")[0]


@pytest.mark.parametrize("task_id", FAST)
def test_preference_benchmark_fast_part(task_id, reference):
    task = load_task(SET / f"{task_id}.yaml")
    run = run_task(task, reference)
    assert run.score.satisfied, (run.score.reason, run.result.reason)
    section = run.to_json()["memory"]
    if not task.expect_refusal:
        assert section["arrangement"] and section["reading"].startswith(("restoring", "putting"))
    if task_id == "desk-norule-1":
        assert [u["id"] for u in section["unknown"]] == ["stapler"]


def test_a_memory_task_that_moves_an_unconcerned_object_is_wrong(reference):
    from dataclasses import replace

    from twin.bench.scoring import score_plan

    task = load_task(SET / "desk-putaway-1.yaml")
    run = run_task(task, reference)
    assert run.score.satisfied
    step = run.result.steps[0]
    from twin.plan import Move

    extra = Move("stapler" if task.scene.has("stapler") else "lamp", task.scene.get("mug").pose)
    bad = replace(run.result, steps=(replace(step, moves=(*step.moves, extra)),))
    assert score_plan(task, bad).outcome == "wrong"


def test_experiences_add_arrangement_records_lists_and_forgets(tmp_path, capsys):
    from twin.cli import main

    folder = tmp_path / "memory"
    folder.mkdir()
    assert main(
        ["experiences", "--experiences", str(folder), "add", "--arrangement",
         str(SCENES / "desk_mem_3.yaml"), "--name", "lazy sunday"]
    ) == 0  # fmt: skip
    out = capsys.readouterr().out
    assert "'lazy sunday'" in out and "2026-12-19" in out
    files = list(folder.glob("*.yaml"))
    assert len(files) == 1
    main(["experiences", "--experiences", str(folder), "list"])
    listing = capsys.readouterr().out
    assert "arrangement" in listing and "lazy sunday" in listing
    arrangement_id = files[0].stem
    # The recorded table answers "like lazy sunday" through twin plan.
    code = main(
        ["plan", "--scene", str(SCENES / "desk_messy_1.yaml"), "--instruction",
         "like lazy sunday please", "--experiences", str(folder), "--verifier", "relations",
         "--json"]
    )  # fmt: skip
    result = json.loads(capsys.readouterr().out)
    assert result["memory"]["arrangement"] == arrangement_id, result.get("reason")
    assert code == 0 and result["status"] == "ok"
    main(["experiences", "--experiences", str(folder), "forget", arrangement_id])
    assert not list(folder.glob("*.yaml"))


def test_experiences_add_arrangement_bad_input_is_one_line(tmp_path, capsys):
    from twin.cli import main

    code = main(
        ["experiences", "--experiences", str(tmp_path), "add", "--arrangement",
         str(tmp_path / "missing.yaml")]
    )  # fmt: skip
    err = capsys.readouterr().err
    assert code != 0 and len(err.strip().splitlines()) == 1


def test_the_kind_of_a_label_is_a_category_word_or_none():
    from twin.reasoning.preferences.rules import coarse_kind, fine_kind

    assert coarse_kind("apple") == "fruit" and coarse_kind("orange") == "fruit"
    assert fine_kind("pen") == fine_kind("highlighter") == "writing thing"
    assert fine_kind("stapler") is None
    for label in ("hair dryer", "wallet", "cotton buds", "glue", "teapot"):
        kind = coarse_kind(label)
        assert kind is None or isinstance(kind, str), (label, kind)


def test_a_labels_head_noun_names_it_so_no_object_said_is_dropped():
    # "spoon" for the bar spoon: dropping it restored the glasses alone (a wrong execution
    # on the round-3 blind set, pref3-bar-11).
    scene = load_scene(ROOT / "benchmarks" / "preference3" / "scenes" / "bar_now_3.yaml")
    ask = read_restore(
        "spoon and glasses back for martini night", scene, names=["martini night", "party"]
    )
    assert ask.kind == "put-away" and ask.select == NAME
    assert set(ask.objects) == {"bar_spoon", "glass_1", "glass_2", "glass_3"}
    # The surface's own word is never an object's head noun.
    assert read_restore("tidy up the cart", scene, names=["party"]).objects is None


P3 = ROOT / "benchmarks" / "preference3" / "scenes"


def test_a_name_said_whole_is_meant_over_one_sharing_a_word():
    # pref3-hw-10 ("drawing mode" shares 'mode' with 'homework mode') and pref3-wb-03
    # ("clean bench": both words are fillers or the surface's).
    desk = load_scene(P3 / "hw_now_1.yaml")
    ask = read_restore(
        "ruler and calculator back like in drawing mode", desk, names=["homework mode", "drawing"]
    )
    assert ask.error is None and (ask.select, ask.value) == (NAME, "drawing")
    bench = load_scene(P3 / "wb_now_1.yaml")
    ask = read_restore("clean bench, please", bench, names=["clean bench"])
    assert ask is not None and (ask.select, ask.value, ask.objects) == (NAME, "clean bench", None)
    # Two names each said in part stay ambiguous.
    ask = read_restore("work setup like usual", desk, names=["work mode", "work party"])
    assert ask.error is not None and "several" in ask.error


def test_as_usual_and_where_does_it_go_are_restore_words():
    bar = load_scene(P3 / "bar_now_1.yaml")
    ask = read_restore("limes in the bowl like always", bar, names=["party"])
    assert ask is not None and {"lime_1", "lime_2"} <= set(ask.objects)
    desk = load_scene(P3 / "hw_now_2.yaml")
    ask = read_restore("where does the pen go? put it there", desk, names=["drawing"])
    assert ask is not None and ask.kind == "put-away" and ask.objects == ("pen",)


def test_lip_gloss_goes_with_the_lipsticks():
    from twin.reasoning.preferences.rules import fine_kind

    assert fine_kind("lip gloss") == fine_kind("lipstick") == "lip colour"
    assert fine_kind("mascara") is None


def test_a_bystander_that_stayed_while_the_anchor_moved_keeps_its_relation():
    # pref3-hw-04: the workbook (the anchor) was pushed 6 cm; the pencil case stayed where
    # it stood on the 18th, and the eraser stood right of it then.
    scene = load_scene(P3 / "hw_now_1.yaml")
    memory = memory_from_scene_files(
        [P3 / "hw_mem_friday.yaml", P3 / "hw_mem_sunday.yaml"], today="2026-12-21"
    )
    from twin.reasoning.preferences.memory import restore_clause

    clause = restore_clause("put the eraser back where it was on the 18th", scene, memory)
    assert clause.error is None and clause.goal.anchor == "workbook"
    assert "eraser to the right of pencil_case" in [str(r) for r in clause.relations]


P2 = ROOT / "benchmarks" / "preference2" / "scenes"


def test_more_restore_words_and_what_a_where_clause_names():
    craft = load_scene(P2 / "craft_now_1.yaml")
    day = read_restore("same as yesterday", craft, today=TODAY)
    assert (day.kind, day.select, day.value) == ("restore", DAY, "2026-12-20")
    night = load_scene(P2 / "nightstand_now_1.yaml")
    day = read_restore("make it the way it was on the 16th", night, today=TODAY)
    assert (day.kind, day.select, day.value) == ("restore", DAY, "2026-12-16")
    assert read_restore("reset my place setting", load_scene(P2 / "dining_now_1.yaml")).kind == (
        "restore"
    )
    # "where the tapes go" says where, not what; "gold" picks the gold tape (pref2-craft-09).
    tapes = load_scene(P2 / "craft_now_2.yaml")
    ask = read_restore("the gold washi tape is new, put it where the tapes go", tapes)
    assert ask.error is None and ask.objects == ("tape_3",)
    # A request's first word before a determiner is its verb: "stick" is no usb stick.
    hall = load_scene(P2 / "hallway_now_2.yaml")
    ask = read_restore("stick the lip balms back where they belong", hall)
    assert set(ask.objects) == {"lip_balm", "lip_balm_2"}
    ask = read_restore(
        "Where does my wallet live? Put it there.", load_scene(P2 / "hallway_now_1.yaml")
    )
    assert ask.objects == ("wallet",)
