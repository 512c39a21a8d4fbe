"""`twin run --real` from the command line: the address is checked first, motion starts at
the arm's actual joints, and a dry run moves nothing."""

import json
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rtde_receive")

from twin.cli import main  # noqa: E402
from twin.testing.rtde_emulator import RTDEEmulator  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCENE = str(ROOT / "examples" / "scenes" / "eggplant_and_plate.yaml")
INSTRUCTION = "put the eggplant on the right of the plate"


def test_nothing_at_the_address_fails_without_planning(capsys, tmp_path, monkeypatch):
    import twin.commands.plan

    def never(*args, **kwargs):
        raise AssertionError("planned although the robot does not answer")

    # Nothing is perceived or planned before the address is known to answer.
    monkeypatch.setattr(twin.commands.plan, "reasoning_from_args", never)
    monkeypatch.setattr(twin.commands.plan, "plan_scene", never)
    code = main(
        ["run", "--real", "--robot-ip", "127.0.0.9", "--scene", SCENE]
        + ["--instruction", INSTRUCTION, "--experiences", str(tmp_path)]
    )
    err = capsys.readouterr().err
    assert code == 4  # the documented status of a failed execution (2: a bad option)
    assert "127.0.0.9" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_a_bad_real_option_is_status_2_before_anything_is_reached(capsys):
    code = main(
        ["run", "--real", "--robot-ip", "127.0.0.9", "--speed", "2", "--scene", SCENE]
        + ["--instruction", INSTRUCTION]
    )
    err = capsys.readouterr().err
    assert code == 2 and "--speed" in err and len(err.strip().splitlines()) == 1


def test_dry_run_plans_from_the_arms_actual_joints_and_sends_nothing(
    capsys, tmp_path, monkeypatch, shipped_experiences
):
    monkeypatch.chdir(tmp_path)  # the command log goes to ./runs/
    # The arm stands somewhere other than the cell's look pose.
    q_arm = np.array([-1.2, -1.4, 1.3, -1.5, -1.57, 0.3])
    with RTDEEmulator(q0=q_arm) as emu:
        code = main(
            ["run", "--real", "--robot-ip", emu.host, "--scene", SCENE]
            + ["--instruction", INSTRUCTION, "--json", "--no-remember"]
            + ["--experiences", str(shipped_experiences)]
        )
        assert emu.moving is False
        np.testing.assert_allclose(emu.q, q_arm, atol=1e-9)
    captured = capsys.readouterr()
    assert code == 0, captured.err
    plan = json.loads(captured.out[: captured.out.rindex("}") + 1])
    assert plan["status"] == "ok" and plan["perceived"] is False
    assert "dry run: nothing was sent" in captured.err
    assert list((tmp_path / "runs").glob("real-*.jsonl"))
    # The motion was planned from where the arm stands, so the start check passes.
    assert "--execute would refuse" not in captured.err
