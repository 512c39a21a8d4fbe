"""A bystander is moved aside for the goal of one of several objects of a clause only where
the bystanders take that goal, not where the clause's other objects, placed first, do
(SPEC "Making room": a move aside comes only after every direct way has failed)."""

from pathlib import Path

from tests.support import obj as _obj
from twin.plan import StepProposal, StepRequest
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.offline import OfflinePlanner
from twin.relations import holds, is_valid
from twin.scene import Scene, Workspace, load_scene

ROOT = Path(__file__).resolve().parents[2]


def _propose(scene, text):
    clause = parse_instruction(text, scene).clauses[0]
    return OfflinePlanner().propose(StepRequest(scene, clause.text, text, clause))


def test_the_whisk_on_the_board_moves_no_egg_where_the_spatula_could_go_elsewhere():
    # lang4-baking-10: the spatula, placed first, lay in the board's one band wide enough
    # for the whisk; egg_3 was moved aside though the board holds both with it where it is.
    scene = load_scene(ROOT / "benchmarks/language4/scenes/baker_counter.yaml")
    for text in (
        "put the spatula and the whisk on the board",
        "put the whisk and the spatula on the board",
    ):
        got = _propose(scene, text)
        assert not (isinstance(got, StepProposal) and got.moved_aside), text
        if isinstance(got, StepProposal):
            after = scene.replaced(
                *(scene.get(m.id).moved(m.pose, on=m.on) for m in got.placements)
            ).settled()
            assert all(holds(after, r) for r in got.relations)
            assert is_valid(scene, after, concerned=("spatula", "whisk"))


def test_a_goal_the_bystanders_take_still_moves_them_in_a_clause_of_two():
    # The saucer is taken by the cup on it; the pear goes there, the plum beside the bowl.
    scene = Scene(
        "t",
        Workspace(0.70, 0.50),
        (
            _obj("saucer", "cylinder", (0.12, 0.12, 0.01), -0.15, 0.05, support=True),
            _obj("cup", "cylinder", (0.10, 0.10, 0.08), -0.15, 0.05, on="saucer"),
            _obj("pear", "ellipsoid", (0.08, 0.08, 0.09), 0.20, -0.10),
            _obj("plum", "ellipsoid", (0.05, 0.05, 0.05), 0.05, -0.15),
            _obj("bowl", "cylinder", (0.12, 0.12, 0.06), 0.20, 0.12),
        ),
    ).settled()
    got = _propose(scene, "put the plum beside the bowl and the pear on the saucer")
    assert isinstance(got, StepProposal), getattr(got, "reason", "")
    assert [a.id for a in got.moved_aside] == ["cup"]


def test_the_support_an_object_rests_in_is_never_named_a_bystander_to_move():
    # lang4-sewing-11: the wool lies in the tin, the fingers hit the tin's wall; moving the
    # tin aside (which carries the wool) was offered as the way to make room.
    from twin.pipeline import plan_instruction
    from twin.verification import make_verifier

    scene = load_scene(ROOT / "benchmarks/language4/scenes/sewing_table.yaml")
    result = plan_instruction(
        scene,
        "put the wool from the tin onto the blue fabric",
        planner=OfflinePlanner(),
        parse=parse_instruction,
        verifier=make_verifier("twin"),
    )
    assert result.status == "refused"
    assert "moving button_tin aside" not in result.reason
    assert "button_tin" in result.reason
