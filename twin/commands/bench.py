"""`twin bench`: the paper's benchmark: tasks x methods, scored, with a report.

Writes ``DIR/<method>/<task>.json`` (the SPEC plan result plus ``score``), with a single
method also ``DIR/<task>.json``, ``DIR/summary.json``, ``DIR/report.md``, a success-rate
chart and a picture per task. The baselines (random, geometric) are scored on their first
proposal, unverified, as the paper scored them (``--verify-baselines`` to verify them too);
``--no-verify`` accepts every method's first proposal.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

DEFAULT_METHODS = "random,geometric,no-reference,reference"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "bench",
        help="run benchmark tasks through the methods and write a scored report",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("tasks", nargs="+", help="task files or folders (every *.yaml in a folder)")
    p.add_argument("--out", required=True, type=Path, help="output folder")
    p.add_argument("--llm", default="offline", help="LLM backend: offline, cassette:FILE, ...")
    p.add_argument(
        "--methods", default=DEFAULT_METHODS, help=f"comma list (default {DEFAULT_METHODS})"
    )
    p.add_argument(
        "--no-reference",
        action="store_true",
        help="leave out the reference method (the no-reference ablation alone)",
    )
    p.add_argument("--execute", choices=("sim",), help="score the state after simulated execution")
    p.add_argument("--seed", type=int, default=0, help="seed of the random baseline")
    p.add_argument(
        "--verifier",
        choices=("auto", "relations", "twin"),
        default="auto",
        help="verifier of the planner methods (auto, the default, is twin)",
    )
    p.add_argument("--no-verify", action="store_true", help="accept every first proposal")
    p.add_argument("--verify-baselines", action="store_true", help="verify the baselines as well")
    p.add_argument("--max-rounds", type=int, default=None, help="proposal rounds per clause")
    p.add_argument(
        "--no-make-room",
        action="store_true",
        help="planners never move a bystander aside: refuse, naming what is in the way",
    )
    p.add_argument("--record", action="store_true", help="record LLM replies into the cassette")
    p.add_argument(
        "--experiences",
        default=None,
        metavar="DIR",
        help="experience folder of the reference method (default: the shipped experiences "
        "only, so that results do not depend on what this machine learned)",
    )
    p.add_argument("--retrieval", choices=("embedding", "llm", "llm-batched"), default="embedding")
    p.add_argument("--no-pictures", action="store_true", help="skip the per-task pictures")
    p.add_argument(
        "--learning-curve",
        action="store_true",
        help="also measure success against memory size, from an empty (or --memory) store",
    )
    p.add_argument("--memory", default=None, help="starting memory of --learning-curve")
    p.add_argument(
        "--learn-from",
        nargs="+",
        default=None,
        help="tasks the learning curve learns from (default: the scored tasks)",
    )
    p.add_argument("--epochs", type=int, default=2, help="passes over the tasks (learning curve)")
    p.add_argument("--eval-every", type=int, default=5, help="tasks learned between curve points")
    p.add_argument(
        "--jobs",
        type=int,
        default=1,
        metavar="N",
        help="run tasks in N worker processes, each building its models once (results "
        "identical to a sequential run)",
    )
    p.add_argument(
        "--ray",
        default=None,
        metavar="ADDRESS",
        help="run tasks on a Ray cluster (auto, ray://HOST:PORT, or local); needs the "
        "'ray' extra; --jobs caps the actors",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def command_line(args: argparse.Namespace) -> str:
    """The canonical command that reproduces this run."""
    parts = ["twin", "bench", *args.tasks, "--out", str(args.out), "--llm", args.llm]
    parts += ["--methods", args.methods, "--seed", str(args.seed)]
    for flag in ("no_reference", "no_verify", "verify_baselines", "learning_curve", "record"):
        if getattr(args, flag):
            parts.append("--" + flag.replace("_", "-"))
    if args.execute:
        parts += ["--execute", args.execute]
    if args.verifier != "auto":
        parts += ["--verifier", args.verifier]
    if args.max_rounds is not None:
        parts += ["--max-rounds", str(args.max_rounds)]
    if getattr(args, "no_make_room", False):
        parts.append("--no-make-room")
    if args.experiences is not None:
        parts += ["--experiences", args.experiences]
    if args.retrieval != "embedding":
        parts += ["--retrieval", args.retrieval]
    if args.learning_curve:
        parts += ["--epochs", str(args.epochs), "--eval-every", str(args.eval_every)]
        if args.memory:
            parts += ["--memory", args.memory]
        if args.learn_from:
            parts += ["--learn-from", *args.learn_from]
    return shlex.join(parts)


def run(args: argparse.Namespace) -> int:
    from twin.bench.methods import build_methods, parse_methods
    from twin.bench.report import write_report
    from twin.bench.runner import SimExecution, run_benchmark, write_runs
    from twin.bench.summary import summarise
    from twin.bench.tasks import load_tasks, ordered
    from twin.errors import ConfigError

    names = parse_methods(args.methods)
    if args.no_reference:
        names = tuple(n for n in names if n != "reference") or ("no-reference",)
    if args.max_rounds is not None and args.max_rounds < 1:
        raise ConfigError("--max-rounds must be at least 1")
    if args.jobs < 1:
        raise ConfigError("--jobs must be at least 1")
    tasks = ordered(load_tasks(args.tasks))
    method_kw = dict(
        llm=args.llm,
        seed=args.seed,
        verifier=args.verifier,
        no_verify=args.no_verify,
        verify_baselines=args.verify_baselines,
        record=args.record,
        experiences_dir=args.experiences,
        retrieval=args.retrieval,
    )
    run_kw = dict(max_rounds=args.max_rounds, make_room=not args.no_make_room)
    if args.jobs > 1 or args.ray:
        from twin.bench.parallel import RunSpec, run_on_ray, run_parallel

        spec = RunSpec(names, method_kw, args.execute, run_kw)
        if args.ray:
            runs = run_on_ray(
                spec,
                tasks,
                address=args.ray,
                workers=args.jobs if args.jobs > 1 else None,
                progress=not args.quiet,
            )
        else:
            runs = run_parallel(spec, tasks, jobs=args.jobs, progress=not args.quiet)
    else:
        execute = SimExecution() if args.execute == "sim" else None
        methods = build_methods(names, **method_kw)
        runs = run_benchmark(tasks, methods, execute=execute, progress=not args.quiet, **run_kw)
    out: Path = args.out
    write_runs(runs, out, single=len(names) == 1)
    meta = {
        "command": command_line(args),
        "backend": args.llm,
        "execute": args.execute,
        "seed": args.seed,
        "tasks": [t.id for t in tasks],
    }
    summary = summarise(runs, meta=meta)
    if args.learning_curve:
        from twin.bench.learning import learning_curve

        summary["learning_curve"] = learning_curve(
            tasks,
            out=out,
            llm=args.llm,
            memory=args.memory,
            epochs=args.epochs,
            seed=args.seed,
            verifier=args.verifier,
            no_verify=args.no_verify,
            retrieval=args.retrieval,
            max_rounds=args.max_rounds,
            eval_every=args.eval_every,
            learn_from=ordered(load_tasks(args.learn_from)) if args.learn_from else None,
            progress=not args.quiet,
        )
    paths = write_report(out, summary, runs, pictures=not args.no_pictures)
    print_table(summary, file=sys.stdout)
    print(f"report: {paths['report']}", file=sys.stdout)
    return 0


def print_table(summary: dict, *, file) -> None:
    """The success table on stdout."""
    cats = summary["categories"]
    header = ["method", *cats, "mean", "wrong", "refused", "failed", "llm/task", "s/task"]
    rows = []
    for name, s in summary["methods"].items():
        o = s["overall"]
        rows.append(
            [name]
            + [f"{100 * s['categories'][c]['success_rate']:.0f}%" for c in cats]
            + [
                f"{100 * s['mean_success_rate']:.0f}%",
                str(o["wrong"]),
                str(o["refused"]),
                str(o["failed"]),
                f"{o['mean_llm_calls']:.2f}",
                f"{o['mean_wall_s']:.3f}",
            ]
        )
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    for r in [header, *rows]:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)), file=file)
