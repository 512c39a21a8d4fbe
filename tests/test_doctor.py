"""`twin doctor`: one screen of what the machine has and lacks, each missing part with its
fix; exit 0 when the core works. Missing parts are faked here."""

from __future__ import annotations

import http.server
import json
import os
import resource
import socket
import subprocess
import sys
import threading

import pytest

import twin.commands.doctor as doctor
from twin.cli import main


def _doctor(capsys, *argv: str) -> tuple[int, dict[str, str], str]:
    status = main(["doctor", *argv])
    out = capsys.readouterr().out
    lines = {line[5:].split()[0]: line for line in out.splitlines() if line[:4].strip()}
    return status, lines, out


@pytest.fixture
def nothing_optional(monkeypatch, tmp_path):
    """No chromium, pyrealsense2 without libusb, no key, no ollama."""
    monkeypatch.setattr(doctor.shutil, "which", lambda name: None)
    fake = tmp_path / "fake" / "pyrealsense2"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text(
        'raise ImportError("libusb-1.0.so.0: cannot open shared object file")\n'
    )
    monkeypatch.syspath_prepend(str(fake.parent))
    monkeypatch.delitem(sys.modules, "pyrealsense2", raising=False)
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    with socket.socket() as s:  # a port nothing listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    monkeypatch.setenv("OLLAMA_HOST", f"http://127.0.0.1:{port}")


def test_missing_optional_parts_each_have_their_fix_and_the_core_works(capsys, nothing_optional):
    status, lines, out = _doctor(capsys)
    assert status == 0 and "core: works" in out
    for core in ("python", "drake", "models"):
        assert lines[core].startswith("ok   "), out
    assert "VTK renderer works headless" in lines["drake"]
    fixes = {
        "chromium": "fix: apt-get install chromium",
        "realsense": "fix: apt-get install libusb-1.0-0",
        "anthropic": "fix: export ANTHROPIC_API_KEY=",
        "ollama": "fix: ollama serve",
    }
    for name, fix in fixes.items():
        assert lines[name].startswith("--   "), out
        after = out.split(lines[name], 1)[1].lstrip("\n").splitlines()[0]
        assert after.strip().startswith(fix), (name, after)
    assert "robot" not in lines  # only with --robot
    assert len(out.splitlines()) <= 24  # one screen


def test_present_parts_are_reported(capsys, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", "sk-ant-secret")

    class Tags(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            body = json.dumps({"models": [{"name": "mistral:latest"}]}).encode()
            self.send_response(200)
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *a):
            pass

    server = http.server.HTTPServer(("127.0.0.1", 0), Tags)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    monkeypatch.setenv("OLLAMA_HOST", f"127.0.0.1:{server.server_port}")
    robot = socket.socket()
    robot.bind(("127.0.0.1", 0))
    robot.listen()
    monkeypatch.setattr(doctor, "RTDE_PORT", robot.getsockname()[1])
    try:
        status, lines, out = _doctor(capsys, "--robot", "127.0.0.1")
    finally:
        server.shutdown()
        robot.close()
    assert status == 0
    assert lines["anthropic"].startswith("ok   ") and "sk-ant-secret" not in out
    assert lines["ollama"].startswith("ok   ") and "mistral:latest" in lines["ollama"]
    assert lines["robot"].startswith("ok   ") and "accepts a connection" in lines["robot"]


def test_a_robot_that_does_not_answer_is_told_quickly(capsys):
    t0 = resource.getrusage(resource.RUSAGE_SELF)
    finding = doctor.check_robot("192.0.2.1", timeout_s=0.3)  # TEST-NET: never answers
    assert not finding.ok and "192.0.2.1:30004" in finding.detail
    assert "Remote Control" in finding.fix
    assert resource.getrusage(resource.RUSAGE_SELF).ru_utime - t0.ru_utime < 0.5


def test_a_broken_renderer_fails_the_core_with_its_fix(capsys, monkeypatch):
    def no_gl():
        raise RuntimeError("vtkEGLRenderWindow: unable to open a display")

    monkeypatch.setattr(doctor, "_render_a_box", no_gl)
    status, lines, out = _doctor(capsys)
    assert status == 1 and "core: BROKEN" in out
    assert lines["drake"].startswith("FAIL") and "unable to open a display" in lines["drake"]
    assert "fix: a headless machine needs an OpenGL library" in out


def test_missing_models_fail_the_core(capsys, monkeypatch, tmp_path):
    import twin.package_data as package_data

    monkeypatch.setattr(package_data, "data_dir", lambda name: tmp_path / name)
    status, lines, out = _doctor(capsys)
    assert status == 1 and lines["models"].startswith("FAIL") and "reinstall twin" in out


def test_doctor_is_fast_as_a_command(tmp_path):
    env = dict(os.environ, TWIN_HOME=str(tmp_path))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(
        [sys.executable, "-m", "twin", "doctor"], env=env, capture_output=True, text=True,
        timeout=60,
    )  # fmt: skip
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    assert done.returncode == 0, done.stdout + done.stderr
    # CPU time: wall time on shared cores says little (measured: 1.6 s CPU).
    assert cpu < 3.0
