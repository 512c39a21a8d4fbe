"""Pre-built stacks perceived: `twin run --sim` with default perception on every stacking task
whose scene already holds a stack (an `on` chain), and what perception made of each scene.

    python benchmarks/stacking/perceived.py [--no-run] [--tasks benchmarks/stacking]
    python benchmarks/stacking/perceived.py --only dev-tower3,test-tower4  (towers built)

Per scene: the twin's D435 at the look pose, the scene as the prior; every object kept,
with its `on` and `z` (within 5 mm). Per task: the run's status, the closed loop's outcome,
whether the instruction is satisfied on the table as seen, and the objects reported not
seen (a block hidden under the one on it must be reported occluded, not missing).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]


def _tasks(folder: Path, only: set[str]) -> list[tuple[str, Path, str]]:
    from twin.scene import load_scene

    out = []
    for f in sorted(folder.glob("*.yaml")):
        task = yaml.safe_load(f.read_text())
        scene = (f.parent / task["scene"]).resolve()
        if task["id"] in only or (not only and any(o.on for o in load_scene(scene).objects)):
            out.append((task["id"], scene, task["instruction"]))
    return out


def _perceive(scene_path: Path) -> dict:
    from twin.perception.observe import observe_scene
    from twin.scene import load_scene

    truth = load_scene(scene_path)
    obs = observe_scene(truth)
    right = 0
    for o in truth.objects:
        seen = obs.scene.get(o.id) if obs.scene.has(o.id) else None
        right += seen is not None and seen.on == o.on and abs(seen.z - o.z) <= 0.005
    return {
        "objects": len(truth.objects),
        "on_and_z_right": right,
        "missing": list(obs.missing),
        "hidden": sorted(o.id for o in obs.objects if o.hidden_under),
    }


def _run(scene: Path, instruction: str) -> dict:
    cmd = [sys.executable, "-m", "twin.cli", "run", "--sim", "--scene", str(scene)]
    cmd += ["--instruction", instruction, "--json", "--no-remember"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=os.environ)
    seconds = time.perf_counter() - t0
    try:
        out = json.loads(proc.stdout)
    except json.JSONDecodeError:
        return {"status": f"no JSON (exit {proc.returncode})", "seconds": seconds}
    executed = out.get("executed") or {}
    notes = out.get("notes") or []
    return {
        "status": out["status"],
        "loop": executed.get("loop"),
        "satisfied": executed.get("satisfied"),
        "not_seen": [n.split(" ")[0] for n in notes if "not seen" in n],
        "occluded": [n.split(" ")[0] for n in notes if "occluded under" in n],
        "reason": out.get("reason") or executed.get("reason"),
        "seconds": round(seconds, 1),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=str(ROOT / "benchmarks" / "stacking"))
    parser.add_argument("--no-run", action="store_true", help="perception per scene only")
    parser.add_argument("--only", default="", help="comma list of task ids (any scene)")
    args = parser.parse_args()
    tasks = _tasks(Path(args.tasks), {t for t in args.only.split(",") if t})
    print("| scene | objects | on and z right | missing | hidden under a seen one |")
    print("|---|---|---|---|---|")
    for scene in sorted({s for _, s, _ in tasks}):
        p = _perceive(scene)
        print(
            f"| {scene.stem} | {p['objects']} | {p['on_and_z_right']}/{p['objects']} | "
            f"{', '.join(p['missing']) or '-'} | {', '.join(p['hidden']) or '-'} |"
        )
    if args.no_run:
        return 0
    print("\n| task | status | closed loop | satisfied | not seen | occluded | s |")
    print("|---|---|---|---|---|---|---|")
    for tid, scene, instruction in tasks:
        r = _run(scene, instruction)
        print(
            f"| {tid} | {r['status']} | {r.get('loop')} | {r.get('satisfied')} | "
            f"{', '.join(r.get('not_seen', [])) or '-'} | {', '.join(r.get('occluded', [])) or '-'}"
            f" | {r['seconds']} |"
        )
        if r["status"] not in ("ok", "impossible") and r.get("reason"):
            print(f"  ({tid}: {r['reason'][:160]})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
