"""The offline planner on the SPEC vocabulary, with and without a reference experience.

Every accepted plan is checked here with ``twin.relations`` and SPEC validity on its own,
not only by the pipeline's verifier.
"""

import math
import os
import tempfile
from pathlib import Path

import pytest

from tests.support import obj as _obj
from tests.support import offline_plan
from twin.plan import Finding, ParsedClause, Refusal, StepRequest
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.memory import load_experiences
from twin.reasoning.offline import OfflinePlanner
from twin.relations import check, gap, validity_violations
from twin.scene import Pose2, Scene, Workspace, load_scene
from twin.testing.memory import copy_shipped_experiences

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"
# A copy of the shipped experiences git tracks, inside the session's TWIN_HOME (conftest).
STORE = load_experiences(
    copy_shipped_experiences(Path(tempfile.mkdtemp(dir=os.environ["TWIN_HOME"])))
)
BY_RELATION = {e.relation.name: e for e in STORE if e.source == "human"}


class RelationRetriever:
    """The shipped experience of the clause's relation (retrieval itself is tested apart)."""

    llm_calls = 0

    def __init__(self, scene):
        self.scene = scene

    def retrieve(self, text):
        clause = parse_instruction(text, self.scene).clauses[0]
        return BY_RELATION.get(clause.relations[0].name) if clause.relations else None


def _plan(scene, text, *, reference=True):
    return offline_plan(scene, text, retriever=RelationRetriever(scene) if reference else None)


def _assert_satisfied(scene, result):
    assert result.status == "ok", result.reason
    before = scene
    for step in result.steps:
        for r in step.relations:
            outcome = check(step.state, r)
            assert outcome.ok, outcome.detail
        moved = {m.id for m in step.moves}
        assert validity_violations(before, step.state, concerned=moved) == []
        before = step.state


CASES = [
    ("eggplant_and_plate", "put the eggplant on the right of the plate"),
    ("eggplant_and_plate", "put the eggplant to the left of the plate"),
    ("eggplant_and_plate", "put the eggplant in front of the plate"),
    ("eggplant_and_plate", "put the eggplant behind the plate"),
    ("eggplant_and_plate", "put the eggplant on the plate"),
    ("eggplant_and_plate", "put the eggplant next to the plate"),
    ("eggplant_and_plate", "put the eggplant near the plate"),
    ("eggplant_and_plate", "put the eggplant far away from the plate"),
    ("potatoes_and_plate", "put the potatoes on the plate"),
    ("potatoes_and_plate", "put one potato to the left of the plate and the other to the right"),
    ("potatoes_and_plate", "put the potatoes together"),
    ("potatoes_and_plate", "put potato_1 between potato_2 and the plate"),
    ("kitchen_five", "put the eggplant on the plate, then beside the carrot"),
    ("kitchen_five", "put the carrot and the potato together"),
    ("kitchen_five", "put the eggplant, the carrot and the potato on the plate"),
    ("kitchen_five", "put the eggplant between the carrot and the potato"),
    ("kitchen_five", "put the pineapple behind the plate, then put the carrot in front of it"),
]


@pytest.mark.parametrize("reference", [True, False], ids=["reference", "no-reference"])
@pytest.mark.parametrize("scene_name, text", CASES)
def test_example_scene_tasks_are_satisfied(scene_name, text, reference):
    scene = load_scene(SCENES / f"{scene_name}.yaml")
    _assert_satisfied(scene, _plan(scene, text, reference=reference))


def _office():
    return Scene(
        "office",
        Workspace(),
        (
            _obj("stapler", "box", (0.15, 0.04, 0.05), -0.2, -0.1, 15),
            _obj("mug", "cylinder", (0.09, 0.09, 0.1), 0.1, 0.05),
            _obj("tray", "box", (0.2, 0.15, 0.02), 0.2, -0.15, support=True),
            _obj("mouse", "ellipsoid", (0.1, 0.06, 0.04), -0.25, 0.15),
        ),
    )


@pytest.mark.parametrize(
    "text",
    [
        "put the stapler behind the mug",
        "put the stapler on the tray",
        "put the mouse to the right of the mug",
        "put the mouse far from the mug",
        "put the mouse between the stapler and the tray",
        "put the stapler and the mouse together",
    ],
)
def test_objects_that_no_experience_has(text):
    scene = _office()
    result = _plan(scene, text)
    _assert_satisfied(scene, result)


def test_reference_gap_is_copied():
    # The banana experience leaves ~5 cm between footprints; the canonical gap is 4 cm.
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    plate = scene.get("plate")
    scene = scene.replaced(plate.moved(Pose2(-0.05, 0.1, 0.0)))  # room on its right
    exp = BY_RELATION["right_of"]
    want = gap(exp.object("banana"), exp.object("plate"))
    result = _plan(scene, "put the eggplant on the right of the plate")
    step = result.steps[0]
    assert step.reference == exp.id
    assert gap(step.state.get("eggplant"), step.state.get("plate")) == pytest.approx(
        want, abs=0.003
    )


def test_crowded_spot_is_searched_around():
    # Something sits where the canonical right-of pose would be: the planner finds another.
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    blocker = _obj("box", "box", (0.08, 0.08, 0.08), 0.25, 0.02)
    scene = Scene(scene.name, scene.workspace, (*scene.objects, blocker))
    _assert_satisfied(scene, _plan(scene, "put the eggplant to the right of the plate"))


def test_feedback_makes_a_new_proposal():
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    clause = parse_instruction("put the eggplant near the plate", scene).clauses[0]
    planner = OfflinePlanner()
    first = planner.propose(StepRequest(scene, clause.text, clause.text, clause))
    second = planner.propose(
        StepRequest(scene, clause.text, clause.text, clause, feedback=("reachability failed",))
    )
    p, q = first.placements[0].pose, second.placements[0].pose
    assert math.hypot(p.x - q.x, p.y - q.y) >= 0.03


def test_refusals_say_why():
    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    result = _plan(scene, "put the eggplant on the moon")
    assert result.status == "refused" and "no moon" in result.reason
    planner = OfflinePlanner()
    bad = ParsedClause("do a dance", error="I did not understand 'do a dance'")
    assert isinstance(planner.propose(StepRequest(scene, "x", "x", bad)), Refusal)
    # Nothing fits: a plate that fills the table leaves no spot far from it.
    big = Scene(
        "full",
        Workspace(0.5, 0.4),
        (
            _obj("plate", "cylinder", (0.3, 0.3, 0.02), 0.0, 0.0, support=True),
            _obj("egg", "ellipsoid", (0.06, 0.05, 0.05), 0.2, 0.0),
        ),
    )
    result = _plan(big, "put the egg far from the plate")
    assert result.status == "refused" and "no free place" in result.reason


def test_finger_feedback_turns_the_object_and_widens_clearance():
    scene = _office()
    clause = parse_instruction("put the stapler in front of the mug", scene).clauses[0]
    planner = OfflinePlanner()
    first = planner.propose(StepRequest(scene, clause.text, clause.text, clause))
    hit = Finding(
        object_id="stapler",
        reason="collision",
        phase="place",
        keyframe="place",
        obstacle="plate",
        robot_part="gripper:rg2_left_finger",
    )
    # The planner reads the finding, not the words: a message without "finger" turns it...
    turned = planner.propose(
        StepRequest(
            scene, clause.text, clause.text, clause,
            feedback=("reachability check failed: something went wrong",), findings=((hit,),),
        )
    )  # fmt: skip
    a, b = first.placements[0].pose, turned.placements[0].pose
    assert abs(math.sin(b.yaw - a.yaw)) > 0.5  # turned by about a quarter
    # ...and other words with the same finding give the same proposal.
    reworded = planner.propose(
        StepRequest(
            scene, clause.text, clause.text, clause,
            feedback=("the RG2's fingers would hit plate",), findings=((hit,),),
        )
    )  # fmt: skip
    assert reworded.placements == turned.placements
    after = scene.replaced(scene.get("stapler").moved(b))
    assert gap(after.get("stapler"), after.get("mug")) >= 0.025
    assert check(after, clause.relations[0]).ok
