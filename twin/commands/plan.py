"""`twin plan`: an instruction on a scene -> a verified plan (SPEC plan-result JSON)."""

from __future__ import annotations

import argparse
import json
import sys

# Exit codes of `twin plan` (2 is the CLI's: a bad file or option).
EXIT_OK = 0
EXIT_REFUSED = 3
EXIT_FAILED = 4
EXIT_FOR_STATUS = {"ok": EXIT_OK, "refused": EXIT_REFUSED, "failed": EXIT_FAILED}


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "plan",
        help="plan and verify an instruction on a scene (nothing moves)",
        description=(
            "Parse the instruction, retrieve the most similar past experience, propose "
            "placements (offline template transfer or an LLM), verify every step on the "
            "twin and print the plan. Exit status: 0 ok, 3 refused (impossible, unsafe or "
            "not understood: nothing would move), 4 failed (a backend or file error), "
            "2 bad option or file."
        ),
    )
    add_reasoning_arguments(parser)
    parser.add_argument(
        "--json", action="store_true", help="print the plan-result JSON (docs/spec.md)"
    )
    parser.add_argument(
        "--explain", action="store_true", help="print every verification check of every step"
    )
    parser.set_defaults(func=run)


def add_reasoning_arguments(parser: argparse.ArgumentParser) -> None:
    """The options shared by `twin plan` and `twin run`."""
    parser.add_argument("--scene", required=True, help="scene YAML file (format: docs/spec.md)")
    parser.add_argument("--instruction", required=True, help='e.g. "put the eggplant on the plate"')
    parser.add_argument(
        "--llm",
        default="offline",
        metavar="SPEC",
        help="offline (default), anthropic:MODEL, ollama:MODEL, cassette:FILE[=anthropic:MODEL]",
    )
    parser.add_argument(
        "--record", action="store_true", help="let a cassette record its live backend's answers"
    )
    parser.add_argument(
        "--no-reference",
        action="store_true",
        help="plan without a past experience (the paper's no-reference ablation)",
    )
    parser.add_argument(
        "--retrieval",
        choices=("embedding", "llm", "llm-batched"),
        default="embedding",
        help="how the reference experience is found (default: sentence embeddings)",
    )
    parser.add_argument(
        "--experiences",
        default=None,
        metavar="DIR",
        help="one experience folder instead of the shipped and learned ones (see twin experiences)",
    )
    parser.add_argument(
        "--verifier",
        choices=("twin", "relations"),
        default="twin",
        help="twin: Drake geometry and reachability (default); relations: footprints only (docs/spec.md)",
    )
    parser.add_argument("--max-rounds", type=int, default=3, help="proposals per step (default 3)")
    parser.add_argument(
        "--no-make-room",
        action="store_true",
        help="never move a bystander aside to make room: refuse, naming what is in the way",
    )


def reasoning_from_args(args: argparse.Namespace):
    """The planner, retriever and parser that the reasoning options ask for."""
    from twin.errors import ConfigError
    from twin.input_limits import instruction_too_long
    from twin.reasoning.setup import build_reasoning

    if args.max_rounds < 1:
        raise ConfigError("--max-rounds must be at least 1")
    # Before the models load: said within a second.
    if (too_long := instruction_too_long(args.instruction)) is not None:
        raise ConfigError(f"--instruction: {too_long}")
    from twin.llm.factory import check_llm_spec

    check_llm_spec(args.llm, record=args.record)
    reasoning = build_reasoning(
        args.llm,
        record=args.record,
        reference=not args.no_reference,
        experiences_dir=args.experiences,
        retrieval=args.retrieval,
    )
    if reasoning.store is not None:
        for line in reasoning.store.errors:
            print(f"twin {args.command}: warning: skipped experience {line}", file=sys.stderr)
    return reasoning


def plan_scene(args: argparse.Namespace, scene, reasoning):
    """Plan and verify ``args.instruction`` on a scene: the PlanResult."""
    from twin.pipeline import plan_instruction
    from twin.verification import make_verifier

    kw = dict(
        planner=reasoning.planner,
        parse=reasoning.parse,
        retriever=reasoning.retriever,
        verifier=make_verifier(args.verifier),
        max_rounds=args.max_rounds,
        make_room=not getattr(args, "no_make_room", False),
    )
    store = reasoning.store
    if store is not None:
        # Remembered tables: "tidy up", "put it back", "like last time" read as their goals
        # (with none remembered yet, such an instruction is refused saying how to record one).
        from twin.pipeline import plan_with_memory
        from twin.reasoning.preferences.memory import PreferenceMemory

        memory = PreferenceMemory(arrangements=list(store.arrangements))
        rules = getattr(reasoning, "preference_rules", None)
        if rules is not None:
            memory.rule_source = rules
        return plan_with_memory(scene, args.instruction, memory=memory, **kw)
    return plan_instruction(scene, args.instruction, **kw)


def plan_from_args(args: argparse.Namespace):
    """Load the scene, build the reasoning and plan: (PlanResult, Reasoning)."""
    from twin.scene import load_scene

    scene = load_scene(args.scene)
    reasoning = reasoning_from_args(args)
    return plan_scene(args, scene, reasoning), reasoning


def summary(result) -> str:
    """A plan in words: status, each step's moves, the reason."""
    lines = [f"plan {result.status}" + (f": {result.reason}" if result.reason else "")]
    section = result.extra.get("memory") if isinstance(result.extra, dict) else None
    if section and section.get("reading"):
        lines.append(f"  {section['reading']}")
    for i, step in enumerate(result.steps, 1):
        ref = f" (like experience {step.reference})" if step.reference else ""
        lines.append(f"  step {i}: {step.instruction}{ref}")
        for a in getattr(step, "moved_aside", ()):
            x, y, yaw = a.pose.to_list()
            lines.append(
                f"    first move {a.id} aside to x={x:.3f} y={y:.3f} yaw={yaw:.0f} deg: {a.why}"
            )
        for m in step.moves:
            x, y, yaw = m.pose.to_list()
            on = f" on {m.on}" if m.on else ""
            lines.append(f"    move {m.id} to x={x:.3f} y={y:.3f} yaw={yaw:.0f} deg{on}")
    lines.append(
        f"  method {result.method}, {result.llm_calls} LLM call(s), {result.planning_s:.2f} s"
    )
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    result, _ = plan_from_args(args)
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    elif not args.explain:
        print(summary(result))
    if args.explain:
        from twin.explain import format_checks

        print(format_checks(result), file=sys.stderr if args.json else sys.stdout)
    return EXIT_FOR_STATUS[result.status]
