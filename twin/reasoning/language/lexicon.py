"""The closed vocabulary of the offline reader: object words, modifiers and filler.

Every word of an instruction must be known here, be a placement phrase
(``twin.reasoning.language.phrases``) or name a scene object; anything else is reported
back as not understood rather than skipped, so that no word that changes the meaning
("not", "under", "swap") is ever ignored.
"""

from __future__ import annotations

import colorsys


def _inflect(*verbs: str) -> frozenset[str]:
    """Verbs with their -s, -ing and -ed forms (regular spelling; irregulars listed apart)."""
    out = set()
    for v in verbs:
        out.add(v)
        stem = v[:-1] if v.endswith("e") else v
        out |= {v + "s", stem + "ing", stem + "ed", v + "es"}
        if len(v) > 2 and v[-1] in "ptgbd" and v[-2] in "aeiou" and v[-3] not in "aeiou":
            out |= {v + v[-1] + "ing", v + v[-1] + "ed"}
    return frozenset(out)


# Verbs that only say "move it": the placement phrase carries the meaning.
PLACE_VERBS = _inflect(
    "put",
    "place",
    "move",
    "set",
    "lay",
    "drop",
    "pop",
    "shove",
    "slide",
    "push",
    "bring",
    "carry",
    "transfer",
    "position",
    "arrange",
    "stick",
    "keep",
    "relocate",
    "shift",
    "toss",
    "plonk",
    "plop",
    "park",
    "rest",
    "nudge",
    "drag",
    "pull",
    "stash",
    "store",
    "deposit",
    "return",
    "tuck",
    # "nest the small cup inside the big one": one inside the other.
    "nest",
    "dump",
    "roll",
    "slot",
    "group",
    "gather",
    "collect",
    "stand",
    "sit",
    "reposition",
    "lie",
    "leave",
    "get",
    "go",
    "come",
    "belong",
    "end",
    "stay",
    "live",
    "stack",
    "pile",
    "make",
    "build",
    "form",
    "tidy",
    "line",
    "pack",
) | {"laid", "brought", "kept", "went", "gone", "came", "sat", "stood", "lying", "lies", "got"}
# Verbs of picking up: "pick up X and put it ...", "take X off Y".
TAKE_VERBS = _inflect("take", "pick", "grab", "lift", "remove", "fetch", "unstack") | {
    "took",
    "taken",
}
# Auxiliaries, wrappers and politeness: no meaning for placement.
FILLER = frozenset(
    """
    please kindly could can would will you mind i we want wanted like need needs needed
    should must shall have has had to be is are am was were been being do does did
    up down over back across? now just simply gently carefully slowly quickly neatly nicely
    ok okay hey thanks thank love so that which who such sure try let us lets me for also
    well go ahead really maybe perhaps somewhere exactly precisely directly immediately
    if possible right away here again instead rather actually there's whilst while
    pls plz please ta cheers fine anyway anyhow alright much yeah yep yup
    """.replace("?", "").split()
) - {"across"}
# Determiners and quantifiers of a noun phrase.
DETERMINERS = frozenset("the a an my your our his her their its this these those some".split())
UNIVERSAL = frozenset({"all", "every", "each", "both"})
NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "both": 2}
EVERYTHING = frozenset({"everything", "anything"})
GENERIC = frozenset("one ones thing things object objects item items stuff piece pieces".split())
PRONOUNS_SINGULAR = frozenset({"it", "him"})
PRONOUNS_PLURAL = frozenset({"them", "they"})
# "a pair of pliers", "the slice of toast": the noun after "of" is the object.
MEASURES = frozenset(
    "pair slice piece roll bit bunch box packet bag stick sheet bar ball tube".split()
)
# Words before a noun that never pick one object out ("the coffee mug", "the fruit bowl").
COMPOUND = frozenset(
    """
    coffee tea fruit cereal soup salad dinner kitchen paper plastic wooden wood metal
    glass ceramic steel rubber cardboard toy shiny old new little small big large nice
    whole fresh ripe raw real cute favourite favorite usual
    """.split()
)
EXCEPT = (
    "except for",
    "except",
    "but not",
    "but",
    "apart from",
    "other than",
    "excluding",
    "save for",
)
TOO = frozenset({"too", "also", "as well"})
NEGATIONS = frozenset({"not", "never", "no", "without", "neither", "nor", "nothing", "dont"})
CONJUNCTIONS = frozenset({"and", "&", "plus", ","})

# Size words: (attribute, +1 for the largest, -1 for the smallest).
SIZES = {
    **{w: ("area", 1) for w in "big bigger biggest large larger largest huge giant".split()},
    **{w: ("area", -1) for w in "little small smaller smallest tiny mini".split()},
    **{w: ("length", 1) for w in "long longer longest".split()},
    **{w: ("length", -1) for w in "short shorter shortest".split()},
    **{w: ("height", 1) for w in "tall taller tallest high".split()},
    **{w: ("height", -1) for w in "low lower flat flatter".split()},
    # The middle one by size, of three or more.
    "medium": ("area", 0),
}
# "the crayon lying by itself over there": the one apart from everything (a word of the
# reader's own, written in by the normaliser before the noun).
ALONE = "\u2042alone"
# Position words among same-kind objects: (axis 0 = x / 1 = y, +1 for the extreme at +).
POSITIONS = {
    "left": (0, -1),
    "leftmost": (0, -1),
    "right": (0, 1),
    "rightmost": (0, 1),
    "front": (1, -1),
    "frontmost": (1, -1),
    "nearest": (1, -1),
    "closest": (1, -1),
    "back": (1, 1),
    "rear": (1, 1),
    "backmost": (1, 1),
    "furthest": (1, 1),
    "farthest": (1, 1),
    # The one between the others (sign 0).
    "middle": (0, 0),
    "centre": (0, 0),
    "center": (0, 0),
}

# Named colours and how a colour word is read.
COLORS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.10, 0.10),
    "green": (0.15, 0.65, 0.20),
    "blue": (0.15, 0.30, 0.85),
    "yellow": (0.95, 0.85, 0.15),
    "orange": (0.95, 0.50, 0.10),
    "purple": (0.45, 0.15, 0.55),
    "pink": (0.95, 0.55, 0.70),
    "brown": (0.50, 0.32, 0.18),
    "white": (0.95, 0.95, 0.95),
    "black": (0.08, 0.08, 0.08),
    "grey": (0.50, 0.50, 0.50),
}
COLOR_ALIASES = {
    "gray": "grey", "violet": "purple", "silver": "grey", "golden": "yellow", "clear": "white",
    "transparent": "white",
}  # fmt: skip
# Colour words that span several bins of color_name: a gold spoon is yellow or orange.
COLOR_SPANS = {"gold": frozenset({"yellow", "orange"}), "golden": frozenset({"yellow", "orange"})}


def colour_word(word: str) -> str:
    """The colour a word says, for colour_fits ("gray" -> grey; "gold" spans bins)."""
    return word if word in COLOR_SPANS else COLOR_ALIASES.get(word, word)


def is_colour(word: str) -> bool:
    """Whether a word names a colour ("red", "gray", "gold")."""
    return colour_word(word) in COLORS or word in COLOR_SPANS


def colour_fits(rgb: tuple[float, float, float], colour: str) -> bool:
    """Whether an sRGB colour is what a colour word (after COLOR_ALIASES) says."""
    return color_name(rgb) in COLOR_SPANS.get(colour, frozenset({colour}))


def color_name(rgb: tuple[float, float, float]) -> str:
    """The colour word a person would use for an sRGB colour (hue, saturation, value bins)."""
    h, s, v = colorsys.rgb_to_hsv(*(min(max(float(c), 0.0), 1.0) for c in rgb))
    hue = h * 360.0
    if s < 0.25 or v < 0.2:
        return "black" if v < 0.2 else "white" if v > 0.85 else "grey"
    if 10 <= hue < 50 and (v <= 0.65 or (s < 0.55 and v <= 0.8)):
        return "brown"
    for upper, name in (
        (12, "red"), (45, "orange"), (70, "yellow"), (165, "green"), (255, "blue"),
        (290, "purple"), (340, "pink"), (361, "red"),
    ):  # fmt: skip
        if hue < upper:
            if name == "red" and v > 0.8 and s < 0.5:
                return "pink"
            if name == "pink" and v < 0.6:
                return "purple"
            return name
    return "red"


# Synonyms: a word people use -> the label noun a scene uses.
SYNONYMS = {
    "aubergine": "eggplant",
    "brinjal": "eggplant",
    "courgette": "zucchini",
    "cellphone": "phone",
    "cell phone": "phone",
    "mobile": "phone",
    "mobile phone": "phone",
    "smartphone": "phone",
    "telephone": "phone",
    "biro": "pen",
    "ballpoint": "pen",
    "ballpoint pen": "pen",
    "rubber": "eraser",
    "spanner": "wrench",
    "measuring tape": "tape_measure",
    "chopping board": "cutting_board",
    "cutting board": "cutting_board",
    "teddy": "teddy_bear",
    "teddy bear": "teddy_bear",
    "sticky tape": "tape",
    "scotch tape": "tape",
    "tape roll": "tape",
    "felt tip": "marker",
    "felt pen": "marker",
    "sharpie": "marker",
    "beaker": "cup",
    "tumbler": "glass",
    "capsicum": "pepper",
    "bell pepper": "pepper",
    "sweet pepper": "pepper",
    "tangerine": "mandarin",
    "clementine": "mandarin",
    "spud": "potato",
    "tin": "can",
    "soda can": "can",
    "hamper": "basket",
    "cube": "block",
    "brick": "block",
    "cookie": "biscuit",
    "serviette": "napkin",
    "notepad": "notebook",
    "jam": "jam_jar",
    "jelly jar": "jam_jar",
    "car": "toy_car",
    "toy car": "toy_car",
    "teaspoon": "spoon",
    "tablespoon": "spoon",
    "laptop computer": "laptop",
    "box cutter": "utility_knife",
    "stanley knife": "utility_knife",
    "carpet knife": "utility_knife",
    "nappy": "diaper",
    "nappies": "diaper",
    "dummy": "pacifier",
    "soother": "pacifier",
}

# A small tabletop taxonomy: category noun -> the label nouns it covers.
TAXONOMY: dict[str, frozenset[str]] = {
    "fruit": frozenset(
        """
        apple banana pear orange lemon lime plum peach apricot mango kiwi grape strawberry
        blueberry raspberry blackberry cherry melon watermelon pineapple grapefruit nectarine
        fig pomegranate coconut papaya mandarin avocado
        """.split()
    ),
    "berry": frozenset("strawberry blueberry raspberry blackberry cranberry gooseberry".split()),
    "vegetable": frozenset(
        """
        carrot potato eggplant zucchini tomato onion garlic pepper cucumber broccoli
        cauliflower cabbage lettuce leek celery corn pumpkin squash radish beet beetroot
        mushroom pea bean asparagus spinach artichoke chili sweet_potato
        """.split()
    ),
    "cutlery": frozenset("fork knife spoon chopsticks".split()),
    "plant": frozenset(
        "plant seedling sapling flower cactus succulent herb fern bonsai houseplant".split()
    ),
    "tool": frozenset(
        """
        screwdriver hammer wrench pliers tape_measure saw drill chisel mallet clamp level
        file allen_key trowel rake hand_rake shears pruning_shears secateurs spade hoe
        """.split()
    ),
    "toy": frozenset(
        """
        toy_car teddy_bear ball block doll robot puzzle rattle yoyo top lego train truck
        dinosaur figure rubber_duck duck
        """.split()
    ),
    "stationery": frozenset(
        """
        pen pencil marker eraser stapler tape ruler scissors notebook sharpener crayon
        paper_clip glue_stick highlighter sticky_notes sticky_note post_it tape_dispenser
        hole_punch envelope notepad
        """.split()
    ),
    "dish": frozenset("plate bowl cup mug glass saucer".split()),
    # Glasses of every kind (a tumbler is a glass).
    "glass": frozenset("glass tumbler wine_glass pint_glass shot_glass beaker goblet".split()),
    "drink": frozenset(
        """
        bottle can beer soda tonic juice juice_box juice_carton sippy_cup milk water_bottle
        wine soda_can beer_bottle tonic_can cola lemonade carton drink
        """.split()
    ),
    "sharp": frozenset(
        """
        knife scissors craft_knife bread_knife utility_knife box_cutter cutter razor
        razor_blade blade scalpel needle pin seam_ripper ripper awl shears secateurs
        pruning_shears chisel saw skewer thumbtack tack
        """.split()
    ),
    "painting": frozenset(
        "paint paint_pot paintbrush brush palette easel canvas paint_tube watercolour".split()
    ),
    "writing": frozenset(
        "pen pencil marker highlighter crayon chalk felt_tip fountain_pen biro".split()
    ),
    "electronics": frozenset(
        """
        phone laptop tablet mouse keyboard charger cable headphones earbuds camera remote
        speaker calculator
        """.split()
    ),
}
# Category words (singular and plural forms people use) -> taxonomy key.
CATEGORY_WORDS = {
    "fruit": "fruit", "fruits": "fruit",
    "berry": "berry", "berries": "berry",
    "vegetable": "vegetable", "vegetables": "vegetable", "veg": "vegetable",
    "veggie": "vegetable", "veggies": "vegetable",
    "cutlery": "cutlery", "silverware": "cutlery", "flatware": "cutlery",
    "utensil": "cutlery", "utensils": "cutlery",
    "tool": "tool", "tools": "tool",
    "plant": "plant", "plants": "plant",
    "toy": "toy", "toys": "toy",
    "stationery": "stationery", "office supplies": "stationery",
    "dish": "dish", "dishes": "dish", "crockery": "dish", "tableware": "dish",
    "glass": "glass", "glasses": "glass",
    "drink": "drink", "drinks": "drink", "beverage": "drink", "beverages": "drink",
    "sharp things": "sharp", "sharp objects": "sharp", "sharp stuff": "sharp",
    "anything sharp": "sharp", "everything sharp": "sharp", "sharp ones": "sharp",
    "sharp items": "sharp",
    "painting stuff": "painting", "painting things": "painting", "painting supplies": "painting",
    "paints": "painting", "art supplies": "painting", "painting gear": "painting",
    "writing things": "writing", "drawing things": "writing", "writing stuff": "writing",
    "writing tools": "writing",
    "electronics": "electronics", "gadgets": "electronics", "devices": "electronics",
}  # fmt: skip
# Category words that are mass nouns: "the fruit" means all of it.
MASS_CATEGORIES = frozenset(
    {
        "fruit", "cutlery", "silverware", "flatware", "veg", "stationery", "crockery",
        "tableware", "anything sharp", "everything sharp", "painting stuff", "writing stuff",
        "sharp stuff", "electronics",
    }
)  # fmt: skip
# Words that mark a sentence as a remark, not a step ("careful with the eggs!", "ugh my desk
# is a mess"): such a sentence, with no placement phrase and no negation, is not a step;
# the objects it names are what a later "them" or "him" may mean.
REMARK_WORDS = frozenset(
    """careful ugh oops mess messy gonna guests hmm argh yikes whoa phew sigh hurry tired
    exhausted sorry ha haha lol""".split()
)
# Other tabletop nouns the reader knows: said of an object the scene lacks, they are
# refused at once ("there is no cup on the table") instead of matched by meaning.
KNOWN_NOUNS = frozenset(
    """
    cup glass bottle can jar box tray plate bowl saucer mug laptop keyboard mouse book
    notebook phone remote wallet keys key glasses watch lamp candle vase napkin towel sponge
    egg toast bread cheese butter sandwich cake biscuit cracker chocolate candy sweet
    lid cap coaster basket crate bin bag pot pan kettle teapot bucket board tablet charger
    cable headphones camera clock calculator scissors ruler pencil crayon paintbrush brush
    comb toothbrush soap shampoo bottle flask thermos cone can tin spray container
    thimble spool pincushion fabric wool yarn thread button
    """.split()
) | frozenset(n for names in TAXONOMY.values() for n in names)
