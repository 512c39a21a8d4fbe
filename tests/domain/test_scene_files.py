"""The SPEC scene model: YAML round trip, and bad files with messages naming what is wrong."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from twin.errors import SceneError, TwinError
from twin.scene import (
    ObjectState,
    Pose2,
    Scene,
    Workspace,
    dump_scene,
    load_scene,
    save_scene,
    scene_from_dict,
    write_atomically,
)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenes"

GOOD = {
    "name": "eggplant_and_plate",
    "workspace": {"size": [0.70, 0.50]},
    "objects": [
        {
            "id": "eggplant",
            "label": "eggplant",
            "shape": "ellipsoid",
            "size": [0.20, 0.07, 0.06],
            "pose": [-0.15, 0.05, 30],
            "color": [0.35, 0.12, 0.45],
            "mass": 0.25,
        },
        {
            "id": "plate",
            "label": "plate",
            "shape": "cylinder",
            "size": [0.22, 0.22, 0.02],
            "pose": [0.10, 0.00, 0],
            "support": True,
            "model": "plate_white",
        },
    ],
}


def write(tmp_path, data, name="scene.yaml"):
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return path


def with_object_field(index, field, value):
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    if value is _DELETE:
        del data["objects"][index][field]
    else:
        data["objects"][index][field] = value
    return data


_DELETE = object()


def test_loads_the_spec_example(tmp_path):
    s = load_scene(write(tmp_path, GOOD))
    assert s.name == "eggplant_and_plate"
    assert (s.workspace.size_x, s.workspace.size_y) == (0.70, 0.50)
    egg = s.get("eggplant")
    assert egg.shape == "ellipsoid" and egg.size == (0.20, 0.07, 0.06)
    assert egg.pose.x == -0.15 and egg.pose.y == 0.05
    assert egg.pose.yaw == pytest.approx(math.radians(30))  # degrees in files, radians in code
    assert egg.color == (0.35, 0.12, 0.45) and egg.mass == 0.25 and egg.on is None
    assert s.get("plate").support and s.get("plate").model == "plate_white"


def test_round_trip_keeps_every_field(tmp_path):
    s = load_scene(write(tmp_path, GOOD))
    s = s.replaced(s.get("eggplant").moved(Pose2(0.12, 0.01, math.radians(-75.5)), on="plate"))
    out = tmp_path / "sub" / "again.yaml"
    save_scene(s, out)
    again = load_scene(out)
    assert again == s
    assert again.get("eggplant").on == "plate"
    assert dump_scene(again) == dump_scene(s)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.stem)
def test_example_scenes_load_and_round_trip(path, tmp_path):
    s = load_scene(path)
    assert len(s.objects) >= 2
    save_scene(s, tmp_path / path.name)
    assert load_scene(tmp_path / path.name) == s


def test_defaults_label_workspace_and_name(tmp_path):
    data = {
        "objects": [
            {"id": "cup", "shape": "cylinder", "size": [0.08, 0.08, 0.1], "pose": [0, 0, 0]}
        ]
    }
    s = load_scene(write(tmp_path, data, "my_cup.yaml"))
    assert s.name == "my_cup"
    assert s.get("cup").label == "cup"
    assert (s.workspace.size_x, s.workspace.size_y) == (0.70, 0.50)


def test_pose_file_form_is_degrees_rounded():
    p = Pose2.from_list([0.123456, -0.2, 45.0])
    assert p.yaw == pytest.approx(math.pi / 4)
    assert p.to_list() == [0.1235, -0.2, 45.0]
    assert Pose2(0, 0, math.radians(-179.999)).yaw_deg == pytest.approx(-179.999)


def test_state_entry_is_the_spec_plan_result_form(tmp_path):
    s = load_scene(write(tmp_path, GOOD))
    state = s.to_state()
    assert state[0] == {
        "id": "eggplant",
        "label": "eggplant",
        "shape": "ellipsoid",
        "size": [0.2, 0.07, 0.06],
        "pose": [-0.15, 0.05, 30.0],
        "z": 0.0,
        "on": None,
    }
    assert [e["id"] for e in state] == ["eggplant", "plate"]


# --- bad files ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("data", "words"),
    [
        (with_object_field(0, "shape", "sphere"), ["object 'eggplant'", "field 'shape'", "sphere"]),
        (
            with_object_field(0, "size", [0.2, 0.07]),
            ["object 'eggplant'", "field 'size'", "3 numbers"],
        ),
        (
            with_object_field(0, "size", [0.2, -0.07, 0.06]),
            ["object 'eggplant'", "'size'", "positive"],
        ),
        (with_object_field(0, "size", [0.2, "wide", 0.06]), ["object 'eggplant'", "'size'"]),
        (with_object_field(1, "pose", [0.1, 0.0]), ["object 'plate'", "field 'pose'", "yaw_deg"]),
        (
            with_object_field(1, "pose", [0.1, float("nan"), 0]),
            ["object 'plate'", "'pose'", "finite"],
        ),
        (with_object_field(0, "pose", _DELETE), ["object 'eggplant'", "field 'pose'"]),
        (with_object_field(0, "id", "Egg Plant"), ["field 'id'", "[a-z0-9_]+", "Egg Plant"]),
        (
            with_object_field(0, "colour", [1, 0, 0]),
            ["object 'eggplant'", "unknown field", "colour"],
        ),
        (with_object_field(0, "color", [1, 0, 2]), ["object 'eggplant'", "field 'color'", "0..1"]),
        (with_object_field(0, "mass", -1), ["object 'eggplant'", "field 'mass'", "positive"]),
        (with_object_field(1, "support", "yes"), ["object 'plate'", "field 'support'"]),
        (with_object_field(0, "label", ""), ["object 'eggplant'", "field 'label'"]),
        (with_object_field(0, "on", "bowl"), ["object 'eggplant'", "field 'on'", "bowl"]),
        ({"objects": "eggplant"}, ["field 'objects'", "list"]),
        ({"workspace": {"size": [0.7]}, "objects": []}, ["workspace.size"]),
        ({"workspace": {"size": [0.7, 0]}, "objects": []}, ["workspace.size", "positive"]),
        ([1, 2, 3], ["must be a mapping"]),
    ],
)
def test_bad_file_names_file_object_and_field(tmp_path, data, words):
    path = write(tmp_path, data, "bad.yaml")
    with pytest.raises(SceneError) as info:
        load_scene(path)
    msg = str(info.value)
    assert str(path) in msg
    for w in words:
        assert w in msg, (w, msg)
    assert "\n" not in msg  # the CLI prints it as one line


def test_scene_error_is_a_twin_error():
    assert issubclass(SceneError, TwinError)


def test_missing_file_and_bad_yaml(tmp_path):
    with pytest.raises(SceneError, match="cannot read scene file"):
        load_scene(tmp_path / "nope.yaml")
    path = write(tmp_path, "objects: [ {id: a,", "broken.yaml")
    with pytest.raises(SceneError, match="not valid YAML") as info:
        load_scene(path)
    assert str(path) in str(info.value)


def test_duplicate_ids_are_refused(tmp_path):
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    data["objects"][1]["id"] = "eggplant"
    with pytest.raises(SceneError, match="object 'eggplant'.*duplicate id"):
        load_scene(write(tmp_path, data))


def test_on_must_name_a_support_or_stackable_object(tmp_path):
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    data["objects"][1]["support"] = False
    data["objects"][1]["stackable"] = False
    data["objects"][0]["on"] = "plate"
    data["objects"][0]["pose"] = [0.1, 0.0, 0]
    with pytest.raises(SceneError, match="nothing can rest on 'plate'"):
        load_scene(write(tmp_path, data))
    # A cylinder is stackable unless marked otherwise (SPEC 3D).
    del data["objects"][1]["stackable"]
    assert load_scene(write(tmp_path, data)).get("eggplant").on == "plate"
    data["objects"][1]["support"] = True
    eggplant = load_scene(write(tmp_path, data)).get("eggplant")
    assert eggplant.on == "plate"
    assert eggplant.z == pytest.approx(GOOD["objects"][1]["size"][2])


def test_stack_z_is_checked_and_saved(tmp_path):
    data = {
        "objects": [
            {"id": "a", "shape": "box", "size": [0.05, 0.05, 0.05], "pose": [0, 0, 0]},
            {"id": "b", "shape": "box", "size": [0.04, 0.04, 0.04], "pose": [0, 0, 0], "on": "a"},
            {"id": "c", "shape": "box", "size": [0.03, 0.03, 0.03], "pose": [0, 0, 0], "on": "b"},
        ]
    }
    s = load_scene(write(tmp_path, data))
    assert [s.get(i).z for i in "abc"] == pytest.approx([0.0, 0.05, 0.09])
    assert s.to_state()[2]["z"] == pytest.approx(0.09)
    again = load_scene(write(tmp_path, s.to_yaml(), "again.yaml"))
    assert again.get("c").z == pytest.approx(0.09)
    data["objects"][2]["z"] = 0.2
    with pytest.raises(SceneError, match="object 'c'.*field 'z'.*not the top of 'b'"):
        load_scene(write(tmp_path, data))
    data["objects"][2]["z"] = 0.092
    assert load_scene(write(tmp_path, data)).get("c").z == pytest.approx(0.092)
    data["objects"][0]["shape"] = "ellipsoid"
    data["objects"][2]["z"] = 0.09
    with pytest.raises(SceneError, match="nothing can rest on 'a'"):
        load_scene(write(tmp_path, data))


def test_overlap_and_workspace_are_refused_unless_not_validating(tmp_path):
    data = with_object_field(0, "pose", [0.1, 0.0, 0])  # on the plate without 'on'
    path = write(tmp_path, data)
    with pytest.raises(SceneError, match="object 'eggplant'.*overlaps 'plate'.*set 'on'"):
        load_scene(path)
    assert load_scene(path, validate=False).get("eggplant").pose.x == 0.1
    out = with_object_field(0, "pose", [0.30, 0.0, 0])  # tip at 0.40 > 0.355
    with pytest.raises(SceneError, match="object 'eggplant'.*field 'pose'.*leaves the 0.70 x 0.50"):
        load_scene(write(tmp_path, out))


def test_scene_lookup_and_replace_errors():
    s = scene_from_dict(GOOD)
    with pytest.raises(SceneError, match="unknown object 'banana'.*eggplant, plate"):
        s.get("banana")
    ghost = ObjectState("ghost", "ghost", "box", (0.1, 0.1, 0.1), Pose2(0, 0))
    with pytest.raises(SceneError, match="ghost"):
        s.replaced(ghost)
    assert [o.id for o in s.with_label("plate")] == ["plate"]


def test_base_height_stacks_supports():
    tray = ObjectState("tray", "tray", "box", (0.3, 0.3, 0.03), Pose2(0, 0), support=True)
    plate = ObjectState("plate", "plate", "cylinder", (0.2, 0.2, 0.02), Pose2(0, 0), True, "tray")
    egg = ObjectState("egg", "egg", "ellipsoid", (0.1, 0.05, 0.05), Pose2(0, 0), on="plate")
    s = Scene("stack", Workspace(), (tray, plate, egg))
    assert s.base_height(tray) == 0.0
    assert s.base_height(plate) == pytest.approx(0.03)
    assert s.base_height(egg) == pytest.approx(0.05)


def test_estimated_mass_by_shape():
    cube = ObjectState("c", "c", "box", (0.1, 0.1, 0.1), Pose2(0, 0))
    assert cube.estimated_mass() == pytest.approx(0.6)
    ell = ObjectState("e", "e", "ellipsoid", (0.1, 0.1, 0.1), Pose2(0, 0))
    assert ell.estimated_mass() == pytest.approx(0.6 * math.pi / 6)
    assert (
        ObjectState("m", "m", "box", (0.1, 0.1, 0.1), Pose2(0, 0), mass=1.5).estimated_mass() == 1.5
    )


def test_write_atomically_replaces_and_leaves_no_temp(tmp_path):
    path = tmp_path / "f.txt"
    write_atomically(path, "one")
    write_atomically(path, "two")
    assert path.read_text() == "two"
    assert [p.name for p in tmp_path.iterdir()] == ["f.txt"]


def test_hand_written_on_key_is_read_as_on(tmp_path):
    # PyYAML (YAML 1.1) reads a bare `on:` key as True; the loader must still see 'on'.
    text = (
        "objects:\n"
        "  - {id: plate, shape: cylinder, size: [0.2, 0.2, 0.02], pose: [0, 0, 0], support: true}\n"
        "  - id: egg\n"
        "    shape: box\n"
        "    size: [0.05, 0.05, 0.05]\n"
        "    pose: [0, 0, 0]\n"
        "    on: plate\n"
    )
    s = load_scene(write(tmp_path, text))
    assert s.get("egg").on == "plate"
