"""The round-4 blind set's readings (benchmarks/language4): text-speak and slips of the
hand, categories never narrower than a person means, and what must still be refused. On
the set's scenes, with phrasings beside the set's own."""

from pathlib import Path

import pytest

from twin.reasoning.instruction import parse_instruction
from twin.scene import load_scene

SCENES = Path(__file__).resolve().parents[2] / "benchmarks" / "language4" / "scenes"


@pytest.fixture(scope="module")
def scenes():
    return {p.stem: load_scene(p) for p in SCENES.glob("*.yaml")}


def _one(text, scene):
    (clause,) = parse_instruction(text, scene).clauses
    assert clause.error is None, clause.error
    return sorted(r.to_list() for r in clause.relations), clause


def _refused(text, scene):
    parsed = parse_instruction(text, scene)
    return [c.error for c in parsed.clauses if c.error]


@pytest.mark.parametrize(
    ("scene", "text", "want"),
    [
        # "anything sharp": the seam ripper is sharp too (sewing-10 read the scissors only).
        ("sewing_table", "put anything sharp in the sewing box",
         [["on", "scissors", "sewing_box"], ["on", "seam_ripper", "sewing_box"]]),
        ("sewing_table", "put all the sharp things in the sewing box",
         [["on", "scissors", "sewing_box"], ["on", "seam_ripper", "sewing_box"]]),
        # Text-speak, word for word.
        ("baker_counter", "pls put da small cup in2 da big bowl",
         [["on", "measuring_cup_2", "bowl_1"]]),
        ("garage_workbench", "pls put hammer n pliers in da toolbox thx",
         [["on", "hammer", "toolbox"], ["on", "pliers", "toolbox"]]),
        ("craft_table", "cn u put teh blue crayon on the paper thx",
         [["on", "crayon_2", "paper"]]),
        # Slips of the hand in a scene noun or a position word.
        ("craft_table", "pls put the glue stik beside the red cup", [["beside", "glue_stick", "cup_2"]]),
        ("nursery_changing_table", "move the diaper on the rihgt next to the basket",
         [["beside", "diaper_3", "basket"]]),
        # "box cutter" for the utility knife; "keep X well away from Y".
        ("garage_workbench", "keep the box cutter well away from the pliers",
         [["far_from", "utility_knife", "pliers"]]),
        # A correction of the modifier, the request going on after it.
        ("bathroom_counter", "put the red nail polish, no wait, the pink one, in the basket",
         [["on", "nail_polish_2", "basket"]]),
        # A correction of the placement that says the verb and "it" again.
        ("garage_workbench", "put the hammer in the toolbox, no actually, just put it behind "
         "the tape measure", [["behind", "hammer", "tape_measure"]]),
        # "clear the tray": what rests on it comes off.
        ("garage_workbench", "clear the tray",
         [["off", "screwdriver_2", "tray"], ["off", "wrench", "tray"]]),
        # "nest X inside Y".
        ("baker_counter", "can you nest the small measuring cup inside the big one",
         [["on", "measuring_cup_2", "measuring_cup_1"]]),
        # "the cup on the far right": the rightmost.
        ("craft_table", "put the cup on the far right in front of the glue stick",
         [["in_front_of", "cup_3", "glue_stick"]]),
        # "the spool between the scissors and the pincushion": one pair of shears, not two.
        ("sewing_table", "put the spool between the scissors and the pincushion into the sewing box",
         [["on", "spool_1", "sewing_box"]]),
    ],
)  # fmt: skip
def test_reads(scenes, scene, text, want):
    got, _ = _one(text, scenes[scene])
    assert got == sorted(want)


def test_a_slip_is_said_back_as_read(scenes):
    _, clause = _one("pls put the glue stik beside the red cup", scenes["craft_table"])
    assert "stik (read as stick)" in clause.ignored


@pytest.mark.parametrize(
    ("scene", "text"),
    [
        # A real word is never read as a scene noun a letter away ("stock" is a word).
        ("craft_table", "put the glue stock beside the red cup"),
        ("craft_table", "put the stock beside the red cup"),
    ],
)
def test_still_refused(scenes, scene, text):
    assert _refused(text, scenes[scene])


def test_stacking_several_on_one_builds_a_tower_on_it(scenes):
    # nursery-12: "diaper_2 on diaper_1; diaper_3 on diaper_1" cannot hold (they overlap).
    got, clause = _one(
        "stack all the diapers on top of the left one", scenes["nursery_changing_table"]
    )
    assert got == [["on", "diaper_2", "diaper_1"], ["on", "diaper_3", "diaper_2"]]
    assert set(clause.moved) == {"diaper_2", "diaper_3"}
    # Put (not stacked) on a support, each still goes on it.
    got, _ = _one("put the diapers on the changing pad", scenes["nursery_changing_table"])
    assert all(r[0] == "on" and r[2] == "changing_pad" for r in got) and len(got) == 3


def test_off_an_ambiguous_support_is_off_the_one_it_lies_on(scenes):
    # sewing-04: two fabrics, the chalk lies on the blue one.
    parsed = parse_instruction(
        "take the chalk off the fabric, then put it next to the thimble", scenes["sewing_table"]
    )
    assert [c.error for c in parsed.clauses] == [None, None]
    assert [r.to_list() for r in parsed.clauses[0].relations] == [["off", "chalk", "fabric_2"]]
    # Put on "the fabric" (no lying on it yet): still asked which.
    assert _refused("put the chalk on the fabric", scenes["sewing_table"])


@pytest.mark.parametrize(
    ("scene", "text", "want", "may"),
    [
        ("baker_counter", "put the white egg in the small bowl, take the brown one out if it's in the way",
         [["on", "egg_3", "bowl_2"]], {"egg_1", "egg_2"}),
        ("craft_table", "Put the small pom pom in the bowl. If the big one's in the way just take it out.",
         [["on", "pompom_1", "bowl"]], {"pompom_2"}),
        ("sewing_table", "Could you put the thimble in the tin? There's a ball of wool in it, just "
         "take that out if you need to.", [["on", "thimble", "button_tin"]], {"wool"}),
    ],
)  # fmt: skip
def test_take_it_out_if_in_the_way_is_a_grant_not_a_step(scenes, scene, text, want, may):
    # Only where it is in the way does it come out: each object the words may mean is
    # granted (making room moves none that is not in the way).
    got, clause = _one(text, scenes[scene])
    assert got == want
    assert set(clause.may_move_aside) == may


def test_take_it_out_without_a_condition_is_no_grant(scenes):
    parsed = parse_instruction(
        "put the thimble in the tin, take the wool out", scenes["sewing_table"]
    )
    assert all(not c.may_move_aside for c in parsed.clauses)


@pytest.mark.parametrize(
    ("scene", "text", "want"),
    [
        # A line of two labels by height.
        ("bathroom_counter", "line up the bottles and the toothpaste by height, tallest on the left",
         [["left_of", "bottle_1", "toothpaste"], ["left_of", "bottle_2", "bottle_1"]]),
        # "in this order" after the sides.
        ("sewing_table", "line the spools up from left to right in this order: white, blue, yellow",
         [["left_of", "spool_2", "spool_1"], ["left_of", "spool_3", "spool_2"]]),
    ],
)  # fmt: skip
def test_lines(scenes, scene, text, want):
    got, _ = _one(text, scenes[scene])
    assert got == sorted(want)


@pytest.mark.parametrize(
    ("scene", "text", "want"),
    [
        # A noun taken back and said again; the generic "the yellow thing" beside it.
        ("nursery_changing_table", "erm, so the yellow thing, the onesie, no wait I mean the "
         "rattle, yeah, can you pop that in the basket", [["on", "rattle", "basket"]]),
        ("nursery_changing_table", "put the onesie, no wait I mean the rattle, in the basket",
         [["on", "rattle", "basket"]]),
        # "the one lying by itself over there": apart from everything; the correction after
        # a question mark; "the, uh, the glue stick".
        ("craft_table", "ok um so the green crayon, the one lying by itself over there, can you "
         "like put it in front of the, uh, the glue stick? no sorry, behind it",
         [["behind", "crayon_3", "glue_stick"]]),
        ("craft_table", "put the crayon lying by itself behind the glue stick",
         [["behind", "crayon_3", "glue_stick"]]),
        # "the other brown one": of the others, the brown one.
        ("baker_counter", "grab the brown egg that's in the small bowl and put it next to the "
         "other brown one", [["beside", "egg_1", "egg_2"], ["off", "egg_1", "bowl_2"]]),
    ],
)  # fmt: skip
def test_corrections_and_references(scenes, scene, text, want):
    got, _ = _one(text, scenes[scene])
    assert got == sorted(want)


@pytest.mark.parametrize(
    ("scene", "text"),
    [
        # Which noun "the rattle" takes back is open (the onesie or the basket): asked.
        ("nursery_changing_table", "put the onesie next to the basket, no wait I mean the rattle"),
        # A yellow thing that is no rattle.
        ("nursery_changing_table", "the blue thing, the rattle, pop that in the basket"),
        # The red crayon lies on the paper: not by itself.
        ("craft_table", "put the red crayon lying by itself behind the glue stick"),
    ],
)
def test_corrections_still_refused(scenes, scene, text):
    assert _refused(text, scenes[scene])


def test_where_it_was_is_the_support_the_last_step_took_it_from(scenes):
    sewing = scenes["sewing_table"]
    parsed = parse_instruction(
        "put the wool from the tin onto the blue fabric, then put the thimble where it was", sewing
    )
    assert [c.error for c in parsed.clauses] == [None, None]
    assert [r.to_list() for r in parsed.clauses[1].relations] == [["on", "thimble", "button_tin"]]
    # Where it stood on the table has no SPEC relation: refused.
    assert _refused("put the thimble next to the tin, then put the spool where it was", sewing)


def test_a_false_start_and_two_names_of_one_object(scenes):
    bench = scenes["garage_workbench"]
    text = (
        "ok so um, the knife thing, the box cutter? yeah put that... put it in the toolbox, "
        "no actually, just put it behind the tape measure"
    )
    got, _ = _one(text, bench)
    assert got == [["behind", "utility_knife", "tape_measure"]]
    # Two names of two objects: "it" is not read as either.
    assert _refused("the hammer, the box cutter? put it behind the tape measure", bench)
