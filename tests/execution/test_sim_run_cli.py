"""`twin run --sim` end to end through twin.cli.main."""

import json
import re

import pytest

from twin.cli import main
from twin.relations import Relation, check
from twin.scene import scene_from_dict

SCENE = "examples/scenes/eggplant_and_plate.yaml"


def _executed_scene(out, initial_file=SCENE):
    import yaml

    data = yaml.safe_load(open(initial_file))
    by_id = {s["id"]: s for s in out["executed"]["state"]}
    for o in data["objects"]:
        o["pose"] = by_id[o["id"]]["pose"]
        if by_id[o["id"]]["on"]:
            o["on"] = by_id[o["id"]]["on"]
    return scene_from_dict(data, validate=False)


@pytest.mark.slow  # perception, embedding retrieval, verification, motion and sim: ~30 s
def test_run_sim_json_moves_the_eggplant_right_of_the_plate(capsys, experiences_copy):
    memory = experiences_copy
    rc = main(
        [
            "run",
            "--sim",
            "--scene",
            SCENE,
            "--instruction",
            "put the eggplant on the right of the plate",
            "--experiences",
            str(memory),
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert rc == 0
    assert out["status"] == "ok"
    assert out["perceived"] is True
    ex = out["executed"]
    assert ex["collision_free"] is True and ex["contacts"] == []
    assert ex["min_clearance_m"] > 0
    assert ex["simulated_s"] > 0 and ex["planning_s"] > 0
    assert {s["id"] for s in ex["state"]} == {"eggplant", "plate"}
    final = _executed_scene(out)
    assert check(final, Relation("right_of", ("eggplant", "plate"))).ok
    planned = out["steps"][-1]["state"]
    egg_plan = next(s for s in planned if s["id"] == "eggplant")["pose"]
    egg_sim = next(s for s in ex["state"] if s["id"] == "eggplant")["pose"]
    assert abs(egg_plan[0] - egg_sim[0]) < 0.01 and abs(egg_plan[1] - egg_sim[1]) < 0.01
    assert out["motion"]["picks"] == 1
    # Learning from the past: the executed success is now an experience in the memory.
    (remembered,) = out["remembered"]
    assert remembered.startswith("robot_") and (memory / f"{remembered}.yaml").exists()
    assert len(remembered) <= 48 and re.search(r"_[0-9a-f]{6}$", remembered)
    from twin.reasoning.memory import load_experiences

    exp = {e.id: e for e in load_experiences(memory).experiences}[remembered]
    assert exp.source == "robot" and exp.relation == Relation("right_of", ("eggplant", "plate"))
    # The final table is remembered as an arrangement too, reported apart from experiences.
    (arrangement,) = out["remembered_arrangements"]
    assert arrangement != remembered and (memory / f"{arrangement}.yaml").exists()


def test_refused_instruction_moves_nothing(capsys):
    rc = main(
        [
            "run",
            "--sim",
            "--no-perceive",
            "--scene",
            SCENE,
            "--instruction",
            "put the plate on the eggplant",
            "--json",
        ]
    )
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    assert rc != 0
    assert out["status"] in ("refused", "failed")
    assert "executed" not in out
    assert out["perceived"] is False
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and out["reason"] in err[0]
