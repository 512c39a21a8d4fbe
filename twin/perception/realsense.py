"""Live capture from the wrist D435 with pyrealsense2: colour, depth aligned to colour.

`capture_frames(options)` opens the camera, lets auto-exposure settle, returns one
`CapturedFrames` (RGB, depth in metres aligned to the colour image, the device's own
colour intrinsics and depth scale) and closes it; `LiveD435` keeps it open between
captures (`with LiveD435(options) as cam: cam.capture()`).

The camera's two sensors are opened directly and synchronised with an `rs.syncer` (what
`rs.pipeline` does inside), so the same code runs on a real D435 and on any other
`rs.device`, e.g. an `rs.software_device` fed with the twin's rendered frames. Where the
devices come from is injectable (`devices=`): by default the attached RealSense cameras.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from twin.errors import CameraError
from twin.perception.camera import Intrinsics

# Words in librealsense's errors when another process holds the camera.
_BUSY_WORDS = ("busy", "already opened", "is streaming", "power state", "resource")


class CameraNotFoundError(CameraError):
    """No RealSense camera is attached, or none with the requested serial number."""


class CameraBusyError(CameraError):
    """The camera is attached but another program is streaming from it."""


class FrameTimeoutError(CameraError):
    """The camera stopped delivering complete colour + depth frames."""


@dataclass(frozen=True)
class CaptureOptions:
    """How to open the D435 and take one capture."""

    # Serial number of the camera to use (None: the only one attached).
    serial: str | None = None
    # Colour and depth stream size, pixels, and rate.
    width: int = 640
    height: int = 480
    fps: int = 30
    # Complete framesets thrown away first, so auto-exposure settles.
    settle_frames: int = 15
    # Seconds to wait for the frames one capture needs.
    timeout_s: float = 5.0
    # Fill one-pixel holes of the aligned depth (rs.align leaves some) with the farthest
    # neighbour, which never grows an object.
    fill_holes: bool = True


@dataclass(frozen=True, eq=False)
class CapturedFrames:
    """One colour + depth capture, depth aligned to colour."""

    # HxWx3 uint8 RGB.
    rgb: np.ndarray
    # HxW float32 metres along the optical axis (0: no reading), in the colour image.
    depth_m: np.ndarray
    # The colour stream's intrinsics as the device reports them (depth_scale included).
    intrinsics: Intrinsics
    # The camera's serial number.
    serial: str
    # Device timestamp of the colour frame, seconds.
    timestamp: float
    # Host clock (time.time()) when the capture was taken, seconds.
    wall_time: float
    # Colour frame number.
    frame_number: int


def realsense_problem(error: ImportError) -> tuple[str, str]:
    """(why pyrealsense2 did not load, what to install), from its ImportError."""
    if isinstance(error, ModuleNotFoundError) and error.name == "pyrealsense2":
        return "pyrealsense2 is not installed", "pip install pyrealsense2"
    text = " ".join(str(error).split())
    if "libusb" in text:
        return (
            "pyrealsense2 cannot be loaded: the USB library it needs (libusb-1.0.so.0) is missing",
            "apt-get install libusb-1.0-0",
        )
    if len(text) > 120:
        text = text[:117] + "..."
    return (
        f"pyrealsense2 cannot be loaded ({text})",
        "apt-get install libusb-1.0-0, then pip install --force-reinstall pyrealsense2",
    )


def realsense_missing(error: ImportError) -> str:
    """One line: why pyrealsense2 did not load and what to install."""
    why, fix = realsense_problem(error)
    return f"{why}: {fix}"


def _rs() -> Any:
    try:
        import pyrealsense2 as rs
    except ImportError as e:
        raise CameraError(realsense_missing(e)) from None
    return rs


def attached_devices() -> list[Any]:
    """The RealSense devices attached to this computer."""
    rs = _rs()
    return list(rs.context().query_devices())


def _serial(device: Any) -> str:
    rs = _rs()
    try:
        return str(device.get_info(rs.camera_info.serial_number))
    except RuntimeError:
        return "?"


def select_device(devices: Sequence[Any], serial: str | None) -> Any:
    """The device with that serial (or the only one).

    Raises:
        CameraNotFoundError: none attached, the serial is not among them, or several are
            attached and no serial was given.
    """
    if not devices:
        raise CameraNotFoundError(
            "no RealSense camera is attached; plug the wrist D435 into a USB 3 port "
            "(check with realsense-viewer or rs-enumerate-devices)"
        )
    serials = [_serial(d) for d in devices]
    if serial is None:
        if len(devices) > 1:
            raise CameraNotFoundError(
                f"{len(devices)} RealSense cameras are attached ({', '.join(serials)}); "
                "choose one with --serial"
            )
        return devices[0]
    for d, s in zip(devices, serials, strict=True):
        if s == str(serial):
            return d
    raise CameraNotFoundError(
        f"no RealSense camera with serial {serial} is attached (attached: {', '.join(serials)}); "
        "fix --serial or the cell's camera serial"
    )


def _profile(sensor: Any, stream: Any, fmt: Any, options: CaptureOptions) -> Any:
    found = []
    for p in sensor.get_stream_profiles():
        if p.stream_type() != stream:
            continue
        v = p.as_video_stream_profile()
        found.append(f"{v.width()}x{v.height()}@{p.fps()} {p.format()}")
        if (
            p.format() == fmt
            and v.width() == options.width
            and v.height() == options.height
            and p.fps() == options.fps
        ):
            return p
    raise CameraError(
        f"the camera has no {stream} stream {options.width}x{options.height} at "
        f"{options.fps} fps ({fmt}); it offers {', '.join(sorted(set(found))) or 'none'}"
    )


def _sensor_with(device: Any, stream: Any) -> Any:
    # The device's sensor that offers this stream (depth: the stereo module).
    for sensor in device.query_sensors():
        if any(p.stream_type() == stream for p in sensor.get_stream_profiles()):
            return sensor
    return None


def _intrinsics(profile: Any, depth_scale: float) -> Intrinsics:
    i = profile.as_video_stream_profile().get_intrinsics()
    if any(abs(float(c)) > 1e-6 for c in i.coeffs) and "brown" not in str(i.model).lower():
        raise CameraError(
            f"the colour stream reports {i.model} distortion; the twin needs an undistorted "
            "stream (the D435's colour stream is)"
        )
    return Intrinsics(
        width=int(i.width),
        height=int(i.height),
        fx=float(i.fx),
        fy=float(i.fy),
        cx=float(i.ppx),
        cy=float(i.ppy),
        depth_scale=float(depth_scale),
    )


def fill_small_holes(depth_m: np.ndarray) -> np.ndarray:
    """Depth with each no-reading pixel next to a reading set to its farthest neighbour."""
    import cv2

    far = cv2.dilate(depth_m, np.ones((3, 3), np.uint8))
    return np.where((depth_m <= 0) & (far > 0), far, depth_m).astype(np.float32)


class LiveD435:
    """The wrist D435, opened for captures: `open()`, `capture()`, `close()`."""

    def __init__(
        self,
        options: CaptureOptions | None = None,
        *,
        devices: Callable[[], Sequence[Any]] | None = None,
    ) -> None:
        """Args:
        options: Which camera, stream size, settling and timeout.
        devices: Returns the candidate rs.device objects (default: the attached ones).
        """
        self.options = options or CaptureOptions()
        self._devices = devices or attached_devices
        self._sensors: list[Any] = []
        self._syncer: Any = None
        self._align: Any = None
        self.serial: str | None = None
        self.intrinsics: Intrinsics | None = None
        self.depth_scale: float | None = None

    def __enter__(self) -> LiveD435:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def is_open(self) -> bool:
        return self._syncer is not None

    def open(self) -> None:
        """Find the camera, open its depth and colour streams, start them.

        Raises:
            CameraNotFoundError, CameraBusyError, CameraError.
        """
        if self.is_open:
            return
        rs = _rs()
        o = self.options
        if o.width < 1 or o.height < 1 or o.fps < 1 or o.settle_frames < 0 or o.timeout_s <= 0:
            raise CameraError(
                "capture options need a positive width, height, fps and timeout and "
                f"settle_frames >= 0 (got {o.width}x{o.height} at {o.fps} fps, "
                f"settle {o.settle_frames}, timeout {o.timeout_s} s)"
            )
        try:
            devices = list(self._devices())
        except RuntimeError as e:
            raise CameraError(f"cannot list RealSense cameras: {e}") from None
        device = select_device(devices, o.serial)
        serial = _serial(device)
        depth_sensor = _sensor_with(device, rs.stream.depth)
        color_sensor = _sensor_with(device, rs.stream.color)
        if depth_sensor is None or color_sensor is None:
            raise CameraError(
                f"the RealSense camera {serial} lacks a depth or colour sensor; is it a D435?"
            )
        depth_profile = _profile(depth_sensor, rs.stream.depth, rs.format.z16, o)
        color_profile = _profile(color_sensor, rs.stream.color, rs.format.rgb8, o)
        scale = float(depth_sensor.get_option(rs.option.depth_units))
        syncer = rs.syncer()
        opened: list[Any] = []
        try:
            for sensor, profile in ((depth_sensor, depth_profile), (color_sensor, color_profile)):
                sensor.open(profile)
                opened.append(sensor)
                sensor.start(syncer)
        except RuntimeError as e:
            self._stop(opened)
            text = str(e)
            if any(w in text.lower() for w in _BUSY_WORDS):
                raise CameraBusyError(
                    f"the RealSense camera {serial} is busy: another program streams from it "
                    f"(close realsense-viewer or the other twin) [{text}]"
                ) from None
            raise CameraError(f"cannot start the RealSense camera {serial}: {text}") from None
        self._sensors = opened
        self._syncer = syncer
        self._align = rs.align(rs.stream.color)
        self.serial = serial
        self.depth_scale = scale
        self.intrinsics = _intrinsics(color_profile, scale)

    def capture(self) -> CapturedFrames:
        """Skip settle_frames complete framesets, then return the next one, aligned.

        Raises:
            FrameTimeoutError: no complete colour + depth frameset within timeout_s.
        """
        if not self.is_open:
            self.open()
        o = self.options
        deadline = time.monotonic() + o.timeout_s
        needed, good, partial = o.settle_frames + 1, 0, 0
        while True:
            left_ms = int(1000 * (deadline - time.monotonic()))
            if left_ms <= 0:
                raise FrameTimeoutError(
                    f"the RealSense camera {self.serial} gave {good} of {needed} complete "
                    f"colour + depth frames in {o.timeout_s:.1f} s ({partial} incomplete: "
                    "frames dropped); check the USB 3 cable and port, or raise the timeout"
                )
            ok, frames = self._syncer.try_wait_for_frames(left_ms)
            if not ok:
                continue
            frames = frames.as_frameset()
            if not frames or not frames.get_depth_frame() or not frames.get_color_frame():
                partial += 1
                continue
            good += 1
            if good >= needed:
                return self._to_capture(frames)

    def _to_capture(self, frames: Any) -> CapturedFrames:
        aligned = self._align.process(frames)
        depth, color = aligned.get_depth_frame(), aligned.get_color_frame()
        if not depth or not color:
            raise FrameTimeoutError(
                f"aligning depth to colour failed on the RealSense camera {self.serial}"
            )
        raw = np.asanyarray(depth.get_data())
        depth_m = (raw.astype(np.float32) * np.float32(self.depth_scale)).astype(np.float32)
        if self.options.fill_holes:
            depth_m = fill_small_holes(depth_m)
        rgb = np.array(np.asanyarray(color.get_data()), np.uint8, copy=True)
        return CapturedFrames(
            rgb=rgb,
            depth_m=depth_m,
            intrinsics=self.intrinsics,
            serial=self.serial,
            timestamp=float(color.get_timestamp()) / 1000.0,
            wall_time=time.time(),
            frame_number=int(color.get_frame_number()),
        )

    @staticmethod
    def _stop(sensors: Sequence[Any]) -> None:
        for s in sensors:
            for step in (s.stop, s.close):
                try:
                    step()
                except RuntimeError:
                    pass  # not started, or already stopped: nothing left to release

    def close(self) -> None:
        """Stop the streams and release the camera (safe to call twice)."""
        self._stop(self._sensors)
        self._sensors, self._syncer, self._align = [], None, None


def capture_frames(
    options: CaptureOptions | None = None,
    *,
    devices: Callable[[], Sequence[Any]] | None = None,
) -> CapturedFrames:
    """Open the D435, take one settled capture, close it.

    Raises:
        CameraNotFoundError, CameraBusyError, FrameTimeoutError, CameraError.
    """
    with LiveD435(options, devices=devices) as camera:
        return camera.capture()
