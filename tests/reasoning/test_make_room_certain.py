"""A bystander moves aside only where the SPEC's own geometry needs it (SPEC "Making room").

Where a direct way exists by the SPEC's geometry (a goal free at zero clearance, a grasp
whose finger pads clear every neighbour at zero padding) but the RG2's margins forbid it,
the step is refused naming the bystanders that would have to move (``Refusal.needs_aside``).
Where the need is certain (the goal is taken even at zero clearance, every grasp has a pad
on a neighbour even at zero padding) the bystander is still moved aside.
"""

from pathlib import Path

from tests.support import obj as _obj
from tests.support import offline_plan
from twin.bench.tasks import load_task
from twin.footprints import finger_blockers
from twin.plan import Refusal, StepProposal, StepRequest
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.make_room_step import spec_free_goal
from twin.reasoning.offline import OfflinePlanner
from twin.relations import Relation, holds, is_valid
from twin.scene import Scene, Workspace

ROOT = Path(__file__).resolve().parents[2]


def _scene(*objs):
    return Scene("t", Workspace(0.70, 0.50), tuple(objs)).settled()


def _propose(scene, text):
    clause = parse_instruction(text, scene).clauses[0]
    return OfflinePlanner().propose(StepRequest(scene, clause.text, text, clause))


def knife_by_the_mug(gap):
    """A knife (10 x 2.5 cm) with a tall mug ``gap`` metres beside its long side."""
    return _scene(
        _obj("knife", "box", (0.10, 0.025, 0.015), -0.10, 0.0),
        _obj("mug", "cylinder", (0.085, 0.085, 0.09), -0.10, 0.0125 + gap + 0.0425),
        _obj("bowl", "cylinder", (0.12, 0.12, 0.06), 0.15, 0.10),
    )


# --- boxed in ------------------------------------------------------------------------------


def test_a_pick_free_only_at_zero_padding_is_refused_naming_the_neighbour():
    # 5 mm from the mug: the padded pads touch it either way, the bare pads clear it when
    # the RG2 closes along the knife's length.
    scene = knife_by_the_mug(0.005)
    assert finger_blockers(scene, scene.get("knife")) == ("mug",)
    assert finger_blockers(scene, scene.get("knife"), exact=True) == ()
    got = _propose(scene, "put the knife in front of the bowl")
    assert isinstance(got, Refusal)
    assert got.needs_aside == ("mug",)
    assert "mug" in got.reason and "say so" in got.reason
    result = offline_plan(scene, "put the knife in front of the bowl")
    assert result.status == "refused" and "mug" in result.reason
    assert result.steps == () or all(s.moved_aside == () for s in result.steps)


def test_a_pick_boxed_in_even_at_zero_padding_still_moves_the_neighbour():
    # 3 mm: a bare pad (12 mm thick) cannot go down between them on either axis.
    scene = _scene(
        _obj("pen", "box", (0.14, 0.02, 0.02), 0.05, -0.10),
        _obj("box", "box", (0.06, 0.09, 0.05), 0.05, -0.10 + 0.01 + 0.003 + 0.045),
        _obj("pear", "ellipsoid", (0.07, 0.07, 0.09), -0.20, 0.12),
    )
    assert finger_blockers(scene, scene.get("pen"), exact=True) == ("box",)
    got = _propose(scene, "put the pen to the right of the pear")
    assert isinstance(got, StepProposal), getattr(got, "reason", "")
    assert [a.id for a in got.moved_aside] == ["box"]
    assert "fingers" in got.moved_aside[0].why


# --- goal taken ----------------------------------------------------------------------------


def test_a_goal_free_only_at_zero_clearance_is_refused_naming_the_bystander():
    # lang3-picnic-04: a SPEC-valid spot beside the basket exists, but only inside the
    # RG2's margins near the knife (its clearance, its fingers' room, its tolerance).
    task = load_task(ROOT / "benchmarks/language3/lang3-picnic-04.yaml")
    got = _propose(task.scene, task.instruction)
    assert isinstance(got, Refusal)
    assert got.needs_aside == ("knife",)
    assert "knife" in got.reason and "bottle_1" in got.reason
    # The SPEC-valid spot is real: the relation holds, nothing overlaps.
    rel = Relation("beside", ("bottle_1", "basket"))
    spot = spec_free_goal(
        task.scene,
        "bottle_1",
        {"ideals": [task.scene.get("bottle_1").pose]},
        lambda c: holds(task.scene.replaced(c), rel),
    )
    assert spot is not None and holds(task.scene.replaced(spot), rel)
    assert is_valid(task.scene, task.scene.replaced(spot), concerned=["bottle_1"])


def test_a_goal_taken_even_at_zero_clearance_still_moves_the_bystander():
    # The cup covers the saucer's middle: no pear fits over the saucer's disc beside it.
    scene = _scene(
        _obj("saucer", "cylinder", (0.14, 0.14, 0.015), -0.15, 0.05, support=True),
        _obj("cup", "cylinder", (0.08, 0.08, 0.09), -0.15, 0.05, on="saucer"),
        _obj("pear", "ellipsoid", (0.07, 0.07, 0.09), 0.20, -0.12),
    )
    rel = Relation("on", ("pear", "saucer"))
    search = {"ideals": [scene.get("saucer").pose], "on": "saucer"}
    assert spec_free_goal(scene, "pear", search, lambda c: holds(scene.replaced(c), rel)) is None
    got = _propose(scene, "put the pear on the saucer")
    assert isinstance(got, StepProposal), getattr(got, "reason", "")
    assert [a.id for a in got.moved_aside] == ["cup"]
