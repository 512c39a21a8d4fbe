"""Run chosen tasks of a preference set with the default twin verifier, one line each.

    PYTHONPATH=$PWD python benchmarks/preference_tasks.py benchmarks/preference desk-restore-1 "kids-*"

Prints each task's outcome, wall seconds and reason, then the outcome counts and CPU seconds
(the per-task check of benchmarks/preference/README.md; `twin bench` scores whole sets).
"""

from __future__ import annotations

import re
import sys
import time
from pathlib import Path

from twin.bench.methods import build_methods
from twin.bench.runner import run_task
from twin.bench.tasks import load_task


def main(argv: list[str]) -> int:
    if not argv:
        print("usage: preference_tasks.py SET_FOLDER [TASK_GLOB ...]", file=sys.stderr)
        return 2
    folder = Path(argv[0])
    files = sorted({f for p in (argv[1:] or ["*"]) for f in folder.glob(p + ".yaml")})
    method = build_methods(["reference"], verifier="twin")[0]
    counts: dict[str, int] = {}
    cpu = time.process_time()
    for f in files:
        t = time.time()
        score = run_task(load_task(f), method).score
        reason = re.sub(r"; the instruction asks for.*", "", score.reason or "")
        counts[score.outcome] = counts.get(score.outcome, 0) + 1
        print(f"{f.stem:24s} {score.outcome:10s} {time.time() - t:5.1f}s | {reason[:250]}")
    print(counts, "cpu", round(time.process_time() - cpu, 1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
