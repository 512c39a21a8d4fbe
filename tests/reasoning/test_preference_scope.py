"""What a restore / put-away reading covers, and that a goal places all it says (issue 26,
round 4's blind set: each test failed on the code before its fix)."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import pytest

from twin.reasoning.preferences.memory import (
    RestoreClause,
    memory_from_scene_files,
    read_request,
    restore_clause,
)
from twin.scene import load_scene

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "benchmarks" / "preference4" / "scenes"


def _memory(*names: str, today: str):
    return memory_from_scene_files([SCENES / f"{n}.yaml" for n in names], today=today)


def _ask(text: str, scene_name: str, memory):
    return read_request(text, load_scene(SCENES / f"{scene_name}.yaml"), memory)


@pytest.fixture(scope="module")
def minis():
    return _memory("minis_batch", "minis_base", today="2025-07-14")


@pytest.fixture(scope="module")
def potting():
    return _memory("potting_sowing", "potting_base", today="2025-04-14")


def test_colours_said_before_one_noun_each_name_one_object(minis):
    # pref4-minis-01: "the red and the blue paint" put the blue one back alone (wrong).
    ask = _ask("put the red and the blue paint back", "minis_c1", minis)
    assert ask.error is None and set(ask.objects) == {"paint_1", "paint_2"}
    ask = _ask("put the red, yellow and blue paints back", "minis_c1", minis)
    assert set(ask.objects) == {"paint_1", "paint_2", "paint_3"}
    # A colour no paint has names nothing: refused, never widened to every paint.
    ask = _ask("put the purple paints back", "minis_c1", minis)
    assert ask.error and "purple paint" in ask.error


def test_a_remembered_object_not_on_the_table_is_refused_naming_it(potting):
    # pref4-potting-04: "put the trowel away" with no trowel on the bench restored the
    # twine and the hand fork instead.
    ask = _ask("put the trowel away", "potting_c2", potting)
    assert ask.error and "trowel" in ask.error and "not on the table" in ask.error


def test_a_rule_that_says_an_object_joins_its_row_moves_it_or_refuses(potting):
    # pref4-potting-06: the reading said pot_4 goes with the pots; the plan left it on the
    # seed packet and was reported done.
    scene = load_scene(SCENES / "potting_c1.yaml")
    clause = restore_clause("set the bench up for seed sowing again", scene, potting)
    assert isinstance(clause, RestoreClause)
    if clause.error:
        assert "pot_4" in clause.error
        return
    goal = clause.goal
    assert [r.object_id for r in goal.rules] == ["pot_4"]
    assert "pot_4" in goal.moved
    end = next(m for m in goal.placements if m.id == "pot_4")
    assert end.on is None
    names = {(r.name, r.args) for r in goal.relations}
    assert ("off", ("pot_4", "seed_packet_2")) in names
    assert ("near", ("pot_4", "pot_3")) in names


@pytest.fixture(scope="module")
def art():
    return _memory("art_paintday", "art_tidy", today="2025-05-21")


def test_slips_and_a_compound_head_noun_are_read(art):
    # pref4-art-09: "teh" and "bak" left the reader saying it did not understand 'teh'; the
    # brushes are the paintbrushes, and the tray is where they go, not one to put back.
    ask = _ask("put teh brushes bak on the tray", "art_c2", art)
    assert ask.error is None and set(ask.objects) == {"paintbrush_1", "paintbrush_2"}
    assert ask.onto == ((("paintbrush_1", "paintbrush_2"), "art_tray"),)
    # A support said with nothing understood to go on it is never read as one to move.
    ask = _ask("put the widgets back on the tray", "art_c2", art)
    assert ask.objects is None and ask.error and "what goes back" in ask.error


def test_their_box_is_the_one_the_memory_has_them_in(art):
    # pref4-art-06: "their box" was refused as any of three boxes.
    ask = _ask("just the markers back in their box", "art_c1", art)
    assert ask.error is None and ask.kind == "put-away"
    assert all(i.startswith("marker_") and i != "marker_box" for i in ask.objects)
    assert ask.onto == ((ask.objects, "marker_box"),)


@pytest.mark.parametrize(
    ("text", "scene", "ids"),
    [
        ("just the razors, leave everything else", "bath_messy1", {"razor_1", "razor_2"}),
        ("only the glasses case and the earplugs, please", "bedside_c1", None),
        ("just the pruners and the gloves", "potting_c1", {"pruners", "gloves"}),
    ],
)
def test_just_or_only_with_no_verb_is_a_partial_restore(text, scene, ids, request):
    table = {"bath": ("bath_guests", "bath_daily", "2025-03-11"),
             "bedside": ("bedside_reading", "bedside_bedtime", "2025-06-06"),
             "potting": ("potting_sowing", "potting_base", "2025-04-14")}  # fmt: skip
    *files, today = table[scene.split("_")[0]]
    ask = _ask(text, scene, _memory(*files, today=today))
    assert ask is not None and ask.error is None and ask.kind == "put-away"
    assert set(ask.objects) == (ids or {"glasses_case", "earplugs"})


def test_it_the_way_it_was_is_the_whole_table():
    bedside = _memory("bedside_reading", "bedside_bedtime", today="2025-06-06")
    ask = _ask("put it back the way it was last night", "bedside_c2", bedside)
    assert ask.error is None and ask.objects is None and ask.value == "2025-06-05"
    # "put it back where it was" still names no object.
    assert "names no object" in _ask("put it back where it was", "bedside_c2", bedside).error


def test_what_may_stay_is_left_out_of_the_goal(minis, potting):
    # pref4-potting-10: "my phone can stay where it is" was read as "put the phone back".
    ask = _ask(
        "Hi! Could you put the bench back like it was on Saturday? My phone can stay where "
        "it is, thanks",
        "potting_c2",
        potting,
    )
    assert ask.error is None and ask.objects is None and ask.leave == ("phone",)
    assert ask.value == "2025-04-12"
    # pref4-minis-10: the paint pots back in the rack, the mug left alone.
    ask = _ask(
        "ok so I knocked over half the paint pots reaching for my coffee, can you stand them "
        "back in the rack where they were and leave the mug alone",
        "minis_c1",
        minis,
    )
    assert ask.error is None and ask.leave == ("mug",)
    assert set(ask.objects) == {f"paint_{i}" for i in range(1, 7)}
    assert ask.onto == ((ask.objects, "paint_rack"),)


def test_every_day_names_the_everyday_arrangement():
    vanity = _memory("vanity_everyday", "vanity_nightout", "vanity_0409", today="2025-04-10")
    ask = _ask(
        "ugh I was in such a rush this morning, sorry - can you put my things back the way I "
        "have them every day? the phone can stay wherever it is",
        "vanity_c1",
        vanity,
    )
    assert ask.error is None and (ask.select, ask.value) == ("name", "everyday")
    assert ask.leave == ("phone",) and ask.objects is None


def test_a_restore_with_a_placement_besides_is_one_goal_or_two_steps(potting):
    from twin.reasoning.instruction import parse_instruction
    from twin.reasoning.preferences.memory import with_memory
    from twin.relations import Relation, holds

    parse = with_memory(parse_instruction, potting)
    # pref4-potting-08: refused as "I don't know where the marker pen belongs".
    scene = load_scene(SCENES / "potting_c1.yaml")
    text = "put everything back, and put the marker pen behind the pruners"
    (clause,) = parse(text, scene).clauses
    assert isinstance(clause, RestoreClause) and clause.error is None, clause.error
    behind = Relation("behind", ("marker_pen", "pruners"))
    assert behind in clause.relations and "marker_pen" in clause.goal.moved
    assert not clause.goal.unknown
    end = scene.replaced(*(scene.get(m.id).moved(m.pose, on=m.on) for m in clause.goal.placements))
    assert holds(end, behind)
    # "X goes in the Y" is the same placement said as where it goes.
    bath = _memory("bath_guests", "bath_daily", today="2025-03-11")
    scene = load_scene(SCENES / "bath_messy1.yaml")
    text = "put it all back like last time, but the nail clippers go in the tray"
    (clause,) = with_memory(parse_instruction, bath)(text, scene).clauses
    assert clause.error is None and Relation("on", ("nail_clippers", "tray")) in clause.relations
    # "..., then ...": the restore, then the placement, as two steps.
    bedside = _memory("bedside_reading", "bedside_bedtime", today="2025-06-06")
    scene = load_scene(SCENES / "bedside_c1.yaml")
    text = "put everything back like yesterday, then put the remote in front of the lamp"
    first, second = with_memory(parse_instruction, bedside)(text, scene).clauses
    assert isinstance(first, RestoreClause) and "remote" in first.ask.leave
    assert second.relations == (Relation("in_front_of", ("remote", "lamp")),)


def test_the_x_things_are_x_labelled_and_what_stood_with_them(art):
    # pref4-art-11: "the paint things" read as the whole table.
    ask = _ask(
        "my kid made a mess with the paints again... could you put the paint things back "
        "how they were on monday?",
        "art_c2",
        art,
    )
    assert ask.error is None and ask.value == "2025-05-19"
    assert set(ask.objects) == {"paint_set", "paintbrush_1", "paintbrush_2", "water_cup"}


def test_a_place_that_contradicts_a_remembered_neighbour_is_refused():
    from tests.support import box
    from twin.reasoning.preferences.arrangement import arrangement_from_scene
    from twin.reasoning.preferences.memory import PreferenceMemory
    from twin.relations import Relation, holds
    from twin.scene import Scene, Workspace

    # The mug stood right of the book, left of the cup and in front of the jar; a stapler
    # now stands on its spot. The goal keeps its two nearest relations (book, cup): a
    # place in front of the stapler keeps them but is no longer in front of the jar.
    ws = Workspace(0.8, 0.6)
    book, cup = box("book", 0.0, 0.0, (0.1, 0.1, 0.03)), box("cup", 0.24, 0.0, (0.05, 0.05, 0.08))
    jar = box("jar", 0.12, 0.14, (0.06, 0.06, 0.1))
    then = Scene("desk", ws, (book, box("mug", 0.12, 0.0, (0.05, 0.05, 0.08)), cup, jar))
    now = Scene(
        "desk",
        ws,
        (book, box("mug", -0.25, -0.2, (0.05, 0.05, 0.08)), cup, jar,
         box("stapler", 0.12, 0.0, (0.06, 0.04, 0.04))),
    )  # fmt: skip
    memory = PreferenceMemory(
        [arrangement_from_scene(then, arrangement_id="a", recorded="2026-12-20")],
        today=dt.date(2026, 12, 21),
    )
    clause = restore_clause("put the mug back", now, memory)
    if clause.error is None:
        end = now.replaced(*(now.get(m.id).moved(m.pose, on=m.on) for m in clause.goal.placements))
        assert holds(end, Relation("in_front_of", ("mug", "jar")))
    else:
        assert "mug" in clause.error and "jar" in clause.error


def test_just_with_a_verb_is_no_restore_and_except_leaves_out(potting):
    scene = load_scene(SCENES / "potting_c1.yaml")
    assert read_request("just put the pruners somewhere nice", scene, potting) is None
    ask = read_request("put everything back except the twine", scene, potting)
    assert ask.objects is None and ask.leave == ("twine",)
    # "everything back in its rack, rest or tin": where everything goes, nothing to move.
    minis = _memory("minis_batch", "minis_base", today="2025-07-14")
    scene = load_scene(SCENES / "minis_c1.yaml")
    ask = read_request(
        "Clear the desk please, everything back in its rack, rest or tin.", scene, minis
    )
    assert ask.error is None and ask.objects is None
