"""The wrist D435 in the Drake diagram: render cameras and the RgbdSensor, from the cell.

Below the station (which adds the sensor to its diagram) and below perception (which
renders through it and reads its images): ``make_camera_models`` turns the cell's camera
settings into Drake's colour and depth render cameras, ``add_wrist_camera`` mounts the
RgbdSensor on the D435's colour optical frame.
"""

from __future__ import annotations

from twin.cell import CellConfig


def _station_render_params():
    # A headlight alone leaves vertical sides black: light from the camera (a point
    # light), a ceiling light, and two dim low lights from the front corners shade them.
    from pydrake.geometry import LightParameter, RenderEngineVtkParams, Rgba

    white = Rgba(1, 1, 1)
    params = RenderEngineVtkParams()
    params.lights = [
        LightParameter(
            type="point", color=white, intensity=0.45, position=[0, 0, 0], frame="camera"
        ),
        LightParameter(
            type="directional", color=white, intensity=0.45, direction=[0, 0, -1], frame="world"
        ),
        LightParameter(
            type="directional", color=white, intensity=0.2, direction=[1, 1, -0.5], frame="world"
        ),
        LightParameter(
            type="directional", color=white, intensity=0.2, direction=[-1, 1, -0.5], frame="world"
        ),
    ]
    return params


def render_camera_models(
    *,
    width: int,
    height: int,
    fx: float,
    fy: float,
    cx: float,
    cy: float,
    clipping: tuple[float, float],
    depth_range: tuple[float, float],
    renderer: str = "vtk",
):
    """Drake ColorRenderCamera and DepthRenderCamera of a pinhole camera (pixels, metres)."""
    from pydrake.geometry import (
        ClippingRange,
        ColorRenderCamera,
        DepthRange,
        DepthRenderCamera,
        RenderCameraCore,
    )
    from pydrake.math import RigidTransform
    from pydrake.systems.sensors import CameraInfo

    info = CameraInfo(width=width, height=height, focal_x=fx, focal_y=fy, center_x=cx, center_y=cy)
    core = RenderCameraCore(renderer, info, ClippingRange(*clipping), RigidTransform())
    return (
        ColorRenderCamera(core, show_window=False),
        DepthRenderCamera(core, DepthRange(*depth_range)),
    )


def make_camera_models(cell: CellConfig, *, renderer: str = "vtk"):
    """Drake ColorRenderCamera and DepthRenderCamera from the cell's D435 settings."""
    c = cell.camera
    return render_camera_models(
        width=c.width,
        height=c.height,
        fx=c.fx,
        fy=c.fy,
        cx=c.cx,
        cy=c.cy,
        clipping=(c.clipping_near_m, c.clipping_far_m),
        depth_range=(c.depth_min_m, c.depth_max_m),
        renderer=renderer,
    )


def add_wrist_camera(builder, plant, scene_graph, cell: CellConfig, camera_instance):
    """The station's D435 as an RgbdSensor on its colour optical frame (cell settings)."""
    from pydrake.geometry import MakeRenderEngineVtk
    from pydrake.systems.sensors import RgbdSensor

    if not scene_graph.HasRenderer("vtk"):
        scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(_station_render_params()))
    color, depth = make_camera_models(cell)
    body = plant.GetBodyByName("d435", camera_instance)
    X_BC = plant.GetFrameByName("color_optical", camera_instance).GetFixedPoseInBodyFrame()
    sensor = builder.AddSystem(
        RgbdSensor(
            parent_id=plant.GetBodyFrameIdOrThrow(body.index()),
            X_PB=X_BC,
            color_camera=color,
            depth_camera=depth,
        )
    )
    sensor.set_name("d435_sensor")
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    return sensor
