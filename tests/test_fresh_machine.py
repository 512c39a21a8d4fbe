"""A fresh machine lacks libusb (pyrealsense2 then raises an ImportError that is not a
ModuleNotFoundError) and chromium: the tests that need them skip with the reason, and the
commands that need them say in one line what to install."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "examples" / "scenes" / "eggplant_and_plate.yaml"
LIBUSB = "libusb-1.0.so.0: cannot open shared object file: No such file or directory"


@pytest.fixture
def no_libusb(tmp_path) -> dict[str, str]:
    """An environment whose pyrealsense2 fails to load as it does without libusb."""
    fake = tmp_path / "fake"
    (fake / "pyrealsense2").mkdir(parents=True)
    (fake / "pyrealsense2" / "__init__.py").write_text(f"raise ImportError({LIBUSB!r})\n")
    path = os.pathsep.join([str(fake), str(ROOT), os.environ.get("PYTHONPATH", "")])
    return dict(os.environ, PYTHONPATH=path, TWIN_HOME=str(tmp_path / "home"))


def _twin(env, *args, timeout=120):
    return subprocess.run(
        [sys.executable, "-m", "twin", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=ROOT,
    )


def test_the_camera_tests_skip_with_the_reason_without_libusb(no_libusb):
    out = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider",
         str(ROOT / "tests" / "perception" / "test_realsense.py")],
        env=no_libusb, capture_output=True, text=True, timeout=120, cwd=ROOT,
    )  # fmt: skip
    # 5: nothing to run, the whole module skipped (an error at collection is 2).
    assert out.returncode == 5, out.stdout[-2000:]
    assert "SKIPPED [1]" in out.stdout and "error" not in out.stdout.lower()
    assert "apt-get install libusb-1.0-0" in out.stdout


def test_perceive_live_says_what_to_install(no_libusb):
    out = _twin(no_libusb, "perceive", "--live")
    assert out.returncode != 0
    (line,) = out.stderr.strip().splitlines()
    assert "libusb" in line and "apt-get install libusb-1.0-0" in line
    assert "Traceback" not in out.stderr


def test_run_real_with_a_camera_serial_says_what_to_install_before_the_robot(no_libusb):
    # No robot at this address: the camera library is named first, within a second or two.
    out = _twin(
        no_libusb, "run", "--real", "--robot-ip", "192.0.2.1", "--camera-serial", "8176",
        "--scene", str(SCENE), "--instruction", "put the eggplant on the right of the plate",
    )  # fmt: skip
    assert out.returncode == 2
    (line,) = out.stderr.strip().splitlines()
    assert line.startswith("twin run: --camera-serial 8176: ")
    assert "apt-get install libusb-1.0-0" in line


def test_a_missing_module_and_a_missing_library_are_told_apart():
    from twin.perception.realsense import realsense_missing

    gone = ModuleNotFoundError("No module named 'pyrealsense2'", name="pyrealsense2")
    assert realsense_missing(gone) == "pyrealsense2 is not installed: pip install pyrealsense2"
    assert realsense_missing(ImportError(LIBUSB)).endswith("apt-get install libusb-1.0-0")
    odd = realsense_missing(ImportError("x" * 5000))
    assert len(odd) < 250 and "\n" not in odd


def test_the_screenshot_test_skips_with_the_reason_without_chromium(tmp_path):
    env = dict(os.environ, PATH=str(tmp_path), TWIN_HOME=str(tmp_path / "home"))
    out = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider",
         str(ROOT / "tests" / "cell" / "test_viz_framing.py"), "-k", "opens_on_the_table"],
        env=env, capture_output=True, text=True, timeout=120, cwd=ROOT,
    )  # fmt: skip
    assert out.returncode == 0, out.stdout[-2000:]
    assert "SKIPPED [1]" in out.stdout and "apt-get install chromium" in out.stdout


def test_ci_still_installs_libusb_and_chromium():
    text = (ROOT / ".ci" / "run").read_text()
    assert "need+=(chromium)" in text and "need+=(libusb-1.0-0)" in text
