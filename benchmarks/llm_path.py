"""The LLM path's plumbing on the paper's 15 tasks, with a prompt-reading oracle as the model.

Each task is planned through ``build_reasoning("ollama:oracle", retrieval=...)``: the real
``ollama`` client, a loopback fake Ollama server, and ``PromptOracle``, which rebuilds the
scene, step and reference from the prompt text alone and answers with the offline
planner. It measures what a real model's run would cost besides the model itself: LLM
requests per task for each retrieval mode, placement prompt size (characters, and tokens
estimated as characters / 4), planning time, and whether the oracle's plans satisfy the
tasks (the prompts carry enough). Then it records every placement run into a cassette and
replays it offline, checking that replay reproduces the plans.

    .venv/bin/python benchmarks/llm_path.py [--tasks benchmarks/paper] [--verifier relations|twin]
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")
os.environ.setdefault("HF_HUB_OFFLINE", "1")


def _plan(task, reasoning, verifier):
    """A task through the reasoning: with its remembered arrangements when it has a memory
    (SPEC), the LLM's summarisation prompt giving the rules for unseen objects."""
    from twin.pipeline import plan_instruction

    kw = dict(
        planner=reasoning.planner,
        parse=reasoning.parse,
        retriever=reasoning.retriever,
        verifier=verifier,
    )
    if getattr(task, "memory", ()):
        from twin.pipeline import plan_with_memory
        from twin.reasoning.preferences.memory import memory_from_scene_files

        memory = memory_from_scene_files(task.memory, today=task.today)
        memory.rule_source = reasoning.preference_rules
        return plan_with_memory(task.scene, task.instruction, memory=memory, **kw)
    return plan_instruction(task.scene, task.instruction, **kw)


def _prompt_chars(request: dict) -> int:
    return sum(len(m.get("content", "")) for m in request.get("messages", []))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=str(ROOT / "benchmarks" / "paper"))
    parser.add_argument("--verifier", choices=("relations", "twin"), default="relations")
    parser.add_argument(
        "--modes",
        default="embedding,llm-batched,llm",
        help="retrieval modes to measure, comma list (embedding is always first; the "
        "satisfied figure and the cassette are the embedding mode's)",
    )
    args = parser.parse_args(argv)

    from twin.bench.scoring import score_plan
    from twin.bench.tasks import load_tasks
    from twin.reasoning.setup import build_reasoning
    from twin.testing.llm_servers import FakeOllama
    from twin.testing.prompt_oracle import PromptOracle, request_schema
    from twin.verification import make_verifier

    verifier = make_verifier(args.verifier)
    tasks = load_tasks([args.tasks])
    modes = tuple(dict.fromkeys(["embedding", *(m for m in args.modes.split(",") if m.strip())]))
    rows: dict[str, dict[str, object]] = {t.id: {} for t in tasks}
    plans: dict[str, object] = {}
    oracle = PromptOracle()
    with FakeOllama(reply=oracle) as srv:
        old = os.environ.get("OLLAMA_HOST")
        os.environ["OLLAMA_HOST"] = srv.url
        try:
            for mode in modes:
                reasoning = build_reasoning("ollama:oracle", retrieval=mode)
                for task in tasks:
                    first = len(srv.requests)
                    t0 = time.perf_counter()
                    result = _plan(task, reasoning, verifier)
                    seconds = time.perf_counter() - t0
                    sent = srv.requests[first:]
                    placement = [
                        r for r in sent if "placements" in request_schema(r).get("properties", {})
                    ]
                    row = rows[task.id]
                    row[f"calls_{mode}"] = result.llm_calls
                    row[f"s_{mode}"] = seconds
                    if mode == "embedding":
                        row["status"] = result.status
                        score = score_plan(task, result)
                        row["satisfied"] = score.satisfied
                        row["outcome"] = score.outcome
                        row["why"] = score.reason or ""
                        row["prompt_chars"] = max((_prompt_chars(r) for r in placement), default=0)
                        plans[task.id] = result
        finally:
            if old is None:
                os.environ.pop("OLLAMA_HOST", None)
            else:
                os.environ["OLLAMA_HOST"] = old
        if srv.errors:
            print(f"oracle errors: {srv.errors[:3]}")
            return 1

        # Record the embedding-retrieval runs into a cassette, then replay without a server.
        with tempfile.TemporaryDirectory() as tmp:
            cassette = Path(tmp) / "paper.jsonl"
            os.environ["OLLAMA_HOST"] = srv.url
            try:
                rec = build_reasoning(f"cassette:{cassette}=ollama:oracle", record=True)
                for task in tasks:
                    _plan(task, rec, verifier)
            finally:
                os.environ.pop("OLLAMA_HOST", None)
                if old is not None:
                    os.environ["OLLAMA_HOST"] = old
            srv.stop()
            replay = build_reasoning(f"cassette:{cassette}")
            same = 0
            t0 = time.perf_counter()
            for task in tasks:
                r = _plan(task, replay, verifier)
                a = [s.state.to_state() for s in r.steps]
                b = [s.state.to_state() for s in plans[task.id].steps]
                same += int(r.status == plans[task.id].status and a == b)
            replay_s = time.perf_counter() - t0
            lines = len(cassette.read_text().splitlines())

    w = max(14, 2 + max(len(t.id) for t in tasks))
    print(
        f"{'task':<{w}}{'status':<9}{'sat':<5}{'prompt chars':>13}{'~tokens':>9}"
        f"{'calls emb':>10}{'calls batch':>12}{'calls llm':>10}{'s emb':>8}"
    )
    for task in tasks:
        r = rows[task.id]
        print(
            f"{task.id:<{w}}{r['status']:<9}{'yes' if r['satisfied'] else 'no':<5}"
            f"{r['prompt_chars']:>13}{r['prompt_chars'] // 4:>9}{r['calls_embedding']:>10}"
            f"{r.get('calls_llm-batched', '-'):>12}{r.get('calls_llm', '-'):>10}"
            f"{r['s_embedding']:>8.2f}"
        )
    n = len(tasks)
    sat = sum(bool(rows[t.id]["satisfied"]) for t in tasks)
    wrong = sum(rows[t.id]["outcome"] == "wrong" for t in tasks)
    print(
        f"\nsatisfied with the oracle model: {sat}/{n}, wrong executions: {wrong} "
        f"(verifier: {args.verifier})"
    )
    feasible = [t for t in tasks if not t.expect_refusal]
    refusals = [t for t in tasks if t.expect_refusal]
    done = sum(bool(rows[t.id]["satisfied"]) for t in feasible)
    refused = sum(bool(rows[t.id]["satisfied"]) for t in refusals)
    print(f"feasible done: {done}/{len(feasible)}; must-refuse refused: {refused}/{len(refusals)}")
    for task in tasks:
        if not rows[task.id]["satisfied"]:
            print(f"  miss {task.id} ({rows[task.id]['outcome']}): {rows[task.id]['why']}")
    for mode in modes:
        calls = sum(int(rows[t.id][f"calls_{mode}"]) for t in tasks)
        secs = sum(float(rows[t.id][f"s_{mode}"]) for t in tasks)
        print(
            f"retrieval {mode:<12} LLM requests: {calls:>4} total, {calls / n:.1f} per task; "
            f"planning {secs:.2f} s total"
        )
    chars = [int(rows[t.id]["prompt_chars"]) for t in tasks]
    print(
        f"placement prompt: {min(chars)}..{max(chars)} characters (~{min(chars) // 4}..{max(chars) // 4} tokens)"
    )
    print(
        f"cassette: {lines} entries recorded; replay without a server reproduced {same}/{n} plans "
        f"in {replay_s:.2f} s"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
