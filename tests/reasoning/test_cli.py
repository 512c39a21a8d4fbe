"""`twin plan` and `twin experiences` end to end through twin.cli.main."""

import json
from pathlib import Path

import pytest

from twin.cli import main
from twin.reasoning.memory import load_experiences
from twin.relations import Relation, check, validity_violations
from twin.scene import Pose2, load_scene, save_scene
from twin.testing.memory import copy_shipped_experiences

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "examples" / "scenes"


def _plan_json(capsys, *argv):
    code = main(["plan", *argv, "--json"])
    out = capsys.readouterr().out
    return code, json.loads(out)


@pytest.mark.parametrize(
    "scene, text",
    [
        ("eggplant_and_plate", "put the eggplant on the right of the plate"),
        (
            "potatoes_and_plate",
            "put one potato to the left of the plate and the other to the right",
        ),
        ("kitchen_five", "put the eggplant on the plate, then beside the carrot"),
    ],
)
def test_plan_json_on_example_scenes(capsys, scene, text):
    path = SCENES / f"{scene}.yaml"
    code, data = _plan_json(
        capsys, "--scene", str(path), "--instruction", text, "--verifier", "relations"
    )
    assert code == 0 and data["status"] == "ok" and data["reason"] is None
    assert data["instruction"] == text and data["method"] == "offline"
    initial = load_scene(path)
    before = initial
    for step in data["steps"]:
        # The SPEC state lists every object; rebuild it over the scene's own objects.
        assert sorted(o["id"] for o in step["state"]) == sorted(initial.ids)
        state = initial.replaced(
            *(
                initial.get(o["id"]).moved(Pose2.from_list(o["pose"]), on=o["on"])
                for o in step["state"]
            )
        )
        for r in step["relations"]:
            assert check(state, Relation.from_list(r)).ok
        moved = [m["id"] for m in step["moves"]]
        assert validity_violations(before, state, concerned=moved) == []
        for m in step["moves"]:
            assert state.get(m["id"]).pose.to_list() == pytest.approx(m["to"], abs=1e-3)
        before = state


def test_plan_with_the_twin_verifier(capsys):
    code, data = _plan_json(
        capsys,
        "--scene",
        str(SCENES / "eggplant_and_plate.yaml"),
        "--instruction",
        "put the eggplant on the plate",
    )
    assert code == 0, data["reason"]
    names = {c["check"] for c in data["steps"][0]["checks"]}
    assert {"instruction", "validity"} <= names


def test_plan_refusal_exit_code_and_summary(capsys):
    path = str(SCENES / "eggplant_and_plate.yaml")
    code, data = _plan_json(
        capsys, "--scene", path, "--instruction", "put the eggplant in the moon",
        "--no-reference", "--verifier", "relations",
    )  # fmt: skip
    assert code == 3 and data["status"] == "refused" and "no moon" in data["reason"]
    assert data["steps"] == []
    code = main(
        ["plan", "--scene", path, "--instruction", "put the eggplant on the plate",
         "--no-reference", "--verifier", "relations", "--explain"]
    )  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0 and "plan ok" in out and "instruction" in out


def test_plan_bad_inputs_are_one_line_errors(capsys, tmp_path):
    code = main(["plan", "--scene", str(tmp_path / "none.yaml"), "--instruction", "x"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "none.yaml" in err
    code = main(
        ["plan", "--scene", str(SCENES / "eggplant_and_plate.yaml"), "--instruction", "x",
         "--llm", "gpt:turbo"]
    )  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2 and "valid forms" in err


def _copy_store(tmp_path):
    return copy_shipped_experiences(tmp_path / "exp")


def test_experiences_list_show_search(capsys, tmp_path):
    folder = str(_copy_store(tmp_path))
    assert main(["experiences", "--experiences", folder, "list"]) == 0
    out = capsys.readouterr().out
    assert "apple_in_bowl" in out and len(out.strip().splitlines()) >= 10
    assert main(["experiences", "--experiences", folder, "show", "cup_on_saucer"]) == 0
    assert "instruction: put the cup on the saucer" in capsys.readouterr().out
    assert main(["experiences", "--experiences", folder, "show", "nope"]) == 2
    assert "no experience 'nope'" in capsys.readouterr().err
    assert main(["experiences", "--experiences", folder, "search", "put a pear in a bowl"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert "apple_in_bowl" in first


def test_experiences_add_plans_records_and_dedups(capsys, tmp_path):
    folder = _copy_store(tmp_path)
    n = len(load_experiences(folder))
    argv = ["experiences", "--experiences", str(folder), "add",
            "--scene", str(SCENES / "eggplant_and_plate.yaml"),
            "--instruction", "put the eggplant behind the plate"]  # fmt: skip
    assert main(argv) == 0
    assert "recorded" in capsys.readouterr().out
    store = load_experiences(folder)
    assert len(store) == n + 1 and store.errors == []
    assert main(argv) == 0
    assert "already stored" in capsys.readouterr().out
    assert len(load_experiences(folder)) == n + 1


def test_experiences_add_from_an_after_scene(capsys, tmp_path):
    folder = _copy_store(tmp_path)
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    egg = scene.get("eggplant")
    plate = scene.get("plate")
    after = scene.replaced(egg.moved(plate.pose, on="plate"))
    save_scene(after, tmp_path / "after.yaml")
    argv = ["experiences", "--experiences", str(folder), "add",
            "--scene", str(SCENES / "eggplant_and_plate.yaml"),
            "--instruction", "put the eggplant onto the plate",
            "--after", str(tmp_path / "after.yaml")]  # fmt: skip
    assert main(argv) == 0
    exp = [
        e for e in load_experiences(folder) if e.instruction == "put the eggplant onto the plate"
    ]
    assert len(exp) == 1 and exp[0].source == "human" and exp[0].relation.name == "on"
    # An after-scene that does not carry the instruction out is not recorded.
    argv[-3] = "put the eggplant to the left of the plate"
    assert main(argv) == 2
    assert "does not carry out" in capsys.readouterr().err


def test_experiences_list_tells_shipped_from_learned_and_forget_removes_learned(
    capsys, tmp_path, monkeypatch
):
    monkeypatch.setenv("TWIN_HOME", str(tmp_path / "home"))
    argv = ["experiences", "add", "--scene", str(SCENES / "eggplant_and_plate.yaml"),
            "--instruction", "put the eggplant behind the plate"]  # fmt: skip
    assert main(argv) == 0
    (learned,) = (tmp_path / "home" / "experiences").glob("*.yaml")
    capsys.readouterr()
    assert main(["experiences", "list"]) == 0
    rows = {line.split()[0]: line.split()[1] for line in capsys.readouterr().out.splitlines()}
    assert rows["apple_in_bowl"] == "shipped" and rows[learned.stem] == "learned"
    assert main(["experiences", "forget", "apple_in_bowl"]) == 2
    err = capsys.readouterr().err
    assert "shipped" in err and "read-only" in err and len(err.strip().splitlines()) == 1
    assert main(["experiences", "forget", learned.stem]) == 0
    assert f"forgot {learned.stem}" in capsys.readouterr().out and not learned.exists()
    assert main(["experiences", "forget", learned.stem]) == 2
    assert f"no experience '{learned.stem}'" in capsys.readouterr().err


def test_a_mistyped_experience_folder_is_named(capsys, tmp_path):
    typo = tmp_path / "experinces"
    argv = ["plan", "--scene", str(SCENES / "eggplant_and_plate.yaml"),
            "--instruction", "put the eggplant behind the plate", "--experiences", str(typo)]  # fmt: skip
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert f"experience folder {typo} does not exist" in err and "Traceback" not in err
    assert main(["experiences", "--experiences", str(typo), "list"]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert not typo.exists()


def test_build_reasoning_forms(tmp_path):
    from twin.errors import ConfigError
    from twin.reasoning.memory import EmbeddingRetriever
    from twin.reasoning.offline import OfflinePlanner
    from twin.reasoning.setup import build_reasoning

    r = build_reasoning()
    assert isinstance(r.planner, OfflinePlanner) and r.llm is None
    assert isinstance(r.retriever, EmbeddingRetriever) and len(r.store) >= 10
    assert build_reasoning(reference=False).retriever is None
    with pytest.raises(ConfigError, match="valid forms"):
        build_reasoning("gpt4")
    with pytest.raises(ConfigError, match="--llm"):
        build_reasoning(retrieval="llm")
    cassette = tmp_path / "c.jsonl"
    cassette.write_text("")
    r = build_reasoning(f"cassette:{cassette}", retrieval="llm-batched", experiences_dir=tmp_path)
    assert r.llm is not None and r.planner.name == r.llm.name
    assert type(r.retriever).__name__ == "LLMScoreRetriever" and r.retriever.batched
