"""Meshcat drawing of the station: live view, recorded animations, static HTML pages.

A station built with ``meshcat=...`` carries a MeshcatVisualizer; ``publish`` draws a
context, ``start_recording`` / ``record_frame`` / ``stop_and_save`` turn a sequence of
contexts into an animation that ``save_static_html`` writes as one self-contained page.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable

import numpy as np

from twin.cell import load_cell_config
from twin.errors import TwinError
from twin.scene import Workspace, write_atomically


def start_meshcat(*, port: int | None = None):
    """A Meshcat server on localhost (Drake logs its URL once; nothing else prints).

    DRAKE_ALLOW_NETWORK=none (how the project runs offline) also refuses Meshcat. Our
    server listens on localhost only and fetches nothing, so the policy is relaxed to
    "meshcat" for its construction alone, then restored.
    """
    from pydrake.geometry import Meshcat, MeshcatParams

    params = MeshcatParams()
    params.host = "localhost"
    if port is not None:
        params.port = port
    old = os.environ.get("DRAKE_ALLOW_NETWORK")
    if old is not None and "meshcat" not in old.split(":"):
        os.environ["DRAKE_ALLOW_NETWORK"] = "meshcat"
    try:
        meshcat = Meshcat(params)
    finally:
        if old is not None:
            os.environ["DRAKE_ALLOW_NETWORK"] = old
    frame_cell(meshcat)
    return meshcat


# The arm's highest reach above the table top that a view of the cell should include (the
# UR5e at home or at the look pose stays below it), metres.
ARM_VIEW_HEIGHT_M = 0.80
# Where the view looks from: in front of the table (-y), to the right (+x), above it.
VIEW_DIRECTION = (0.55, -1.0, 0.85)
# Meshcat's default camera: a three.js perspective camera of 75 deg vertical view.
MESHCAT_FOV_Y_DEG = 75.0


def cell_view(cell=None) -> tuple[np.ndarray, np.ndarray]:
    """Camera position and target (table frame) that frame the table top and the arm."""
    if cell is None:
        cell = load_cell_config()
    cx, cy = cell.table.center_xy
    sx, sy = cell.table.size[0], cell.table.size[1]
    base = np.asarray(cell.base.xyz, float)
    lo = np.array([min(cx - sx / 2, base[0]), min(cy - sy / 2, base[1]), 0.0])
    hi = np.array([max(cx + sx / 2, base[0]), max(cy + sy / 2, base[1]), ARM_VIEW_HEIGHT_M])
    # Aim below the box's middle: the table top, where the objects are, is most of it.
    target = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.3 * hi[2]])
    # Far enough that the box's bounding sphere fits the vertical view, less a margin
    # (the sphere is loose around a flat table).
    radius = float(np.linalg.norm(hi - lo)) / 2
    distance = 0.95 * radius / math.sin(math.radians(MESHCAT_FOV_Y_DEG / 2))
    direction = np.asarray(VIEW_DIRECTION, float)
    direction /= np.linalg.norm(direction)
    return target + distance * direction, target


def frame_cell(meshcat, cell=None) -> None:
    """Open Meshcat's view on the table and the arm rather than on the whole floor grid.

    The camera pose is part of the scene, so the static pages (``save_static_html``) open
    with the same view; the grid is hidden because it cuts through the table top.
    """
    camera, target = cell_view(cell)
    meshcat.SetCameraPose(camera_in_world=camera, target_in_world=target)
    meshcat.SetProperty("/Grid", "visible", False)


def _visualizer(station):
    if station.visualizer is None:
        raise TwinError("the station was built without a Meshcat; pass meshcat= to build_station")
    return station.visualizer


def publish(station, context, meshcat=None) -> None:
    """Draw the station's state in context (meshcat: must be the station's own, if given)."""
    if meshcat is not None and station.meshcat is not None and meshcat is not station.meshcat:
        raise TwinError("this station draws in another Meshcat; rebuild it with this one")
    visualizer = _visualizer(station)
    visualizer.ForcedPublish(visualizer.GetMyContextFromRoot(context))


def start_recording(station) -> None:
    """Start recording frames (each publish/record_frame becomes a keyframe)."""
    _visualizer(station).StartRecording(set_transforms_while_recording=True)


def record_frame(station, context, *, time_s: float | None = None) -> None:
    """Record the state in context as an animation frame at time_s (default: context time)."""
    if time_s is not None:
        context.SetTime(time_s)
    publish(station, context)


def stop_and_save(station, path: str | os.PathLike | None = None) -> None:
    """Stop recording, publish the animation to Meshcat and (with path) save static HTML."""
    visualizer = _visualizer(station)
    visualizer.StopRecording()
    visualizer.PublishRecording()
    if path is not None:
        save_static_html(station.meshcat, path)


def save_static_html(meshcat, path: str | os.PathLike) -> None:
    """Write Meshcat's current scene (with any published animation) as one HTML file."""
    write_atomically(path, meshcat.StaticHtml())


def animate_joints(station, context, qs: Iterable[np.ndarray], *, dt: float = 0.05) -> float:
    """Record the arm through the configurations qs, dt apart; returns the end time."""
    t = context.get_time()
    for q in qs:
        station.set_arm_q(context, q)
        record_frame(station, context, time_s=t)
        t += dt
    return t - dt


def draw_workspace(meshcat, workspace: Workspace, *, path: str = "/twin/workspace") -> None:
    """Outline the usable tabletop rectangle 1 mm above the table."""
    from pydrake.geometry import Rgba

    hx, hy = workspace.size_x / 2, workspace.size_y / 2
    corners = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy], [hx, hy]])
    pts = np.vstack([corners.T, np.full(5, 0.001)])
    meshcat.SetLine(path, pts, 3.0, Rgba(0.1, 0.4, 0.1, 1.0))


def draw_camera_view(station, context, *, depth_m: float = 0.7, path: str = "/twin/camera_view"):
    """Draw the colour camera's view frustum (to depth_m along its axis) from context."""
    from pydrake.geometry import Rgba

    c = station.cell.camera
    X_TC = station.camera_pose(context)
    half_w = depth_m * math.tan(c.fov_x_rad / 2)
    half_h = depth_m * math.tan(c.fov_y_rad / 2)
    far = [
        (half_w, half_h, depth_m),
        (-half_w, half_h, depth_m),
        (-half_w, -half_h, depth_m),
        (half_w, -half_h, depth_m),
    ]
    start, end = [], []
    for i, p in enumerate(far):
        start += [(0, 0, 0), p]
        end += [p, far[(i + 1) % 4]]
    p_start = X_TC.multiply(np.array(start, float).T)
    p_end = X_TC.multiply(np.array(end, float).T)
    station.meshcat.SetLineSegments(path, p_start, p_end, 1.5, Rgba(0.9, 0.6, 0.1, 1.0))
