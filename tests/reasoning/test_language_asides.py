"""Remarks, stories and politeness around a request (blind2's first-run misses), on free
phrasings not taken from benchmarks/language."""

import pytest

from twin.reasoning.instruction import parse_instruction
from twin.scene import ObjectState, Pose2, Scene, Workspace


def _obj(oid, label, shape, size, x, y, rgb=None, **kw):
    return ObjectState(oid, label, shape, size, Pose2(x, y), color=rgb, **kw)


@pytest.fixture(scope="module")
def desk():
    return Scene(
        "desk",
        Workspace(),
        (
            _obj("tray", "tray", "box", (0.2, 0.14, 0.02), 0.2, 0.12, support=True),
            _obj("box_a", "box", "box", (0.06, 0.06, 0.06), -0.2, -0.15, (0.8, 0.1, 0.1),
                 support=True),
            _obj("box_b", "box", "box", (0.05, 0.05, 0.05), -0.2, -0.15, (0.1, 0.6, 0.2),
                 on="box_a"),
            _obj("phone", "phone", "box", (0.07, 0.14, 0.01), 0.2, -0.12, (0.05, 0.05, 0.05)),
            _obj("lychee", "lychee", "ellipsoid", (0.03, 0.03, 0.03), 0.02, -0.1),
        ),
    )  # fmt: skip


def _read(text, scene):
    parsed = parse_instruction(text, scene)
    return [(sorted(r.to_list() for r in c.relations), c.error) for c in parsed.clauses]


@pytest.mark.parametrize(
    "text",
    [
        "can you put the lychee on the tray",
        "would you be so kind as to put the lychee on the tray?",
        "If it's not too much trouble, put the lychee on the tray. Thank you so much.",
        "robot put the lychee on the tray!!",
        "ugh, fine, just put the lychee on the tray",
        "See the lychee? Put it on the tray.",
        "the lychee... put it on the tray. please. I'm so tired.",
        "My boss is visiting after lunch and Dr. Smith hates a mess, so put the lychee on the tray",
        "Our cat knocks everything over: put the lychee on the tray.",
        "My mum always said fruit left out goes bad. Anyway, put the lychee on the tray.",
    ],
)
def test_asides_around_a_request_are_skipped(desk, text):
    assert _read(text, desk) == [([["on", "lychee", "tray"]], None)]


def test_a_story_does_not_hide_a_command_the_reader_cannot_read(desk):
    # "nest" is no placement the reader knows: the clause is refused, not skipped.
    out = _read("My boss is visiting. Nest the boxes.", desk)
    assert any(e for _, e in out)


def test_a_negated_request_is_still_refused(desk):
    assert _read("don't put the lychee on the tray", desk)[0][1]


def test_taking_it_from_what_it_rests_on_takes_it_off(desk):
    out = _read("take the box that's on the red box and put it next to the phone", desk)
    assert out == [([["beside", "box_b", "phone"], ["off", "box_b", "box_a"]], None)]


@pytest.fixture(scope="module")
def bench():
    """Two labels of one head noun (bottle), a teaspoon, scissors and two garden tools."""
    return Scene(
        "bench",
        Workspace(),
        (
            _obj("tray", "tray", "box", (0.2, 0.14, 0.02), 0.2, 0.12, support=True),
            _obj("rb", "reagent bottle", "cylinder", (0.05, 0.05, 0.12), -0.2, 0.1),
            _obj("wb", "wash bottle", "cylinder", (0.06, 0.06, 0.18), -0.1, 0.1),
            _obj("spoon", "teaspoon", "box", (0.12, 0.02, 0.01), 0.0, -0.1),
            _obj("sc", "scissors", "box", (0.15, 0.06, 0.01), 0.1, -0.15),
            _obj("tr", "trowel", "box", (0.25, 0.06, 0.03), -0.2, -0.15),
            _obj("rk", "rake", "box", (0.25, 0.06, 0.03), -0.1, -0.2),
        ),
    )  # fmt: skip


@pytest.mark.parametrize(
    "text, want",
    [
        ("put the tallest bottle on the tray", [["on", "wb", "tray"]]),
        ("put all the bottles on the tray", [["on", "rb", "tray"], ["on", "wb", "tray"]]),
        ("put the spoon on the tray", [["on", "spoon", "tray"]]),
        ("Please you put the scissor onto tray.", [["on", "sc", "tray"]]),
        ("put the tools on the tray", [["on", "rk", "tray"], ["on", "tr", "tray"]]),
    ],
)
def test_a_head_noun_or_category_names_its_objects(bench, text, want):
    assert _read(text, bench) == [(want, None)]


@pytest.mark.parametrize("text", ["put the bottle on the tray", "put the tool on the tray"])
def test_a_head_noun_of_several_objects_is_asked(bench, text):
    err = _read(text, bench)[0][1]
    assert err and "say which" in err


@pytest.fixture(scope="module")
def row():
    """Three beakers of clearly different sizes in a row, and a tray."""
    return Scene(
        "row",
        Workspace(),
        (
            _obj("tray", "tray", "box", (0.2, 0.14, 0.02), 0.2, 0.12, support=True),
            _obj("b1", "beaker", "cylinder", (0.05, 0.05, 0.07), -0.2, -0.1),
            _obj("b2", "beaker", "cylinder", (0.07, 0.07, 0.09), -0.05, -0.1),
            _obj("b3", "beaker", "cylinder", (0.09, 0.09, 0.12), 0.1, -0.1),
            _obj("lid", "lid", "cylinder", (0.05, 0.05, 0.01), 0.1, 0.15),
        ),
    )  # fmt: skip


@pytest.mark.parametrize(
    "text, want",
    [
        ("put the medium-sized beaker on the tray", "b2"),
        ("beaker most right, put on tray", "b3"),
        ("put the beaker that's the most to the left on the tray", "b1"),
        ("put the beaker thats most at the front on the tray", None),  # all in one row
        ("take the beaker that's further from the lid and put it on the tray", "b1"),
    ],
)
def test_superlatives_people_say(row, text, want):
    (rels, err), *_ = _read(text, row)
    if want is None:
        assert err and "say which" in err
    else:
        assert (rels, err) == ([["on", want, "tray"]], None)


@pytest.fixture(scope="module")
def tea():
    """Two saucers, one with a cup on it; a gold (orange-binned) and a silver spoon."""
    return Scene(
        "tea",
        Workspace(),
        (
            _obj("s1", "saucer", "cylinder", (0.14, 0.14, 0.015), -0.2, 0.1, support=True),
            _obj("s2", "saucer", "cylinder", (0.14, 0.14, 0.015), 0.0, 0.1, support=True),
            _obj("cup", "cup", "cylinder", (0.08, 0.08, 0.07), -0.2, 0.1, on="s1"),
            _obj("g", "spoon", "box", (0.12, 0.02, 0.01), 0.1, -0.1, (0.85, 0.68, 0.25)),
            _obj("si", "spoon", "box", (0.12, 0.02, 0.01), 0.2, -0.1, (0.8, 0.8, 0.82)),
        ),
    )  # fmt: skip


@pytest.mark.parametrize(
    "text",
    [
        "put the gold spoon on the empty saucer",
        "Put the golden spoon on the saucer that has nothing on it.",
        "put the gold spoon on the saucer that is empty",
    ],
)
def test_the_empty_one_is_the_one_nothing_rests_on(tea, text):
    assert _read(text, tea) == [([["on", "g", "s2"]], None)]


def test_empty_counts_what_earlier_steps_put_there(tea):
    out = _read("put the cup on the right saucer. put the gold spoon on the empty saucer", tea)
    assert out == [([["on", "cup", "s2"]], None), ([["on", "g", "s1"]], None)]


def test_the_one_resting_on_any_of_an_ambiguous_support(tea):
    # Two saucers, one cup on one of them: "the cup that's on the saucer" is that cup.
    assert _read("put the cup that's on the saucer next to the gold spoon", tea) == [
        ([["beside", "cup", "g"]], None)
    ]
    # Both spoons on a saucer each: which one is asked.
    two = Scene(
        "two",
        Workspace(),
        (
            *tea.objects[:2],
            _obj("a", "spoon", "box", (0.12, 0.02, 0.01), -0.2, 0.1, on="s1"),
            _obj("b", "spoon", "box", (0.12, 0.02, 0.01), 0.0, 0.1, on="s2"),
            _obj("cup", "cup", "cylinder", (0.08, 0.08, 0.07), 0.2, -0.1),
        ),
    )
    assert _read("put the spoon that's on the saucer next to the cup", two)[0][1]


def test_container_and_group(bench):
    box = Scene(
        "box",
        Workspace(),
        (
            _obj("basket", "basket", "box", (0.3, 0.2, 0.1), -0.2, 0.1, support=True,
                 container=True),
            _obj("tin", "tin", "cylinder", (0.1, 0.1, 0.05), 0.1, 0.1, support=True,
                 container=True),
            _obj("cup_1", "cup", "cylinder", (0.06, 0.06, 0.07), 0.0, -0.15),
            _obj("cup_2", "cup", "cylinder", (0.06, 0.06, 0.07), 0.2, -0.15),
        ),
    )  # fmt: skip
    assert _read("put the cup on the left in the smaller container", box) == [
        ([["on", "cup_1", "tin"]], None)
    ]
    assert "say which" in _read("put the cup on the left in the container", box)[0][1]
    assert _read("Group the two cups.", box) == [([["together", "cup_1", "cup_2"]], None)]


def test_a_name_that_starts_with_a_verb_word(bench):
    # "wash" is no placement, but "wash bottle" is a name here.
    assert _read("The reagent bottle, put left of wash bottle.", bench) == [
        ([["left_of", "rb", "wb"]], None)
    ]
    assert "not a placement" in _read("wash the reagent bottle", bench)[0][1]
