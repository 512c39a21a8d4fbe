"""Running tasks through methods: plan, (optionally) execute in simulation, score."""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from twin.bench.methods import Method
from twin.bench.scoring import TaskScore, score_plan
from twin.bench.tasks import Task
from twin.errors import TwinError
from twin.execution.base import Slip
from twin.pipeline import plan_instruction, plan_with_memory
from twin.reasoning.preferences.memory import memory_from_scene_files
from twin.result import PlanResult, failed
from twin.scene import Scene, write_atomically
from twin.station import build_station

EXECUTE_MODES = ("sim",)


@dataclass(frozen=True)
class TaskRun:
    """One method on one task: its plan, score and cost."""

    task: Task
    # The method's name.
    method: str
    result: PlanResult
    score: TaskScore
    # Wall time of planning (and execution), seconds.
    wall_s: float
    # Language-model requests made (retrieval and planning).
    llm_calls: int
    # The executed section (``--execute sim``), or None.
    executed: dict[str, Any] | None = None
    # Facts about the method (backend, verifier).
    info: dict[str, Any] = field(default_factory=dict)
    # The scene read back after execution, or None.
    final: Scene | None = None

    def to_json(self) -> dict[str, Any]:
        """The SPEC plan result plus task, bench and score sections."""
        out = self.result.to_json()
        if self.executed is not None:
            out["executed"] = self.executed
        out["task"] = {
            "id": self.task.id,
            "category": self.task.category,
            "file": str(self.task.path),
            "expect": [e.to_json() for e in self.task.expect],
        }
        out["bench"] = {
            "method": self.method,
            "wall_s": round(self.wall_s, 4),
            "llm_calls": self.llm_calls,
            **self.info,
        }
        out["score"] = self.score.to_json()
        return out


class SimExecution:
    """``--execute sim``: motion planning and a Drake simulation of the plan.

    ``twin.motion.planner.plan_motion`` and ``twin.execution.sim.SimExecutor``, imported
    on first use so that a benchmark without ``--execute`` does not load them.
    """

    def __init__(self) -> None:
        # Imported here for start-up time: it loads pydrake.
        from twin.execution.sim import SimExecutor
        from twin.motion.planner import plan_motion

        self._build_station = build_station
        self._plan_motion = plan_motion
        self._executor = SimExecutor()

    def __call__(self, scene: Scene, result: PlanResult) -> tuple[Scene, dict[str, Any]]:
        """The state read back after simulating the plan, and the executed section."""
        station = self._build_station(scene)
        motion = self._plan_motion(station, result)
        ex = self._executor.execute(motion, scene=scene)
        return ex.final, _jsonable(ex.to_json())


def _jsonable(value: Any) -> Any:
    try:
        json.dumps(value)
        return value
    except TypeError:
        if isinstance(value, dict):
            return {str(k): _jsonable(v) for k, v in value.items()}
        if isinstance(value, list | tuple):
            return [_jsonable(v) for v in value]
        return str(value)


def run_task(
    task: Task,
    method: Method,
    *,
    execute: Callable[[Scene, PlanResult], tuple[Scene, dict[str, Any]]] | None = None,
    max_rounds: int | None = None,
    make_room: bool = True,
) -> TaskRun:
    """Plan a task with a method, execute it when asked, and score it."""
    t0 = time.perf_counter()
    kw = {} if max_rounds is None else {"max_rounds": max_rounds}
    if not make_room:
        kw["make_room"] = False
    try:
        if task.memory:
            # SPEC: the task's memory, recorded oldest first in a memory of its own.
            memory = memory_from_scene_files(task.memory, today=task.today)
            rules = getattr(method, "preference_rules", None)
            if rules is not None:
                memory.rule_source = rules
            result = plan_with_memory(
                task.scene,
                task.instruction,
                memory=memory,
                planner=method.planner,
                parse=method.parse,
                retriever=method.retriever,
                verifier=method.verifier,
                **kw,
            )
        else:
            result = plan_instruction(
                task.scene,
                task.instruction,
                planner=method.planner,
                parse=method.parse,
                retriever=method.retriever,
                verifier=method.verifier,
                **kw,
            )
    except Exception as e:  # a bug in one task is that task's failure; the run goes on
        result = failed(
            task.instruction, f"unexpected error: {type(e).__name__}: {e}", initial=task.scene
        )
    executed = None
    final = None
    if execute is not None and result.ok:
        try:
            final, executed = execute(task.scene, result)
        except TwinError as e:
            executed = {"error": str(e)}
        except Exception as e:  # likewise for a crash while executing
            executed = {"error": f"unexpected error: {type(e).__name__}: {e}"}
    wall = time.perf_counter() - t0
    slips = (executed or {}).get("slips") or []
    if executed is not None and "error" in executed:
        score = TaskScore("failed", (), f"execution: {executed['error']}")
    elif slips:
        # A slip the simulator saw is what the closed loop stops on (twin run --sim): a
        # failure the twin detected, not a success to score.
        said = "; ".join(Slip.from_json(s).sentence() for s in slips)
        score = TaskScore("failed", (), f"execution: {said}")
    else:
        score = score_plan(task, result, final_state=final)
    info = {
        "backend": method.backend,
        "verifier": method.verifier_name,
        "verified": method.verified,
    }
    return TaskRun(task, method.name, result, score, wall, result.llm_calls, executed, info, final)


def run_benchmark(
    tasks: Sequence[Task],
    methods: Sequence[Method],
    *,
    execute: Callable | None = None,
    progress: bool = True,
    max_rounds: int | None = None,
    make_room: bool = True,
) -> list[TaskRun]:
    """Every method on every task, with a tqdm progress bar on stderr."""
    from tqdm import tqdm

    pairs = [(m, t) for m in methods for t in tasks]
    runs = []
    with tqdm(total=len(pairs), desc="twin bench", unit="task", disable=not progress) as bar:
        for m, t in pairs:
            bar.set_postfix_str(f"{m.name} {t.id}")
            runs.append(run_task(t, m, execute=execute, max_rounds=max_rounds, make_room=make_room))
            bar.update(1)
    return runs


def write_runs(runs: Sequence[TaskRun], out: Path, *, single: bool) -> None:
    """``DIR/<method>/<task>.json`` per run, and ``DIR/<task>.json`` with a single method."""
    for r in runs:
        text = json.dumps(r.to_json(), indent=2) + "\n"
        write_atomically(out / r.method / f"{r.task.id}.json", text)
        if single:
            write_atomically(out / f"{r.task.id}.json", text)
