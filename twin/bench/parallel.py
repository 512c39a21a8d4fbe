"""``twin bench --jobs N`` and ``--ray ADDRESS``: the same runs on many processes.

Each worker (a spawned process, or a Ray actor) builds the methods (models, retrievers,
verifiers) and the simulated executor once, from the same ``RunSpec`` the sequential run
uses, then runs the (method, task) pairs it is given with ``run_task``. Results come
back in the sequential order, so the report, the summary and the written results are
those of a sequential run; only wall times differ. Every planner is deterministic per
task (the random baseline seeds itself from the scene and clause), so a task's result
does not depend on which worker ran it or what it ran before. One exception is noted
in ``twin.motion.paths``: OMPL takes one seed per process, so a move that needs
RRT-Connect may find another (equally checked) path on another worker.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from twin.bench.methods import build_methods
from twin.bench.runner import SimExecution, run_task
from twin.bench.tasks import Task
from twin.errors import ConfigError


@dataclass(frozen=True)
class RunSpec:
    """What a worker needs to build the methods and the executor (picklable)."""

    # Method names (``parse_methods``).
    names: tuple[str, ...]
    # ``build_methods`` keyword arguments (llm, seed, verifier, ...).
    method_kw: dict[str, Any] = field(default_factory=dict)
    # "sim" or None.
    execute: str | None = None
    # ``run_task`` keyword arguments (max_rounds, make_room).
    run_kw: dict[str, Any] = field(default_factory=dict)


class _Worker:
    """A worker's methods and executor, built once."""

    def __init__(self, spec: RunSpec) -> None:

        self.spec = spec
        self.methods = build_methods(spec.names, **spec.method_kw)
        self.execute = SimExecution() if spec.execute == "sim" else None

    def run(self, index: int, method_index: int, task: Task):

        run = run_task(task, self.methods[method_index], execute=self.execute, **self.spec.run_kw)
        return index, run

    def run_batch(self, batch: Sequence[tuple[int, int, Task]]):
        return [self.run(*job) for job in batch]


_WORKER: _Worker | None = None


def _init(spec: RunSpec) -> None:
    global _WORKER
    # One BLAS / Drake thread per worker: N workers on N cores.
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    _WORKER = _Worker(spec)


def _run(batch: Sequence[tuple[int, int, Task]]):
    return _WORKER.run_batch(batch)


def _pairs(spec: RunSpec, tasks: Sequence[Task]) -> list[tuple[int, int, Task]]:
    # The sequential order: every task of the first method, then the next method.
    return [(i * len(tasks) + j, i, t) for i in range(len(spec.names)) for j, t in enumerate(tasks)]


def batches(pairs: Sequence[tuple[int, int, Task]], jobs: int) -> list[list[tuple[int, int, Task]]]:
    """The pairs in batches of one method and one scene, largest first.

    A worker caches the stations and collision models of the scenes it has seen (the
    verifiers' caches), so handing one scene's tasks to one worker builds each scene
    once; handed out one by one, every worker built nearly every scene and ``--jobs 2``
    ran no faster than ``--jobs 1`` (27.2 s against 27.5 s on 191 tasks). A scene's batch
    is split only where it exceeds half a worker's share, so the workers stay balanced;
    largest first keeps the last batches small.
    """
    groups: dict[tuple[int, str], list[tuple[int, int, Task]]] = {}
    for pair in pairs:
        groups.setdefault((pair[1], str(pair[2].scene_path)), []).append(pair)
    most = max(1, math.ceil(len(pairs) / (2 * max(1, jobs))))
    out: list[list[tuple[int, int, Task]]] = []
    for group in groups.values():
        pieces = math.ceil(len(group) / most)
        size = math.ceil(len(group) / pieces)
        out.extend(group[k : k + size] for k in range(0, len(group), size))
    return sorted(out, key=len, reverse=True)  # stable: equal sizes keep their order


def _collect(results, n: int, progress: bool, names: Sequence[str], tasks: Sequence[Task]):
    from tqdm import tqdm

    runs: list = [None] * n
    with tqdm(total=n, desc="twin bench", unit="task", disable=not progress) as bar:
        for batch in results:
            for index, run in batch:
                runs[index] = run
                bar.set_postfix_str(f"{run.method} {run.task.id}")
                bar.update(1)
    return runs


def run_parallel(spec: RunSpec, tasks: Sequence[Task], *, jobs: int, progress: bool = True) -> list:
    """Every (method, task) pair of ``spec`` on ``jobs`` worker processes, in the
    sequential order."""
    import multiprocessing as mp

    pairs = _pairs(spec, tasks)
    jobs = max(1, min(jobs, len(pairs)))
    ctx = mp.get_context("spawn")  # Drake, OMPL and torch are not fork-safe
    with ctx.Pool(jobs, initializer=_init, initargs=(spec,)) as pool:
        return _collect(
            pool.imap_unordered(_run, batches(pairs, jobs), chunksize=1),
            len(pairs),
            progress,
            spec.names,
            tasks,
        )


def run_on_ray(
    spec: RunSpec,
    tasks: Sequence[Task],
    *,
    address: str,
    workers: int | None = None,
    progress: bool = True,
    init: Callable[..., Any] | None = None,
) -> list:
    """The same on a Ray cluster (``address``: "auto", "ray://HOST:PORT", or "local" for
    a Ray instance started here): one actor per worker, each building the methods once.

    Raises:
        ConfigError: Ray is not installed (``pip install 'twin[ray]'``).
    """

    try:
        import ray
    except ImportError:
        raise ConfigError(
            "--ray needs Ray: pip install 'ray>=2.9' (the 'ray' extra of twin)"
        ) from None
    from ray.util import ActorPool

    started = False
    if not ray.is_initialized():
        kw = {"include_dashboard": False, "log_to_driver": False}
        (init or ray.init)(**({} if address == "local" else {"address": address}), **kw)
        started = True
    try:
        n = workers or max(1, int(ray.available_resources().get("CPU", 1)))
        actor_cls = ray.remote(num_cpus=1)(_RayWorker)
        actors = [
            actor_cls.remote(spec) for _ in range(max(1, min(n, len(tasks) * len(spec.names))))
        ]
        pool = ActorPool(actors)
        pairs = _pairs(spec, tasks)
        results = pool.map_unordered(
            lambda a, batch: a.run_batch.remote(batch), batches(pairs, len(actors))
        )
        return _collect(results, len(pairs), progress, spec.names, tasks)
    finally:
        if started:
            ray.shutdown()


class _RayWorker(_Worker):
    """A Ray actor: ``_Worker`` with its threads limited like a pool worker's."""

    def __init__(self, spec: RunSpec) -> None:
        for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(var, "1")
        super().__init__(spec)
