"""A cup on a thin saucer, seen by the wrist camera at the look pose (what `twin run` sees).

Region growing climbs a cylinder's wall from its foot on the saucer: the saucer took a band
of the cup's wall (read 0.052 m tall, the cup 0.053 m), and a narrow shaker's wall came
apart as an object of its own. The wall is the upper object's; the support is cut at its
own top.
"""

import json
import math
from dataclasses import replace

import numpy as np

from twin.cell import load_cell_config
from twin.perception.observe import observe_images, observe_scene
from twin.perception.render import render_station, robot_mask
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.station import build_station

SAUCER = ObjectState(
    "saucer",
    "saucer",
    "cylinder",
    (0.14, 0.14, 0.015),
    Pose2(-0.25, 0.15, 0.0),
    True,
    None,
    (0.9, 0.9, 0.95),
)
CUP = ObjectState(
    "cup",
    "cup",
    "cylinder",
    (0.08, 0.08, 0.09),
    Pose2(-0.25, 0.15, 0.0),
    False,
    "saucer",
    (0.8, 0.3, 0.2),
    z=0.015,
)
SALT = ObjectState(
    "salt",
    "salt shaker",
    "cylinder",
    (0.05, 0.05, 0.09),
    Pose2(0.02, -0.11, math.pi / 2),
    False,
    None,
    (0.95, 0.95, 0.95),
)
CUP_ON_SAUCER = Scene("cup on saucer", Workspace(), (SAUCER, CUP, SALT))


def _check_heights(seen: Scene, truth: Scene) -> None:
    for t in truth.objects:
        o = seen.get(t.id)
        assert abs(o.size[2] - t.size[2]) <= 0.010, (t.id, o.size)
        assert abs(o.z - t.z) <= 0.005, (t.id, o.z)
        assert o.on == t.on, (t.id, o.on)
        assert math.hypot(o.pose.x - t.pose.x, o.pose.y - t.pose.y) < 0.006, t.id


def _capture(scene: Scene):
    # The wrist D435 at the look pose, as observe_scene renders it, and the arm's pixels.
    cell = load_cell_config()
    station = build_station(scene, cell=cell, camera=True)
    context = station.create_default_context()
    station.set_arm_q(context, np.asarray(cell.look_q, float))
    images = render_station(station, context)
    return images, robot_mask(station, images)


def _observe(scene: Scene, *, prior: Scene | None):
    images, ignore = _capture(scene)
    return observe_images(
        images.rgb,
        images.depth,
        images.intrinsics,
        images.X_TC,
        prior=prior,
        workspace=scene.workspace,
        ignore=ignore,
    )


def _nearest(seen: Scene, t: ObjectState) -> ObjectState:
    return min(seen.objects, key=lambda o: math.hypot(o.pose.x - t.pose.x, o.pose.y - t.pose.y))


def test_cup_on_saucer_with_the_scene_as_prior():
    obs = observe_scene(CUP_ON_SAUCER)
    assert not obs.missing
    assert sorted(obs.scene.ids) == sorted(CUP_ON_SAUCER.ids)  # no band of wall as object_1
    _check_heights(obs.scene, CUP_ON_SAUCER)


def test_cup_on_saucer_without_a_prior():
    seen = _observe(CUP_ON_SAUCER, prior=None).scene
    assert len(seen.objects) == 3, [(o.id, o.size) for o in seen.objects]
    # The cup and the saucer share a centre: tell them apart by their width.
    on_spot = sorted(
        (o for o in seen.objects if math.hypot(o.pose.x + 0.25, o.pose.y - 0.15) < 0.01),
        key=lambda o: o.size[0],
    )
    assert len(on_spot) == 2, [(o.id, o.pose) for o in seen.objects]
    cup, saucer = on_spot
    salt = _nearest(seen, SALT)
    assert abs(saucer.size[2] - 0.015) <= 0.010, saucer.size
    assert abs(cup.size[2] - 0.09) <= 0.010, cup.size
    assert cup.on == saucer.id and abs(cup.z - 0.015) <= 0.005, (cup.on, cup.z)
    assert saucer.on is None and salt.on is None
    assert abs(salt.size[2] - 0.09) <= 0.010, salt.size


def test_narrow_shaker_on_the_saucer_is_one_object():
    # Salt on the saucer, the cup moved aside: the shaker's wall is not a second object.
    salt = replace(SALT, pose=Pose2(-0.2497, 0.1504, math.pi / 2), on="saucer", z=0.015)
    cup = replace(CUP, pose=Pose2(-0.29, 0.02, 0.0), on=None, z=0.0)
    scene = Scene("salt on saucer", Workspace(), (SAUCER, cup, salt))
    obs = observe_scene(scene)
    assert not obs.missing
    assert sorted(obs.scene.ids) == sorted(scene.ids)
    _check_heights(obs.scene, scene)


def test_cup_moved_off_the_saucer_is_seen_on_the_table():
    # After a pick-and-place the twin expects the cup beside the saucer (the plan's state)
    # and looks: the cup is there, on the table, and nothing vanished or appeared (a band
    # of the cup's wall left on the saucer used to be object_1, then "vanished").
    moved = replace(CUP, pose=Pose2(-0.29, 0.02, 0.0), on=None, z=0.0)
    table = Scene("cup moved off", Workspace(), (SAUCER, moved, SALT))
    before = _observe(CUP_ON_SAUCER, prior=CUP_ON_SAUCER).scene
    expected = Scene(
        before.name,
        before.workspace,
        tuple(
            replace(o, pose=moved.pose, on=None, z=0.0) if o.id == "cup" else o
            for o in before.objects
        ),
    )
    obs = _observe(table, prior=expected)
    assert not obs.missing, obs.missing
    assert sorted(obs.scene.ids) == sorted(table.ids), obs.scene.ids
    _check_heights(obs.scene, table)
    assert obs.scene.get("cup").on is None


SMALL = """name: small
workspace: {size: [0.70, 0.50]}
objects:
  - {id: saucer, label: saucer, shape: cylinder, size: [0.14, 0.14, 0.015], pose: [-0.25, 0.15, 0],
     support: true}
  - {id: cup, label: cup, shape: cylinder, size: [0.08, 0.08, 0.09], pose: [-0.25, 0.15, 0],
     on: saucer}
  - {id: plate, label: plate, shape: cylinder, size: [0.22, 0.22, 0.02], pose: [0.18, 0.13, 0],
     support: true}
"""


def test_simulated_run_takes_the_cup_off_the_saucer_where_planned(tmp_path, capsys):
    # The perceived cup was 0.053 m tall on a 0.052 m saucer: the simulated grasp threw it
    # and the closed loop stopped with "cup vanished".
    from twin.cli import main

    path = tmp_path / "small.yaml"
    path.write_text(SMALL)
    rc = main(
        ["run", "--sim", "--scene", str(path), "--instruction", "take the cup off the saucer"]
        + ["--json"]
    )
    out = json.loads(capsys.readouterr().out)
    assert rc == 0, out
    executed = out["executed"]
    assert executed["completed"] and executed["loop"] == "done", executed["reason"]
    cup = next(d for d in executed["difference"] if d["id"] == "cup")
    assert not cup["vanished"] and cup["distance_m"] < 0.005, cup


def test_a_known_object_measured_far_off_its_size_is_reported():
    # The twin (the scene file) has the cup 5 cm tall; the table has it 9 cm tall.
    short = Scene(
        "short cup",
        Workspace(),
        tuple(
            replace(o, size=(0.08, 0.08, 0.05)) if o.id == "cup" else o
            for o in CUP_ON_SAUCER.objects
        ),
    )
    obs = _observe(CUP_ON_SAUCER, prior=short)
    said = [w for w in obs.warnings if w.startswith("cup measures")]
    assert len(said) == 1 and "the twin has 0.080 x 0.080 x 0.050 m" in said[0], obs.warnings
    assert not [w for w in obs.warnings if w.startswith(("saucer measures", "salt measures"))]
    assert abs(obs.scene.get("cup").size[2] - 0.09) <= 0.010


def test_an_open_loop_run_on_a_misperceived_height_says_the_grasp_slipped(
    tmp_path, capsys, monkeypatch
):
    # Perception without giving walls back (the old split) reads the saucer 5 cm tall and
    # plans the cup on it, 37 mm above where it stands; nobody looks (--no-look). The
    # friction grasp takes the cup that much lower in the fingers, and as it is set down the
    # table pushes it up the pads: the plant reports the slip and leaves the cup where
    # planned (within tolerance: not off the plan), and a run whose grasp slipped is not
    # remembered. (A run that does end off the plan: tests/execution/test_sim_disturbances.py.)
    import twin.perception.observe as observe
    from twin.cli import main

    monkeypatch.setattr(observe, "return_walls", lambda segments, **_: list(segments))
    path = tmp_path / "small.yaml"
    path.write_text(SMALL)
    main(
        ["run", "--sim", "--scene", str(path), "--instruction", "take the cup off the saucer"]
        + ["--json", "--no-look"]
    )
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    planned_saucer = next(s for s in out["steps"][-1]["state"] if s["id"] == "saucer")
    assert planned_saucer["size"][2] > 0.04, planned_saucer
    executed = out["executed"]
    (slip,) = executed["slips"]
    assert slip["id"] == "cup" and slip["drift_m"] > 0.02, slip
    assert "twin run: the grasp of cup slipped" in captured.err
    assert executed["off_plan"] == [], executed["off_plan"]
    assert not out.get("remembered") and not out.get("remembered_arrangements")
