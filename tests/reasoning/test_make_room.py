"""Dense placement search and making room on crowded tables (SPEC "Making room").

Plans here use the SPEC relation verifier (no Drake): the geometry and reachability of
the same plans are exercised by the clutter benchmark with the twin verifier.
"""

import math
import os
import tempfile
from dataclasses import replace
from pathlib import Path

import pytest

from tests.support import obj as _obj
from tests.support import offline_plan
from twin.bench.scoring import score_plan
from twin.bench.tasks import task_from_dict
from twin.footprints import finger_blockers, not_in_the_way
from twin.plan import Move, MovedAside, StepProposal
from twin.reasoning import freespace
from twin.reasoning.memory import load_experiences
from twin.relations import check, validity_violations
from twin.scene import Pose2, Scene, Workspace, scene_from_dict
from twin.testing.memory import copy_shipped_experiences
from twin.verification.sanity import sanity_check

STORE = load_experiences(
    copy_shipped_experiences(Path(tempfile.mkdtemp(dir=os.environ["TWIN_HOME"])))
)
BY_ID = {e.id: e for e in STORE}


class Fixed:
    """A retriever that always hands back one experience."""

    llm_calls = 0

    def __init__(self, experience):
        self.experience = experience

    def retrieve(self, text):
        return self.experience


def _scene(*objs):
    return Scene("t", Workspace(0.70, 0.50), tuple(objs)).settled()


def _plan(scene, text, *, make_room=True, reference=None):
    retriever = Fixed(reference) if reference is not None else None
    return offline_plan(scene, text, retriever=retriever, make_room=make_room)


def _valid(scene, result):
    assert result.status == "ok", result.reason
    before = scene
    for step in result.steps:
        for r in step.relations:
            assert check(step.state, r).ok
        concerned = [m.id for m in step.moves] + [a.id for a in step.moved_aside]
        assert validity_violations(before, step.state, concerned=concerned) == []
        before = step.state


def saucer_taken():
    return _scene(
        _obj("saucer", "cylinder", (0.14, 0.14, 0.015), -0.15, 0.05, support=True),
        _obj("cup", "cylinder", (0.08, 0.08, 0.09), -0.15, 0.05, on="saucer"),
        _obj("pear", "ellipsoid", (0.07, 0.07, 0.09), 0.20, -0.12),
        _obj("bowl", "cylinder", (0.10, 0.10, 0.06), 0.0, 0.10),
        _obj("pen", "box", (0.14, 0.02, 0.02), 0.05, -0.10),
        # 8 mm beside the pen, taller than the fingertips: the pen is boxed in on one side.
        _obj("box", "box", (0.06, 0.09, 0.05), 0.05, -0.037),
    )


# --- least motion and whole footprints -------------------------------------------------------


def test_a_relation_that_already_holds_costs_no_motion():
    # The eggplant is 4 cm left of the plate; the reference puts the lemon right of its
    # glass. Moving it to the other side would be 39 cm of motion for nothing.
    scene = _scene(
        _obj("eggplant", "ellipsoid", (0.20, 0.07, 0.06), -0.175, 0.0),
        _obj("plate", "cylinder", (0.22, 0.22, 0.02), 0.075, 0.0, support=True),
    )
    result = _plan(scene, "put the eggplant near the plate", reference=BY_ID["lemon_near_glass"])
    _valid(scene, result)
    # Issue 23: no move at all (not a pick and a put back where it stood).
    assert result.ok and result.steps[0].moves == ()
    assert result.steps[0].state.get("eggplant").pose == scene.get("eggplant").pose


def test_a_small_move_is_preferred_when_the_relation_needs_one():
    # 19 cm from the plate: "near" needs it within 15 cm, so it moves about 4-8 cm.
    scene = _scene(
        _obj("eggplant", "ellipsoid", (0.20, 0.07, 0.06), -0.325 + 0.10, 0.0),
        _obj("plate", "cylinder", (0.22, 0.22, 0.02), 0.075 + 0.10, 0.0, support=True),
    )
    result = _plan(scene, "put the eggplant near the plate", reference=BY_ID["lemon_near_glass"])
    _valid(scene, result)
    to = result.steps[0].moves[0].pose
    assert to.x < 0.0  # it stays on its own side of the plate
    assert math.hypot(to.x + 0.225, to.y) < 0.12


def test_two_potatoes_on_a_plate_lie_wholly_on_it():
    scene = _scene(
        _obj("potato_1", "ellipsoid", (0.09, 0.06, 0.05), -0.22, -0.10),
        _obj("potato_2", "ellipsoid", (0.09, 0.06, 0.05), -0.22, 0.10),
        _obj("plate", "cylinder", (0.22, 0.22, 0.02), 0.10, 0.0, support=True),
    )
    scene = scene.replaced(
        *(replace(o, label="potato") for o in scene.objects if o.id.startswith("potato"))
    )
    result = _plan(scene, "put the potatoes on the plate")
    _valid(scene, result)
    plate = result.final_state.get("plate")
    for oid in ("potato_1", "potato_2"):
        assert freespace.wholly_on(result.final_state.get(oid), plate)


def test_dense_search_moves_no_bystander():
    objs = [_obj("plate", "cylinder", (0.22, 0.22, 0.02), 0.0, 0.0, support=True)]
    for i in range(12):
        x, y = -0.30 + 0.055 * i, 0.20 if i % 2 else -0.20
        objs.append(_obj(f"cube_{i}", "box", (0.04, 0.04, 0.04), x, y))
    objs.append(_obj("lemon", "ellipsoid", (0.07, 0.06, 0.06), 0.28, 0.06))
    scene = _scene(*objs)
    result = _plan(scene, "put the lemon to the left of the plate")
    _valid(scene, result)
    assert result.steps[0].moved_aside == ()


# --- making room ------------------------------------------------------------------------------


def test_a_taken_goal_moves_the_one_bystander_on_it_first():
    scene = saucer_taken()
    result = _plan(scene, "put the pear on the saucer")
    _valid(scene, result)
    step = result.steps[0]
    assert [a.id for a in step.moved_aside] == ["cup"]
    assert "pear" in step.moved_aside[0].why
    # The cup ends clear of the saucer, on the table; the pear on the saucer.
    assert step.state.get("cup").on is None and step.state.get("pear").on == "saucer"
    assert [m.id for m in step.executed_moves] == ["cup", "pear"]
    out = result.to_json()["steps"][0]["moved_aside"]
    assert out[0]["id"] == "cup" and len(out[0]["to"]) == 3 and out[0]["why"]


def test_a_boxed_in_pick_moves_the_neighbour_in_the_fingers_way():
    scene = saucer_taken()
    assert finger_blockers(scene, scene.get("pen")) == ("box",)
    result = _plan(scene, "put the pen to the right of the pear")
    _valid(scene, result)
    step = result.steps[0]
    assert [a.id for a in step.moved_aside] == ["box"]
    assert "fingers" in step.moved_aside[0].why
    # Where the box went leaves the fingers room to pick the pen.
    assert "box" not in finger_blockers(scene.replaced(step.state.get("box")), scene.get("pen"))


def test_a_jar_about_as_wide_as_long_is_boxed_in_only_when_both_axes_are():
    # Measured 73 x 74 mm, the jar is taken across either side; a bowl 2 cm to its left
    # blocks only the fingers closing along x (1 cm from the jar).
    jar = _obj("jar", "cylinder", (0.073, 0.074, 0.09), 0.0, 0.0)
    bowl = _obj("bowl", "cylinder", (0.16, 0.16, 0.06), -0.1265, 0.0)
    assert finger_blockers(_scene(jar, bowl), jar) == ()
    # A second bowl 2 cm in front blocks the other axis: now the fewest in the way count.
    front = _obj("front", "cylinder", (0.16, 0.16, 0.06), 0.0, -0.1265)
    assert finger_blockers(_scene(jar, bowl, front), jar) in (("bowl",), ("front",))
    # A box 150 mm long is taken only across its width: one axis, as before (the side box
    # runs its whole length: a grasp slid along it is blocked too).
    box = _obj("box", "box", (0.15, 0.05, 0.05), 0.0, 0.0)
    side = _obj("side", "box", (0.15, 0.05, 0.05), 0.0, 0.06)
    assert finger_blockers(_scene(box, side), box) == ("side",)


def test_no_make_room_refuses_and_names_the_object_in_the_way():
    scene = saucer_taken()
    taken = _plan(scene, "put the pear on the saucer", make_room=False)
    assert taken.status == "refused" and "cup" in taken.reason and "--no-make-room" in taken.reason
    boxed = _plan(scene, "put the pen to the right of the pear", make_room=False)
    assert boxed.status == "refused" and "box" in boxed.reason and "boxed in" in boxed.reason


def test_where_no_room_can_be_made_it_refuses_and_says_what_is_in_the_way():
    # A tray filled by a book too wide for the RG2.
    scene = _scene(
        _obj("tray", "box", (0.24, 0.17, 0.02), -0.1, 0.0, support=True),
        _obj("book", "box", (0.22, 0.15, 0.03), -0.1, 0.0, on="tray"),
        _obj("tape", "cylinder", (0.09, 0.09, 0.05), 0.2, 0.0),
    )
    result = _plan(scene, "put the tape on the tray")
    assert result.status == "refused"
    assert "book" in result.reason and "too wide" in result.reason


def test_a_bystander_that_is_not_in_the_way_never_moves():
    scene = saucer_taken()
    result = _plan(scene, "put the pear in front of the bowl")
    _valid(scene, result)
    assert result.steps[0].moved_aside == ()


def test_the_sanity_check_rejects_moving_aside_what_is_in_no_ones_way():
    scene = saucer_taken()
    proposal = StepProposal(
        clause="put the pear on the saucer",
        placements=(Move("pear", Pose2(-0.15, 0.05, 0.0), "saucer"),),
        moved_aside=(
            MovedAside("cup", Pose2(-0.15, -0.09, 0.0), why="on the saucer"),
            MovedAside("bowl", Pose2(0.25, 0.15, 0.0), why="no reason"),
        ),
    )
    assert not_in_the_way(scene, proposal)[0].startswith("bowl")
    outcome = sanity_check(scene, proposal, concerned=("pear",))
    assert not outcome.ok and "bowl" in outcome.detail
    only_cup = StepProposal(
        clause=proposal.clause, placements=proposal.placements, moved_aside=proposal.moved_aside[:1]
    )
    assert sanity_check(scene, only_cup, concerned=("pear",)).ok


# --- scoring: may_move -------------------------------------------------------------------------


@pytest.mark.parametrize("may_move, outcome", [(["cup"], "satisfied"), ([], "wrong")])
def test_moving_a_bystander_the_task_does_not_allow_is_a_wrong_execution(
    tmp_path, may_move, outcome
):
    scene = saucer_taken()
    result = _plan(scene, "put the pear on the saucer")
    task = _task(tmp_path, scene, may_move)
    assert score_plan(task, result).outcome == outcome


def _task(tmp_path, scene, may_move):
    import yaml

    (tmp_path / "s.yaml").write_text(yaml.safe_dump(scene.to_yaml(), sort_keys=False))
    return task_from_dict(
        {
            "id": "t",
            "scene": "s.yaml",
            "instruction": "put the pear on the saucer",
            "may_move": may_move,
            "expect": [{"all": [["on", "pear", "saucer"]]}],
        },
        path=tmp_path / "t.yaml",
    )


def test_may_move_must_name_objects_of_the_scene(tmp_path):
    from twin.errors import ConfigError

    with pytest.raises(ConfigError, match="may_move"):
        _task(tmp_path, saucer_taken(), ["teapot"])


def test_scene_dict_round_trip_keeps_what_rests_on_what():
    scene = saucer_taken()
    again = scene_from_dict(scene.to_yaml())
    assert again.get("cup").on == "saucer"


def test_making_room_reads_the_verifiers_findings_not_its_words():
    from twin.plan import Finding
    from twin.reasoning.make_room_step import feedback_blockers

    hit = Finding("pen", "collision", "pick", "grasp", "box", "gripper:rg2_left_finger")
    table = Finding("pen", "collision", "pick", "grasp", "table", "gripper:rg2_base_link")
    place = Finding("pen", "collision", "place", "place", "cup", "gripper:rg2_left_finger")
    assert feedback_blockers([(hit, table), (place,)]) == {"pen": {"box"}}
    assert feedback_blockers([]) == {}


def test_no_planner_reads_the_words_of_a_failed_check():
    # Feedback text is for people and LLM prompts; planners count rounds (len) and read
    # ``request.findings``. The LLM planner sends the words to the model as they are.
    import re

    root = Path(__file__).resolve().parents[2] / "twin" / "reasoning"
    for path in sorted(root.rglob("*.py")):
        if path.name in ("llm_planner.py", "prompts.py"):
            continue
        text = path.read_text()
        uses = re.findall(r"[^\n]*request\.feedback[^\n]*", text)
        assert all(re.search(r"len\(request\.feedback", u) for u in uses), (path.name, uses)
