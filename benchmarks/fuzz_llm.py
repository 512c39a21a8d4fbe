"""Robustness of verification against an adversarial language model.

Every case plans an instruction with ``LLMPlanner`` whose model answers adversarially
(prose, unknown ids, NaN, pixels, millimetres, objects on top of others, off the table,
the wrong direction, the reference or a bystander moved, invented objects, and correct
answers), through the real ``ollama`` client against a loopback fake Ollama server. Each
``ok`` plan is then checked independently against the relations the case was made from
and SPEC validity: "ok-but-invalid" must be 0.

    .venv/bin/python benchmarks/fuzz_llm.py --cases 200 --seed 0
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")
os.environ.setdefault("HF_HUB_OFFLINE", "1")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=100, help="number of cases (default 100)")
    parser.add_argument("--seed", type=int, default=0, help="seed of cases and replies")
    parser.add_argument(
        "--backend",
        choices=("ollama", "direct"),
        default="ollama",
        help="ollama: the real client against a fake server (default); direct: in process",
    )
    parser.add_argument(
        "--no-reachability", action="store_true", help="skip the IK / RG2 stroke check"
    )
    parser.add_argument("--show", type=int, default=3, help="refusal reasons to print")
    args = parser.parse_args(argv)

    from twin.scene import load_scene
    from twin.testing.fuzz import OllamaAdversary, ScriptedLLM, make_cases, run_cases
    from twin.verification import make_verifier

    scenes = [load_scene(p) for p in sorted((ROOT / "examples" / "scenes").glob("*.yaml"))]
    cases = make_cases(args.cases, seed=args.seed, scenes=scenes)
    verifier = make_verifier("twin", reachability=not args.no_reachability)
    t0 = time.perf_counter()
    if args.backend == "ollama":
        with OllamaAdversary() as server:
            report = run_cases(cases, llm_for=server.llm_for, verifier=verifier, seed=args.seed)
            errors = server.errors
    else:
        report = run_cases(
            cases, llm_for=lambda adv: ScriptedLLM(adv.answer), verifier=verifier, seed=args.seed
        )
        errors = []
    wall = time.perf_counter() - t0

    print(
        f"fuzz_llm: {args.cases} cases, seed {args.seed}, backend {args.backend}, "
        f"reachability {'off' if args.no_reachability else 'on'}"
    )
    print(report.table())
    print()
    print(f"wall time {wall:.1f} s ({wall / max(1, report.cases) * 1000:.0f} ms per case)")
    n = max(1, verifier.calls)
    for name, seconds in sorted(verifier.seconds.items()):
        print(f"  {name:<13} {seconds / n * 1000:7.2f} ms per verified proposal")
    print(f"  proposals verified {verifier.calls}, geometry twins built {verifier.geometry_builds}")
    for instruction, why in report.invalid:
        print(f"OK-BUT-INVALID: {instruction!r}: {why}")
    for instruction, why in report.false_alarms[: args.show]:
        print(f"correct reply rejected: {instruction!r}: {why}")
    for instruction, why in report.failures[: args.show]:
        print(f"failed: {instruction!r}: {why}")
    if errors:
        print(f"adversary errors inside the fake server: {errors[:3]}")
    return 1 if report.invalid or errors else 0


if __name__ == "__main__":
    sys.exit(main())
