"""The offline reader on the language benchmark: read correctly, refused, read wrongly.

For every task of benchmarks/language/{dev,test,fresh,blind,blind2} the instruction is read by
``twin.reasoning.instruction.parse_instruction`` and compared with the task's ``expect``:
*correct* when it has one clause per expected step and each clause's relations are exactly
one alternative of that step (objects and relations alike; labels in ``expect`` stand for
every object of the label; beside/near/far_from/together ignore argument order; an "off"
the words say of an object the step places elsewhere is implied, not extra; a relation an
earlier step read, named again in a later step's ``expect``, need not be read again), *refused*
when a clause was not understood (its error is the reason), *wrong* otherwise. A task that
must be refused (``expect_refusal: true``) is correct when refused and wrong when read,
except one tagged ``impossible`` (a basket into a smaller tin): reading it is the reader's
job, refusing it the planner's, so a reading of it counts as ``physical`` (``twin bench``
scores the refusal).
Parse time is the wall time of parse_instruction per instruction.

    .venv/bin/python benchmarks/language.py            # every part
    .venv/bin/python benchmarks/language.py --part blind  # written blind (issue 22)
    .venv/bin/python benchmarks/language.py --part blind2  # a second blind set
    .venv/bin/python benchmarks/language.py --part language4  # rounds 3, 4: benchmarks/language3, 4
    .venv/bin/python benchmarks/language.py --part dev --show   # list what is not correct

End to end (read, planned, verified and scored by the SPEC): ``twin bench
benchmarks/language/test --out /tmp/lang --methods reference``.
"""

from __future__ import annotations

import argparse
import itertools
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from twin.bench.tasks import load_tasks  # noqa: E402
from twin.reasoning.instruction import parse_instruction  # noqa: E402
from twin.relations import resolve  # noqa: E402

SYMMETRIC = {"beside", "near", "far_from", "together"}
# CPU seconds of each parse of the part being run (wall time is reported beside it: on loaded
# cores the wall time measures the others' load too).
_CPU: list[float] = []


def _canonical(relations, scene) -> frozenset:
    out = set()
    for r in relations:
        groups = [[o.id for o in resolve(scene, a)] or [a] for a in r.args]
        if r.name == "together":
            out.add((r.name, tuple(sorted({i for g in groups for i in g}))))
            continue
        for combo in itertools.product(*groups):
            if len(set(combo)) != len(combo):
                continue
            if r.name in SYMMETRIC:
                args = tuple(sorted(combo))
            elif r.name == "between":  # between b and c is between c and b
                args = (combo[0], *sorted(combo[1:]))
            else:
                args = combo
            out.add((r.name, args))
    return frozenset(out)


def _same(want: frozenset, got: frozenset, carried: frozenset = frozenset()) -> bool:
    """The reading is the expected one; an ``off(a, b)`` the reading adds where the
    expected relations say nothing of a leaving b but place a by another relation ("take
    the compass off the map and put it in the mug", "grab the egg that's in the bowl and put
    it next to ...") is the words' own, implied by that placement, and is not counted."""
    want = want - (carried - got)  # an earlier step's relation named again
    if want == got:
        return True
    placed = {r[1][0] for r in want if r[0] != "off"}
    said_off = {r[1][0] for r in want if r[0] == "off"}
    implied = {r for r in got if r[0] == "off" and r[1][0] in placed - said_off}
    return want == got - implied


def judge(task) -> tuple[str, str, float]:
    """(correct | refused | wrong, detail, parse seconds) of one task."""
    t0, c0 = time.perf_counter(), time.process_time()
    parsed = parse_instruction(task.instruction, task.scene)
    dt = time.perf_counter() - t0
    _CPU.append(time.process_time() - c0)
    errors = [c.error for c in parsed.clauses if c.error]
    if task.expect_refusal:
        if errors:
            return "correct", errors[0], dt
        return (
            "physical" if "impossible" in task.tags else "wrong",
            "read as " + "; ".join(str(r) for c in parsed.clauses for r in c.relations),
            dt,
        )
    if errors:
        return "refused", errors[0], dt
    got = [_canonical(c.relations, task.scene) for c in parsed.clauses]
    # What earlier steps read: a later step's ``expect`` may name it again (it must still
    # hold there; the scorer checks it on that step's state), the reading says it once.
    carried = [frozenset().union(*got[:k]) for k in range(len(got))]
    if len(got) == len(task.expect) and all(
        any(_same(_canonical(alt, task.scene), g, c) for alt in e.alternatives)
        for g, e, c in zip(got, task.expect, carried, strict=True)
    ):
        return "correct", "", dt
    said = " | ".join("; ".join(str(r) for r in c.relations) for c in parsed.clauses)
    return "wrong", f"read as {said}", dt


# Later rounds' blind sets live beside benchmarks/language (their own folders).
LATER_SETS = ("language3", "language4")


def run_part(part: str) -> dict:
    folder = (
        ROOT / "benchmarks" / part
        if part in LATER_SETS
        else ROOT / "benchmarks" / "language" / part
    )
    tasks = load_tasks([folder])
    _CPU.clear()
    rows = [(t, *judge(t)) for t in tasks]
    cpu = sorted(_CPU)
    times = sorted(r[3] for r in rows)
    n = len(rows)

    def count(outcome: str, refusal: bool) -> int:
        return sum(1 for t, o, _, _ in rows if o == outcome and t.expect_refusal == refusal)

    placing = sum(1 for t in tasks if not t.expect_refusal)
    return {
        "part": part,
        "tasks": n,
        "placements": placing,
        "read_correctly": count("correct", False),
        "refused": count("refused", False),
        "read_wrongly": count("wrong", False),
        "must_refuse": n - placing,
        "refused_correctly": count("correct", True),
        "must_refuse_read": count("wrong", True),
        "left_to_the_planner": count("physical", True),
        "parse_p50_ms": 1000 * statistics.median(times),
        "parse_p95_ms": 1000 * times[min(n - 1, int(0.95 * n))],
        "parse_cpu_p50_ms": 1000 * statistics.median(cpu),
        "parse_cpu_p95_ms": 1000 * cpu[min(n - 1, int(0.95 * n))],
        "rows": [
            {"id": t.id, "instruction": t.instruction, "outcome": o, "detail": d}
            for t, o, d, _ in rows
        ],
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument(
        "--part",
        choices=("dev", "test", "fresh", "blind", "blind2", *LATER_SETS, "both", "all"),
        default="all",
    )
    p.add_argument("--show", action="store_true", help="list the tasks not read correctly")
    p.add_argument("--json", type=Path, help="write the figures (and every row) here")
    args = p.parse_args(argv)
    parts = {
        "both": ("dev", "test"),
        "all": ("dev", "test", "fresh", "blind", "blind2", *LATER_SETS),
    }.get(args.part, (args.part,))
    results = [run_part(part) for part in parts]
    for r in results:
        pct = 100.0 * r["read_correctly"] / max(r["placements"], 1)
        print(
            f"{r['part']}: {r['read_correctly']}/{r['placements']} read correctly ({pct:.1f}%), "
            f"{r['refused']} refused, {r['read_wrongly']} read wrongly; must-refuse "
            f"{r['refused_correctly']}/{r['must_refuse']} refused, {r['must_refuse_read']} read, "
            f"{r['left_to_the_planner']} impossible ones read for the planner to refuse; "
            f"parse p50 {r['parse_p50_ms']:.1f} ms, p95 {r['parse_p95_ms']:.1f} ms wall, "
            f"p50 {r['parse_cpu_p50_ms']:.1f} ms, p95 {r['parse_cpu_p95_ms']:.1f} ms CPU"
        )
        if args.show:
            for row in r["rows"]:
                if row["outcome"] not in ("correct", "physical"):
                    print(
                        f"  [{row['outcome']}] {row['id']}: {row['instruction']}\n      {row['detail']}"
                    )
    if args.json:
        args.json.write_text(json.dumps(results, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
