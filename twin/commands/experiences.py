"""`twin experiences`: browse, search, add to and forget from the experience memory."""

from __future__ import annotations

import argparse
import sys


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "experiences",
        help="list, show, search, add or forget past experiences",
        description=(
            "The experience memory: one YAML file per past success. The shipped ones "
            "(experiences/ of the project) are read-only; the learned ones live in "
            "$TWIN_HOME/experiences, else the platform's data folder (e.g. "
            "~/.local/share/twin/experiences); --experiences DIR replaces both. 'add' plans "
            "the instruction with the offline planner (or takes the arrangement of --after), "
            "verifies it and records it as a learned experience unless the same one is "
            "already stored; 'forget' removes a learned one."
        ),
    )
    parser.add_argument(
        "--experiences",
        default=None,
        metavar="DIR",
        help="one experience folder instead of the shipped and learned ones",
    )
    sub = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    sub.add_parser("list", help="one line per experience: id, shipped or learned, relation, text")
    forget = sub.add_parser("forget", help="remove a learned experience (shipped ones stay)")
    forget.add_argument("id", nargs="+", help="experience id(s), as `list` prints them")
    show = sub.add_parser("show", help="one experience's YAML")
    show.add_argument("id")
    search = sub.add_parser("search", help="the experiences nearest to a text, with scores")
    search.add_argument("text")
    search.add_argument("-k", type=int, default=5, help="how many (default 5)")
    add = sub.add_parser(
        "add",
        help="record a verified arrangement as a human experience, or a whole table "
        "(--arrangement) that 'tidy up' and 'like last time' restore",
    )
    add.add_argument("--scene", default=None, help="scene YAML before the instruction")
    add.add_argument(
        "--instruction", default=None, help="one clause, e.g. 'put the cup on the saucer'"
    )
    add.add_argument(
        "--arrangement",
        default=None,
        metavar="SCENE_FILE",
        help="record this scene file as a remembered arrangement (where things belong); "
        "its optional 'recorded: YYYY-MM-DD' is the day (default today)",
    )
    add.add_argument("--name", default=None, help="what you call the arrangement ('work mode')")
    add.add_argument("--after", default=None, help="scene YAML after it (default: plan it offline)")
    add.add_argument(
        "--verifier",
        choices=("twin", "relations"),
        default="relations",
        help="check of a planned arrangement (default relations: footprints, docs/spec.md)",
    )
    parser.set_defaults(func=run)


def _list(store) -> int:
    if not store.experiences and not store.arrangements:
        print(f"no experiences in {store.where()}")
    rows = [
        (a.id, store.origin(a), a.source, "arrangement",
         (f"'{a.name}' " if a.name else "") + f"{a.recorded} ({len(a.objects)} objects)")
        for a in store.arrangements
    ]  # fmt: skip
    rows += [
        (e.id, store.origin(e), e.source, e.relation.name, e.instruction) for e in store.experiences
    ]
    for line in _columns(rows):
        print(line)
    if store.shipped_directory is not None:
        print(f"shipped: {store.shipped_directory} (read-only); learned: {store.directory}")
    return 0


def _add_arrangement(store, args) -> int:
    from twin.errors import ConfigError
    from twin.reasoning.preferences.arrangement import scene_file_arrangement

    if args.scene is not None or args.instruction is not None:
        raise ConfigError(
            "--arrangement records a whole table: leave out --scene and --instruction"
        )
    if args.name is not None and not args.name.strip():
        raise ConfigError("--name must not be empty")
    from pathlib import Path

    stem = args.name or Path(args.arrangement).stem
    taken = {a.id for a in store.arrangements}
    arrangement = scene_file_arrangement(
        args.arrangement, arrangement_id=store.unique_id(f"table_{stem}"), name=args.name
    )
    if arrangement.id in taken:  # pragma: no cover - unique_id avoids it
        raise ConfigError(f"memory id '{arrangement.id}' is already taken")
    path = store.add_arrangement(arrangement)
    what = f"'{arrangement.name}'" if arrangement.name else "arrangement"
    print(
        f"recorded {what} {arrangement.id} of {arrangement.recorded} "
        f"({len(arrangement.objects)} objects) -> {path}"
    )
    return 0


def _columns(rows: list[tuple[str, ...]]) -> list[str]:
    """Rows as aligned columns (each as wide as its widest cell; the last one left ragged)."""
    if not rows:
        return []
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)]
    return [
        " ".join(c.ljust(w) for c, w in zip(r, widths, strict=False)) + " " + r[-1] for r in rows
    ]


def _forget(store, ids: list[str]) -> int:
    for experience_id in dict.fromkeys(ids):
        path = store.forget(experience_id)
        print(f"forgot {experience_id} ({path} removed)")
    return 0


def _after_plan(scene, instruction: str, after_path: str):
    """A one-step ok PlanResult from a demonstrated after-scene, checked like a plan."""
    from twin.errors import ConfigError
    from twin.plan import Move, StepProposal
    from twin.reasoning.instruction import parse_instruction
    from twin.result import PlanResult, StepResult
    from twin.scene import load_scene
    from twin.verification import RelationVerifier

    after = load_scene(after_path)
    if sorted(after.ids) != sorted(scene.ids):
        raise ConfigError(
            f"{after_path}: must hold the same objects as the scene ({', '.join(scene.ids)})"
        )
    parsed = parse_instruction(instruction, scene)
    if len(parsed.clauses) != 1:
        raise ConfigError("an experience is one clause: add each step of a sequence on its own")
    clause = parsed.clauses[0]
    if clause.error:
        raise ConfigError(f"'{instruction}': {clause.error}")
    moved = [o for o in after.objects if o != scene.get(o.id)]
    proposal = StepProposal(
        clause=clause.text,
        placements=tuple(Move(o.id, o.pose, o.on) for o in moved),
        relations=clause.relations,
    )
    checks = RelationVerifier().verify(before=scene, after=after, proposal=proposal, parsed=clause)
    bad = [c for c in checks if not c.ok]
    if bad:
        raise ConfigError(f"{after_path} does not carry out '{instruction}': {bad[0].detail}")
    step = StepResult(
        instruction=clause.text,
        moves=tuple(Move(o.id, o.pose, o.on) for o in moved),
        state=after,
        relations=clause.relations,
        checks=tuple(checks),
    )
    return PlanResult(instruction, "ok", None, steps=(step,), method="human", initial=scene)


def run(args: argparse.Namespace) -> int:
    import yaml

    from twin.errors import ConfigError
    from twin.reasoning.experience_store import open_memory, record_success
    from twin.reasoning.retrieval import EmbeddingRetriever

    store = open_memory(args.experiences)
    for line in store.errors:
        print(f"twin experiences: warning: skipped {line}", file=sys.stderr)
    if args.action == "list":
        return _list(store)
    if args.action == "forget":
        return _forget(store, args.id)
    if args.action == "show":
        print(
            yaml.safe_dump(store.get(args.id).to_yaml(), sort_keys=False, default_flow_style=None),
            end="",
        )
        return 0
    if args.action == "search":
        if args.k < 1:
            raise ConfigError("-k must be at least 1")
        if not args.text.strip():
            raise ConfigError(
                "search needs some words, e.g. twin experiences search 'cup on saucer'"
            )
        hits = EmbeddingRetriever(store).top_k(args.text, args.k)
        if not hits:
            print(f"no experiences in {store.where()}")
        for line in _columns([(f"{score:6.3f}", exp.id, exp.instruction) for exp, score in hits]):
            print(line)
        return 0
    # add
    if args.arrangement is not None:
        return _add_arrangement(store, args)
    if args.name is not None:
        raise ConfigError("--name names an arrangement: give --arrangement SCENE_FILE")
    if args.scene is None or args.instruction is None:
        raise ConfigError(
            "experiences add needs --scene and --instruction (an experience), or "
            "--arrangement SCENE_FILE (a remembered table)"
        )
    from twin.scene import load_scene

    scene = load_scene(args.scene)
    if args.after is not None:
        result = _after_plan(scene, args.instruction, args.after)
    else:
        from twin.pipeline import plan_instruction
        from twin.reasoning.instruction import parse_instruction
        from twin.reasoning.offline import OfflinePlanner
        from twin.verification import make_verifier

        result = plan_instruction(
            scene,
            args.instruction,
            planner=OfflinePlanner(),
            parse=parse_instruction,
            retriever=EmbeddingRetriever(store) if store.experiences else None,
            verifier=make_verifier(args.verifier),
        )
        if not result.ok:
            print(f"not recorded: plan {result.status}: {result.reason}", file=sys.stderr)
            return 3
    added = record_success(store, result, source="human")
    if not added:
        print("not recorded: the same experience is already stored")
        return 0
    for exp in added:
        print(f"recorded {exp.id} -> {store.path_of(exp)}")
    return 0
