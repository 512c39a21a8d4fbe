"""Meshcat: the server answers, pages are written, `twin show` runs and returns."""

from __future__ import annotations

import base64
import os
import re
import stat
import urllib.request
from pathlib import Path

import pytest

from twin.cli import main
from twin.scene import load_scene
from twin.station import build_station
from twin.viz import (
    animate_joints,
    publish,
    save_static_html,
    start_meshcat,
    start_recording,
    stop_and_save,
)


def _meshcat_payloads(html: str) -> list[bytes]:
    # Meshcat's static page embeds each scene command as a base64 msgpack data URL.
    return [
        base64.b64decode(m)
        for m in re.findall(r'fetch\("data:application/octet-binary;base64,([^"]+)"\)', html)
    ]


SCENE = Path(__file__).resolve().parents[2] / "examples" / "scenes" / "eggplant_and_plate.yaml"


@pytest.fixture(scope="module")
def meshcat():
    return start_meshcat()


def test_meshcat_answers_http_on_its_port(meshcat):
    url = meshcat.web_url()
    assert url.startswith("http://localhost:")
    # No proxy: the server is on this machine (a proxy from the environment could not reach it).
    opener = urllib.request.build_opener(urllib.request.ProxyHandler({}))
    with opener.open(url, timeout=10) as reply:
        assert reply.status == 200
        assert b"<html" in reply.read().lower()


def test_station_draws_and_records_into_static_html(meshcat, tmp_path):
    scene = load_scene(SCENE)
    station = build_station(scene, meshcat=meshcat)
    context = station.create_default_context()
    publish(station, context)
    assert meshcat.HasPath("/drake/visualizer/eggplant")
    assert meshcat.HasPath("/drake/visualizer/ur5e")
    start_recording(station)
    end = animate_joints(station, context, [station.cell.home(), station.cell.look()], dt=0.5)
    assert end == pytest.approx(0.5)
    page = tmp_path / "rec.html"
    stop_and_save(station, page)
    payloads = _meshcat_payloads(page.read_text())
    assert any(b"animation" in p for p in payloads)
    assert any(b"eggplant" in p for p in payloads)
    still = tmp_path / "still.html"
    save_static_html(meshcat, still)
    assert still.stat().st_size > 10_000


def test_publish_without_meshcat_is_a_clear_error():
    from twin.errors import TwinError

    station = build_station(load_scene(SCENE))
    with pytest.raises(TwinError, match="without a Meshcat"):
        publish(station, station.create_default_context())


def test_twin_show_no_wait_saves_html(tmp_path, capsys):
    page = tmp_path / "show.html"
    old = os.umask(0o022)
    try:
        assert main(["show", "--scene", str(SCENE), "--no-wait", "--html", str(page)]) == 0
    finally:
        os.umask(old)
    out = capsys.readouterr().out
    # The server is gone when the command returns: no URL that is dead when read.
    assert "http://localhost:" not in out and str(page) in out
    assert "the Meshcat server closed as twin show returned: open the saved page" in out
    # The page is readable by others, as a plain open() under this umask makes it.
    assert stat.S_IMODE(page.stat().st_mode) == 0o644
    payloads = _meshcat_payloads(page.read_text())
    assert any(b"eggplant" in p for p in payloads)
    assert any(b"camera_view" in p for p in payloads)
    assert any(b"animation" in p for p in payloads)


def test_twin_show_wait_zero_returns(capsys):
    assert main(["show", "--scene", str(SCENE), "--wait", "0"]) == 0
    out = capsys.readouterr().out
    assert "eggplant_and_plate" in out and "http://localhost:" not in out
    assert "--html FILE saves a page that plays without it" in out
