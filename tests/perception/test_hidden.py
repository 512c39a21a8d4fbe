"""A tower seen from above: the blocks under the top one are hidden, not gone.

Rendered from the overview camera and observed with the twin's scene as the prior (what
`twin run --sim` and every closed-loop look do), and with no prior.
"""

import math

import numpy as np
import pytest

from twin.cell import load_cell_config
from twin.execution.base import Capture, ExecutionResult
from twin.execution.closed_loop import LoopSetup, run_closed_loop
from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
from twin.perception.observe import observe_images
from twin.perception.render import render_scene
from twin.plan import Move
from twin.relations import Relation
from twin.result import PlanResult, StepResult
from twin.scene import ObjectState, Pose2, Scene, Workspace, load_scene

TOWER = "benchmarks/stacking/scenes/tower_of_three.yaml"


@pytest.fixture(scope="module")
def view():
    intr = intrinsics_from_cell(load_cell_config())
    return intr, overview_camera_pose(intr)


def _observe(truth, view, *, prior):
    intr, X_TC = view
    images = render_scene(truth, intrinsics=intr, X_TC=X_TC)
    return observe_images(images.rgb, images.depth, intr, X_TC, prior=prior)


def _block(oid, x, y, *, side=0.05, on=None):
    return ObjectState(oid, "block", "box", (side, side, side), Pose2(x, y, 0.0), on=on)


def test_a_tower_seen_with_the_prior_keeps_every_block_on_its_chain(view):
    tower = load_scene(TOWER)
    obs = _observe(tower, view, prior=tower)
    assert obs.missing == ()
    for oid, on in (
        ("red_block", None),
        ("green_block", "red_block"),
        ("blue_block", "green_block"),
    ):
        got, want = obs.scene.get(oid), tower.get(oid)
        assert got.on == on
        assert got.z == pytest.approx(want.z, abs=0.005)
        assert got.size[2] == pytest.approx(want.size[2], abs=0.005)
    hidden = {o.id: o.hidden_under for o in obs.objects if o.hidden_under}
    assert hidden == {"red_block": "blue_block", "green_block": "blue_block"}
    assert any("green_block occluded under blue_block" in w for w in obs.warnings)
    assert not any("not seen" in w for w in obs.warnings)


def test_blocks_truly_taken_from_under_the_top_one_are_still_missing(view):
    tower = load_scene(TOWER)
    blue = tower.get("blue_block")
    # Only the top block is left, on the table where the tower stood.
    truth = Scene("rest", tower.workspace, (blue.moved(blue.pose), tower.get("tray")))
    obs = _observe(truth, view, prior=tower)
    assert set(obs.missing) == {"red_block", "green_block"}
    assert obs.scene.get("blue_block").on is None
    assert obs.scene.get("blue_block").z == pytest.approx(0.0, abs=1e-6)
    assert not any(o.hidden_under for o in obs.objects)


def test_without_a_prior_a_tall_stack_is_reported_not_inferred(view):
    tower = load_scene(TOWER)
    obs = _observe(tower, view, prior=None)
    tall = [o for o in obs.scene.objects if o.size[2] > 0.1]
    assert len(tall) == 1 and tall[0].on is None
    assert any("may be a stack" in w and tall[0].id in w for w in obs.warnings)


class _RenderedCell:
    """Carries each move out exactly and captures the true table from the overview camera."""

    def __init__(self, truth, view):
        self.truth, self.view, self.executed = truth, view, []

    def q(self):
        return np.zeros(6)

    def execute(self, motion_plan, *, scene, replanned=False):
        (move,) = motion_plan.moves
        self.truth = self.truth.replaced(self.truth.get(move.id).moved(move.pose, on=move.on))
        self.executed.append(move.id)
        return ExecutionResult(self.truth, True, 0.02, 0.1, 1.0, 0.1)

    def capture(self):
        intr, X_TC = self.view
        images = render_scene(self.truth, intrinsics=intr, X_TC=X_TC)
        return Capture(images.rgb, images.depth, intr, X_TC)


class _Motion:
    def __init__(self, moves, start_q):
        self.moves, self.start_q = moves, start_q


@pytest.mark.parametrize("sides", [(0.05, 0.05, 0.05), (0.05, 0.045, 0.04)])
def test_the_closed_loop_building_a_tower_does_not_see_its_blocks_vanish(view, sides):
    # Each block placed hides the one under it completely (the same footprint) or but
    # for a rim of 2.5 mm.
    a, b, c = sides
    scene = Scene(
        "tower_blocks",
        Workspace(),
        (
            _block("a", 0.0, -0.05, side=a),
            _block("b", 0.12, 0.0, side=b),
            _block("c", -0.12, 0.05, side=c),
        ),
    )
    state, steps = scene, []
    for oid, on in (("b", "a"), ("c", "b")):
        move = Move(oid, Pose2(0.0, -0.05, 0.0), on)
        state = state.replaced(state.get(oid).moved(move.pose, on=on))
        steps.append(
            StepResult(f"put {oid} on {on}", (move,), state, relations=(Relation("on", (oid, on)),))
        )
    plan = PlanResult("build a tower", "ok", None, steps=tuple(steps), initial=scene)
    cell = _RenderedCell(scene, view)
    setup = LoopSetup(
        camera=cell,
        replan=lambda seen: pytest.fail("nothing is off: no re-plan"),
        plan_motion=lambda s, p, *, start_q: _Motion(p.steps[0].moves, start_q),
    )
    out = run_closed_loop(plan, arm=cell, setup=setup)
    assert out.status == "done", out.reason
    assert out.satisfied and cell.executed == ["b", "c"]
    assert [d for look in out.looks for d in look.deviations] == []
    assert out.observed.get("a").z == 0.0
    assert out.observed.get("c").on == "b"
    assert out.observed.get("c").z == pytest.approx(a + b, abs=0.005)
    assert math.isclose(out.observed.get("b").z, a, abs_tol=0.005)
    assert out.observed.get("a").size[2] == pytest.approx(a, abs=0.005)


@pytest.mark.parametrize("height", [2, 3, 4])
def test_a_tower_of_near_equal_blocks_seen_by_the_wrist_camera_keeps_every_name_and_rest(height):
    # Four cubes of 60, 50, 45 and 40 mm at 45 deg, built up one by one as the closed loop
    # sees them from the look pose: each lower block shows only a slanted side or a
    # 2-5 mm rim, which the labeller alone names after the wrong block of the tower.
    from twin.perception.observe import observe_scene

    scene = load_scene("benchmarks/stacking/scenes/four_blocks_tray.yaml")
    order = ["big_cube", "purple_cube", "white_cube", "black_cube"][:height]
    at = Pose2(-0.221, -0.100, math.radians(45))
    for below, top in zip(order, order[1:], strict=False):
        scene = scene.replaced(scene.get(top).moved(at, on=below))
    seen = observe_scene(scene).scene
    for below, top in zip(order, order[1:], strict=False):
        obj = seen.get(top)
        assert obj.on == below, (top, obj.on)
        assert obj.z == pytest.approx(scene.get(top).z, abs=0.005), top


def _recorded_look(k):
    # A closed-loop look recorded from `twin run --sim` building a tower of four blocks
    # (60, 55, 45, 40 mm) on benchmarks/stacking/scenes/toy_corner.yaml: the wrist D435's
    # capture after the k-th pick-and-place (depth in 0.1 mm steps) and the expected scene.
    return _recording(f"tower4_look{k}")


def _recording(name):
    data = np.load(f"tests/data/{name}.npz")
    capture = Capture(
        data["rgb"],
        data["depth_01mm"].astype(np.float32) / 10000.0,
        intrinsics_from_cell(load_cell_config()),
        data["X_TC"],
        data["ignore"],
    )
    return capture, load_scene(f"tests/data/{name}_expected.yaml")


def test_recorded_looks_at_a_four_block_tower_keep_every_block_where_it_stands():
    # After the third block the second shows only a slanted side (it was measured from
    # that sliver, 17 mm off); after the fourth the first shows no pixel of its own (it was
    # reported gone and the run stopped).
    from twin.execution.closed_loop import LoopConfig, compare
    from twin.execution.look_labeller import observe_look

    for k, tower in ((3, 3), (4, 4)):
        capture, expected = _recorded_look(k)
        seen = observe_look(capture, expected).scene
        order = ["yellow_block", "orange_block", "purple_block", "white_block"][:tower]
        assert all(seen.has(o) for o in order), k
        for below, top in zip(order, order[1:], strict=False):
            assert seen.get(top).on == below, (k, top, seen.get(top).on)
            assert seen.get(top).z == pytest.approx(expected.get(top).z, abs=0.005), (k, top)
        assert compare(expected, seen, LoopConfig()) == [], k


def test_a_block_on_a_thin_coaster_shows_its_wall_band_as_part_of_itself():
    # Recorded after "put the yellow block on the coaster" (toy_corner): the 60 mm block on
    # the 8 mm coaster, seen at the camera's slant; the lower band of its wall was cut off
    # at the coaster and reported as a new object, which stopped the run.
    from twin.execution.closed_loop import LoopConfig, compare
    from twin.execution.look_labeller import observe_look

    capture, expected = _recording("coaster_look")
    obs = observe_look(capture, expected)
    assert [o.id for o in obs.scene.objects if not expected.has(o.id)] == []
    assert obs.scene.get("yellow_block").on == "coaster"
    assert compare(expected, obs.scene, LoopConfig()) == []
