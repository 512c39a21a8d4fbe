"""The notebooks: committed without outputs, and each runs to the end in short mode."""

import base64
import os
import re
import sys
from pathlib import Path

import numpy as np
import pytest

nbformat = pytest.importorskip("nbformat")
pytest.importorskip("nbclient")
pytest.importorskip("ipykernel")

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
NAMES = ("01_walkthrough", "02_experience_memory", "03_sim_to_real")
# Seconds any one cell may take before the run is failed (short mode is far below it).
CELL_TIMEOUT_S = 400


def _read(name: str):
    return nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)


def _kernel_name(tmp_path: Path, monkeypatch) -> str:
    """A kernel that runs this interpreter (the venv's, with twin installed).

    ipykernel's native "python3" spec starts ``python``, which jupyter_client maps to
    ``sys.executable``; a spec pointing elsewhere gets a private one for this interpreter
    (in tmp_path, through JUPYTER_PATH), so nothing is installed in the user's home.
    """
    from jupyter_client.kernelspec import KernelSpecManager, NoSuchKernel

    try:
        argv0 = KernelSpecManager().get_kernel_spec("python3").argv[0]
        if argv0 in ("python", "python3", f"python{sys.version_info[0]}.{sys.version_info[1]}"):
            return "python3"
        if Path(argv0).absolute() == Path(sys.executable).absolute():
            return "python3"
    except NoSuchKernel:
        pass
    from ipykernel.kernelspec import write_kernel_spec

    argv = [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"]
    write_kernel_spec(path=str(tmp_path / "kernels" / "twin-venv"), overrides={"argv": argv})
    monkeypatch.setenv(
        "JUPYTER_PATH",
        os.pathsep.join(p for p in (str(tmp_path), os.environ.get("JUPYTER_PATH", "")) if p),
    )
    return "twin-venv"


def test_every_notebook_is_committed_without_outputs():
    found = sorted(p.stem for p in NOTEBOOKS.glob("*.ipynb"))
    assert found == sorted(NAMES)
    for name in found:
        book = _read(name)
        nbformat.validate(book)
        for i, cell in enumerate(book.cells):
            if cell.cell_type != "code":
                continue
            assert cell.outputs == [], f"{name}.ipynb cell {i} has outputs: strip them"
            assert cell.execution_count is None, f"{name}.ipynb cell {i} has an execution count"


def test_notebooks_import_only_twin_and_display_libraries():
    allowed = {"twin", "numpy", "matplotlib", "IPython", "os", "sys", "json", "shutil"}
    allowed |= {"tempfile", "pathlib", "argparse"}
    for name in NAMES:
        for cell in _read(name).cells:
            if cell.cell_type != "code":
                continue
            for line in cell.source.splitlines():
                words = line.split()
                if words[:1] in (["import"], ["from"]):
                    top = words[1].split(".")[0]
                    assert top in allowed, f"{name}: imports {words[1]}"


def _run(name: str, tmp_path: Path, monkeypatch):
    from nbclient import NotebookClient

    book = _read(name)
    monkeypatch.setenv("TWIN_NOTEBOOK_SHORT", "1")
    monkeypatch.setenv("DRAKE_ALLOW_NETWORK", "none")
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    client = NotebookClient(
        book,
        timeout=CELL_TIMEOUT_S,
        kernel_name=_kernel_name(tmp_path, monkeypatch),
        resources={"metadata": {"path": str(tmp_path)}},
        allow_errors=False,
    )
    client.execute()
    return book


def _outputs(book):
    texts, pngs, htmls = [], [], []
    for cell in book.cells:
        if cell.cell_type != "code":
            continue
        for out in cell.outputs:
            assert out.output_type != "error", f"{out.get('ename')}: {out.get('evalue')}"
            if out.output_type == "stream":
                texts.append(out.text)
            data = out.get("data", {})
            if "text/plain" in data:
                texts.append(data["text/plain"])
            if "image/png" in data:
                pngs.append(base64.b64decode(data["image/png"]))
            if "text/html" in data:
                htmls.append(data["text/html"])
    return "".join(texts), pngs, htmls


def _assert_pngs(pngs, at_least: int) -> None:
    assert len(pngs) >= at_least
    assert all(p.startswith(b"\x89PNG") and len(p) > 2000 for p in pngs)


@pytest.mark.slow
def test_walkthrough_runs_from_camera_to_the_simulated_run(tmp_path, monkeypatch):
    text, pngs, htmls = _outputs(_run("01_walkthrough", tmp_path, monkeypatch))
    # The scene, the camera image with boxes, the references, the plan, the final scene.
    _assert_pngs(pngs, 5)
    assert "eggplant   seen at" in text
    assert "-> reference:" in text
    assert "plan ok" in text and "[pass] reachability" in text and "[FAIL]" not in text
    assert "put the eggplant on the lemon': refused" in text
    assert "Meshcat: http://" in text
    assert "collision-free True" in text
    assert "beside(eggplant, plate): holds" in text
    # The planned motion and the simulated run, each as an embedded Meshcat page.
    assert len([h for h in htmls if "<iframe srcdoc=" in h and "meshcat" in h.lower()]) == 2


@pytest.mark.slow
def test_memory_notebook_adds_to_a_copy_and_draws_the_learning_curve(tmp_path, monkeypatch):
    repo_memory = sorted(p.name for p in (NOTEBOOKS.parent / "experiences").glob("*.yaml"))
    text, pngs, _ = _outputs(_run("02_experience_memory", tmp_path, monkeypatch))
    _assert_pngs(pngs, 4)  # experiences, retrieval scores, the added one, the curve
    assert "plan ok" in text and "recorded put_the_carrot_behind_the_plate" in text
    assert "recording it again adds 0 experience(s)" in text
    assert "learned  memory  satisfied" in text
    assert sorted(p.name for p in (NOTEBOOKS.parent / "experiences").glob("*.yaml")) == repo_memory


@pytest.mark.slow
def test_sim_to_real_notebook_dry_runs_and_gates_against_the_emulator(tmp_path, monkeypatch):
    text, _, _ = _outputs(_run("03_sim_to_real", tmp_path, monkeypatch))
    assert "dry run: nothing was sent to the arm" in text
    assert "--execute would refuse: the arm is not where the plan starts" in text
    assert "REFUSED: the arm is not where the plan starts" in text
    assert "REFUSED: --speed 1.5 is out of range" in text
    assert "REFUSED: refusing to move the arm: --execute needs a typed confirmation" in text
    assert "REFUSED: --execute needs --gripper-ip" in text
    assert "modbus writes to the gripper meanwhile: 0" in text
    # The blended stretches between gripper actions are streamed (servoJ, then servoStop).
    assert re.search(r"executed \d+ moves in", text)
    (sent,) = re.findall(r"^sent: (\[.*\])$", text, re.M)
    assert "'servoJ'" in sent and "'servoStop'" in sent
    assert "executed True" in text


def test_draw_observation_outlines_each_seen_segment_and_nothing_else():
    from twin.notebook import draw_observation
    from twin.perception.measure import make_segment
    from twin.perception.observe import Observation, ObservedObject
    from twin.scene import Scene, Workspace

    rgb = np.full((120, 160, 3), 255, np.uint8)
    mask = np.zeros((120, 160), bool)
    mask[40:80, 50:110] = True
    seg = make_segment(mask, depth=None, points=None, heights=None)
    seen = (
        ObservedObject("box", 0, known=True, shape_estimate="box", cut_by_border=False),
        ObservedObject("hidden", None, known=True, shape_estimate=None, cut_by_border=False),
    )
    obs = Observation(
        scene=Scene("t", Workspace(), ()),
        segments=(seg,),
        objects=seen,
        missing=("hidden",),
        warnings=(),
        intrinsics=None,
        X_TC=np.eye(4),
    )
    out = draw_observation(obs, rgb)
    assert out.shape == rgb.shape and (rgb == 255).all()  # the input is not drawn on
    changed = (out != 255).any(axis=2)
    # The outline runs along the mask's border (within the line width), not through it.
    assert changed[40, 50:110].mean() > 0.8 and changed[79, 50:110].mean() > 0.8
    assert not changed[50:70, 60:100].any()
    assert not changed[100:, :].any()
    with pytest.raises(ValueError, match="no rendered image"):
        draw_observation(obs)


def test_scene_pictures_and_embedded_pages(tmp_path, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    from twin.notebook import draw_scene, draw_states, html_page, short_mode
    from twin.scene import Pose2, load_scene

    scene = load_scene(NOTEBOOKS.parent / "examples/scenes/eggplant_and_plate.yaml")
    egg = scene.get("eggplant")
    after = scene.replaced(egg.moved(Pose2(0.05, 0.02, egg.pose.yaw), on="plate"))
    fig = draw_scene(after, before=scene, title="after")
    ax = fig.axes[0]
    assert ax.get_title() == "after"
    # Two objects now, plus the eggplant's dashed ghost where it was, and one arrow.
    assert len(ax.patches) == 1 + 2 + 1
    assert len([t for t in ax.texts if t.get_text()]) == 2
    assert len([c for c in ax.get_children() if type(c).__name__ == "Annotation"]) == 1
    fig = draw_states([scene, after], ["before", "after"])
    assert [a.get_title() for a in fig.axes] == ["before", "after"]
    with pytest.raises(ValueError, match="2 states but 1 titles"):
        draw_states([scene, after], ["before"])

    page = tmp_path / "page.html"
    page.write_text('<html><body><p class="x">a & "b"</p></body></html>')
    html = html_page(page, height=300).data
    assert html.startswith("<iframe srcdoc=") and 'height="300"' in html
    assert "&quot;b&quot;" in html and "&amp;" in html and "<p" not in html

    monkeypatch.setenv("TWIN_NOTEBOOK_SHORT", "1")
    assert short_mode()
    monkeypatch.setenv("TWIN_NOTEBOOK_SHORT", "0")
    assert not short_mode()
