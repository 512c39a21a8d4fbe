"""The offline instruction parser on many phrasings of the SPEC vocabulary."""

from pathlib import Path

import pytest

from twin.reasoning.instruction import parse_instruction, split_clauses
from twin.relations import Relation
from twin.scene import ObjectState, Pose2, Scene, Workspace, load_scene

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


@pytest.fixture(scope="module")
def egg():
    return load_scene(SCENES / "eggplant_and_plate.yaml")


@pytest.fixture(scope="module")
def potatoes():
    return load_scene(SCENES / "potatoes_and_plate.yaml")


@pytest.fixture(scope="module")
def kitchen():
    return load_scene(SCENES / "kitchen_five.yaml")


def _one(text, scene):
    parsed = parse_instruction(text, scene)
    assert len(parsed.clauses) == 1, parsed
    return parsed.clauses[0]


def _rels(clause):
    return [r.to_list() for r in clause.relations]


@pytest.mark.parametrize(
    "text, relation",
    [
        ("put the eggplant on the right of the plate", "right_of"),
        ("put the eggplant to the right of the plate", "right_of"),
        ("place the eggplant right of the plate", "right_of"),
        ("move the eggplant on the right side of the plate", "right_of"),
        ("put the eggplant on the left of the plate", "left_of"),
        ("put the eggplant to the left-hand side of the plate", "left_of"),
        ("put the eggplant in front of the plate", "in_front_of"),
        ("put the eggplant behind the plate", "behind"),
        ("put the eggplant on the plate", "on"),
        ("put the eggplant in the plate", "on"),
        ("put the eggplant into the plate", "on"),
        ("put the eggplant inside the plate", "on"),
        ("put the eggplant onto the plate", "on"),
        ("put the eggplant on top of the plate", "on"),
        ("put the eggplant beside the plate", "beside"),
        ("put the eggplant next to the plate", "beside"),
        ("put the eggplant by the plate", "beside"),
        ("put the eggplant near the plate", "near"),
        ("put the eggplant close to the plate", "near"),
        ("put the eggplant far away from the plate", "far_from"),
        ("put the eggplant far from the plate", "far_from"),
        ("Please, could you put the eggplant behind the plate?", "behind"),
        ("Could you place the Eggplant onto the plate, please.", "on"),
        ("take the eggplant and put it on the plate", "on"),
    ],
)
def test_relation_phrases(egg, text, relation):
    clause = _one(text, egg)
    assert clause.error is None, clause.error
    assert _rels(clause) == [[relation, "eggplant", "plate"]]
    assert clause.moved == ("eggplant",)


def test_plurals_and_both_mean_every_object_of_the_label(potatoes):
    for text in ("put the potatoes on the plate", "put both potatoes in the plate"):
        clause = _one(text, potatoes)
        assert _rels(clause) == [["on", "potato_1", "plate"], ["on", "potato_2", "plate"]]
        assert clause.moved == ("potato_1", "potato_2")


def test_ids_with_underscore_or_space(potatoes):
    assert _rels(_one("put potato_2 on the plate", potatoes)) == [["on", "potato_2", "plate"]]
    assert _rels(_one("put potato 1 behind the plate", potatoes)) == [
        ["behind", "potato_1", "plate"]
    ]


def test_ambiguous_singular_is_an_error_not_a_guess(potatoes):
    clause = _one("put the potato on the plate", potatoes)
    assert clause.relations == () and "potato_1" in clause.error and "which" in clause.error


def test_one_left_the_other_right(potatoes):
    for text in (
        "put one potato to the left of the plate and the other to the right",
        "Put one potato on the left side of the plate and the other potato on the right side "
        "of the plate",
    ):
        clause = _one(text, potatoes)
        assert clause.error is None, clause.error
        names = sorted(r.name for r in clause.relations)
        assert names == ["left_of", "right_of"]
        assert sorted(r.args[0] for r in clause.relations) == ["potato_1", "potato_2"]
        assert all(r.args[1] == "plate" for r in clause.relations)


def test_multi_object_and_together(kitchen):
    clause = _one("put the carrot and the potato together", kitchen)
    assert _rels(clause) == [["together", "carrot", "potato"]]
    assert set(clause.moved) == {"carrot", "potato"}
    clause = _one("put the carrot, the potato and the eggplant on the plate", kitchen)
    assert [r.args[0] for r in clause.relations] == ["carrot", "potato", "eggplant"]
    clause = _one("put the carrot together with the potato", kitchen)
    assert _rels(clause) == [["together", "carrot", "potato"]] and clause.moved == ("carrot",)


def test_between(kitchen):
    clause = _one("put the carrot between the potato and the pineapple", kitchen)
    assert _rels(clause) == [["between", "carrot", "potato", "pineapple"]]


def test_sequential_clauses_with_implicit_object(kitchen):
    parsed = parse_instruction("put the eggplant on the plate, then beside the carrot", kitchen)
    assert [c.text for c in parsed.clauses] == [
        "put the eggplant on the plate",
        "beside the carrot",
    ]
    assert _rels(parsed.clauses[1]) == [["beside", "eggplant", "carrot"]]
    assert parsed.clauses[1].moved == ("eggplant",)
    parsed = parse_instruction(
        "put the eggplant on the plate and then move it behind the plate; put the carrot "
        "near the potato",
        kitchen,
    )
    assert [_rels(c) for c in parsed.clauses] == [
        [["on", "eggplant", "plate"]],
        [["behind", "eggplant", "plate"]],
        [["near", "carrot", "potato"]],
    ]


def test_split_clauses():
    assert split_clauses("a on b, then c; d and then e then f") == ["a on b", "c", "d", "e", "f"]


def test_unknown_object_names_what_is_on_the_table(egg):
    clause = _one("put the banana on the plate", egg)
    assert clause.relations == ()
    assert clause.error == "there is no banana on the table (I see: eggplant, plate)"


def test_non_support_in_is_refused(egg):
    clause = _one("put the plate inside the eggplant", egg)
    assert clause.relations == () and "not a support" in clause.error


def test_gibberish_and_missing_reference(egg):
    assert "did not understand" in _one("blah blah wibble", egg).error
    assert _one("put the eggplant to the left of", egg).error
    assert _one("beside the plate", egg).error  # nothing moved before: no implicit object


def _coloured_boxes():
    def box(i, rgb, x):
        return ObjectState(
            id=f"box_{i}", label="box", shape="box", size=(0.06, 0.06, 0.06),
            pose=Pose2(x, 0.1), color=rgb,
        )  # fmt: skip

    tray = ObjectState("tray", "tray", "box", (0.2, 0.15, 0.02), Pose2(0, -0.12), support=True)
    return Scene(
        "boxes",
        Workspace(),
        (box(1, (0.8, 0.1, 0.1), -0.2), box(2, (0.1, 0.2, 0.9), 0.0), tray),
    )


def test_colour_words_pick_the_nearest_named_colour():
    scene = _coloured_boxes()
    assert _rels(_one("put the red box on the tray", scene)) == [["on", "box_1", "tray"]]
    assert _rels(_one("put the blue box in the tray", scene)) == [["on", "box_2", "tray"]]
    assert "no green box" in _one("put the green box on the tray", scene).error
    assert "which" in _one("put the box on the tray", scene).error


def test_relations_are_spec_relations(kitchen):
    clause = _one("put the pineapple far from the plate", kitchen)
    assert clause.relations == (Relation("far_from", ("pineapple", "plate")),)


def test_position_words_pick_one_of_several(potatoes):
    # potato_1 is at the front (y -0.12), potato_2 at the back (y 0.12).
    assert _rels(_one("put the front potato on the plate", potatoes)) == [
        ["on", "potato_1", "plate"]
    ]
    assert _rels(_one("put the back potato behind the plate", potatoes)) == [
        ["behind", "potato_2", "plate"]
    ]
    # Their x differ by 2 cm only: "left" is not clear enough to choose.
    assert "clearly" in _one("put the left potato on the plate", potatoes).error


def test_so_that_it_is(egg):
    clause = _one("move the eggplant so that it is left of the plate", egg)
    assert _rels(clause) == [["left_of", "eggplant", "plate"]]


def test_and_keep_them_is_a_condition_of_the_step_not_a_step():
    # "move the pens behind the notebook and keep them together" is one step whose placement
    # meets both (phys-tight-10 was planned as two steps, the first not keeping them together).
    from pathlib import Path

    from twin.reasoning.instruction import parse_instruction
    from twin.scene import load_scene

    root = Path(__file__).resolve().parents[2]
    scene = load_scene(root / "benchmarks" / "physical" / "scenes" / "desk_pens.yaml")
    (one,) = parse_instruction(
        "move the pens behind the notebook and keep them together", scene
    ).clauses
    assert one.error is None and set(one.moved) == {"pen_blue", "pen_red", "pen_black"}
    assert {r.name for r in one.relations} == {"behind", "together"}
    # "keep" that names other objects is a step of its own.
    two = parse_instruction(
        "put the blue pen behind the notebook, then keep the red pen left of it", scene
    ).clauses
    assert len(two) == 2 and two[1].moved == ("pen_red",)
    # What "keep" adds that is not understood refuses the whole step.
    (apart,) = parse_instruction(
        "move the pens behind the notebook and keep them apart", scene
    ).clauses
    assert apart.error and not apart.relations
