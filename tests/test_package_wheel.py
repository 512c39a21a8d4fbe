"""`pip install .` (not editable): the wheel carries the models and the shipped experiences.

The wheel is built from a copy of the source tree (the build writes ``build/`` and
``*.egg-info`` where it runs), installed without dependencies into a target folder, and run
with this venv's site-packages for the dependencies, from a folder outside the source tree.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "scenes" / "eggplant_and_plate.yaml"
IGNORE = shutil.ignore_patterns(
    ".git", ".venv", "build", "dist", "*.egg-info", "__pycache__", ".*_cache", "bench_out",
    "notebooks", "docs", "demo.html",
)  # fmt: skip

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    src = tmp_path_factory.mktemp("src") / "twin"
    shutil.copytree(ROOT, src, ignore=IGNORE)
    # A run's leftovers in the checkout's experiences/ must not travel.
    (src / "experiences" / "robot_left_by_a_run.yaml").write_text("instruction: x\n")
    wheels = tmp_path_factory.mktemp("wheels")
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    subprocess.run(
        [*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(wheels), str(src)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    (wheel,) = wheels.glob("twin-*.whl")
    target = tmp_path_factory.mktemp("target")
    subprocess.run(
        [*pip, "install", "--no-deps", "--target", str(target), str(wheel)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    return wheel, target


def _run(target: Path, tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(target), TWIN_HOME=str(tmp_path / "home"))
    env.pop("TWIN_SHIPPED_EXPERIENCES", None)  # the installed package's own
    # -P: the current folder is not put on sys.path; the editable install's finder comes
    # after PYTHONPATH, so `twin` is the installed one.
    return subprocess.run(
        [sys.executable, "-P", *args],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_the_wheel_holds_the_models_and_the_tracked_experiences(installed):
    wheel, _ = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    for model in ("cell.yaml", "package.xml", "ur5e/ur5e.urdf", "rg2/rg2.urdf", "d435/d435.sdf"):
        assert f"twin/models/{model}" in names
    shipped = {p.name for p in (ROOT / "experiences").glob("*.yaml") if "robot_" not in p.name}
    packed = {n.split("/")[-1] for n in names if n.startswith("twin/experiences/")}
    assert shipped and packed == shipped


def test_the_installed_package_finds_its_data_and_plans(installed, tmp_path):
    _, target = installed
    where = _run(
        target,
        tmp_path,
        "-c",
        "import twin, twin.cell as c, twin.reasoning.experience_store as e;"
        "print(twin.__file__); print(c.MODELS_DIR); print(e.shipped_experiences_dir())",
    )
    assert where.returncode == 0, where.stderr
    package, models, experiences = (Path(line) for line in where.stdout.split())
    assert package == target / "twin" / "__init__.py"
    assert models == target / "twin" / "models" and (models / "cell.yaml").is_file()
    assert experiences == target / "twin" / "experiences"

    plan = _run(
        target,
        tmp_path,
        "-c",
        "import sys, twin.cli; sys.exit(twin.cli.main())",
        "plan", "--scene", str(EXAMPLE), "--json",
        "--instruction", "put the eggplant on the right of the plate",
    )  # fmt: skip
    assert plan.returncode == 0, plan.stderr
    result = json.loads(plan.stdout)
    assert result["status"] == "ok"
    # The reference came from the package's own shipped experiences.
    assert result["steps"][0]["reference"] == "banana_right_of_plate"
