"""The round-3 blind set's reader refusals a person expects to work (benchmarks/language3):
fillers and typos, remarks around the request, label variants, corrections of the placement,
counts, "whichever", and what must still be refused. On the set's scenes, with phrasings
beside the set's own."""

from pathlib import Path

import pytest

from twin.reasoning.instruction import parse_instruction
from twin.scene import load_scene

SCENES = Path(__file__).resolve().parents[2] / "benchmarks" / "language3" / "scenes"


@pytest.fixture(scope="module")
def scenes():
    return {
        p.stem: load_scene(p)
        for p in SCENES.glob("*.yaml")
        if p.stem in ("board_game", "lab_bench", "pharmacy", "photo_set", "picnic")
    }


def _read(text, scene):
    parsed = parse_instruction(text, scene)
    return [(sorted(r.to_list() for r in c.relations), c.error) for c in parsed.clauses]


def _one(text, scene):
    (clause,) = parse_instruction(text, scene).clauses
    assert clause.error is None, clause.error
    return sorted(r.to_list() for r in clause.relations), clause


@pytest.mark.parametrize(
    ("scene", "text", "want"),
    [
        # Fillers, text-speak and a misspelt "please" before the request.
        ("board_game", "could u put the hourglass behind the bowl", [["behind", "hourglass", "bowl"]]),
        ("board_game", "um, put the hourglass behind the bowl", [["behind", "hourglass", "bowl"]]),
        ("board_game", "plese put the hourglass behind the bowl", [["behind", "hourglass", "bowl"]]),
        ("lab_bench", "pleaase move the middle beaker behind the big one",
         [["behind", "beaker_2", "beaker_3"]]),
        # Label variants: an irregular plural, "card deck" for the cards, British spelling
        # with an unknown modifier ("hand"), "its" for "it's".
        ("board_game", "dice go in the box", [["on", "die_1", "box"], ["on", "die_2", "box"]]),
        ("board_game", "put the leftmost pawn on top of the card deck",
         [["on", "pawn_red", "cards"]]),
        ("board_game", "put the hourglass next to the deck of cards", [["beside", "hourglass", "cards"]]),
        ("pharmacy", "move the hand sanitiser to the left of the thermometer",
         [["left_of", "sanitizer", "thermometer"]]),
        ("photo_set", "move the camera so its to the right of the vase",
         [["right_of", "camera", "vase"]]),
        # "whichever X is nearer Y": the X closest to Y.
        ("photo_set", "grab whichever battery is nearer the memory card and put it next to the camera",
         [["beside", "battery_1", "camera"]]),
    ],
)  # fmt: skip
def test_reads(scenes, scene, text, want):
    got, _ = _one(text, scenes[scene])
    assert got == sorted(want)


def test_misspelt_noun_is_the_one_label_near_and_said(scenes):
    got, clause = _one("uh put the bananna on the plate next to the sandwich", scenes["picnic"])
    assert got == sorted([["on", "banana", "plate"], ["beside", "banana", "sandwich"]])
    assert any("bananna" in w and "banana" in w for w in clause.ignored)
    got, _ = _one("put the sandwhich in the basket", scenes["picnic"])
    assert got == [["on", "sandwich", "basket"]]


def test_misspelt_noun_near_two_labels_is_refused():
    from twin.scene import ObjectState, Pose2, Scene, Workspace

    def o(oid, x):
        return ObjectState(oid, oid, "box", (0.05, 0.05, 0.05), Pose2(x, 0.1))

    scene = Scene("s", Workspace(), (o("mitten", -0.2), o("kitten", 0.0), o("tray", 0.2)))
    (clause,) = parse_instruction("put the sitten next to the tray", scene).clauses
    assert clause.error is not None and not clause.relations


@pytest.mark.parametrize(
    ("scene", "text", "want"),
    [
        ("board_game", "game's over, put all the pawns back in the box",
         [["on", p, "box"] for p in ("pawn_red", "pawn_blue", "pawn_green", "pawn_yellow")]),
        ("pharmacy", "put the white pill bottle on the scale, I need to weigh it",
         [["on", "bottle_2", "scale"]]),
        ("picnic", "there are kids around, keep the knife well away from the cups",
         [["far_from", "knife", "cup_1"], ["far_from", "knife", "cup_2"]]),
        ("picnic", "lunch time, put the banana on the plate", [["on", "banana", "plate"]]),
    ],
)  # fmt: skip
def test_remarks_around_the_request_are_no_steps(scenes, scene, text, want):
    got, _ = _one(text, scenes[scene])
    assert got == sorted(want)


@pytest.mark.parametrize(
    "text",
    [
        "put the banana on the plate, and wash it",  # a request, not a remark
        "put the banana on the plate, i need you to peel it",
        "put the banana on the plate, not the basket",
        "put the banana on the plate, i want the knife beside the basket",
        "put the banana on the plate, i want it upside down",  # a wish, no remark
        "put the banana on the plate, i need it sliced",
        "face down, put the banana on the plate",  # how to move it, not how things stand
        "sideways, put the banana on the plate",
    ],
)
def test_what_asks_more_is_no_remark(scenes, text):
    # Refused, or read with what the words after the comma ask: never dropped as a remark.
    clauses = parse_instruction(text, scenes["picnic"]).clauses
    moved = {r.args[0] for c in clauses for r in c.relations}
    assert any(c.error for c in clauses) or "knife" in moved


@pytest.mark.parametrize(
    ("scene", "text", "want"),
    [
        ("lab_bench", "put the small beaker in front of the tray, uh no, to the left of the notebook",
         [["left_of", "beaker_1", "notebook"]]),
        ("picnic", "put the blue cup to the left of the plate, no sorry, in front of it",
         [["in_front_of", "cup_2", "plate"]]),
        ("picnic", "put the banana next to the basket, no, on the plate", [["on", "banana", "plate"]]),
    ],
)  # fmt: skip
def test_a_correction_replaces_the_placement(scenes, scene, text, want):
    got, _ = _one(text, scenes[scene])
    assert got == sorted(want)


@pytest.mark.parametrize(
    "text",
    [
        "put the banana next to the basket, no, not on the plate",
        "put the banana next to the basket and the knife behind it, no, on the plate",
    ],
)
def test_an_unclear_correction_is_refused(scenes, text):
    clauses = parse_instruction(text, scenes["picnic"]).clauses
    assert any(c.error for c in clauses)


def test_a_count_of_some_of_a_group_names_the_candidates(scenes):
    (clause,) = parse_instruction(
        "could you pop two of the apples into the basket please", scenes["picnic"]
    ).clauses
    assert clause.error is not None and not clause.relations
    assert all(a in clause.error for a in ("apple_1", "apple_2", "apple_3"))


@pytest.mark.parametrize(
    ("scene", "text", "row"),
    [
        ("pharmacy", "line up the three pill bottles by height, tallest on the left",
         ["bottle_2", "bottle_1", "bottle_3"]),
        ("lab_bench", "line the beakers up from biggest to smallest, left to right",
         ["beaker_3", "beaker_2", "beaker_1"]),
        ("lab_bench", "arrange the beakers right to left, from smallest to biggest",
         ["beaker_3", "beaker_2", "beaker_1"]),
        ("photo_set", "line up the lenses from shortest on the left to tallest on the right",
         ["lens_3", "lens_2", "lens_1"]),
        ("photo_set", "line up the lenses from tallest to shortest, right to left",
         ["lens_3", "lens_2", "lens_1"]),
        ("photo_set", "line up the lenses by height with the tallest on the right",
         ["lens_3", "lens_2", "lens_1"]),
    ],
)  # fmt: skip
def test_a_line_by_size_is_each_left_of_the_next(scenes, scene, text, row):
    got, clause = _one(text, scenes[scene])
    assert got == sorted(["left_of", a, b] for a, b in zip(row, row[1:], strict=False))
    assert clause.text.startswith("line up")


@pytest.mark.parametrize(
    ("scene", "text"),
    [
        ("board_game", "line up the pawns by height, tallest on the left"),  # all alike
        ("photo_set", "line up the lenses from shortest on the left to biggest on the right"),
        ("photo_set", "line up the lenses from shortest on the left to tallest on the left"),
    ],
)
def test_a_line_that_does_not_say_the_order_clearly_is_refused(scenes, scene, text):
    (clause,) = parse_instruction(text, scenes[scene]).clauses
    assert clause.error is not None and not clause.relations


def test_clearing_a_support_moves_only_what_is_on_it(scenes):
    picnic = scenes["picnic"]
    for text in (
        "clear the plate, put whatever's on it next to the basket",
        "take everything off the plate and put it next to the basket",
    ):
        got, _ = _one(text, picnic)
        assert got == sorted([["off", "sandwich", "plate"], ["beside", "sandwich", "basket"]])


def test_leave_where_they_are_is_an_exception(scenes):
    board = scenes["board_game"]
    got, _ = _one(
        "pack the cards and both dice into the box but leave the pawns where they are", board
    )
    assert got == sorted([["on", "cards", "box"], ["on", "die_1", "box"], ["on", "die_2", "box"]])
    got, _ = _one("put everything in the box but leave the pawns where they are", board)
    assert not any(a.startswith("pawn") for _, a, _ in got) and ["on", "cards", "box"] in got


def test_a_tidy_up_heading_before_a_colon_is_no_step(scenes):
    got, _ = _one("tidy up a bit: the scalpel and the pipette go on the tray", scenes["lab_bench"])
    assert got == sorted([["on", "scalpel", "tray"], ["on", "pipette", "tray"]])
    # "pack" as a verb does not take the noun of "blister pack".
    got, _ = _one("put the blister packs in the basket", scenes["pharmacy"])
    assert got == sorted([["on", "blister_1", "basket"], ["on", "blister_2", "basket"]])


def test_gather_together_says_together_once(scenes):
    (clause,) = parse_instruction("gather the pawns together", scenes["board_game"]).clauses
    assert clause.text == "put the pawns together" and clause.error is None


def test_the_reading_says_the_words_read_past(scenes):
    from twin.explain import format_checks
    from twin.plan import Move
    from twin.result import PlanResult, StepResult
    from twin.scene import Pose2

    picnic = scenes["picnic"]
    (clause,) = parse_instruction("put the bananna next to the basket", picnic).clauses
    step = StepResult(
        instruction=clause.text,
        moves=(Move("banana", Pose2(0.0, 0.0)),),
        state=picnic,
        relations=clause.relations,
        claimed=clause.relations,
        read_past=clause.ignored,
    )
    text = format_checks(PlanResult(clause.text, "ok", None, steps=(step,), initial=picnic))
    assert "reading: banana beside basket (read past: bananna (read as banana))" in text
