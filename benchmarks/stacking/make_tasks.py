"""Write the stacking benchmark's task files (dev-*.yaml, test-*.yaml) from the table below.

The held-out tasks (test-*) use other scenes, objects, sizes and phrasings than the dev
ones; they were written before any tuning and are not tuned on. Run from the repository
root: ``python benchmarks/stacking/make_tasks.py``.
"""

from __future__ import annotations

from pathlib import Path

import yaml

HERE = Path(__file__).parent

# (id, category, scene, instruction, expect (one entry per step, or None: a refusal),
#  tags, may_move)
TASKS = [
    # --- dev: tuned on ------------------------------------------------------------------
    (
        "dev-tower2",
        "tower",
        "blocks_and_plate",
        "put the blue block on the red block",
        [[["on", "blue_block", "red_block"]]],
        ["tower-2"],
        [],
    ),
    (
        "dev-tower3",
        "tower",
        "blocks_and_plate",
        "build a tower of the red block, the green block and the blue block",
        [[["on", "green_block", "red_block"], ["on", "blue_block", "green_block"]]],
        ["tower-3"],
        [],
    ),
    (
        "dev-on-top",
        "tower",
        "blocks_and_plate",
        "stack the green block on top of the red block",
        [[["on", "green_block", "red_block"]]],
        ["tower-2"],
        [],
    ),
    (
        "dev-support-stack",
        "support",
        "blocks_and_plate",
        "put the red block on the plate, then put the green block on the red block",
        [[["on", "red_block", "plate"]], [["on", "green_block", "red_block"]]],
        ["on-support", "sequential"],
        [],
    ),
    (
        "dev-unstack",
        "unstack",
        "tower_of_three",
        "unstack the blocks",
        [[["off", "blue_block", "green_block"], ["off", "green_block", "red_block"]]],
        ["unstack"],
        [],
    ),
    (
        "dev-take-off",
        "take-off",
        "stacked_kitchen",
        "take the cup off the yellow block",
        [[["off", "cup", "yellow_block"]]],
        ["take-off"],
        [],
    ),
    (
        "dev-into-bowl",
        "container",
        "stacked_kitchen",
        "put the apple in the bowl",
        [[["on", "apple", "bowl"]]],
        ["container"],
        [],
    ),
    (
        "dev-move-under",
        "order",
        "stacked_kitchen",
        "put the yellow block on the plate",
        [[["on", "yellow_block", "plate"]]],
        ["under-first"],
        ["cup"],
    ),
    (
        "dev-take-then-in",
        "container",
        "stacked_kitchen",
        "take the cup off the yellow block, then put the sugar box in the bowl",
        [[["off", "cup", "yellow_block"]], [["on", "sugar_box", "bowl"]]],
        ["take-off", "container", "sequential"],
        [],
    ),
    (
        "dev-mixed",
        "mixed",
        "blocks_and_plate",
        "put the red block to the left of the plate, then put the blue block on the red block",
        [[["left_of", "red_block", "plate"]], [["on", "blue_block", "red_block"]]],
        ["2d", "sequential"],
        [],
    ),
    (
        "dev-top-to-tray",
        "take-off",
        "tower_of_three",
        "put the blue block on the tray",
        [[["on", "blue_block", "tray"]]],
        ["take-off", "on-support"],
        [],
    ),
    (
        "dev-no-wide-on-narrow",
        "impossible",
        "blocks_and_plate",
        "put the plank on the blue block",
        None,
        ["wide-on-narrow"],
        [],
    ),
    (
        "dev-no-stack-on-apple",
        "impossible",
        "blocks_and_plate",
        "put the blue block on the apple",
        None,
        ["not-stackable"],
        [],
    ),
    (
        "dev-no-fit",
        "impossible",
        "stacked_kitchen",
        "put the apple in the jar",
        None,
        ["container-too-small"],
        [],
    ),
    (
        "dev-no-fingers",
        "impossible",
        "stacked_kitchen",
        "put the yellow block in the mug",
        None,
        ["container-fingers"],
        [],
    ),
    # --- held out: not tuned on ---------------------------------------------------------
    (
        "test-tower4",
        "tower",
        "four_blocks_tray",
        "make a tower of the big cube, the purple cube, the white cube and the black cube",
        [
            [
                ["on", "purple_cube", "big_cube"],
                ["on", "white_cube", "purple_cube"],
                ["on", "black_cube", "white_cube"],
            ]
        ],
        ["tower-4"],
        [],
    ),
    (
        "test-tower2",
        "tower",
        "four_blocks_tray",
        "place the black cube on top of the white cube",
        [[["on", "black_cube", "white_cube"]]],
        ["tower-2"],
        [],
    ),
    (
        "test-tower3-tray",
        "support",
        "four_blocks_tray",
        "put the purple cube on the tray, then stack the white cube on the purple cube",
        [[["on", "purple_cube", "tray"]], [["on", "white_cube", "purple_cube"]]],
        ["on-support", "sequential"],
        [],
    ),
    (
        "test-can-on-book",
        "tower",
        "books_and_cans",
        "put the tin on the book",
        [[["on", "tuna_can", "book"]]],
        ["tower-2"],
        [],
    ),
    (
        "test-in-basket",
        "container",
        "books_and_cans",
        "put the pear into the basket",
        [[["on", "pear", "basket"]]],
        ["container"],
        [],
    ),
    (
        "test-cube-in-bowl",
        "container",
        "four_blocks_tray",
        "drop the white cube in the bowl",
        [[["on", "white_cube", "bowl"]]],
        ["container"],
        [],
    ),
    (
        "test-unstack",
        "unstack",
        "stacked_desk",
        "unstack the can and the tin",
        [[["off", "spice_can", "tin"], ["off", "tin", "shoe_box"]]],
        ["unstack"],
        [],
    ),
    (
        "test-take-off",
        "take-off",
        "stacked_desk",
        "take the can off the tin",
        [[["off", "spice_can", "tin"]]],
        ["take-off"],
        [],
    ),
    (
        "test-under-first",
        "order",
        "stacked_desk",
        "put the tin on the coaster",
        [[["on", "tin", "coaster"]]],
        ["under-first"],
        ["spice_can"],
    ),
    (
        "test-mixed",
        "mixed",
        "books_and_cans",
        "put the can to the right of the book, then put the pear in the basket",
        [[["right_of", "can", "book"]], [["on", "pear", "basket"]]],
        ["2d", "sequential"],
        [],
    ),
    (
        "test-lemon-in-mug",
        "container",
        "stacked_desk",
        "put the lemon in the mug",
        [[["on", "lemon", "mug"]]],
        ["container"],
        [],
    ),
    (
        "test-no-board-on-can",
        "impossible",
        "books_and_cans",
        "put the board on top of the can",
        None,
        ["wide-on-narrow"],
        [],
    ),
    (
        "test-no-on-pear",
        "impossible",
        "books_and_cans",
        "put the tin on top of the pear",
        None,
        ["not-stackable"],
        [],
    ),
    (
        "test-no-book-in-basket",
        "impossible",
        "books_and_cans",
        "put the book in the basket",
        None,
        ["container-too-small"],
        [],
    ),
    (
        "test-no-fit",
        "impossible",
        "books_and_cans",
        "put the tin into the glass",
        None,
        ["container-too-small"],
        [],
    ),
    (
        "test-no-fingers",
        "impossible",
        "stacked_desk",
        "put the tin in the mug",
        None,
        ["container-fingers"],
        [],
    ),
    # --- fresh: held out, written after the second round of tuning, run once ------------
    (
        "fresh-tins",
        "tower",
        "pantry_shelf",
        "stack the yellow tin on the red tin",
        [[["on", "yellow_tin", "red_tin"]]],
        ["tower-2"],
        [],
    ),
    (
        "fresh-apple-bowl",
        "container",
        "pantry_shelf",
        "place the apple in the bowl",
        [[["on", "apple", "bowl"]]],
        ["container"],
        ["lemon"],
    ),
    (
        "fresh-egg-crate",
        "container",
        "pantry_shelf",
        "could you put the egg into the crate",
        [[["on", "egg", "crate"]]],
        ["container"],
        [],
    ),
    (
        "fresh-lemon-out",
        "take-off",
        "pantry_shelf",
        "take the lemon out of the bowl",
        [[["off", "lemon", "bowl"]]],
        ["take-off"],
        [],
    ),
    (
        "fresh-jar-tray-tin",
        "support",
        "pantry_shelf",
        "put the jar on the tray, then stack the red tin on the jar",
        [[["on", "jar", "tray"]], [["on", "red_tin", "jar"]]],
        ["on-support", "sequential"],
        [],
    ),
    (
        "fresh-no-on-apple",
        "impossible",
        "pantry_shelf",
        "put the egg on top of the apple",
        None,
        ["no-stack-on-ellipsoid"],
        [],
    ),
    (
        "fresh-no-crate-in-bowl",
        "impossible",
        "pantry_shelf",
        "put the crate in the bowl",
        None,
        ["container-too-small"],
        [],
    ),
    (
        "fresh-tower3",
        "tower",
        "toy_corner",
        "make a tower of the orange block, the purple block and the white block",
        [[["on", "purple_block", "orange_block"], ["on", "white_block", "purple_block"]]],
        ["tower-3"],
        [],
    ),
    (
        "fresh-tower4",
        "tower",
        "toy_corner",
        "build a tower of the yellow block, the orange block, the purple block and the white block",
        [
            [
                ["on", "orange_block", "yellow_block"],
                ["on", "purple_block", "orange_block"],
                ["on", "white_block", "purple_block"],
            ]
        ],
        ["tower-4", "under-first"],
        [],
    ),
    (
        "fresh-ball-box",
        "container",
        "toy_corner",
        "drop the ball in the toy box",
        [[["on", "ball", "toy_box"]]],
        ["container"],
        [],
    ),
    (
        "fresh-take-off",
        "take-off",
        "toy_corner",
        "take the white block off the yellow one",
        [[["off", "white_block", "yellow_block"]]],
        ["take-off"],
        [],
    ),
    (
        "fresh-mixed",
        "mixed",
        "toy_corner",
        "put the toy car to the left of the toy box, then put the purple block on the orange block",
        [[["left_of", "toy_car", "toy_box"]], [["on", "purple_block", "orange_block"]]],
        ["sequential"],
        [],
    ),
    (
        "fresh-under-first",
        "order",
        "toy_corner",
        "put the yellow block on the coaster",
        [[["on", "yellow_block", "coaster"]]],
        ["under-first"],
        ["white_block"],
    ),
    (
        "fresh-no-box-on-block",
        "impossible",
        "toy_corner",
        "put the toy box on the white block",
        None,
        ["wide-on-narrow"],
        [],
    ),
]


def main() -> None:
    for old in HERE.glob("*-*.yaml"):
        old.unlink()
    for tid, category, scene, instruction, expect, tags, may_move in TASKS:
        data = {
            "id": tid,
            "category": category,
            "scene": f"scenes/{scene}.yaml",
            "instruction": instruction,
            "tags": [tid.split("-")[0], *tags],
        }
        if expect is None:
            data["expect"] = []
            data["expect_refusal"] = True
        else:
            data["expect"] = [{"all": step} for step in expect]
        if may_move:
            data["may_move"] = may_move
        text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None)
        (HERE / f"{tid}.yaml").write_text(
            text.replace("- on,", '- "on",').replace("[on,", '["on",')
        )
    print(f"{len(TASKS)} tasks written to {HERE}")


if __name__ == "__main__":
    main()
