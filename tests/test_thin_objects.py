"""A sheet of paper is a real object: it loads, cannot be picked, and is a support or an
obstacle like any other; the unit check still catches millimetres written as metres."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from twin.cli import main
from twin.errors import SceneError
from twin.scene import load_scene, scene_from_dict

SCENE = """\
name: drawing_under_crayons
workspace: {size: [0.70, 0.50]}
objects:
  - {id: drawing, label: drawing, shape: box, size: [0.297, 0.21, 0.001], pose: [0.10, 0.05, 0],
     support: true, color: [0.95, 0.95, 0.95]}
  - {id: crayon, label: crayon, shape: cylinder, size: [0.09, 0.012, 0.012],
     pose: [0.12, 0.06, 10], on: drawing, color: [0.9, 0.1, 0.1]}
  - {id: cup, label: cup, shape: cylinder, size: [0.08, 0.08, 0.10], pose: [-0.20, -0.10, 0],
     color: [0.2, 0.4, 0.8]}
"""


@pytest.fixture
def drawing(tmp_path) -> Path:
    path = tmp_path / "drawing.yaml"
    path.write_text(SCENE)
    return path


def _plan(capsys, scene: Path, instruction: str) -> tuple[int, dict]:
    status = main(["plan", "--scene", str(scene), "--instruction", instruction, "--json"])
    return status, json.loads(capsys.readouterr().out)


def test_a_sheet_of_paper_loads(drawing):
    scene = load_scene(drawing)
    assert scene.get("drawing").height == pytest.approx(0.001)
    assert scene.get("crayon").z == pytest.approx(0.001)


def test_millimetres_as_metres_are_still_caught():
    data = {"name": "s", "workspace": {"size": [0.7, 0.5]}, "objects": []}
    for size in ([20, 30, 1], [0.2, 0.0008, 0.05], [0.3, 0.2, 0.00001]):
        obj = {"id": "x", "label": "x", "shape": "box", "size": size, "pose": [0, 0, 0]}
        with pytest.raises(SceneError, match="sizes are in metres"):
            scene_from_dict({**data, "objects": [obj]}, source="s.yaml")


def test_the_sheet_cannot_be_picked_and_the_refusal_says_why(drawing, capsys):
    # The drawing already lies to the right of the cup (a clause that already holds costs
    # no move): ask for the left, which needs the sheet picked.
    status, result = _plan(capsys, drawing, "put the drawing to the left of the cup")
    assert status == 3 and result["status"] == "refused"
    assert "cannot grasp 'drawing': it is 1 mm thin" in result["reason"]


def test_the_sheet_is_a_support(drawing, capsys):
    status, result = _plan(capsys, drawing, "put the cup on the drawing")
    assert status == 0, result.get("reason")
    cup = next(o for o in result["steps"][0]["state"] if o["id"] == "cup")
    assert cup["on"] == "drawing"


def test_what_lies_on_the_sheet_can_be_picked(drawing, capsys):
    # The crayon's underside is 1 mm above the table: lifting it off the sheet is not a
    # collision with the table.
    status, result = _plan(capsys, drawing, "put the crayon to the left of the cup")
    assert status == 0, result.get("reason")


def test_the_sheet_is_an_obstacle(drawing, capsys):
    from twin.geometry import intersection_area

    status, result = _plan(capsys, drawing, "put the cup to the right of the drawing")
    assert status == 0, result.get("reason")
    after = scene_from_dict(
        {"name": "a", "workspace": {"size": [0.7, 0.5]}, "objects": result["steps"][0]["state"]},
        source="after",
    )
    assert intersection_area(after.get("cup").footprint(), after.get("drawing").footprint()) == 0


def test_perception_keeps_a_sheet_too_flat_for_depth(drawing):
    from twin.cell import load_cell_config
    from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
    from twin.perception.observe import observe_images
    from twin.perception.render import render_scene

    scene = load_scene(drawing)
    intr = intrinsics_from_cell(load_cell_config())
    images = render_scene(scene, intrinsics=intr, X_TC=overview_camera_pose(intr))
    seen = observe_images(
        images.rgb, images.depth, intr, images.X_TC, prior=scene, keep_missing=False
    )
    assert seen.scene.has("drawing") and "drawing" not in seen.missing
    assert seen.scene.get("drawing").pose == scene.get("drawing").pose
    assert any("1 mm thin, too flat for the depth camera" in w for w in seen.warnings)
