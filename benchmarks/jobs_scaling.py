"""`twin bench --jobs N` against `--jobs 1`: tasks per minute and identical results.

    python benchmarks/jobs_scaling.py [--jobs 2] [--repeats 3] [SETS ...]

Runs `twin bench --methods reference --no-pictures` over the sets (default: the language
test set and both clutter sets) with --jobs 1 and --jobs N alternately, `--repeats` times,
and prints each wall time, the median speed-up and whether every task's result (timings
left out) is the same in both. Wall time includes each run's start-up, as a user sees it.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SETS = ["benchmarks/language/test", "benchmarks/clutter/dev", "benchmarks/clutter/heldout"]


def _timeless(value):
    if isinstance(value, dict):
        return {k: _timeless(v) for k, v in value.items() if not k.endswith("_s")}
    if isinstance(value, list):
        return [_timeless(v) for v in value]
    return value


def _results(out: Path) -> dict[str, object]:
    return {
        p.name: _timeless(json.loads(p.read_text()))
        for p in sorted(out.glob("*.json"))
        if p.name != "summary.json"
    }


def _bench(sets: list[str], jobs: int, out: Path) -> float:
    cmd = [sys.executable, "-m", "twin", "bench", *sets, "--methods", "reference"]
    cmd += ["--no-pictures", "--quiet", "--jobs", str(jobs), "--out", str(out)]
    env = dict(os.environ, DRAKE_ALLOW_NETWORK="none", HF_HUB_OFFLINE="1", MPLBACKEND="Agg")
    start = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sets", nargs="*", default=SETS)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    walls: dict[int, list[float]] = {1: [], args.jobs: []}
    same = True
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.repeats):
            outs = {}
            for jobs in (1, args.jobs):
                outs[jobs] = Path(tmp) / f"r{r}-j{jobs}"
                walls[jobs].append(_bench(args.sets, jobs, outs[jobs]))
                print(f"repeat {r + 1}: --jobs {jobs}: {walls[jobs][-1]:.1f} s", flush=True)
            a, b = _results(outs[1]), _results(outs[args.jobs])
            same = same and a == b and len(a) > 0
        n = len(a)
    m1, mn = statistics.median(walls[1]), statistics.median(walls[args.jobs])
    print(
        f"{n} tasks; median --jobs 1 {m1:.1f} s ({60 * n / m1:.1f} tasks/min), "
        f"--jobs {args.jobs} {mn:.1f} s ({60 * n / mn:.1f} tasks/min): {m1 / mn:.2f}x; "
        f"results identical: {'yes' if same else 'NO'}; load {os.getloadavg()[0]:.2f}"
    )


if __name__ == "__main__":
    main()
