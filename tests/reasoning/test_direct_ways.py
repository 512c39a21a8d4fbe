"""Direct ways before a bystander moves aside (SPEC "Making room"): a spot on the tray the
reference stands on, the reference moving (alone or with the object), grasps slid along a
long object, and a container whose contents would only need to move for the twin's margins
(refused). Small scenes, planned offline with the relation verifier (no Drake); the blind
tasks that moved a bystander for no need are checked the same way at the end."""

import math
from pathlib import Path

import pytest

from tests.support import obj, offline_plan
from twin.bench.scoring import score_plan
from twin.bench.tasks import load_task
from twin.footprints import finger_blockers, grasp_offsets
from twin.plan import Move, ParsedClause, StepProposal
from twin.relations import Relation, direction_deg, holds
from twin.scene import Pose2, Scene, Workspace
from twin.verification.relations import concerned_ids

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"


def _scene(*objs, size=(0.70, 0.50)):
    return Scene("t", Workspace(*size), tuple(objs)).settled()


def _aside(result):
    return [a.id for s in result.steps for a in s.moved_aside]


def _moved(result):
    return [m.id for s in result.steps for m in s.moves]


# --- grasps slid along a long object ----------------------------------------------------------


def tongs_by_a_mug():
    # Tongs 20 cm long lying along y; a tall mug 2 cm from their side, level with their
    # middle: a centred grasp's pad would stand in the mug, one slid 8 cm along does not.
    return _scene(
        obj("tray", "box", (0.30, 0.20, 0.02), -0.15, 0.12, support=True),
        obj("tongs", "box", (0.20, 0.04, 0.03), 0.10, -0.10, 90),
        obj("mug", "cylinder", (0.085, 0.085, 0.095), 0.1825, -0.10, support=True),
    )


def test_the_motion_layers_grasp_offsets_are_mirrored():
    from twin.motion import grasp

    tongs = tongs_by_a_mug().get("tongs")
    offsets = sorted(abs(g.offset_m) for g in grasp.grasp_candidates(tongs) if g.axis == "y")
    assert sorted(abs(d) for d in grasp_offsets(tongs.length) for _ in (0, 1)) == pytest.approx(
        offsets
    )


def test_a_long_object_is_not_boxed_in_where_a_slid_grasp_is_free():
    scene = tongs_by_a_mug()
    assert finger_blockers(scene, scene.get("tongs")) == ()
    result = offline_plan(scene, "put the tongs on the tray")
    assert result.status == "ok", result.reason
    assert _aside(result) == []


def test_a_short_object_with_no_slid_grasp_is_still_boxed_in():
    scene = _scene(
        obj("block", "box", (0.05, 0.04, 0.04), 0.10, -0.10),
        obj("mug", "cylinder", (0.085, 0.085, 0.095), 0.10, -0.0375, support=True),
        obj("mug2", "cylinder", (0.085, 0.085, 0.095), 0.1675, -0.10, support=True),
    )
    assert set(finger_blockers(scene, scene.get("block"))) & {"mug", "mug2"}


# --- a spot on the tray the reference stands on -------------------------------------------------


def tea_tray():
    # The tray fills the table but for 4 cm strips: no cup fits on the table beside the
    # sugar bowl, there is room on the tray.
    return _scene(
        obj("tray", "box", (0.52, 0.42, 0.02), 0.0, 0.0, support=True),
        obj("sugar_bowl", "cylinder", (0.09, 0.09, 0.07), 0.15, 0.10, on="tray", support=True),
        obj("cup", "cylinder", (0.08, 0.08, 0.07), -0.18, -0.14, on="tray"),
        obj("spoon", "box", (0.13, 0.025, 0.015), 0.0, -0.10, on="tray"),
        size=(0.60, 0.50),
    )


def test_beside_a_reference_on_a_tray_goes_on_the_tray():
    scene = tea_tray()
    result = offline_plan(scene, "put the cup beside the sugar bowl")
    assert result.status == "ok", result.reason
    assert _aside(result) == []
    after = result.steps[-1].state
    assert after.get("cup").on == "tray"
    assert holds(after, Relation("beside", ("cup", "sugar_bowl")))


# --- the reference moving -----------------------------------------------------------------------

WHITE, BLACK = (0.96, 0.96, 0.96), (0.08, 0.08, 0.08)
ARRANGE = "arrange the mugs so the white one is on the left of the black one"


def _mug(oid, x, y, colour):
    return obj(oid, "cylinder", (0.085, 0.085, 0.095), x, y, label="mug", color=colour)


def test_the_reader_names_the_other_mug_as_a_reference_that_may_move():
    from twin.reasoning.instruction import parse_instruction

    scene = _scene(_mug("mug_1", -0.2, 0.0, WHITE), _mug("mug_2", 0.2, 0.0, BLACK))
    clause = parse_instruction(ARRANGE, scene).clauses[0]
    assert clause.moved == ("mug_1",)
    assert clause.movable_references == ("mug_2",)
    plain = parse_instruction("put the white mug to the left of the black mug", scene)
    assert plain.clauses[0].movable_references == ()


def test_where_nothing_is_free_left_of_the_black_mug_it_moves_right_of_the_white_one():
    # The black mug stands against the left edge: nothing fits left of it; the white stays.
    scene = _scene(
        _mug("mug_2", -0.3075, 0.0, BLACK),
        _mug("mug_1", 0.05, 0.0, WHITE),
        obj("box", "box", (0.06, 0.06, 0.06), -0.10, 0.15),
    )
    result = offline_plan(scene, ARRANGE)
    assert result.status == "ok", result.reason
    assert _moved(result) == ["mug_2"]
    assert _aside(result) == []
    assert holds(result.steps[-1].state, Relation("left_of", ("mug_1", "mug_2")))


def test_where_neither_alone_fits_both_move_and_no_bystander():
    # The black mug against the left edge, the white one against the right: the black one
    # moves first, then the white one goes left of it; the box in the middle stays.
    scene = _scene(
        _mug("mug_2", -0.3075, 0.0, BLACK),
        _mug("mug_1", 0.3075, 0.0, WHITE),
        obj("box", "box", (0.06, 0.06, 0.06), 0.0, 0.15),
    )
    result = offline_plan(scene, ARRANGE)
    assert result.status == "ok", result.reason
    assert _moved(result) == ["mug_2", "mug_1"]
    assert _aside(result) == []
    assert holds(result.steps[-1].state, Relation("left_of", ("mug_1", "mug_2")))
    assert result.steps[-1].state.get("box").pose == scene.get("box").pose


def test_a_reference_the_user_only_points_at_never_moves():
    # "put the pear to the right of the milk carton" with the carton against the right edge:
    # the carton is a landmark, not something to move (clutter-breakfast-refuse).
    scene = _scene(
        obj("milk", "box", (0.07, 0.07, 0.20), 0.31, -0.05, label="milk carton"),
        obj("pear", "ellipsoid", (0.07, 0.07, 0.09), 0.0, 0.0),
    )
    result = offline_plan(scene, "put the pear to the right of the milk carton")
    assert result.status == "refused"


def test_a_reference_that_carries_something_never_moves_for_it():
    scene = _scene(
        _mug("mug_2", -0.3075, 0.0, BLACK),
        obj("spoon", "box", (0.10, 0.01, 0.01), -0.3075, 0.0, on="mug_2"),
        _mug("mug_1", 0.05, 0.0, WHITE),
    )
    result = offline_plan(scene, ARRANGE)
    assert result.status == "refused"
    assert "mug_2" not in _moved(result)


def test_the_sanity_check_lets_only_a_reference_the_words_name_as_moved_move():
    scene = _scene(obj("cup", "box", x=0.1), obj("bowl", "box", x=-0.1), obj("box", "box", y=0.1))
    rel = (Relation("left_of", ("cup", "bowl")),)
    proposal = StepProposal(
        "c", (Move("bowl", Pose2(0.2, -0.1, 0.0)), Move("box", Pose2(0.2, 0.1, 0.0))), rel
    )
    both = ParsedClause("c", rel, ("cup",), movable_references=("bowl",))
    assert concerned_ids(both, proposal, scene) == ("cup", "bowl")
    landmark = ParsedClause("c", rel, ("cup",))
    assert concerned_ids(landmark, proposal, scene) == ("cup",)


# --- contents that would fit touching: refuse, never take the bystander out -------------------


def pen_tray(*pens):
    return _scene(
        obj(
            "pen_tray",
            "box",
            (0.24, 0.09, 0.03),
            -0.15,
            0.0,
            label="pen tray",
            support=True,
            container=True,
        ),
        obj("highlighter", "box", (0.12, 0.02, 0.02), -0.15, 0.0, on="pen_tray"),
        *[
            obj(p, "box", (0.14, 0.012, 0.015), 0.15, -0.15 + 0.06 * i, label="pen")
            for i, p in enumerate(pens)
        ],
    )


def test_pens_that_fit_beside_the_highlighter_only_touching_are_refused():
    # 3 pens of 12 mm and the 20 mm highlighter in 80 mm: they fit touching, never at the
    # twin's 6 mm; taking the highlighter out is not what was asked.
    scene = pen_tray("pen_1", "pen_2", "pen_3")
    result = offline_plan(scene, "put the pens in the pen tray")
    assert result.status == "refused"
    assert "highlighter" in result.reason and "touching" in result.reason


def test_one_pen_still_goes_in_beside_the_highlighter():
    scene = pen_tray("pen_1")
    result = offline_plan(scene, "put the pen in the pen tray")
    assert result.status == "ok", result.reason
    assert _aside(result) == []


def test_fruit_that_cannot_fit_even_touching_still_takes_the_orange_out():
    scene = _scene(
        obj("bowl", "cylinder", (0.15, 0.15, 0.07), -0.15, 0.0, support=True, container=True),
        obj("orange", "ellipsoid", (0.075, 0.075, 0.075), -0.15, 0.0, on="bowl"),
        obj("apple", "ellipsoid", (0.08, 0.08, 0.08), 0.15, 0.0),
    )
    result = offline_plan(scene, "put the apple in the bowl")
    assert result.status == "ok", result.reason
    assert _aside(result) == ["orange"]


# --- issue 23: the straight axis where it is free ----------------------------------------------


def test_left_of_takes_the_straight_spot_beyond_a_block_not_one_off_the_axis():
    # A block stands where the canonical gap puts the cup; straight left beyond it is free.
    scene = _scene(
        obj("plate", "cylinder", (0.20, 0.20, 0.02), 0.0, 0.0, support=True),
        obj("block", "box", (0.04, 0.04, 0.05), -0.18, 0.0),
        obj("cup", "cylinder", (0.08, 0.08, 0.09), 0.0, 0.20),
        size=(0.80, 0.55),
    )
    result = offline_plan(scene, "put the cup to the left of the plate")
    assert result.status == "ok", result.reason
    assert _aside(result) == []
    cup, plate = result.steps[-1].state.get("cup"), scene.get("plate")
    assert abs(abs(direction_deg(cup, plate)) - 180.0) < 10.0


# --- the blind tasks that moved a bystander for no need ----------------------------------------


@pytest.mark.parametrize(
    ("task_file", "outcome"),
    [
        ("language/blind/office-16.yaml", "satisfied"),
        ("language/blind2/tea-04.yaml", "satisfied"),
        ("physical2/p2-cafe-tongs-on-tray.yaml", "satisfied"),
        ("language/blind/office-02.yaml", "refused"),
    ],
)
def test_blind_tasks_move_no_bystander(task_file, outcome):
    task = load_task(BENCH / task_file)
    result = offline_plan(task.scene, task.instruction)
    assert _aside(result) == []
    assert score_plan(task, result).outcome == outcome, result.reason


def test_off_axis_cost_is_zero_on_the_axis():
    from twin.reasoning.offline import OFF_AXIS_COST, _off_axis_cost

    ref = obj("plate", "cylinder", (0.2, 0.2, 0.02))
    import numpy as np

    cost = _off_axis_cost(ref, math.pi, None)
    got = cost(np.array([-0.2, -0.2, 0.0]), np.array([0.0, 0.2, 0.2]))
    assert got == pytest.approx([0.0, OFF_AXIS_COST, 2 * OFF_AXIS_COST])
