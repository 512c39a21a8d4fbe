"""Scene files a new user gets wrong: one line that names the file, the object and the fix."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from twin.cli import main
from twin.errors import SceneError
from twin.scene import load_scene, scene_from_dict

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenes"
BASE = yaml.safe_load((EXAMPLES / "eggplant_and_plate.yaml").read_text())


def _with(field, value, index=0):
    data = copy.deepcopy(BASE)
    data["objects"][index][field] = value
    return data


def _plan(path, capsys):
    code = main(["plan", "--scene", str(path), "--instruction", "put the eggplant on the plate"])
    return code, capsys.readouterr().err


def test_a_binary_scene_file_is_named_not_a_decode_error(tmp_path, capsys):
    path = tmp_path / "photo.yaml"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xfe" * 8)
    code, err = _plan(path, capsys)
    assert code == 2
    assert str(path) in err and "not a text file" in err
    assert "UnicodeDecodeError" not in err and "unexpected" not in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    "size",
    [[5.0, 0.07, 0.06], [200, 70, 60], [20, 0.07, 0.06], [0.2, 0.0007, 0.06], [0.2, 0.07, 1e-6]],
    ids=["5 m long", "millimetres", "one size in mm", "under a millimetre across", "a micron"],
)
def test_an_implausible_size_blames_size_in_metres(size):
    with pytest.raises(SceneError) as e:
        scene_from_dict(_with("size", size), source="s.yaml")
    msg = str(e.value)
    assert "object 'eggplant'" in msg and "field 'size'" in msg and "'pose'" not in msg
    assert "sizes are in metres" in msg


def test_an_object_larger_than_the_workspace_blames_size():
    data = _with("size", [0.9, 0.6, 0.05])
    with pytest.raises(SceneError, match="field 'size'.*does not fit the 0.70 x 0.50 m workspace"):
        scene_from_dict(data, source="s.yaml")


def test_a_three_metre_tall_object_is_refused_at_load(tmp_path, capsys):
    path = tmp_path / "tower.yaml"
    path.write_text(yaml.safe_dump(_with("size", [0.2, 0.07, 3.0])))
    code, err = _plan(path, capsys)
    assert code == 2 and str(path) in err and "field 'size'" in err and "3 m tall" in err
    assert "reach" not in err


@pytest.mark.parametrize("yaw, expected", [(720.0, 0.0), (450.0, 90.0), (-190.0, 170.0),
                                           (180.0, 180.0), (-180.0, 180.0), (30.0, 30.0)])  # fmt: skip
def test_finite_yaws_are_normalised(yaw, expected):
    pose = copy.deepcopy(BASE["objects"][0]["pose"])
    pose[2] = yaw
    egg = scene_from_dict(_with("pose", pose), source="s.yaml").get("eggplant")
    assert egg.pose.yaw_deg == pytest.approx(expected)


def test_an_absurd_yaw_is_refused(tmp_path, capsys):
    pose = copy.deepcopy(BASE["objects"][0]["pose"])
    pose[2] = 1e300
    path = tmp_path / "spin.yaml"
    path.write_text(yaml.safe_dump(_with("pose", pose)))
    code, err = _plan(path, capsys)
    assert code == 2 and "field 'pose'" in err and "not an angle" in err
    assert len(err) < 300  # not a 300-digit number


def test_a_numeric_id_must_be_a_string(tmp_path):
    path = tmp_path / "ids.yaml"
    path.write_text(yaml.safe_dump(_with("id", 42)).replace("id: eggplant", "id: 42"))
    with pytest.raises(SceneError) as e:
        load_scene(path)
    msg = str(e.value)
    assert (
        "must be a string" in msg
        and "got 42, which YAML reads as a number" in msg
        and 'id: "42"' in msg
    )
