"""Referring expressions, categories, remarks and corrections (issue 22), on the blind set's
tables with phrasings of their own: each reading, and the refusal where two readings remain."""

from __future__ import annotations

from pathlib import Path

import pytest

from twin.reasoning.instruction import parse_instruction
from twin.scene import load_scene

SCENES = Path(__file__).resolve().parents[2] / "benchmarks" / "language" / "blind" / "scenes"


@pytest.fixture(scope="module")
def office():
    return load_scene(SCENES / "home_office.yaml")


@pytest.fixture(scope="module")
def kids():
    return load_scene(SCENES / "kids_play_table.yaml")


@pytest.fixture(scope="module")
def bar():
    return load_scene(SCENES / "bar_counter.yaml")


def _read(text, scene):
    p = parse_instruction(text, scene)
    errors = [c.error for c in p.clauses if c.error]
    return errors[0] if errors else [sorted(map(str, c.relations)) for c in p.clauses]


def test_a_relation_picks_the_one_it_holds_for(office, kids):
    assert _read("put the mug which is next to the pen tray on the mouse pad", office) == (
        "no mug here is next to the pen tray: say which"
    )
    assert _read("move the pen closest to the tape dispenser next to the laptop", office) == [
        ["pen_3 beside laptop"]
    ]
    assert _read("the block that is on the plate goes in the toy box", kids) == [
        ["block_1 on toy_box"]
    ]


def test_two_that_fit_are_refused_with_them(office):
    error = _read("put the pen that is near the black mug on the mouse pad", office)
    assert error.startswith("'the pen near the black mug' could mean pen_1, pen_2 or pen_3")
    # The reference itself must be one object.
    assert "2 objects called mug" in _read("put the pen that is near the mug on the pad", office)


def test_positions_among_look_alikes(kids, bar):
    assert _read("put the middle block in the toy box", kids) == [["block_2 on toy_box"]]
    assert "clearly" in _read("put the middle coaster on the tray", bar)  # two coasters
    assert _read("put the lime on the right coaster", bar) == [["lime on coaster_2"]]
    assert "2 objects called coaster" in _read("put the lime on the coaster", bar)


def test_one_anaphora_follows_the_modifier_kind(bar):
    # "the right one" after "the left tumbler": the right tumbler, not the right coaster.
    assert _read("put the left tumbler on the right one", bar) == [["tumbler_1 on tumbler_2"]]
    assert _read("put the blue tumbler on the tray and the clear one next to it", bar) == [
        ["tumbler_1 on tray", "tumbler_2 beside tray"]
    ]


def test_categories_as_people_mean_them(bar, kids):
    assert _read("group all the glasses together", bar) == [
        ["wine_glass and tumbler_1 and tumbler_2 and pint_glass together"]
    ]
    assert _read("put the drinks on the plate", kids) == [
        ["juice_box on plate", "sippy_cup on plate"]
    ]


def test_a_remark_is_no_step_but_says_what_them_means(kids):
    assert _read("careful with the teddy! keep the juice box away from him", kids) == [
        ["juice_box far from teddy_bear"]
    ]
    # A remark alone is still not an instruction.
    assert "did not understand 'careful with'" in _read("careful with the teddy", kids)


def test_a_correction_replaces_the_one_word_of_its_kind(bar):
    assert _read("put the clear tumbler on the tray, sorry, I meant the blue one", bar) == [
        ["tumbler_1 on tray"]
    ]
    # Two colour words said before: which one is corrected? Not understood.
    error = _read("put the clear tumbler on the black tray, sorry, I meant the blue one", bar)
    assert error.startswith("I did not understand 'sorry'")


def test_an_order_from_left_to_right_is_a_chain_of_left_of(kids):
    assert _read("arrange the blocks from right to left: green, blue, red", kids) == [
        ["block_2 to the right of block_1", "block_3 to the right of block_2"]
    ]
    # A word of the list that is no colour: not read as an order.
    assert isinstance(_read("line up the blocks from left to right: big, blue, red", kids), str)


def test_the_x_closest_to_an_x_is_another_one():
    # "the pawn closest to the green one" picked the green pawn itself (gap 0 to itself): a
    # wrong execution on the round-3 blind set (lang3-boardgame-04).
    from pathlib import Path

    from twin.reasoning.instruction import parse_instruction
    from twin.scene import load_scene

    root = Path(__file__).resolve().parents[2]
    scene = load_scene(root / "benchmarks" / "language3" / "scenes" / "board_game.yaml")
    for text in (
        "take the pawn closest to the green one off the board",
        "take the pawn closest to the green pawn off the board",
    ):
        (clause,) = parse_instruction(text, scene).clauses
        assert clause.moved == ("pawn_blue",), text
    (far,) = parse_instruction(
        "move the pawn farthest from the green pawn beside the cards", scene
    ).clauses
    assert far.moved == ("pawn_red",)
