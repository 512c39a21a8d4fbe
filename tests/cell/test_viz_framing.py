"""The Meshcat pages open on the table and the arm: a headless-Chromium screenshot, read.

The page `twin show --html` writes is opened in Debian's chromium (software WebGL) and
the screenshot's pixels are classified by colour: the table top, the arm's blue joints
and four objects of distinct colours at the corners of the workspace must each be
present and large. With Meshcat's default camera (the whole floor grid) the table fills
about 1% of the frame and each object a few dozen pixels or none.
"""

from __future__ import annotations

import math
import os
import shutil
import signal
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from twin.cli import main
from twin.viz import ARM_VIEW_HEIGHT_M, MESHCAT_FOV_Y_DEG, cell_view

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
WIDTH, HEIGHT = 1280, 800

# Four objects near the workspace's corners (0.70 x 0.50 m), each of its own hue.
OBJECTS = {
    "red_box": ("box", [0.08, 0.08, 0.06], [-0.28, -0.18, 0], [0.90, 0.05, 0.05]),
    "green_can": ("cylinder", [0.08, 0.08, 0.10], [0.28, -0.18, 0], [0.10, 0.80, 0.10]),
    "magenta_egg": ("ellipsoid", [0.10, 0.07, 0.06], [-0.28, 0.18, 0], [0.85, 0.10, 0.85]),
    "cyan_box": ("box", [0.08, 0.06, 0.06], [0.28, 0.18, 30], [0.05, 0.80, 0.80]),
}
# OpenCV HSV windows (H 0..180, S and V 0..255) of each colour as Meshcat shades it.
HUES = {
    "red_box": [((0, 6), (120, 256), (60, 256)), ((174, 181), (120, 256), (60, 256))],
    "green_can": [((50, 70), (120, 256), (60, 256))],
    "magenta_egg": [((140, 160), (120, 256), (60, 256))],
    "cyan_box": [((85, 96), (120, 256), (60, 256))],
    # The UR5e's joint caps as UR's meshes (airo-models) show them: a pale blue.
    "arm_caps": [((96, 110), (45, 256), (40, 256))],
    "table": [((12, 28), (25, 90), (150, 256))],
}


def _mask(hsv: np.ndarray, windows) -> np.ndarray:
    out = np.zeros(hsv.shape[:2], bool)
    for (h0, h1), (s0, s1), (v0, v1) in windows:
        h, s, v = hsv[..., 0], hsv[..., 1], hsv[..., 2]
        out |= (h >= h0) & (h < h1) & (s >= s0) & (s < s1) & (v >= v0) & (v < v1)
    return out


def pixel_fractions(png: Path) -> dict[str, float]:
    """The fraction of the frame each colour of HUES covers."""
    import cv2

    image = cv2.imread(str(png))
    assert image is not None, f"{png} is not an image"
    hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV)
    return {name: float(_mask(hsv, w).mean()) for name, w in HUES.items()}


# How long one headless screenshot may take before it is given up: about 5-15 s here; a
# browser that stalls (seen once on a CI machine: virtual time never ran out) is killed
# with its whole process group rather than left to hold the suite.
SCREENSHOT_TIMEOUT_S = 90


def screenshot(page: Path, png: Path, profile: Path) -> None:
    """A headless Chromium screenshot of a local page, after its scripts have run.

    Skips (the framing is also asserted without a browser, below) when Chromium does not
    deliver one in SCREENSHOT_TIMEOUT_S, twice.
    """
    args = [
        CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
        "--no-first-run", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--disable-dev-shm-usage", "--enable-unsafe-swiftshader",
        # Nothing outside the page: Chromium's own update and account requests fail at once.
        "--host-resolver-rules=MAP * ~NOTFOUND", f"--user-data-dir={profile}",
        f"--window-size={WIDTH},{HEIGHT}", "--virtual-time-budget=15000",
        f"--screenshot={png}", page.resolve().as_uri(),
    ]  # fmt: skip
    errors = []
    for _ in range(2):
        proc = subprocess.Popen(
            args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True
        )
        try:
            _, err = proc.communicate(timeout=SCREENSHOT_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            _, err = proc.communicate()
            errors.append(f"no screenshot in {SCREENSHOT_TIMEOUT_S} s")
            continue
        if proc.returncode == 0 and png.exists():
            return
        errors.append(f"exit {proc.returncode}: {err.decode(errors='replace')[-400:]}")
    pytest.skip(f"headless chromium gave no screenshot ({'; '.join(errors)})")


def project(points: np.ndarray, camera: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Pixel coordinates (u right, v down) of world points in Meshcat's default camera
    (three.js perspective, MESHCAT_FOV_Y_DEG vertical, z up) at camera looking at target."""
    forward = (target - camera) / np.linalg.norm(target - camera)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    d = points - camera
    depth = d @ forward
    assert (depth > 0).all(), "a point is behind the camera"
    f = (HEIGHT / 2) / math.tan(math.radians(MESHCAT_FOV_Y_DEG / 2))
    u = WIDTH / 2 + f * (d @ right) / depth
    v = HEIGHT / 2 - f * (d @ up) / depth
    return np.stack([u, v], axis=1)


def test_the_view_frames_the_table_top_the_arm_and_the_workspace_corners():
    from twin.cell import load_cell_config

    cell = load_cell_config()
    camera, target = cell_view(cell)
    cx, cy = cell.table.center_xy
    sx, sy = cell.table.size[0], cell.table.size[1]
    table = np.array([[cx + a * sx / 2, cy + b * sy / 2, 0.0] for a, b in
                      ((-1, -1), (1, -1), (1, 1), (-1, 1))])  # fmt: skip
    base = np.asarray(cell.base.xyz, float)
    arm = np.array([base, base + [0, 0, ARM_VIEW_HEIGHT_M]])
    corners = np.array([[x, y, z] for x, y, _ in (p for *_, p, _ in OBJECTS.values())
                        for z in (0.0, 0.1)])  # fmt: skip
    for name, points in (("table", table), ("arm", arm), ("objects", corners)):
        uv = project(points, camera, target)
        inside = (uv[:, 0] >= 0) & (uv[:, 0] <= WIDTH) & (uv[:, 1] >= 0) & (uv[:, 1] <= HEIGHT)
        assert inside.all(), (name, uv.round())
    # The table top is a large part of the frame (Meshcat's default view: about 1%).
    u, v = project(table, camera, target).T
    area = 0.5 * abs(np.dot(u, np.roll(v, 1)) - np.dot(v, np.roll(u, 1)))
    assert area / (WIDTH * HEIGHT) > 0.10, area / (WIDTH * HEIGHT)


@pytest.mark.slow  # Meshcat page and a software-WebGL screenshot: about 15 s
@pytest.mark.skipif(
    CHROMIUM is None, reason="needs Debian's chromium (apt-get install chromium; .ci/run does)"
)
def test_twin_show_page_opens_on_the_table_the_arm_and_every_object(tmp_path, capsys):
    scene = {
        "name": "corners",
        "objects": [
            {"id": i, "shape": s, "size": size, "pose": pose, "color": color}
            for i, (s, size, pose, color) in OBJECTS.items()
        ],
    }
    path = tmp_path / "corners.yaml"
    path.write_text(yaml.safe_dump(scene))
    page = tmp_path / "show.html"
    assert main(["show", "--scene", str(path), "--html", str(page), "--no-wait"]) == 0
    capsys.readouterr()
    png = tmp_path / "show.png"
    screenshot(page, png, tmp_path / "chromium")
    seen = pixel_fractions(png)
    pixels = {k: round(v * WIDTH * HEIGHT) for k, v in seen.items()}
    # The table top is a large part of the frame, the arm is in it, and every object is
    # seen as a patch of hundreds of pixels, not a speck.
    assert seen["table"] > 0.08, pixels
    # The caps are a small part of the arm (the rest is grey and black): about 0.4% of
    # the frame here; half of that still says the arm is in view.
    assert seen["arm_caps"] > 0.002, pixels
    for name in OBJECTS:
        assert pixels[name] > 400, (name, pixels)
