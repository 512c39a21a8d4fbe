"""run_real: dry run by default, confirmation, start check, exact-path safety, log file."""

import time

import numpy as np
import pytest

rtde_receive = pytest.importorskip("rtde_receive")

from tests.support.rtde import Q0  # noqa: E402
from twin.errors import ConfigError, ExecutionError  # noqa: E402
from twin.execution.real import RealOptions, load_hand_eye, preflight, run_real  # noqa: E402
from twin.motion.timing import time_path  # noqa: E402
from twin.motion.types import (  # noqa: E402
    Grasp,
    GripCommand,
    GripperCommand,
    MotionPlan,
    MoveCommand,
    PickPlace,
)
from twin.result import PlanResult  # noqa: E402
from twin.testing.modbus_rg2 import FakeComputeBox  # noqa: E402
from twin.testing.rtde_emulator import RecordingControl  # noqa: E402


@pytest.fixture(scope="module")
def station():
    from twin.scene import load_scene
    from twin.station import build_station

    return build_station(load_scene("examples/scenes/eggplant_and_plate.yaml"))


def make_plan(station, *, down=0.0):
    """Pan over the table and back (``down`` lowers the shoulder: into the table when large)."""
    from pydrake.math import RigidTransform

    qb = Q0 + [0.3, down, 0, 0, 0, 0]
    seg1 = time_path([Q0, qb], name="approach")
    seg2 = time_path([qb, Q0], name="retreat", carrying="eggplant")
    commands = (
        MoveCommand(seg1),
        GripCommand(GripperCommand(0.05, 20.0, "close"), "eggplant", holds=True),
        MoveCommand(seg2),
        GripCommand(GripperCommand(0.09, 20.0, "release"), "eggplant", holds=False),
    )
    grasp = Grasp("eggplant", RigidTransform(), 0.07, 0.09, "y")
    pick = PickPlace("eggplant", grasp, (), commands, RigidTransform())
    result = PlanResult(
        instruction="move the eggplant", status="ok", reason=None, initial=station.scene
    )
    return MotionPlan(start_q=Q0, picks=(pick,), plan_result=result)


def args_for(host, tmp_path, **kw):
    base = dict(
        robot_ip=host,
        gripper_ip=None,
        execute=False,
        yes=False,
        speed=0.25,
        hand_eye=None,
        log=str(tmp_path / "real.jsonl"),
    )
    base.update(kw)
    return RealOptions(**base)


def test_dry_run_reads_the_arm_checks_the_paths_and_sends_nothing(emu, station, tmp_path):
    lines = []
    plan = make_plan(station)
    controls = []
    done = run_real(
        args_for(emu.host, tmp_path),
        plan_result=plan.plan_result,
        motion_plan=plan,
        station=station,
        report=lines.append,
        control_factory=lambda ip: controls.append(RecordingControl(emu)) or controls[-1],
    )
    text = "\n".join(lines)
    assert done.executed is False and done.started_view is True
    assert "arm at [0.0, -90.0, 90.0, -90.0, -90.0, 0.0] deg" in text
    assert "configurations checked" in text and "dry run: nothing was sent" in text
    # The twin mirrored the arm in a Meshcat of its own (the station given has none).
    assert "the arm is mirrored at http://" in text
    assert controls == []  # the control interface was never opened
    assert emu.messages("I") == []  # and no input recipe (the way commands go) was set up
    log = (tmp_path / "real.jsonl").read_text()
    assert '"kind": "dry_run_done"' in log and '"kind": "moveJ"' not in log


def test_a_predicted_protective_stop_is_refused_even_in_a_dry_run(emu, station, tmp_path):
    import dataclasses

    from twin.station import build_station

    # A shoulder that could hold only 5 N m: the twin's inverse dynamics need more.
    cell = dataclasses.replace(station.cell, torque_limits=(150.0, 5.0, 150.0, 28.0, 28.0, 28.0))
    weak = build_station(station.scene, cell=cell)
    plan = make_plan(weak)
    lines = []
    with pytest.raises(ExecutionError, match="torque.*shoulder_lift.*protective-stop"):
        run_real(
            args_for(emu.host, tmp_path),
            plan_result=plan.plan_result,
            motion_plan=plan,
            station=weak,
            report=lines.append,
            meshcat=None,
        )
    # The real cell's limits pass the same plan, and the peaks are reported.
    lines = []
    run_real(
        args_for(emu.host, tmp_path),
        plan_result=plan.plan_result,
        motion_plan=plan,
        station=station,
        report=lines.append,
        meshcat=None,
    )
    assert any(line.startswith("dynamics at 25% speed: peak joint speed") for line in lines)


def test_unsafe_path_is_refused_even_in_a_dry_run(emu, station, tmp_path):
    plan = make_plan(station, down=1.3)
    with pytest.raises(ExecutionError, match="approach.*nothing was sent.*command log"):
        run_real(
            args_for(emu.host, tmp_path),
            plan_result=plan.plan_result,
            motion_plan=plan,
            station=station,
            meshcat=None,
        )


def test_execute_without_a_terminal_or_yes_is_refused(emu, station, tmp_path):
    plan = make_plan(station)
    with FakeComputeBox() as box:
        with pytest.raises(ExecutionError, match="no terminal"):
            run_real(
                args_for(emu.host, tmp_path, execute=True, gripper_ip=f"{box.host}:{box.port}"),
                plan_result=plan.plan_result,
                motion_plan=plan,
                station=station,
                meshcat=None,
                control_factory=lambda ip: pytest.fail("control opened before confirmation"),
            )
        assert box.writes == []
    with pytest.raises(ConfigError, match="--gripper-ip"):
        run_real(
            args_for(emu.host, tmp_path, execute=True, yes=True),
            plan_result=plan.plan_result,
            motion_plan=plan,
            station=station,
            meshcat=None,
        )


def test_execute_with_the_arm_elsewhere_is_refused(emu, station, tmp_path):
    emu.set_q(Q0 + [0, 0, 0, 0.1, 0, 0])
    plan = make_plan(station)
    with FakeComputeBox() as box:
        with pytest.raises(ExecutionError, match="wrist_1 .*off by 5.7 deg"):
            run_real(
                args_for(
                    emu.host, tmp_path, execute=True, yes=True, gripper_ip=f"{box.host}:{box.port}"
                ),
                plan_result=plan.plan_result,
                motion_plan=plan,
                station=station,
                meshcat=None,
                control_factory=lambda ip: pytest.fail("control opened with the arm elsewhere"),
            )
        assert box.writes == []


def test_execute_with_yes_runs_and_logs_every_command(emu, station, tmp_path):
    plan = make_plan(station)
    control = RecordingControl(emu)
    with FakeComputeBox(width_m=0.09, object_width_m=0.07) as box:
        done = run_real(
            args_for(
                emu.host,
                tmp_path,
                execute=True,
                yes=True,
                speed=1.0,
                gripper_ip=f"{box.host}:{box.port}",
            ),
            plan_result=plan.plan_result,
            motion_plan=plan,
            station=station,
            meshcat=None,
            control_factory=lambda ip: control,
        )
        assert done.executed and box.control_writes() == [16, 16]
    assert len(control.sent("moveJ")) == 2
    np.testing.assert_allclose(emu.q, Q0, atol=0.006)
    import json

    kinds = [
        json.loads(line)["kind"] for line in (tmp_path / "real.jsonl").read_text().splitlines()
    ]
    assert kinds.count("moveJ") == 2 and kinds.count("gripper") == 4  # 2 commands + 2 RG2 writes
    assert kinds.index("confirmed") < kinds.index("moveJ") and kinds[-1] == "executed"


def test_nothing_at_the_address_ends_within_seconds(station, tmp_path):
    plan = make_plan(station)
    # A generous bound (a shared machine): refused connections end at once, not after a
    # connect timeout per attempt.
    t0 = time.monotonic()
    with pytest.raises(ExecutionError, match=r"127\.0\.0\.9:30004.*Remote Control.*command log"):
        run_real(
            args_for("127.0.0.9", tmp_path),
            plan_result=plan.plan_result,
            motion_plan=plan,
            station=station,
            meshcat=None,
        )
    with pytest.raises(ExecutionError, match="127.0.0.9:30004"):
        preflight(args_for("127.0.0.9", tmp_path))
    assert time.monotonic() - t0 < 20.0


def test_hand_eye_file_is_read_and_checked(tmp_path):
    good = tmp_path / "he.yaml"
    good.write_text("X_FC:\n  translation: [-0.045, 0.0, 0.045]\n  rotation_rpy_deg: [0, 0, 90]\n")
    X = load_hand_eye(good)
    np.testing.assert_allclose(X.translation(), [-0.045, 0.0, 0.045])
    np.testing.assert_allclose(X.rotation().matrix() @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    quat = tmp_path / "q.yaml"
    quat.write_text(
        "X_FC:\n  translation: [0, 0, 0.05]\n  quaternion_wxyz: [0.7071068, 0, 0, 0.7071068]\n"
    )
    np.testing.assert_allclose(
        load_hand_eye(quat).rotation().matrix(), X.rotation().matrix(), atol=1e-6
    )
    mm = tmp_path / "mm.yaml"
    mm.write_text("X_FC:\n  translation: [-45, 0, 45]\n  rotation_rpy_deg: [0, 0, 90]\n")
    with pytest.raises(ConfigError, match="metres"):
        load_hand_eye(mm)
    with pytest.raises(ConfigError, match="does not exist"):
        load_hand_eye(tmp_path / "missing.yaml")


def test_options_are_checked_when_made(tmp_path):
    with pytest.raises(ConfigError, match="--robot-ip"):
        RealOptions(robot_ip="")
    with pytest.raises(ConfigError, match=r"--speed 1.5 is out of range.*\(0, 1\]"):
        RealOptions(robot_ip="127.0.0.9", speed=1.5)


def test_the_callers_confirmation_decides_and_a_no_sends_nothing(emu, station, tmp_path):
    plan = make_plan(station)
    asked = []
    with FakeComputeBox(width_m=0.09, object_width_m=0.07) as box:
        options = args_for(emu.host, tmp_path, execute=True, gripper_ip=f"{box.host}:{box.port}")
        with pytest.raises(ExecutionError, match="not confirmed"):
            run_real(
                options,
                plan_result=plan.plan_result,
                motion_plan=plan,
                station=station,
                meshcat=None,
                confirm=lambda question: asked.append(question) or False,
                control_factory=lambda ip: pytest.fail("control opened without a yes"),
            )
        assert len(asked) == 1 and "2 moves at 25% speed" in asked[0]
        assert box.writes == []
        control = RecordingControl(emu)
        done = run_real(
            args_for(emu.host, tmp_path, execute=True, speed=1.0, gripper_ip=options.gripper_ip),
            plan_result=plan.plan_result,
            motion_plan=plan,
            station=station,
            meshcat=None,
            confirm=lambda question: asked.append(question) or True,
            control_factory=lambda ip: control,
        )
    assert done.executed and len(asked) == 2 and len(control.sent("moveJ")) == 2
