"""Whole-process start-up of the commands a user types first, and what their imports cost.

Runs each command as a fresh process (the console script's interpreter), several times,
and prints the wall time (median and best) and the CPU time the process used (user +
system, less sensitive than wall time to other work on the cores); then runs it once more under
``python -X importtime`` and prints the top-level modules by cumulative import time.
TWIN_HOME points at a temporary folder, so nothing the runs learn is kept.

    .venv/bin/python benchmarks/startup.py              # twin plan and twin run --sim, 3 runs
    .venv/bin/python benchmarks/startup.py --runs 5 --top 12
    .venv/bin/python benchmarks/startup.py --checkout /tmp/old   # another checkout's twin/
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENE = "examples/scenes/eggplant_and_plate.yaml"
INSTRUCTION = "put the eggplant on the right of the plate"
COMMANDS = {
    "twin plan": ["plan", "--scene", SCENE, "--instruction", INSTRUCTION],
    "twin run --sim": ["run", "--sim", "--scene", SCENE, "--instruction", INSTRUCTION],
}


def _env(home: str, checkout: Path) -> dict[str, str]:
    env = dict(os.environ)
    if checkout != ROOT:
        # That checkout's twin package first on the path, ahead of the editable install.
        env["PYTHONPATH"] = os.pathsep.join([str(checkout), env.get("PYTHONPATH", "")])
    env.update(
        TWIN_HOME=home,
        DRAKE_ALLOW_NETWORK="none",
        HF_HUB_OFFLINE="1",
        TRANSFORMERS_OFFLINE="1",
        MPLBACKEND="Agg",
    )
    return env


def _run(
    argv: list[str], env: dict[str, str], cwd: Path, *, importtime: bool = False
) -> tuple[float, float, str]:
    cmd = [sys.executable, *(["-X", "importtime"] if importtime else []), "-m", "twin.cli", *argv]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(argv)} exited {done.returncode}: {done.stderr.strip()[-400:]}")
    return wall, cpu, done.stderr


def top_imports(stderr: str, top: int) -> list[tuple[str, float]]:
    """Top-level modules (imported by the program itself) by cumulative import time, s."""
    rows = []
    for line in stderr.splitlines():
        if not line.startswith("import time:"):
            continue
        parts = line.split("|")
        if len(parts) < 3 or not parts[1].strip().isdigit():
            continue
        name = parts[2][1:]
        if name.startswith(" "):  # imported by another module
            continue
        rows.append((name.strip(), int(parts[1]) / 1e6))
    return sorted(rows, key=lambda r: -r[1])[:top]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="timed runs per command (default 3)")
    parser.add_argument("--top", type=int, default=8, help="modules listed per command")
    parser.add_argument(
        "--checkout", type=Path, default=ROOT, help="the checkout whose twin/ runs (default: this)"
    )
    args = parser.parse_args()
    checkout = args.checkout.resolve()
    print(
        f"start-up benchmark: {checkout}, {os.cpu_count()} CPU core(s), "
        f"{args.runs} run(s) per command"
    )
    with tempfile.TemporaryDirectory(prefix="twin_startup_") as home:
        env = _env(home, checkout)
        _run(COMMANDS["twin plan"], env, checkout)  # warm the file cache and the index cache
        for label, argv in COMMANDS.items():
            runs = [_run(argv, env, checkout)[:2] for _ in range(args.runs)]
            walls, cpus = [w for w, _ in runs], [c for _, c in runs]
            print(
                f"  {label:16s} wall median {statistics.median(walls):5.2f} s   "
                f"best {min(walls):5.2f} s   CPU median {statistics.median(cpus):5.2f} s"
            )
            _, _, stderr = _run(argv, env, checkout, importtime=True)
            total = sum(s for _, s in top_imports(stderr, 10_000))
            print(f"    imports (top level, -X importtime): {total:.2f} s in all")
            for name, s in top_imports(stderr, args.top):
                print(f"      {s:6.3f} s  {name}")


if __name__ == "__main__":
    main()
