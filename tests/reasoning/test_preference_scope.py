"""What a restore / put-away reading covers, and that a goal places all it says (issue 26,
round 4's blind set: each test failed on the code before its fix)."""

from __future__ import annotations

from pathlib import Path

import pytest

from twin.reasoning.preferences.memory import (
    RestoreClause,
    absent_objects,
    memory_from_scene_files,
    out_of_place,
    restore_clause,
)
from twin.reasoning.preferences.reading import read_restore
from twin.scene import load_scene

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "benchmarks" / "preference4" / "scenes"


def _memory(*names: str, today: str):
    return memory_from_scene_files([SCENES / f"{n}.yaml" for n in names], today=today)


def _ask(text: str, scene_name: str, memory):
    scene = load_scene(SCENES / f"{scene_name}.yaml")
    table = memory.of_table(scene)
    return read_restore(
        text,
        scene,
        names=[a.name for a in table if a.name],
        today=memory.day(),
        out_of_place=out_of_place(scene, table),
        absent=absent_objects(scene, table),
    )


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
