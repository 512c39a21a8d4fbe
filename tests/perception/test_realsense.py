"""Live D435 capture through the real pyrealsense2 frame API, without a camera.

A software RealSense device streams the twin's rendered colour and depth; the capture code
opens it like a D435 (sensors, syncer, rs.align), and the result is perceived. Also: no
camera, a wrong serial, a busy camera, dropped and missing frames, the CLI without one.
"""

from pathlib import Path

import numpy as np
import pytest

from twin.errors import CameraError
from twin.perception.realsense import realsense_missing

# Not pytest.importorskip: it lets an ImportError that is not ModuleNotFoundError through,
# and pyrealsense2 raises one on a machine without libusb (a fresh one).
try:
    import pyrealsense2  # noqa: F401
except ImportError as e:
    pytest.skip(realsense_missing(e), allow_module_level=True)

from twin.perception.realsense import (  # noqa: E402
    CameraBusyError,
    CameraNotFoundError,
    CaptureOptions,
    FrameTimeoutError,
    LiveD435,
    capture_frames,
    fill_small_holes,
)
from twin.perception.softcam import SoftwareD435  # noqa: E402

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"
FAST = {"settle_frames": 3, "timeout_s": 3.0}


@pytest.fixture(scope="module")
def rendered():
    from twin.cell import load_cell_config
    from twin.perception.camera import intrinsics_from_cell, overview_camera_pose
    from twin.perception.render import render_scene
    from twin.scene import load_scene

    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    intr = intrinsics_from_cell(load_cell_config())
    return scene, render_scene(scene, intrinsics=intr, X_TC=overview_camera_pose(intr))


def _camera(images, **kwargs):
    return SoftwareD435(images.rgb, images.depth, images.intrinsics, **kwargs)


def test_capture_of_rendered_frames_is_perceived_like_the_render(rendered):
    from twin.perception.observe import observe_images

    scene, images = rendered
    with _camera(images, serial="817612070123") as cam:
        frames = capture_frames(CaptureOptions(serial="817612070123", **FAST), devices=cam.devices)
    assert frames.serial == "817612070123"
    assert frames.frame_number > FAST["settle_frames"]  # auto-exposure frames were skipped
    assert frames.rgb.shape == (480, 640, 3) and frames.rgb.dtype == np.uint8
    assert np.array_equal(frames.rgb, images.rgb)
    i, j = frames.intrinsics, images.intrinsics
    assert (i.width, i.height) == (j.width, j.height)
    assert abs(i.fx - j.fx) < 1e-3 and abs(i.cy - j.cy) < 1e-3
    assert abs(i.depth_scale - 0.001) < 1e-7
    both = (frames.depth_m > 0) & (images.depth > 0)
    assert both.mean() > 0.95  # aligned depth keeps (nearly) every reading
    # 1 mm units; rs.align moves a few edge pixels by one.
    assert np.percentile(np.abs(frames.depth_m[both] - images.depth[both]), 99) < 0.0015
    observed = observe_images(
        frames.rgb, frames.depth_m, frames.intrinsics, images.X_TC, prior=scene
    ).scene
    assert observed.ids == scene.ids
    for o in scene.objects:
        seen = observed.get(o.id)
        assert abs(seen.pose.x - o.pose.x) < 0.005 and abs(seen.pose.y - o.pose.y) < 0.005


def test_live_camera_stays_open_between_captures(rendered):
    _, images = rendered
    with _camera(images) as cam, LiveD435(CaptureOptions(**FAST), devices=cam.devices) as live:
        first = live.capture()
        second = live.capture()
        assert live.is_open
    assert not live.is_open
    assert second.frame_number > first.frame_number
    live.close()  # closing twice is harmless


def test_no_camera_attached_names_what_to_do():
    with pytest.raises(CameraNotFoundError, match="no RealSense camera is attached"):
        capture_frames(CaptureOptions(**FAST), devices=lambda: [])


def test_real_device_list_without_a_camera():
    # The real librealsense context on a machine without a D435 (as here and in CI).
    from twin.perception.realsense import attached_devices

    if attached_devices():
        pytest.skip("a RealSense camera is attached")
    with pytest.raises(CameraNotFoundError, match="no RealSense camera"):
        capture_frames(CaptureOptions(**FAST))


def test_unknown_serial_lists_the_attached_ones(rendered):
    _, images = rendered
    cam = _camera(images, serial="111")
    with pytest.raises(CameraNotFoundError, match=r"serial 222 .*attached: 111"):
        capture_frames(CaptureOptions(serial="222", **FAST), devices=cam.devices)


def test_busy_camera(rendered):
    _, images = rendered
    with _camera(images) as cam, LiveD435(CaptureOptions(**FAST), devices=cam.devices):
        with pytest.raises(CameraBusyError, match="busy"):
            capture_frames(CaptureOptions(**FAST), devices=cam.devices)


def test_dropped_depth_frames_time_out_with_a_count(rendered):
    _, images = rendered
    options = CaptureOptions(settle_frames=2, timeout_s=0.6)
    with _camera(images, drop=lambda n, kind: kind == "depth") as cam:
        with pytest.raises(
            FrameTimeoutError, match=r"0 of 3 complete .*incomplete: frames dropped"
        ):
            capture_frames(options, devices=cam.devices)


def test_some_dropped_frames_are_waited_out(rendered):
    _, images = rendered
    with _camera(images, drop=lambda n, kind: kind == "depth" and n % 3 == 0) as cam:
        frames = capture_frames(CaptureOptions(**FAST), devices=cam.devices)
    assert frames.depth_m.max() > 0


def test_camera_that_sends_nothing_times_out(rendered):
    _, images = rendered
    cam = _camera(images)  # never started
    with pytest.raises(FrameTimeoutError, match="0 of 4"):
        capture_frames(CaptureOptions(settle_frames=3, timeout_s=0.3), devices=cam.devices)


def test_stream_the_camera_lacks(rendered):
    _, images = rendered
    cam = _camera(images)
    with pytest.raises(CameraError, match="no .*stream 1280x720"):
        capture_frames(CaptureOptions(width=1280, height=720, **FAST), devices=cam.devices)
    with pytest.raises(CameraError, match="positive"):
        capture_frames(CaptureOptions(fps=0), devices=cam.devices)


def test_fill_small_holes_takes_the_farthest_neighbour():
    d = np.full((5, 5), 0.8, np.float32)
    d[1:4, 1:4] = 0.5
    d[2, 2] = 0.0  # a hole inside the near object
    d[0, 0] = 0.0  # a hole at the far table
    filled = fill_small_holes(d)
    assert filled[2, 2] == pytest.approx(0.5) and filled[0, 0] == pytest.approx(0.8)
    assert (fill_small_holes(np.zeros((3, 3), np.float32)) == 0).all()


def test_cli_live_without_a_camera(capsys):
    from twin.cli import main
    from twin.perception.realsense import attached_devices

    if attached_devices():
        pytest.skip("a RealSense camera is attached")
    assert main(["perceive", "--live", "--serial", "123"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no RealSense camera is attached" in err[0]
    assert (
        main(["perceive", "--serial", "123", "--scene", str(SCENES / "eggplant_and_plate.yaml")])
        == 2
    )
    assert "add --live" in capsys.readouterr().err


def test_cli_live_with_the_software_camera(rendered, monkeypatch, capsys, tmp_path):
    import json

    import twin.perception.realsense as realsense
    from twin.cli import main

    scene, images = rendered
    with _camera(images, serial="42") as cam:
        monkeypatch.setattr(realsense, "attached_devices", cam.devices)
        camera_pose = tmp_path / "X_TC.yaml"
        import yaml

        from twin.perception.camera import camera_pose_to_dict

        camera_pose.write_text(yaml.safe_dump(camera_pose_to_dict(images.X_TC)))
        code = main(
            [
                "perceive",
                "--live",
                "--serial",
                "42",
                "--camera-pose",
                str(camera_pose),
                "--scene",
                str(SCENES / "eggplant_and_plate.yaml"),
                "--json",
                "--save-images",
                str(tmp_path / "cap"),
            ]
        )
    assert code == 0
    state = json.loads(capsys.readouterr().out)
    assert [o["id"] for o in state] == scene.ids
    assert (tmp_path / "cap" / "depth.png").is_file()
