"""Experience memory: YAML round trip, malformed files skipped, dedup, atomic save."""

import os
from dataclasses import replace
from pathlib import Path

import pytest

from twin.errors import ConfigError
from twin.pipeline import plan_instruction
from twin.reasoning.experience_store import REPOSITORY_EXPERIENCES
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.memory import (
    ExperienceStore,
    learned_experiences_dir,
    load_experiences,
    open_memory,
    record_success,
    shipped_experiences_dir,
)
from twin.reasoning.offline import OfflinePlanner
from twin.relations import check
from twin.scene import Pose2, Scene, Workspace, load_scene
from twin.testing.memory import copy_shipped_experiences, tracked_experience_files

ROOT = Path(__file__).resolve().parents[2]


def test_shipped_experiences_load_and_their_relations_hold(shipped_experiences):
    store = load_experiences(shipped_experiences)
    assert store.errors == []
    assert len(store) >= 10
    assert {e.relation.name for e in store} >= {
        "on", "left_of", "right_of", "in_front_of", "behind", "beside", "far_from",
        "together", "between",
    }  # fmt: skip
    several = [e for e in store if len(e.relation.args) > 2]
    assert len(several) >= 2
    for e in store:
        assert e.source == "human"
        scene = Scene(e.id, Workspace(), e.objects)
        outcome = check(scene, e.relation)
        assert outcome.ok, (e.id, outcome.detail)
        assert set(e.roles.values()) <= {o.id for o in e.objects}


def _copy_store(tmp_path) -> Path:
    return copy_shipped_experiences(tmp_path / "exp")


def test_malformed_files_are_named_and_skipped(tmp_path):
    folder = _copy_store(tmp_path)
    n = len(load_experiences(folder))
    (folder / "broken.yaml").write_text("id: [unclosed\n")
    (folder / "no_objects.yaml").write_text(
        "id: x\ninstruction: put a on b\nrelation: [on, a, b]\n"
    )
    (folder / "bad_relation.yaml").write_text(
        (folder / "apple_in_bowl.yaml").read_text().replace("id: apple_in_bowl", "id: other")
        .replace("relation: ['on', apple, bowl]", "relation: [inside_out, apple, bowl]")
    )  # fmt: skip
    store = load_experiences(folder)
    assert len(store) == n
    named = " ".join(store.errors)
    for name in ("broken.yaml", "no_objects.yaml", "bad_relation.yaml"):
        assert name in named
    assert any("objects" in e for e in store.errors if e.startswith("no_objects.yaml"))


def test_missing_folder_is_an_empty_store(tmp_path):
    store = load_experiences(tmp_path / "nothing")
    assert len(store) == 0 and store.errors == []


def test_add_deduplicates_same_instruction_relation_and_layout(tmp_path):
    store = load_experiences(_copy_store(tmp_path))
    exp = store.get("apple_in_bowl")
    n = len(store)
    nudged = tuple(
        o.moved(Pose2(o.pose.x + 0.003, o.pose.y, o.pose.yaw), on=o.on) for o in exp.objects
    )
    assert not store.add(replace(exp, id="apple_again", objects=nudged))
    moved_apple = tuple(
        o.moved(Pose2(o.pose.x + 0.05, o.pose.y, o.pose.yaw), on=o.on) if o.id == "apple" else o
        for o in exp.objects
    )
    assert store.add(replace(exp, id="apple_offset", objects=moved_apple))
    assert not store.add(replace(exp, id="apple_offset_2", objects=moved_apple))
    assert len(store) == n + 1


def test_save_round_trips_and_is_atomic(tmp_path, monkeypatch):
    store = load_experiences(_copy_store(tmp_path))
    exp = store.get("cup_on_saucer")
    path = store.save(exp)
    again = load_experiences(store.directory).get("cup_on_saucer")
    assert again.to_yaml() == exp.to_yaml()
    old = path.read_text()

    def crash(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", crash)
    changed = replace(exp, instruction="put the cup onto the saucer")
    with pytest.raises(OSError):
        store.save(changed)
    assert path.read_text() == old
    assert [p.name for p in store.directory.iterdir() if p.name.startswith(".")] == []


def test_record_success_from_a_verified_plan(tmp_path):
    scene = load_scene(ROOT / "examples" / "scenes" / "kitchen_five.yaml")
    result = plan_instruction(
        scene,
        "put the eggplant on the plate, then beside the carrot",
        planner=OfflinePlanner(),
        parse=parse_instruction,
    )
    assert result.ok, result.reason
    store = ExperienceStore(directory=tmp_path / "mem")
    added = record_success(store, result)
    assert [e.relation.to_list() for e in added] == [
        ["on", "eggplant", "plate"],
        ["beside", "eggplant", "carrot"],
    ]
    # The implicit clause is stored as a full sentence that names the object.
    assert added[1].instruction == "put the eggplant beside the carrot"
    assert added[0].source == "robot" and added[0].before is not None
    loaded = load_experiences(store.directory)
    assert loaded.errors == [] and len(loaded) == 2
    assert record_success(loaded, result) == []  # the same again: deduplicated
    assert len(load_experiences(store.directory)) == 2


def test_record_success_keeps_a_plural_instruction(tmp_path):
    scene = load_scene(ROOT / "examples" / "scenes" / "potatoes_and_plate.yaml")
    result = plan_instruction(
        scene, "put the potatoes on the plate", planner=OfflinePlanner(), parse=parse_instruction
    )
    store = ExperienceStore(directory=tmp_path / "mem")
    added = record_success(store, result)
    assert [e.instruction for e in added] == ["put the potatoes on the plate"] * 2
    assert len({e.id for e in added}) == 2 and all(len(e.id) <= 48 for e in added)


def _result(name="eggplant_and_plate.yaml", text="put the eggplant behind the plate"):
    scene = load_scene(ROOT / "examples" / "scenes" / name)
    result = plan_instruction(scene, text, planner=OfflinePlanner(), parse=parse_instruction)
    assert result.ok, result.reason
    return result


def test_learned_experiences_live_in_twin_home_and_the_shipped_stay_read_only(
    tmp_path, monkeypatch
):
    monkeypatch.setenv("TWIN_HOME", str(tmp_path / "home"))
    assert learned_experiences_dir() == tmp_path / "home" / "experiences"
    shipped = {p.name: p.read_text() for p in tracked_experience_files()}
    store = load_experiences()
    assert store.shipped_directory == shipped_experiences_dir()
    assert store.directory == tmp_path / "home" / "experiences"
    assert {store.origin(e) for e in store} == {"shipped"}
    (added,) = record_success(store, _result())
    # The learned one is written to the user's folder, never to the shipped one.
    assert store.path_of(added) == tmp_path / "home" / "experiences" / f"{added.id}.yaml"
    assert store.path_of(added).exists()
    assert {p.name: p.read_text() for p in tracked_experience_files()} == shipped
    again = load_experiences()
    assert again.origin(again.get(added.id)) == "learned"
    assert len(again) == len(store) and again.shipped_ids == store.shipped_ids
    # The benchmarks' memory: the shipped ones only.
    assert added.id not in {e.id for e in load_experiences(learned=False)}
    # Naming the shipped folder is the same memory, and its files are never written.
    assert len(load_experiences(shipped_experiences_dir())) == len(again)
    assert len(load_experiences(REPOSITORY_EXPERIENCES)) == len(again)
    for folder in (shipped_experiences_dir(), REPOSITORY_EXPERIENCES):
        with pytest.raises(ConfigError, match="read-only"):
            ExperienceStore(directory=folder).save(added)


def test_forget_removes_a_learned_experience_and_refuses_a_shipped_one(tmp_path, monkeypatch):
    monkeypatch.setenv("TWIN_HOME", str(tmp_path / "home"))
    store = load_experiences()
    (added,) = record_success(store, _result())
    path = store.path_of(added)
    with pytest.raises(ConfigError, match="shipped experience .* read-only"):
        store.forget("apple_in_bowl")
    assert (shipped_experiences_dir() / "apple_in_bowl.yaml").exists()
    assert store.forget(added.id) == path and not path.exists()
    assert added.id not in {e.id for e in store}
    assert added.id not in {e.id for e in load_experiences()}
    with pytest.raises(ConfigError, match="no experience 'nope'"):
        store.forget("nope")


def test_a_learned_file_left_in_the_shipped_folder_is_named_not_shipped(tmp_path, monkeypatch):
    import twin.reasoning.experience_store as experience_store

    shipped = copy_shipped_experiences(tmp_path / "shipped")
    (shipped / "robot_put_x_on_y_abcdef.yaml").write_text(
        (shipped / "apple_in_bowl.yaml").read_text().replace("apple_in_bowl", "robot_x")
    )
    monkeypatch.setattr(experience_store, "shipped_experiences_dir", lambda: shipped)
    store = load_experiences()
    assert "robot_x" not in {e.id for e in store}
    assert any(e.startswith("robot_put_x_on_y_abcdef.yaml: a learned") for e in store.errors)


def test_a_named_folder_must_exist(tmp_path):
    with pytest.raises(ConfigError, match="does not exist"):
        open_memory(tmp_path / "typo")
    assert len(open_memory(copy_shipped_experiences(tmp_path / "exp"))) >= 10


def test_without_twin_home_the_platform_data_folder_is_used(tmp_path, monkeypatch):
    monkeypatch.delenv("TWIN_HOME", raising=False)
    monkeypatch.setattr("sys.platform", "linux")
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    assert learned_experiences_dir() == tmp_path / "xdg" / "twin" / "experiences"
    monkeypatch.delenv("XDG_DATA_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert learned_experiences_dir() == tmp_path / "home" / ".local/share/twin/experiences"
