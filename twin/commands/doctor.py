"""`twin doctor`: what this machine has and lacks for twin, each missing part with its fix.

One line per part: Drake and its VTK renderer (a tiny render, headless), the cell's models
and the shipped experiences, chromium (the screenshot test), pyrealsense2 with libusb and
the attached cameras, the LLM backends (ANTHROPIC_API_KEY set; whether ollama answers at
its host) and, with ``--robot IP``, whether the UR controller's RTDE port accepts a TCP
connection (nothing is sent that could move it). Exit 0 when the core works (what
`make demo` needs), 1 otherwise. The slow checks run side by side, each with a short
timeout, so the whole takes a few seconds at most.
"""

from __future__ import annotations

import argparse
import os
import shutil
import socket
import sys
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

from twin.execution.ur import RTDE_PORT
from twin.llm.ollama_llm import DEFAULT_HOST as OLLAMA_DEFAULT_HOST

# How long a network check waits, seconds.
NETWORK_TIMEOUT_S = 1.0


@dataclass(frozen=True)
class Finding:
    """One part of the machine: whether it is there, what was found, and the fix if not."""

    name: str
    ok: bool
    detail: str
    # What to do when it is not ok (None when ok).
    fix: str | None = None
    # Part of the core: `make demo` needs it (the exit status says whether all of these are ok).
    core: bool = False


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "doctor",
        help="what this machine has and lacks for twin, with the fixes",
        description=(
            "Check Drake and its renderer, the models and experiences, chromium, the "
            "RealSense library and cameras, the LLM backends and (--robot IP) the robot's "
            "address. Exit 0 when the core works. Nothing moves."
        ),
    )
    parser.add_argument(
        "--robot", metavar="IP", default=None, help="also try a TCP connect to the UR5e's RTDE port"
    )
    parser.set_defaults(func=run)


def check_drake() -> Finding:
    """Drake imports and its VTK engine renders a box headless (what perception needs)."""
    try:
        import numpy as np
        import pydrake  # noqa: F401
    except ImportError as e:
        return Finding("drake", False, f"pydrake does not import ({e})", _reinstall(), core=True)
    try:
        rgb = _render_a_box()
    except Exception as e:  # noqa: BLE001 - any failure of the renderer is the finding
        return Finding(
            "drake",
            False,
            f"Drake imports but its VTK renderer fails ({type(e).__name__}: {_short(e)})",
            "a headless machine needs an OpenGL library: apt-get install libegl1 libgl1",
            core=True,
        )
    version = _version("drake")
    if not (np.asarray(rgb)[..., :3].max() > 0):
        return Finding(
            "drake", False, "the VTK renderer gives a black image", "apt-get install libegl1", True
        )
    return Finding("drake", True, f"Drake {version}, VTK renderer works headless", core=True)


def _render_a_box():
    from pydrake.geometry import (
        Box,
        ClippingRange,
        ColorRenderCamera,
        GeometryInstance,
        MakeRenderEngineVtk,
        PerceptionProperties,
        RenderCameraCore,
        RenderEngineVtkParams,
        Rgba,
        SceneGraph,
    )
    from pydrake.math import RigidTransform, RollPitchYaw
    from pydrake.systems.sensors import CameraInfo

    scene_graph = SceneGraph()
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
    source = scene_graph.RegisterSource("doctor")
    box = GeometryInstance(RigidTransform(), Box(0.2, 0.2, 0.2), "box")
    props = PerceptionProperties()
    props.AddProperty("phong", "diffuse", Rgba(0.9, 0.5, 0.2, 1.0))
    box.set_perception_properties(props)
    scene_graph.RegisterAnchoredGeometry(source, box)
    context = scene_graph.CreateDefaultContext()
    camera = ColorRenderCamera(
        RenderCameraCore(
            "vtk", CameraInfo(32, 24, 0.8), ClippingRange(0.01, 10.0), RigidTransform()
        ),
        False,
    )
    # Looking down at the box from 1 m (the camera's +z towards -z of the world).
    X_WC = RigidTransform(RollPitchYaw(3.14159265, 0, 0), [0, 0, 1.0])
    query = scene_graph.get_query_output_port().Eval(context)
    return query.RenderColorImage(camera, SceneGraph.world_frame_id(), X_WC).data


def check_data() -> Finding:
    """The cell's models and the shipped experiences are where the package looks."""
    from twin.package_data import EXPERIENCES, MODELS, data_dir

    models, experiences = data_dir(MODELS), data_dir(EXPERIENCES)
    if not (models / "cell.yaml").is_file() or not (models / "package.xml").is_file():
        return Finding("models", False, f"no cell models at {models}", _reinstall(), core=True)
    count = len(list(experiences.glob("*.yaml")))
    if count == 0:
        return Finding(
            "models", False, f"no shipped experiences at {experiences}", _reinstall(), True
        )
    return Finding(
        "models", True, f"cell models and {count} shipped experiences in {models.parent}", core=True
    )


def check_python_packages() -> Finding:
    """The Python packages the pipeline imports (found, not imported: torch is slow)."""
    import importlib.util

    wanted = ("numpy", "yaml", "scipy", "shapely", "cv2", "torch", "sentence_transformers", "ompl")
    missing = [name for name in wanted if importlib.util.find_spec(name) is None]
    if missing:
        return Finding(
            "python", False, f"missing Python packages: {', '.join(missing)}", _reinstall(), True
        )
    v = sys.version_info
    return Finding(
        "python", True, f"Python {v.major}.{v.minor}.{v.micro}, packages found", core=True
    )


def check_chromium() -> Finding:
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        return Finding(
            "chromium",
            False,
            "not found (only the page-screenshot test uses it; it is skipped)",
            "apt-get install chromium",
        )
    return Finding("chromium", True, path)


def check_realsense() -> Finding:
    from twin.perception.realsense import realsense_problem

    try:
        import pyrealsense2 as rs
    except ImportError as e:
        why, fix = realsense_problem(e)
        return Finding(
            "realsense", False, f"{why} (twin perceive --live, run --real's camera need it)", fix
        )
    try:
        devices = list(rs.context().query_devices())
    except RuntimeError as e:
        return Finding("realsense", False, f"pyrealsense2 loads; the USB scan failed ({_short(e)})",
                       "check the USB cable and permissions (udev rules for RealSense)")  # fmt: skip
    serials = []
    for d in devices:
        try:
            serials.append(d.get_info(rs.camera_info.serial_number))
        except RuntimeError:
            serials.append("?")
    if not serials:
        return Finding("realsense", True, "pyrealsense2 loads; no camera attached")
    return Finding(
        "realsense", True, f"pyrealsense2 loads; camera(s) attached: {', '.join(serials)}"
    )


def check_anthropic() -> Finding:
    if os.environ.get("ANTHROPIC_API_KEY", "").strip():
        return Finding("anthropic", True, "ANTHROPIC_API_KEY is set (--llm anthropic:MODEL)")
    return Finding(
        "anthropic",
        False,
        "ANTHROPIC_API_KEY is not set (only --llm anthropic:MODEL needs it; offline is the default)",
        "export ANTHROPIC_API_KEY=...",
    )


def check_ollama(timeout_s: float = NETWORK_TIMEOUT_S) -> Finding:
    import json
    import urllib.error
    import urllib.request

    host = os.environ.get("OLLAMA_HOST", "").strip() or OLLAMA_DEFAULT_HOST
    if "://" not in host:
        host = "http://" + host
    try:
        with urllib.request.urlopen(host.rstrip("/") + "/api/tags", timeout=timeout_s) as r:
            models = [m.get("name", "?") for m in json.loads(r.read(1 << 20)).get("models", [])]
    except (OSError, ValueError, urllib.error.URLError) as e:
        reason = getattr(e, "reason", e)
        return Finding(
            "ollama",
            False,
            f"nothing answers at {host} ({_short(reason)}; only --llm ollama:MODEL needs it)",
            "ollama serve (and ollama pull mistral), or set OLLAMA_HOST",
        )
    shown = ", ".join(models[:4]) + (f" and {len(models) - 4} more" if len(models) > 4 else "")
    return Finding("ollama", True, f"answers at {host}; models: {shown or 'none pulled'}")


def check_robot(ip: str, timeout_s: float = NETWORK_TIMEOUT_S) -> Finding:
    """A TCP connect to the RTDE port and nothing else: no command is sent."""
    t0 = time.perf_counter()
    try:
        with socket.create_connection((ip, RTDE_PORT), timeout=timeout_s):
            pass
    except TimeoutError:
        why = f"no reply within {timeout_s:.1f} s"
    except OSError as e:
        why = e.strerror or str(e)
    else:
        ms = (time.perf_counter() - t0) * 1000
        return Finding("robot", True, f"{ip}:{RTDE_PORT} (RTDE) accepts a connection ({ms:.0f} ms)")
    return Finding(
        "robot",
        False,
        f"nothing answers at {ip}:{RTDE_PORT} (RTDE): {why}",
        "check the cable, the robot's IP (Settings > System > Network) and Remote Control mode",
    )


def _version(distribution: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(distribution)
    except PackageNotFoundError:
        return "?"


def _short(e: object, limit: int = 100) -> str:
    text = " ".join(str(e).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _reinstall() -> str:
    return "reinstall twin: make install (or pip install .)"


def findings(robot: str | None = None) -> list[Finding]:
    """Every check, the slow ones side by side."""
    checks: list[Callable[[], Finding]] = [
        check_python_packages,
        check_drake,
        check_data,
        check_chromium,
        check_realsense,
        check_anthropic,
        check_ollama,
    ]
    if robot:
        checks.append(lambda: check_robot(robot))
    # The renderer in this thread (an OpenGL context is made where it renders), the others
    # beside it.
    with ThreadPoolExecutor(max_workers=len(checks)) as pool:
        others = [pool.submit(_safely, c) for c in checks if c is not check_drake]
        drake = _safely(check_drake)
        rest = [f.result() for f in others]
    return [rest[0], drake, *rest[1:]]


def _safely(check: Callable[[], Finding]) -> Finding:
    try:
        return check()
    except Exception as e:  # noqa: BLE001 - a check that breaks is itself a finding
        name = getattr(check, "__name__", "check").removeprefix("check_")
        return Finding(name, False, f"the check failed: {type(e).__name__}: {_short(e)}", None)


def report(found: list[Finding]) -> str:
    lines = []
    for f in found:
        mark = "ok  " if f.ok else ("FAIL" if f.core else "--  ")
        lines.append(f"{mark} {f.name:10s} {f.detail}")
        if not f.ok and f.fix:
            lines.append(f"{'':16s}fix: {f.fix}")
    core_ok = all(f.ok for f in found if f.core)
    lines.append(
        "core: works (make demo can run)" if core_ok else "core: BROKEN (fix the FAIL lines)"
    )
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    found = findings(args.robot)
    print(report(found))
    print(f"({time.perf_counter() - t0:.1f} s)")
    return 0 if all(f.ok for f in found if f.core) else 1
