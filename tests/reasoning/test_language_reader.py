"""The mention-and-phrase reader on free phrasings (none of them from benchmarks/language)."""

from pathlib import Path

import pytest

from twin.reasoning.instruction import parse_instruction, relation_hint, split_clauses
from twin.scene import ObjectState, Pose2, Scene, Workspace, load_scene

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


@pytest.fixture(scope="module")
def kitchen():
    return load_scene(SCENES / "kitchen_five.yaml")


@pytest.fixture(scope="module")
def potatoes():
    return load_scene(SCENES / "potatoes_and_plate.yaml")


def _obj(oid, label, shape, size, x, y, rgb=None, **kw):
    return ObjectState(oid, label, shape, size, Pose2(x, y), color=rgb, **kw)


@pytest.fixture(scope="module")
def office():
    """Two mugs of different sizes, two boxes stacked, a tray, a phone and a lychee."""
    return Scene(
        "office",
        Workspace(),
        (
            _obj("tray", "tray", "box", (0.2, 0.14, 0.02), 0.2, 0.12, support=True),
            _obj("mug_1", "mug", "cylinder", (0.08, 0.08, 0.1), -0.2, 0.1, (0.9, 0.9, 0.9)),
            _obj("mug_2", "mug", "cylinder", (0.11, 0.11, 0.12), 0.0, 0.15, (0.1, 0.2, 0.8)),
            _obj("box_a", "box", "box", (0.06, 0.06, 0.06), -0.2, -0.15, (0.8, 0.1, 0.1)),
            _obj("box_b", "box", "box", (0.05, 0.05, 0.05), -0.2, -0.15, (0.1, 0.6, 0.2),
                 on="box_a"),
            _obj("phone", "phone", "box", (0.07, 0.14, 0.01), 0.2, -0.12, (0.05, 0.05, 0.05)),
            _obj("lychee", "lychee", "ellipsoid", (0.03, 0.03, 0.03), 0.02, -0.1,
                 (0.9, 0.3, 0.4)),
            _obj("teacup", "teacup", "cylinder", (0.07, 0.07, 0.06), 0.1, -0.02),
        ),
    )  # fmt: skip


def _read(text, scene):
    parsed = parse_instruction(text, scene)
    return [(sorted(r.to_list() for r in c.relations), c.error) for c in parsed.clauses]


def _rels(text, scene):
    out = _read(text, scene)
    errors = [e for _, e in out if e]
    assert not errors, errors
    return [rels for rels, _ in out]


def _error(text, scene):
    errors = [e for _, e in _read(text, scene) if e]
    assert errors, f"{text!r} was read"
    return errors[0]


@pytest.mark.parametrize(
    "text",
    [
        "plonk the carrot down onto the plate",
        "the carrot has to go on the plate",
        "carrot on plate",
        "would it be possible to put the carrot on the plate",
        "I'd love the carrot on the plate, thanks",
        "go ahead and lay the carrot on top of the plate now",
        "grab the carrot and drop it on the plate",
        "could you pick the carrot up and then pop it onto the plate",
    ],
)
def test_verbs_wrappers_subject_first_and_coordinated_verbs(kitchen, text):
    assert _rels(text, kitchen) == [[["on", "carrot", "plate"]]]


def test_particles_and_intensifiers(kitchen):
    assert _rels("nudge the potato over to the right hand side of the plate", kitchen) == [
        [["right_of", "potato", "plate"]]
    ]
    assert _rels("leave the potato just behind the pineapple", kitchen) == [
        [["behind", "potato", "pineapple"]]
    ]
    assert _rels("put the potato right next to the pineapple", kitchen) == [
        [["beside", "potato", "pineapple"]]
    ]


def test_clause_joiners_make_steps(kitchen):
    text = "first move the carrot behind the plate, and after that put the potato near it"
    assert split_clauses(text) == ["move the carrot behind the plate", "put the potato near it"]
    # "it" is what was just placed.
    assert _rels(text, kitchen)[1] == [["near", "potato", "carrot"]]
    text = "first move the carrot behind the plate, and after that put the potato near the carrot"
    assert _rels(text, kitchen) == [[["behind", "carrot", "plate"]], [["near", "potato", "carrot"]]]
    assert len(_rels("put the carrot on the plate. once you have done that, put it near the "
                     "pineapple", kitchen)) == 2  # fmt: skip
    # "and" before a new verb starts a step once the first half has placed something.
    assert _rels("put the carrot on the plate and move the potato beside the pineapple",
                 kitchen) == [[["on", "carrot", "plate"]], [["beside", "potato", "pineapple"]]]  # fmt: skip


def test_two_placements_in_one_clause_and_too(kitchen):
    assert _rels("put the carrot next to the eggplant and the potato next to the pineapple",
                 kitchen) == [[["beside", "carrot", "eggplant"], ["beside", "potato", "pineapple"]]]  # fmt: skip
    assert _rels("set the potato near the plate and the carrot too", kitchen) == [
        [["near", "carrot", "plate"], ["near", "potato", "plate"]]
    ]
    # Two references for one placement are not guessed at.
    assert "one placement per object" in _error("put the carrot near the plate and the potato",
                                                 kitchen)  # fmt: skip


def test_each_other_and_together(kitchen):
    assert _rels("put the carrot and the potato next to each other", kitchen) == [
        [["beside", "carrot", "potato"]]
    ]
    assert _rels("put the carrot, the potato and the eggplant side by side", kitchen) == [
        [["together", "carrot", "potato", "eggplant"]]
    ]


def test_categories_synonyms_colours_and_everything_except(kitchen):
    assert _rels("put the veggies on the plate", kitchen) == [
        [["on", "carrot", "plate"], ["on", "eggplant", "plate"], ["on", "potato", "plate"]]
    ]
    assert _rels("the aubergine belongs behind the plate", kitchen) == [
        [["behind", "eggplant", "plate"]]
    ]
    assert _rels("put the purple one in front of the plate", kitchen) == [
        [["in_front_of", "eggplant", "plate"]]
    ]
    assert _rels("move everything except the pineapple close to the plate", kitchen) == [
        [["near", "carrot", "plate"], ["near", "eggplant", "plate"], ["near", "potato", "plate"]]
    ]


def test_size_position_and_possessive_modifiers(office):
    assert _rels("put the small mug on the tray", office) == [[["on", "mug_1", "tray"]]]
    assert _rels("put my larger mug on the tray", office) == [[["on", "mug_2", "tray"]]]
    assert _rels("put the left mug on the tray", office) == [[["on", "mug_1", "tray"]]]
    assert _rels("the blue mug goes on the tray", office) == [[["on", "mug_2", "tray"]]]
    assert "mug_1, mug_2" in _error("put the mug on the tray", office)


def test_pronouns_bind_across_clauses(potatoes, kitchen):
    # "them" is the potatoes; "it", not being them, is the plate.
    assert _rels("put the potatoes on the plate, then move them to the left of it", potatoes) == [
        [["on", "potato_1", "plate"], ["on", "potato_2", "plate"]],
        [["left_of", "potato_1", "plate"], ["left_of", "potato_2", "plate"]],
    ]
    # "there" is the last placement's place; "too" keeps the earlier one holding.
    assert _rels("put the carrot on the plate, then put the potato there as well", kitchen) == [
        [["on", "carrot", "plate"]],
        [["on", "carrot", "plate"], ["on", "potato", "plate"]],
    ]
    assert _rels("put the carrot behind the plate, then the potato too", kitchen) == [
        [["behind", "carrot", "plate"]],
        [["behind", "carrot", "plate"], ["behind", "potato", "plate"]],
    ]
    assert _rels("put the carrot on the plate, then put the potato in there", kitchen) == [
        [["on", "carrot", "plate"]],
        [["on", "potato", "plate"]],
    ]
    # "on it" can only mean the plate (the potato is no support).
    assert _rels("put the potato beside the plate and then put the carrot on it", kitchen) == [
        [["beside", "potato", "plate"]],
        [["on", "carrot", "plate"]],
    ]
    # "it" with two earlier objects placed is a refusal that lists them.
    error = _error("put the carrot and the potato near the plate, then move it behind the plate",
                   kitchen)  # fmt: skip
    assert "carrot" in error and "potato" in error and "which" in error
    assert "refers to nothing" in _error("put it on the plate", kitchen)


def test_one_and_the_other_one(potatoes):
    rels = _rels("put one of the potatoes on the plate, then the other one beside the plate",
                 potatoes)  # fmt: skip
    first, second = rels[0][0][1], rels[1][0][1]
    assert {first, second} == {"potato_1", "potato_2"}


def test_ambiguity_is_refused_with_candidates(potatoes):
    error = _error("put the potato in front of the plate", potatoes)
    assert "potato_1" in error and "potato_2" in error


def test_unsupported_placements_are_refused_as_such(kitchen):
    assert "no relation for the middle" in _error("put the carrot in the middle of the table",
                                                  kitchen)  # fmt: skip
    assert "distances" in _error("move the carrot 10 cm to the right", kitchen)
    assert "not a placement the twin supports" in _error("swap the carrot and the potato",
                                                         kitchen)  # fmt: skip
    assert "no relation for under" in _error("put the carrot underneath the plate", kitchen)
    assert "negated" in _error("don't put the carrot on the plate", kitchen)
    assert "of what" in _error("move the carrot to the left", kitchen)


def test_unknown_words_are_named_with_a_suggestion(kitchen, potatoes):
    error = _error("put the carrot zorbly the plate", kitchen)
    assert "zorbly" in error and "did you mean" in error
    assert "there is no banana on the table" in _error("put the banana on the plate", kitchen)
    # An unknown modifier is read past only where the rest picks one object, and said.
    (clause,) = parse_instruction("put the gizmo carrot on the plate", kitchen).clauses
    assert clause.error is None and clause.ignored == ("gizmo",)
    assert "'gizmo'" in _error("put the gizmo potato on the plate", potatoes)


def test_stacking_words(office):
    assert _rels("stack the green box on the red box", office) == [[["on", "box_b", "box_a"]]]
    tower = _rels("build a tower of the tray, the red box and the phone", office)
    assert tower == [[["on", "box_a", "tray"], ["on", "phone", "box_a"]]]
    text = "stack the tray, the red box and the phone on top of each other"
    assert _rels(text, office) == tower
    assert _rels("put the phone on top of the red box", office) == [[["on", "phone", "box_a"]]]
    assert _rels("take the green box off the red box", office) == [[["off", "box_b", "box_a"]]]
    assert _rels("unstack the green box", office) == [[["off", "box_b", "box_a"]]]
    assert "is not on" in _error("take the phone off the tray", office)


def test_taking_off_knows_what_an_earlier_clause_put_it_on(office):
    # The reference may be left out or named; either way it is what the object rests on
    # once the earlier clauses are done, not in the scene as it stands.
    first = [["on", "phone", "box_b"]]
    for text in (
        "put the phone on the green box, then take it off",
        "put the phone on the green box, then take it off the green box",
        "stack the phone on the green box and then take it off again",
    ):
        assert _rels(text, office) == [first, [["off", "phone", "box_b"]]], text
    assert _rels("take the green box off", office) == [[["off", "box_b", "box_a"]]]
    error = _error("put the phone on the tray, then take it off the red box", office)
    assert "phone is not on the red box" in error
    assert "not on anything" in _error("take the phone off", office)


def test_embedding_fallback_for_a_category_the_taxonomy_lacks(office):
    # "teacup" is in no list: the embedding files it with the dishes, clear of the rest.
    assert _rels("put the dishes on the tray", office) == [
        [["on", "mug_1", "tray"], ["on", "mug_2", "tray"], ["on", "teacup", "tray"]]
    ]
    # The small model does not know "lychee": no category is clear enough, so no guess.
    assert "there is no fruit" in _error("put the fruit on the tray", office)


def test_relation_hint_needs_no_scene():
    assert relation_hint("the cup should end up on the left-hand side of the bowl") == "left_of"
    assert relation_hint("put them next to each other") == "beside"
    assert relation_hint("hello") is None


def test_exceptions_floating_quantifiers_its_and_gapping(kitchen):
    assert _rels("put the vegetables on the plate except the potato", kitchen) == [
        [["on", "carrot", "plate"], ["on", "eggplant", "plate"]]
    ]
    assert _rels("the carrot and the potato should both go on the plate", kitchen) == [
        [["on", "carrot", "plate"], ["on", "potato", "plate"]]
    ]
    # "its" binds like "it"; two objects just placed: a refusal naming both.
    text = "put the potato on the plate, then put the eggplant on its left"
    assert _rels(text, kitchen)[1] == [["left_of", "eggplant", "potato"]]
    text = "put the carrot near the plate and the potato near the pineapple, then put the "
    assert "carrot or potato" in _error(text + "eggplant on its left", kitchen)
    assert _rels("put the carrot near the pineapple, then the eggplant", kitchen) == [
        [["near", "carrot", "pineapple"]],
        [["near", "eggplant", "pineapple"]],
    ]


def test_destinations_and_the_table(office):
    assert _rels("move the phone to the tray", office) == [[["on", "phone", "tray"]]]
    assert _rels("move the phone from the mug to the tray", office)[0] == [["on", "phone", "tray"]]
    assert _rels("put the green box on the table", office) == [[["off", "box_b", "box_a"]]]
    assert _rels("put the phone on the table next to the tray", office) == [
        [["beside", "phone", "tray"]]
    ]
    assert "not an object" in _error("put the phone on the left side of the table", office)
    # A side right after the reference says which reference: the right-hand mug.
    assert _rels("put the phone to the left of the mug on the right", office) == [
        [["left_of", "phone", "mug_2"]]
    ]


def test_a_group_leaves_out_its_own_reference(kitchen):
    assert _rels("move all the vegetables close to the carrot", kitchen) == [
        [["near", "eggplant", "carrot"], ["near", "potato", "carrot"]]
    ]


def test_embedding_fallback_for_a_placement_phrase(kitchen):
    # Not in the bank, but the model puts it clearly nearest "near" phrases.
    assert _rels("put the carrot in proximity to the plate", kitchen) == [
        [["near", "carrot", "plate"]]
    ]
    # Not clear enough: refused with the nearest supported phrasing.
    error = _error("put the carrot leftwards of the plate", kitchen)
    assert "'leftwards of'" in error and "did you mean 'to the left of'?" in error
