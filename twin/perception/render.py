"""A simulated wrist D435: colour, depth and label images of the twin's tabletop.

Renders with Drake's VTK engine (headless; EGL where there is no display) from a camera
pose X_TC, by default the wrist camera at the arm's look pose. Only the table and the
objects are drawn: from the look pose the arm and the gripper are behind the camera.

The station's own D435 (``build_station(..., camera=True)``) is built in ``twin.sensors``
from the cell's settings; ``render_station`` renders it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from twin.errors import ConfigError
from twin.objects import object_pose, object_shape
from twin.perception.camera import (
    Intrinsics,
    camera_pose_to_dict,
    intrinsics_from_cell,
    pose_to_matrix,
    save_intrinsics,
)
from twin.scene import Scene, write_atomically
from twin.sensors import render_camera_models

# Default colours of what the scene file leaves unpainted (r, g, b, a).
_TABLE_RGBA = (0.55, 0.45, 0.35, 1.0)
_OBJECT_RGBA = (0.6, 0.6, 0.6, 1.0)
# Render label of the tabletop; objects get 1, 2, ... in scene order.
TABLE_LABEL = 0
# Table top drawn when the cell config gives no size, metres (x, y, thickness).
_DEFAULT_TABLE = (1.2, 0.9, 0.04)


@dataclass(frozen=True, eq=False)
class RenderedImages:
    """One simulated D435 capture."""

    # Colour image, HxWx3 uint8 RGB.
    rgb: np.ndarray
    # Depth along the optical axis, HxW float32 metres; 0 where nothing is in range.
    depth: np.ndarray
    # Render label per pixel (TABLE_LABEL, object index + 1, or a Drake reserved label);
    # None for a live capture.
    label: np.ndarray | None
    # Object id of each positive label value.
    label_ids: dict[int, str]
    # The camera's intrinsics.
    intrinsics: Intrinsics
    # Camera pose in T, 4x4.
    X_TC: np.ndarray

    def depth_png_u16(self) -> np.ndarray:
        """Depth as a real D435 writes it: uint16 in units of intrinsics.depth_scale (mm)."""
        return depth_to_u16(self.depth, self.intrinsics)


def depth_to_u16(depth: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
    """Metres -> uint16 depth units; invalid or out-of-range pixels become 0."""
    d = np.asarray(depth, float)
    ok = np.isfinite(d) & (d > 0)
    out = np.zeros(d.shape, np.uint16)
    out[ok] = np.clip(np.round(d[ok] / intrinsics.depth_scale), 0, 65535).astype(np.uint16)
    return out


def depth_from_u16(depth_u16: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
    """uint16 depth units -> float32 metres (0 stays 0, meaning no reading)."""
    return np.asarray(depth_u16, np.float32) * np.float32(intrinsics.depth_scale)


def preload_triton() -> None:
    """Import triton (if installed) before VTK renders.

    VTK's headless OpenGL (Mesa llvmpipe) loads libLLVM; triton bundles another LLVM, and
    importing it after a render (torch/torchvision/open_clip import it) segfaults. Loaded
    first, both coexist.
    """
    try:
        import triton  # noqa: F401
    except Exception:  # noqa: BLE001 - absent or broken triton: nothing to protect
        pass


def render_scene(
    scene: Scene,
    *,
    intrinsics: Intrinsics,
    X_TC: Any,
    table_size: tuple[float, float, float] | None = None,
    depth_noise_m: float = 0.0,
    seed: int = 0,
) -> RenderedImages:
    """Render colour, depth and labels of the scene from camera pose X_TC.

    Args:
        scene: The objects to draw (at base height + height/2 above the table).
        intrinsics: Image size and pinhole parameters.
        X_TC: Camera (optical frame) pose in T, RigidTransform or 4x4.
        table_size: Tabletop (x, y, thickness) in metres, centred on T's origin.
        depth_noise_m: Standard deviation of Gaussian depth noise to add (0: exact).
        seed: Seed of that noise.
    """
    from pydrake.geometry import (
        GeometryInstance,
        MakePhongIllustrationProperties,
        MakeRenderEngineVtk,
        PerceptionProperties,
        RenderEngineVtkParams,
        RenderLabel,
        Rgba,
        SceneGraph,
    )
    from pydrake.math import RigidTransform
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.sensors import RgbdSensor

    if depth_noise_m < 0:
        raise ConfigError("depth_noise_m must be non-negative")
    preload_triton()
    builder = DiagramBuilder()
    scene_graph = builder.AddSystem(SceneGraph())
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
    source = scene_graph.RegisterSource("twin_perception")

    def add(name: str, shape: Any, X: RigidTransform, rgba: tuple, label: int) -> None:
        from pydrake.geometry import Box

        instance = GeometryInstance(X, shape if not isinstance(shape, tuple) else Box(*shape), name)
        perception = PerceptionProperties()
        perception.AddProperty("phong", "diffuse", Rgba(*rgba))
        perception.AddProperty("label", "id", RenderLabel(label))
        instance.set_perception_properties(perception)
        instance.set_illustration_properties(MakePhongIllustrationProperties(list(rgba)))
        scene_graph.RegisterAnchoredGeometry(source, instance)

    tx, ty, tz = table_size or _DEFAULT_TABLE
    add("table", (tx, ty, tz), RigidTransform([0.0, 0.0, -tz / 2]), _TABLE_RGBA, TABLE_LABEL)
    label_ids: dict[int, str] = {}
    for k, obj in enumerate(scene.objects):
        rgba = (*obj.color, 1.0) if obj.color is not None else _OBJECT_RGBA
        # The same solid and X_TO as the station and the verifier (twin.objects).
        add(obj.id, object_shape(obj), object_pose(scene, obj), rgba, k + 1)
        label_ids[k + 1] = obj.id

    color_camera, depth_camera = render_camera_models(
        width=intrinsics.width,
        height=intrinsics.height,
        fx=intrinsics.fx,
        fy=intrinsics.fy,
        cx=intrinsics.cx,
        cy=intrinsics.cy,
        clipping=(0.01, max(10.0, 2 * intrinsics.depth_max_m)),
        depth_range=(intrinsics.depth_min_m, intrinsics.depth_max_m),
    )
    X = RigidTransform(pose_to_matrix(X_TC))
    sensor = builder.AddSystem(
        RgbdSensor(SceneGraph.world_frame_id(), X, color_camera, depth_camera)
    )
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    rgb, depth, label = _sensor_images(sensor, context)
    if depth_noise_m > 0:
        rng = np.random.default_rng(seed)
        ok = depth > 0
        depth[ok] += rng.normal(0.0, depth_noise_m, int(ok.sum())).astype(np.float32)
    return RenderedImages(
        rgb=rgb,
        depth=depth,
        label=label,
        label_ids=label_ids,
        intrinsics=intrinsics,
        X_TC=pose_to_matrix(X_TC),
    )


def _sensor_images(sensor: Any, context: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An RgbdSensor's colour (HxWx3 uint8), depth (HxW float32 m) and label (HxW int32)."""
    sensor_context = sensor.GetMyContextFromRoot(context)
    rgba = np.array(sensor.color_image_output_port().Eval(sensor_context).data, copy=True)
    depth = np.array(sensor.depth_image_32F_output_port().Eval(sensor_context).data, copy=True)
    label = np.array(sensor.label_image_output_port().Eval(sensor_context).data, copy=True)
    depth = depth[..., 0].astype(np.float32)
    # Drake marks too-near/too-far as 0 / inf; a D435 reports both as "no reading" (0).
    depth[~np.isfinite(depth)] = 0.0
    return rgba[..., :3].astype(np.uint8), depth, label[..., 0].astype(np.int32)


def save_images(images: RenderedImages, folder: str | os.PathLike) -> dict[str, Path]:
    """Write rgb.png, depth.png (uint16 mm), label.png, intrinsics.yaml, camera_pose.yaml."""
    import cv2
    import yaml

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = {
        "rgb": folder / "rgb.png",
        "depth": folder / "depth.png",
        "label": folder / "label.png",
        "intrinsics": folder / "intrinsics.yaml",
        "camera_pose": folder / "camera_pose.yaml",
    }
    cv2.imwrite(str(paths["rgb"]), images.rgb[..., ::-1])
    cv2.imwrite(str(paths["depth"]), images.depth_png_u16())
    if images.label is not None:
        cv2.imwrite(str(paths["label"]), np.clip(images.label, 0, 65535).astype(np.uint16))
    else:
        del paths["label"]  # a live capture has no render labels
    save_intrinsics(images.intrinsics, paths["intrinsics"])
    write_atomically(paths["camera_pose"], yaml.safe_dump(camera_pose_to_dict(images.X_TC)))
    return paths


def load_capture(
    rgb_path: str | os.PathLike, depth_path: str | os.PathLike, intrinsics: Intrinsics
) -> tuple[np.ndarray, np.ndarray]:
    """Read an RGB PNG/JPEG and a uint16 depth PNG; check both match the intrinsics.

    Returns:
        (rgb HxWx3 uint8, depth HxW float32 metres).

    Raises:
        ConfigError: a file is missing or unreadable, the depth is not 16-bit, or an
            image's size differs from the intrinsics.
    """
    import cv2

    rgb_path, depth_path = Path(rgb_path), Path(depth_path)
    for p in (rgb_path, depth_path):
        if not p.is_file():
            raise ConfigError(f"{p}: no such image file")
    bgr = cv2.imread(str(rgb_path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise ConfigError(f"{rgb_path}: not a readable image (PNG or JPEG expected)")
    raw = cv2.imread(str(depth_path), cv2.IMREAD_UNCHANGED)
    if raw is None:
        raise ConfigError(f"{depth_path}: not a readable image (16-bit PNG expected)")
    if raw.ndim != 2 or raw.dtype != np.uint16:
        raise ConfigError(
            f"{depth_path}: depth must be a single-channel 16-bit PNG in millimetres, "
            f"got {raw.dtype} with shape {raw.shape}"
        )
    want = (intrinsics.height, intrinsics.width)
    for p, shape in ((rgb_path, bgr.shape[:2]), (depth_path, raw.shape)):
        if tuple(shape) != want:
            raise ConfigError(
                f"{p}: image is {shape[1]}x{shape[0]} but the intrinsics say "
                f"{intrinsics.width}x{intrinsics.height}; use the intrinsics of this stream "
                "(or align depth to colour)"
            )
    return bgr[..., ::-1].copy(), depth_from_u16(raw, intrinsics)


def render_station(station: Any, context: Any) -> RenderedImages:
    """Render the station's own wrist D435 (built with camera=True) in this context.

    Unlike render_scene this draws the whole cell, so the gripper can occlude the view.
    """

    preload_triton()
    sensor = station.rgbd_sensor
    if sensor is None:
        raise ConfigError(
            "the station has no camera; build it with build_station(..., camera=True)"
        )
    rgb, depth, label = _sensor_images(sensor, context)
    label_ids = {station.render_label(oid): oid for oid in station.objects}
    return RenderedImages(
        rgb=rgb,
        depth=depth,
        label=label,
        label_ids=label_ids,
        intrinsics=intrinsics_from_cell(station.cell),
        X_TC=pose_to_matrix(station.camera_pose(context)),
    )


def robot_mask(station: Any, images: RenderedImages) -> np.ndarray:
    """Pixels of a station rendering that show the robot itself (arm, gripper, camera).

    A real capture from the same pose shows the robot at the same pixels, so these are
    left out of segmentation (a self-filter).
    """
    plant = station.plant
    own = set()
    for instance in (station.arm, station.gripper, station.camera):
        own.update(int(i) for i in plant.GetBodyIndices(instance))
    return np.isin(images.label, sorted(own))
