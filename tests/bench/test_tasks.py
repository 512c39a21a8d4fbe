"""Task files: the paper's set, and bad files with messages naming file and field."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from twin.bench.tasks import load_task, load_tasks, ordered, task_files
from twin.errors import ConfigError
from twin.relations import Relation

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "benchmarks" / "paper"
EXTRA = ROOT / "benchmarks" / "extra"


def test_the_paper_set_has_five_tasks_per_category():
    tasks = ordered(load_tasks([PAPER]))
    assert len(tasks) == 15
    cats = [t.category for t in tasks]
    assert cats == ["single"] * 5 + ["multiple"] * 5 + ["sequential"] * 5
    assert [t.id for t in tasks[:5]] == [f"single-{i}" for i in range(1, 6)]
    scenes = {t.category: t.scene.name for t in tasks}
    assert scenes == {
        "single": "eggplant_and_plate",
        "multiple": "potatoes_and_plate",
        "sequential": "kitchen_five",
    }
    for t in tasks:
        steps = 2 if t.category == "sequential" else 1
        assert len(t.expect) == steps, t.id


def test_on_relations_survive_yaml():
    t = load_task(PAPER / "multiple-1.yaml")
    assert t.expect[0].alternatives == ((Relation("on", ("potato", "plate")),),)


def test_any_task_has_both_assignments():
    t = load_task(PAPER / "multiple-3.yaml")
    alts = t.expect[0].alternatives
    assert len(alts) == 2
    assert {r.to_list()[1] for r in alts[0]} == {"potato_1", "potato_2"}
    assert t.expect[0].to_json()["any"][1] == [
        ["left_of", "potato_2", "plate"],
        ["right_of", "potato_1", "plate"],
    ]


def test_extra_set_loads():
    tasks = load_tasks([EXTRA])
    assert len(tasks) >= 8
    assert max(len(t.scene.objects) for t in tasks) >= 5


@pytest.fixture
def folder(tmp_path):
    shutil.copytree(PAPER / "scenes", tmp_path / "scenes")
    return tmp_path


def write(folder, text, name="t.yaml"):
    p = folder / name
    p.write_text(text)
    return p


BASE = "id: t\nscene: scenes/eggplant_and_plate.yaml\ninstruction: put the eggplant right\n"


@pytest.mark.parametrize(
    ("text", "words"),
    [
        (
            "scene: scenes/eggplant_and_plate.yaml\ninstruction: x\nexpect: []\n",
            ["missing field 'id'"],
        ),
        (BASE, ["missing field 'expect'"]),
        (BASE + "expect: []\n", ["field 'expect'", "one entry per step"]),
        (BASE + "expect:\n  - [right_of, eggplant, plate]\n", ["expect[0]", "{all: [...]}"]),
        (
            BASE + "expect:\n  - all: [[above, eggplant, plate]]\n",
            ["expect[0]", "unknown relation 'above'"],
        ),
        (
            BASE + "expect:\n  - all: [[right_of, banana, plate]]\n",
            ["expect[0]", "no object 'banana'", "eggplant, plate"],
        ),
        (BASE + "expect:\n  - all: [[between, eggplant, plate]]\n", ["expect[0]", "takes 3"]),
        (BASE + "expect:\n  - any: [[right_of, eggplant, plate]]\n", ["expect[0]", "any[0]"]),
        (BASE + "expect:\n  - all: []\n", ["expect[0]", "non-empty"]),
        (
            BASE.replace("eggplant_and_plate", "nope")
            + "expect:\n  - all: [[right_of, eggplant, plate]]\n",
            ["field 'scene'", "nope.yaml"],
        ),
        (
            BASE + "category: 3\nexpect:\n  - all: [[right_of, eggplant, plate]]\n",
            ["field 'category'"],
        ),
        ("[1, 2]\n", ["a task file is a mapping"]),
        ("id: [\n", ["not valid YAML"]),
    ],
)
def test_bad_task_files_name_file_and_field(folder, text, words):
    path = write(folder, text)
    with pytest.raises(ConfigError) as info:
        load_task(path)
    msg = str(info.value)
    assert str(path) in msg
    for w in words:
        assert w in msg, (w, msg)


def test_scene_errors_are_passed_on_with_the_task_file(folder):
    (folder / "scenes" / "bad.yaml").write_text(
        "objects:\n  - {id: a, shape: blob, size: [1, 1, 1], pose: [0, 0, 0]}\n"
    )
    path = write(
        folder, BASE.replace("eggplant_and_plate", "bad") + "expect:\n  - all: [[near, a, a]]\n"
    )
    with pytest.raises(
        ConfigError, match=r"t\.yaml: field 'scene': .*bad\.yaml.*object 'a'.*shape"
    ):
        load_task(path)


def test_folders_duplicates_and_missing_paths(folder):
    good = BASE + "expect:\n  - all: [[right_of, eggplant, plate]]\n"
    write(folder, good, "a.yaml")
    write(folder, good, "b.yaml")
    assert [p.name for p in task_files([folder])] == ["a.yaml", "b.yaml"]
    with pytest.raises(ConfigError, match="task id 't' is also used by"):
        load_tasks([folder])
    with pytest.raises(ConfigError, match="no such task file or folder"):
        load_tasks([folder / "missing.yaml"])
    with pytest.raises(ConfigError, match="no task files"):
        load_tasks([_empty(folder)])


def _empty(folder):
    d = folder / "empty"
    d.mkdir()
    return d


def test_labels_are_valid_arguments(folder):
    text = (
        "id: m\nscene: scenes/potatoes_and_plate.yaml\ninstruction: potatoes together\n"
        "tags: [label]\nexpect:\n  - all: [[together, potato]]\n"
    )
    t = load_task(write(folder, text))
    assert t.tags == ("label",) and t.category == "single"
