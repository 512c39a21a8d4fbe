"""`twin calibrate hand-eye` on the (emulated) real cell: a dry run moves nothing; an
executed one goes view by view through the gates and solves from the arm's actual joints."""

import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rtde_receive")

from twin.calibration.real import calibrate_on_cell  # noqa: E402
from twin.calibration.solve import pose_error  # noqa: E402
from twin.cell import load_cell_config  # noqa: E402
from twin.cli import main  # noqa: E402
from twin.errors import ExecutionError  # noqa: E402
from twin.execution.real import RealOptions  # noqa: E402
from twin.scene import Scene, Workspace  # noqa: E402
from twin.testing.rtde_emulator import RecordingControl, RTDEEmulator  # noqa: E402

EMPTY = Scene("calibration", Workspace(), ())


@dataclass(frozen=True)
class _Frames:
    rgb: np.ndarray
    depth_m: np.ndarray
    intrinsics: object


class BoardCamera:
    """A stand-in for the live D435: the twin's camera (nominal mount) at the arm's joints."""

    def __init__(self, cell, arm_q):
        from twin.calibration.sim import board_extension
        from twin.station import build_station

        self._tmp = tempfile.TemporaryDirectory()
        extend, _ = board_extension(cell, Path(self._tmp.name))
        self.station = build_station(EMPTY, cell=cell, camera=True, extend=extend)
        self.context = self.station.create_default_context()
        self.arm_q, self.captures = arm_q, 0

    def capture(self):
        from twin.calibration.sim import opencv_intrinsics
        from twin.perception.render import render_station

        self.captures += 1
        self.station.set_arm_q(self.context, self.arm_q())
        images = render_station(self.station, self.context)
        return _Frames(images.rgb, images.depth, opencv_intrinsics(self.station.cell))


def _nominal_X_FC(cell):
    from twin.station import build_station

    station = build_station(EMPTY, cell=cell)
    pc = station.plant_context(station.create_default_context())
    return station.camera_frame.CalcPose(pc, station.tool0_frame).GetAsMatrix4()


def test_a_dry_run_checks_the_tour_and_moves_nothing(tmp_path):
    cell = load_cell_config()
    q0 = np.asarray(cell.home_q, float)
    lines = []
    with RTDEEmulator(q0=q0) as emu:
        control = RecordingControl(emu)
        r = calibrate_on_cell(
            RealOptions(robot_ip=emu.host, log=tmp_path / "log.jsonl"),
            cell=cell,
            scene=EMPTY,
            camera=None,
            poses=6,
            report=lines.append,
            control_factory=lambda ip: control,
        )
        assert emu.moving is False
        np.testing.assert_allclose(emu.q, q0, atol=1e-9)
    assert not r.executed and r.solution is None and control.calls == []
    assert len(r.tour.qs) == 6 and len(r.tour.paths) == 7  # six views and the way back
    np.testing.assert_allclose(r.tour.paths[0][0], q0)  # planned from where the arm stands
    assert any("configurations checked" in line for line in lines)
    assert (tmp_path / "log.jsonl").read_text().count("dry_run_done") == 1


def test_execute_without_a_confirmation_sends_nothing(tmp_path):
    cell = load_cell_config()
    with RTDEEmulator(q0=np.asarray(cell.look_q, float)) as emu:
        control = RecordingControl(emu)
        camera = BoardCamera(cell, lambda: emu.q)
        with pytest.raises(ExecutionError, match="not confirmed"):
            calibrate_on_cell(
                RealOptions(robot_ip=emu.host, execute=True, speed=1.0, log=tmp_path / "l"),
                cell=cell,
                scene=EMPTY,
                camera=camera,
                poses=5,
                confirm=lambda question: False,
                control_factory=lambda ip: control,
            )
    assert control.sent("moveJ") == [] and camera.captures == 1  # only the look at the board


@pytest.mark.slow  # six moves on the emulator at full speed and six renders: ~20 s
def test_executed_calibration_solves_from_the_arms_actual_joints(tmp_path):
    cell = load_cell_config()
    asked = []
    with RTDEEmulator(q0=np.asarray(cell.look_q, float)) as emu:
        control = RecordingControl(emu)
        camera = BoardCamera(cell, lambda: emu.q)
        r = calibrate_on_cell(
            RealOptions(robot_ip=emu.host, execute=True, speed=1.0, log=tmp_path / "l"),
            cell=cell,
            scene=EMPTY,
            camera=camera,
            poses=5,
            confirm=lambda question: asked.append(question) or True,
            control_factory=lambda ip: control,
        )
        end_q = emu.q
    assert r.executed and r.detected == 5 and camera.captures == 6
    assert len(asked) == 1 and "5 calibration views" in asked[0]
    assert len(control.sent("moveJ")) == 6  # five views and back to the look pose
    np.testing.assert_allclose(end_q, cell.look_q, atol=2e-3)
    dt, dr = pose_error(r.solution.X_FC, _nominal_X_FC(cell))
    assert dt < 0.001 and dr < 0.2


def test_the_command_line_dry_run(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    cell = load_cell_config()
    with RTDEEmulator(q0=np.asarray(cell.look_q, float)) as emu:
        rc = main(["calibrate", "hand-eye", "--robot-ip", emu.host, "--poses", "5"])
        assert emu.moving is False
    captured = capsys.readouterr()
    assert rc == 0, captured.err
    assert "dry run: 5 views planned and checked" in captured.out
    assert list((tmp_path / "runs").glob("calibrate-*.jsonl"))
