"""A software D435: an `rs.software_device` that streams given colour and depth images.

It runs the live-capture code (`twin.perception.realsense`) through the real pyrealsense2
frame API without a camera: the twin's rendered frames go in as Z16 depth and RGB8 colour,
with the intrinsics and depth scale of the rendered camera, and can be made to drop frames.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

import numpy as np

from twin.perception.camera import Intrinsics
from twin.perception.realsense import _rs


def _stream(rs: Any, kind: str, uid: int, intrinsics: Intrinsics, fps: int) -> Any:
    i = rs.intrinsics()
    i.width, i.height = intrinsics.width, intrinsics.height
    i.fx, i.fy, i.ppx, i.ppy = intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy
    i.model, i.coeffs = rs.distortion.none, [0.0] * 5
    s = rs.video_stream()
    s.type = rs.stream.depth if kind == "depth" else rs.stream.color
    s.index, s.uid = 0, uid
    s.width, s.height, s.fps = intrinsics.width, intrinsics.height, fps
    s.bpp = 2 if kind == "depth" else 3
    s.fmt = rs.format.z16 if kind == "depth" else rs.format.rgb8
    s.intrinsics = i
    return s


class SoftwareD435:
    """A software RealSense device that plays colour + depth images at a frame rate.

    Use `devices` as LiveD435's device source; `start()` begins streaming (frames sent
    before the capture opens the sensors are dropped by librealsense, as a real camera's).
    """

    def __init__(
        self,
        rgb: np.ndarray,
        depth_m: np.ndarray,
        intrinsics: Intrinsics,
        *,
        serial: str = "000000000001",
        fps: int = 30,
        drop: Callable[[int, str], bool] | None = None,
    ) -> None:
        """Args:
        rgb: HxWx3 uint8 colour image sent in every frame.
        depth_m: HxW depth in metres (0: no reading), sent as uint16 in depth_scale units.
        intrinsics: Both streams' intrinsics; its depth_scale is the device's.
        serial: The serial number the device reports.
        fps: Frames per second.
        drop: drop(frame_number, "depth" | "color") -> True to leave that frame out.
        """
        rs = _rs()
        self.intrinsics = intrinsics
        self.fps = fps
        self.drop = drop or (lambda _n, _k: False)
        self.rgb = np.ascontiguousarray(rgb, np.uint8)
        scaled = np.round(np.nan_to_num(depth_m, nan=0.0) / intrinsics.depth_scale)
        self.depth = np.ascontiguousarray(np.clip(scaled, 0, 65535).astype(np.uint16))
        self.device = rs.software_device()
        self.device.register_info(rs.camera_info.name, "Intel RealSense D435 (software)")
        self.device.register_info(rs.camera_info.serial_number, serial)
        self._depth_sensor = self.device.add_sensor("Stereo Module")
        self._color_sensor = self.device.add_sensor("RGB Camera")
        self._depth_profile = self._depth_sensor.add_video_stream(
            _stream(rs, "depth", 0, intrinsics, fps)
        )
        self._depth_sensor.add_read_only_option(rs.option.depth_units, intrinsics.depth_scale)
        self._color_profile = self._color_sensor.add_video_stream(
            _stream(rs, "color", 1, intrinsics, fps)
        )
        identity = rs.extrinsics()
        identity.rotation = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        identity.translation = [0.0, 0.0, 0.0]
        self._depth_profile.register_extrinsics_to(self._color_profile, identity)
        self.device.create_matcher(rs.matchers.default)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.sent = 0

    def devices(self) -> list[Any]:
        """The device list LiveD435 takes (devices=camera.devices)."""
        return [self.device]

    def _frame(self, kind: str, n: int) -> Any:
        rs = _rs()
        f = rs.software_video_frame()
        image = self.depth if kind == "depth" else self.rgb
        f.pixels = image
        f.bpp = 2 if kind == "depth" else 3
        f.stride = f.bpp * self.intrinsics.width
        f.timestamp = n * 1000.0 / self.fps
        f.domain = rs.timestamp_domain.hardware_clock
        f.frame_number = n
        profile = self._depth_profile if kind == "depth" else self._color_profile
        f.profile = profile.as_video_stream_profile()
        if kind == "depth":
            f.depth_units = self.intrinsics.depth_scale
        return f

    def _run(self) -> None:
        n = 0
        while not self._stop.wait(1.0 / self.fps):
            n += 1
            for kind, sensor in (("depth", self._depth_sensor), ("color", self._color_sensor)):
                if not self.drop(n, kind):
                    sensor.on_video_frame(self._frame(kind, n))
            self.sent = n

    def start(self) -> SoftwareD435:
        """Begin streaming in a background thread."""
        if self._thread is None:
            self._stop.clear()
            self._thread = threading.Thread(target=self._run, daemon=True)
            self._thread.start()
        return self

    def stop(self) -> None:
        """Stop streaming."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
            self._thread = None

    def __enter__(self) -> SoftwareD435:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()
