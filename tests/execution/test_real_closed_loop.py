"""The closed loop on the (emulated) real cell: a look after each pick-and-place through the
camera protocol, with the pose from the arm's joints; a re-plan is asked again before it
moves; the camera at the start; a missing camera."""

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rtde_receive")

from twin.errors import ExecutionError  # noqa: E402
from twin.execution.closed_loop import LoopSetup  # noqa: E402
from twin.execution.real import RealOptions, at_look_pose, look_move, run_real  # noqa: E402
from twin.execution.real_camera import RealCamera  # noqa: E402
from twin.plan import Move  # noqa: E402
from twin.result import PlanResult, StepResult  # noqa: E402
from twin.scene import Pose2, load_scene  # noqa: E402
from twin.testing.modbus_rg2 import FakeComputeBox  # noqa: E402
from twin.testing.rtde_emulator import RecordingControl, RTDEEmulator  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "examples" / "scenes" / "eggplant_and_plate.yaml"
GOAL = Pose2(0.28, 0.03, math.radians(90))


@dataclass(frozen=True)
class _Frames:
    rgb: np.ndarray
    depth_m: np.ndarray
    intrinsics: object


class ScriptedTable:
    """A stand-in for the live D435: renders the next scripted table from the look pose."""

    def __init__(self, cell, tables):
        self.cell, self.tables, self.captures = cell, list(tables), 0

    def capture(self):
        from twin.perception.render import render_station
        from twin.station import build_station

        table = self.tables[min(self.captures, len(self.tables) - 1)]
        self.captures += 1
        station = build_station(table, cell=self.cell, camera=True)
        context = station.create_default_context()
        station.set_arm_q(context, np.asarray(self.cell.look_q, float))
        images = render_station(station, context)
        return _Frames(images.rgb, images.depth, images.intrinsics)


@pytest.fixture(scope="module")
def world():
    from twin.cell import load_cell_config
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    cell = load_cell_config()
    scene = load_scene(SCENE)
    after = scene.replaced(scene.get("eggplant").moved(GOAL))
    step = StepResult("move the eggplant", (Move("eggplant", GOAL, None),), after)
    plan = PlanResult("move the eggplant", "ok", None, steps=(step,), initial=scene)
    station = build_station(scene, cell=cell)
    return cell, scene, after, plan, station, plan_motion(station, plan)


def _setup(cell, camera, emu, replans):
    from twin.commands.run import plan_motion_on

    def replan(seen):
        replans.append(seen)
        done = seen.replaced(seen.get("eggplant").moved(GOAL))
        step = StepResult("move the eggplant", (Move("eggplant", GOAL, None),), done)
        return PlanResult("move the eggplant", "ok", None, steps=(step,), initial=seen)

    return LoopSetup(
        camera=RealCamera(camera, arm_q=lambda: emu.q, cell=cell),
        replan=replan,
        plan_motion=plan_motion_on(cell),
    )


@pytest.mark.slow  # two pick-and-places on the emulator at full speed, three renders: ~40 s
def test_a_table_not_as_planned_is_replanned_and_the_replan_is_asked_again(world, tmp_path):
    cell, scene, after, plan, station, motion = world
    replans, asked = [], []
    # The first look sees the eggplant where it was (the grasp slipped), the second where
    # the plan put it.
    camera = ScriptedTable(cell, [scene, after])
    with (
        RTDEEmulator(q0=motion.start_q) as emu,
        FakeComputeBox(width_m=0.1, object_width_m=0.07) as box,
    ):
        control = RecordingControl(emu)
        options = RealOptions(
            robot_ip=emu.host,
            gripper_ip=f"{box.host}:{box.port}",
            execute=True,
            speed=1.0,
            log=tmp_path / "real.jsonl",
        )
        done = run_real(
            options,
            plan_result=plan,
            motion_plan=motion,
            station=station,
            meshcat=None,
            confirm=lambda question: asked.append(question) or True,
            control_factory=lambda ip: control,
            loop=_setup(cell, camera, emu, replans),
        )
        n_streams = len(control.sent("servoStop"))
    loop = done.loop
    assert done.executed and loop.status == "done" and loop.satisfied is not None
    assert camera.captures == 2 and len(replans) == 1
    # Planned from the table as seen: the eggplant where the camera found it.
    seen = replans[0].get("eggplant").pose
    assert abs(seen.x - scene.get("eggplant").pose.x) < 0.01
    assert [look.action for look in loop.looks] == ["replan", "continue"]
    assert len(asked) == 2 and asked[1].startswith("Re-planned from what the camera sees")
    # Each stretch between two gripper actions is one servoJ stream, ended by servoStop.
    assert n_streams == 2 * _streams(motion.picks[0])


def _streams(pick) -> int:
    from twin.execution.ur import stream_groups, streamed
    from twin.motion.types import MoveCommand

    groups = stream_groups(pick.commands)
    return sum(1 for g in groups if isinstance(g[0], MoveCommand) and streamed(g[0].segment))


@pytest.mark.slow  # one pick-and-place on the emulator at full speed and a render: ~20 s
def test_a_replan_that_is_not_confirmed_sends_nothing_more(world, tmp_path):
    cell, scene, after, plan, station, motion = world
    answers = iter([True, False])
    camera = ScriptedTable(cell, [scene])
    with (
        RTDEEmulator(q0=motion.start_q) as emu,
        FakeComputeBox(width_m=0.1, object_width_m=0.07) as box,
    ):
        control = RecordingControl(emu)
        options = RealOptions(
            robot_ip=emu.host,
            gripper_ip=f"{box.host}:{box.port}",
            execute=True,
            speed=1.0,
            log=tmp_path / "real.jsonl",
        )
        with pytest.raises(ExecutionError, match="not confirmed"):
            run_real(
                options,
                plan_result=plan,
                motion_plan=motion,
                station=station,
                meshcat=None,
                confirm=lambda question: next(answers),
                control_factory=lambda ip: control,
                loop=_setup(cell, camera, emu, []),
            )
        assert len(control.sent("servoStop")) == _streams(motion.picks[0])


def test_the_camera_pose_follows_the_arm_and_the_hand_eye_file(world):
    from pydrake.math import RigidTransform

    cell, *_ = world
    camera = RealCamera(None, arm_q=lambda: cell.look_q, cell=cell)
    X_look, mask = camera.pose_and_mask(np.asarray(cell.look_q, float), (480, 640))
    q_turned = np.asarray(cell.look_q, float) + [0.2, 0, 0, 0, 0, 0]
    X_turned, _ = camera.pose_and_mask(q_turned, (480, 640))
    assert not np.allclose(X_look, X_turned)
    X_FC = RigidTransform([0.0, 0.0, 0.05])
    calibrated = RealCamera(None, arm_q=lambda: cell.look_q, cell=cell, X_FC=X_FC)
    X_he, no_mask = calibrated.pose_and_mask(np.asarray(cell.look_q, float), (480, 640))
    assert no_mask is None and not np.allclose(X_he, X_look)


def test_the_move_to_the_look_pose_passes_the_gates_and_goes_only_with_execute(world, tmp_path):
    cell, scene, after, plan, station, motion = world
    q_off = np.asarray(cell.look_q, float) + [0.15, 0.0, 0.0, 0.1, 0.0, 0.0]
    assert not at_look_pose(station, q_off) and at_look_pose(station, cell.look_q)
    move = look_move(station, q_off)
    np.testing.assert_allclose(move.end_q, cell.look_q)
    lines = []
    with RTDEEmulator(q0=q_off) as emu:
        control = RecordingControl(emu)
        dry = run_real(
            RealOptions(robot_ip=emu.host, log=tmp_path / "a.jsonl"),
            plan_result=move.plan_result,
            motion_plan=move,
            station=station,
            meshcat=None,
            report=lines.append,
        )
        assert not dry.executed and control.calls == []
        assert any("configurations checked" in line for line in lines)
        done = run_real(
            RealOptions(robot_ip=emu.host, execute=True, yes=True, speed=1.0, log=tmp_path / "b"),
            plan_result=move.plan_result,
            motion_plan=move,
            station=station,
            meshcat=None,
            control_factory=lambda ip: control,
        )
        assert done.executed and at_look_pose(station, emu.q)


def test_execute_without_a_camera_refuses_before_planning(capsys, tmp_path, monkeypatch):
    import twin.commands.plan
    import twin.commands.real_run
    from twin.cli import main

    monkeypatch.setattr(
        twin.commands.real_run, "open_camera", lambda args: (None, "no camera: none attached")
    )
    monkeypatch.setattr(
        twin.commands.plan, "plan_scene", lambda *a, **k: pytest.fail("planned without a look")
    )
    monkeypatch.chdir(tmp_path)
    with RTDEEmulator() as emu, FakeComputeBox() as box:
        rc = main(
            ["run", "--real", "--robot-ip", emu.host, "--gripper-ip", f"{box.host}:{box.port}"]
            + ["--scene", str(SCENE), "--instruction", "put the eggplant right of the plate"]
            + ["--execute", "--yes", "--experiences", str(tmp_path)]
        )
        assert emu.moving is False
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 4 and len(err) == 1
    assert "refusing to move the arm without a look: no camera" in err[0]


def test_a_dry_run_at_the_look_pose_plans_on_the_live_capture(capsys, tmp_path, monkeypatch):
    import json

    import twin.commands.real_run
    from twin.cell import load_cell_config
    from twin.cli import main

    cell = load_cell_config()
    scene = load_scene(SCENE)
    camera = ScriptedTable(cell, [scene])
    camera.close = lambda: None
    monkeypatch.setattr(twin.commands.real_run, "open_camera", lambda args: (camera, None))
    monkeypatch.chdir(tmp_path)
    with RTDEEmulator(q0=np.asarray(cell.look_q, float)) as emu:
        rc = main(
            ["run", "--real", "--robot-ip", emu.host, "--scene", str(SCENE)]
            + ["--instruction", "put the eggplant on the right of the plate", "--json"]
            + ["--experiences", str(ROOT / "experiences"), "--no-remember"]
        )
        assert emu.moving is False
    captured = capsys.readouterr()
    assert rc == 0, captured.err
    out = json.loads(captured.out[: captured.out.rindex("}") + 1])
    assert out["perceived"] is True and camera.captures == 1
    assert not any("file's" in note for note in out["notes"])
    assert "dry run: nothing was sent" in captured.err
