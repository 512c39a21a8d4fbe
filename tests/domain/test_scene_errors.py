"""Bad scene files give one clear error naming the file, the object and the field."""

from __future__ import annotations

import pytest

from twin.cli import main
from twin.errors import SceneError
from twin.scene import load_scene

GOOD = """\
name: t
workspace: {size: [0.70, 0.50]}
objects:
  - {id: plate, label: plate, shape: cylinder, size: [0.22, 0.22, 0.02], pose: [0.1, 0.0, 0], support: true}
"""


@pytest.mark.parametrize(
    "extra, words",
    [
        (
            "  - {id: cup, shape: cone, size: [0.1, 0.1, 0.1], pose: [-0.2, 0, 0]}\n",
            ["cup", "shape", "cone"],
        ),
        (
            "  - {id: plate, shape: box, size: [0.1, 0.1, 0.1], pose: [-0.2, 0, 0]}\n",
            ["plate", "duplicate"],
        ),
        (
            "  - {id: cup, shape: box, size: [0.1, -0.1, 0.1], pose: [-0.2, 0, 0]}\n",
            ["cup", "size", "positive"],
        ),
        (
            "  - {id: cup, shape: box, size: [0.1, 0.1, 0.1], pose: [0.33, 0, 0]}\n",
            ["cup", "pose", "workspace"],
        ),
        (
            "  - {id: cup, shape: box, size: [0.1, 0.1, 0.1], pose: [0.12, 0.02, 0]}\n",
            ["cup", "overlaps", "plate"],
        ),
        ("  - {id: cup, shape: box, size: [0.1, 0.1], pose: [-0.2, 0, 0]}\n", ["cup", "size"]),
    ],
)
def test_bad_scene_names_file_object_and_field(tmp_path, extra, words):
    path = tmp_path / "bad.yaml"
    path.write_text(GOOD + extra)
    with pytest.raises(SceneError) as e:
        load_scene(path)
    message = str(e.value)
    assert str(path) in message
    for w in words:
        assert w in message


def test_good_scene_loads(tmp_path):
    path = tmp_path / "good.yaml"
    path.write_text(GOOD)
    assert load_scene(path).ids == ["plate"]


def test_twin_show_prints_a_scene_error_as_one_line(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(
        GOOD + "  - {id: cup, shape: cone, size: [0.1, 0.1, 0.1], pose: [-0.2, 0, 0]}\n"
    )
    assert main(["show", "--scene", str(path), "--no-wait"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0
    assert err.startswith("twin show:") and "cone" in err and "Traceback" not in err


def test_twin_show_missing_file(tmp_path, capsys):
    assert main(["show", "--scene", str(tmp_path / "none.yaml"), "--no-wait"]) == 2
    assert "cannot read scene file" in capsys.readouterr().err
